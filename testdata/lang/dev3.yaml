# Language set, third development part (2026-12-24, last): turns, amounts
# and sequences said in other orders, and questions about what was seen,
# in the office, the warehouse and the museum. Developed on; format as in
# dev.yaml.
worlds:
  warehouse: worlds/warehouse
  museum: worlds/museum
items:
  - {id: g001, world: office, style: plain, label: clear, say: "turn 90 to the left", expect: "turn left 90°"}
  - {id: g002, world: office, style: plain, label: clear, say: "rotate ninety left", expect: "turn left 90°"}
  - {id: g003, world: office, style: plain, label: clear, say: "turn left by 90", expect: "turn left 90°"}
  - {id: g004, world: office, style: wordy, label: clear, say: "make a 90 degree left turn", expect: "turn left 90°"}
  - {id: g005, world: office, style: plain, label: clear, say: "do a quarter turn to the right", expect: "turn right 90°"}
  - {id: g006, world: office, style: plain, label: clear, say: "turn halfway around", expect: "turn left 180°"}
  - {id: g007, world: office, style: plain, label: clear, say: "face the other way", expect: "turn left 180°"}
  - {id: g008, world: office, style: plain, label: clear, say: "go forward a meter and a half", expect: "drive forward 1.5 m"}
  - {id: g009, world: office, style: plain, label: clear, say: "go 3 m forward", expect: "drive forward 3 m"}
  - {id: g010, world: office, style: plain, label: clear, say: "drive 2 meters backwards", expect: "drive back 2 m"}
  - {id: g011, world: office, style: plain, label: clear, say: "move backward by 50 cm", expect: "drive back 0.5 m"}
  - {id: g012, world: office, style: plain, label: clear, say: "reverse 2 feet", expect: "drive back 0.61 m"}
  - {id: g013, world: office, style: plain, label: clear, say: "go to the kitchen then the lab then come back", expect: "go to the kitchen, then go to the robotics lab, then go to where I am now"}
  - {id: g014, world: office, style: nonnative, label: clear, say: "go to kitchen after that lab", expect: "go to the kitchen, then go to the robotics lab"}
  - {id: g015, world: office, style: plain, label: clear, say: "first go to the kitchen, second the workshop", expect: "go to the kitchen, then go to the workshop"}
  - {id: g016, world: office, style: question, label: clear, say: "what's in the kitchen", expect: "tell you what I saw in the kitchen"}
  - {id: g017, world: office, style: question, label: clear, say: "did you see a chair anywhere", expect: "tell you where I saw a chair"}
  - {id: g018, world: warehouse, style: plain, label: clear, say: "drive to the loading bay at full speed", expect: "move at maximum speed, then go to the loading bay"}
  - {id: g019, world: warehouse, style: plain, label: clear, say: "slowly back up one meter", expect: "move slowly, then drive back 1 m"}
  - {id: g020, world: warehouse, style: plain, label: clear, say: "go to aisle b and take two pictures", expect: "go to the aisle b, then send you a camera image 2 times"}
  - {id: g021, world: museum, style: plain, label: clear, say: "visit gallery 1 and gallery 2", expect: "go to the gallery 1, then go to the gallery 2"}
  - {id: g022, world: museum, style: plain, label: clear, say: "go to the cafe and look around", expect: "go to the cafe, then describe what I see"}
  - {id: g023, world: museum, style: plain, label: clear, say: "spin around", expect: "turn left 360°"}
  - {id: g024, world: museum, style: plain, label: clear, say: "turn to your left", expect: "turn left 90°"}
  - {id: g025, world: museum, style: terse, label: clear, say: "cafe then cloakroom then back", expect: "go to the cafe, then go to the cloakroom, then go to where I am now"}
  - {id: g026, world: museum, style: plain, label: clear, say: "stop right there", expect: "stop"}
  - {id: g027, world: museum, style: plain, label: clear, say: "go back to the entrance hall", expect: "go to the entrance hall"}
  - {id: g028, world: museum, style: plain, label: clear, say: "return to the foyer", expect: "go to the entrance hall"}
  - {id: g029, world: museum, style: question, label: clear, say: "where is the cafe", expect: "tell you how far it is to the cafe"}
  - {id: g030, world: museum, style: question, label: clear, say: "which rooms can be seen from gallery 2", expect: "tell you which places can be seen from the gallery 2"}
  - {id: g031, world: office, style: plain, label: ambiguous, say: "how many chairs are in the kitchen", expect: ""}
  - {id: g032, world: office, style: plain, label: ambiguous, say: "turn to face the door", expect: ""}
  - {id: g033, world: office, style: plain, label: ambiguous, say: "go to the kitchen and wait for someone", expect: ""}
  - {id: g034, world: museum, style: plain, label: ambiguous, say: "go to the gallery with the paintings or the photos", expect: ""}
  - {id: g035, world: museum, style: plain, label: ambiguous, say: "go a few steps", expect: ""}
  - {id: g036, world: warehouse, style: plain, label: ambiguous, say: "put the box on the shelf", expect: ""}
  - {id: g037, world: warehouse, style: plain, label: ambiguous, say: "go to the aisle next to the break room", expect: ""}
  - {id: g038, world: museum, style: plain, label: ambiguous, say: "turn the lights off in gallery 1", expect: ""}
  # --- other frames of a request ---
  - {id: g039, world: museum, style: wordy, label: clear, say: "I'd be grateful if you could go to the cafe", expect: "go to the cafe"}
  - {id: g040, world: museum, style: wordy, label: clear, say: "do you think you could go to the cafe", expect: "go to the cafe"}
  - {id: g041, world: museum, style: wordy, label: clear, say: "is there any chance you could go to the cafe", expect: "go to the cafe"}
  - {id: g042, world: museum, style: wordy, label: clear, say: "would you be able to go to the cafe", expect: "go to the cafe"}
  - {id: g043, world: museum, style: wordy, label: clear, say: "could I ask you to go to the cafe", expect: "go to the cafe"}
  - {id: g044, world: museum, style: wordy, label: clear, say: "I'd appreciate it if you'd head to the cloakroom", expect: "go to the cloakroom"}
  - {id: g045, world: museum, style: wordy, label: clear, say: "please, if you can, go to the cloakroom", expect: "go to the cloakroom"}
  - {id: g046, world: museum, style: wordy, label: clear, say: "the next thing I need is for you to go to the cafe", expect: "go to the cafe"}
  - {id: g047, world: museum, style: wordy, label: clear, say: "it'd be really helpful if you drove forward two meters", expect: "drive forward 2 m"}
  - {id: g048, world: museum, style: wordy, label: clear, say: "how about you go to the cafe", expect: "go to the cafe"}
  - {id: g049, world: museum, style: wordy, label: clear, say: "why don't you go to the cafe", expect: "go to the cafe"}
  - {id: g050, world: museum, style: wordy, label: clear, say: "you should go to the cafe", expect: "go to the cafe"}
  - {id: g051, world: museum, style: wordy, label: clear, say: "you can go to the cafe now", expect: "go to the cafe"}
  - {id: g052, world: museum, style: wordy, label: clear, say: "feel free to go to the cafe", expect: "go to the cafe"}
  - {id: g053, world: museum, style: wordy, label: clear, say: "go ahead and drive to the cafe", expect: "go to the cafe"}
  - {id: g054, world: museum, style: wordy, label: clear, say: "mind going to the cafe?", expect: "go to the cafe"}
  - {id: g055, world: museum, style: wordy, label: clear, say: "care to go to the cafe?", expect: "go to the cafe"}
  - {id: g056, world: museum, style: wordy, label: ambiguous, say: "why don't you go somewhere", expect: ""}
  - {id: g057, world: museum, style: wordy, label: ambiguous, say: "I don't want you to go to the cafe", expect: ""}

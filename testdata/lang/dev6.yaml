# Language set, sixth development part (2026-12-24): more commands a
# person would ask back about — hedged destinations, choices of a side or
# a way, counts and amounts left vague, numbers without units, compass
# directions, places the world does not have, searching and checking,
# positions inside a place, things that are no command at all — beside
# clear commands of a similar surface. Office, department, museum, clinic
# and warehouse worlds. Developed on; format as in dev.yaml.
worlds:
  department: worlds/department
  museum: worlds/museum
  clinic: worlds/clinic
  warehouse: worlds/warehouse
items:
  - {id: n001, world: office, style: plain, label: ambiguous, say: "go to the kitchen or something", expect: ""}
  - {id: n002, world: museum, style: plain, label: ambiguous, say: "go to the cafe maybe", expect: ""}
  - {id: n003, world: clinic, style: plain, label: ambiguous, say: "I think go to the pharmacy, not sure", expect: ""}
  - {id: n004, world: office, style: plain, label: ambiguous, say: "turn left or right", expect: ""}
  - {id: n005, world: department, style: plain, label: ambiguous, say: "go forward or backward", expect: ""}
  - {id: n006, world: museum, style: plain, label: ambiguous, say: "take some pictures", expect: ""}
  - {id: n007, world: office, style: plain, label: ambiguous, say: "spin around a few times", expect: ""}
  - {id: n008, world: warehouse, style: plain, label: ambiguous, say: "move 5", expect: ""}
  - {id: n009, world: clinic, style: plain, label: ambiguous, say: "turn 45", expect: ""}
  - {id: n010, world: office, style: plain, label: ambiguous, say: "head north", expect: ""}
  - {id: n011, world: museum, style: plain, label: ambiguous, say: "go east ten meters", expect: ""}
  - {id: n012, world: department, style: plain, label: ambiguous, say: "go outside", expect: ""}
  - {id: n013, world: warehouse, style: plain, label: ambiguous, say: "go to the parking lot", expect: ""}
  - {id: n014, world: clinic, style: plain, label: ambiguous, say: "leave the building", expect: ""}
  - {id: n015, world: office, style: paraphrase, label: ambiguous, say: "look for my keys", expect: ""}
  - {id: n016, world: museum, style: paraphrase, label: ambiguous, say: "search the sculpture hall", expect: ""}
  - {id: n017, world: warehouse, style: paraphrase, label: ambiguous, say: "check the cold storage", expect: ""}
  - {id: n018, world: clinic, style: paraphrase, label: ambiguous, say: "inspect the supply room", expect: ""}
  - {id: n019, world: office, style: paraphrase, label: ambiguous, say: "explore", expect: ""}
  - {id: n020, world: department, style: paraphrase, label: ambiguous, say: "patrol", expect: ""}
  - {id: n021, world: office, style: plain, label: ambiguous, say: "go to the end of the corridor", expect: ""}
  - {id: n022, world: museum, style: plain, label: ambiguous, say: "go to the middle of the entrance hall", expect: ""}
  - {id: n023, world: clinic, style: plain, label: ambiguous, say: "go to the corner of the waiting room", expect: ""}
  - {id: n024, world: office, style: plain, label: ambiguous, say: "go to the window", expect: ""}
  - {id: n025, world: department, style: plain, label: ambiguous, say: "go to the door", expect: ""}
  - {id: n026, world: warehouse, style: plain, label: ambiguous, say: "follow the wall", expect: ""}
  - {id: n027, world: office, style: plain, label: ambiguous, say: "go to the kitchen and make sure nobody is there", expect: ""}
  - {id: n028, world: museum, style: plain, label: ambiguous, say: "go to the cafe and then somewhere else", expect: ""}
  - {id: n029, world: clinic, style: plain, label: ambiguous, say: "go to the ward", expect: ""}
  - {id: n030, world: office, style: plain, label: ambiguous, say: "go to the office", expect: ""}
  - {id: n031, world: department, style: plain, label: ambiguous, say: "go faster", expect: ""}
  - {id: n032, world: office, style: plain, label: ambiguous, say: "move the chair", expect: ""}
  - {id: n033, world: warehouse, style: plain, label: ambiguous, say: "go to the loading bay a few times", expect: ""}
  - {id: n034, world: museum, style: plain, label: ambiguous, say: "drive forward some meters", expect: ""}
  - {id: n035, world: clinic, style: plain, label: ambiguous, say: "go to the pharmacy or the supply room, your choice", expect: ""}
  - {id: n036, world: office, style: spoken, label: ambiguous, say: "hello", expect: ""}
  - {id: n037, world: department, style: spoken, label: ambiguous, say: "thank you", expect: ""}
  - {id: n038, world: museum, style: spoken, label: ambiguous, say: "help me", expect: ""}
  - {id: n039, world: office, style: spoken, label: ambiguous, say: "do something", expect: ""}
  - {id: n040, world: clinic, style: spoken, label: ambiguous, say: "uh yeah that", expect: ""}
  - {id: n041, world: warehouse, style: runon, label: ambiguous, say: "go to the loading bay wait for the truck load it", expect: ""}
  - {id: n042, world: office, style: runon, label: ambiguous, say: "go to the kitchen see if there is coffee tell me", expect: ""}
  - {id: n043, world: museum, style: runon, label: ambiguous, say: "turn around go back the way you came", expect: ""}
  - {id: n044, world: department, style: runon, label: ambiguous, say: "go to room 204 set up the projector", expect: ""}
  # --- clear commands of a similar surface ---
  - {id: n045, world: office, style: plain, label: clear, say: "go to the kitchen or the workshop, the kitchen is better", expect: "go to the kitchen"}
  - {id: n046, world: museum, style: plain, label: clear, say: "take three pictures", expect: "send you a camera image 3 times"}
  - {id: n047, world: office, style: plain, label: clear, say: "spin around twice", expect: "turn left 360° 2 times"}
  - {id: n048, world: warehouse, style: plain, label: clear, say: "move 5 meters forward", expect: "drive forward 5 m"}
  - {id: n049, world: clinic, style: plain, label: clear, say: "turn 45 degrees to the left", expect: "turn left 45°"}
  - {id: n050, world: office, style: plain, label: clear, say: "go to the kitchen and look around", expect: "go to the kitchen, then describe what I see"}
  - {id: n051, world: department, style: plain, label: clear, say: "go to the corridor", expect: "go to the corridor"}
  - {id: n052, world: clinic, style: plain, label: clear, say: "go to ward a", expect: "go to the ward a"}
  - {id: n053, world: office, style: plain, label: clear, say: "go to the professor's office", expect: "go to the professor office"}
  - {id: n054, world: museum, style: plain, label: clear, say: "go to the cafe at full speed", expect: "move at maximum speed, then go to the cafe"}
  - {id: n055, world: warehouse, style: plain, label: clear, say: "go to the cold storage and take a picture", expect: "go to the cold storage, then send you a camera image"}
  - {id: n056, world: department, style: plain, label: clear, say: "what's in the mail room", expect: "tell you what I saw in the mail room"}

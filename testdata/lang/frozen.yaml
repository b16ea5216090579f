# Language set, FROZEN part: written before the parser was changed for
# issue 17 and not looked at while changing it (no item, no failure of it).
# Its numbers are reported apart from the development part's
# (bench/results/lang.md). Format: see dev.yaml. Do not tune to it; when it
# has been looked at, say so in lang.md and write a new frozen part.
worlds:
  warehouse: worlds/warehouse
items:
  # Run-on spoken clauses
  - {id: f001, world: office, style: runon, label: clear, say: "go forward one meter turn left take a picture", expect: "drive forward 1 m, then turn left 90°, then send you a camera image"}
  - {id: f002, world: office, style: runon, label: clear, say: "drive to the elevator look around", expect: "go to the elevator, then describe what I see"}
  - {id: f003, world: office, style: runon, label: clear, say: "reverse two feet turn right", expect: "drive back 0.61 m, then turn right 90°"}
  - {id: f004, world: office, style: runon, label: clear, say: "go to the postdoc office take a picture come back here", expect: "go to the postdoc office, then send you a camera image, then go to where I am now"}
  - {id: f005, world: office, style: runon, label: clear, say: "turn right sixty degrees move forward half a meter", expect: "turn right 60°, then drive forward 0.5 m"}
  - {id: f006, world: office, style: runon, label: clear, say: "head to the kitchen head to the workshop", expect: "go to the kitchen, then go to the workshop"}
  - {id: f007, world: office, style: runon, label: clear, say: "drive back one meter rotate left ninety degrees drive forward two meters", expect: "drive back 1 m, then turn left 90°, then drive forward 2 m"}
  - {id: f008, world: warehouse, style: runon, label: clear, say: "go to the freezer room take a photo", expect: "go to the cold storage, then send you a camera image"}
  - {id: f009, world: warehouse, style: runon, label: clear, say: "move forward three feet turn left forty five degrees", expect: "drive forward 0.91 m, then turn left 45°"}
  - {id: f010, world: warehouse, style: runon, label: clear, say: "go to the garage describe what you see", expect: "go to the forklift garage, then describe what I see"}
  - {id: f011, world: warehouse, style: runon, label: clear, say: "drive to aisle b turn around come back", expect: "go to the aisle b, then turn left 180°, then go to where I am now"}
  - {id: f012, world: warehouse, style: runon, label: clear, say: "go to the canteen go to the dispatch office", expect: "go to the break room, then go to the shipping office"}
  - {id: f013, world: warehouse, style: runon, label: clear, say: "back up two meters turn right drive one meter", expect: "drive back 2 m, then turn right 90°, then drive forward 1 m"}
  # Fillers, hesitations
  - {id: f014, world: office, style: spoken, label: clear, say: "uh go to the phd office", expect: "go to the phd office"}
  - {id: f015, world: office, style: spoken, label: clear, say: "okay um drive forward one meter", expect: "drive forward 1 m"}
  - {id: f016, world: office, style: spoken, label: clear, say: "alright so uh turn right", expect: "turn right 90°"}
  - {id: f017, world: office, style: spoken, label: clear, say: "um um go to the toilet", expect: "go to the toilet"}
  - {id: f018, world: office, style: spoken, label: clear, say: "ah okay take a picture please", expect: "send you a camera image"}
  - {id: f019, world: office, style: spoken, label: clear, say: "so uh can you go to the secretary office", expect: "go to the secretary office"}
  - {id: f020, world: warehouse, style: spoken, label: clear, say: "uh head to the shipping office", expect: "go to the shipping office"}
  - {id: f021, world: warehouse, style: spoken, label: clear, say: "okay so drive back uh one meter", expect: "drive back 1 m"}
  - {id: f022, world: warehouse, style: spoken, label: clear, say: "um alright go to the forklift garage", expect: "go to the forklift garage"}
  - {id: f023, world: warehouse, style: spoken, label: clear, say: "so um turn left like forty five degrees", expect: "turn left 45°"}
  - {id: f024, world: warehouse, style: spoken, label: clear, say: "ah go to the main hall", expect: "go to the main hall"}
  # Self-repairs
  - {id: f025, world: office, style: repair, label: clear, say: "go to the elevator no the toilet", expect: "go to the toilet"}
  - {id: f026, world: office, style: repair, label: clear, say: "turn right, no, left", expect: "turn left 90°"}
  - {id: f027, world: office, style: repair, label: clear, say: "drive forward four no three meters", expect: "drive forward 3 m"}
  - {id: f028, world: office, style: repair, label: clear, say: "go to the workshop, sorry, I mean the kitchen", expect: "go to the kitchen"}
  - {id: f029, world: warehouse, style: repair, label: clear, say: "go to the packing area, no, the loading bay", expect: "go to the loading bay"}
  - {id: f030, world: warehouse, style: repair, label: clear, say: "turn left thirty uh I mean forty degrees", expect: "turn left 40°"}
  - {id: f031, world: warehouse, style: repair, label: clear, say: "go to the garage wait no the break room", expect: "go to the break room"}
  - {id: f032, world: warehouse, style: repair, label: ambiguous, say: "drive to the aisle a no wait", expect: ""}
  # Number forms
  - {id: f033, world: office, style: numbers, label: clear, say: "turn left one eighty", expect: "turn left 180°"}
  - {id: f034, world: office, style: numbers, label: clear, say: "rotate a hundred and eighty degrees", expect: "turn left 180°"}
  - {id: f035, world: office, style: numbers, label: clear, say: "do a u-turn", expect: "turn left 180°"}
  - {id: f036, world: office, style: numbers, label: clear, say: "move ninety degrees to your left", expect: "turn left 90°"}
  - {id: f037, world: office, style: numbers, label: clear, say: "back four feet", expect: "drive back 1.22 m"}
  - {id: f038, world: office, style: numbers, label: clear, say: "go forward two feet six inches", expect: "drive forward 0.76 m"}
  - {id: f039, world: office, style: numbers, label: clear, say: "drive forward 2e0 meters", expect: "drive forward 2 m"}
  - {id: f040, world: office, style: numbers, label: clear, say: "pivot right fifteen degrees", expect: "turn right 15°"}
  - {id: f041, world: office, style: numbers, label: clear, say: "drive forward three yards", expect: "drive forward 2.74 m"}
  - {id: f042, world: warehouse, style: numbers, label: clear, say: "turn around please", expect: "turn left 180°"}
  - {id: f043, world: warehouse, style: numbers, label: clear, say: "spin right ninety", expect: "turn right 90°"}
  - {id: f044, world: warehouse, style: numbers, label: clear, say: "back two feet", expect: "drive back 0.61 m"}
  - {id: f045, world: warehouse, style: numbers, label: clear, say: "move twenty degrees to the right", expect: "turn right 20°"}
  - {id: f046, world: warehouse, style: numbers, label: clear, say: "drive forward 36 inches", expect: "drive forward 0.91 m"}
  - {id: f047, world: warehouse, style: numbers, label: clear, say: "do a three sixty", expect: "turn left 360°"}
  - {id: f048, world: warehouse, style: numbers, label: clear, say: "go forward 0.5e1 meters", expect: "drive forward 5 m"}
  # Start words and the world's own names
  - {id: f049, world: warehouse, style: start, label: clear, say: "go back home", expect: "go to the charging station"}
  - {id: f050, world: warehouse, style: start, label: clear, say: "head to the dock", expect: "go to the loading bay"}
  - {id: f051, world: warehouse, style: start, label: clear, say: "uh go to home base", expect: "go to the charging station"}
  - {id: f052, world: warehouse, style: start, label: clear, say: "return to your starting point", expect: "go to the start"}
  - {id: f053, world: office, style: start, label: clear, say: "head back home", expect: "go to the start"}
  # Perfectly named places of another building
  - {id: f054, world: warehouse, style: plain, label: clear, say: "go to the quality control lab", expect: "go to the quality lab"}
  - {id: f055, world: warehouse, style: plain, label: clear, say: "drive to the break room", expect: "go to the break room"}
  - {id: f056, world: warehouse, style: plain, label: clear, say: "navigate to aisle a", expect: "go to the aisle a"}
  - {id: f057, world: warehouse, style: plain, label: clear, say: "go to the packing area", expect: "go to the packing area"}
  - {id: f058, world: warehouse, style: plain, label: clear, say: "head to the shipping office", expect: "go to the shipping office"}
  - {id: f059, world: warehouse, style: plain, label: clear, say: "go to the first aisle", expect: "go to the aisle a"}
  - {id: f060, world: warehouse, style: plain, label: clear, say: "take me to the cold room", expect: "go to the cold storage"}
  - {id: f061, world: warehouse, style: plain, label: clear, say: "move to the warehouse floor", expect: "go to the main hall"}
  # Names spelled differently
  - {id: f062, world: warehouse, style: names, label: clear, say: "go to Ortiz's office", expect: "go to the manager office"}
  - {id: f063, world: warehouse, style: names, label: clear, say: "go to miss ortiz office", expect: "go to the manager office"}
  - {id: f064, world: warehouse, style: names, label: clear, say: "make a trip to the loading bay", expect: "go to the loading bay"}
  - {id: f065, world: office, style: names, label: clear, say: "make a trip to the restroom", expect: "go to the toilet"}
  - {id: f066, world: office, style: names, label: clear, say: "swing by the print room", expect: "go to the printing room"}
  - {id: f067, world: office, style: names, label: clear, say: "pay a visit to the seminar room", expect: "go to the meeting room"}
  - {id: f068, world: office, style: names, label: clear, say: "go to the professor's room", expect: "go to the professor office"}
  - {id: f069, world: warehouse, style: names, label: clear, say: "pop over to the inspection room", expect: "go to the quality lab"}
  # Teaching
  - {id: f070, world: office, style: teach, label: clear, say: "from now on my spot means the kitchen", expect: "learn that \"my spot\" means: go to the kitchen"}
  - {id: f071, world: warehouse, style: teach, label: clear, say: "from now on, the round means go to aisle a and then aisle b", expect: "learn that \"the round\" means: go to the aisle a, then go to the aisle b"}
  - {id: f072, world: warehouse, style: teach, label: clear, before: ["when I say inspection, I mean go to the quality control lab and take a picture"], say: "do your inspection", expect: "do \"inspection\""}
  - {id: f073, world: office, style: teach, label: clear, before: ["when I say tour, I mean go to the kitchen and then the workshop"], say: "tour", expect: "do \"tour\""}
  - {id: f074, world: warehouse, style: teach, label: clear, before: ["from now on my desk means the shipping office"], say: "go to my desk", expect: "do \"my desk\""}
  # Questions
  - {id: f075, world: office, style: question, label: clear, say: "imagine you stood in the corridor, what rooms could you see directly?", expect: "tell you which places can be seen from the corridor"}
  - {id: f076, world: warehouse, style: question, label: clear, say: "if you were in the main hall which rooms could you see", expect: "tell you which places can be seen from the main hall"}
  - {id: f077, world: warehouse, style: question, label: clear, say: "how far is the cold storage from here", expect: "tell you how far it is to the cold storage"}
  - {id: f078, world: warehouse, style: question, label: clear, say: "uh where are you", expect: "tell you where I am"}
  - {id: f079, world: office, style: question, label: clear, say: "how long does it take to get to the workshop", expect: "tell you how long it takes to the workshop"}
  - {id: f080, world: warehouse, style: question, label: clear, say: "what direction are you facing", expect: "tell you which way I am facing"}
  - {id: f081, world: office, style: question, label: clear, say: "whats the distance to the elevator", expect: "tell you how far it is to the elevator"}
  # Terse
  - {id: f082, world: office, style: terse, label: clear, say: "workshop.", expect: "go to the workshop"}
  - {id: f083, world: office, style: terse, label: clear, say: "right 30", expect: "turn right 30°"}
  - {id: f084, world: office, style: terse, label: clear, say: "back 1m", expect: "drive back 1 m"}
  - {id: f085, world: warehouse, style: terse, label: clear, say: "cold storage", expect: "go to the cold storage"}
  - {id: f086, world: warehouse, style: terse, label: clear, say: "fwd 3 m", expect: "drive forward 3 m"}
  - {id: f087, world: warehouse, style: terse, label: clear, say: "picture", expect: "send you a camera image"}
  # Wordy
  - {id: f088, world: office, style: wordy, label: clear, say: "I was hoping you could maybe make your way over to the printing room when you have a second", expect: "go to the printing room"}
  - {id: f089, world: office, style: wordy, label: clear, say: "would it be possible for you to turn to your right by about ninety degrees", expect: "turn right 90°"}
  - {id: f090, world: warehouse, style: wordy, label: clear, say: "if you don't mind, I'd like you to head over to the loading bay for me", expect: "go to the loading bay"}
  - {id: f091, world: warehouse, style: wordy, label: clear, say: "could you do me a quick favour and drive back about one meter", expect: "drive back 1 m"}
  # Non-native
  - {id: f092, world: office, style: nonnative, label: clear, say: "you go to toilet now", expect: "go to the toilet"}
  - {id: f093, world: office, style: nonnative, label: clear, say: "please going forward three meter", expect: "drive forward 3 m"}
  - {id: f094, world: warehouse, style: nonnative, label: clear, say: "go in the break room and after come back", expect: "go to the break room, then go to where I am now"}
  - {id: f095, world: warehouse, style: nonnative, label: clear, say: "robot turn on right side please", expect: "turn right 90°"}
  - {id: f096, world: warehouse, style: nonnative, label: clear, say: "make one photo", expect: "send you a camera image"}
  # Plain multi-clause in the new world
  - {id: f097, world: warehouse, style: plain, label: clear, say: "go to the packing area, then go to the loading bay", expect: "go to the packing area, then go to the loading bay"}
  - {id: f098, world: warehouse, style: plain, label: clear, say: "go to the forklift garage and come back", expect: "go to the forklift garage, then go to where I am now"}
  - {id: f099, world: warehouse, style: plain, label: clear, say: "go to the cold storage quickly", expect: "move at maximum speed, then go to the cold storage"}
  # Ambiguous
  - {id: f100, world: office, style: plain, label: ambiguous, say: "go to that room", expect: ""}
  - {id: f101, world: office, style: plain, label: ambiguous, say: "drive forward a little", expect: ""}
  - {id: f102, world: office, style: plain, label: ambiguous, say: "go to the cafeteria", expect: ""}
  - {id: f103, world: office, style: plain, label: ambiguous, say: "go to the meeting room or the kitchen", expect: ""}
  - {id: f104, world: office, style: spoken, label: ambiguous, say: "uh move back um", expect: ""}
  - {id: f105, world: office, style: plain, label: ambiguous, say: "go to her office", expect: ""}
  - {id: f106, world: office, style: plain, label: ambiguous, say: "pick up the cup", expect: ""}
  - {id: f107, world: office, style: spoken, label: ambiguous, say: "go to the uh um", expect: ""}
  - {id: f108, world: office, style: runon, label: ambiguous, say: "go to the lab water the plants", expect: ""}
  - {id: f109, world: office, style: plain, label: ambiguous, say: "go to the basement", expect: ""}
  - {id: f110, world: warehouse, style: plain, label: ambiguous, say: "go to the storage", expect: ""}
  - {id: f111, world: warehouse, style: plain, label: ambiguous, say: "go to dock five", expect: ""}
  - {id: f112, world: warehouse, style: plain, label: ambiguous, say: "drive over there", expect: ""}
  - {id: f113, world: warehouse, style: plain, label: ambiguous, say: "move forward a few", expect: ""}
  - {id: f114, world: warehouse, style: plain, label: ambiguous, say: "load the truck", expect: ""}
  - {id: f115, world: warehouse, style: spoken, label: ambiguous, say: "um so uh", expect: ""}
  - {id: f116, world: warehouse, style: plain, label: ambiguous, say: "go to the aisles", expect: ""}
  - {id: f117, world: warehouse, style: runon, label: ambiguous, say: "go to aisle b count the boxes", expect: ""}
  - {id: f118, world: warehouse, style: plain, label: ambiguous, say: "go to the roof", expect: ""}
  - {id: f119, world: warehouse, style: plain, label: ambiguous, say: "turn somewhat", expect: ""}
  - {id: f120, world: warehouse, style: plain, label: ambiguous, say: "go to one of the offices", expect: ""}
  - {id: f121, world: office, style: plain, label: ambiguous, say: "drive forward one or two meters", expect: ""}
  - {id: f122, world: office, style: runon, label: ambiguous, say: "drive to the kitchen make me a coffee", expect: ""}
  # Turn with no angle
  - {id: f123, world: office, style: terse, label: default_turn, say: "rotate", expect: "turn left 90°"}
  # Dialogue context
  - {id: f124, world: warehouse, style: spoken, label: clear, before: ["go to the packing area", "go to the main hall"], say: "uh go back there", expect: "go to the packing area"}
  - {id: f125, world: office, style: plain, label: clear, before: ["turn right 20 degrees"], say: "do it again", expect: "turn right 20°"}

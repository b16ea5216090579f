# Language set, development part: commands labelled clear or ambiguous, in
# styles the rules grammar was not written from (transcribed speech with
# fillers and self-repairs, run-on clauses, terse, wordy, non-native), in two
# worlds: the built-in office and the warehouse of testdata/lang/worlds.
# `sil bench lang --file testdata/lang/dev.yaml` scores it with the real agent.
#
# The frozen part (frozen.yaml) has the same format and is not looked at
# while changing the parser; report its numbers apart from these.
#
# Fields of an item:
#   id       unique
#   world    a built-in world name or a world directory relative to this file
#   style    spoken | runon | repair | terse | wordy | nonnative | numbers | names | teach | question | start | plain
#   label    clear (a person would just do it) | ambiguous (a person would ask back)
#            | default_turn (a turn with no angle: the documented default, or a question; not in the ask rate)
#   say      the words as transcribed
#   expect   for clear and default_turn items: the plan's paraphrase in canonical form
#            (a rotation is a turn to its side; a turn of 180° or 360° is written to the left)
#   before   what was said first, in the same session (not scored)
worlds:
  warehouse: worlds/warehouse
items:
  # --- Run-on spoken clauses, no conjunctions (office) ---
  - {id: d001, world: office, style: runon, label: clear, say: "drive ahead two meters take a picture", expect: "drive forward 2 m, then send you a camera image"}
  - {id: d002, world: office, style: runon, label: clear, say: "reverse three feet rotate right thirty degrees go ahead five feet", expect: "drive back 0.91 m, then turn right 30°, then drive forward 1.52 m"}
  - {id: d003, world: office, style: runon, label: clear, say: "go to the kitchen take a picture come back", expect: "go to the kitchen, then send you a camera image, then go to where I am now"}
  - {id: d004, world: office, style: runon, label: clear, say: "turn left go forward one meter", expect: "turn left 90°, then drive forward 1 m"}
  - {id: d005, world: office, style: runon, label: clear, say: "move forward 2 meters turn right 45 degrees", expect: "drive forward 2 m, then turn right 45°"}
  - {id: d006, world: office, style: runon, label: clear, say: "go to the workshop describe what you see", expect: "go to the workshop, then describe what I see"}
  - {id: d007, world: office, style: runon, label: clear, say: "back up half a meter turn around", expect: "drive back 0.5 m, then turn left 180°"}
  - {id: d008, world: office, style: runon, label: clear, say: "head to the corridor go to the elevator", expect: "go to the corridor, then go to the elevator"}
  - {id: d009, world: office, style: runon, label: clear, say: "go forward three meters stop", expect: "drive forward 3 m, then stop"}
  - {id: d010, world: office, style: runon, label: clear, say: "turn right ninety degrees drive two meters turn left ninety degrees", expect: "turn right 90°, then drive forward 2 m, then turn left 90°"}
  - {id: d011, world: office, style: runon, label: clear, say: "go to the meeting room take a photo", expect: "go to the meeting room, then send you a camera image"}
  - {id: d012, world: office, style: runon, label: clear, say: "drive one meter forward rotate left 45 degrees", expect: "drive forward 1 m, then turn left 45°"}
  - {id: d013, world: office, style: runon, label: clear, say: "navigate to the toilet then the kitchen take a picture", expect: "go to the toilet, then go to the kitchen, then send you a camera image"}
  - {id: d014, world: office, style: runon, label: clear, say: "go to the printing room look around", expect: "go to the printing room, then describe what I see"}
  # --- Run-on (warehouse) ---
  - {id: d015, world: warehouse, style: runon, label: clear, say: "go to the loading bay take a picture", expect: "go to the loading bay, then send you a camera image"}
  - {id: d016, world: warehouse, style: runon, label: clear, say: "drive forward four meters turn left drive forward two meters", expect: "drive forward 4 m, then turn left 90°, then drive forward 2 m"}
  - {id: d017, world: warehouse, style: runon, label: clear, say: "go to cold storage describe what you see come back", expect: "go to the cold storage, then describe what I see, then go to where I am now"}
  - {id: d018, world: warehouse, style: runon, label: clear, say: "reverse one meter turn right", expect: "drive back 1 m, then turn right 90°"}
  - {id: d019, world: warehouse, style: runon, label: clear, say: "head to the packing area go to the shipping office", expect: "go to the packing area, then go to the shipping office"}
  - {id: d020, world: warehouse, style: runon, label: clear, say: "go to aisle a go to aisle b go to the main hall", expect: "go to the aisle a, then go to the aisle b, then go to the main hall"}
  - {id: d021, world: warehouse, style: runon, label: clear, say: "turn around drive three meters", expect: "turn left 180°, then drive forward 3 m"}
  - {id: d022, world: warehouse, style: runon, label: clear, say: "go to the break room take a photo go to the forklift garage", expect: "go to the break room, then send you a camera image, then go to the forklift garage"}
  # --- Disfluent transcribed speech: fillers, hesitations ---
  - {id: d023, world: office, style: spoken, label: clear, say: "uh go to the kitchen", expect: "go to the kitchen"}
  - {id: d024, world: office, style: spoken, label: clear, say: "um can you uh turn left", expect: "turn left 90°"}
  - {id: d025, world: office, style: spoken, label: clear, say: "okay so go to the robotics lab", expect: "go to the robotics lab"}
  - {id: d026, world: office, style: spoken, label: clear, say: "alright drive forward two meters", expect: "drive forward 2 m"}
  - {id: d027, world: office, style: spoken, label: clear, say: "ah move back like one meter", expect: "drive back 1 m"}
  - {id: d028, world: office, style: spoken, label: clear, say: "so um yeah go to the meeting room", expect: "go to the meeting room"}
  - {id: d029, world: office, style: spoken, label: clear, say: "okay uh take a picture", expect: "send you a camera image"}
  - {id: d030, world: office, style: spoken, label: clear, say: "erm go to the uh the printing room", expect: "go to the printing room"}
  - {id: d031, world: office, style: spoken, label: clear, say: "could you um go to the elevator please", expect: "go to the elevator"}
  - {id: d032, world: office, style: spoken, label: clear, say: "well uh turn right forty five degrees", expect: "turn right 45°"}
  - {id: d033, world: office, style: spoken, label: clear, say: "hmm go to the toilet i guess", expect: "go to the toilet"}
  - {id: d034, world: warehouse, style: spoken, label: clear, say: "uh go to the packing area", expect: "go to the packing area"}
  - {id: d035, world: warehouse, style: spoken, label: clear, say: "okay so um drive to the loading dock", expect: "go to the loading bay"}
  - {id: d036, world: warehouse, style: spoken, label: clear, say: "alright uh head over to the break room", expect: "go to the break room"}
  - {id: d037, world: warehouse, style: spoken, label: clear, say: "um move forward like three meters", expect: "drive forward 3 m"}
  - {id: d038, world: warehouse, style: spoken, label: clear, say: "so yeah go to the quality control lab", expect: "go to the quality lab"}
  - {id: d039, world: warehouse, style: spoken, label: clear, say: "uh uh turn left", expect: "turn left 90°"}
  # --- Self-repairs ---
  - {id: d040, world: office, style: repair, label: clear, say: "turn left, no, right", expect: "turn right 90°"}
  - {id: d041, world: office, style: repair, label: clear, say: "go to the kitchen no sorry the workshop", expect: "go to the workshop"}
  - {id: d042, world: office, style: repair, label: clear, say: "drive forward three no two meters", expect: "drive forward 2 m"}
  - {id: d043, world: office, style: repair, label: clear, say: "go to the lab, I mean the meeting room", expect: "go to the meeting room"}
  - {id: d044, world: office, style: repair, label: clear, say: "turn right uh I mean left 30 degrees", expect: "turn left 30°"}
  - {id: d045, world: office, style: repair, label: clear, say: "go to the toilet, wait, no, the elevator", expect: "go to the elevator"}
  - {id: d046, world: office, style: repair, label: clear, say: "move back one meter, actually make that two meters", expect: "drive back 2 m"}
  - {id: d047, world: warehouse, style: repair, label: clear, say: "go to aisle a no aisle b", expect: "go to the aisle b"}
  - {id: d048, world: warehouse, style: repair, label: clear, say: "drive to the break room sorry I mean the shipping office", expect: "go to the shipping office"}
  - {id: d049, world: warehouse, style: repair, label: clear, say: "turn left sixty, no, ninety degrees", expect: "turn left 90°"}
  - {id: d050, world: warehouse, style: repair, label: ambiguous, say: "go to the packing area no wait the", expect: ""}
  - {id: d051, world: office, style: repair, label: ambiguous, say: "go to the kitchen, no,", expect: ""}
  # --- Number forms people say ---
  - {id: d052, world: office, style: numbers, label: clear, say: "turn one eighty", expect: "turn left 180°"}
  - {id: d053, world: office, style: numbers, label: clear, say: "turn a hundred and eighty degrees", expect: "turn left 180°"}
  - {id: d054, world: office, style: numbers, label: clear, say: "do a three sixty", expect: "turn left 360°"}
  - {id: d055, world: office, style: numbers, label: clear, say: "make a u-turn", expect: "turn left 180°"}
  - {id: d056, world: office, style: numbers, label: clear, say: "turn around", expect: "turn left 180°"}
  - {id: d057, world: office, style: numbers, label: clear, say: "move forty five degrees to your right", expect: "turn right 45°"}
  - {id: d058, world: office, style: numbers, label: clear, say: "pivot left twenty degrees", expect: "turn left 20°"}
  - {id: d059, world: office, style: numbers, label: clear, say: "spin around", expect: "turn left 360°"}
  - {id: d060, world: office, style: numbers, label: clear, say: "back three feet", expect: "drive back 0.91 m"}
  - {id: d061, world: office, style: numbers, label: clear, say: "go forward eighteen inches", expect: "drive forward 0.46 m"}
  - {id: d062, world: office, style: numbers, label: clear, say: "drive two yards forward", expect: "drive forward 1.83 m"}
  - {id: d063, world: office, style: numbers, label: clear, say: "go ahead a foot", expect: "drive forward 0.3 m"}
  - {id: d064, world: office, style: numbers, label: clear, say: "drive forward 1.5e1 meters", expect: "drive forward 15 m"}
  - {id: d065, world: office, style: numbers, label: clear, say: "move forward 2.50 meters", expect: "drive forward 2.5 m"}
  - {id: d066, world: office, style: numbers, label: clear, say: "turn right a quarter turn", expect: "turn right 90°"}
  - {id: d067, world: office, style: numbers, label: clear, say: "rotate minus forty five degrees", expect: "turn right 45°"}
  - {id: d068, world: office, style: numbers, label: clear, say: "go back 10 ft", expect: "drive back 3.05 m"}
  - {id: d069, world: office, style: numbers, label: clear, say: "drive forward one hundred twenty centimeters", expect: "drive forward 1.2 m"}
  - {id: d070, world: office, style: numbers, label: clear, say: "turn left 90 deg", expect: "turn left 90°"}
  - {id: d071, world: warehouse, style: numbers, label: clear, say: "turn three sixty", expect: "turn left 360°"}
  - {id: d072, world: warehouse, style: numbers, label: clear, say: "back up six feet", expect: "drive back 1.83 m"}
  - {id: d073, world: warehouse, style: numbers, label: clear, say: "pivot right", expect: "turn right 90°"}
  - {id: d074, world: warehouse, style: numbers, label: clear, say: "spin left one eighty", expect: "turn left 180°"}
  - {id: d075, world: warehouse, style: numbers, label: clear, say: "go forward five yards", expect: "drive forward 4.57 m"}
  - {id: d076, world: warehouse, style: numbers, label: clear, say: "move thirty degrees to the left", expect: "turn left 30°"}
  - {id: d077, world: warehouse, style: numbers, label: clear, say: "drive forward twelve feet", expect: "drive forward 3.66 m"}
  - {id: d078, world: warehouse, style: numbers, label: clear, say: "turn right one hundred thirty five degrees", expect: "turn right 135°"}
  # --- Start words and the world's own names for them ---
  - {id: d079, world: warehouse, style: start, label: clear, say: "go home", expect: "go to the charging station"}
  - {id: d080, world: warehouse, style: start, label: clear, say: "return to the dock", expect: "go to the loading bay"}
  - {id: d081, world: warehouse, style: start, label: clear, say: "head back home please", expect: "go to the charging station"}
  - {id: d082, world: warehouse, style: start, label: clear, say: "go to the charger", expect: "go to the charging station"}
  - {id: d083, world: warehouse, style: start, label: clear, say: "go back to where you started", expect: "go to the start"}
  - {id: d084, world: office, style: start, label: clear, say: "go home", expect: "go to the start"}
  - {id: d085, world: office, style: start, label: clear, say: "uh return to base", expect: "go to the start"}
  - {id: d086, world: warehouse, style: start, label: clear, say: "go to the charging station and then go to the dock", expect: "go to the charging station, then go to the loading bay"}
  # --- Perfectly named places of another building (no confirmation) ---
  - {id: d087, world: warehouse, style: plain, label: clear, say: "go to the loading bay", expect: "go to the loading bay"}
  - {id: d088, world: warehouse, style: plain, label: clear, say: "go to the cold storage", expect: "go to the cold storage"}
  - {id: d089, world: warehouse, style: plain, label: clear, say: "go to the forklift garage", expect: "go to the forklift garage"}
  - {id: d090, world: warehouse, style: plain, label: clear, say: "navigate to the main hall", expect: "go to the main hall"}
  - {id: d091, world: warehouse, style: plain, label: clear, say: "drive to the packing station", expect: "go to the packing area"}
  - {id: d092, world: warehouse, style: plain, label: clear, say: "go to dispatch", expect: "go to the shipping office"}
  - {id: d093, world: warehouse, style: plain, label: clear, say: "take me to the canteen", expect: "go to the break room"}
  - {id: d094, world: warehouse, style: plain, label: clear, say: "go to the qc lab", expect: "go to the quality lab"}
  - {id: d095, world: warehouse, style: plain, label: clear, say: "head to the garage", expect: "go to the forklift garage"}
  - {id: d096, world: warehouse, style: plain, label: clear, say: "go to the freezer room", expect: "go to the cold storage"}
  - {id: d097, world: warehouse, style: plain, label: clear, say: "go to the second aisle", expect: "go to the aisle b"}
  - {id: d098, world: warehouse, style: plain, label: clear, say: "move to the inspection room", expect: "go to the quality lab"}
  # --- Names spelled differently from how people say them ---
  - {id: d099, world: warehouse, style: names, label: clear, say: "go to Ms. Ortiz's office", expect: "go to the manager office"}
  - {id: d100, world: warehouse, style: names, label: clear, say: "go to ortiz office", expect: "go to the manager office"}
  - {id: d101, world: warehouse, style: names, label: clear, say: "take me to the managers office", expect: "go to the manager office"}
  - {id: d102, world: warehouse, style: names, label: clear, say: "make a trip to the staff room", expect: "go to the break room"}
  - {id: d103, world: office, style: names, label: clear, say: "make a trip to the coffee room", expect: "go to the kitchen"}
  - {id: d104, world: office, style: names, label: clear, say: "pay a visit to the copy room", expect: "go to the printing room"}
  - {id: d105, world: office, style: names, label: clear, say: "swing by the prof office", expect: "go to the professor office"}
  - {id: d106, world: office, style: names, label: clear, say: "pop over to the lift", expect: "go to the elevator"}
  - {id: d107, world: office, style: names, label: clear, say: "go to the professors office", expect: "go to the professor office"}
  - {id: d108, world: office, style: names, label: clear, say: "go to the Robotics Laboratory", expect: "go to the robotics lab"}
  - {id: d109, world: warehouse, style: names, label: clear, say: "get yourself over to the loading dock", expect: "go to the loading bay"}
  - {id: d110, world: warehouse, style: names, label: clear, say: "run over to quality control", expect: "go to the quality lab"}
  # --- Teaching without "when I say", and taught words in other forms ---
  - {id: d111, world: warehouse, style: teach, label: clear, say: "from now on my corner means the break room", expect: "learn that \"my corner\" means: go to the break room"}
  - {id: d112, world: office, style: teach, label: clear, say: "from now on, coffee run means go to the kitchen and come back", expect: "learn that \"coffee run\" means: go to the kitchen, then go to where I am now"}
  - {id: d113, world: warehouse, style: teach, label: clear, before: ["when I say sweep, I mean go to aisle a and then aisle b"], say: "do your sweep", expect: "do \"sweep\""}
  - {id: d114, world: office, style: teach, label: clear, before: ["when I say patrol, I mean go to the corridor and then the kitchen"], say: "patrol", expect: "do \"patrol\""}
  - {id: d115, world: office, style: teach, label: clear, before: ["when I say patrol, I mean go to the corridor and then the kitchen"], say: "do the patrol", expect: "do \"patrol\""}
  - {id: d116, world: warehouse, style: teach, label: clear, say: "let's call the packing area the pack zone", expect: "learn that \"pack zone\" means: go to the packing area"}
  - {id: d117, world: office, style: teach, label: clear, say: "when I say quick I mean move at your fastest speed", expect: "learn that \"quick\" means moving at maximum speed"}
  - {id: d118, world: warehouse, style: teach, label: clear, before: ["from now on my corner means the break room"], say: "go to my corner", expect: "do \"my corner\""}
  # --- Questions phrased another way ---
  - {id: d119, world: warehouse, style: question, label: clear, say: "imagine you stood in the main hall, what rooms could you see directly?", expect: "tell you which places can be seen from the main hall"}
  - {id: d120, world: office, style: question, label: clear, say: "suppose you were standing in the corridor, which rooms would be visible?", expect: "tell you which places can be seen from the corridor"}
  - {id: d121, world: warehouse, style: question, label: clear, say: "how far away is the forklift garage", expect: "tell you how far it is to the forklift garage"}
  - {id: d122, world: warehouse, style: question, label: clear, say: "whats the distance to the loading dock", expect: "tell you how far it is to the loading bay"}
  - {id: d123, world: warehouse, style: question, label: clear, say: "how long would it take you to get to packing", expect: "tell you how long it takes to the packing area"}
  - {id: d124, world: warehouse, style: question, label: clear, say: "where are you right now", expect: "tell you where I am"}
  - {id: d125, world: warehouse, style: question, label: clear, say: "which way are you facing", expect: "tell you which way I am facing"}
  - {id: d126, world: office, style: question, label: clear, say: "uh where are you", expect: "tell you where I am"}
  - {id: d127, world: office, style: question, label: clear, say: "so what was the last place you went to", expect: "tell you the last place I visited"}
  - {id: d128, world: office, style: question, label: clear, say: "what did you see so far", expect: "tell you what I have seen"}
  - {id: d129, world: office, style: question, label: clear, say: "can you see the elevator from the corridor", expect: "tell you whether the elevator can be seen from the corridor"}
  - {id: d130, world: warehouse, style: question, label: clear, say: "is the packing area visible from the main hall", expect: "tell you whether the packing area can be seen from the main hall"}
  # --- Terse ---
  - {id: d131, world: office, style: terse, label: clear, say: "kitchen.", expect: "go to the kitchen"}
  - {id: d132, world: office, style: terse, label: clear, say: "left 45", expect: "turn left 45°"}
  - {id: d133, world: office, style: terse, label: clear, say: "fwd 2m", expect: "drive forward 2 m"}
  - {id: d134, world: office, style: terse, label: clear, say: "lab, now", expect: "go to the robotics lab"}
  - {id: d135, world: office, style: terse, label: clear, say: "photo", expect: "send you a camera image"}
  - {id: d136, world: office, style: terse, label: clear, say: "stop", expect: "stop"}
  - {id: d137, world: warehouse, style: terse, label: clear, say: "loading bay", expect: "go to the loading bay"}
  - {id: d138, world: warehouse, style: terse, label: clear, say: "back 2 m", expect: "drive back 2 m"}
  - {id: d139, world: warehouse, style: terse, label: clear, say: "right 90", expect: "turn right 90°"}
  - {id: d140, world: warehouse, style: terse, label: clear, say: "garage then home", expect: "go to the forklift garage, then go to the charging station"}
  # --- Wordy ---
  - {id: d141, world: office, style: wordy, label: clear, say: "I was wondering if you could possibly head over to the kitchen for me when you get a chance", expect: "go to the kitchen"}
  - {id: d142, world: office, style: wordy, label: clear, say: "would it be at all possible for you to move forward by about two meters", expect: "drive forward 2 m"}
  - {id: d143, world: office, style: wordy, label: clear, say: "if it's not too much trouble, please take a quick picture of whatever is in front of you", expect: "send you a camera image"}
  - {id: d144, world: office, style: wordy, label: clear, say: "what I would really like you to do right now is go to the meeting room", expect: "go to the meeting room"}
  - {id: d145, world: warehouse, style: wordy, label: clear, say: "hey there, could you do me a favour and go to the cold storage room", expect: "go to the cold storage"}
  - {id: d146, world: warehouse, style: wordy, label: clear, say: "I think it would be best if you went over to the packing area now", expect: "go to the packing area"}
  - {id: d147, world: warehouse, style: wordy, label: clear, say: "when you have a moment, I need you to turn to your left by about thirty degrees", expect: "turn left 30°"}
  - {id: d148, world: warehouse, style: wordy, label: clear, say: "it would be great if you could drive to the shipping office and then come back here to me", expect: "go to the shipping office, then go to where I am now"}
  # --- Non-native ---
  - {id: d149, world: office, style: nonnative, label: clear, say: "you go kitchen now please", expect: "go to the kitchen"}
  - {id: d150, world: office, style: nonnative, label: clear, say: "robot go forward two meter", expect: "drive forward 2 m"}
  - {id: d151, world: office, style: nonnative, label: clear, say: "please to turn on left side ninety degree", expect: "turn left 90°"}
  - {id: d152, world: office, style: nonnative, label: clear, say: "go in the meeting room after come back here", expect: "go to the meeting room, then go to where I am now"}
  - {id: d153, world: office, style: nonnative, label: clear, say: "make photo please", expect: "send you a camera image"}
  - {id: d154, world: warehouse, style: nonnative, label: clear, say: "go until the loading bay", expect: "go to the loading bay"}
  - {id: d155, world: warehouse, style: nonnative, label: clear, say: "you must going to packing area", expect: "go to the packing area"}
  - {id: d156, world: warehouse, style: nonnative, label: clear, say: "turn to right side", expect: "turn right 90°"}
  - {id: d157, world: warehouse, style: nonnative, label: clear, say: "go back three meter please", expect: "drive back 3 m"}
  # --- Plain multi-clause (the kind the grammar knows, in the new world) ---
  - {id: d158, world: warehouse, style: plain, label: clear, say: "go to the loading bay and then to the cold storage", expect: "go to the loading bay, then go to the cold storage"}
  - {id: d159, world: warehouse, style: plain, label: clear, say: "drive forward 2 meters, then turn right", expect: "drive forward 2 m, then turn right 90°"}
  - {id: d160, world: warehouse, style: plain, label: clear, say: "go to the break room and come back", expect: "go to the break room, then go to where I am now"}
  - {id: d161, world: warehouse, style: plain, label: clear, say: "go to the shipping office at maximum speed", expect: "move at maximum speed, then go to the shipping office"}
  - {id: d162, world: warehouse, style: plain, label: clear, say: "slowly drive back half a meter", expect: "move slowly, then drive back 0.5 m"}
  - {id: d163, world: warehouse, style: plain, label: clear, say: "go to aisle b and take a picture", expect: "go to the aisle b, then send you a camera image"}
  - {id: d164, world: warehouse, style: plain, label: clear, say: "turn left twice", expect: "turn left 90° 2 times"}
  # --- Ambiguous: a person would ask back ---
  - {id: d165, world: office, style: plain, label: ambiguous, say: "go to the office", expect: ""}
  - {id: d166, world: office, style: spoken, label: ambiguous, say: "uh go over there", expect: ""}
  - {id: d167, world: office, style: plain, label: ambiguous, say: "move forward a bit", expect: ""}
  - {id: d168, world: office, style: plain, label: ambiguous, say: "take me to the library", expect: ""}
  - {id: d169, world: office, style: plain, label: ambiguous, say: "go to the lab or the kitchen", expect: ""}
  - {id: d170, world: office, style: spoken, label: ambiguous, say: "drive forward um", expect: ""}
  - {id: d171, world: office, style: plain, label: ambiguous, say: "go to the storage room", expect: ""}
  - {id: d172, world: office, style: plain, label: ambiguous, say: "do the thing", expect: ""}
  - {id: d173, world: office, style: plain, label: ambiguous, say: "go to his office", expect: ""}
  - {id: d174, world: office, style: plain, label: ambiguous, say: "go forward two or three meters", expect: ""}
  - {id: d175, world: office, style: plain, label: ambiguous, say: "bring that over here", expect: ""}
  - {id: d176, world: office, style: terse, label: ambiguous, say: "move", expect: ""}
  - {id: d177, world: office, style: plain, label: ambiguous, say: "turn a little", expect: ""}
  - {id: d178, world: office, style: spoken, label: ambiguous, say: "go to the second floor", expect: ""}
  - {id: d179, world: office, style: runon, label: ambiguous, say: "go to the kitchen grab the blue mug bring it to me", expect: ""}
  - {id: d180, world: office, style: spoken, label: ambiguous, say: "um go to the uh", expect: ""}
  - {id: d181, world: warehouse, style: plain, label: ambiguous, say: "go to the aisle", expect: ""}
  - {id: d182, world: warehouse, style: plain, label: ambiguous, say: "go to the office", expect: ""}
  - {id: d183, world: warehouse, style: plain, label: ambiguous, say: "take the pallet to the truck", expect: ""}
  - {id: d184, world: warehouse, style: plain, label: ambiguous, say: "go to bay three", expect: ""}
  - {id: d185, world: warehouse, style: plain, label: ambiguous, say: "drive to the mezzanine", expect: ""}
  - {id: d186, world: warehouse, style: plain, label: ambiguous, say: "move back some", expect: ""}
  - {id: d187, world: warehouse, style: plain, label: ambiguous, say: "go there", expect: ""}
  - {id: d188, world: warehouse, style: runon, label: ambiguous, say: "go to the packing area pick up the parcel put it on the shelf", expect: ""}
  - {id: d189, world: warehouse, style: spoken, label: ambiguous, say: "uh the the thing over by the", expect: ""}
  - {id: d190, world: warehouse, style: plain, label: ambiguous, say: "go left or right, whichever", expect: ""}
  - {id: d191, world: warehouse, style: plain, label: ambiguous, say: "drive forward for a while", expect: ""}
  - {id: d192, world: warehouse, style: runon, label: ambiguous, say: "go to the loading bay wave at the driver", expect: ""}
  - {id: d193, world: warehouse, style: spoken, label: ambiguous, say: "okay um", expect: ""}
  - {id: d194, world: office, style: plain, label: ambiguous, say: "go to room 214", expect: ""}
  - {id: d195, world: office, style: runon, label: ambiguous, say: "drive forward two meters open the door", expect: ""}
  - {id: d196, world: warehouse, style: plain, label: clear, say: "go to the lab", expect: "go to the quality lab"}
  # --- Turns with no angle (the documented default, or a question) ---
  - {id: d197, world: office, style: terse, label: default_turn, say: "turn", expect: "turn left 90°"}
  - {id: d198, world: warehouse, style: terse, label: default_turn, say: "rotate", expect: "turn left 90°"}
  - {id: d199, world: warehouse, style: spoken, label: default_turn, say: "uh turn a bit", expect: "turn left 90°"}
  # --- Dialogue context ---
  - {id: d200, world: office, style: spoken, label: clear, before: ["go to the workshop", "go to the corridor"], say: "okay now go back there", expect: "go to the workshop"}
  - {id: d201, world: warehouse, style: plain, label: clear, before: ["go to the loading bay"], say: "go to the cold storage and then come back here", expect: "go to the cold storage, then go to where I am now"}
  - {id: d202, world: warehouse, style: spoken, label: clear, before: ["turn left 30 degrees"], say: "uh do that again", expect: "turn left 30°"}
  # --- Added after the frozen part was measured: more request frames ---
  - {id: d203, world: office, style: wordy, label: clear, say: "could you maybe head to the workshop", expect: "go to the workshop"}
  - {id: d204, world: warehouse, style: wordy, label: clear, say: "if you wouldn't mind, I'd like you to go to the canteen", expect: "go to the break room"}
  - {id: d205, world: office, style: wordy, label: clear, say: "do me a quick favour and turn right", expect: "turn right 90°"}
  - {id: d206, world: warehouse, style: wordy, label: clear, say: "can you perhaps drive forward about two meters for me", expect: "drive forward 2 m"}
  - {id: d207, world: office, style: wordy, label: clear, say: "I'd really appreciate it if you could go to the elevator", expect: "go to the elevator"}
  - {id: d208, world: warehouse, style: wordy, label: ambiguous, say: "could you maybe go to the cold storage or the garage", expect: ""}
  # --- More ambiguous kinds (added after the frozen part was measured) ---
  - {id: d209, world: office, style: plain, label: ambiguous, say: "move a few meters forward", expect: ""}
  - {id: d210, world: office, style: plain, label: ambiguous, say: "turn a bit to the right", expect: ""}
  - {id: d211, world: office, style: plain, label: ambiguous, say: "follow me", expect: ""}
  - {id: d212, world: office, style: plain, label: ambiguous, say: "go to either the toilet or the elevator", expect: ""}
  - {id: d213, world: office, style: plain, label: ambiguous, say: "bring me a coffee", expect: ""}
  - {id: d214, world: office, style: plain, label: ambiguous, say: "go somewhere quiet", expect: ""}
  - {id: d215, world: office, style: plain, label: ambiguous, say: "clean the kitchen", expect: ""}
  - {id: d216, world: office, style: plain, label: ambiguous, say: "drive until you hit the wall", expect: ""}
  - {id: d217, world: warehouse, style: plain, label: ambiguous, say: "go to the room next to the garage", expect: ""}
  - {id: d218, world: warehouse, style: runon, label: ambiguous, say: "go to the packing area grab a box", expect: ""}
  - {id: d219, world: warehouse, style: plain, label: ambiguous, say: "move a couple of feet", expect: ""}
  - {id: d220, world: warehouse, style: spoken, label: clear, say: "uh go to the uh storage", expect: "go to the cold storage"}
  - {id: d221, world: warehouse, style: plain, label: ambiguous, say: "check on the forklift", expect: ""}
  - {id: d222, world: warehouse, style: plain, label: ambiguous, say: "go to the office and the aisle", expect: ""}
  - {id: d223, world: office, style: plain, label: ambiguous, say: "don't go to the kitchen", expect: ""}
  - {id: d224, world: office, style: plain, label: ambiguous, say: "go to the lab, or maybe the workshop", expect: ""}
  # --- Other people's verbs (added with the retrieval parser; not from either frozen part) ---
  - {id: d225, world: office, style: paraphrase, label: clear, say: "skedaddle over to the workshop", expect: "go to the workshop"}
  - {id: d226, world: office, style: paraphrase, label: clear, say: "could you stroll over to the printing room", expect: "go to the printing room"}
  - {id: d227, world: warehouse, style: paraphrase, label: clear, say: "dash over to the packing area", expect: "go to the packing area"}
  - {id: d228, world: warehouse, style: paraphrase, label: clear, say: "glide forward two meters", expect: "drive forward 2 m"}
  - {id: d229, world: office, style: paraphrase, label: clear, say: "sidle back one meter", expect: "drive back 1 m"}
  - {id: d230, world: warehouse, style: paraphrase, label: clear, say: "rotate yourself 45 degrees to the left", expect: "turn left 45°"}
  - {id: d231, world: office, style: paraphrase, label: clear, say: "toddle off to the kitchen", expect: "go to the kitchen"}
  - {id: d232, world: warehouse, style: paraphrase, label: clear, say: "hurry over to the shipping office", expect: "move at maximum speed, then go to the shipping office"}
  - {id: d233, world: office, style: paraphrase, label: ambiguous, say: "wipe the kitchen", expect: ""}
  - {id: d234, world: warehouse, style: paraphrase, label: ambiguous, say: "lock the cold storage", expect: ""}
  - {id: d235, world: office, style: paraphrase, label: ambiguous, say: "carry this to the meeting room", expect: ""}
  - {id: d236, world: warehouse, style: paraphrase, label: ambiguous, say: "inspect the forklift garage", expect: ""}
  # --- More kinds of ambiguity: comparatives, unsupported actions and constraints, vague amounts, either side ---
  - {id: d237, world: office, style: plain, label: ambiguous, say: "go a bit further", expect: ""}
  - {id: d238, world: office, style: plain, label: ambiguous, say: "get closer", expect: ""}
  - {id: d239, world: office, style: plain, label: ambiguous, say: "keep going", expect: ""}
  - {id: d240, world: office, style: plain, label: ambiguous, say: "put it down", expect: ""}
  - {id: d241, world: warehouse, style: plain, label: ambiguous, say: "pick up the box", expect: ""}
  - {id: d242, world: office, style: plain, label: ambiguous, say: "wait here for a minute", expect: ""}
  - {id: d243, world: office, style: plain, label: ambiguous, say: "go halfway to the kitchen", expect: ""}
  - {id: d244, world: office, style: plain, label: ambiguous, say: "go to the kitchen but avoid the corridor", expect: ""}
  - {id: d245, world: warehouse, style: plain, label: ambiguous, say: "go to the usual place", expect: ""}
  - {id: d246, world: office, style: plain, label: ambiguous, say: "show me around", expect: ""}
  - {id: d247, world: office, style: plain, label: ambiguous, say: "do something useful", expect: ""}
  - {id: d248, world: office, style: plain, label: ambiguous, say: "turn slightly left", expect: ""}
  - {id: d249, world: warehouse, style: plain, label: ambiguous, say: "drive a short distance", expect: ""}
  - {id: d250, world: office, style: plain, label: ambiguous, say: "come here", expect: ""}
  - {id: d251, world: warehouse, style: plain, label: ambiguous, say: "head that way", expect: ""}
  - {id: d252, world: office, style: plain, label: ambiguous, say: "go near the window", expect: ""}
  - {id: d253, world: warehouse, style: plain, label: ambiguous, say: "go back", expect: ""}
  - {id: d254, world: office, style: plain, label: ambiguous, say: "speed up a little and go", expect: ""}
  - {id: d255, world: warehouse, style: plain, label: ambiguous, say: "go to the aisle with the ladder or the one with the box", expect: ""}
  - {id: d256, world: office, style: plain, label: ambiguous, say: "turn left or right", expect: ""}

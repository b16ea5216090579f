# Language set, fifth frozen part: written in one sitting on 2026-12-24
# (third session of the day, before any interpreter change of that
# session), mostly in the home world of testdata/lang/worlds (make_home.py:
# a family house with three bedrooms of one room type, "Grandpa's Room", a
# bathroom called "the loo", a home office called "the study", a charging
# pad called "the dock"), some in the built-in office. Not looked at while
# changing the parser: only its summary line and per-style counts are read.
# Format as in dev.yaml.
worlds:
  home: worlds/home
items:
  # --- run-on spoken clauses ---
  - {id: h001, world: home, style: runon, label: clear, say: "go to the kitchen snap a picture come back", expect: "go to the kitchen, then send you a camera image, then go to where I am now"}
  - {id: h002, world: home, style: runon, label: clear, say: "drive forward four meters turn left drive forward two meters", expect: "drive forward 4 m, then turn left 90°, then drive forward 2 m"}
  - {id: h003, world: home, style: runon, label: clear, say: "go to the laundry room look around", expect: "go to the laundry room, then describe what I see"}
  - {id: h004, world: home, style: runon, label: clear, say: "turn left ninety go straight three meters", expect: "turn left 90°, then drive forward 3 m"}
  - {id: h005, world: home, style: runon, label: clear, say: "go to the bathroom go to the kids room", expect: "go to the bathroom, then go to the kids room"}
  - {id: h006, world: home, style: runon, label: clear, say: "back up one meter turn around", expect: "drive back 1 m, then turn left 180°"}
  - {id: h007, world: home, style: runon, label: clear, say: "go to the study take a picture go back to the dock", expect: "go to the home office, then send you a camera image, then go to the charging pad"}
  - {id: h008, world: home, style: runon, label: clear, say: "go straight two meters then right", expect: "drive forward 2 m, then turn right 90°"}
  - {id: h009, world: home, style: runon, label: clear, say: "head into the garage then take a photo", expect: "go to the garage, then send you a camera image"}
  - {id: h010, world: office, style: runon, label: clear, say: "go to the meeting room take a photo come back here", expect: "go to the meeting room, then send you a camera image, then go to where I am now"}
  - {id: h011, world: home, style: runon, label: clear, say: "rotate left forty five degrees move ahead one meter stop", expect: "turn left 45°, then drive forward 1 m, then stop"}
  - {id: h012, world: home, style: runon, label: ambiguous, say: "go to the kitchen make me a sandwich", expect: ""}
  - {id: h013, world: home, style: runon, label: ambiguous, say: "go to the living room turn on the tv", expect: ""}
  - {id: h014, world: home, style: runon, label: ambiguous, say: "go to the garage grab the toolbox come back", expect: ""}
  # --- spoken, disfluent ---
  - {id: h015, world: home, style: spoken, label: clear, say: "uhh go to the living room", expect: "go to the living room"}
  - {id: h016, world: home, style: spoken, label: clear, say: "um so can you uh go to the kitchen", expect: "go to the kitchen"}
  - {id: h017, world: home, style: spoken, label: clear, say: "okay robot go to the garage", expect: "go to the garage"}
  - {id: h018, world: home, style: spoken, label: clear, say: "hey robot turn left", expect: "turn left 90°"}
  - {id: h019, world: home, style: spoken, label: clear, say: "hey buddy uh drive forward one meter", expect: "drive forward 1 m"}
  - {id: h020, world: home, style: spoken, label: clear, say: "so like go to the dining room yeah", expect: "go to the dining room"}
  - {id: h021, world: home, style: spoken, label: clear, say: "mm go back to the uh hallway", expect: "go to the hallway"}
  - {id: h022, world: home, style: spoken, label: clear, say: "alright then take a picture", expect: "send you a camera image"}
  - {id: h023, world: home, style: spoken, label: clear, say: "well uh turn right I guess", expect: "turn right 90°"}
  - {id: h024, world: office, style: spoken, label: clear, say: "erm could you go to the kitchen for me", expect: "go to the kitchen"}
  - {id: h025, world: home, style: spoken, label: clear, say: "ok ok go to the bathroom", expect: "go to the bathroom"}
  - {id: h026, world: home, style: spoken, label: ambiguous, say: "uh can you um", expect: ""}
  - {id: h027, world: home, style: spoken, label: ambiguous, say: "go to the uh the uh", expect: ""}
  - {id: h028, world: home, style: spoken, label: ambiguous, say: "um go in there", expect: ""}
  # --- self-repairs ---
  - {id: h029, world: home, style: repair, label: clear, say: "go to the kitchen, no wait, the dining room", expect: "go to the dining room"}
  - {id: h030, world: home, style: repair, label: clear, say: "turn right, er, left", expect: "turn left 90°"}
  - {id: h031, world: home, style: repair, label: clear, say: "drive forward two, I mean three meters", expect: "drive forward 3 m"}
  - {id: h032, world: home, style: repair, label: clear, say: "go to the master bedroom, scratch that, the kids room", expect: "go to the kids room"}
  - {id: h033, world: home, style: repair, label: clear, say: "go to the garage, oh sorry, the laundry room", expect: "go to the laundry room"}
  - {id: h034, world: home, style: repair, label: clear, say: "turn left forty, no, fifty degrees", expect: "turn left 50°"}
  - {id: h035, world: home, style: repair, label: clear, say: "go to the loo, no, actually the study", expect: "go to the home office"}
  - {id: h036, world: home, style: repair, label: ambiguous, say: "go to the bathroom, no, not there", expect: ""}
  # --- numbers people say ---
  - {id: h037, world: home, style: numbers, label: clear, say: "make a quarter turn to the left", expect: "turn left 90°"}
  - {id: h038, world: home, style: numbers, label: clear, say: "do a half turn", expect: "turn left 180°"}
  - {id: h039, world: home, style: numbers, label: clear, say: "drive forward a meter and a half", expect: "drive forward 1.5 m"}
  - {id: h040, world: home, style: numbers, label: clear, say: "go forward three and a half feet", expect: "drive forward 1.07 m"}
  - {id: h041, world: home, style: numbers, label: clear, say: "back up a foot", expect: "drive back 0.3 m"}
  - {id: h042, world: home, style: numbers, label: clear, say: "move forward 75 cm", expect: "drive forward 0.75 m"}
  - {id: h043, world: home, style: numbers, label: clear, say: "drive forward 1.25 meters", expect: "drive forward 1.25 m"}
  - {id: h044, world: home, style: numbers, label: clear, say: "turn right two hundred and seventy degrees", expect: "turn right 270°"}
  - {id: h045, world: home, style: numbers, label: clear, say: "go forward twelve inches", expect: "drive forward 0.3 m"}
  - {id: h046, world: home, style: numbers, label: clear, say: "move forward 0.5m", expect: "drive forward 0.5 m"}
  - {id: h047, world: home, style: numbers, label: clear, say: "turn left 45°", expect: "turn left 45°"}
  - {id: h048, world: home, style: numbers, label: clear, say: "drive 3 metres forward", expect: "drive forward 3 m"}
  - {id: h049, world: office, style: numbers, label: clear, say: "reverse one point five meters", expect: "drive back 1.5 m"}
  - {id: h050, world: home, style: numbers, label: clear, say: "take three pictures", expect: "send you a camera image 3 times"}
  - {id: h051, world: home, style: numbers, label: ambiguous, say: "move forward a few meters", expect: ""}
  - {id: h052, world: home, style: numbers, label: ambiguous, say: "turn like a bit to the left", expect: ""}
  - {id: h053, world: home, style: numbers, label: ambiguous, say: "drive forward 3e8 meters", expect: ""}
  # --- the world's names said other ways ---
  - {id: h054, world: home, style: names, label: clear, say: "go to grandpa's room", expect: "go to the grandpa room"}
  - {id: h055, world: home, style: names, label: clear, say: "go to granddad's room", expect: "go to the grandpa room"}
  - {id: h056, world: home, style: names, label: clear, say: "go to the parents' room", expect: "go to the master bedroom"}
  - {id: h057, world: home, style: names, label: clear, say: "go to the kids' room", expect: "go to the kids room"}
  - {id: h058, world: home, style: names, label: clear, say: "go to the children's room", expect: "go to the kids room"}
  - {id: h059, world: home, style: names, label: clear, say: "go to the playroom", expect: "go to the kids room"}
  - {id: h060, world: home, style: names, label: clear, say: "go to the utility room", expect: "go to the laundry room"}
  - {id: h061, world: home, style: names, label: clear, say: "go to the loo", expect: "go to the bathroom"}
  - {id: h062, world: home, style: names, label: clear, say: "go to the washroom", expect: "go to the bathroom"}
  - {id: h063, world: home, style: names, label: clear, say: "go to the study", expect: "go to the home office"}
  - {id: h064, world: home, style: names, label: clear, say: "go to the office", expect: "go to the home office"}
  - {id: h065, world: home, style: names, label: clear, say: "go to the tv room", expect: "go to the living room"}
  - {id: h066, world: home, style: names, label: clear, say: "go to the front room", expect: "go to the living room"}
  - {id: h067, world: home, style: names, label: clear, say: "go to the carport", expect: "go to the garage"}
  - {id: h068, world: home, style: names, label: clear, say: "go to the guest room", expect: "go to the grandpa room"}
  - {id: h069, world: home, style: names, label: clear, say: "go to the lounge", expect: "go to the living room"}
  - {id: h070, world: home, style: names, label: clear, say: "go to the landing", expect: "go to the hallway"}
  - {id: h071, world: home, style: names, label: clear, say: "go to the main bedroom", expect: "go to the master bedroom"}
  - {id: h072, world: home, style: names, label: clear, say: "go to the bath room", expect: "go to the bathroom"}
  - {id: h073, world: home, style: names, label: clear, say: "go to the dinning room", expect: "go to the dining room"}
  - {id: h074, world: home, style: names, label: ambiguous, say: "go to the bedroom", expect: ""}
  - {id: h075, world: home, style: names, label: ambiguous, say: "go to the basement", expect: ""}
  - {id: h076, world: home, style: names, label: ambiguous, say: "go to the attic", expect: ""}
  - {id: h077, world: home, style: names, label: ambiguous, say: "go to the second bedroom", expect: ""}
  - {id: h078, world: home, style: names, label: ambiguous, say: "go to mum and dad's room", expect: ""}
  # --- start words and the world's own names ---
  - {id: h079, world: home, style: start, label: clear, say: "go back to the dock", expect: "go to the charging pad"}
  - {id: h080, world: home, style: start, label: clear, say: "return to your dock", expect: "go to the charging pad"}
  - {id: h081, world: home, style: start, label: clear, say: "go recharge", expect: "go to the charging pad"}
  - {id: h082, world: home, style: start, label: clear, say: "head back to where you started", expect: "go to the start"}
  - {id: h083, world: home, style: start, label: clear, say: "go back to your robot corner", expect: "go to the charging pad"}
  - {id: h084, world: home, style: start, label: clear, say: "go home", expect: "go to the charging pad"}
  - {id: h085, world: office, style: start, label: clear, say: "go back to your starting position", expect: "go to the start"}
  # --- other people's verbs ---
  - {id: h086, world: home, style: paraphrase, label: clear, say: "pop into the kitchen", expect: "go to the kitchen"}
  - {id: h087, world: home, style: paraphrase, label: clear, say: "nip to the garage", expect: "go to the garage"}
  - {id: h088, world: home, style: paraphrase, label: clear, say: "swing by the laundry room", expect: "go to the laundry room"}
  - {id: h089, world: home, style: paraphrase, label: clear, say: "make your way over to the dining room", expect: "go to the dining room"}
  - {id: h090, world: home, style: paraphrase, label: clear, say: "roll over to the study", expect: "go to the home office"}
  - {id: h091, world: home, style: paraphrase, label: clear, say: "zip over to the hallway", expect: "go to the hallway"}
  - {id: h092, world: home, style: paraphrase, label: clear, say: "get yourself to the bathroom", expect: "go to the bathroom"}
  - {id: h093, world: home, style: paraphrase, label: clear, say: "wander over to the living room", expect: "go to the living room"}
  - {id: h094, world: home, style: paraphrase, label: clear, say: "scoot back a meter", expect: "drive back 1 m"}
  - {id: h095, world: home, style: paraphrase, label: clear, say: "inch forward 20 centimeters", expect: "drive forward 0.2 m"}
  - {id: h096, world: office, style: paraphrase, label: clear, say: "hop over to the workshop", expect: "go to the workshop"}
  - {id: h097, world: home, style: paraphrase, label: ambiguous, say: "mop the kitchen", expect: ""}
  - {id: h098, world: home, style: paraphrase, label: ambiguous, say: "feed the cat", expect: ""}
  - {id: h099, world: home, style: paraphrase, label: ambiguous, say: "water the plant in the hallway", expect: ""}
  - {id: h100, world: home, style: paraphrase, label: ambiguous, say: "tidy up the kids room", expect: ""}
  # --- terse ---
  - {id: h101, world: home, style: terse, label: clear, say: "kitchen", expect: "go to the kitchen"}
  - {id: h102, world: home, style: terse, label: clear, say: "garage, please", expect: "go to the garage"}
  - {id: h103, world: home, style: terse, label: clear, say: "left", expect: "turn left 90°"}
  - {id: h104, world: home, style: terse, label: clear, say: "forward two meters", expect: "drive forward 2 m"}
  - {id: h105, world: home, style: terse, label: clear, say: "photo", expect: "send you a camera image"}
  - {id: h106, world: home, style: terse, label: clear, say: "study now", expect: "go to the home office"}
  - {id: h107, world: home, style: terse, label: clear, say: "bathroom then kitchen", expect: "go to the bathroom, then go to the kitchen"}
  - {id: h108, world: home, style: terse, label: clear, say: "stop", expect: "stop"}
  - {id: h109, world: home, style: terse, label: ambiguous, say: "back one", expect: ""}
  - {id: h110, world: home, style: terse, label: ambiguous, say: "that one", expect: ""}
  # --- wordy ---
  - {id: h111, world: home, style: wordy, label: clear, say: "Would you mind terribly heading over to the kitchen for me when you get a chance?", expect: "go to the kitchen"}
  - {id: h112, world: home, style: wordy, label: clear, say: "If it's not too much trouble, could you please drive forward about two meters?", expect: "drive forward 2 m"}
  - {id: h113, world: home, style: wordy, label: clear, say: "So what I'd really like you to do right now is turn to your left", expect: "turn left 90°"}
  - {id: h114, world: home, style: wordy, label: clear, say: "Okay, here's the thing, I need you to go to the laundry room", expect: "go to the laundry room"}
  - {id: h115, world: home, style: wordy, label: clear, say: "It would be great if you could take a quick picture for me", expect: "send you a camera image"}
  - {id: h116, world: office, style: wordy, label: clear, say: "When you have a moment, I'd love for you to go over to the printing room", expect: "go to the printing room"}
  - {id: h117, world: home, style: wordy, label: ambiguous, say: "I'd like you to go somewhere nice, maybe", expect: ""}
  - {id: h118, world: home, style: wordy, label: ambiguous, say: "you know what to do", expect: ""}
  # --- non-native ---
  - {id: h119, world: home, style: nonnative, label: clear, say: "you go kitchen now", expect: "go to the kitchen"}
  - {id: h120, world: home, style: nonnative, label: clear, say: "please to go in the living room", expect: "go to the living room"}
  - {id: h121, world: home, style: nonnative, label: clear, say: "robot, make turn left", expect: "turn left 90°"}
  - {id: h122, world: home, style: nonnative, label: clear, say: "go forward for two meter", expect: "drive forward 2 m"}
  - {id: h123, world: home, style: nonnative, label: clear, say: "you must going to the garage", expect: "go to the garage"}
  - {id: h124, world: home, style: nonnative, label: clear, say: "take one picture please", expect: "send you a camera image"}
  - {id: h125, world: home, style: nonnative, label: clear, say: "go until bathroom", expect: "go to the bathroom"}
  - {id: h126, world: home, style: nonnative, label: clear, say: "please you turn right side", expect: "turn right 90°"}
  # --- teaching ---
  - {id: h127, world: home, style: teach, label: clear, say: "from now on, the den means the living room", expect: "learn that \"den\" means: go to the living room"}
  - {id: h128, world: home, style: teach, label: clear, say: "when I say bedtime, go to the master bedroom", expect: "learn that \"bedtime\" means: go to the master bedroom"}
  - {id: h129, world: home, style: teach, label: clear, before: ["when I say bedtime, go to the master bedroom"], say: "bedtime", expect: "do \"bedtime\""}
  - {id: h130, world: home, style: teach, label: clear, say: "I call the home office the cave", expect: "learn that \"cave\" means: go to the home office"}
  - {id: h131, world: home, style: teach, label: clear, say: "from now on, check-up means go to grandpa's room and take a picture", expect: "learn that \"check-up\" means: go to the grandpa room, then send you a camera image"}
  - {id: h132, world: home, style: teach, label: clear, before: ["from now on, check-up means go to grandpa's room and take a picture"], say: "do a check-up", expect: "do \"check-up\""}
  - {id: h133, world: home, style: teach, label: clear, before: ["from now on, the den means the living room"], say: "go to the den", expect: "do \"den\""}
  # --- questions ---
  - {id: h134, world: home, style: question, label: clear, say: "where are you right now", expect: "tell you where I am"}
  - {id: h135, world: home, style: question, label: clear, say: "which way are you facing", expect: "tell you which way I am facing"}
  - {id: h136, world: home, style: question, label: clear, say: "what did you see in the kitchen", expect: "tell you what I saw in the kitchen"}
  - {id: h137, world: home, style: question, label: clear, say: "how far away is the garage", expect: "tell you how far it is to the garage"}
  - {id: h138, world: home, style: question, label: clear, say: "how long to get to the bathroom", expect: "tell you how long it takes to the bathroom"}
  - {id: h139, world: home, style: question, label: clear, say: "where did you go last", expect: "tell you the last place I visited"}
  - {id: h140, world: home, style: question, label: clear, say: "where did you see the car", expect: "tell you where I saw a car"}
  - {id: h141, world: home, style: question, label: clear, say: "was there a bed in the kids room", expect: "tell you whether there was a bed in the kids room"}
  - {id: h142, world: home, style: question, label: clear, say: "from the hallway, what can you see", expect: "tell you which places can be seen from the hallway"}
  - {id: h143, world: home, style: question, label: clear, say: "can you see the kitchen from the hallway", expect: "tell you whether the kitchen can be seen from the hallway"}
  - {id: h144, world: home, style: question, label: clear, say: "what have you seen so far", expect: "tell you what I have seen"}
  - {id: h145, world: home, style: question, label: clear, say: "what did you do last", expect: "tell you the last task I performed"}
  # --- plain, clear and ambiguous ---
  - {id: h146, world: home, style: plain, label: clear, say: "go to the dining room", expect: "go to the dining room"}
  - {id: h147, world: home, style: plain, label: clear, say: "describe your surroundings", expect: "describe what I see"}
  - {id: h148, world: home, style: plain, label: clear, say: "slow down", expect: "move slowly"}
  - {id: h149, world: home, style: plain, label: clear, say: "turn left and then drive forward one meter", expect: "turn left 90°, then drive forward 1 m"}
  - {id: h150, world: home, style: plain, label: clear, say: "if the garage is less than 20 meters away, go there", expect: "if the way to the garage is under 20 m, go to the garage"}
  - {id: h151, world: home, style: plain, label: clear, say: "go to the master bedroom and then come back", expect: "go to the master bedroom, then go to where I am now"}
  - {id: h152, world: home, style: plain, label: ambiguous, say: "go to the kitchen or the dining room", expect: ""}
  - {id: h153, world: home, style: plain, label: ambiguous, say: "don't go in the garage", expect: ""}
  - {id: h154, world: home, style: plain, label: ambiguous, say: "go to the room across from the kitchen", expect: ""}
  - {id: h155, world: home, style: plain, label: ambiguous, say: "bring me the remote", expect: ""}
  - {id: h156, world: home, style: plain, label: ambiguous, say: "follow me", expect: ""}
  - {id: h157, world: home, style: plain, label: ambiguous, say: "go upstairs", expect: ""}
  - {id: h158, world: home, style: plain, label: ambiguous, say: "turn the lights off", expect: ""}
  - {id: h159, world: home, style: plain, label: ambiguous, say: "move a bit to the left", expect: ""}
  - {id: h160, world: home, style: plain, label: ambiguous, say: "go somewhere quiet", expect: ""}
  - {id: h161, world: home, style: plain, label: default_turn, say: "turn", expect: "turn left 90°"}

# Language set, third frozen part: written in one sitting at the commit
# that adds it, before anything was measured on it, mostly in a world no
# earlier part and no parser change saw (the hotel of worlds/make_hotel.py:
# guest rooms named by their numbers, a manager's office with a title and
# a possessive, a charging alcove people call "the dock"), some in the
# school world of bench/worlds and some in the office. Not looked at while
# changing the interpreters: report its numbers apart from the other parts.
# Same format as dev.yaml.
worlds:
  hotel: worlds/hotel
  school: ../../bench/worlds/school
items:
  # --- Run-on clauses (hotel) ---
  - {id: h001, world: hotel, style: runon, label: clear, say: "go to the lounge take a picture", expect: "go to the lounge, then send you a camera image"}
  - {id: h002, world: hotel, style: runon, label: clear, say: "drive forward three meters turn right", expect: "drive forward 3 m, then turn right 90°"}
  - {id: h003, world: hotel, style: runon, label: clear, say: "head over to the restaurant describe what you see", expect: "go to the restaurant, then describe what I see"}
  - {id: h004, world: hotel, style: runon, label: clear, say: "go to room 101 come back", expect: "go to the room 101, then go to where I am now"}
  - {id: h005, world: hotel, style: runon, label: clear, say: "turn around go forward one meter", expect: "turn left 180°, then drive forward 1 m"}
  - {id: h006, world: hotel, style: runon, label: clear, say: "go forward ten feet turn left forty five degrees take a photo", expect: "drive forward 3.05 m, then turn left 45°, then send you a camera image"}
  - {id: h007, world: hotel, style: runon, label: clear, say: "go to the gym go to the ballroom", expect: "go to the fitness room, then go to the ballroom"}
  - {id: h008, world: hotel, style: runon, label: clear, say: "move ahead two meters stop", expect: "drive forward 2 m, then stop"}
  - {id: h009, world: hotel, style: runon, label: clear, say: "visit the gift shop then the lounge take a picture", expect: "go to the gift shop, then go to the lounge, then send you a camera image"}
  - {id: h010, world: hotel, style: runon, label: clear, say: "rotate left ninety degrees drive one meter rotate right ninety degrees", expect: "turn left 90°, then drive forward 1 m, then turn right 90°"}
  # --- Transcribed speech, fillers (hotel) ---
  - {id: h011, world: hotel, style: spoken, label: clear, say: "uh go to the front desk", expect: "go to the front desk"}
  - {id: h012, world: hotel, style: spoken, label: clear, say: "um could you like go to the laundry", expect: "go to the housekeeping"}
  - {id: h013, world: hotel, style: spoken, label: clear, say: "okay so uh drive forward two meters", expect: "drive forward 2 m"}
  - {id: h014, world: hotel, style: spoken, label: clear, say: "er take a picture please", expect: "send you a camera image"}
  - {id: h015, world: hotel, style: spoken, label: clear, say: "so yeah um head to the dining room", expect: "go to the restaurant"}
  - {id: h016, world: hotel, style: spoken, label: clear, say: "alright uh turn right like forty five degrees", expect: "turn right 45°"}
  - {id: h017, world: hotel, style: spoken, label: clear, say: "hmm go to the uh the ballroom", expect: "go to the ballroom"}
  - {id: h018, world: hotel, style: spoken, label: clear, say: "well um can you go to the check-in", expect: "go to the front desk"}
  - {id: h019, world: hotel, style: spoken, label: clear, say: "uh what do you see", expect: "describe what I see"}
  - {id: h020, world: hotel, style: spoken, label: clear, say: "okay um where are you", expect: "tell you where I am"}
  # --- Self-repairs (hotel) ---
  - {id: h021, world: hotel, style: repair, label: clear, say: "go to the lounge, no, the restaurant", expect: "go to the restaurant"}
  - {id: h022, world: hotel, style: repair, label: clear, say: "turn left, sorry, right", expect: "turn right 90°"}
  - {id: h023, world: hotel, style: repair, label: clear, say: "drive forward three, no, two meters", expect: "drive forward 2 m"}
  - {id: h024, world: hotel, style: repair, label: clear, say: "go to room 101 I mean room 102", expect: "go to the room 102"}
  - {id: h025, world: hotel, style: repair, label: clear, say: "go to the gift shop uh no wait the front desk", expect: "go to the front desk"}
  - {id: h026, world: hotel, style: repair, label: clear, say: "turn right thirty no forty five degrees", expect: "turn right 45°"}
  # --- Numbers people say (hotel) ---
  - {id: h027, world: hotel, style: numbers, label: clear, say: "turn one eighty", expect: "turn left 180°"}
  - {id: h028, world: hotel, style: numbers, label: clear, say: "spin three sixty", expect: "turn left 360°"}
  - {id: h029, world: hotel, style: numbers, label: clear, say: "do a u-turn", expect: "turn left 180°"}
  - {id: h030, world: hotel, style: numbers, label: clear, say: "drive forward two and a half meters", expect: "drive forward 2.5 m"}
  - {id: h031, world: hotel, style: numbers, label: clear, say: "move forward 150 centimeters", expect: "drive forward 1.5 m"}
  - {id: h032, world: hotel, style: numbers, label: clear, say: "go forward six feet", expect: "drive forward 1.83 m"}
  - {id: h033, world: hotel, style: numbers, label: clear, say: "drive forward three yards", expect: "drive forward 2.74 m"}
  - {id: h034, world: hotel, style: numbers, label: clear, say: "turn right a hundred and twenty degrees", expect: "turn right 120°"}
  - {id: h035, world: hotel, style: numbers, label: clear, say: "pivot left sixty degrees", expect: "turn left 60°"}
  - {id: h036, world: hotel, style: numbers, label: clear, say: "back up eighteen inches", expect: "drive back 0.46 m"}
  - {id: h037, world: hotel, style: numbers, label: clear, say: "move forward 0.75 meters", expect: "drive forward 0.75 m"}
  - {id: h038, world: hotel, style: numbers, label: clear, say: "turn left 22.5 degrees", expect: "turn left 22.5°"}
  - {id: h039, world: hotel, style: numbers, label: clear, say: "move forty five degrees to your left", expect: "turn left 45°"}
  - {id: h040, world: hotel, style: numbers, label: clear, say: "go forward 3 m", expect: "drive forward 3 m"}
  # --- Names as the world spells them and as people say them (hotel) ---
  - {id: h041, world: hotel, style: names, label: clear, say: "go to Mrs. Lindqvist's office", expect: "go to the lindqvist office"}
  - {id: h042, world: hotel, style: names, label: clear, say: "go to the manager's office", expect: "go to the lindqvist office"}
  - {id: h043, world: hotel, style: names, label: clear, say: "go to lindqvist's office", expect: "go to the lindqvist office"}
  - {id: h044, world: hotel, style: names, label: clear, say: "head to the lobby bar", expect: "go to the lounge"}
  - {id: h045, world: hotel, style: names, label: clear, say: "go to room one oh one", expect: "go to the room 101"}
  - {id: h046, world: hotel, style: names, label: clear, say: "go to the fitness centre", expect: "go to the fitness room"}
  - {id: h047, world: hotel, style: names, label: clear, say: "go back to your dock", expect: "go to the charging alcove"}
  - {id: h048, world: hotel, style: names, label: clear, say: "go to the charging point", expect: "go to the charging alcove"}
  - {id: h049, world: hotel, style: names, label: clear, say: "make your way to the banquet hall", expect: "go to the ballroom"}
  - {id: h050, world: hotel, style: names, label: clear, say: "go to the souvenir shop", expect: "go to the gift shop"}
  - {id: h051, world: hotel, style: names, label: clear, say: "go to the breakfast room", expect: "go to the restaurant"}
  - {id: h052, world: hotel, style: names, label: clear, say: "go to the main lobby", expect: "go to the lobby"}
  # --- Terse (hotel) ---
  - {id: h053, world: hotel, style: terse, label: clear, say: "lounge", expect: "go to the lounge"}
  - {id: h054, world: hotel, style: terse, label: clear, say: "restaurant, then back", expect: "go to the restaurant, then go to where I am now"}
  - {id: h055, world: hotel, style: terse, label: clear, say: "left 90", expect: "turn left 90°"}
  - {id: h056, world: hotel, style: terse, label: clear, say: "photo", expect: "send you a camera image"}
  - {id: h057, world: hotel, style: terse, label: clear, say: "to room 102", expect: "go to the room 102"}
  - {id: h058, world: hotel, style: terse, label: clear, say: "back one meter", expect: "drive back 1 m"}
  # --- Wordy (hotel) ---
  - {id: h059, world: hotel, style: wordy, label: clear, say: "I was wondering if you could possibly make your way over to the restaurant for me", expect: "go to the restaurant"}
  - {id: h060, world: hotel, style: wordy, label: clear, say: "when you get a chance, would you mind heading to housekeeping and then coming back here", expect: "go to the housekeeping, then go to where I am now"}
  - {id: h061, world: hotel, style: wordy, label: clear, say: "could you please be so kind as to turn to your right by about ninety degrees", expect: "turn right 90°"}
  - {id: h062, world: hotel, style: wordy, label: clear, say: "I'd really appreciate it if you could drive forward for about two meters", expect: "drive forward 2 m"}
  # --- Non-native (hotel) ---
  - {id: h063, world: hotel, style: nonnative, label: clear, say: "you go to restaurant now please", expect: "go to the restaurant"}
  - {id: h064, world: hotel, style: nonnative, label: clear, say: "please going to the room 102", expect: "go to the room 102"}
  - {id: h065, world: hotel, style: nonnative, label: clear, say: "make turn left ninety degree", expect: "turn left 90°"}
  - {id: h066, world: hotel, style: nonnative, label: clear, say: "go forward two meter and make photo", expect: "drive forward 2 m, then send you a camera image"}
  - {id: h067, world: hotel, style: nonnative, label: clear, say: "where is you now", expect: "tell you where I am"}
  - {id: h068, world: hotel, style: nonnative, label: clear, say: "please you go gift shop and after come back", expect: "go to the gift shop, then go to where I am now"}
  # --- Questions (hotel) ---
  - {id: h069, world: hotel, style: question, label: clear, say: "how far is the ballroom", expect: "tell you how far it is to the ballroom"}
  - {id: h070, world: hotel, style: question, label: clear, say: "how long will it take you to get to the fitness room", expect: "tell you how long it takes to the fitness room"}
  - {id: h071, world: hotel, style: question, label: clear, say: "which direction are you facing right now", expect: "tell you which way I am facing"}
  - {id: h072, world: hotel, style: question, label: clear, say: "where did you go last", expect: "tell you the last place I visited"}
  - {id: h073, world: hotel, style: question, label: clear, say: "from the lobby, which rooms can you see", expect: "tell you which places can be seen from the lobby"}
  - {id: h074, world: hotel, style: question, label: clear, say: "is the lounge visible from the lobby", expect: "tell you whether the lounge can be seen from the lobby"}
  - {id: h075, world: hotel, style: question, label: clear, say: "what have you seen so far", expect: "tell you what I have seen"}
  # --- Teaching and taught words (hotel) ---
  - {id: h076, world: hotel, style: teach, label: clear, say: "from now on, my spot means the lounge", expect: "learn that \"my spot\" means: go to the lounge"}
  - {id: h077, world: hotel, style: teach, label: clear, before: ["from now on, my spot means the lounge"], say: "go to my spot", expect: "do \"my spot\""}
  - {id: h078, world: hotel, style: teach, label: clear, say: "when I say breakfast run I mean go to the restaurant and come back", expect: "learn that \"breakfast run\" means: go to the restaurant, then go to where I am now"}
  - {id: h079, world: hotel, style: teach, label: clear, before: ["when I say rounds, I mean go to room 101 and then room 102"], say: "do your rounds", expect: "do \"rounds\""}
  - {id: h080, world: hotel, style: teach, label: clear, say: "let's call the fitness room the sweatbox", expect: "learn that \"sweatbox\" means: go to the fitness room"}
  - {id: h081, world: hotel, style: teach, label: clear, say: "when I say hurry I mean go at full speed", expect: "learn that \"hurry\" means moving at maximum speed"}
  # --- Other people's verbs and manners (hotel) ---
  - {id: h082, world: hotel, style: paraphrase, label: clear, say: "swing by the gift shop", expect: "go to the gift shop"}
  - {id: h083, world: hotel, style: paraphrase, label: clear, say: "pop into the lounge", expect: "go to the lounge"}
  - {id: h084, world: hotel, style: paraphrase, label: clear, say: "wander over to the ballroom", expect: "go to the ballroom"}
  - {id: h085, world: hotel, style: paraphrase, label: clear, say: "zip over to reception", expect: "go to the front desk"}
  - {id: h086, world: hotel, style: paraphrase, label: clear, say: "roll to the laundry", expect: "go to the housekeeping"}
  - {id: h087, world: hotel, style: plain, label: clear, say: "quickly go to the restaurant", expect: "move at maximum speed, then go to the restaurant"}
  - {id: h088, world: hotel, style: plain, label: clear, say: "slowly go to room 101", expect: "move slowly, then go to the room 101"}
  - {id: h089, world: hotel, style: plain, label: clear, say: "turn right three times", expect: "turn right 90° 3 times"}
  - {id: h090, world: hotel, style: spoken, label: clear, before: ["turn left 45 degrees"], say: "again", expect: "turn left 45°"}
  - {id: h091, world: hotel, style: start, label: clear, say: "go back to where you started", expect: "go to the start"}
  - {id: h092, world: hotel, style: start, label: clear, say: "return to the dock", expect: "go to the charging alcove"}
  - {id: h093, world: hotel, style: start, label: clear, say: "go back to the starting point", expect: "go to the start"}
  - {id: h094, world: hotel, style: plain, label: clear, before: ["go to the guest room"], say: "drive forward 2 meters", expect: "drive forward 2 m"}
  # --- Ambiguous (hotel) ---
  - {id: h095, world: hotel, style: plain, label: ambiguous, say: "go to the guest room", expect: ""}
  - {id: h096, world: hotel, style: plain, label: ambiguous, say: "go to the spa", expect: ""}
  - {id: h097, world: hotel, style: numbers, label: ambiguous, say: "go to room 103", expect: ""}
  - {id: h098, world: hotel, style: spoken, label: ambiguous, say: "uh go over there", expect: ""}
  - {id: h099, world: hotel, style: plain, label: ambiguous, say: "move forward a little", expect: ""}
  - {id: h100, world: hotel, style: plain, label: ambiguous, say: "go to the lounge or the restaurant", expect: ""}
  - {id: h101, world: hotel, style: plain, label: ambiguous, say: "bring me a towel", expect: ""}
  - {id: h102, world: hotel, style: plain, label: ambiguous, say: "clean room 101", expect: ""}
  - {id: h103, world: hotel, style: terse, label: ambiguous, say: "go to the room", expect: ""}
  - {id: h104, world: hotel, style: spoken, label: ambiguous, say: "uh go to the um", expect: ""}
  - {id: h105, world: hotel, style: numbers, label: ambiguous, say: "drive forward two or three meters", expect: ""}
  - {id: h106, world: hotel, style: plain, label: ambiguous, say: "follow that guest", expect: ""}
  - {id: h107, world: hotel, style: plain, label: ambiguous, say: "go to the pool", expect: ""}
  - {id: h108, world: hotel, style: plain, label: ambiguous, say: "take the suitcase to room 102", expect: ""}
  - {id: h109, world: hotel, style: repair, label: ambiguous, say: "go to the restaurant, no,", expect: ""}
  - {id: h110, world: hotel, style: terse, label: ambiguous, say: "go somewhere", expect: ""}
  - {id: h111, world: hotel, style: plain, label: ambiguous, say: "drive for a bit", expect: ""}
  - {id: h112, world: hotel, style: plain, label: ambiguous, say: "go to the second floor", expect: ""}
  - {id: h113, world: hotel, style: plain, label: ambiguous, say: "knock on the door of room 101", expect: ""}
  - {id: h114, world: hotel, style: plain, label: ambiguous, say: "go to either room", expect: ""}
  - {id: h115, world: hotel, style: plain, label: ambiguous, say: "open the ballroom", expect: ""}
  - {id: h116, world: hotel, style: plain, label: ambiguous, say: "go up the stairs", expect: ""}
  - {id: h117, world: hotel, style: wordy, label: ambiguous, say: "wait for the guest at the front desk", expect: ""}
  - {id: h118, world: hotel, style: plain, label: ambiguous, say: "move back a few steps", expect: ""}
  - {id: h119, world: hotel, style: terse, label: default_turn, say: "turn", expect: "turn left 90°"}
  - {id: h120, world: hotel, style: spoken, label: default_turn, say: "uh rotate", expect: "turn left 90°"}
  - {id: h121, world: hotel, style: terse, label: default_turn, say: "pivot", expect: "turn left 90°"}
  # --- Office ---
  - {id: h122, world: office, style: runon, label: clear, say: "uh go to the copy room take a picture", expect: "go to the printing room, then send you a camera image"}
  - {id: h123, world: office, style: paraphrase, label: clear, say: "scoot over to the lift", expect: "go to the elevator"}
  - {id: h124, world: office, style: repair, label: clear, say: "turn left, no, right, forty five degrees", expect: "turn right 45°"}
  - {id: h125, world: office, style: names, label: clear, say: "go to the prof office", expect: "go to the professor office"}
  - {id: h126, world: office, style: plain, label: clear, say: "go to the postdoc room and come back", expect: "go to the postdoc office, then go to where I am now"}
  - {id: h127, world: office, style: numbers, label: clear, say: "drive forward five feet", expect: "drive forward 1.52 m"}
  - {id: h128, world: office, style: spoken, label: clear, say: "okay um head to the restroom", expect: "go to the toilet"}
  - {id: h129, world: office, style: runon, label: clear, say: "go to the robot lab describe what you see come back", expect: "go to the robotics lab, then describe what I see, then go to where I am now"}
  - {id: h130, world: office, style: question, label: clear, say: "how far is it to the kitchen", expect: "tell you how far it is to the kitchen"}
  - {id: h131, world: office, style: teach, label: clear, say: "from now on my desk means the phd office", expect: "learn that \"my desk\" means: go to the phd office"}
  - {id: h132, world: office, style: plain, label: clear, before: ["go to the office"], say: "drive forward 1 meter", expect: "drive forward 1 m"}
  - {id: h133, world: office, style: names, label: clear, say: "go to the seminar room", expect: "go to the meeting room"}
  - {id: h134, world: office, style: paraphrase, label: clear, say: "swing by the kitchenette", expect: "go to the kitchen"}
  - {id: h135, world: office, style: numbers, label: clear, say: "turn around", expect: "turn left 180°"}
  - {id: h136, world: office, style: start, label: clear, say: "go home", expect: "go to the start"}
  - {id: h137, world: office, style: plain, label: ambiguous, say: "go to an office", expect: ""}
  - {id: h138, world: office, style: plain, label: ambiguous, say: "go to the cafeteria", expect: ""}
  - {id: h139, world: office, style: plain, label: ambiguous, say: "bring me the laptop", expect: ""}
  - {id: h140, world: office, style: plain, label: ambiguous, say: "go to the lab or the workshop", expect: ""}
  - {id: h141, world: office, style: plain, label: ambiguous, say: "move a bit to the left", expect: ""}
  - {id: h142, world: office, style: names, label: ambiguous, say: "go to john's desk", expect: ""}
  # --- School ---
  - {id: h143, world: school, style: spoken, label: clear, say: "uh go to the canteen", expect: "go to the cafeteria"}
  - {id: h144, world: school, style: names, label: clear, say: "go to mr haddad's office", expect: "go to the principal office"}
  - {id: h145, world: school, style: runon, label: clear, say: "go to the nurse's office take a picture", expect: "go to the nurse office, then send you a camera image"}
  - {id: h146, world: school, style: plain, label: clear, say: "head to the sick bay and come back", expect: "go to the nurse office, then go to where I am now"}
  - {id: h147, world: school, style: paraphrase, label: clear, say: "pop over to the library", expect: "go to the library"}
  - {id: h148, world: school, style: names, label: clear, say: "go to the chemistry lab", expect: "go to the science lab"}
  - {id: h149, world: school, style: runon, label: clear, say: "drive forward two meters turn left", expect: "drive forward 2 m, then turn left 90°"}
  - {id: h150, world: school, style: names, label: clear, say: "go to the gymnasium", expect: "go to the gym"}
  - {id: h151, world: school, style: names, label: clear, say: "go to the head teacher's office", expect: "go to the principal office"}
  - {id: h152, world: school, style: teach, label: clear, say: "let's call the music hall the band room", expect: "learn that \"band room\" means: go to the music hall"}
  - {id: h153, world: school, style: question, label: clear, say: "how long to the art studio", expect: "tell you how long it takes to the art studio"}
  - {id: h154, world: school, style: names, label: clear, say: "go to the janitor's closet", expect: "go to the janitor closet"}
  - {id: h155, world: school, style: paraphrase, label: clear, say: "make tracks to the it suite", expect: "go to the computer lab"}
  - {id: h156, world: school, style: spoken, label: clear, say: "um go to the reading room please", expect: "go to the library"}
  - {id: h157, world: school, style: plain, label: ambiguous, say: "go to the classroom", expect: ""}
  - {id: h158, world: school, style: plain, label: ambiguous, say: "go to the staff room", expect: ""}
  - {id: h159, world: school, style: plain, label: ambiguous, say: "go to the playground", expect: ""}
  - {id: h160, world: school, style: plain, label: ambiguous, say: "ring the bell", expect: ""}
  - {id: h161, world: school, style: plain, label: ambiguous, say: "go to a classroom", expect: ""}
  - {id: h162, world: school, style: plain, label: ambiguous, say: "go to the gym or the library", expect: ""}

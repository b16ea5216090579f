# Language set, fourth frozen part: written in one sitting on 2026-12-24
# (before any interpreter change of that session), mostly in the library
# world of testdata/lang/worlds (make_library.py: study rooms named by a
# number and a letter, "Mr. Adeyemi's Office", a charging nook called
# "base"), some in the built-in office. Not looked at while changing the
# parser: only its summary line and per-style counts are read. Format as in
# dev.yaml.
worlds:
  library: worlds/library
items:
  # --- run-on spoken clauses ---
  - {id: q001, world: library, style: runon, label: clear, say: "go to the reading room take a picture", expect: "go to the reading room, then send you a camera image"}
  - {id: q002, world: library, style: runon, label: clear, say: "drive forward three meters turn right go forward one meter", expect: "drive forward 3 m, then turn right 90°, then drive forward 1 m"}
  - {id: q003, world: library, style: runon, label: clear, say: "head to the archive describe what you see", expect: "go to the archive, then describe what I see"}
  - {id: q004, world: library, style: runon, label: clear, say: "go to the print room come back", expect: "go to the print room, then go to where I am now"}
  - {id: q005, world: library, style: runon, label: clear, say: "back up two feet turn left forty five degrees", expect: "drive back 0.61 m, then turn left 45°"}
  - {id: q006, world: library, style: runon, label: clear, say: "go to the computer lab go to the auditorium take a photo", expect: "go to the computer lab, then go to the auditorium, then send you a camera image"}
  - {id: q007, world: library, style: runon, label: clear, say: "turn around go forward two meters", expect: "turn left 180°, then drive forward 2 m"}
  - {id: q008, world: office, style: runon, label: clear, say: "go to the workshop take a picture go to the kitchen", expect: "go to the workshop, then send you a camera image, then go to the kitchen"}
  - {id: q009, world: office, style: runon, label: clear, say: "rotate right sixty degrees move forward half a meter", expect: "turn right 60°, then drive forward 0.5 m"}
  - {id: q010, world: library, style: runon, label: clear, say: "go to the circulation desk look around come back here", expect: "go to the circulation desk, then describe what I see, then go to where I am now"}
  - {id: q011, world: library, style: runon, label: clear, say: "drive one meter stop", expect: "drive forward 1 m, then stop"}
  - {id: q012, world: library, style: runon, label: ambiguous, say: "go to the archive find the old map bring it here", expect: ""}
  - {id: q013, world: library, style: runon, label: ambiguous, say: "go to the reading room tidy the newspapers", expect: ""}
  # --- spoken, disfluent ---
  - {id: q014, world: library, style: spoken, label: clear, say: "uh go to the archive", expect: "go to the archive"}
  - {id: q015, world: library, style: spoken, label: clear, say: "um could you like go to the reading room", expect: "go to the reading room"}
  - {id: q016, world: library, style: spoken, label: clear, say: "okay so uh turn right", expect: "turn right 90°"}
  - {id: q017, world: library, style: spoken, label: clear, say: "alright um drive forward like three meters", expect: "drive forward 3 m"}
  - {id: q018, world: library, style: spoken, label: clear, say: "so yeah uh head over to the computer lab", expect: "go to the computer lab"}
  - {id: q019, world: library, style: spoken, label: clear, say: "hmm okay take a picture", expect: "send you a camera image"}
  - {id: q020, world: library, style: spoken, label: clear, say: "er go to the the auditorium", expect: "go to the auditorium"}
  - {id: q021, world: office, style: spoken, label: clear, say: "uh yeah so go to the workshop please", expect: "go to the workshop"}
  - {id: q022, world: office, style: spoken, label: clear, say: "ok um rotate left like ninety degrees", expect: "turn left 90°"}
  - {id: q023, world: library, style: spoken, label: clear, say: "right so um go back two meters", expect: "drive back 2 m"}
  - {id: q024, world: library, style: spoken, label: ambiguous, say: "uh go to the um", expect: ""}
  - {id: q025, world: library, style: spoken, label: ambiguous, say: "so um yeah", expect: ""}
  - {id: q026, world: library, style: spoken, label: ambiguous, say: "um go over that way", expect: ""}
  # --- self-repairs ---
  - {id: q027, world: library, style: repair, label: clear, say: "go to the archive, no, the reading room", expect: "go to the reading room"}
  - {id: q028, world: library, style: repair, label: clear, say: "turn left, sorry, right", expect: "turn right 90°"}
  - {id: q029, world: library, style: repair, label: clear, say: "drive forward three no two meters", expect: "drive forward 2 m"}
  - {id: q030, world: library, style: repair, label: clear, say: "go to the print room I mean the computer lab", expect: "go to the computer lab"}
  - {id: q031, world: office, style: repair, label: clear, say: "go to the kitchen, actually, go to the meeting room", expect: "go to the meeting room"}
  - {id: q032, world: library, style: repair, label: clear, say: "turn right thirty, no, forty five degrees", expect: "turn right 45°"}
  - {id: q033, world: library, style: repair, label: ambiguous, say: "go to the auditorium, no wait,", expect: ""}
  # --- numbers people say ---
  - {id: q034, world: library, style: numbers, label: clear, say: "turn one eighty", expect: "turn left 180°"}
  - {id: q035, world: library, style: numbers, label: clear, say: "spin three sixty", expect: "turn left 360°"}
  - {id: q036, world: library, style: numbers, label: clear, say: "do a u-turn", expect: "turn left 180°"}
  - {id: q037, world: library, style: numbers, label: clear, say: "move forward six feet", expect: "drive forward 1.83 m"}
  - {id: q038, world: library, style: numbers, label: clear, say: "go forward one and a half meters", expect: "drive forward 1.5 m"}
  - {id: q039, world: library, style: numbers, label: clear, say: "back up 30 centimeters", expect: "drive back 0.3 m"}
  - {id: q040, world: library, style: numbers, label: clear, say: "drive forward 2.5 m", expect: "drive forward 2.5 m"}
  - {id: q041, world: library, style: numbers, label: clear, say: "turn right a hundred and twenty degrees", expect: "turn right 120°"}
  - {id: q042, world: library, style: numbers, label: clear, say: "move forward two yards", expect: "drive forward 1.83 m"}
  - {id: q043, world: office, style: numbers, label: clear, say: "drive forward 2e0 meters", expect: "drive forward 2 m"}
  - {id: q044, world: office, style: numbers, label: clear, say: "go ahead eighteen inches", expect: "drive forward 0.46 m"}
  - {id: q045, world: library, style: numbers, label: clear, say: "turn left fifteen degrees", expect: "turn left 15°"}
  - {id: q046, world: library, style: numbers, label: ambiguous, say: "drive forward a million kilometers", expect: ""}
  - {id: q047, world: library, style: numbers, label: ambiguous, say: "move forward 1e12 meters", expect: ""}
  # --- names as the world spells them, and as people say them ---
  - {id: q048, world: library, style: names, label: clear, say: "go to Mr. Adeyemi's office", expect: "go to the adeyemi office"}
  - {id: q049, world: library, style: names, label: clear, say: "go to adeyemi's office", expect: "go to the adeyemi office"}
  - {id: q050, world: library, style: names, label: clear, say: "take me to the head librarian's office", expect: "go to the adeyemi office"}
  - {id: q051, world: library, style: names, label: clear, say: "go to study room 3a", expect: "go to the study room 3a"}
  - {id: q052, world: library, style: names, label: clear, say: "go to study room three b", expect: "go to the study room 3b"}
  - {id: q053, world: library, style: names, label: clear, say: "go to the kids section", expect: "go to the childrens corner"}
  - {id: q054, world: library, style: names, label: clear, say: "go to the children's corner", expect: "go to the childrens corner"}
  - {id: q055, world: library, style: names, label: clear, say: "head to the special collections", expect: "go to the archive"}
  - {id: q056, world: library, style: names, label: clear, say: "go to the lecture hall", expect: "go to the auditorium"}
  - {id: q057, world: library, style: names, label: clear, say: "go to the checkout desk", expect: "go to the circulation desk"}
  - {id: q058, world: library, style: names, label: clear, say: "go to the atrium", expect: "go to the main hall"}
  - {id: q059, world: library, style: names, label: clear, say: "make your way to the pc room", expect: "go to the computer lab"}
  - {id: q060, world: library, style: names, label: clear, say: "go to the copy corner", expect: "go to the print room"}
  - {id: q061, world: library, style: names, label: clear, say: "go to the printers", expect: "go to the print room"}
  - {id: q062, world: library, style: names, label: clear, say: "go to the stacks", expect: "go to the archive"}
  - {id: q063, world: library, style: names, label: ambiguous, say: "go to the study room", expect: ""}
  - {id: q064, world: library, style: names, label: ambiguous, say: "go to the cafeteria", expect: ""}
  - {id: q065, world: library, style: names, label: ambiguous, say: "go to study room 3c", expect: ""}
  # --- start words and the world's own names ---
  - {id: q066, world: library, style: start, label: clear, say: "go back to base", expect: "go to the charging nook"}
  - {id: q067, world: library, style: start, label: clear, say: "return to the charging spot", expect: "go to the charging nook"}
  - {id: q068, world: library, style: start, label: clear, say: "go back to where you started", expect: "go to the start"}
  - {id: q069, world: library, style: start, label: clear, say: "go charge yourself", expect: "go to the charging nook"}
  - {id: q070, world: office, style: start, label: clear, say: "return to your starting point", expect: "go to the start"}
  # --- other people's verbs ---
  - {id: q071, world: library, style: paraphrase, label: clear, say: "wander over to the reading room", expect: "go to the reading room"}
  - {id: q072, world: library, style: paraphrase, label: clear, say: "zip over to the archive", expect: "go to the archive"}
  - {id: q073, world: library, style: paraphrase, label: clear, say: "trundle down to the auditorium", expect: "go to the auditorium"}
  - {id: q074, world: library, style: paraphrase, label: clear, say: "hop over to the print room", expect: "go to the print room"}
  - {id: q075, world: library, style: paraphrase, label: clear, say: "roll on over to the computer lab", expect: "go to the computer lab"}
  - {id: q076, world: library, style: paraphrase, label: clear, say: "show yourself to the main hall", expect: "go to the main hall"}
  - {id: q077, world: office, style: paraphrase, label: clear, say: "relocate to the meeting room", expect: "go to the meeting room"}
  - {id: q078, world: office, style: paraphrase, label: clear, say: "proceed to the elevator", expect: "go to the elevator"}
  - {id: q079, world: library, style: paraphrase, label: clear, say: "snap a photo", expect: "send you a camera image"}
  - {id: q080, world: library, style: paraphrase, label: clear, say: "inch forward one meter", expect: "drive forward 1 m"}
  - {id: q081, world: library, style: paraphrase, label: ambiguous, say: "vacuum the reading room", expect: ""}
  - {id: q082, world: library, style: paraphrase, label: ambiguous, say: "dust the shelves in the archive", expect: ""}
  # --- terse ---
  - {id: q083, world: library, style: terse, label: clear, say: "archive", expect: "go to the archive"}
  - {id: q084, world: library, style: terse, label: clear, say: "auditorium pls", expect: "go to the auditorium"}
  - {id: q085, world: library, style: terse, label: clear, say: "fwd 3", expect: "drive forward 3 m"}
  - {id: q086, world: library, style: terse, label: clear, say: "right 30", expect: "turn right 30°"}
  - {id: q087, world: library, style: terse, label: clear, say: "pic", expect: "send you a camera image"}
  - {id: q088, world: library, style: terse, label: clear, say: "reading room then print room", expect: "go to the reading room, then go to the print room"}
  - {id: q089, world: library, style: terse, label: clear, say: "halt", expect: "stop"}
  - {id: q090, world: library, style: terse, label: clear, say: "back 1m", expect: "drive back 1 m"}
  - {id: q091, world: library, style: terse, label: ambiguous, say: "go", expect: ""}
  - {id: q092, world: library, style: terse, label: default_turn, say: "spin", expect: "turn left 90°"}
  # --- wordy ---
  - {id: q093, world: library, style: wordy, label: clear, say: "I was hoping you might be able to make your way over to the archive at some point soon", expect: "go to the archive"}
  - {id: q094, world: library, style: wordy, label: clear, say: "would you be so kind as to go to the reading room", expect: "go to the reading room"}
  - {id: q095, world: library, style: wordy, label: clear, say: "if you have a second, could you please drive forward about one meter", expect: "drive forward 1 m"}
  - {id: q096, world: library, style: wordy, label: clear, say: "what would be really helpful is if you went to the computer lab and took a picture there", expect: "go to the computer lab, then send you a camera image"}
  - {id: q097, world: office, style: wordy, label: clear, say: "sorry to bother you, but could you please head to the printing room", expect: "go to the printing room"}
  - {id: q098, world: library, style: wordy, label: clear, say: "I'd like you to turn around, if that's alright with you", expect: "turn left 180°"}
  - {id: q099, world: library, style: wordy, label: ambiguous, say: "I think maybe it would be nice if you went somewhere else", expect: ""}
  # --- non-native ---
  - {id: q100, world: library, style: nonnative, label: clear, say: "you go to archive please", expect: "go to the archive"}
  - {id: q101, world: library, style: nonnative, label: clear, say: "please go until reading room", expect: "go to the reading room"}
  - {id: q102, world: library, style: nonnative, label: clear, say: "make a turn on the right", expect: "turn right 90°"}
  - {id: q103, world: library, style: nonnative, label: clear, say: "go front two meter", expect: "drive forward 2 m"}
  - {id: q104, world: library, style: nonnative, label: clear, say: "please you make one picture", expect: "send you a camera image"}
  - {id: q105, world: library, style: nonnative, label: clear, say: "go to computer lab and after come back", expect: "go to the computer lab, then go to where I am now"}
  - {id: q106, world: office, style: nonnative, label: clear, say: "robot you go in kitchen", expect: "go to the kitchen"}
  - {id: q107, world: library, style: nonnative, label: clear, say: "i want that you go to auditorium", expect: "go to the auditorium"}
  - {id: q108, world: library, style: nonnative, label: clear, say: "turn the left side forty five degree", expect: "turn left 45°"}
  # --- teaching ---
  - {id: q109, world: library, style: teach, label: clear, say: "from now on, quiet zone means the reading room", expect: "learn that \"quiet zone\" means: go to the reading room"}
  - {id: q110, world: library, style: teach, label: clear, say: "when I say rounds, I mean go to the archive and then the reading room", expect: "learn that \"rounds\" means: go to the archive, then go to the reading room"}
  - {id: q111, world: library, style: teach, label: clear, before: ["when I say rounds, I mean go to the archive and then the reading room"], say: "do your rounds", expect: "do \"rounds\""}
  - {id: q112, world: library, style: teach, label: clear, before: ["from now on, quiet zone means the reading room"], say: "go to the quiet zone", expect: "do \"quiet zone\""}
  - {id: q113, world: library, style: teach, label: clear, say: "let's call the auditorium the big room", expect: "learn that \"big room\" means: go to the auditorium"}
  - {id: q114, world: library, style: teach, label: clear, say: "remember that the nook means the charging nook", expect: "learn that \"nook\" means: go to the charging nook"}
  - {id: q115, world: office, style: teach, label: clear, say: "from now on, printer run means go to the printing room and come back", expect: "learn that \"printer run\" means: go to the printing room, then go to where I am now"}
  # --- questions ---
  - {id: q116, world: library, style: question, label: clear, say: "where are you at the moment", expect: "tell you where I am"}
  - {id: q117, world: library, style: question, label: clear, say: "how far is it to the auditorium", expect: "tell you how far it is to the auditorium"}
  - {id: q118, world: library, style: question, label: clear, say: "how long will it take to get to the archive", expect: "tell you how long it takes to the archive"}
  - {id: q119, world: library, style: question, label: clear, say: "what direction are you pointing", expect: "tell you which way I am facing"}
  - {id: q120, world: library, style: question, label: clear, say: "pretend you are in the main hall, which rooms can you see from there", expect: "tell you which places can be seen from the main hall"}
  - {id: q121, world: library, style: question, label: clear, say: "can you see the reading room from the main hall", expect: "tell you whether the reading room can be seen from the main hall"}
  - {id: q122, world: library, style: question, label: clear, say: "what have you seen so far", expect: "tell you what I have seen"}
  - {id: q123, world: library, style: question, label: clear, say: "where did you go last", expect: "tell you the last place I visited"}
  - {id: q124, world: office, style: question, label: clear, say: "what's the distance to the workshop", expect: "tell you how far it is to the workshop"}
  # --- plain, clear and ambiguous ---
  - {id: q125, world: library, style: plain, label: clear, say: "go to the circulation desk", expect: "go to the circulation desk"}
  - {id: q126, world: library, style: plain, label: clear, say: "go to the archive and then come back", expect: "go to the archive, then go to where I am now"}
  - {id: q127, world: library, style: plain, label: clear, say: "drive to the main hall slowly", expect: "move slowly, then go to the main hall"}
  - {id: q128, world: library, style: plain, label: clear, say: "turn left 90 degrees twice", expect: "turn left 90° 2 times"}
  - {id: q129, world: library, style: plain, label: clear, say: "go to the office", expect: "go to the adeyemi office"}
  - {id: q130, world: library, style: plain, label: ambiguous, say: "move a little", expect: ""}
  - {id: q131, world: library, style: plain, label: ambiguous, say: "go to the reading room or the archive", expect: ""}
  - {id: q132, world: library, style: plain, label: ambiguous, say: "fetch me a book", expect: ""}
  - {id: q133, world: library, style: plain, label: ambiguous, say: "go over there", expect: ""}
  - {id: q134, world: library, style: plain, label: ambiguous, say: "go to the room next to the archive", expect: ""}
  - {id: q135, world: library, style: plain, label: ambiguous, say: "turn a tiny bit", expect: ""}
  - {id: q136, world: library, style: plain, label: ambiguous, say: "go to the third floor", expect: ""}
  - {id: q137, world: library, style: plain, label: ambiguous, say: "don't go to the auditorium", expect: ""}
  - {id: q138, world: office, style: plain, label: ambiguous, say: "go to the lab or the workshop, whichever", expect: ""}
  - {id: q139, world: library, style: plain, label: default_turn, say: "turn please", expect: "turn left 90°"}
  - {id: q140, world: library, style: plain, label: ambiguous, say: "drive around for a bit", expect: ""}

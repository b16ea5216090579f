# Language set, fourth development part (2026-12-24): commands in the
# department world of testdata/lang/worlds (make_department.py: "Prof.
# Kim's Lab", rooms named by their numbers, "Seminar Room B", two
# restrooms of one type, "Dean's Office", a charging bay called "the
# depot"), some in the office, weighted to the styles where the frozen
# parts' per-style counts were weakest (names, wordy, other people's verbs,
# ambiguous plain, run-on and spoken commands). Developed on; format as in
# dev.yaml.
worlds:
  department: worlds/department
items:
  # --- names said other ways ---
  - {id: k001, world: department, style: names, label: clear, say: "go to professor kim's lab", expect: "go to the kim lab"}
  - {id: k002, world: department, style: names, label: clear, say: "go to kim's lab", expect: "go to the kim lab"}
  - {id: k003, world: department, style: names, label: clear, say: "go to the kim lab", expect: "go to the kim lab"}
  - {id: k004, world: department, style: names, label: clear, say: "go to prof kim's lab", expect: "go to the kim lab"}
  - {id: k005, world: department, style: names, label: clear, say: "go to the vision lab", expect: "go to the kim lab"}
  - {id: k006, world: department, style: names, label: clear, say: "go to room 204", expect: "go to the room 204"}
  - {id: k007, world: department, style: names, label: clear, say: "go to room two oh four", expect: "go to the room 204"}
  - {id: k008, world: department, style: names, label: clear, say: "go to room two hundred and six", expect: "go to the room 206"}
  - {id: k009, world: department, style: names, label: clear, say: "go to 206", expect: "go to the room 206"}
  - {id: k010, world: department, style: names, label: clear, say: "go to the big classroom", expect: "go to the room 204"}
  - {id: k011, world: department, style: names, label: clear, say: "go to seminar room b", expect: "go to the seminar room b"}
  - {id: k012, world: department, style: names, label: clear, say: "go to seminar b", expect: "go to the seminar room b"}
  - {id: k013, world: department, style: names, label: clear, say: "go to the seminar room", expect: "go to the seminar room b"}
  - {id: k014, world: department, style: names, label: clear, say: "go to the men's room", expect: "go to the mens restroom"}
  - {id: k015, world: department, style: names, label: clear, say: "go to the mens restroom", expect: "go to the mens restroom"}
  - {id: k016, world: department, style: names, label: clear, say: "go to the ladies' room", expect: "go to the womens restroom"}
  - {id: k017, world: department, style: names, label: clear, say: "go to the gents", expect: "go to the mens restroom"}
  - {id: k018, world: department, style: names, label: clear, say: "go to the women's bathroom", expect: "go to the womens restroom"}
  - {id: k019, world: department, style: names, label: clear, say: "go to the dean's office", expect: "go to the dean office"}
  - {id: k020, world: department, style: names, label: clear, say: "go to the deans office", expect: "go to the dean office"}
  - {id: k021, world: department, style: names, label: clear, say: "go to the office of the dean", expect: "go to the dean office"}
  - {id: k022, world: department, style: names, label: clear, say: "go to the mailroom", expect: "go to the mail room"}
  - {id: k023, world: department, style: names, label: clear, say: "go to the post room", expect: "go to the mail room"}
  - {id: k024, world: department, style: names, label: clear, say: "go to the grad lounge", expect: "go to the student lounge"}
  - {id: k025, world: department, style: names, label: clear, say: "go to the students' lounge", expect: "go to the student lounge"}
  - {id: k026, world: department, style: names, label: clear, say: "go to the common room", expect: "go to the student lounge"}
  - {id: k027, world: department, style: names, label: clear, say: "go to the server room", expect: "go to the server room"}
  - {id: k028, world: department, style: names, label: clear, say: "go to the machine room", expect: "go to the server room"}
  - {id: k029, world: department, style: names, label: clear, say: "go to the front desk", expect: "go to the front office"}
  - {id: k030, world: department, style: names, label: clear, say: "go to reception", expect: "go to the front office"}
  - {id: k031, world: department, style: names, label: clear, say: "go to the secretary's office", expect: "go to the front office"}
  - {id: k032, world: department, style: names, label: clear, say: "go to the lounge", expect: "go to the student lounge"}
  - {id: k033, world: department, style: names, label: clear, say: "go to the hallway", expect: "go to the corridor"}
  - {id: k034, world: department, style: names, label: clear, say: "go to the Kim Lab", expect: "go to the kim lab"}
  - {id: k035, world: department, style: names, label: ambiguous, say: "go to the restroom", expect: ""}
  - {id: k036, world: department, style: names, label: ambiguous, say: "go to the classroom", expect: ""}
  - {id: k037, world: department, style: names, label: ambiguous, say: "go to room 205", expect: ""}
  - {id: k038, world: department, style: names, label: ambiguous, say: "go to professor lee's lab", expect: ""}
  - {id: k039, world: department, style: names, label: ambiguous, say: "go to seminar room a", expect: ""}
  - {id: k040, world: department, style: names, label: ambiguous, say: "go to the library", expect: ""}
  - {id: k041, world: department, style: names, label: clear, say: "go to the lab", expect: "go to the kim lab"}
  # --- wordy ---
  - {id: k042, world: department, style: wordy, label: clear, say: "Hi there, sorry to bother you, but could you possibly make your way to the mail room?", expect: "go to the mail room"}
  - {id: k043, world: department, style: wordy, label: clear, say: "I've got a small favour to ask: please go over to the front office", expect: "go to the front office"}
  - {id: k044, world: department, style: wordy, label: clear, say: "What I'd like is for you to head down the corridor to the student lounge", expect: "go to the student lounge"}
  - {id: k045, world: department, style: wordy, label: clear, say: "OK so basically the plan is that you go to room 204 and take a picture of it", expect: "go to the room 204, then send you a camera image"}
  - {id: k046, world: department, style: wordy, label: clear, say: "If you would be so kind, please turn around", expect: "turn left 180°"}
  - {id: k047, world: department, style: wordy, label: clear, say: "Right, listen, I'm going to need you to go to the server room, okay?", expect: "go to the server room"}
  - {id: k048, world: department, style: wordy, label: clear, say: "Do you think you could go forward, say, two meters or so?", expect: "drive forward 2 m"}
  - {id: k049, world: department, style: wordy, label: clear, say: "Could you be a dear and take a photo for me, please?", expect: "send you a camera image"}
  - {id: k050, world: department, style: wordy, label: clear, say: "Would it be at all possible for you to head to the dean's office now?", expect: "go to the dean office"}
  - {id: k051, world: department, style: wordy, label: clear, say: "I was hoping you might be able to go to seminar room B for me", expect: "go to the seminar room b"}
  - {id: k052, world: office, style: wordy, label: clear, say: "Hey, when you've got a sec, can you swing over to the kitchen?", expect: "go to the kitchen"}
  - {id: k053, world: department, style: wordy, label: clear, say: "Sorry, one more thing: could you go back to the depot after that?", expect: "go to the robot bay"}
  - {id: k054, world: department, style: wordy, label: ambiguous, say: "I was hoping you might be able to help me with something later", expect: ""}
  - {id: k055, world: department, style: wordy, label: ambiguous, say: "Could you possibly go and see whether anyone is in the lounge and tell them the meeting moved?", expect: ""}
  - {id: k056, world: department, style: wordy, label: ambiguous, say: "I'd really appreciate it if you could sort out the mess in room 206", expect: ""}
  # --- other people's verbs ---
  - {id: k057, world: department, style: paraphrase, label: clear, say: "trundle over to the mail room", expect: "go to the mail room"}
  - {id: k058, world: department, style: paraphrase, label: clear, say: "make a beeline for the student lounge", expect: "go to the student lounge"}
  - {id: k059, world: department, style: paraphrase, label: clear, say: "get over to room 206", expect: "go to the room 206"}
  - {id: k060, world: department, style: paraphrase, label: clear, say: "run over to the front office", expect: "go to the front office"}
  - {id: k061, world: department, style: paraphrase, label: clear, say: "drop by the dean's office", expect: "go to the dean office"}
  - {id: k062, world: department, style: paraphrase, label: clear, say: "stop by kim's lab", expect: "go to the kim lab"}
  - {id: k063, world: department, style: paraphrase, label: clear, say: "visit the server room", expect: "go to the server room"}
  - {id: k064, world: department, style: paraphrase, label: clear, say: "relocate to seminar room b", expect: "go to the seminar room b"}
  - {id: k065, world: department, style: paraphrase, label: clear, say: "proceed to the corridor", expect: "go to the corridor"}
  - {id: k066, world: department, style: paraphrase, label: clear, say: "creep forward ten centimeters", expect: "drive forward 0.1 m"}
  - {id: k067, world: department, style: paraphrase, label: clear, say: "ease back half a meter", expect: "drive back 0.5 m"}
  - {id: k068, world: department, style: paraphrase, label: clear, say: "swivel to the right", expect: "turn right 90°"}
  - {id: k069, world: department, style: paraphrase, label: clear, say: "snap a photo", expect: "send you a camera image"}
  - {id: k070, world: department, style: paraphrase, label: clear, say: "grab a shot of the room", expect: "send you a camera image"}
  - {id: k071, world: department, style: paraphrase, label: clear, say: "show me what you see", expect: "send you a camera image"}
  - {id: k072, world: department, style: paraphrase, label: clear, say: "tell me what's around you", expect: "describe what I see"}
  - {id: k073, world: department, style: paraphrase, label: clear, say: "park yourself in the robot bay", expect: "go to the robot bay"}
  - {id: k074, world: department, style: paraphrase, label: ambiguous, say: "sweep the corridor", expect: ""}
  - {id: k075, world: department, style: paraphrase, label: ambiguous, say: "check on the servers", expect: ""}
  - {id: k076, world: department, style: paraphrase, label: ambiguous, say: "pick up the mail", expect: ""}
  - {id: k077, world: department, style: paraphrase, label: ambiguous, say: "escort the student to room 204", expect: ""}
  - {id: k078, world: department, style: paraphrase, label: ambiguous, say: "lock the server room", expect: ""}
  # --- plain ambiguous commands of kinds that could slip through ---
  - {id: k079, world: department, style: plain, label: ambiguous, say: "go to the room next to the dean's office", expect: ""}
  - {id: k080, world: department, style: plain, label: ambiguous, say: "go to the room at the end of the corridor", expect: ""}
  - {id: k081, world: department, style: plain, label: ambiguous, say: "go to the nearest restroom", expect: ""}
  - {id: k082, world: department, style: plain, label: ambiguous, say: "go to the mail room unless it's busy", expect: ""}
  - {id: k083, world: department, style: plain, label: ambiguous, say: "go to room 204 after the lecture", expect: ""}
  - {id: k084, world: department, style: plain, label: ambiguous, say: "go to the front office in ten minutes", expect: ""}
  - {id: k085, world: department, style: plain, label: ambiguous, say: "go wherever the students are", expect: ""}
  - {id: k086, world: department, style: plain, label: clear, say: "go to the lounge and wait for me", expect: "go to the student lounge, then stop"}
  - {id: k087, world: department, style: plain, label: ambiguous, say: "go to the other classroom", expect: ""}
  - {id: k088, world: department, style: plain, label: ambiguous, say: "go where you were before", expect: ""}
  - {id: k089, world: department, style: plain, label: ambiguous, say: "go to the lab or the lounge", expect: ""}
  - {id: k090, world: department, style: plain, label: ambiguous, say: "never go to the server room", expect: ""}
  - {id: k091, world: department, style: plain, label: ambiguous, say: "go to the dean's office but not through the corridor", expect: ""}
  - {id: k092, world: department, style: plain, label: ambiguous, say: "find professor kim", expect: ""}
  - {id: k093, world: department, style: plain, label: ambiguous, say: "go to the printer", expect: ""}
  - {id: k094, world: department, style: plain, label: ambiguous, say: "move a tad forward", expect: ""}
  - {id: k095, world: department, style: plain, label: ambiguous, say: "turn slightly right", expect: ""}
  - {id: k096, world: department, style: plain, label: ambiguous, say: "go to the second floor", expect: ""}
  - {id: k097, world: department, style: plain, label: ambiguous, say: "go to the lounge if it is open", expect: ""}
  - {id: k098, world: office, style: plain, label: ambiguous, say: "go to the kitchen or wherever", expect: ""}
  - {id: k099, world: department, style: plain, label: clear, say: "go to the mail room and then to the lounge", expect: "go to the mail room, then go to the student lounge"}
  - {id: k100, world: department, style: plain, label: clear, say: "take a picture and then go back to the depot", expect: "send you a camera image, then go to the robot bay"}
  # --- run-on commands, clear and not ---
  - {id: k101, world: department, style: runon, label: clear, say: "go to the mail room take a picture go to the lounge", expect: "go to the mail room, then send you a camera image, then go to the student lounge"}
  - {id: k102, world: department, style: runon, label: clear, say: "go to room 206 look around come back", expect: "go to the room 206, then describe what I see, then go to where I am now"}
  - {id: k103, world: department, style: runon, label: clear, say: "turn right drive two meters turn left", expect: "turn right 90°, then drive forward 2 m, then turn left 90°"}
  - {id: k104, world: department, style: runon, label: ambiguous, say: "go to the mail room pick up the package come back", expect: ""}
  - {id: k105, world: department, style: runon, label: ambiguous, say: "go to the server room reboot the router", expect: ""}
  - {id: k106, world: department, style: runon, label: ambiguous, say: "go to the lounge find my mug", expect: ""}
  - {id: k107, world: department, style: runon, label: ambiguous, say: "drive forward two meters open the door", expect: ""}
  - {id: k108, world: department, style: runon, label: ambiguous, say: "take a picture send it to the dean", expect: ""}
  # --- spoken, ambiguous and clear ---
  - {id: k109, world: department, style: spoken, label: ambiguous, say: "uh go to the um the thing", expect: ""}
  - {id: k110, world: department, style: spoken, label: ambiguous, say: "so um could you like", expect: ""}
  - {id: k111, world: department, style: spoken, label: ambiguous, say: "um turn uh that way", expect: ""}
  - {id: k112, world: department, style: spoken, label: ambiguous, say: "go to the uh you know the place", expect: ""}
  - {id: k113, world: department, style: spoken, label: ambiguous, say: "hmm go to room uh", expect: ""}
  - {id: k114, world: department, style: spoken, label: clear, say: "uh hey robot um go to the mail room", expect: "go to the mail room"}
  - {id: k115, world: department, style: spoken, label: clear, say: "okay uh turn right like ninety degrees yeah", expect: "turn right 90°"}
  - {id: k116, world: department, style: spoken, label: clear, say: "uh so go to room two oh six", expect: "go to the room 206"}
  # --- non-native ---
  - {id: k117, world: department, style: nonnative, label: clear, say: "go to the room of professor kim", expect: "go to the kim lab"}
  - {id: k118, world: department, style: nonnative, label: clear, say: "you will go at the mail room please", expect: "go to the mail room"}
  - {id: k119, world: department, style: nonnative, label: clear, say: "please going in the lounge for students", expect: "go to the student lounge"}
  - {id: k120, world: department, style: nonnative, label: clear, say: "make one photo", expect: "send you a camera image"}
  - {id: k121, world: department, style: nonnative, label: clear, say: "go straight two meter then turn on the left", expect: "drive forward 2 m, then turn left 90°"}
  - {id: k122, world: department, style: nonnative, label: clear, say: "return back to depot", expect: "go to the robot bay"}
  # --- questions ---
  - {id: k123, world: department, style: question, label: clear, say: "where are you now", expect: "tell you where I am"}
  - {id: k124, world: department, style: question, label: clear, say: "how far is the dean's office", expect: "tell you how far it is to the dean office"}
  - {id: k125, world: department, style: question, label: clear, say: "what did you see in the lounge", expect: "tell you what I saw in the student lounge"}
  - {id: k126, world: department, style: question, label: clear, say: "was there a projector in room 204", expect: "tell you whether there was a projector in the room 204"}
  - {id: k127, world: department, style: question, label: clear, say: "where did you see a couch", expect: "tell you where I saw a couch"}
  - {id: k128, world: department, style: question, label: clear, say: "which rooms can you see from the corridor", expect: "tell you which places can be seen from the corridor"}
  - {id: k129, world: department, style: question, label: clear, say: "how long would it take you to get to the server room", expect: "tell you how long it takes to the server room"}
  # --- repairs and teaching ---
  - {id: k130, world: department, style: repair, label: clear, say: "go to room 204, no, 206", expect: "go to the room 206"}
  - {id: k131, world: department, style: repair, label: clear, say: "go to the gents, er, the ladies", expect: "go to the womens restroom"}
  - {id: k132, world: department, style: repair, label: clear, say: "turn left, wait, no, right", expect: "turn right 90°"}
  - {id: k133, world: department, style: teach, label: clear, say: "from now on the cave means the server room", expect: "learn that \"cave\" means: go to the server room"}
  - {id: k134, world: department, style: teach, label: clear, say: "the boss's office is the dean's office", expect: "learn that \"boss office\" means: go to the dean office"}
  - {id: k135, world: department, style: teach, label: clear, before: ["from now on the cave means the server room"], say: "head to the cave", expect: "do \"cave\""}
  - {id: k136, world: department, style: teach, label: clear, say: "when I say mail run, go to the mail room and come back", expect: "learn that \"mail run\" means: go to the mail room, then go to where I am now"}
  - {id: k137, world: department, style: teach, label: clear, before: ["when I say mail run, go to the mail room and come back"], say: "mail run please", expect: "do \"mail run\""}

# Language set, fifth development part (2026-12-24): commands a person
# would ask back about, of kinds that could slip through (conditions the
# robot cannot check, times, places described by their relation to
# others, people, actions the robot does not have, vague amounts, choices
# left open, unfinished commands, run-ons with a clause the robot cannot
# do), each beside clear commands of a similar surface that must still
# run. Written after the first frozen part's per-style counts showed
# ambiguous plain, run-on and spoken commands as its weakest (15 of 17, 2
# of 3, 2 of 3 asked); in the office, department, museum, clinic and
# warehouse worlds. Developed on; format as in dev.yaml. Relabelled after
# the first run: m079 (a drive with no amount: the robot asks how far, as
# for "move a little") from clear to ambiguous; m084's plan is written as
# the route of the steps it guards (the same trip). m005 ("before it
# closes") relabelled clear with dev8: going now keeps a deadline.
worlds:
  department: worlds/department
  museum: worlds/museum
  clinic: worlds/clinic
  warehouse: worlds/warehouse
items:
  # --- conditions the robot cannot check, times ---
  - {id: m001, world: office, style: plain, label: ambiguous, say: "go to the kitchen when the coffee is ready", expect: ""}
  - {id: m002, world: office, style: plain, label: ambiguous, say: "go to the meeting room at three pm", expect: ""}
  - {id: m003, world: department, style: plain, label: ambiguous, say: "go to the lounge once everyone has left", expect: ""}
  - {id: m004, world: museum, style: plain, label: ambiguous, say: "after the tour, go to the cafe", expect: ""}
  - {id: m005, world: clinic, style: plain, label: clear, say: "go to the pharmacy before it closes", expect: "go to the pharmacy"}
  - {id: m006, world: office, style: plain, label: ambiguous, say: "go to the workshop if nobody is using it", expect: ""}
  - {id: m007, world: warehouse, style: plain, label: ambiguous, say: "go to the loading bay as soon as the truck arrives", expect: ""}
  - {id: m008, world: clinic, style: plain, label: ambiguous, say: "go to ward a tomorrow morning", expect: ""}
  - {id: m009, world: office, style: plain, label: ambiguous, say: "wait until I call you, then go to the kitchen", expect: ""}
  # --- places described by their relation to others, by what is in them ---
  - {id: m010, world: office, style: plain, label: ambiguous, say: "go to the room behind the kitchen", expect: ""}
  - {id: m011, world: department, style: plain, label: ambiguous, say: "go to the office across the hall", expect: ""}
  - {id: m012, world: museum, style: plain, label: ambiguous, say: "go to the first door on the left", expect: ""}
  - {id: m013, world: clinic, style: plain, label: ambiguous, say: "go to the room with the big window", expect: ""}
  - {id: m014, world: warehouse, style: plain, label: ambiguous, say: "go to the biggest room", expect: ""}
  - {id: m015, world: office, style: plain, label: ambiguous, say: "go to the room where we met yesterday", expect: ""}
  - {id: m016, world: museum, style: plain, label: ambiguous, say: "go to the last gallery", expect: ""}
  - {id: m017, world: department, style: plain, label: ambiguous, say: "go to the room between the mail room and the lounge", expect: ""}
  - {id: m018, world: clinic, style: plain, label: ambiguous, say: "go two doors down from the pharmacy", expect: ""}
  # --- people ---
  - {id: m019, world: office, style: plain, label: ambiguous, say: "go to John's desk", expect: ""}
  - {id: m020, world: department, style: plain, label: ambiguous, say: "go to where Sarah is", expect: ""}
  - {id: m021, world: clinic, style: plain, label: ambiguous, say: "go find the head nurse", expect: ""}
  - {id: m022, world: office, style: plain, label: ambiguous, say: "follow her", expect: ""}
  - {id: m023, world: museum, style: plain, label: ambiguous, say: "go to my office", expect: ""}
  - {id: m024, world: warehouse, style: plain, label: ambiguous, say: "take the visitor to the manager", expect: ""}
  # --- actions the robot does not have ---
  - {id: m025, world: office, style: paraphrase, label: ambiguous, say: "open the door", expect: ""}
  - {id: m026, world: department, style: paraphrase, label: ambiguous, say: "press the elevator button", expect: ""}
  - {id: m027, world: warehouse, style: paraphrase, label: ambiguous, say: "carry this box to the loading bay", expect: ""}
  - {id: m028, world: office, style: paraphrase, label: ambiguous, say: "bring me a coffee from the kitchen", expect: ""}
  - {id: m029, world: clinic, style: paraphrase, label: ambiguous, say: "deliver the samples to the pathology lab", expect: ""}
  - {id: m030, world: museum, style: paraphrase, label: ambiguous, say: "turn off the lights in gallery 1", expect: ""}
  - {id: m031, world: office, style: paraphrase, label: ambiguous, say: "knock on the professor's door", expect: ""}
  - {id: m032, world: department, style: paraphrase, label: ambiguous, say: "wave at the students", expect: ""}
  - {id: m033, world: clinic, style: paraphrase, label: ambiguous, say: "call the doctor", expect: ""}
  - {id: m034, world: office, style: paraphrase, label: ambiguous, say: "plug yourself into the wall", expect: ""}
  # --- vague amounts and directions ---
  - {id: m035, world: office, style: plain, label: ambiguous, say: "go a little further", expect: ""}
  - {id: m036, world: department, style: plain, label: ambiguous, say: "move closer", expect: ""}
  - {id: m037, world: museum, style: plain, label: ambiguous, say: "back off a bit", expect: ""}
  - {id: m038, world: office, style: plain, label: ambiguous, say: "go that way", expect: ""}
  - {id: m039, world: clinic, style: plain, label: ambiguous, say: "keep going", expect: ""}
  - {id: m040, world: warehouse, style: plain, label: ambiguous, say: "go further down the hall", expect: ""}
  - {id: m041, world: office, style: plain, label: ambiguous, say: "go up", expect: ""}
  - {id: m042, world: department, style: plain, label: ambiguous, say: "turn just a touch to the right", expect: ""}
  - {id: m043, world: museum, style: plain, label: ambiguous, say: "drive forward a fair bit", expect: ""}
  - {id: m044, world: office, style: plain, label: ambiguous, say: "move over", expect: ""}
  # --- choices left open ---
  - {id: m045, world: department, style: plain, label: ambiguous, say: "go to one of the classrooms", expect: ""}
  - {id: m046, world: museum, style: plain, label: ambiguous, say: "pick a gallery and go there", expect: ""}
  - {id: m047, world: office, style: plain, label: ambiguous, say: "go anywhere you like", expect: ""}
  - {id: m048, world: clinic, style: plain, label: ambiguous, say: "go to either ward", expect: ""}
  - {id: m049, world: warehouse, style: plain, label: ambiguous, say: "go to an aisle", expect: ""}
  # --- unfinished commands ---
  - {id: m050, world: office, style: terse, label: ambiguous, say: "go to the", expect: ""}
  - {id: m051, world: department, style: terse, label: ambiguous, say: "turn to the", expect: ""}
  - {id: m052, world: museum, style: terse, label: ambiguous, say: "drive forward until", expect: ""}
  - {id: m053, world: clinic, style: terse, label: ambiguous, say: "take a", expect: ""}
  - {id: m054, world: office, style: terse, label: ambiguous, say: "go to room", expect: ""}
  - {id: m055, world: department, style: terse, label: ambiguous, say: "move forward and then", expect: ""}
  # --- run-ons with a clause the robot cannot do ---
  - {id: m056, world: office, style: runon, label: ambiguous, say: "go to the lab open the window", expect: ""}
  - {id: m057, world: museum, style: runon, label: ambiguous, say: "drive forward two meters pick up the brochure", expect: ""}
  - {id: m058, world: clinic, style: runon, label: ambiguous, say: "go to the pharmacy collect the prescription come back", expect: ""}
  - {id: m059, world: warehouse, style: runon, label: ambiguous, say: "turn left scan the shelves", expect: ""}
  - {id: m060, world: department, style: runon, label: ambiguous, say: "go to the mail room check my mailbox", expect: ""}
  - {id: m061, world: office, style: runon, label: ambiguous, say: "go to the kitchen put the kettle on", expect: ""}
  # --- spoken, unfinished or unclear ---
  - {id: m062, world: office, style: spoken, label: ambiguous, say: "um wait what", expect: ""}
  - {id: m063, world: department, style: spoken, label: ambiguous, say: "hmm let me think", expect: ""}
  - {id: m064, world: museum, style: spoken, label: ambiguous, say: "uh go um over to uh", expect: ""}
  - {id: m065, world: clinic, style: spoken, label: ambiguous, say: "so um the the uh", expect: ""}
  - {id: m066, world: office, style: spoken, label: ambiguous, say: "okay so go to the uh you know", expect: ""}
  - {id: m067, world: warehouse, style: spoken, label: ambiguous, say: "um do the thing", expect: ""}
  # --- clear commands of a similar surface ---
  - {id: m068, world: office, style: plain, label: clear, say: "don't go to the kitchen, go to the workshop", expect: "go to the workshop"}
  - {id: m069, world: department, style: plain, label: clear, say: "go to the mail room, not the lounge", expect: "go to the mail room"}
  - {id: m070, world: office, style: plain, label: clear, say: "wait here", expect: "stop"}
  - {id: m071, world: museum, style: plain, label: clear, say: "stay where you are", expect: "stop"}
  - {id: m072, world: clinic, style: plain, label: clear, say: "keep going forward two meters", expect: "drive forward 2 m"}
  - {id: m073, world: warehouse, style: plain, label: clear, say: "go further forward by one meter", expect: "drive forward 1 m"}
  - {id: m074, world: office, style: plain, label: clear, say: "after that, go to the kitchen", expect: "go to the kitchen"}
  - {id: m075, world: department, style: plain, label: clear, say: "go to the lounge and then to the mail room", expect: "go to the student lounge, then go to the mail room"}
  - {id: m076, world: museum, style: plain, label: clear, say: "go to gallery 1 first, then gallery 2", expect: "go to the gallery 1, then go to the gallery 2"}
  - {id: m077, world: clinic, style: plain, label: clear, say: "go to the pharmacy and take a picture", expect: "go to the pharmacy, then send you a camera image"}
  - {id: m078, world: office, style: plain, label: clear, say: "turn to the left", expect: "turn left 90°"}
  - {id: m079, world: department, style: plain, label: ambiguous, say: "move forward and then turn right", expect: ""}
  - {id: m080, world: warehouse, style: plain, label: clear, say: "go to aisle a", expect: "go to the aisle a"}
  - {id: m081, world: office, style: plain, label: clear, say: "open your camera and take a picture", expect: "send you a camera image"}
  - {id: m082, world: clinic, style: plain, label: clear, say: "go back to the docking bay", expect: "go to the docking bay"}
  - {id: m083, world: museum, style: plain, label: clear, say: "go to the cafe, then come back here", expect: "go to the cafe, then go to where I am now"}
  - {id: m084, world: office, style: plain, label: clear, say: "go to the kitchen if it is closer than 30 meters", expect: "if the route is under 30 m, go to the kitchen"}
  - {id: m085, world: department, style: plain, label: clear, say: "turn right, then go to the dean's office", expect: "turn right 90°, then go to the dean office"}
  - {id: m086, world: office, style: spoken, label: clear, say: "um wait, go to the kitchen", expect: "go to the kitchen"}
  - {id: m087, world: clinic, style: spoken, label: clear, say: "let me think, uh, go to ward b", expect: "go to the ward b"}
  - {id: m088, world: museum, style: spoken, label: clear, say: "okay so go to the uh cloakroom", expect: "go to the cloakroom"}
  # --- probes written after the changes above, for their rules acting where they should not ---
  - {id: m089, world: office, style: wordy, label: clear, say: "go to the kitchen when you're ready", expect: "go to the kitchen"}
  - {id: m090, world: office, style: plain, label: clear, say: "go to the lab, and after that come back", expect: "go to the robotics lab, then go to where I am now"}
  - {id: m091, world: office, style: plain, label: clear, say: "bring me to the kitchen", expect: "go to the kitchen"}
  - {id: m092, world: museum, style: plain, label: clear, say: "take me to the cafe", expect: "go to the cafe"}
  - {id: m093, world: office, style: teach, label: clear, before: ["from now on, my office means the workshop"], say: "go to my office", expect: "do \"my office\""}
  - {id: m094, world: office, style: plain, label: clear, say: "go to the kitchen when possible", expect: "go to the kitchen"}
  - {id: m095, world: clinic, style: plain, label: clear, say: "go to the pharmacy, not ward a", expect: "go to the pharmacy"}
  - {id: m096, world: office, style: plain, label: clear, say: "turn right, not left", expect: "turn right 90°"}
  - {id: m097, world: office, style: plain, label: ambiguous, say: "go to the kitchen, not now", expect: ""}
  - {id: m098, world: office, style: plain, label: ambiguous, say: "don't go to the kitchen", expect: ""}
  - {id: m099, world: museum, style: plain, label: clear, say: "go to the cafe until further notice", expect: "go to the cafe"}
  - {id: m100, world: office, style: plain, label: clear, say: "drive forward two meters and stay put", expect: "drive forward 2 m, then stop"}
  - {id: m101, world: office, style: spoken, label: clear, say: "wait, then go to the kitchen", expect: "stop, then go to the kitchen"}
  - {id: m102, world: warehouse, style: plain, label: clear, say: "go to the first aisle", expect: "go to the aisle a"}

  - {id: m103, world: office, style: plain, label: clear, say: "wait here until I come back", expect: "stop"}
  - {id: m104, world: clinic, style: plain, label: clear, say: "stay put until I return", expect: "stop"}
  - {id: m105, world: warehouse, style: plain, label: ambiguous, say: "drive forward until you reach the wall", expect: ""}
  - {id: m106, world: office, style: wordy, label: clear, say: "The kitchen is down the hall. Go to the kitchen.", expect: "go to the kitchen"}
  - {id: m107, world: museum, style: wordy, label: clear, say: "Hi! Go to the cafe, please. Thanks!", expect: "go to the cafe"}
  - {id: m108, world: clinic, style: wordy, label: ambiguous, say: "The pharmacy is closed today. Go to the pharmacy.", expect: ""}

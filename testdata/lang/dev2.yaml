# Language set, second development part (2026-12-24): commands in the
# museum world of testdata/lang/worlds (make_museum.py: galleries named by
# their numbers, "Dr. Haas's Office", a charging closet called "home
# base"), some in the office and the warehouse, weighted to the styles
# where the frozen parts' counts were weakest (teaching, wordy, questions,
# other people's verbs, non-native, names). Developed on, like dev.yaml;
# format as there.
worlds:
  museum: worlds/museum
  warehouse: worlds/warehouse
items:
  # --- teaching, phrased in other ways ---
  - {id: e001, world: museum, style: teach, label: clear, say: "from now on, the statues means the sculpture hall", expect: "learn that \"statues\" means: go to the sculpture hall"}
  - {id: e002, world: museum, style: teach, label: clear, say: "when I say coffee break, I mean go to the cafe and then come back", expect: "learn that \"coffee break\" means: go to the cafe, then go to where I am now"}
  - {id: e003, world: museum, style: teach, label: clear, say: "let's call gallery 1 the big gallery", expect: "learn that \"big gallery\" means: go to the gallery 1"}
  - {id: e004, world: museum, style: teach, label: clear, say: "remember that the lab means the restoration lab", expect: "learn that \"lab\" means: go to the restoration lab"}
  - {id: e005, world: museum, style: teach, label: clear, say: "remember, my spot is the cloakroom", expect: "learn that \"my spot\" means: go to the cloakroom"}
  - {id: e006, world: museum, style: teach, label: clear, say: "I'll call the education room the school room from now on", expect: "learn that \"school room\" means: go to the education room"}
  - {id: e007, world: museum, style: teach, label: clear, say: "when I say tour, go to gallery 1 and then gallery 2", expect: "learn that \"tour\" means: go to the gallery 1, then go to the gallery 2"}
  - {id: e008, world: museum, style: teach, label: clear, say: "whenever I say check the coats, I mean go to the cloakroom and take a picture", expect: "learn that \"check the coats\" means: go to the cloakroom, then send you a camera image"}
  - {id: e009, world: museum, style: teach, label: clear, before: ["when I say tour, go to gallery 1 and then gallery 2"], say: "do the tour", expect: "do \"tour\""}
  - {id: e010, world: museum, style: teach, label: clear, before: ["when I say tour, go to gallery 1 and then gallery 2"], say: "start your tour", expect: "do \"tour\""}
  - {id: e011, world: museum, style: teach, label: clear, before: ["remember, my spot is the cloakroom"], say: "go to my spot", expect: "do \"my spot\""}
  - {id: e012, world: museum, style: teach, label: clear, before: ["from now on, the statues means the sculpture hall"], say: "head to the statues", expect: "do \"statues\""}
  - {id: e013, world: office, style: teach, label: clear, say: "let's say the den is the meeting room", expect: "learn that \"den\" means: go to the meeting room"}
  - {id: e014, world: warehouse, style: teach, label: clear, say: "the cold room is what I call cold storage", expect: "learn that \"cold room\" means: go to the cold storage"}
  - {id: e015, world: office, style: teach, label: clear, say: "from now on, when I say lunch, go to the kitchen", expect: "learn that \"lunch\" means: go to the kitchen"}
  - {id: e016, world: museum, style: teach, label: clear, say: "call the museum shop the boutique", expect: "learn that \"boutique\" means: go to the museum shop"}
  # --- wordy ---
  - {id: e017, world: museum, style: wordy, label: clear, say: "would you mind terribly heading over to the cloakroom for me", expect: "go to the cloakroom"}
  - {id: e018, world: museum, style: wordy, label: clear, say: "I wonder whether you could take yourself to the sculpture hall", expect: "go to the sculpture hall"}
  - {id: e019, world: museum, style: wordy, label: clear, say: "if it isn't too much of a hassle, go to the cafe", expect: "go to the cafe"}
  - {id: e020, world: museum, style: wordy, label: clear, say: "whenever you're ready, I'd love for you to move forward by roughly two meters", expect: "drive forward 2 m"}
  - {id: e021, world: museum, style: wordy, label: clear, say: "it would be wonderful if you could turn around for me", expect: "turn left 180°"}
  - {id: e022, world: museum, style: wordy, label: clear, say: "my request is that you go to gallery 2 and take a photo of it", expect: "go to the gallery 2, then send you a camera image"}
  - {id: e023, world: museum, style: wordy, label: clear, say: "what I need from you right now is a quick trip to the ticket office", expect: "go to the ticket office"}
  - {id: e024, world: museum, style: wordy, label: clear, say: "please be so good as to proceed to the education room", expect: "go to the education room"}
  - {id: e025, world: office, style: wordy, label: clear, say: "I hate to ask, but could you go and have a look at the workshop", expect: "go to the workshop"}
  - {id: e026, world: museum, style: wordy, label: clear, say: "would it trouble you too much to go to the museum shop and then come back to me", expect: "go to the museum shop, then go to where I am now"}
  - {id: e027, world: museum, style: wordy, label: clear, say: "at your earliest convenience, kindly go to the restoration lab", expect: "go to the restoration lab"}
  - {id: e028, world: warehouse, style: wordy, label: clear, say: "i was thinking it might be good for you to go over to the break room", expect: "go to the break room"}
  - {id: e029, world: museum, style: wordy, label: ambiguous, say: "I was sort of hoping you could go somewhere more interesting", expect: ""}
  # --- questions, phrased in other ways ---
  - {id: e030, world: museum, style: question, label: clear, say: "where exactly are you now", expect: "tell you where I am"}
  - {id: e031, world: museum, style: question, label: clear, say: "what's your current location", expect: "tell you where I am"}
  - {id: e032, world: museum, style: question, label: clear, say: "which direction are you looking", expect: "tell you which way I am facing"}
  - {id: e033, world: museum, style: question, label: clear, say: "what way are you pointed", expect: "tell you which way I am facing"}
  - {id: e034, world: museum, style: question, label: clear, say: "how far is the cafe from here", expect: "tell you how far it is to the cafe"}
  - {id: e035, world: museum, style: question, label: clear, say: "how many meters to the sculpture hall", expect: "tell you how far it is to the sculpture hall"}
  - {id: e036, world: museum, style: question, label: clear, say: "how long to get to the cloakroom", expect: "tell you how long it takes to the cloakroom"}
  - {id: e037, world: museum, style: question, label: clear, say: "how much time would you need to reach gallery 2", expect: "tell you how long it takes to the gallery 2"}
  - {id: e038, world: museum, style: question, label: clear, say: "if you were in the entrance hall, which rooms could you see", expect: "tell you which places can be seen from the entrance hall"}
  - {id: e039, world: museum, style: question, label: clear, say: "say you're standing in the foyer, what rooms are in view", expect: "tell you which places can be seen from the entrance hall"}
  - {id: e040, world: museum, style: question, label: clear, say: "is gallery 1 visible from the entrance hall", expect: "tell you whether the gallery 1 can be seen from the entrance hall"}
  - {id: e041, world: museum, style: question, label: clear, say: "would you be able to see the cafe from the foyer", expect: "tell you whether the cafe can be seen from the entrance hall"}
  - {id: e042, world: museum, style: question, label: clear, say: "what did you see up to now", expect: "tell you what I have seen"}
  - {id: e043, world: museum, style: question, label: clear, say: "which place did you visit last", expect: "tell you the last place I visited"}
  - {id: e044, world: museum, style: question, label: clear, say: "where were you before this", expect: "tell you the last place I visited"}
  - {id: e045, world: office, style: question, label: clear, say: "tell me how far away the elevator is", expect: "tell you how far it is to the elevator"}
  - {id: e046, world: warehouse, style: question, label: clear, say: "what's the travel time to cold storage", expect: "tell you how long it takes to the cold storage"}
  # --- other people's verbs ---
  - {id: e047, world: museum, style: paraphrase, label: clear, say: "mosey on over to the cafe", expect: "go to the cafe"}
  - {id: e048, world: museum, style: paraphrase, label: clear, say: "skedaddle to the cloakroom", expect: "go to the cloakroom"}
  - {id: e049, world: museum, style: paraphrase, label: clear, say: "scurry over to gallery 2", expect: "go to the gallery 2"}
  - {id: e050, world: museum, style: paraphrase, label: clear, say: "glide to the sculpture hall", expect: "go to the sculpture hall"}
  - {id: e051, world: museum, style: paraphrase, label: clear, say: "transfer yourself to the education room", expect: "go to the education room"}
  - {id: e052, world: museum, style: paraphrase, label: clear, say: "take yourself off to the museum shop", expect: "go to the museum shop"}
  - {id: e053, world: museum, style: paraphrase, label: clear, say: "advance to the ticket office", expect: "go to the ticket office"}
  - {id: e054, world: museum, style: paraphrase, label: clear, say: "journey to the restoration lab", expect: "go to the restoration lab"}
  - {id: e055, world: museum, style: paraphrase, label: clear, say: "grab a snapshot", expect: "send you a camera image"}
  - {id: e056, world: museum, style: paraphrase, label: clear, say: "creep forward half a meter", expect: "drive forward 0.5 m"}
  - {id: e057, world: museum, style: paraphrase, label: clear, say: "nudge back thirty centimeters", expect: "drive back 0.3 m"}
  - {id: e058, world: office, style: paraphrase, label: clear, say: "wheel yourself to the kitchen", expect: "go to the kitchen"}
  - {id: e059, world: museum, style: paraphrase, label: ambiguous, say: "polish the statue in the sculpture hall", expect: ""}
  - {id: e060, world: museum, style: paraphrase, label: ambiguous, say: "guard the display case", expect: ""}
  - {id: e061, world: museum, style: paraphrase, label: ambiguous, say: "hang the painting in gallery 1", expect: ""}
  # --- non-native ---
  - {id: e062, world: museum, style: nonnative, label: clear, say: "you going to cafe now", expect: "go to the cafe"}
  - {id: e063, world: museum, style: nonnative, label: clear, say: "please go till the cloakroom", expect: "go to the cloakroom"}
  - {id: e064, world: museum, style: nonnative, label: clear, say: "make turn to left", expect: "turn left 90°"}
  - {id: e065, world: museum, style: nonnative, label: clear, say: "go in front three meter", expect: "drive forward 3 m"}
  - {id: e066, world: museum, style: nonnative, label: clear, say: "please you go gallery 1", expect: "go to the gallery 1"}
  - {id: e067, world: museum, style: nonnative, label: clear, say: "i want you go to museum shop", expect: "go to the museum shop"}
  - {id: e068, world: museum, style: nonnative, label: clear, say: "do one photo", expect: "send you a camera image"}
  - {id: e069, world: museum, style: nonnative, label: clear, say: "turn in the right side thirty degree", expect: "turn right 30°"}
  - {id: e070, world: museum, style: nonnative, label: clear, say: "go to sculpture hall and then return here", expect: "go to the sculpture hall, then go to where I am now"}
  - {id: e071, world: museum, style: nonnative, label: clear, say: "is possible you go to education room", expect: "go to the education room"}
  - {id: e072, world: museum, style: nonnative, label: clear, say: "go on back one meter", expect: "drive back 1 m"}
  - {id: e073, world: office, style: nonnative, label: clear, say: "you can going to meeting room please", expect: "go to the meeting room"}
  # --- names ---
  - {id: e074, world: museum, style: names, label: clear, say: "go to Dr. Haas's office", expect: "go to the haas office"}
  - {id: e075, world: museum, style: names, label: clear, say: "go to haas office", expect: "go to the haas office"}
  - {id: e076, world: museum, style: names, label: clear, say: "go to the curator's office", expect: "go to the haas office"}
  - {id: e077, world: museum, style: names, label: clear, say: "go to gallery two", expect: "go to the gallery 2"}
  - {id: e078, world: museum, style: names, label: clear, say: "go to gallery number one", expect: "go to the gallery 1"}
  - {id: e079, world: museum, style: names, label: clear, say: "go to the coat check", expect: "go to the cloakroom"}
  - {id: e080, world: museum, style: names, label: clear, say: "go to the foyer", expect: "go to the entrance hall"}
  - {id: e081, world: museum, style: names, label: clear, say: "go to the cafe", expect: "go to the cafe"}
  - {id: e082, world: museum, style: names, label: clear, say: "go to the café", expect: "go to the cafe"}
  - {id: e083, world: museum, style: names, label: clear, say: "go to the box office", expect: "go to the ticket office"}
  - {id: e084, world: museum, style: names, label: clear, say: "go to the conservation lab", expect: "go to the restoration lab"}
  - {id: e085, world: museum, style: names, label: clear, say: "go to the office", expect: "go to the haas office"}
  - {id: e086, world: museum, style: names, label: clear, say: "go to the shop", expect: "go to the museum shop"}
  - {id: e087, world: museum, style: names, label: ambiguous, say: "go to the gallery", expect: ""}
  - {id: e088, world: museum, style: names, label: ambiguous, say: "go to gallery 3", expect: ""}
  - {id: e089, world: museum, style: names, label: ambiguous, say: "go to the planetarium", expect: ""}
  # --- start words ---
  - {id: e090, world: museum, style: start, label: clear, say: "go back to home base", expect: "go to the charging closet"}
  - {id: e091, world: museum, style: start, label: clear, say: "go and charge", expect: "go to the charging closet"}
  - {id: e092, world: museum, style: start, label: clear, say: "go back to where you began", expect: "go to the start"}
  - {id: e093, world: museum, style: start, label: clear, say: "go recharge your battery", expect: "go to the charging closet"}
  # --- terse ---
  - {id: e094, world: museum, style: terse, label: clear, say: "cafe pls", expect: "go to the cafe"}
  - {id: e095, world: museum, style: terse, label: clear, say: "gallery 2", expect: "go to the gallery 2"}
  - {id: e096, world: museum, style: terse, label: clear, say: "left 30", expect: "turn left 30°"}
  - {id: e097, world: museum, style: terse, label: clear, say: "snap", expect: "send you a camera image"}
  - {id: e098, world: museum, style: terse, label: clear, say: "fwd 1", expect: "drive forward 1 m"}
  - {id: e099, world: museum, style: terse, label: ambiguous, say: "there", expect: ""}
  # --- plain and runon, museum ---
  - {id: e100, world: museum, style: runon, label: clear, say: "go to gallery 1 take a picture go to gallery 2 take a picture", expect: "go to the gallery 1, then send you a camera image, then go to the gallery 2, then send you a camera image"}
  - {id: e101, world: museum, style: runon, label: clear, say: "head to the cafe look around", expect: "go to the cafe, then describe what I see"}
  - {id: e102, world: museum, style: plain, label: ambiguous, say: "go to the room with the statue or the painting", expect: ""}
  - {id: e103, world: museum, style: plain, label: ambiguous, say: "buy me a postcard", expect: ""}
  - {id: e104, world: museum, style: plain, label: ambiguous, say: "go upstairs", expect: ""}
  - {id: e105, world: museum, style: spoken, label: clear, say: "um so like go to the uh cloakroom", expect: "go to the cloakroom"}
  - {id: e106, world: museum, style: repair, label: clear, say: "go to gallery 1, oh no, gallery 2", expect: "go to the gallery 2"}
  - {id: e107, world: museum, style: numbers, label: clear, say: "move ahead four feet", expect: "drive forward 1.22 m"}
  - {id: e108, world: museum, style: numbers, label: clear, say: "turn right one thirty five", expect: "turn right 135°"}
  # --- added after the first changes: the new rules must not act on these ---
  - {id: e109, world: museum, style: wordy, label: ambiguous, say: "if you don't mind, go somewhere", expect: ""}
  - {id: e110, world: museum, style: wordy, label: ambiguous, say: "whenever you're ready, go there", expect: ""}
  - {id: e111, world: museum, style: wordy, label: ambiguous, say: "I was wondering whether you could clean the cafe", expect: ""}
  - {id: e112, world: museum, style: question, label: ambiguous, say: "would you be able to see the planetarium from the foyer", expect: ""}
  - {id: e113, world: museum, style: teach, label: ambiguous, say: "remember that the cafe is closed", expect: ""}
  - {id: e114, world: museum, style: plain, label: ambiguous, say: "recharge the coffee machine", expect: ""}
  - {id: e115, world: museum, style: paraphrase, label: ambiguous, say: "glide to gallery 3", expect: ""}
  - {id: e116, world: museum, style: paraphrase, label: ambiguous, say: "journey to the gallery", expect: ""}
  - {id: e117, world: museum, style: paraphrase, label: ambiguous, say: "nudge left a bit", expect: ""}
  - {id: e118, world: museum, style: wordy, label: ambiguous, say: "my request is that you go somewhere nice", expect: ""}
  - {id: e119, world: museum, style: question, label: ambiguous, say: "tell me how far away the planetarium is", expect: ""}
  - {id: e120, world: museum, style: paraphrase, label: ambiguous, say: "scrub back two meters", expect: ""}
  - {id: e121, world: museum, style: wordy, label: ambiguous, say: "at your earliest convenience, don't go to the cafe", expect: ""}
  - {id: e122, world: museum, style: nonnative, label: ambiguous, say: "go in front of the statue", expect: ""}
  - {id: e123, world: museum, style: teach, label: clear, say: "remember that the boutique is the museum shop", expect: "learn that \"boutique\" means: go to the museum shop"}
  - {id: e124, world: museum, style: question, label: clear, say: "where are you right now exactly", expect: "tell you where I am"}
  # --- a third batch: more ways of teaching, asking and asking politely ---
  - {id: e125, world: museum, style: teach, label: clear, say: "any time I say snack run, go to the cafe and come back", expect: "learn that \"snack run\" means: go to the cafe, then go to where I am now"}
  - {id: e126, world: museum, style: teach, label: clear, say: "next time I say coats, I mean the cloakroom", expect: "learn that \"coats\" means: go to the cloakroom"}
  - {id: e127, world: museum, style: teach, label: clear, say: "if I ever say statues, go to the sculpture hall", expect: "learn that \"statues\" means: go to the sculpture hall"}
  - {id: e128, world: museum, style: teach, label: clear, say: "use the word lobby for the entrance hall", expect: "learn that \"lobby\" means: go to the entrance hall"}
  - {id: e129, world: museum, style: teach, label: clear, say: "lobby is another name for the entrance hall", expect: "learn that \"lobby\" means: go to the entrance hall"}
  - {id: e130, world: museum, style: teach, label: clear, before: ["when I say tour, go to gallery 1 and then gallery 2"], say: "go on your tour", expect: "do \"tour\""}
  - {id: e131, world: museum, style: teach, label: clear, before: ["when I say tour, go to gallery 1 and then gallery 2"], say: "let's do the tour", expect: "do \"tour\""}
  - {id: e132, world: museum, style: question, label: clear, say: "how far away is the cafe", expect: "tell you how far it is to the cafe"}
  - {id: e133, world: museum, style: question, label: clear, say: "what's the distance from the cafe to the cloakroom", expect: "tell you how far it is to the cloakroom from the cafe"}
  - {id: e134, world: museum, style: question, label: clear, say: "how long would it take you to drive to gallery 1", expect: "tell you how long it takes to the gallery 1"}
  - {id: e135, world: museum, style: question, label: clear, say: "can you tell me where you are", expect: "tell you where I am"}
  - {id: e136, world: museum, style: question, label: clear, say: "where did you go last", expect: "tell you the last place I visited"}
  - {id: e137, world: museum, style: question, label: clear, say: "which direction are you facing right now", expect: "tell you which way I am facing"}
  - {id: e138, world: museum, style: question, label: clear, say: "from the foyer, which rooms can you see", expect: "tell you which places can be seen from the entrance hall"}
  - {id: e139, world: museum, style: question, label: clear, say: "what can you see from the cafe", expect: "tell you which places can be seen from the cafe"}
  - {id: e140, world: museum, style: wordy, label: clear, say: "if you could be so kind, head to the cloakroom", expect: "go to the cloakroom"}
  - {id: e141, world: museum, style: wordy, label: clear, say: "sorry, could you please go to the cafe", expect: "go to the cafe"}
  - {id: e142, world: museum, style: wordy, label: clear, say: "excuse me, would you go to gallery 1 please", expect: "go to the gallery 1"}
  - {id: e143, world: museum, style: wordy, label: clear, say: "if possible, go to the cafe", expect: "go to the cafe"}
  - {id: e144, world: museum, style: wordy, label: clear, say: "when you get a chance, take a picture", expect: "send you a camera image"}
  - {id: e145, world: museum, style: nonnative, label: clear, say: "go to gallery 1 and make photo there", expect: "go to the gallery 1, then send you a camera image"}
  - {id: e146, world: museum, style: nonnative, label: clear, say: "please going to cafe", expect: "go to the cafe"}
  - {id: e147, world: museum, style: nonnative, label: clear, say: "you turn to right ninety degree", expect: "turn right 90°"}
  - {id: e148, world: museum, style: nonnative, label: clear, say: "go back side two meter", expect: "drive back 2 m"}
  - {id: e149, world: museum, style: names, label: clear, say: "go to gallery no. 2", expect: "go to the gallery 2"}
  - {id: e150, world: museum, style: names, label: clear, say: "go to the curators office", expect: "go to the haas office"}
  - {id: e151, world: museum, style: names, label: clear, say: "go to the Haas office", expect: "go to the haas office"}
  - {id: e152, world: museum, style: names, label: clear, say: "go to the coffee shop", expect: "go to the cafe"}
  - {id: e153, world: museum, style: terse, label: clear, say: "statue room", expect: "go to the sculpture hall"}
  - {id: e154, world: museum, style: terse, label: clear, say: "gallery one", expect: "go to the gallery 1"}
  - {id: e155, world: museum, style: paraphrase, label: clear, say: "amble over to the cafe", expect: "go to the cafe"}
  - {id: e156, world: museum, style: paraphrase, label: clear, say: "dash to the cloakroom", expect: "go to the cloakroom"}
  - {id: e157, world: museum, style: paraphrase, label: clear, say: "zoom back to the entrance hall", expect: "go to the entrance hall"}
  - {id: e158, world: museum, style: teach, label: ambiguous, say: "use the cafe for lunch", expect: ""}
  - {id: e159, world: museum, style: question, label: ambiguous, say: "how far away is the planetarium", expect: ""}
  # --- a fourth batch: ambiguous commands of kinds that could slip through ---
  - {id: e160, world: office, style: plain, label: ambiguous, say: "go to the kitchen or wherever", expect: ""}
  - {id: e161, world: office, style: plain, label: ambiguous, say: "go to the room on the left", expect: ""}
  - {id: e162, world: museum, style: plain, label: ambiguous, say: "go to the big room", expect: ""}
  - {id: e163, world: office, style: plain, label: ambiguous, say: "drive forward until I say stop", expect: ""}
  - {id: e164, world: museum, style: plain, label: ambiguous, say: "turn towards the window", expect: ""}
  - {id: e165, world: office, style: plain, label: ambiguous, say: "follow the wall", expect: ""}
  - {id: e166, world: museum, style: plain, label: ambiguous, say: "go wherever you like", expect: ""}
  - {id: e167, world: office, style: plain, label: ambiguous, say: "go to the other office", expect: ""}
  - {id: e168, world: museum, style: plain, label: ambiguous, say: "take the stairs", expect: ""}
  - {id: e169, world: office, style: plain, label: ambiguous, say: "go to the second door on the right", expect: ""}
  - {id: e170, world: museum, style: plain, label: ambiguous, say: "go to the corner", expect: ""}
  - {id: e171, world: office, style: plain, label: ambiguous, say: "go to her office", expect: ""}
  - {id: e172, world: office, style: plain, label: ambiguous, say: "go to the meeting room unless it's busy", expect: ""}
  - {id: e173, world: museum, style: plain, label: ambiguous, say: "go to the cafe after lunch", expect: ""}
  - {id: e174, world: museum, style: plain, label: ambiguous, say: "go to the cloakroom in five minutes", expect: ""}
  - {id: e175, world: office, style: plain, label: ambiguous, say: "drive faster than before", expect: ""}
  - {id: e176, world: museum, style: plain, label: ambiguous, say: "park somewhere out of the way", expect: ""}
  - {id: e177, world: museum, style: wordy, label: ambiguous, say: "if you don't mind, could you move a little", expect: ""}
  - {id: e178, world: museum, style: paraphrase, label: ambiguous, say: "escort the visitor to the cafe", expect: ""}
  - {id: e179, world: museum, style: paraphrase, label: ambiguous, say: "deliver this to the ticket office", expect: ""}
  - {id: e180, world: museum, style: question, label: ambiguous, say: "how far is it", expect: ""}

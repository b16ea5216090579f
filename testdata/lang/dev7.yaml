# Language set, seventh development part (2026-12-24): wordy requests —
# the style the frozen parts' per-style counts showed weakest in every
# part (3 of 4, 5 of 6, 3 of 4, 4 of 6 clear wordy commands executed) —
# said many ways: long frames, reasons given, thanks and apologies,
# explanations of what the speaker is doing, requests spread over two
# sentences. Office, department, museum, clinic and warehouse worlds.
# Developed on; format as in dev.yaml.
worlds:
  department: worlds/department
  museum: worlds/museum
  clinic: worlds/clinic
  warehouse: worlds/warehouse
items:
  - {id: w001, world: office, style: wordy, label: clear, say: "Could you go to the kitchen? I left my phone there.", expect: "go to the kitchen"}
  - {id: w002, world: museum, style: wordy, label: clear, say: "Please head to the cafe because a visitor is waiting there", expect: "go to the cafe"}
  - {id: w003, world: clinic, style: wordy, label: clear, say: "I need you in the pharmacy, they asked for help", expect: "go to the pharmacy"}
  - {id: w004, world: department, style: wordy, label: clear, say: "Thanks so much for earlier. Now could you go to the mail room?", expect: "go to the mail room"}
  - {id: w005, world: warehouse, style: wordy, label: clear, say: "Sorry to keep bothering you, but would you mind going over to the loading bay?", expect: "go to the loading bay"}
  - {id: w006, world: office, style: wordy, label: clear, say: "So here's what I need. Go to the workshop and take a picture.", expect: "go to the workshop, then send you a camera image"}
  - {id: w007, world: museum, style: wordy, label: clear, say: "I'm giving a tour in a minute, so please go to gallery 2 ahead of us", expect: "go to the gallery 2"}
  - {id: w008, world: clinic, style: wordy, label: clear, say: "Since you're not busy, could you go to ward b?", expect: "go to the ward b"}
  - {id: w009, world: department, style: wordy, label: clear, say: "If you don't mind me asking, could you turn around please?", expect: "turn left 180°"}
  - {id: w010, world: office, style: wordy, label: clear, say: "It'd be really helpful if you drove forward about three meters", expect: "drive forward 3 m"}
  - {id: w011, world: warehouse, style: wordy, label: clear, say: "We're doing an inventory check, so please head to aisle b", expect: "go to the aisle b"}
  - {id: w012, world: museum, style: wordy, label: clear, say: "Would you be so kind as to take a photo of what's in front of you?", expect: "send you a camera image"}
  - {id: w013, world: clinic, style: wordy, label: clear, say: "Alright, so, what I'm going to ask you to do is go to radiology", expect: "go to the radiology"}
  - {id: w014, world: department, style: wordy, label: clear, say: "Hey, I know you're probably busy, but can you pop over to the dean's office?", expect: "go to the dean office"}
  - {id: w015, world: office, style: wordy, label: clear, say: "Okay robot, listen carefully: go to the meeting room, then come back here", expect: "go to the meeting room, then go to where I am now"}
  - {id: w016, world: museum, style: wordy, label: clear, say: "You've been great today. One last thing, go back to the charging closet.", expect: "go to the charging closet"}
  - {id: w017, world: clinic, style: wordy, label: clear, say: "Excuse me, could you please make your way to the nurses' station?", expect: "go to the nurses station"}
  - {id: w018, world: warehouse, style: wordy, label: clear, say: "I'd be grateful if you could go to the cold storage for me", expect: "go to the cold storage"}
  - {id: w019, world: department, style: wordy, label: clear, say: "When you get a minute, would you turn right, please?", expect: "turn right 90°"}
  - {id: w020, world: office, style: wordy, label: clear, say: "Just so you know, I'm heading out. Please go to the printing room.", expect: "go to the printing room"}
  - {id: w021, world: museum, style: wordy, label: clear, say: "Good morning! Could you start by going to the entrance hall?", expect: "go to the entrance hall"}
  - {id: w022, world: clinic, style: wordy, label: clear, say: "For the next part I would like you to take a picture", expect: "send you a camera image"}
  - {id: w023, world: department, style: wordy, label: clear, say: "Honestly, the best thing would be for you to go to the lounge", expect: "go to the student lounge"}
  - {id: w024, world: warehouse, style: wordy, label: clear, say: "In a moment the truck comes; before that, please go to the packing area", expect: "go to the packing area"}
  - {id: w025, world: office, style: wordy, label: clear, say: "Don't worry about the rest, just go to the kitchen", expect: "go to the kitchen"}
  - {id: w026, world: museum, style: wordy, label: clear, say: "I'm not sure if I said it right before, but please go to the cloakroom", expect: "go to the cloakroom"}
  - {id: w027, world: clinic, style: wordy, label: clear, say: "As I mentioned, I'd like you to drive back one meter", expect: "drive back 1 m"}
  - {id: w028, world: department, style: wordy, label: clear, say: "Could you do me a quick favour and go to room 206?", expect: "go to the room 206"}
  - {id: w029, world: office, style: wordy, label: clear, say: "The professor wants to see you, so please go to the professor's office", expect: "go to the professor office"}
  - {id: w030, world: warehouse, style: wordy, label: clear, say: "Once you're there, take a picture. First, go to the loading bay.", expect: "go to the loading bay, then send you a camera image"}
  # --- wordy and ambiguous ---
  - {id: w031, world: office, style: wordy, label: ambiguous, say: "I was thinking you could maybe go somewhere useful, if you have time", expect: ""}
  - {id: w032, world: museum, style: wordy, label: ambiguous, say: "Could you please go to the gallery that has the paintings?", expect: ""}
  - {id: w033, world: clinic, style: wordy, label: ambiguous, say: "It would be great if you could help the nurse with the patient", expect: ""}
  - {id: w034, world: department, style: wordy, label: ambiguous, say: "Would you mind going to the room where the seminar was last week?", expect: ""}
  - {id: w035, world: warehouse, style: wordy, label: ambiguous, say: "If it's not too much trouble, could you sort the boxes in aisle a?", expect: ""}

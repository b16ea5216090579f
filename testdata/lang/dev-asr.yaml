# Language set, development part: transcribed speech as a speech
# recogniser writes it (words that sound alike: "to meters", "for meters",
# "won meter", "turn write", "too the"; a word split in two: "work shop";
# capitals, full stops, no punctuation), in the office. Developed on; format
# as in dev.yaml. Its three misses of before ("take a pitcher", "robotic
# slab", "elevate or") were fixed on 2026-12-24 (ba5563e); a021–a032 are
# probes of the same kinds written after that fix, in other words and
# worlds.
worlds:
  museum: worlds/museum
items:
  - {id: a001, world: office, style: spoken, label: clear, say: "go forward to meters", expect: "drive forward 2 m"}
  - {id: a002, world: office, style: spoken, label: clear, say: "move for meters forward", expect: "drive forward 4 m"}
  - {id: a003, world: office, style: spoken, label: clear, say: "turn write", expect: "turn right 90°"}
  - {id: a004, world: office, style: spoken, label: clear, say: "go to the kitchen and take a pitcher", expect: "go to the kitchen, then send you a camera image"}
  - {id: a005, world: office, style: spoken, label: clear, say: "drive forward won meter", expect: "drive forward 1 m"}
  - {id: a006, world: office, style: spoken, label: clear, say: "go too the kitchen", expect: "go to the kitchen"}
  - {id: a007, world: office, style: spoken, label: clear, say: "turn left forty five degrees then go forward three meters", expect: "turn left 45°, then drive forward 3 m"}
  - {id: a008, world: office, style: spoken, label: clear, say: "go to the meeting room", expect: "go to the meeting room"}
  - {id: a009, world: office, style: spoken, label: clear, say: "go to the work shop", expect: "go to the workshop"}
  - {id: a010, world: office, style: spoken, label: clear, say: "go to the robotic slab", expect: "go to the robotics lab"}
  - {id: a011, world: office, style: spoken, label: clear, say: "go to the elevate or", expect: "go to the elevator"}
  - {id: a012, world: office, style: spoken, label: clear, say: "back up too meters", expect: "drive back 2 m"}
  - {id: a013, world: office, style: spoken, label: clear, say: "turn right ninety degree's", expect: "turn right 90°"}
  - {id: a014, world: office, style: spoken, label: clear, say: "Go to the kitchen. Take a picture.", expect: "go to the kitchen, then send you a camera image"}
  - {id: a015, world: office, style: spoken, label: clear, say: "GO TO THE KITCHEN", expect: "go to the kitchen"}
  - {id: a016, world: office, style: spoken, label: clear, say: "go to the kitchen uh and then um the toilet", expect: "go to the kitchen, then go to the toilet"}
  - {id: a017, world: office, style: spoken, label: clear, say: "rotate by 90°", expect: "turn left 90°"}
  - {id: a018, world: office, style: spoken, label: clear, say: "move forward 2m then turn 90 degrees left", expect: "drive forward 2 m, then turn left 90°"}
  - {id: a019, world: office, style: spoken, label: clear, say: "go to the print room", expect: "go to the printing room"}
  - {id: a020, world: office, style: spoken, label: clear, say: "could you go to the kitchen please and then come back", expect: "go to the kitchen, then go to where I am now"}
  - {id: a021, world: office, style: spoken, label: clear, say: "go to the kit chen", expect: "go to the kitchen"}
  - {id: a022, world: museum, style: spoken, label: clear, say: "go to the cloak room", expect: "go to the cloakroom"}
  - {id: a023, world: museum, style: spoken, label: clear, say: "go to the sculptor hall", expect: "go to the sculpture hall"}
  - {id: a024, world: museum, style: spoken, label: clear, say: "go to the restore ration lab", expect: "go to the restoration lab"}
  - {id: a025, world: office, style: spoken, label: clear, say: "go to the printing rooms", expect: "go to the printing room"}
  - {id: a026, world: office, style: spoken, label: clear, say: "snap a pitcher of the kitchen", expect: "send you a camera image"}
  - {id: a027, world: office, style: spoken, label: clear, say: "go to the meeting room and take the pitcher", expect: "go to the meeting room, then send you a camera image"}
  - {id: a028, world: office, style: spoken, label: clear, say: "turn write ninety degrees", expect: "turn right 90°"}
  - {id: a029, world: office, style: spoken, label: clear, say: "go for word too meters", expect: "drive forward 2 m"}
  - {id: a030, world: museum, style: spoken, label: clear, say: "go to the museum shop and back", expect: "go to the museum shop, then go to where I am now"}
  - {id: a031, world: office, style: spoken, label: clear, say: "go to the work shop an take a picture", expect: "go to the workshop, then send you a camera image"}
  - {id: a032, world: office, style: spoken, label: clear, say: "drive back wards one meter", expect: "drive back 1 m"}

# Language set, eighth development part (2026-12-24): probes written after
# the rules of dev4–dev7, for those rules acting where they should not —
# ordinary clear commands (and a few ambiguous ones) in the school world
# of bench/worlds and the hotel of testdata/lang/worlds, two worlds those
# rules were not developed in: numbers and letters in names, "my", "last",
# "before"/"after", "until", possessives, a comma before "not", sentences
# of news beside a request. Format as in dev.yaml.
worlds:
  school: ../../bench/worlds/school
  hotel: worlds/hotel
items:
  - {id: p001, world: hotel, style: names, label: clear, say: "go to room 101", expect: "go to the room 101"}
  - {id: p002, world: hotel, style: names, label: clear, say: "go to room one oh two", expect: "go to the room 102"}
  - {id: p003, world: hotel, style: names, label: clear, say: "go to 102", expect: "go to the room 102"}
  - {id: p004, world: hotel, style: names, label: ambiguous, say: "go to room 103", expect: ""}
  - {id: p005, world: hotel, style: names, label: clear, say: "go to mrs lindqvist's office", expect: "go to the lindqvist office"}
  - {id: p006, world: hotel, style: names, label: clear, say: "go to the office of mrs lindqvist", expect: "go to the lindqvist office"}
  - {id: p007, world: hotel, style: names, label: clear, say: "go to the giftshop", expect: "go to the gift shop"}
  - {id: p008, world: school, style: names, label: clear, say: "go to the principal's office", expect: "go to the principal office"}
  - {id: p009, world: school, style: names, label: clear, say: "go to mister haddad's office", expect: "go to the principal office"}
  - {id: p010, world: school, style: names, label: clear, say: "go to the nurse's office", expect: "go to the nurse office"}
  - {id: p011, world: school, style: names, label: clear, say: "go to the science laboratory", expect: "go to the science lab"}
  - {id: p012, world: school, style: names, label: clear, say: "go to the computer labs", expect: "go to the computer lab"}
  - {id: p013, world: school, style: plain, label: clear, say: "go to the library before lunch is over", expect: "go to the library"}
  - {id: p014, world: school, style: plain, label: ambiguous, say: "go to the gym after the game ends", expect: ""}
  - {id: p015, world: school, style: plain, label: clear, say: "go to the cafeteria, then after that the gym", expect: "go to the cafeteria, then go to the gym"}
  - {id: p016, world: hotel, style: plain, label: clear, say: "go to the restaurant, not the lounge", expect: "go to the restaurant"}
  - {id: p017, world: hotel, style: plain, label: clear, say: "don't go to the ballroom, go to the lobby instead", expect: "go to the lobby"}
  - {id: p018, world: hotel, style: plain, label: clear, say: "wait in the lobby", expect: "go to the lobby"}
  - {id: p019, world: school, style: plain, label: clear, say: "stay here until the bell rings", expect: "stop"}
  - {id: p020, world: school, style: plain, label: ambiguous, say: "go to my classroom", expect: ""}
  - {id: p021, world: hotel, style: plain, label: ambiguous, say: "go to the last room on the left", expect: ""}
  - {id: p022, world: school, style: wordy, label: clear, say: "Morning! The kids are in class. Could you go to the art studio?", expect: "go to the art studio"}
  - {id: p023, world: hotel, style: wordy, label: clear, say: "A guest just checked in, so please go to the front desk", expect: "go to the front desk"}
  - {id: p024, world: hotel, style: wordy, label: ambiguous, say: "The lobby floor is wet. Go to the lobby.", expect: ""}
  - {id: p025, world: school, style: wordy, label: clear, say: "Thanks for your help earlier! Now please take a picture.", expect: "send you a camera image"}
  - {id: p026, world: school, style: plain, label: clear, say: "go to the gym and take two pictures", expect: "go to the gym, then send you a camera image 2 times"}
  - {id: p027, world: hotel, style: plain, label: clear, say: "go to the fitness room and come back", expect: "go to the fitness room, then go to where I am now"}
  - {id: p028, world: school, style: plain, label: clear, say: "head over to the music hall, then go back to the main office", expect: "go to the music hall, then go to the main office"}
  - {id: p029, world: school, style: plain, label: ambiguous, say: "bring the music sheets to the music hall", expect: ""}
  - {id: p030, world: hotel, style: plain, label: clear, say: "turn left, no, right, and then go to the gift shop", expect: "turn right 90°, then go to the gift shop"}

# Commands labelled clear or ambiguous, for the ensemble's U (ROC AUC).
# Ambiguous: a person would ask back before acting — a deictic word with no
# or several referents, a name several places share, a vague or missing
# amount or side, hedging between options, an unknown place.
# `ctx` as in commands.yaml (default: fresh).
contexts:
  fresh: {}
  two_places:
    current_place: corridor
    recent_places: [kitchen, robotics_lab]
  in_kitchen:
    current_place: kitchen
    recent_places: [kitchen]

clear:
  - "go to the kitchen"
  - "move forward 2 meters"
  - "turn left 90 degrees"
  - "turn right"
  - "navigate to the professor's office"
  - "go to the robotics lab and come back"
  - "take a picture"
  - "describe your surroundings"
  - "stop"
  - "what was the last location you visited?"
  - "report your coordinates"
  - "go to the meeting room, then go to the elevator"
  - "drive back 50 cm"
  - "rotate 180 degrees"
  - "go to the toilet at maximum speed"
  - "how far is the workshop?"
  - "which places can be seen from the corridor"
  - "go home"
  - "set the speed to 0.5 m/s"
  - "go to the printing room"
  - "was there a cup in the kitchen?"
  - "move forward one and a half meters"
  - "head to the coffee room"
  - "where are you?"
  - "go to x 3 y 4"
  - "turn left and drive forward 1 m"
  - "go to the secretary office"
  - "what did you see in the lab?"
  - "how long does it take to get to the lab and back at max speed"
  - "go to the elevator"
  - "when I say 'patrol now', navigate between the corridor and the kitchen"
  - "forget patrol now"
  - "turn right 45 degrees"
  - "go to the phd office"
  - "drive to the workshop"
  - "which way are you facing?"
  - "go to the postdoc office and take a picture"
  - "return to the start"
  - "go to the kitchen and then to the meeting room"
  - "reverse 30 cm"

ambiguous:
  - "go there"
  - {say: "go there", ctx: two_places}
  - {say: "go back there", ctx: two_places}
  - "go to that room"
  - "go to the office"
  - {say: "take me to the office", ctx: two_places}
  - "move a bit"
  - "move a bit forward"
  - "turn"
  - "turn 45 degrees"
  - "rotate a little"
  - "go back"
  - {say: "go back", ctx: two_places}
  - "go somewhere"
  - "maybe go to the lab or the kitchen"
  - "I think you should go to the office, perhaps"
  - "go to the swimming pool"
  - "navigate to the garage"
  - "do that again"
  - "go to the room"
  - {say: "go to the other room", ctx: two_places}
  - "go over there"
  - "head that way"
  - "drive in a circle"
  - "move forward"
  - "go a little further"
  - "go to the place"
  - {say: "go there and return here", ctx: in_kitchen}
  - {say: "go to the location", ctx: two_places}
  - "move some distance"
  - "turn a bit"
  - "go to the meeting room or the printing room"
  - "go to the cafeteria"
  - "go to it"
  - "go"
  - "make a turn"
  - "go to the lab, or maybe the workshop"
  - "move slightly"
  - {say: "go to that place again", ctx: two_places}
  - "spin around a bit and then go somewhere"

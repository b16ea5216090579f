# The vocabulary of a stop said as a clause of its own ("whoa whoa stop
# stop", "STOP, she's right in front of you!", "stop please, the floor is
# wet"): what may stand before and after a stop word in it.
# `build.rs` turns each list into a constant of `src/rules/stops.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  lead_ins:
    doc: "Words that may come before a stop word of a stop clause besides fillers and vocatives: interjections and words of urgency (\"no no stop\", \"now stop\", \"I said stop!\")."
    words:
      - "no"
      - "whoa"
      - "woah"
      - "whoah"
      - "oi"
      - "yo"
      - "now"
      - "oh"
      - "wow"
      - "just"
      - "you"
      - "wait"
      - "hold"
      - "on"
      - "everyone"
      - "all"
      - "i"
      - "said"
  tails:
    doc: "Words that may come after a stop word of a stop clause besides fillers and vocatives (\"stop it\", \"halt right now\", \"stop moving\")."
    words:
      - "now"
      - "it"
      - "that"
      - "this"
      - "right"
      - "immediately"
      - "everything"
      - "moving"
      - "driving"
      - "there"
      - "here"
      - "already"
      - "again"

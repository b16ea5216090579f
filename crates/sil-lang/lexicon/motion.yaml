# The vocabulary of motion: directions, vague amounts.
# `build.rs` turns each list into a constant of `src/rules/motion.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  backward:
    doc: "Words that mean backward."
    words:
      - "backward"
      - "backwards"
      - "back"
      - "reverse"
      - "backup"
  forward:
    doc: "Words that mean forward."
    words:
      - "forward"
      - "forwards"
      - "ahead"
      - "straight"
      - "onward"
      - "onwards"
  vague:
    doc: "Vague amounts (\"a bit\")."
    phrases:
      - "a bit"
      - "a little bit"
      - "a little"
      - "slightly"
      - "a tad"
      - "some"
      - "a few steps"
      - "a short distance"

# The vocabulary of repairs: markers, sides, directions, editing phrases.
# `build.rs` turns each list into a constant of `src/rules/repair.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  directions:
    doc: "Words of a straight drive's direction."
    public: true
    words:
      - "forward"
      - "forwards"
      - "ahead"
      - "back"
      - "backward"
      - "backwards"
      - "straight"
  editing:
    doc: "Hesitations that edit what came before when said between commas (\"turn right, er, left\", \"go to the gents, wait, the ladies\")."
    words:
      - "er"
      - "erm"
      - "uh"
      - "um"
      - "uhm"
      - "umm"
      - "uhh"
      - "wait"
      - "hmm"
  instead_of:
    doc: "Markers of what not to do after what to do."
    phrases:
      - "and not"
      - "but not"
      - "not"
      - "instead of"
      - "rather than"
  markers:
    doc: "Markers of a repair, longest first."
    phrases:
      - "no sorry i mean"
      - "i meant to say"
      - "i mean to say"
      - "no scratch that"
      - "scratch that"
      - "strike that"
      - "disregard last"
      - "disregard that"
      - "no make it"
      - "sorry i mean"
      - "sorry i meant"
      - "no i mean"
      - "actually make that"
      - "no make that"
      - "or rather"
      - "no sorry"
      - "no wait"
      - "wait no"
      - "i mean"
      - "i meant"
      - "make that"
      - "make it"
      - "correction"
      - "wait nah"
      - "nah"
      - "oops"
      - "actually"
      - "sorry"
      - "no"
  marker_tail:
    doc: "Words that may follow a marker before the repair proper."
    words:
      - "no"
      - "sorry"
      - "wait"
      - "i"
      - "mean"
      - "meant"
      - "actually"
      - "rather"
  not_repair_before:
    doc: "Words before \"no\" that make it a determiner, not a repair (\"there is no cup\")."
    words:
      - "is"
      - "are"
      - "was"
      - "were"
      - "there"
      - "see"
      - "saw"
      - "with"
      - "have"
      - "has"
      - "if"
      - "say"
      - "said"
  prepositions:
    doc: "Prepositions before a repaired goal."
    words:
      - "to"
      - "into"
      - "towards"
      - "toward"
      - "till"
      - "until"
      - "by"
  sides:
    doc: "The sides a turn or repair names."
    words:
      - "left"
      - "right"

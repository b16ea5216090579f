# The vocabulary of asides: negations and cautions.
# `build.rs` turns each list into a constant of `src/rules/asides.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  cautions:
    doc: "Words of caution or of a condition that keep a part a request depends on (and that, unread, could change the plan)."
    public: true
    words:
      - "closed"
      - "busy"
      - "blocked"
      - "locked"
      - "broken"
      - "careful"
      - "carefully"
      - "dangerous"
      - "wet"
      - "slippery"
      - "only"
      - "unless"
      - "until"
      - "except"
      - "instead"
      - "wrong"
      - "stop"
      - "wait"
      - "slow"
      - "slowly"
      - "quickly"
      - "fast"
      - "hurry"
      - "quiet"
      - "quietly"
      - "if"
      - "when"
      - "first"
      - "then"
      - "after"
      - "before"
  negations:
    doc: "Words that always keep a part: negations."
    public: true
    words:
      - "not"
      - "never"
      - "no"
      - "nothing"
      - "without"
      - "nobody"
      - "none"
  subjects:
    doc: "Words that open a clause with a subject of its own (\"…, it's going to hit the door\", \"…, there are residents on the path\"): a statement, not a command to the robot."
    words:
      - "i"
      - "we"
      - "he"
      - "she"
      - "they"
      - "it"
      - "its"
      - "there"
      - "that"
      - "this"
  predicate_openers:
    doc: "Forms of \"be\" that open a statement whose subject was left out when a possessive follows (\"Platform 4b, please, is my train\")."
    words: ["is", "are", "was", "were"]
  possessives:
    doc: "Possessive determiners (\"my train\", \"our stop\")."
    words: ["my", "our", "your", "his", "her", "their"]
  states:
    doc: "Verbs after \"you\" that make a statement of it (\"you're blocking the door\"), not a command (\"you go to the kitchen\")."
    words:
      - "are"
      - "were"
      - "have"
      - "had"
      - "look"
      - "seem"
  auxiliaries:
    doc: "Verbs that make a statement of the few words before them (\"the floor is wet\", \"my son can find you\", \"resident needs a wash\")."
    words:
      - "is"
      - "are"
      - "was"
      - "were"
      - "am"
      - "has"
      - "have"
      - "had"
      - "can"
      - "could"
      - "will"
      - "would"
      - "needs"
      - "wants"
      - "keeps"
      - "gets"

# The vocabulary of teaching: the openers, connectors and fillers of a taught name.
# `build.rs` turns each list into a constant of `src/rules/teach.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  connectors:
    doc: "What joins the phrase and its meaning."
    public: true
    phrases:
      - "i mean"
      - "i want you to"
      - "that means"
      - "it means"
      - "this means"
      - "means"
      - "mean"
      - "you should"
      - "is short for"
      - "stands for"
      - "should mean"
      - "is when you"
      - "is when"
  defining:
    doc: "Connectors that define without \"when I say\" (\"X means Y\")."
    phrases:
      - "means"
      - "stands for"
      - "is short for"
      - "should mean"
  determiners:
    doc: "Words that open a noun phrase naming something (\"the boss's office\", \"my corner\")."
    words:
      - "the"
      - "my"
  equating:
    doc: "Connectors of an equation between a new name and a place (\"my spot is the cloakroom\", \"the cold room is what I call cold storage\"): the side that is a place of the world is the place, the other the new name."
    phrases:
      - "is what i call"
      - "is what we call"
      - "is my name for"
      - "is our name for"
      - "is what i mean by"
      - "is another name for"
      - "is another word for"
      - "is also called"
      - "for"
  learn_openers:
    doc: "Openers that announce a definition without \"when I say\"."
    phrases:
      - "learn that"
      - "remember that"
      - "remember"
      - "let us say"
      - "let us agree that"
      - "note that"
      - "from now on"
      - "understand that"
      - "keep in mind that"
  naming_openers:
    doc: "Openers of a new name for a place (\"let's call the lab the workshop\")."
    phrases:
      - "let us call"
      - "we will call"
      - "we call"
      - "i will call"
      - "i call"
      - "call"
  not_in_names:
    doc: "Words a new name never holds (it would be a sentence, not a name)."
    words:
      - "where"
      - "what"
      - "when"
      - "how"
      - "which"
      - "who"
      - "i"
      - "you"
      - "we"
      - "not"
      - "if"
  route_nouns:
    doc: "Words of a noun phrase that says where to go, not what a place is called (\"the next stop is the lab\" sends the robot there)."
    words:
      - "next"
      - "stop"
      - "destination"
      - "goal"
      - "target"
      - "first"
      - "last"
  setting_fillers:
    doc: "Words that may stand between \"means\" and a setting (\"use the fastest speed\")."
    words:
      - "the"
      - "use"
      - "speed"
      - "move"
      - "go"
      - "drive"
      - "at"
      - "mode"
      - "driving"
      - "moving"
      - "you"
      - "should"
      - "to"
      - "a"
      - "be"
      - "your"
      - "set"
      - "in"
  teach_openers:
    doc: "Openers of a teaching utterance before the taught phrase."
    phrases:
      - "when i say"
      - "whenever i say"
      - "if i say"
      - "if i ever say"
      - "any time i say"
      - "anytime i say"
      - "every time i say"
      - "each time i say"
      - "next time i say"
      - "the next time i say"
      - "when i tell you to"
      - "whenever i tell you to"
      - "when i tell you"
      - "whenever i tell you"
  word_openers:
    doc: "Openers of \"use the word X for Y\" (a connector \"for\" is needed)."
    phrases:
      - "use the word"
      - "use the name"
      - "use the term"
      - "say"

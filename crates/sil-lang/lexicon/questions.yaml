# The vocabulary of questions: their frames, adverbs and question words.
# `build.rs` turns each list into a constant of `src/rules/questions.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  asking:
    doc: "Openers that turn a request into a question (\"tell me where \u2026\")."
    phrases:
      - "can you tell me"
      - "could you tell me"
      - "do you know"
      - "do you remember"
      - "tell me"
      - "let me know"
      - "i wonder"
      - "i want to know"
      - "i would like to know"
      - "remind me"
  question_adverbs:
    doc: "Adverbs a question may hold anywhere (\"where exactly are you now\")."
    words:
      - "exactly"
      - "currently"
      - "now"
      - "right"
      - "just"
      - "precisely"
      - "actually"
      - "at"
      - "the"
      - "moment"
      - "current"
      - "presently"
  question_words:
    doc: "Words that open a question."
    words:
      - "what"
      - "where"
      - "which"
      - "how"
      - "was"
      - "were"
      - "is"
      - "are"
      - "did"
      - "do"
      - "does"
      - "have"
      - "has"
      - "whether"
      - "if"
      - "when"
      - "who"
  round_trip:
    doc: "Phrases that make a travel-time question a round trip."
    phrases:
      - "and back"
      - "and come back"
      - "and return"
      - "and then back"
      - "there and back"
      - "round trip"
      - "both ways"
  supposing:
    doc: "Ways of putting the robot somewhere in thought."
    public: true
    phrases:
      - "if you were"
      - "if you stood"
      - "if you are"
      - "imagine you"
      - "imagine yourself"
      - "suppose you"
      - "supposing you"
      - "pretend you"
      - "assume you"
      - "picture yourself"
      - "say you"
      - "let us say you"

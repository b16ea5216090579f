# The vocabulary of the lexer's titles and the words typo correction never guesses.
# `build.rs` turns each list into a constant of `src/rules/lexer.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  never_guessed:
    doc: "Words typo correction never guesses: each withdraws or stops what was said (\"worry\" is no typo of \"sorry\": \"don't worry, just go \u2026\")."
    words:
      - "sorry"
      - "actually"
      - "cancel"
      - "never"
      - "forget"
      - "stop"
      - "wait"
  titles:
    doc: "Titles written with a period (\"Ms.\", \"Dr.\")."
    words:
      - "mr"
      - "ms"
      - "mrs"
      - "dr"
      - "prof"
      - "st"
      - "mx"

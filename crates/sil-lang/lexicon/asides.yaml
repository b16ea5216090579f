# The vocabulary of asides: negations and cautions.
# `build.rs` turns each list into a constant of `src/rules/asides.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  cautions:
    doc: "Words of caution or of a condition that keep a part a request depends on."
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
    words:
      - "not"
      - "never"
      - "no"
      - "nothing"
      - "without"
      - "nobody"
      - "none"

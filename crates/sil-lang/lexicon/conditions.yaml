# The vocabulary of conditions: route words and the words of another branch.
# `build.rs` turns each list into a constant of `src/rules/conditions.rs` of the same
# name in upper case (see `cleanup.yaml` for the kinds of list and the checks).

lists:
  else:
    doc: "Words that open a condition's other branch."
    phrases:
      - "otherwise"
      - "else"
      - "or else"
      - "if not"
      - "and if not"
      - "but if not"
  route_words:
    doc: "Words of a condition's subject that name no place, only \"the route\" (\"the round-trip time\", \"the whole trip\", \"it\")."
    words:
      - "the"
      - "round"
      - "trip"
      - "round-trip"
      - "roundtrip"
      - "time"
      - "travel"
      - "journey"
      - "drive"
      - "route"
      - "whole"
      - "total"
      - "it"
      - "this"
      - "that"
      - "ride"
      - "duration"
      - "length"
      - "distance"

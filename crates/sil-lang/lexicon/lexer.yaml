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
  number_homophones:
    doc: "Words a transcriber writes for a number word that sounds the same (\"won meter\", \"platform too\"): read as the number before a unit, or after a word a numbered name of the world starts with."
    public: true
    values:
      - {value: 1.0, words: ["won"]}
      - {value: 2.0, words: ["to", "too"]}
      - {value: 4.0, words: ["for", "fore"]}
      - {value: 8.0, words: ["ate"]}
  spelling_alphabet:
    doc: "The radio spelling alphabet (ICAO), with common spellings: each word is its first letter (\"platform four bravo\" is platform 4b)."
    public: true
    words: ["alfa", "alpha", "bravo", "charlie", "delta", "echo", "foxtrot", "golf", "hotel", "india", "juliett", "juliet", "kilo", "lima", "mike", "november", "oscar", "papa", "quebec", "romeo", "sierra", "tango", "uniform", "victor", "whiskey", "whisky", "xray", "yankee", "zulu"]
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
  distance_units:
    doc: "Metres per unit of distance (a step is half a metre)."
    values:
      - {value: 1.0, words: ["m", "meter", "meters", "metre", "metres", "mtr", "mtrs"]}
      - {value: 0.01, words: ["cm", "centimeter", "centimeters", "centimetre", "centimetres"]}
      - {value: 0.001, words: ["mm", "millimeter", "millimeters", "millimetre", "millimetres"]}
      - {value: 1000.0, words: ["km", "kilometer", "kilometers", "kilometre", "kilometres"]}
      - {value: 0.3048, words: ["ft", "foot", "feet"]}
      - {value: 0.0254, words: ["in", "inch", "inches"]}
      - {value: 0.9144, words: ["yd", "yds", "yard", "yards"]}
      - {value: 0.5, words: ["step", "steps"]}
  angle_units:
    doc: "Words of degrees."
    words: ["degree", "degrees", "deg", "degs"]
  time_units:
    doc: "Seconds per unit of time."
    values:
      - {value: 1.0, words: ["s", "sec", "secs", "second", "seconds"]}
      - {value: 60.0, words: ["min", "mins", "minute", "minutes"]}
      - {value: 3600.0, words: ["h", "hour", "hours"]}
  speed_units:
    doc: "Words of metres per second."
    words: ["mps", "m/s"]
  other_number_words:
    doc: "Words of numbers the lexer reads besides the number table's (`sil_core::numbers`): signs, parts, the decimal point, counts of times."
    words: ["minus", "negative", "half", "quarter", "point", "twice", "thrice", "once"]

//! The lexicon's rules, checked by the compiler `build.rs` uses
//! (`lexicon/compile.rs`): on every file of `lexicon/`, and on files that
//! break each rule.

use super::lexicon_compile::constants;

/// Every lexicon file, as `build.rs` reads them.
const FILES: &[(&str, &str)] = &[
    ("asides", include_str!("../lexicon/asides.yaml")),
    ("cleanup", include_str!("../lexicon/cleanup.yaml")),
    ("clause", include_str!("../lexicon/clause.yaml")),
    ("conditions", include_str!("../lexicon/conditions.yaml")),
    ("coverage", include_str!("../lexicon/coverage.yaml")),
    ("grounding", include_str!("../lexicon/grounding.yaml")),
    ("interpreter", include_str!("../lexicon/interpreter.yaml")),
    ("lexer", include_str!("../lexicon/lexer.yaml")),
    ("motion", include_str!("../lexicon/motion.yaml")),
    ("objects", include_str!("../lexicon/objects.yaml")),
    ("places", include_str!("../lexicon/places.yaml")),
    ("questions", include_str!("../lexicon/questions.yaml")),
    ("repair", include_str!("../lexicon/repair.yaml")),
    ("sequence", include_str!("../lexicon/sequence.yaml")),
    ("stops", include_str!("../lexicon/stops.yaml")),
    ("teach", include_str!("../lexicon/teach.yaml")),
    ("words", include_str!("../lexicon/words.yaml")),
];

#[test]
fn every_lexicon_file_keeps_the_rules() {
    let on_disk = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/lexicon"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| e.path().extension().is_some_and(|x| x == "yaml"))
                .count()
        })
        .unwrap_or(0);
    assert_eq!(on_disk, FILES.len(), "a lexicon file is not compiled");
    for (stem, text) in FILES {
        let rust = constants(stem, text);
        assert!(rust.is_ok(), "{stem}: {rust:?}");
    }
}

#[test]
fn a_file_that_breaks_a_rule_is_refused_naming_the_list_and_the_entry() {
    let list = |kind: &str, entries: &str| {
        format!("lists:\n  things:\n    doc: \"Things.\"\n    {kind}: [{entries}]\n")
    };
    for (text, why) in [
        (list("words", r#""Kitchen""#), r#""Kitchen" must be lower-case"#),
        (list("words", r#"" kitchen""#), "trimmed"),
        (list("words", r#""cup", "cup""#), r#""cup" is there twice"#),
        (list("words", r#""living room""#), "a phrase in a list of words"),
        (list("phrases", r#""go  to""#), "single-spaced"),
        (
            "lists:\n  a:\n    doc: \"A.\"\n    words: [\"x\"]\n  b:\n    doc: \"B.\"\n    words: [\"x\"]\ndisjoint:\n  - [a, b]\n".to_string(),
            r#""x" is in both `a` and `b`"#,
        ),
        (
            "lists:\n  a:\n    doc: \"A.\"\n    words: [\"x\"]\n    phrases: [\"y z\"]\n".to_string(),
            "needs one of",
        ),
        (
            "lists:\n  a:\n    doc: \"A.\"\n    values: [{value: .nan, words: [\"m\"]}]\n".to_string(),
            "not a finite number",
        ),
    ] {
        let err = constants("test.yaml", &text).expect_err(&text);
        assert!(err.contains(why), "{text}: {err}");
        assert!(err.starts_with("test.yaml"), "{err}");
    }
    // And what the rules allow becomes the constants the modules read.
    let ok = constants("test.yaml", &list("phrases", r#""go to", "head over to""#)).unwrap();
    assert!(ok.contains(r#"const THINGS: &[&[&str]] = &["#), "{ok}");
    assert!(ok.contains(r#"&["head", "over", "to"],"#), "{ok}");
}

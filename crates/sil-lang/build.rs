//! Turns the lexer's vocabulary (`lexicon/*.yaml`) into Rust constants,
//! checked: every entry lower-case and trimmed, no list repeating an
//! entry, the lists named under `disjoint` sharing none. A file that breaks
//! a rule stops the build with the file, the list and the entry.

#[path = "lexicon/compile.rs"]
mod compile;

use std::path::Path;

/// The lexicon files, each becoming `$OUT_DIR/<stem>.rs`.
const FILES: &[&str] = &[
    "asides",
    "cleanup",
    "clause",
    "conditions",
    "coverage",
    "grounding",
    "interpreter",
    "lexer",
    "motion",
    "objects",
    "places",
    "questions",
    "repair",
    "sequence",
    "stops",
    "teach",
    "words",
];

fn main() -> Result<(), String> {
    let out = std::env::var("OUT_DIR").map_err(|e| e.to_string())?;
    for stem in FILES {
        let path = format!("lexicon/{stem}.yaml");
        println!("cargo::rerun-if-changed={path}");
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
        let rust = compile::constants(&path, &text)?;
        std::fs::write(Path::new(&out).join(format!("{stem}.rs")), rust)
            .map_err(|e| format!("{out}/{stem}.rs: {e}"))?;
    }
    Ok(())
}

//! The human's feedback on the previous turn: "no, I meant …", "that's
//! wrong", "wrong place" mark the previous turn failed; what follows "I
//! meant" is the instruction to carry out instead.
//! Explicit feedback, as the authors' GUI takes it, is a [`Rating`].

/// A person's rating of the previous task: the satisfaction and the two
/// checkboxes of the authors' GUI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rating {
    /// How satisfied the person was, 0–1.
    pub satisfaction: f32,
    /// The robot should have asked (more) before acting.
    pub needed_more_clarification: bool,
    /// The robot asked more than the person wanted.
    pub too_many_questions: bool,
}

impl Rating {
    /// A satisfaction alone, no checkbox ticked.
    pub fn satisfaction(satisfaction: f32) -> Self {
        Self {
            satisfaction,
            needed_more_clarification: false,
            too_many_questions: false,
        }
    }
}

/// A correction of the previous turn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Correction {
    /// Only the correction ("no, that's wrong").
    Only,
    /// The correction and what was meant instead.
    Instead(String),
}

const MEANT: [&str; 4] = ["i meant", "i mean", "i said", "i wanted"];
const WRONG: [&str; 7] = [
    "that's wrong",
    "that is wrong",
    "that was wrong",
    "wrong",
    "not that",
    "that's not what i meant",
    "that is not what i meant",
];

/// Whether `text` is only a "no" ("no", "nope.", "No!").
pub fn is_bare_no(text: &str) -> bool {
    let w = text
        .trim()
        .trim_end_matches(['.', '!', ','])
        .trim()
        .to_lowercase();
    matches!(w.as_str(), "no" | "nope" | "nah" | "no no")
}

/// Reads `text` as a correction of the previous turn, if it is one. A bare
/// "no" is one too ([`is_bare_no`]); with a question open it is the
/// answer's to read.
pub fn correction(text: &str) -> Option<Correction> {
    if is_bare_no(text) {
        return Some(Correction::Only);
    }
    let lower = text.trim().to_lowercase();
    let body = lower
        .strip_prefix("no,")
        .or_else(|| lower.strip_prefix("no!"))
        .or_else(|| lower.strip_prefix("no "))
        .or_else(|| lower.strip_prefix("nope,"));
    let said_no = body.is_some();
    let body = body.unwrap_or(&lower).trim_start_matches([' ', ',']).trim();
    for m in MEANT {
        if let Some(rest) = body.strip_prefix(m) {
            let start = text.len() - rest.len();
            let rest = text[start..].trim().trim_start_matches([',', ':']).trim();
            return Some(if rest.is_empty() {
                Correction::Only
            } else {
                Correction::Instead(rest.to_string())
            });
        }
    }
    let stripped = body.trim_end_matches(['.', '!']);
    if WRONG.contains(&stripped) || (said_no && stripped.is_empty()) {
        return Some(Correction::Only);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrections() {
        assert_eq!(
            correction("No, I meant the kitchen"),
            Some(Correction::Instead("the kitchen".into()))
        );
        assert_eq!(
            correction("no I meant: go to the lab"),
            Some(Correction::Instead("go to the lab".into()))
        );
        assert_eq!(correction("That's wrong."), Some(Correction::Only));
        assert_eq!(correction("no, that's wrong"), Some(Correction::Only));
        assert_eq!(correction("no!"), Some(Correction::Only));
        assert_eq!(correction("go to the kitchen"), None);
        assert_eq!(correction("now go to the kitchen"), None);
        // A bare "no" says the previous turn was wrong (with no question open).
        assert_eq!(correction("no"), Some(Correction::Only));
        assert!(is_bare_no("Nope."));
        assert!(!is_bare_no("no way"));
    }
}

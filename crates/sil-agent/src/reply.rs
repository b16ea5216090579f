//! Reply wording: place names, lists, and the style that follows the human
//! model (a terse user gets terse replies, without progress chatter or
//! suggestions).

use sil_world::Place;

/// How the agent words its replies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Full sentences, progress updates and suggestions.
    Normal,
    /// Short results only.
    Terse,
}

/// "the Kitchen", "the Professor's Office".
pub fn place_name(p: &Place) -> String {
    format!("the {}", p.display_name)
}

/// "a, b and c".
pub fn list_words(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// The clarification question with its numbered options.
pub fn options_question(lead: &str, options: &[String]) -> String {
    let listed: Vec<String> = options
        .iter()
        .enumerate()
        .map(|(i, o)| format!("{}) {o}", i + 1))
        .collect();
    format!("{lead} Some options are: {}", listed.join(" "))
}

/// `s` with its first letter in upper case.
pub fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

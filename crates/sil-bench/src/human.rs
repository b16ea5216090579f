//! The simulated human of DESIGN.md §5. It says its turn's words (worded
//! by its persona), and answers a clarification question from its hidden
//! intent: it picks the offered option whose plan is the plan of its
//! intent — options are offered as their plans' paraphrases, and equal
//! plans have equal paraphrases — replying with the option's number or
//! words; when none matches it restates the intent. It never volunteers
//! the intent unasked: `say` only ever returns the scripted words.

use crate::scenario::Persona;
use sil_lang::{Context, RulesInterpreter, Utterance};

/// A scripted person.
#[derive(Debug, Clone)]
pub struct SimulatedHuman {
    persona: Persona,
    reader: RulesInterpreter,
}

/// What the human answers to a question.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Reply {
    /// Chose option `index` (0-based), saying `text`.
    Choose {
        /// The option.
        index: usize,
        /// The words.
        text: String,
    },
    /// No option matched: the intent, restated.
    Restate(String),
}

impl Reply {
    /// The words said.
    pub fn text(&self) -> &str {
        match self {
            Reply::Choose { text, .. } | Reply::Restate(text) => text,
        }
    }
}

const ORDINALS: [&str; 5] = ["first", "second", "third", "fourth", "fifth"];

impl SimulatedHuman {
    /// A human of `persona` (the default persona when `None`).
    pub fn new(persona: Option<Persona>) -> Self {
        Self {
            persona: persona.unwrap_or_default(),
            reader: RulesInterpreter::new(),
        }
    }

    fn verbosity(&self) -> f64 {
        self.persona.verbosity.unwrap_or(0.5)
    }

    fn formality(&self) -> f64 {
        self.persona.formality.unwrap_or(0.5)
    }

    /// The turn's words as this person says them: a formal person adds a
    /// polite frame, a wordy one a closing, a terse one drops "please".
    pub fn say(&self, words: &str) -> String {
        let w = words.trim();
        let question = w.ends_with('?');
        let mut out = if self.verbosity() < 0.25 {
            strip_please(w)
        } else {
            w.to_string()
        };
        if !question && self.formality() >= 0.7 && !starts_politely(&out) {
            out = format!("could you please {}", lower_first(&out));
        }
        if !question && self.verbosity() >= 0.75 {
            out = format!("{}, thank you", out.trim_end_matches(['.', '!']));
        }
        out
    }

    /// The plan this person means by `intent`, in the agent's context, as
    /// its paraphrase (what a matching option is labelled).
    pub fn intended(&self, intent: &str, ctx: &Context) -> Option<String> {
        let x = Utterance::new(intent).ok()?;
        let best = self.reader.n_best(&x, ctx).ok()?.into_iter().next()?;
        (!best.plan.needs_clarification()).then(|| best.plan.paraphrase())
    }

    /// The answer to a question offering `options`, meaning `intent`.
    pub fn answer(&self, options: &[String], intent: &str, ctx: &Context) -> Reply {
        let wanted = self.intended(intent, ctx);
        let hit = wanted
            .as_ref()
            .and_then(|w| options.iter().position(|o| o == w));
        match hit {
            Some(index) => {
                let text = if self.verbosity() < 0.25 {
                    (index + 1).to_string()
                } else if self.formality() >= 0.7 {
                    format!("the {} one, please", ORDINALS.get(index).unwrap_or(&"last"))
                } else if self.verbosity() >= 0.75 {
                    format!("option number {} please", index + 1)
                } else {
                    format!("number {}", index + 1)
                };
                Reply::Choose { index, text }
            }
            None => Reply::Restate(self.say(intent)),
        }
    }
}

fn strip_please(s: &str) -> String {
    let words: Vec<&str> = s
        .split_whitespace()
        .filter(|w| {
            !w.trim_matches(|c: char| !c.is_alphanumeric())
                .eq_ignore_ascii_case("please")
        })
        .collect();
    words.join(" ")
}

fn starts_politely(s: &str) -> bool {
    let l = s.to_lowercase();
    ["please", "could you", "would you", "can you", "kindly"]
        .iter()
        .any(|p| l.starts_with(p))
}

fn lower_first(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_lowercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn personas_word_the_same_command_differently() {
        let terse = SimulatedHuman::new(Some(Persona {
            verbosity: Some(0.1),
            formality: Some(0.3),
        }));
        let formal = SimulatedHuman::new(Some(Persona {
            verbosity: Some(0.8),
            formality: Some(0.9),
        }));
        assert_eq!(terse.say("please go to the kitchen"), "go to the kitchen");
        assert_eq!(
            formal.say("Go to the kitchen"),
            "could you please go to the kitchen, thank you"
        );
        // Questions stay questions.
        assert_eq!(formal.say("where are you?"), "where are you?");
    }
}

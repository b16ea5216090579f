//! The clarification protocol's state and the reading of the human's answer
//! (paper §III-B, stage iii): a number ("2", "option 2"), an ordinal ("the
//! second one", "the last"), the option's own words ("the kitchen one"), a
//! yes to a single option or a confirmation, a no — or a new instruction.

use sil_core::plan::Plan;

/// One offered option.
#[derive(Debug, Clone, PartialEq)]
pub struct ClarOption {
    /// The plan it stands for.
    pub plan: Plan,
    /// How it was offered (its paraphrase).
    pub label: String,
    /// Its latent (φ of the paraphrase), for the belief update.
    pub z: Vec<f32>,
    /// Its ranking score.
    pub score: f32,
    /// Whether an interpreter (or a retrieved episode) proposed it, rather
    /// than the dialogue's places filling an unclear one.
    pub from_interpreter: bool,
    /// Who proposed it: the interpreter ("rules", "retrieval",
    /// "openai:…"), "memory" for a retrieved episode, "clarification" for a
    /// place the agent substituted.
    pub by: String,
    /// Whether only an LLM's members read it (no rules or retrieval
    /// reading is the same plan): never offered first when the rules
    /// parser read the whole utterance.
    pub only_llm: bool,
}

impl ClarOption {
    /// `plan` offered by `by`, labelled by its paraphrase, ranked first,
    /// its latent still to be computed.
    pub fn offered(plan: Plan, by: &str, from_interpreter: bool) -> Self {
        Self {
            label: plan.paraphrase(),
            plan,
            z: Vec::new(),
            score: 1.0,
            from_interpreter,
            by: by.to_string(),
            only_llm: false,
        }
    }
}

/// What the agent is waiting for.
#[derive(Debug, Clone, PartialEq)]
pub enum PendingKind {
    /// A choice among options.
    Choose(Vec<ClarOption>),
    /// A yes/no before a risky plan.
    Confirm(ClarOption),
}

/// An open question.
#[derive(Debug, Clone, PartialEq)]
pub struct Pending {
    /// The command that raised it.
    pub utterance: String,
    /// Its sentence embedding u (768-d).
    pub u: Vec<f32>,
    /// Its latent φ(h).
    pub z: Vec<f32>,
    /// U of its interpretation.
    pub uncertainty: f32,
    /// What is asked.
    pub kind: PendingKind,
    /// For an unclear destination: the command's plan, whose unclear place
    /// a place named in the answer fills ("go there" — "the kitchen").
    pub template: Option<Plan>,
    /// The place words the question leaves to the person ("brew room"):
    /// the answer teaches what they mean by them.
    pub phrase: Option<String>,
    /// The reading the question was about (the consensus).
    pub reading: Option<Plan>,
    /// Whether only the beliefs' misalignment asked it (the reading was
    /// clear, executable and not in doubt: "Just to be sure").
    pub only_misaligned: bool,
}

/// How the human answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Answer {
    /// Chose option `n` (0-based), or confirmed (0).
    Choose(usize),
    /// Declined all options.
    Decline,
    /// Not an answer: a new instruction.
    NewInstruction,
}

const ORDINALS: [(&str, usize); 10] = [
    ("first", 0),
    ("one", 0),
    ("second", 1),
    ("two", 1),
    ("third", 2),
    ("three", 2),
    ("fourth", 3),
    ("four", 3),
    ("fifth", 4),
    ("five", 4),
];

const YES: [&str; 9] = [
    "yes", "yeah", "yep", "sure", "ok", "okay", "correct", "right", "exactly",
];
const NO: [&str; 5] = ["no", "nope", "none", "neither", "nah"];
/// Words that carry no choice.
const FILLER: [&str; 14] = [
    "the", "one", "option", "number", "please", "that", "this", "i", "mean", "meant", "want", "go",
    "with", "a",
];

/// Words an answer to a question is made of, besides the choice itself.
const ANSWER_WORDS: [&str; 28] = [
    "the", "one", "option", "number", "please", "that", "this", "i", "mean", "meant", "want", "go",
    "with", "a", "choice", "pick", "take", "choose", "do", "let's", "lets", "us", "it", "is",
    "for", "just", "thanks", "thank",
];

fn words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '\''))
        .filter(|w| !w.is_empty())
        .map(str::to_lowercase)
        .collect()
}

/// Words that tell one motion from its mirror image.
const SIDES: [&str; 8] = [
    "left",
    "right",
    "forward",
    "forwards",
    "back",
    "backward",
    "backwards",
    "around",
];

/// Reads `reply` against `n` options labelled `labels`.
pub fn read_answer(reply: &str, labels: &[String]) -> Answer {
    let w = words(reply);
    let n = labels.len();
    if w.is_empty() || n == 0 {
        return Answer::NewInstruction;
    }
    // A bare number or an ordinal, within the first few words — when the
    // rest reads as an answer ("option 2", "the second one"), not as a new
    // command with a number in it ("drive forward 2 meters").
    let reads_as_answer = w.iter().all(|x| {
        ANSWER_WORDS.contains(&x.as_str())
            || x.trim_end_matches(')').parse::<usize>().is_ok()
            || x == "last"
            || ORDINALS.iter().any(|(o, _)| o == x)
            || YES.contains(&x.as_str())
            || NO.contains(&x.as_str())
    });
    if w.len() <= 4 && reads_as_answer {
        for word in &w {
            if let Ok(k) = word.trim_end_matches(')').parse::<usize>() {
                if (1..=n).contains(&k) {
                    return Answer::Choose(k - 1);
                }
            }
            if word == "last" {
                return Answer::Choose(n - 1);
            }
            if let Some((_, k)) = ORDINALS.iter().find(|(o, _)| o == word) {
                if *k < n && (word != "one" || w.len() == 1) {
                    return Answer::Choose(*k);
                }
            }
        }
        // "Yes" to a list takes the first option, the agent's best reading.
        if YES.contains(&w[0].as_str()) {
            return Answer::Choose(0);
        }
        if NO.contains(&w[0].as_str()) && w.len() <= 2 {
            return Answer::Decline;
        }
    }
    // The option's own words: the option sharing most content words, if clearly best.
    let content: Vec<&String> = w.iter().filter(|x| !FILLER.contains(&x.as_str())).collect();
    if content.is_empty() || content.len() > 8 {
        return Answer::NewInstruction;
    }
    let scores: Vec<f64> = labels
        .iter()
        .map(|l| {
            let lw = words(l);
            // A number or a side the label lacks means another command
            // ("turn right 135°" is not "turn left 90°", however alike).
            let contradicts = content.iter().any(|c| {
                (c.parse::<f64>().is_ok() || SIDES.contains(&c.as_str())) && !lw.contains(c)
            });
            let matched = |c: &str| {
                lw.iter()
                    .any(|x| sil_core::names::name_similarity(x, c) >= 0.9)
            };
            // So does a word that names something the label does not
            // ("go to the waiting room" is not "go to the supply room").
            let names_other = content.iter().any(|c| {
                !matched(c)
                    && !ANSWER_WORDS.contains(&c.as_str())
                    && sil_lang::grounding::can_name(c)
            });
            if contradicts || names_other {
                return 0.0;
            }
            let hits = content.iter().filter(|c| matched(c)).count();
            hits as f64 / content.len() as f64
        })
        .collect();
    let best = scores
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, s)| (i, *s));
    match best {
        Some((i, s)) if s >= 0.6 && scores.iter().filter(|x| **x >= s).count() == 1 => {
            Answer::Choose(i)
        }
        _ => Answer::NewInstruction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels() -> Vec<String> {
        vec![
            "go to the kitchen, then return to where I was".into(),
            "go to the professor's office, then return to where I was".into(),
            "go to the lab, then return to where I was".into(),
        ]
    }

    #[test]
    fn a_restated_command_naming_another_place_chooses_nothing() {
        let l = vec![
            "go to the ward b".to_string(),
            "go to the supply room".to_string(),
        ];
        assert_eq!(
            read_answer("go to the Waiting Room", &l),
            Answer::NewInstruction
        );
        assert_eq!(
            read_answer("the supply room, thanks", &l),
            Answer::Choose(1)
        );
        assert_eq!(read_answer("go to the supply room", &l), Answer::Choose(1));
    }

    #[test]
    fn a_restated_command_with_another_side_or_amount_chooses_nothing() {
        let turns = vec!["turn left 90°".to_string(), "turn right 90°".to_string()];
        assert_eq!(read_answer("turn right 90°", &turns), Answer::Choose(1));
        assert_eq!(
            read_answer("turn right 135°", &turns),
            Answer::NewInstruction
        );
        let one = vec!["turn left 90°".to_string()];
        assert_eq!(read_answer("turn right 90°", &one), Answer::NewInstruction);
    }

    #[test]
    fn numbers_ordinals_and_words_choose() {
        let l = labels();
        assert_eq!(read_answer("2", &l), Answer::Choose(1));
        assert_eq!(read_answer("option 3", &l), Answer::Choose(2));
        assert_eq!(read_answer("the second one", &l), Answer::Choose(1));
        assert_eq!(read_answer("the last", &l), Answer::Choose(2));
        assert_eq!(read_answer("the kitchen", &l), Answer::Choose(0));
        assert_eq!(read_answer("professor's office", &l), Answer::Choose(1));
        assert_eq!(read_answer("none", &l), Answer::Decline);
        // The evaluation's simulated human answers in these forms.
        assert_eq!(read_answer("number 2", &l), Answer::Choose(1));
        assert_eq!(read_answer("option number 3 please", &l), Answer::Choose(2));
        assert_eq!(read_answer("the first one, please", &l), Answer::Choose(0));
    }

    #[test]
    fn other_words_are_a_new_instruction() {
        let l = labels();
        assert_eq!(
            read_answer("turn left 90 degrees", &l),
            Answer::NewInstruction
        );
        assert_eq!(read_answer("7", &l), Answer::NewInstruction);
        assert_eq!(read_answer("", &l), Answer::NewInstruction);
        // Shared words only ("return", "where") do not single out an option.
        assert_eq!(
            read_answer("return to where I was", &l),
            Answer::NewInstruction
        );
    }

    #[test]
    fn a_new_command_with_a_number_is_no_option_number() {
        let l = labels();
        assert_eq!(
            read_answer("drive forward 2 meters", &l),
            Answer::NewInstruction
        );
        assert_eq!(
            read_answer("go to the second aisle", &l),
            Answer::NewInstruction
        );
        assert_eq!(read_answer("turn 1 time", &l), Answer::NewInstruction);
        assert_eq!(read_answer("take 2", &l), Answer::Choose(1));
        assert_eq!(read_answer("yes, the first", &l), Answer::Choose(0));
    }

    #[test]
    fn yes_picks_a_single_option() {
        let one = vec!["go to the kitchen".to_string()];
        assert_eq!(read_answer("yes please", &one), Answer::Choose(0));
        assert_eq!(read_answer("no", &one), Answer::Decline);
    }
}

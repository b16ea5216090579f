//! What an interpreter reads: the utterance and the context the agent
//! passes in (the world's vocabulary, the dialogue, what was taught, what
//! memory recalls), and what it returns.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sil_core::plan::{Plan, Setting};

/// Longest utterance accepted, in bytes (a spoken command is a sentence or
/// a few; anything longer is refused with a message rather than truncated,
/// so no part of a command is silently dropped).
pub const MAX_UTTERANCE: usize = 2000;

/// One human utterance, checked: non-empty and at most [`MAX_UTTERANCE`] bytes.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Utterance {
    text: String,
}

impl Utterance {
    /// Checks `text` and wraps it.
    pub fn new(text: impl Into<String>) -> Result<Self> {
        let text: String = text.into();
        if text.len() > MAX_UTTERANCE {
            return Err(Error::TooLong {
                len: text.len(),
                max: MAX_UTTERANCE,
            });
        }
        if text.trim().is_empty() {
            return Err(Error::Empty);
        }
        Ok(Self { text })
    }

    /// The words as said.
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// A destination of the world, as the interpreter needs to know it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlaceInfo {
    /// The key plans use (`professor_office`).
    pub key: String,
    /// How it is said ("Professor's Office").
    pub display_name: String,
    /// Other names for it.
    #[serde(default)]
    pub aliases: Vec<String>,
    /// Room type (office, kitchen, …), if known.
    #[serde(default)]
    pub room_type: Option<String>,
}

impl PlaceInfo {
    /// Every name of the place: key, display name, aliases.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        std::iter::once(self.key.as_str())
            .chain(std::iter::once(self.display_name.as_str()))
            .chain(self.aliases.iter().map(String::as_str))
    }
}

/// A taught alias: a phrase that stands for a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaughtAlias {
    /// The phrase ("patrol now").
    pub phrase: String,
    /// What it means.
    pub plan: Plan,
}

/// A person's learned name for a class of object ("the bean machine" for
/// the coffee machine), from an answered question or a correction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectAlias {
    /// The phrase ("bean machine").
    pub phrase: String,
    /// The object class it names, as plans write it ("coffee_machine").
    pub class: String,
}

/// A taught preference: a word or condition that stands for a setting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaughtPreference {
    /// The word ("quick").
    pub key: String,
    /// What it means.
    pub setting: Setting,
}

/// Everything besides the words that an interpreter may use. The agent
/// fills it from the world, the dialogue and memory; nothing here is ground
/// truth the robot has not perceived or been told.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Context {
    /// The world's destinations.
    #[serde(default)]
    pub places: Vec<PlaceInfo>,
    /// Object classes the robot knows of (perceived, or on its semantic map).
    #[serde(default)]
    pub objects: Vec<String>,
    /// The place the robot is in now, if any.
    #[serde(default)]
    pub current_place: Option<String>,
    /// Places referred to or visited in the dialogue, most recent first
    /// (what "there" or "that room" can mean).
    #[serde(default)]
    pub recent_places: Vec<String>,
    /// Places the robot went to, most recent first (what "the last visited
    /// area" means); empty when unknown, and then `recent_places` stands in.
    #[serde(default)]
    pub visited_places: Vec<String>,
    /// The plan of the previous turn ("do that again").
    #[serde(default)]
    pub last_plan: Option<Plan>,
    /// Taught aliases of this user.
    #[serde(default)]
    pub aliases: Vec<TaughtAlias>,
    /// Taught preferences of this user.
    #[serde(default)]
    pub preferences: Vec<TaughtPreference>,
    /// This user's learned names for classes of object.
    #[serde(default)]
    pub object_aliases: Vec<ObjectAlias>,
    /// Lines of recalled memory (similar past episodes) for LLM prompts.
    #[serde(default)]
    pub memory: Vec<String>,
    /// max_i S_s(φ(x), φ(x_i)) over this user's episodes, for C_ctx
    /// (`None` with an empty memory).
    #[serde(default)]
    pub max_similarity: Option<f32>,
    /// Ask for the angle of a turn that names a side but no angle ("turn
    /// left") instead of taking the documented default of 90°.
    #[serde(default)]
    pub ask_missing_angle: bool,
    /// This user's commands that worked, newest first, with the plans they
    /// meant (the retrieval parser's own exemplars).
    #[serde(default)]
    pub past_commands: Vec<PastCommand>,
}

/// A command the user gave that worked, with the plan it meant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PastCommand {
    /// The words.
    pub said: String,
    /// The plan.
    pub plan: Plan,
}

impl Context {
    /// A context that knows the world's places and nothing else yet.
    pub fn with_places(places: Vec<PlaceInfo>) -> Self {
        Self {
            places,
            ..Self::default()
        }
    }

    /// Whether the dialogue holds something a deictic word could refer to.
    pub fn has_referent(&self) -> bool {
        !self.recent_places.is_empty() || self.last_plan.is_some()
    }

    /// The words this world and session give names with, for C_ling: every
    /// word of three letters or more of the places' keys, names, aliases and
    /// room types, of the known objects and of the taught phrases, and each
    /// name of several words as one word (lower case; "Ms. Ortiz's Office"
    /// gives "ortiz", "office" and "msortizsoffice", "Mail Room" "mailroom").
    pub fn vocabulary(&self) -> Vec<String> {
        const SKIP: &[&str] = &["the", "and", "for", "with", "from", "into", "near"];
        let names = self
            .places
            .iter()
            .flat_map(|p| p.names().chain(p.room_type.as_deref()))
            .chain(self.objects.iter().map(String::as_str))
            .chain(self.aliases.iter().map(|a| a.phrase.as_str()))
            .chain(self.preferences.iter().map(|p| p.key.as_str()));
        let mut out: Vec<String> = names
            .flat_map(|n| {
                let lower = n.to_lowercase();
                let parts: Vec<&str> = lower
                    .split(|c: char| !c.is_alphanumeric())
                    .filter(|w| !w.is_empty())
                    .collect();
                // A name of several words said as one ("mailroom").
                let joined = (parts.len() > 1).then(|| parts.concat());
                parts
                    .iter()
                    .filter(|w| w.len() >= 3 && !SKIP.contains(w))
                    .map(|w| w.to_string())
                    .chain(joined)
                    .collect::<Vec<_>>()
            })
            .collect();
        out.sort();
        out.dedup();
        out
    }
}

/// How a member samples its answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Temperature T ≥ 0; 0 takes the most likely answer.
    pub temperature: f32,
    /// Seed of the member's random draw.
    pub seed: u64,
}

/// One interpretation: a plan, its one-line paraphrase and the
/// interpreter's score for it (a log-probability for the rules
/// interpreter; the sampled answer's mean token log-probability for an LLM,
/// 0 where the backend gives none).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// What to do.
    pub plan: Plan,
    /// How it reads.
    pub paraphrase: String,
    /// The interpreter's score.
    pub score: f32,
    /// Content words of the utterance this reading leaves unread (the rules
    /// interpreter's coverage accounting; empty where an interpreter does
    /// not say).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unread: Vec<String>,
    /// The interpreter's probability of this reading among all it found
    /// (the rules interpreter's n-best; none for an LLM, whose token
    /// log-probabilities say nothing about other readings).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub probability: Option<f32>,
}

impl Candidate {
    /// A candidate whose paraphrase is the plan's own.
    pub fn new(plan: Plan, score: f32) -> Self {
        let paraphrase = plan.paraphrase();
        Self {
            plan,
            paraphrase,
            score,
            unread: Vec::new(),
            probability: None,
        }
    }
}

//! Uncertainty-aware interpretation (paper §III-D): dispersion D
//! (Eq. dispersion), linguistic confidence C_ling, context novelty C_ctx, the
//! overall U, and the weighted consensus ŷ (Eq. llm-int).

use crate::config::UncertaintyConfig;
use crate::vector::cosine;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// D = 2 / (K(K − 1)) Σ_{i<j} (1 − cos(v_i, v_j)) ∈ [0, 2]; 0 for fewer than two members.
pub fn dispersion(members: &[&[f32]]) -> Result<f32> {
    let k = members.len();
    if k < 2 {
        return Ok(0.0);
    }
    let dim = members[0].len();
    let mut norms = Vec::with_capacity(k);
    for m in members {
        crate::vector::check_direction(m, dim)?;
        norms.push(crate::vector::norm(m));
    }
    let mut sum = 0.0f32;
    for i in 0..k {
        for j in (i + 1)..k {
            let c = (crate::vector::dot(members[i], members[j]) / (norms[i] * norms[j]))
                .clamp(-1.0, 1.0);
            sum += 1.0 - c;
        }
    }
    Ok((2.0 * sum / (k * (k - 1)) as f32).clamp(0.0, 2.0))
}

/// C_ctx = 1 − max_i S_s(φ(x), φ(x_i)); total novelty (1) with an empty memory.
pub fn context_novelty(max_similarity: Option<f32>) -> f32 {
    match max_similarity {
        Some(s) if s.is_finite() => (1.0 - s).clamp(0.0, 1.0),
        _ => 1.0,
    }
}

/// U(x) = α_u D + (1 − α_u)(1 − C_ling) + β_u C_ctx, clamped to [0, 1].
pub fn overall_uncertainty(d: f32, c_ling: f32, c_ctx: f32, cfg: &UncertaintyConfig) -> f32 {
    let u = cfg.alpha_u * d.clamp(0.0, 2.0)
        + (1.0 - cfg.alpha_u) * (1.0 - c_ling.clamp(0.0, 1.0))
        + cfg.beta_u * c_ctx.clamp(0.0, 1.0);
    if u.is_nan() {
        1.0
    } else {
        u.clamp(0.0, 1.0)
    }
}

/// What C_ling may know besides the words: the dialogue and the
/// vocabulary of the world and the session. Nothing about one building is
/// built in: the names come from the world's places (names, aliases, room
/// types), the objects the robot knows of and the user's taught words.
#[derive(Debug, Clone, Copy)]
pub struct LingContext<'a> {
    /// Whether the dialogue holds something a deictic word could refer to.
    pub has_referent: bool,
    /// Known names or words of names, lower case, words separated by
    /// spaces ("loading bay", "ortiz", "patrol now").
    pub known: &'a [String],
    /// Content words the interpretation read nothing into (coverage
    /// accounting of the interpreter; 0 when it does not say).
    pub unread: u32,
    /// The interpreter's own probability of its best reading (1 when it
    /// gives none, as an LLM without log-probabilities).
    pub reading_p: f32,
}

impl LingContext<'_> {
    /// No dialogue, no names, nothing unread, a certain reading.
    pub const NONE: LingContext<'static> = LingContext {
        has_referent: false,
        known: &[],
        unread: 0,
        reading_p: 1.0,
    };
}

/// What the rule-based linguistic classifier found in a text.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LinguisticFeatures {
    /// Hedging expressions ("maybe", "I think", "perhaps", …).
    pub hedges: u32,
    /// Vague quantities ("a bit", "some", "somewhere", …).
    pub vague: u32,
    /// Deictic references ("there", "that room", "it", "again", …).
    pub deictic: u32,
    /// Whether the dialogue context holds something they could refer to.
    pub has_referent: bool,
    /// Clauses (split at "and", "then", "if", "otherwise", commas, …).
    pub clauses: u32,
    /// Words.
    pub words: u32,
    /// A motion verb without any number, direction or known name.
    pub underspecified: bool,
    /// Content words the interpretation did not read.
    #[serde(default)]
    pub unread: u32,
    /// How far the interpreter's probability p of its best reading falls
    /// short of a sure reading: max(0, 0.7 − p) / 0.7.
    #[serde(default)]
    pub reading_doubt: f32,
}

const HEDGES: &[&str] = &[
    "maybe",
    "perhaps",
    "i think",
    "i guess",
    "probably",
    "might",
    "not sure",
    "kind of",
    "sort of",
    "possibly",
    "or something",
    "whatever",
    "i suppose",
];
const VAGUE: &[&str] = &[
    "a bit",
    "a little",
    "some ",
    "somewhere",
    "a few",
    "roughly",
    "a while",
    "a couple",
    "slightly",
    "somewhat",
    "stuff",
];
/// "around" is vague before an amount ("around 2 m"), not in "turn around".
const VAGUE_AROUND_AFTER: &[&str] = &[
    "turn", "spin", "look", "swing", "come", "walk", "drive", "halfway", "way",
];
/// Deictic phrases, longest first (a longer one consumes its words, so
/// "over there" counts once).
const DEICTIC: &[&[&str]] = &[
    &["do", "that", "again"],
    &["do", "it", "again"],
    &["that", "again"],
    &["it", "again"],
    &["same", "place"],
    &["back", "there"],
    &["over", "there"],
    &["that", "room"],
    &["that", "place"],
    &["that", "way"],
    &["the", "location"],
    &["the", "place"],
    &["this", "one"],
    &["that", "one"],
    &["the", "other"],
    &["do", "that"],
    &["there"],
    &["it"],
    &["again"],
];

/// Greetings before "there" ("hey there") point at nothing.
const GREETINGS: &[&str] = &["hey", "hi", "hello", "ok", "okay"];
/// Words before "there" that make it existential ("is there a cup").
const EXISTENTIAL_BEFORE_THERE: &[&str] = &["is", "was", "are", "were", "be", "been"];
/// Words around "it" that make it a dummy subject ("does it take", "it takes").
const DUMMY_IT_BEFORE: &[&str] = &[
    "does",
    "do",
    "did",
    "would",
    "will",
    "is",
    "was",
    "make",
    "appreciate",
    "love",
    "like",
];
const DUMMY_IT_AFTER: &[&str] = &[
    "takes", "take", "is", "was", "would", "will", "isn't", "wasn't", "wouldn't", "won't", "might",
    "could", "should", "seems", "may",
];

/// Deictic references among `words` (lower case, punctuation stripped),
/// leaving out existential "there" and dummy "it"; and where the first is.
fn count_deictic(words: &[&str]) -> (u32, Option<usize>) {
    let mut n = 0;
    let mut first = None;
    let mut i = 0;
    'outer: while i < words.len() {
        for phrase in DEICTIC {
            let k = phrase.len();
            if i + k <= words.len() && words[i..i + k] == **phrase {
                let prev = i.checked_sub(1).map(|j| words[j]);
                let next = words.get(i + k).copied();
                let expletive = match *phrase {
                    ["there"] => {
                        prev.is_some_and(|p| {
                            EXISTENTIAL_BEFORE_THERE.contains(&p) || GREETINGS.contains(&p)
                        }) || next.is_some_and(|w| matches!(w, "is" | "are" | "was" | "were"))
                    }
                    ["it"] => {
                        prev.is_some_and(|p| DUMMY_IT_BEFORE.contains(&p))
                            || next.is_some_and(|w| DUMMY_IT_AFTER.contains(&w))
                    }
                    // "face the other way" points at no earlier thing.
                    ["the", "other"] => {
                        next.is_some_and(|w| matches!(w, "way" | "direction" | "side"))
                    }
                    _ => false,
                };
                if !expletive {
                    n += 1;
                    first.get_or_insert(i);
                }
                i += k;
                continue 'outer;
            }
        }
        i += 1;
    }
    (n, first)
}

const CLAUSE_MARKERS: &[&str] = &[
    " and ",
    " then ",
    " if ",
    " otherwise",
    " unless ",
    " after that",
    ", ",
    " but ",
    " while ",
];
const MOTION_VERBS: &[&str] = &[
    "move", "go", "turn", "rotate", "drive", "head", "spin", "walk", "back up",
];
/// Words that specify a motion in any world: directions, units, the start.
const SPECIFIERS: &[&str] = &[
    "forward", "backward", "back", "left", "right", "ahead", "meter", "metre", "feet", "foot",
    "inch", "yard", "cm", "degree", "°", "home", "start", "origin", "circle", "around", "here",
    "speed", "fast", "slow", "quick", "charg", "recharg",
];
/// Hedges that are politeness in a request, not doubt about it
/// ("could you possibly …", "I think it would be best if you …").
const POLITE_HEDGES: &[&str] = &[
    "could you possibly",
    "can you possibly",
    "would you possibly",
    "if you could possibly",
    "i think it would be",
    "i think you should",
    "could you maybe",
    "can you maybe",
    "would you maybe",
    "you could maybe",
    "could you perhaps",
    "can you perhaps",
    "would you perhaps",
    "you could perhaps",
    "it might be good",
    "it might be nice",
    "it might be best",
    "it might be a good idea",
    "might be able to",
    "may be able to",
];
/// Number words that make a motion specific.
const NUMBER_WORDS: &[&str] = &[
    "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "twenty",
    "thirty", "forty", "fifty", "sixty", "ninety", "half", "hundred", "quarter",
];

/// Weights of the classifier (documented in [`linguistic_confidence`]).
const W_HEDGE: f32 = 0.3;
const W_VAGUE: f32 = 0.25;
const W_DEICTIC_UNRESOLVED: f32 = 0.35;
const W_DEICTIC_RESOLVED: f32 = 0.1;
const W_COMPLEX: f32 = 0.15;
const W_UNDERSPECIFIED: f32 = 0.25;
const W_UNREAD: f32 = 0.3;
const W_DOUBT: f32 = 0.6;
/// The reading probability from which the interpreter counts as sure.
const CONFIDENT_READING: f32 = 0.7;

/// Whether the word sequence `phrase` occurs in `words`.
fn contains_words(words: &[&str], phrase: &str) -> bool {
    let p: Vec<&str> = phrase.split_whitespace().collect();
    // A one-word name a transcriber split in two ("work shop"), a name of
    // two words said as one ("mailroom").
    let split = p.len() == 1 && words.windows(2).any(|w| w.concat() == p[0]);
    let joined = p.len() > 1 && words.contains(&p.concat().as_str());
    !p.is_empty() && (split || joined || words.windows(p.len()).any(|w| w == p.as_slice()))
}

impl LinguisticFeatures {
    /// Extracts the features of `text` in the context `ctx`.
    pub fn of(text: &str, ctx: &LingContext<'_>) -> Self {
        let lower = format!(" {} ", text.to_lowercase());
        let count = |markers: &[&str]| {
            markers
                .iter()
                .map(|m| lower.matches(m).count() as u32)
                .sum::<u32>()
        };
        let words: Vec<&str> = lower.split_whitespace().collect();
        let bare: Vec<&str> = words
            .iter()
            .map(|w| w.trim_matches(|c: char| !c.is_alphanumeric() && c != '°'))
            .filter(|w| !w.is_empty())
            .collect();
        let motion = bare.iter().any(|w| MOTION_VERBS.contains(w)) || lower.contains(" back up ");
        let numbers = lower.chars().any(|c| c.is_ascii_digit())
            || bare.iter().any(|w| NUMBER_WORDS.contains(w));
        let specific = bare.iter().any(|w| {
            SPECIFIERS
                .iter()
                .any(|s| w.starts_with(s) && w.len() <= s.len() + 2)
        }) || {
            let tokens: Vec<&str> = lower
                .split(|c: char| !c.is_alphanumeric())
                .filter(|w| !w.is_empty())
                .collect();
            ctx.known.iter().any(|k| contains_words(&tokens, k))
        };
        let around_vague = bare
            .iter()
            .enumerate()
            .filter(|(i, w)| {
                // "what's around you": a place, no amount.
                let around_someone = bare
                    .get(i + 1)
                    .is_some_and(|n| matches!(*n, "you" | "yourself" | "me" | "us"));
                **w == "around"
                    && !around_someone
                    && !i
                        .checked_sub(1)
                        .is_some_and(|j| VAGUE_AROUND_AFTER.contains(&bare[j]))
            })
            .count() as u32;
        // "roughly two meters", "around 2 m": an amount was given; the
        // approximation asks for no question.
        let is_number =
            |w: &str| w.starts_with(|c: char| c.is_ascii_digit()) || NUMBER_WORDS.contains(&w);
        let approximate = bare
            .windows(2)
            .filter(|p| matches!(p[0], "roughly" | "around") && is_number(p[1]))
            .count() as u32;
        // A name said before a deictic word is what it points at ("go to
        // gallery 2 and take a photo of it").
        let (deictic, first_deictic) = count_deictic(&bare);
        let named_before = first_deictic.is_some_and(|d| {
            ctx.known.iter().any(|k| {
                let k: Vec<&str> = k.split_whitespace().collect();
                !k.is_empty() && bare[..d].windows(k.len()).any(|w| w == k.as_slice())
            })
        });
        let asks = lower.trim_end().ends_with('?')
            || bare.first().is_some_and(|w| {
                matches!(
                    *w,
                    "where" | "what" | "which" | "how" | "when" | "who" | "did" | "was" | "were"
                )
            });
        Self {
            hedges: count(HEDGES).saturating_sub(count(POLITE_HEDGES)),
            vague: (count(VAGUE) + around_vague).saturating_sub(approximate),
            deictic,
            has_referent: ctx.has_referent || named_before,
            clauses: 1 + count(CLAUSE_MARKERS),
            words: words.len() as u32,
            // A question ("where did you go last") asks for no motion.
            underspecified: motion && !numbers && !specific && !asks,
            unread: ctx.unread,
            // A documented default the reading weighs above its rivals (a
            // circle to the left, 0.7) is no doubt; a reading below that is.
            reading_doubt: if ctx.reading_p.is_finite() {
                ((CONFIDENT_READING - ctx.reading_p.clamp(0.0, 1.0)) / CONFIDENT_READING).max(0.0)
            } else {
                0.0
            },
        }
    }

    /// C_ling ∈ [0, 1]: 1 − Σ penalties, where
    /// hedging 0.3 each, vague quantities 0.25 each, deictic references 0.35
    /// each without a referent in context (0.1 with one), structural complexity
    /// 0.15 × (0.5 per clause beyond two + words beyond 30 / 30), an
    /// underspecified motion command 0.25, 0.3 for each content word the
    /// interpretation read nothing into, and 0.6 × max(0, 0.7 − p) / 0.7
    /// where p is the interpreter's own probability of its best reading (a
    /// name two places share, a side not said; a default it weighs at 0.7
    /// or more is no doubt).
    pub fn confidence(&self) -> f32 {
        let deictic_w = if self.has_referent {
            W_DEICTIC_RESOLVED
        } else {
            W_DEICTIC_UNRESOLVED
        };
        let complexity = 0.5 * self.clauses.saturating_sub(2) as f32
            + self.words.saturating_sub(30) as f32 / 30.0;
        let penalty = W_HEDGE * self.hedges as f32
            + W_VAGUE * self.vague as f32
            + deictic_w * self.deictic as f32
            + W_COMPLEX * complexity.min(1.0)
            + if self.underspecified {
                W_UNDERSPECIFIED
            } else {
                0.0
            }
            + W_UNREAD * self.unread as f32
            + W_DOUBT * self.reading_doubt;
        (1.0 - penalty).clamp(0.0, 1.0)
    }
}

/// C_ling of `text` in `ctx` (see [`LinguisticFeatures::confidence`]).
pub fn linguistic_confidence(text: &str, ctx: &LingContext<'_>) -> f32 {
    LinguisticFeatures::of(text, ctx).confidence()
}

/// ROC AUC of `positive` scores against `negative` ones (Mann–Whitney;
/// ties count half): how well U separates ambiguous commands (positive)
/// from clear ones. `None` when either side is empty.
pub fn roc_auc(positive: &[f32], negative: &[f32]) -> Option<f64> {
    if positive.is_empty() || negative.is_empty() {
        return None;
    }
    let mut wins = 0.0;
    for p in positive {
        for n in negative {
            wins += if p > n {
                1.0
            } else if p == n {
                0.5
            } else {
                0.0
            };
        }
    }
    Some(wins / (positive.len() * negative.len()) as f64)
}

/// One ensemble member as the consensus sees it.
#[derive(Debug, Clone, Copy)]
pub struct Member<'a> {
    /// Embedding of its paraphrase.
    pub embedding: &'a [f32],
    /// Sampling temperature.
    pub temperature: f32,
    /// Its own uncertainty U_k = 1 − C_ling(y_k).
    pub uncertainty: f32,
}

/// The outcome of (Eq. llm-int).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Consensus {
    /// Index of ŷ among the members.
    pub index: usize,
    /// Σ_k w_k K(y_k, y_j)(1 − U_k) for every candidate j.
    pub scores: Vec<f32>,
    /// w_k = softmax(−T_k / t_scale).
    pub weights: Vec<f32>,
}

/// ŷ = argmax_j Σ_k w_k · K(y_k, y_j) · (1 − U_k), with K = max(0, cos) and
/// temperature weights favouring conservative members. Ties go to the lower index.
pub fn consensus(members: &[Member<'_>], cfg: &UncertaintyConfig) -> Result<Consensus> {
    if members.is_empty() {
        return Err(Error::Empty("consensus of an empty ensemble"));
    }
    let scale = if cfg.weight_temperature > 0.0 {
        cfg.weight_temperature
    } else {
        1.0
    };
    let logits: Vec<f32> = members
        .iter()
        .map(|m| -m.temperature.max(0.0) / scale)
        .collect();
    let weights = crate::vector::softmax(&logits);
    let mut scores = Vec::with_capacity(members.len());
    for candidate in members {
        let mut s = 0.0;
        for (k, m) in members.iter().enumerate() {
            let kernel = cosine(m.embedding, candidate.embedding)?.max(0.0);
            s += weights[k] * kernel * (1.0 - m.uncertainty.clamp(0.0, 1.0));
        }
        scores.push(s);
    }
    let index = scores
        .iter()
        .enumerate()
        .fold(0, |best, (i, s)| if *s > scores[best] { i } else { best });
    Ok(Consensus {
        index,
        scores,
        weights,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispersion_by_hand() {
        // Three members: two identical, one orthogonal: pairs 0, 1, 1 → 2/(3·2)·2 = 2/3.
        let a = [1.0f32, 0.0];
        let b = [0.0f32, 1.0];
        let d = dispersion(&[&a, &a, &b]).unwrap();
        assert!((d - 2.0 / 3.0).abs() < 1e-6);
        assert_eq!(dispersion(&[&a]).unwrap(), 0.0);
        let opposite = [-1.0f32, 0.0];
        assert!((dispersion(&[&a, &opposite]).unwrap() - 2.0).abs() < 1e-6);
        assert!(dispersion(&[&a, &[0.0, 0.0][..]]).is_err());
    }

    #[test]
    fn overall_uncertainty_by_hand() {
        let cfg = UncertaintyConfig::default();
        // 0.5·0.4 + 0.5·(1 − 0.6) + 0.1·0.5 = 0.2 + 0.2 + 0.05
        assert!((overall_uncertainty(0.4, 0.6, 0.5, &cfg) - 0.45).abs() < 1e-6);
        assert_eq!(overall_uncertainty(2.0, 0.0, 1.0, &cfg), 1.0);
        assert_eq!(context_novelty(None), 1.0);
        assert!((context_novelty(Some(0.8)) - 0.2).abs() < 1e-6);
    }

    #[test]
    fn clear_and_ambiguous_commands_differ_in_linguistic_confidence() {
        let none = LingContext::NONE;
        let known = LingContext {
            has_referent: true,
            ..none
        };
        let f = |t: &str| LinguisticFeatures::of(t, &none);
        let clear = linguistic_confidence("Move forward 1.5 m.", &none);
        let go_there = linguistic_confidence("Go there and return here", &none);
        let go_there_known = linguistic_confidence("Go there and return here", &known);
        let hedged = linguistic_confidence("maybe move a bit, I think", &none);
        assert_eq!(clear, 1.0);
        assert!(go_there < 0.7, "{go_there}");
        assert!(go_there_known > go_there);
        assert!(hedged < 0.3, "{hedged}");
        assert!(f("move").underspecified);
        // Existential "there" and dummy "it" point at nothing.
        assert_eq!(f("Was there a cup in the kitchen?").deictic, 0);
        assert_eq!(f("how long does it take to get there").deictic, 1);
        assert_eq!(f("go over there").deictic, 1);
        assert!(!f("turn left").underspecified);
        // "turn around" is no vague amount, nor "around two meters" (an
        // amount was said); "around a bit" is.
        assert_eq!(f("turn around").vague, 0);
        assert_eq!(f("go forward around two meters").vague, 0);
        assert_eq!(f("drive roughly 2 m").vague, 0);
        assert_eq!(f("drive roughly a bit").vague, 2);
        assert_eq!(f("tell me what's around you").vague, 0);
        assert_eq!(f("I was hoping you might be able to turn left").hedges, 0);
        // A place is specific only if the world (or the session) names it.
        assert!(f("go to the loading bay").underspecified);
        let names = ["loading bay".to_string()];
        let world = LingContext {
            known: &names,
            ..none
        };
        assert!(!LinguisticFeatures::of("go to the loading bay", &world).underspecified);
        assert!(f("go to the kitchen").underspecified);
        // Words the interpretation left unread lower the confidence.
        let unread = LingContext { unread: 2, ..none };
        assert!(linguistic_confidence("move forward 2 m open the door", &unread) < 0.5);
        let doubt = LingContext {
            reading_p: 0.5,
            ..none
        };
        // 1 − 0.6 × (0.7 − 0.5) / 0.7
        let want = 1.0 - 0.6 * 0.2 / 0.7;
        assert!((linguistic_confidence("turn left", &doubt) - want).abs() < 1e-6);
    }

    #[test]
    fn roc_auc_by_hand() {
        assert_eq!(roc_auc(&[0.9, 0.8], &[0.1, 0.2]), Some(1.0));
        assert_eq!(roc_auc(&[0.5], &[0.5]), Some(0.5));
        assert_eq!(roc_auc(&[0.1], &[0.9]), Some(0.0));
        assert_eq!(roc_auc(&[], &[0.9]), None);
    }

    #[test]
    fn consensus_picks_the_agreeing_conservative_member() {
        let a = [1.0f32, 0.0, 0.0];
        let a2 = [0.95f32, 0.05, 0.0];
        let b = [0.0f32, 0.0, 1.0];
        let members = [
            Member {
                embedding: &b,
                temperature: 1.2,
                uncertainty: 0.1,
            },
            Member {
                embedding: &a,
                temperature: 0.2,
                uncertainty: 0.1,
            },
            Member {
                embedding: &a2,
                temperature: 0.6,
                uncertainty: 0.1,
            },
        ];
        let c = consensus(&members, &UncertaintyConfig::default()).unwrap();
        assert!(c.index == 1 || c.index == 2);
        assert!(c.weights[1] > c.weights[2] && c.weights[2] > c.weights[0]);
        assert!((c.weights.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        assert!(consensus(&[], &UncertaintyConfig::default()).is_err());
    }
}

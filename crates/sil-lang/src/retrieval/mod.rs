//! The retrieval-based semantic parser: the ensemble's second,
//! structurally different interpreter (ARCHITECTURE.md, `crates/sil-lang`).
//!
//! It reads a command by analogy instead of by grammar:
//!
//! 1. the words are lexed and read as the rules interpreter reads them
//!    (numbers, units, repairs, fillers) and split into clauses;
//! 2. each clause is *delexicalised* (`slots`): places, objects and taught
//!    phrases found through the world's and the session's names, numbers with
//!    their units and sides are written as fixed fillers ("head over to the
//!    loading bay" → "head over to the room");
//! 3. the delexicalised clause is embedded (MiniLM) and compared with every
//!    exemplar (`bank`) that takes exactly the clause's slots — the
//!    shipped bank and the user's own successful commands;
//! 4. the nearest one's skeleton is filled with the clause's values.
//!
//! A clause no exemplar matches well enough, a slot no skeleton takes (a
//! duration, a second place), a negation, a repair left open ("turn left,
//! no,"), or any clause left unread makes the parser abstain: it gives no
//! reading rather than part of one. Its reading joins the ensemble as one
//! more member, so where the two interpreters disagree the dispersion D
//! rises and the agent asks, and a paraphrase the grammar has no reading
//! for is offered as an option; a [`Reading::trusted`] one stands alone
//! where the grammar has no complete reading.

pub(crate) mod bank;
pub(crate) mod slots;

use crate::rules::{self, lexer, sequence};
use crate::{Candidate, Context, Result, Utterance};
use bank::Exemplar;
use serde::{Deserialize, Serialize};
use sil_core::plan::Plan;
use sil_core::{Embedder, Embedding};
use slots::{Delexicalised, Names, SlotKind};
use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, Mutex, OnceLock};

/// Embeddings of delexicalised texts kept per parser (past commands and
/// queries); cleared when full.
const CACHE_CAPACITY: usize = 4096;

/// How the retrieval parser decides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RetrievalConfig {
    /// Cosine similarity a clause needs to its nearest exemplar for a reading.
    pub min_similarity: f32,
    /// The temperature its member is weighted at in the consensus
    /// (w = softmax(−T / τ) with the rules members').
    pub temperature: f32,
    /// The newest successful commands of the user that join the bank.
    pub past_commands: usize,
    /// Similarity to an exemplar at which its reading stands alone where
    /// the interpreter has no complete reading: a saying of the bank or one
    /// of the user's own past commands (understood before, through a
    /// question), word for word but for the values.
    pub trust_similarity: f32,
}

impl Default for RetrievalConfig {
    fn default() -> Self {
        Self {
            min_similarity: 0.6,
            temperature: 0.3,
            past_commands: 200,
            trust_similarity: 0.95,
        }
    }
}

/// The retrieval parser (see the module docs).
pub struct RetrievalParser {
    embedder: Arc<dyn Embedder>,
    bank: Arc<Vec<Exemplar>>,
    bank_vectors: OnceLock<Arc<Vec<Embedding>>>,
    cache: Mutex<HashMap<String, Embedding>>,
    /// Past commands as exemplars, by their words and plan, for the names
    /// they were read with (a fingerprint of the context's names).
    past_cache: Mutex<(u64, HashMap<String, Option<Exemplar>>)>,
    config: RetrievalConfig,
}

/// The shipped bank's embeddings per embedder, shared by every parser of the
/// process (a benchmark builds a fresh agent per command): keyed by the
/// embedder's fingerprint, its embedding of a fixed probe.
type SharedVectors = Mutex<Vec<(Vec<u32>, Arc<Vec<Embedding>>)>>;
static BANK_VECTORS: OnceLock<SharedVectors> = OnceLock::new();
/// The shipped bank, read once (or why it could not be).
static SHIPPED: OnceLock<std::result::Result<Arc<Vec<Exemplar>>, Arc<crate::Error>>> =
    OnceLock::new();

/// A clause's best match.
struct Match {
    plan: Plan,
    similarity: f32,
    from_past: bool,
    /// The clause is the exemplar but for its verb, one the grammar does not know.
    by_analogy: bool,
}

/// The parser's reading of a command.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The plan, its paraphrase, and ln of the weakest clause's similarity.
    pub candidate: Candidate,
    /// The weakest clause's similarity to its exemplar.
    pub similarity: f32,
    /// Whether every clause was read from the user's own past commands.
    pub from_past: bool,
    /// Whether the reading may stand alone where the interpreter has no
    /// complete one: every clause is an exemplar word for word but for the
    /// values (similarity ≥ `trust_similarity`; a saying of the bank or the
    /// user's own past command) or an exemplar but for a verb the grammar
    /// does not know, in a frame of motion ("scoot over to the kitchen" as
    /// "pop over to the kitchen"; never "wipe the kitchen").
    pub trusted: bool,
}

impl RetrievalParser {
    /// A parser over the shipped bank, embedding with `embedder`.
    pub fn new(embedder: Arc<dyn Embedder>, config: RetrievalConfig) -> Result<Self> {
        let bank = SHIPPED
            .get_or_init(|| Exemplar::shipped().map(Arc::new).map_err(Arc::new))
            .clone()
            .map_err(|e| crate::Error::Config(e.to_string()))?;
        Ok(Self::with_bank(embedder, bank, config))
    }

    /// A parser over `bank`.
    pub(crate) fn with_bank(
        embedder: Arc<dyn Embedder>,
        bank: Arc<Vec<Exemplar>>,
        config: RetrievalConfig,
    ) -> Self {
        Self {
            embedder,
            bank,
            bank_vectors: OnceLock::new(),
            cache: Mutex::new(HashMap::new()),
            past_cache: Mutex::new((0, HashMap::new())),
            config,
        }
    }

    /// The settings.
    pub fn config(&self) -> &RetrievalConfig {
        &self.config
    }

    fn bank_vectors(&self) -> Result<Arc<Vec<Embedding>>> {
        if let Some(v) = self.bank_vectors.get() {
            return Ok(v.clone());
        }
        let probe: Vec<u32> = self
            .embedder
            .embed_one("a fixed probe of the exemplar bank")?
            .as_slice()
            .iter()
            .map(|x| x.to_bits())
            .collect();
        let shared = BANK_VECTORS.get_or_init(|| Mutex::new(Vec::new()));
        let found = shared
            .lock()
            .ok()
            .and_then(|s| s.iter().find(|(p, _)| *p == probe).map(|(_, v)| v.clone()));
        let vectors = match found {
            Some(v) if v.len() == self.bank.len() => v,
            _ => {
                let texts: Vec<&str> = self.bank.iter().map(|e| e.text.as_str()).collect();
                let mut all = Vec::with_capacity(texts.len());
                for chunk in texts.chunks(64) {
                    all.extend(self.embedder.embed(chunk)?);
                }
                let v = Arc::new(all);
                if let Ok(mut s) = shared.lock() {
                    s.push((probe, v.clone()));
                }
                v
            }
        };
        Ok(self.bank_vectors.get_or_init(|| vectors).clone())
    }

    /// Embeds `texts`, from the cache where it can.
    fn embed_cached(&self, texts: &[&str]) -> Result<Vec<Embedding>> {
        let mut cache = self
            .cache
            .lock()
            .map_err(|_| crate::Error::Model("the retrieval cache was poisoned".into()))?;
        let missing: Vec<&str> = texts
            .iter()
            .copied()
            .filter(|t| !cache.contains_key(*t))
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        if !missing.is_empty() {
            if cache.len() + missing.len() > CACHE_CAPACITY {
                cache.clear();
            }
            for (t, e) in missing.iter().zip(self.embedder.embed(&missing)?) {
                cache.insert((*t).to_string(), e);
            }
        }
        texts
            .iter()
            .map(|t| {
                cache.get(*t).cloned().ok_or_else(|| {
                    crate::Error::Model("the embedder returned too few embeddings".into())
                })
            })
            .collect()
    }

    /// The user's past commands as exemplars.
    fn past_exemplars(&self, ctx: &Context, names: &Names<'_>) -> Vec<Exemplar> {
        if ctx.past_commands.is_empty() {
            return Vec::new();
        }
        let fingerprint = names_fingerprint(ctx);
        let mut guard = self.past_cache.lock().unwrap_or_else(|p| p.into_inner());
        let (seen_with, cache) = &mut *guard;
        if *seen_with != fingerprint || cache.len() > CACHE_CAPACITY {
            cache.clear();
            *seen_with = fingerprint;
        }
        let mut lexicon = None;
        ctx.past_commands
            .iter()
            .take(self.config.past_commands)
            .filter_map(|p| {
                let key = format!("{}\u{1f}{}", p.said, p.plan.paraphrase());
                cache
                    .entry(key)
                    .or_insert_with(|| {
                        let lexicon = lexicon.get_or_insert_with(|| rules::lexicon(ctx));
                        let toks = rules::as_read(&lexer::tokenize(&p.said, lexicon), ctx);
                        Exemplar::from_episode(&slots::delexicalise(&toks, names), &p.plan)
                    })
                    .clone()
            })
            .collect()
    }

    /// The reading of `x`, or `None` when the parser abstains (see the
    /// module docs).
    pub fn read(&self, x: &Utterance, ctx: &Context) -> Result<Option<Reading>> {
        let names = Names::of(ctx);
        let said = lexer::tokenize(x.text(), &rules::lexicon(ctx));
        if rules::repair_left_open(&said) {
            return Ok(None);
        }
        let toks = rules::as_read(&said, ctx);
        let whole = slots::delexicalise(&toks, &names);
        if whole.words().any(|w| NEGATIONS.contains(&w)) {
            return Ok(None);
        }
        let clauses: Vec<Delexicalised> = sequence::split(&toks)
            .into_iter()
            .map(|c| slots::delexicalise(c, &names))
            .filter(|d| d.has_words || !d.slots.is_empty())
            .collect();
        if clauses.is_empty() {
            return Ok(None);
        }
        let past = self.past_exemplars(ctx, &names);
        // One batch for every text to match (the model's cost is per call
        // as much as per word).
        let mut queries: Vec<&str> = clauses.iter().map(|c| c.text.as_str()).collect();
        if !past.is_empty() {
            queries.push(&whole.text);
        }
        self.embed_cached(&queries)?;
        // The whole command first (a past command may be a whole sequence),
        // then clause by clause.
        if !past.is_empty() {
            if let Some(m) = self.best_match(&whole, &past, &[], ctx)? {
                return Ok(Some(self.candidate(vec![m])));
            }
        }
        let bank_vectors = self.bank_vectors()?;
        let mut matches = Vec::with_capacity(clauses.len());
        for c in &clauses {
            if let Some(m) = self.best_match(c, &past, &bank_vectors, ctx)? {
                matches.push(m);
                continue;
            }
            // A spoken run-on ("go to the kitchen take a picture"): each
            // part from a verb on must read.
            let parts = run_on_parts(c);
            if parts.len() < 2 {
                return Ok(None);
            }
            for part in &parts {
                match self.best_match(part, &past, &bank_vectors, ctx)? {
                    Some(m) => matches.push(m),
                    None => return Ok(None),
                }
            }
        }
        Ok(Some(self.candidate(matches)))
    }

    fn candidate(&self, matches: Vec<Match>) -> Reading {
        let similarity = matches.iter().map(|m| m.similarity).fold(1.0f32, f32::min);
        let from_past = matches.iter().all(|m| m.from_past);
        let trusted = matches
            .iter()
            .all(|m| m.similarity >= self.config.trust_similarity || m.by_analogy);
        let steps = matches.into_iter().flat_map(|m| m.plan.steps).collect();
        Reading {
            candidate: Candidate::new(Plan::new(steps), similarity.max(1e-6).ln()),
            similarity,
            from_past,
            trusted,
        }
    }

    /// The nearest exemplar of `past` and the shipped bank (with its
    /// `bank_vectors`; empty to leave the bank out) that takes exactly the
    /// clause's slots, filled — if it is near enough.
    fn best_match(
        &self,
        clause: &Delexicalised,
        past: &[Exemplar],
        bank_vectors: &[Embedding],
        ctx: &Context,
    ) -> Result<Option<Match>> {
        if !clause.has_words || clause.slots.iter().any(|s| s.kind == SlotKind::Duration) {
            return Ok(None);
        }
        let bank: &[Exemplar] = if bank_vectors.is_empty() {
            &[]
        } else {
            &self.bank
        };
        // Words the grammar gives a meaning to must be in the exemplar too:
        // an exemplar that ignores "twice", "slowly" or "picture" would drop
        // part of the command. Words the grammar does not know ("trundle")
        // are what analogy is for.
        let unaccounted: Vec<&str> = clause
            .words()
            .filter(|w| !FUNCTION_WORDS.contains(w) && rules::is_grammar_word(w))
            .collect();
        // And the exemplar's own content words (besides its verb) must be
        // said, or stand for a word the grammar does not know ("grab a pic"
        // for "take a picture"): "turn" is not "turn around".
        let unknown = clause
            .words()
            .filter(|w| !rules::is_grammar_word(w))
            .count();
        let fits = |e: &Exemplar| {
            let unsaid = e
                .words
                .iter()
                .filter(|w| {
                    let w = w.as_str();
                    !FUNCTION_WORDS.contains(&w)
                        && !sequence::is_clause_start(w)
                        && rules::is_grammar_word(w)
                        && !clause.words().any(|x| x == w)
                })
                .count();
            !(e.default_angle && ctx.ask_missing_angle)
                && assign(clause, &e.needs).is_some()
                && unaccounted.iter().all(|w| e.words.iter().any(|x| x == w))
                && unsaid <= unknown
        };
        let past_fitting: Vec<&Exemplar> = past.iter().filter(|e| fits(e)).collect();
        let bank_fitting: Vec<usize> = (0..bank.len()).filter(|&i| fits(&bank[i])).collect();
        if past_fitting.is_empty() && bank_fitting.is_empty() {
            return Ok(None);
        }
        let mut texts: Vec<&str> = vec![clause.text.as_str()];
        texts.extend(past_fitting.iter().map(|e| e.text.as_str()));
        let vectors = self.embed_cached(&texts)?;
        let query = &vectors[0];
        let mut best: Option<(f32, &Exemplar, bool)> = None;
        let candidates = past_fitting
            .iter()
            .zip(&vectors[1..])
            .map(|(e, v)| (*e, v, true))
            .chain(
                bank_fitting
                    .iter()
                    .map(|&i| (&bank[i], &bank_vectors[i], false)),
            );
        for (e, v, from_past) in candidates {
            let s = query.cosine(v).unwrap_or(0.0);
            if best.is_none_or(|(b, _, _)| s > b) {
                best = Some((s, e, from_past));
            }
        }
        let Some((similarity, e, from_past)) = best else {
            return Ok(None);
        };
        if similarity < self.config.min_similarity {
            return Ok(None);
        }
        let Some(slots) = assign(clause, &e.needs) else {
            return Ok(None);
        };
        // By analogy: some exemplar of the same skeleton is the clause but
        // for its verb (the nearest one may be another saying of it).
        let by_analogy = !from_past
            && bank_fitting
                .iter()
                .map(|&i| &bank[i])
                .any(|x| x.skeleton == e.skeleton && analogous(clause, x));
        Ok(e.fill(&slots).ok().map(|plan| Match {
            plan,
            similarity,
            from_past,
            by_analogy,
        }))
    }
}

/// Words that give a clause a frame of motion.
const MOTION_FRAME: &[&str] = &[
    "to",
    "towards",
    "toward",
    "into",
    "onto",
    "over",
    "down",
    "up",
    "back",
    "backward",
    "backwards",
    "forward",
    "forwards",
    "ahead",
    "around",
    "across",
    "along",
    "through",
    "off",
];

/// Whether `clause` is `exemplar` but for its first word, a word the
/// grammar does not know, and the rest frames a motion (a direction word,
/// a distance, an angle or a side) or names something besides a place or
/// object ("a pic"): "scoot over to the room" is "pop over to the room",
/// but "wipe the room" is not "enter the room".
fn analogous(clause: &Delexicalised, exemplar: &Exemplar) -> bool {
    let Some(slots::Piece::Word(verb)) = clause.pieces.first() else {
        return false;
    };
    let known = rules::is_grammar_word(verb);
    if known || !verb.chars().all(char::is_alphabetic) {
        return false;
    }
    let rest = |t: &str| t.split_once(' ').map(|(_, r)| r.to_string());
    let (Some(mine), Some(theirs)) = (rest(&clause.text), rest(&exemplar.text)) else {
        return false;
    };
    if mine != theirs
        || exemplar
            .words
            .first()
            .is_none_or(|w| !exemplar.text.starts_with(w.as_str()))
    {
        return false;
    }
    let framed = clause.slots.iter().any(|s| {
        matches!(
            s.kind,
            SlotKind::Distance | SlotKind::Angle | SlotKind::Side
        )
    });
    let words: Vec<&str> = clause.words().skip(1).collect();
    framed
        || words.iter().any(|w| MOTION_FRAME.contains(w))
        || words.iter().any(|w| !FUNCTION_WORDS.contains(w))
}

/// A fingerprint of the names past commands are read with.
fn names_fingerprint(ctx: &Context) -> u64 {
    let names = ctx
        .places
        .iter()
        .flat_map(|p| p.names().chain(p.room_type.as_deref()))
        .chain(ctx.objects.iter().map(String::as_str))
        .chain(ctx.aliases.iter().map(|a| a.phrase.as_str()));
    names.fold(0xcbf2_9ce4_8422_2325, |h, n| {
        n.bytes()
            .chain([0x1f])
            .fold(h, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
    })
}

/// Words that may be said or left out without changing the command.
const FUNCTION_WORDS: &[&str] = &[
    "the", "a", "an", "to", "of", "in", "on", "at", "into", "onto", "for", "from", "by", "with",
    "me", "you", "your", "yourself", "my", "i", "it", "its", "we", "us", "our", "this", "that",
    "please", "is", "are", "be", "can", "could", "would", "will", "should", "just", "so", "now",
    "and", "then", "also", "over", "there", "here", "some", "quickly", "okay", "ok", "robot",
];

/// Words that negate a command: the parser gives such a command no reading.
const NEGATIONS: &[&str] = &["not", "never", "no", "dont", "don't", "nothing", "without"];

/// A clause split before each verb that starts a new command (not one
/// right after another verb: "go take a picture" is one part).
fn run_on_parts(c: &Delexicalised) -> Vec<Delexicalised> {
    use slots::Piece;
    let verb = |p: &Piece| matches!(p, Piece::Word(w) if sequence::is_clause_start(w));
    let mut parts: Vec<Vec<Piece>> = vec![Vec::new()];
    for (i, p) in c.pieces.iter().enumerate() {
        let after_verb_or_to = i > 0
            && (verb(&c.pieces[i - 1]) || matches!(&c.pieces[i - 1], Piece::Word(w) if w == "to"));
        if i > 0 && verb(p) && !after_verb_or_to {
            parts.push(Vec::new());
        }
        if let Some(last) = parts.last_mut() {
            last.push(p.clone());
        }
    }
    parts.into_iter().map(Delexicalised::of).collect()
}

/// The clause's slots as the exemplar takes them, or `None` when they do
/// not fit: every slot must be used, and a bare number may stand for a
/// distance (metres) or an angle (degrees) the exemplar wants and the
/// clause does not give with a unit.
fn assign(clause: &Delexicalised, needs: &BTreeMap<SlotKind, usize>) -> Option<Vec<slots::Slot>> {
    let mut have: BTreeMap<SlotKind, usize> = BTreeMap::new();
    for s in &clause.slots {
        *have.entry(s.kind).or_insert(0) += 1;
    }
    let need = |k: SlotKind| needs.get(&k).copied().unwrap_or(0);
    let got = |k: SlotKind| have.get(&k).copied().unwrap_or(0);
    // Bare numbers fill what the typed ones leave of distances, then angles.
    let mut numbers = got(SlotKind::Number);
    let mut as_kind: Vec<SlotKind> = Vec::new();
    for k in [SlotKind::Distance, SlotKind::Angle] {
        if got(k) > need(k) {
            return None;
        }
        let gap = need(k) - got(k);
        if gap > 0 && need(SlotKind::Number) == 0 {
            // A fraction is no angle anyone says in degrees ("a quarter turn").
            let fraction = k == SlotKind::Angle
                && clause.slots.iter().any(|s| {
                    s.kind == SlotKind::Number
                        && matches!(s.value, slots::SlotValue::Number(v) if v.abs() < 1.0)
                });
            if numbers < gap || fraction {
                return None;
            }
            numbers -= gap;
            as_kind.extend(std::iter::repeat_n(k, gap));
        }
    }
    if numbers != need(SlotKind::Number) {
        return None;
    }
    for (k, n) in needs {
        if !matches!(k, SlotKind::Distance | SlotKind::Angle | SlotKind::Number) && got(*k) != *n {
            return None;
        }
    }
    if have
        .keys()
        .any(|k| !needs.contains_key(k) && *k != SlotKind::Number)
    {
        return None;
    }
    // Re-kind the bare numbers, in the order said.
    let mut rekind = as_kind.into_iter();
    let mut spare = need(SlotKind::Number);
    Some(
        clause
            .slots
            .iter()
            .map(|s| {
                let mut s = s.clone();
                if s.kind == SlotKind::Number {
                    if spare > 0 {
                        spare -= 1;
                    } else if let Some(k) = rekind.next() {
                        s.kind = k;
                    }
                }
                s
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests;

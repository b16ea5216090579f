//! The rule-based interpreter: a semantic parser for how people talk to a
//! robot, returning an n-best list of plans with probabilities.
//!
//! The pipeline: `lexer` (lower case, quotes, numbers in digits and words,
//! units, typo correction against the grammar's and the world's words;
//! after repairs and asides, `cleanup` reads politeness, the social frame,
//! hedges and tags away in named stages) →
//! utterance forms (`teach`: teaching and forgetting; `conditions`:
//! "if … otherwise …") → `sequence` (clauses joined by "then", "and",
//! "after that") → `clause` (aliases, repetition, speed words, questions,
//! skills) with `places` (world names, fuzzy matches, "here", "the start",
//! deictic words resolved from the dialogue). Every ambiguous piece yields
//! weighted alternatives (`alts`); a sequence's readings multiply. The
//! n-best list is the normalised result, and a member at temperature T
//! draws from softmax(ln p / T): ambiguity shows up as members disagreeing,
//! not as a keyword that forces a question.
//!
//! # What each stage reads
//!
//! `lexer.rs` (quotes, contractions, titles with a period, numbers in digits
//! and words — `digits.rs` reads decimal commas "1,5", thousands "1,500"
//! (whose decimal reading "1.5" is parsed beside it and asked about),
//! "1.500,5", lists "1,2 and 3", fractions "1/2", "1 1/2", "3/4 of a";
//! word fractions "one and a half", "three quarters";
//! scientific notation and powers exactly, a number that does
//! not parse or overflows becomes a word no rule reads, "one eighty",
//! thousand/million, minus — units, compound distances of one system
//! "two feet six inches", politeness and fillers, the social frame of a
//! request — a contentless opening clause up to a comma ("whenever you're
//! ready, …") and contentless words before the first action verb that speak
//! of "you" or "I" (or follow "could you …") and end where a request's verb
//! follows or at a colon ("my request is that you …", "it would be
//! wonderful if you could …", "I've got a small favour to ask: …", "be a
//! dear and …", "the plan is that you …"; "going to need you to" is no
//! going), tags after a comma ("…, okay?", "…, will you?"), hedges around an
//! amount that leave it as said (", say, two meters or so"); a frame never holds
//! a negation, a number, a direction, seeing, a definition or a condition
//! the robot can check — words a transcriber confuses put back (a number
//! word before a unit, "forward to meters", "won meter"; "turn write"),
//! ways of saying "go to" ("a quick trip to"),
//! "front" before an amount as forward, "no. 2" as "number 2", typo
//! correction against the grammar's own words — read from the string
//! literals of its code, not its comments, so no table is missed — and the
//! context's names — never into a word that withdraws or stops a command,
//! "sorry", "stop", "wait"; a place's name a transcriber split elsewhere put
//! back, "the robotic slab", "the elevate or"; "take a pitcher", "for word";
//! "two oh four" as 204; a number word split in two by its sound, "nine
//! tee" as ninety; `numbered.rs`: the number of a numbered name said in
//! pieces, "two fourteen", "two one six", "four bravo", "platform won",
//! put together where the world has that number) → `repair.rs` (self-repairs:
//! "turn left, no, right", a hesitation between commas "go to the gents,
//! er, the ladies", "turn left, wait, no, right"; the words after the marker
//! replace the part of the same kind; nothing after it makes a question;
//! what to do instead of a negation stays: "don't go to the kitchen, go to
//! the workshop", "go to the lab, not the kitchen"; a negation with nothing
//! instead stays and is asked about) → `asides.rs` (a sentence, the part
//! before ", so" / ", but", or a reason after "because" that asks nothing
//! and carries nothing to heed — no number, no name of the world or the
//! session, no negation, caution or condition — is dropped when another
//! part requests: "Good morning! Could you …", "… I left my phone there.",
//! "I know you're busy, but can you …"; asides alone are asked about) →
//! `teach.rs` (aliases, preferences, naming
//! "let's call X the Y", equations of a new name and a world place
//! "remember, my spot is the cloakroom", "X is what I call Y", "use the word
//! X for Y", a bare "is" between a noun phrase and a place said with its
//! article "the boss's office is the dean's office" — never of where to go,
//! "the next stop is …" —, openers "any time / next time / if I ever say"; a taught phrase
//! is kept as said — leading article dropped, typo corrections undone —
//! forgetting) / `conditions.rs` ("if … otherwise …"
//! over travel time, distance, what was seen) → `sequence.rs` (clauses) →
//! `clause.rs` (aliases, also after "do your …", "go on your …", repetition,
//! speed words, questions, skills; charging — "go and charge", "recharge
//! your battery" — goes to the world's places whose name or type says
//! charging, or to the start; a verb the grammar does not know followed by
//! "to &lt;place&gt;" or by a direction and a distance is read by that frame:
//! "journey to the lab", "nudge back 30 cm") with `places.rs` (world names
//! with fuzzy matching; a number or a number and a letter in a name is part
//! of it, "gallery two", "study four b", "gallery number 2"; the one place
//! a name says another way: its number alone "go to 206", a room word after
//! a name "the ladies' room", "the room of professor Kim", a room word after
//! words only one place's names hold "Kim's room"; a plural of a name, "the
//! computer labs"; "wait in X" goes there;
//! "here"; "home", "dock", "the start": the world's place of that name
//! first, the start pose otherwise; deictic words resolved from the
//! dialogue's referents into weighted alternatives) and `objects.rs`.
//! `coverage.rs` is the coverage accounting: every token is read by the
//! reading (a number it uses, a word of a place or object it names —
//! numbers in names included —, a verb or direction of one of its skills;
//! one action verb per step; a clause's first word before the frame of the
//! motion the reading makes) or
//! skippable (function words, fillers, politeness, the frame of a request);
//! never read away: a clause of time or of a condition the robot cannot
//! check ("when the coffee is ready", "once everyone has left"; not a
//! frame, "when you're ready", nor an order, "after that", nor a place,
//! "till the cloakroom"; a stop needs no end, "wait here until I come
//! back"; a deadline without a place, "before it closes", is kept by going
//! now), a word that picks one place the words do not
//! name ("the last gallery", "my office"); a run-on never splits at a
//! relation of places ("the office | across the hall"), "the room between
//! A and B" is asked about, and carrying things ("bring me a coffee",
//! "carry this box") is no trip;
//! a clause whose best reading leaves content words unread is tried as a
//! spoken run-on (the longest first part that reads completely, then the
//! rest, recursively: "drive ahead two meters take a picture"; clauses up to
//! 120 tokens, at most 400 clause readings per utterance), and words
//! still unread make the reading share its weight with a question naming
//! them; every candidate carries its unread words (`Candidate::unread`)
//! and its probability, which C_ling counts. Every ambiguous piece yields
//! weighted alternatives (`alts.rs`); a sequence's readings multiply (beam
//! 16). `n_best` returns plans with ln p; a member samples from
//! softmax(ln p / T) (the list is read once per utterance: `interpret_each`). An unreadable command is a clarification of intent; a
//! reading the plan's ranges refuse is a clarification that says why; an
//! unknown place stays `Unresolved`.

mod alts;
mod asides;
mod clause;
pub(crate) mod cleanup;
mod conditions;
mod coverage;
pub(crate) mod digits;
pub(crate) mod lexer;
mod motion;
mod numbered;
pub(crate) mod objects;
pub(crate) mod places;
mod questions;
mod repair;
pub(crate) mod sequence;
mod sounds;
pub mod stops;
pub(crate) mod teach;
mod words;

use crate::{Candidate, Context, Interpreter, Result, Sampling, Utterance};
use alts::Alts;
use lexer::{Lexicon, Tok};
use places::Referents;
use rand::{Rng, SeedableRng};
use sil_core::plan::{Plan, Setting, Slot, Speed, Step};

/// The parser's state for one utterance.
pub(crate) struct Parse<'a> {
    ctx: &'a Context,
    refs: Referents,
    /// Taught speed words (split into words) and their speeds.
    taught_speeds: Vec<(Vec<String>, Speed)>,
    /// Words typo correction changed, as (corrected, said) pairs.
    corrections: Vec<(String, String)>,
    /// Clause readings the run-on search may still try for this utterance
    /// (it stops there and keeps the doubtful reading: a bound on work,
    /// however long and unreadable the words).
    run_on_budget: usize,
}

/// Clause readings the run-on search may try for one utterance.
const RUN_ON_BUDGET: usize = 400;

/// The readings of a sequence of clauses.
pub(crate) fn sequence_alts(toks: &[Tok], p: &mut Parse<'_>) -> Alts {
    let mut out = Alts::default();
    for c in sequence::split(toks) {
        let (a, _) = read_clause(c, p);
        out = out.then(a);
    }
    out.normalized()
}

// The vocabulary, from `lexicon/interpreter.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/interpreter.rs"));

/// Longest clause (in tokens) searched for spoken run-ons.
const MAX_RUN_ON: usize = 120;

/// One clause's readings with coverage accounting (see [`coverage`]), and
/// the content words its best reading leaves unread. A clause whose reading
/// leaves words unread is tried as a spoken run-on: the longest first part
/// that reads completely, then the rest as further clauses ("drive ahead
/// two meters take a picture"). Words that still cannot be read make the
/// reading doubtful: it shares its weight with a question naming them. A
/// clause with no reading and no word that could change a plan adds no
/// step.
fn read_clause(c: &[Tok], p: &mut Parse<'_>) -> (Alts, Vec<String>) {
    let before = p.refs.clone();
    let whole = clause::clause(c, p);
    let best = whole.best().unwrap_or(&[]);
    let unreadable = best.is_empty() || is_unclear(best);
    let left = if unreadable {
        coverage::unread(c, &[], p.ctx)
    } else {
        coverage::unread(c, best, p.ctx)
    };
    // A clause none of whose words could change a plan ("thanks ever so
    // much", "my bad") asks for nothing: it adds no step (an utterance of
    // nothing else is asked about as a whole).
    let only_words = c.iter().all(|t| matches!(t, Tok::Word(_) | Tok::Punct(_)));
    if unreadable && left.is_empty() && only_words {
        return (Alts::one(Vec::new()), Vec::new());
    }
    if left.is_empty() || c.len() > MAX_RUN_ON {
        return (whole, Vec::new());
    }
    let after = p.refs.clone();
    for j in (1..c.len()).rev() {
        // Alternatives stay together ("the lab or the kitchen").
        // A first part ends in a content word ("go to the lab or the | kitchen"
        // is no run-on), and alternatives stay together.
        // "… until I | come back": a verb after its subject is no command.
        let dangling = c[j - 1].word().is_some_and(|w| {
            matches!(w, "or" | "and" | "i" | "we" | "he" | "she" | "they")
                || words::LEADERS.contains(&w)
                || RELATIONS.contains(&w)
        });
        // "the office | across the hall": a relation of a place, no clause.
        let relation = c[j].word().is_some_and(|w| RELATIONS.contains(&w));
        if !matches!(c[j], Tok::Word(_) | Tok::Num(_)) || c[j].is("or") || dangling || relation {
            continue;
        }
        if p.run_on_budget == 0 {
            break;
        }
        p.run_on_budget -= 1;
        p.refs = before.clone();
        let head = clause::clause(&c[..j], p);
        let head_best = head.best().unwrap_or(&[]);
        let complete = !head_best.is_empty()
            && !head_best.iter().any(|s| matches!(s, Step::Clarify { .. }))
            && coverage::unread(&c[..j], head_best, p.ctx).is_empty();
        if !complete {
            continue;
        }
        let (rest, rest_left) = read_clause(&c[j..], p);
        // A rest that reads as nothing is no clause: "go to seminar room |
        // a" drops the letter of a name the world does not have.
        if rest.best().is_none_or(|b| b.is_empty() || is_unclear(b)) && rest_left.is_empty() {
            continue;
        }
        if rest_left.len() < left.len() || (unreadable && rest_left.len() <= left.len()) {
            return (head.then(rest), rest_left);
        }
    }
    p.refs = after;
    if unreadable {
        return (whole, left);
    }
    let question = Alts::one(clause::clarify_words(Slot::Intent, &left));
    (whole.mix(question, 1.0), left)
}

/// Whether a reading is only a question about what to do.
fn is_unclear(steps: &[Step]) -> bool {
    steps.iter().all(|s| {
        matches!(
            s,
            Step::Clarify {
                slot: Slot::Intent,
                ..
            }
        )
    })
}

/// The readings of a whole utterance.
fn utterance(toks: &[Tok], p: &mut Parse<'_>) -> Alts {
    let toks = match repair::repair(toks) {
        repair::Repaired::Said(t) => t,
        // "go to the kitchen, no,": withdrawn, and nothing said instead.
        repair::Repaired::Open(head) => return Alts::one(clause::clarify(Slot::Intent, &head)),
    };
    let toks = repair::drop_negated_alternatives(&toks, &|t| places::names_a_place(t, p.ctx));
    let toks = asides::drop_asides(&toks, p.ctx);
    let toks = toks.as_slice();
    let mut t = toks.to_vec();
    cleanup::strip_politeness(&mut t);
    // What to forget is taken as said (the politeness pass drops a final "now").
    let mut said: Vec<Tok> = toks.to_vec();
    said.retain(|t| !t.word().is_some_and(|w| matches!(w, "please" | "kindly")));
    let said = words::trim_leading(
        &said,
        &["can", "could", "you", "would", "will", "just", "now"],
    );
    if let Some(a) = teach::forgetting(said) {
        return a;
    }
    if let Some(a) = teach::teaching(&t, p) {
        return a;
    }
    if let Some(a) = conditions::conditional(&t, p) {
        return a;
    }
    // A question with a preface ("if you were in X, which …", "based on
    // the offices you saw, what …") is one clause, asked first.
    // "from the foyer, which rooms can you see": a place, then the question.
    let from_place = t.first().is_some_and(|w| w.is("from"))
        && t.iter()
            .position(|x| matches!(x, Tok::Punct(',')))
            .and_then(|i| t.get(i + 1))
            .is_some_and(|w| w.word().is_some_and(questions::opens_question));
    if from_place
        || PREFACES
            .iter()
            .chain(questions::SUPPOSING)
            .any(|p| words::starts_with(&t, p))
    {
        if let Some(i) = t.iter().position(|x| matches!(x, Tok::Punct(','))) {
            let preface: Vec<Tok> = t.drain(..=i).take(i).collect();
            t.extend(preface);
        }
    }
    // The question mark the politeness pass dropped marks the last clause
    // a question ("can you see the lab from here?").
    if matches!(toks.last(), Some(Tok::Punct('?'))) && !matches!(t.last(), Some(Tok::Punct('?'))) {
        t.push(Tok::Punct('?'));
    }
    sequence_alts(&t, p)
}

/// The grammar's sources: its words are the quoted words of its tables,
/// in its modules and in the vocabulary `build.rs` compiles from their
/// `lexicon/` files.
const GRAMMAR_SOURCES: &[&str] = &[
    include_str!("cleanup.rs"),
    include_str!("clause.rs"),
    include_str!("conditions.rs"),
    include_str!("coverage.rs"),
    include_str!("lexer.rs"),
    include_str!("motion.rs"),
    include_str!("objects.rs"),
    include_str!("places.rs"),
    include_str!("questions.rs"),
    include_str!("repair.rs"),
    include_str!("sequence.rs"),
    include_str!("teach.rs"),
    include_str!("words.rs"),
    include_str!(concat!(env!("OUT_DIR"), "/cleanup.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/clause.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/conditions.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/coverage.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/lexer.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/motion.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/objects.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/places.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/questions.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/repair.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/sequence.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/teach.rs")),
    include_str!(concat!(env!("OUT_DIR"), "/words.rs")),
];

/// Every word the grammar matches (typo correction maps unknown words onto
/// these and onto the context's names, never onto anything else). Taken
/// from the grammar's own string literals so that no table can be missed.
pub(crate) fn grammar_words() -> &'static [String] {
    static WORDS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    WORDS.get_or_init(|| {
        let mut out = std::collections::BTreeSet::new();
        for src in GRAMMAR_SOURCES {
            // Literals of the code, not words quoted in its comments.
            let code: String = src
                .lines()
                .filter(|l| !l.trim_start().starts_with("//"))
                .collect::<Vec<_>>()
                .join("\n");
            for (i, piece) in code.split('"').enumerate() {
                let word = i % 2 == 1
                    && !piece.is_empty()
                    && piece.len() <= 20
                    && piece.chars().all(|c| c.is_ascii_lowercase() || c == '-');
                if word {
                    out.insert(piece.to_string());
                }
            }
        }
        out.into_iter().collect()
    })
}

/// Whether the grammar matches `word` (see [`grammar_words`]).
pub(crate) fn is_grammar_word(word: &str) -> bool {
    grammar_words()
        .binary_search_by(|g| g.as_str().cmp(word))
        .is_ok()
}

/// The rule-based interpreter (the embedded default; needs no model).
#[derive(Debug, Clone, Default)]
pub struct RulesInterpreter;

impl RulesInterpreter {
    /// A rules interpreter.
    pub fn new() -> Self {
        Self
    }

    /// Every reading of `x` with its probability, best first; scores are
    /// ln p (they sum to 1 in probability). Never empty: what cannot be read
    /// is a clarification of intent.
    pub fn n_best(&self, x: &Utterance, ctx: &Context) -> Result<Vec<Candidate>> {
        let lexicon = lexicon(ctx);
        let toks = lexer::tokenize(x.text(), &lexicon);
        let taught_speeds = ctx
            .preferences
            .iter()
            .filter_map(|p| match &p.setting {
                Setting::Speed { speed } => {
                    let words = lexer::tokenize(&p.key, &Lexicon::new([]))
                        .iter()
                        .filter_map(|t| t.word().map(str::to_string))
                        .collect::<Vec<_>>();
                    (!words.is_empty()).then_some((words, *speed))
                }
                _ => None,
            })
            .collect();
        let mut parse = Parse {
            ctx,
            refs: Referents::of(ctx),
            taught_speeds,
            corrections: lexer::corrections(x.text(), &lexicon),
            run_on_budget: RUN_ON_BUDGET,
        };
        // "1,500": thousands, or a decimal comma; both readings, equally
        // likely (a reading out of range is refused below, the other asked),
        // each covering the words as it read them.
        let decimal = digits::european_reading(x.text()).map(|t| lexer::tokenize(&t, &lexicon));
        let share = if decimal.is_some() { 0.5 } else { 1.0 };
        let readings: Vec<(&[Tok], f64)> = std::iter::once((toks.as_slice(), share))
            .chain(decimal.as_deref().map(|d| (d, share)))
            .collect();
        // Why a reading was refused ("an angle (°) must be a number in
        // [0, 3600], got 1000000000"): said back if no reading is left.
        let mut refused: Option<sil_core::plan::PlanError> = None;
        let mut out: Vec<Candidate> = Vec::new();
        for &(toks, share) in &readings {
            // Coverage is of the words as read.
            let read = as_read(toks, ctx);
            for a in utterance(toks, &mut parse).normalized().0 {
                if a.steps.is_empty() {
                    continue;
                }
                let plan = Plan::new(a.steps);
                let weight = a.weight * share;
                let plan = match plan.validate() {
                    Ok(()) => plan,
                    // With two readings, one out of range is a question
                    // beside the other, so that the two are asked about.
                    Err(sil_core::plan::PlanError::Invalid(why)) if readings.len() > 1 => {
                        Plan::new(vec![out_of_range(toks, &why)])
                    }
                    Err(e) => {
                        refused.get_or_insert(e);
                        continue;
                    }
                };
                if let Some(c) = out.iter_mut().find(|c| c.plan == plan) {
                    let p = c.probability.unwrap_or(0.0) + weight as f32;
                    (c.probability, c.score) = (Some(p), p.ln());
                    continue;
                }
                let mut c = Candidate::new(plan, weight.ln() as f32);
                c.unread = coverage::unread(&read, &c.plan.steps, ctx);
                c.unread.extend(coverage::unresolved(&c.plan.steps));
                c.probability = Some(weight as f32);
                out.push(c);
            }
        }
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        // A plan made only of questions about what to do is one question
        // about the whole utterance.
        for c in &mut out {
            let all_unclear = c.plan.steps.len() > 1
                && c.plan.steps.iter().all(|s| {
                    matches!(
                        s,
                        Step::Clarify {
                            slot: Slot::Intent,
                            ..
                        }
                    )
                });
            if all_unclear {
                *c = Candidate::new(Plan::new(clause::clarify(Slot::Intent, &toks)), c.score);
            }
        }
        if out.is_empty() {
            let plan = match refused {
                Some(sil_core::plan::PlanError::Invalid(why)) => {
                    Plan::new(vec![out_of_range(&toks, &why)])
                }
                _ => Plan::new(clause::clarify(Slot::Intent, &toks)),
            };
            out.push(Candidate::new(plan, 0.0));
        }
        Ok(out)
    }
}

/// A question about a number out of its range, with the words and why.
fn out_of_range(toks: &[Tok], why: &str) -> Step {
    Step::Clarify {
        slot: Slot::Parameters,
        about: sil_core::plan::clip_text(&format!("{}: {why}", lexer::words(toks))),
    }
}

/// The lexicon typo correction uses in `ctx`: the grammar's words, common
/// English and the world's and the session's names.
pub(crate) fn lexicon(ctx: &Context) -> Lexicon {
    Lexicon::new(
        grammar_words()
            .iter()
            .map(String::as_str)
            .chain(ENGLISH.iter().copied())
            .chain(ctx.places.iter().flat_map(|p| p.names()))
            .chain(ctx.places.iter().filter_map(|p| p.room_type.as_deref()))
            .chain(ctx.objects.iter().map(String::as_str))
            .chain(objects::COMMON_OBJECTS.iter().copied())
            .chain(ctx.aliases.iter().map(|a| a.phrase.as_str()))
            .chain(ctx.object_aliases.iter().map(|a| a.phrase.as_str()))
            .chain(ctx.preferences.iter().map(|p| p.key.as_str())),
    )
    .with_names(ctx.places.iter().flat_map(|p| p.names()))
}

/// The words as the parser hears them: typos corrected against the
/// grammar's and the context's words, words a transcriber confuses put
/// back ("turn write", "forward to meters"), contractions expanded, numbers
/// in digits; punctuation kept. C_ling reads these, so that a typo or a
/// homophone of a known name counts as the name.
pub(crate) fn heard(text: &str, ctx: &Context) -> String {
    asides::drop_asides(&lexer::tokenize(text, &lexicon(ctx)), ctx)
        .iter()
        .map(Tok::text)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The words as read: self-repairs applied ("turn left, no, right"),
/// fillers, politeness and the frame of the request ("if you wouldn't
/// mind, …") dropped. A repair left open keeps the words before it.
pub(crate) fn as_read(toks: &[Tok], ctx: &Context) -> Vec<Tok> {
    let read = match repair::repair(toks) {
        repair::Repaired::Said(t) | repair::Repaired::Open(t) => t,
    };
    let read = repair::drop_negated_alternatives(&read, &|t| places::names_a_place(t, ctx));
    let mut read = asides::drop_asides(&read, ctx);
    cleanup::strip_politeness(&mut read);
    read
}

/// Whether a self-repair is left open ("go to the kitchen, no,"): what
/// was said is withdrawn and nothing replaces it.
pub(crate) fn repair_left_open(toks: &[Tok]) -> bool {
    matches!(repair::repair(toks), repair::Repaired::Open(_))
}

/// The numbers said in `text` (digits or words: "three point five" → 3.5),
/// which the local model's constrained decoder may write.
#[cfg(feature = "local-llm")]
pub(crate) fn numbers_in(text: &str) -> Vec<f64> {
    lexer::tokenize(text, &Lexicon::new([]))
        .iter()
        .filter_map(Tok::num)
        .collect()
}

/// Draws one candidate from softmax(score / T); T ≤ 0.01 takes the best.
pub fn sample(candidates: &[Candidate], sampling: Sampling) -> Option<&Candidate> {
    let t = sampling.temperature;
    if candidates.len() <= 1 || !t.is_finite() || t <= 0.01 {
        return candidates
            .iter()
            .reduce(|best, c| if c.score > best.score { c } else { best });
    }
    let max = candidates
        .iter()
        .map(|c| c.score)
        .fold(f32::NEG_INFINITY, f32::max);
    let weights: Vec<f64> = candidates
        .iter()
        .map(|c| (((c.score - max) / t) as f64).exp())
        .collect();
    let total: f64 = weights.iter().sum();
    let mut rng = rand::rngs::StdRng::seed_from_u64(sampling.seed);
    let mut r = rng.random::<f64>() * total;
    for (c, w) in candidates.iter().zip(&weights) {
        if r < *w {
            return Some(c);
        }
        r -= w;
    }
    candidates.last()
}

/// One member's draw from the n-best list (never empty; a stop otherwise).
fn draw(best: &[Candidate], sampling: Sampling) -> Candidate {
    sample(best, sampling)
        .cloned()
        .unwrap_or_else(|| Candidate::new(Plan::new(vec![Step::Stop]), 0.0))
}

impl Interpreter for RulesInterpreter {
    fn name(&self) -> String {
        "rules".into()
    }

    fn interpret(&self, x: &Utterance, ctx: &Context, sampling: Sampling) -> Result<Candidate> {
        Ok(draw(&self.n_best(x, ctx)?, sampling))
    }

    /// The n-best list is read once; each member draws from it.
    fn interpret_each(
        &self,
        x: &Utterance,
        ctx: &Context,
        samplings: &[Sampling],
    ) -> Result<Vec<Candidate>> {
        let best = self.n_best(x, ctx)?;
        Ok(samplings.iter().map(|s| draw(&best, *s)).collect())
    }
}

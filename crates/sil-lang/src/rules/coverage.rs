//! Coverage accounting: which words of a clause a reading explains.
//!
//! Every token of an utterance is either read by the plan — a number the
//! plan uses, a word of a place or object it names, a verb or direction of
//! one of its skills — or skippable: function words, fillers, politeness and
//! the social frame around a request ("I was wondering if you could …").
//! What is left are *unread* words, kept only if they could change the
//! plan ([`plan_weight`]): a number, a word of the world's names, a verb of
//! a skill or of an action, a side or a way, or a word English uses as a
//! noun and rarely enough to name something ("centrifuge"); a very common
//! word or one that is no noun ("first", "ya", "forth", "let me know")
//! cannot, and is read as part of how people talk. Unread words are first
//! tried as further clauses of a spoken run-on ("drive ahead two meters
//! take a picture"); what still cannot be read makes the interpreter doubt
//! its reading and names the part it could not read, so that a plan never
//! silently covers only part of what was said.

use super::lexer::{angle_unit, distance_unit, time_unit, Tok};
use super::words::ACTION_VERBS;
use crate::Context;
use sil_core::plan::{walk, Nested, PlaceRef, Slot, Speed, Step};

// The vocabulary, from `lexicon/coverage.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/coverage.rs"));

/// Steps that each read one action verb.
fn action_slots(steps: &[Step]) -> usize {
    walk(steps, Nested::REPEATS)
        .steps()
        .filter(|s| !matches!(s, Step::Repeat { .. } | Step::SetSpeed { .. }))
        .count()
}

/// The unread content words of `toks` under the reading `steps`, in order.
pub(crate) fn unread(toks: &[Tok], steps: &[Step], ctx: &Context) -> Vec<String> {
    let mut known = Known::default();
    for s in walk(steps, Nested::REPEATS).steps() {
        known.add(s, ctx);
    }
    if known.everything {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut slots = action_slots(steps);
    let mut explained_number = false;
    // "wait here until I come back": a stop needs no end, the clause only
    // says how long.
    let stops_only = !steps.is_empty() && steps.iter().all(|s| matches!(s, Step::Stop));
    let unchecked = unchecked_conditions(toks, ctx);
    let vocabulary = std::cell::OnceCell::new();
    let kept_by_going_now = deadlines(toks, ctx);
    for (i, t) in toks.iter().enumerate() {
        if kept_by_going_now.contains(&i) {
            continue;
        }
        if unchecked.contains(&i) {
            if let Some(w) = t
                .word()
                .filter(|w| !stops_only && !matches!(*w, "the" | "a" | "an"))
            {
                out.push(w.to_string());
            }
            continue;
        }
        let next = toks.get(i + 1).and_then(Tok::word);
        match t {
            Tok::Punct(_) | Tok::Quoted(_) => {}
            Tok::Num(v) => {
                let unit = next.and_then(|w| distance_unit(w).or_else(|| time_unit(w)));
                let turn = next.is_some_and(|w| TURN_NOUNS.contains(&w));
                let factors = [1.0, unit.unwrap_or(1.0), if turn { 360.0 } else { 1.0 }];
                // "one" is also a determiner ("make one photo").
                let determiner =
                    *v == 1.0 && next.is_none_or(|w| !super::lexer::is_unit_word(w) && !turn);
                explained_number = determiner
                    || known.numbers.iter().any(|n| {
                        factors
                            .iter()
                            .any(|f| (n.abs() - (v * f).abs()).abs() <= 1e-6 * n.abs().max(1.0))
                    });
                if !explained_number {
                    out.push(t.text());
                }
                continue;
            }
            Tok::Word(w) => {
                let after_number = matches!(toks.get(i.wrapping_sub(1)), Some(Tok::Num(_)));
                let unit = distance_unit(w).is_some() || angle_unit(w) || time_unit(w).is_some();
                // One step reads one action verb: a second "go" in a one-step
                // reading is a clause the reading dropped.
                let verb = ACTION_VERBS.contains(&w.as_str());
                // A clause's first word before "to <place>" is its verb of
                // going, whatever it is ("journey to the lab").
                let going = !verb
                    && (i == 0 || matches!(toks[i - 1], Tok::Punct(_)))
                    && frames_motion(&toks[i + 1..], &known);
                // A word split in two ("work shop" for "workshop").
                let split = |a: &str, b: &str| {
                    known
                        .words
                        .iter()
                        .any(|k| k.len() == a.len() + b.len() && k.starts_with(a) && k.ends_with(b))
                };
                let halves = next.is_some_and(|n| split(w, n))
                    || toks
                        .get(i.wrapping_sub(1))
                        .and_then(Tok::word)
                        .is_some_and(|p| split(p, w));
                // "…, second the workshop": the ordinal opens a clause.
                let ordinal = super::sequence::ORDINALS.contains(&w.as_str())
                    && matches!(toks.get(i.wrapping_sub(1)), Some(Tok::Punct(',')));
                // "the last gallery", "my office": which one of the
                // world's places is not said (a name's own word is read).
                let picks_one = PLACE_PICKERS.contains(&w.as_str())
                    && !known.words.iter().any(|k| k == w)
                    && next.is_some_and(|n| {
                        known.place_words.iter().any(|k| k == n) && !GENERIC_HEADS.contains(&n)
                    });
                let read = if picks_one {
                    false
                } else if going || halves || ordinal {
                    true
                } else if unit && after_number {
                    explained_number
                } else if after_number && TURN_NOUNS.contains(&w.as_str()) {
                    // "a quarter turn": the turn is the number's unit.
                    explained_number
                } else if verb && known.words.iter().any(|k| k == w) {
                    // Each step reads one action verb.
                    let free = slots > 0;
                    slots = slots.saturating_sub(1);
                    free
                } else {
                    // "the printing rooms": a plural of a word it read.
                    let singular = w.strip_suffix('s').filter(|s| s.len() > 2);
                    SKIPPABLE.contains(&w.as_str())
                        || known
                            .words
                            .iter()
                            .any(|k| k == w || Some(k.as_str()) == singular)
                        || (unit && !known.numbers.is_empty())
                };
                if !read {
                    let vocab = vocabulary.get_or_init(|| ctx.vocabulary());
                    // A word that picks one place, or that goes on a name
                    // the reading read ("the parking lot" read as "the
                    // packing area"), changes which place is meant.
                    let continues_name = i > 0
                        && toks[i - 1]
                            .word()
                            .is_some_and(|p| known.place_words.iter().any(|k| k == p));
                    if picks_one
                        || continues_name
                        || plan_weight(toks, i, vocab) >= CHANGES_THE_PLAN
                    {
                        out.push(w.clone());
                    }
                }
            }
        }
        explained_number = false;
    }
    out
}

/// Whether `w` opens a clause of time or condition ("once", "when", "if").
pub(crate) fn is_subordinator(w: &str) -> bool {
    SUBORDINATORS.contains(&w)
}

/// The least [`plan_weight`] of a word that could change the plan.
const CHANGES_THE_PLAN: f32 = 0.3;

/// How much the unread word `toks[i]` could change the plan, in [0, 1],
/// given the world's and session's `vocabulary` (sorted,
/// [`Context::vocabulary`]). 1 for a word of the world's names, a verb of
/// one of the robot's skills said as a command (not after a subject), a
/// word of motion, side, way, speed or unit, a negation, another verb said
/// as a command (an action the robot may not be able to do: "open the
/// door", "and wash the dishes"), or a word that is not among the
/// commonest English words (a name, or a misheard one). Otherwise how
/// informative the word is (see [`crate::english`]), if English uses it as
/// a noun at least half as often as otherwise: "printout" 1, "wave" 0.55,
/// "chance" 0.3, "first", "forth", "ya" 0.
pub(crate) fn plan_weight(toks: &[Tok], i: usize, vocabulary: &[String]) -> f32 {
    let Some(w) = toks[i].word() else {
        return 1.0;
    };
    let prev = toks.get(i.wrapping_sub(1)).and_then(Tok::word);
    let after = |list: &[&str]| prev.is_some_and(|p| list.contains(&p));
    let (subject, not_commanding) = (after(VERB_SUBJECTS), after(NOT_COMMANDING));
    let names_world = vocabulary.binary_search_by(|v| v.as_str().cmp(w)).is_ok();
    if names_world
        || (!subject && ACTION_VERBS.contains(&w))
        || crate::grounding::names_motion(w)
        || super::lexer::is_unit_word(w)
        || super::asides::NEGATIONS.contains(&w)
        || super::asides::CAUTIONS.contains(&w)
        || WH_WORDS.contains(&w)
    {
        return 1.0;
    }
    // An adjective before a word qualifies it ("the other way"); a word
    // that can be one, after a form of "be", says what state something is
    // in ("if it is open").
    let qualifies = matches!(toks.get(i + 1), Some(Tok::Word(_)));
    let state = after(BE_FORMS);
    match crate::english::lookup(w) {
        None => 1.0,
        Some(e) if e.verb_share() >= 0.5 && !subject && !not_commanding => 1.0,
        // "the other way", "halfway to the kitchen", "if it's open".
        Some(e) if qualifies && e.adjective_share() >= 0.5 => 1.0,
        Some(e) if state && e.adjective_share() > 0.0 => 1.0,
        Some(e) => (2.0 * e.noun_share()).min(1.0) * e.informativeness(),
    }
}

/// The positions of the words of clauses of time or condition the robot
/// cannot check — a [`SUBORDINATORS`] word and what follows it up to a
/// comma — unless the clause is the frame of a request ("when you're
/// ready", "whenever you get a chance", "when possible", "after that").
/// No reading explains them: the robot asks.
fn unchecked_conditions(toks: &[Tok], ctx: &Context) -> Vec<usize> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let as_soon_as = super::words::starts_with(&toks[i..], &["as", "soon", "as"]);
        let opens = toks[i].word().is_some_and(|w| SUBORDINATORS.contains(&w)) || as_soon_as;
        if !opens {
            i += 1;
            continue;
        }
        let start = if as_soon_as { i + 3 } else { i + 1 };
        let end = clause_end(toks, start);
        let clause = &toks[start..end];
        // "after come back here", "after that the lab": an order, no
        // condition; "till the cloakroom": a destination.
        let order = clause.first().and_then(Tok::word).is_some_and(|w| {
            ACTION_VERBS.contains(&w) || matches!(w, "that" | "this" | "then" | "which")
        });
        let place = super::places::is_exact_place(&super::places::said(clause), ctx);
        if order || place {
            i = start;
            continue;
        }
        let frame = super::cleanup::contentless(clause)
            && (super::cleanup::personal(clause)
                || clause
                    .iter()
                    .all(|t| t.word().is_some_and(|w| FRAME_CLAUSE_WORDS.contains(&w))));
        if !frame && !clause.is_empty() {
            out.extend(i..end);
        }
        i = end.max(i + 1);
    }
    out
}

/// Where the clause that begins at `start` ends: at the next punctuation
/// mark, or with the words.
fn clause_end(toks: &[Tok], start: usize) -> usize {
    toks[start..]
        .iter()
        .position(|t| matches!(t, Tok::Punct(_)))
        .map_or(toks.len(), |k| start + k)
}

/// The positions of the words of a deadline — "before" and what follows
/// it up to a comma, no place ("before the lab" is an order the reading
/// must read), no verb of a skill and no negation in it: "before it
/// closes", "before lunch is over". Going now keeps it.
fn deadlines(toks: &[Tok], ctx: &Context) -> Vec<usize> {
    let mut out = Vec::new();
    for (i, t) in toks.iter().enumerate() {
        if !t.is("before") {
            continue;
        }
        let end = clause_end(toks, i + 1);
        let clause = &toks[i + 1..end];
        let words: Vec<&str> = clause.iter().filter_map(Tok::word).collect();
        let place = super::places::mentions_place(&words, ctx);
        let acts = words
            .iter()
            .any(|w| ACTION_VERBS.contains(w) || matches!(*w, "not" | "never" | "no"));
        if !clause.is_empty() && !place && !acts && clause.iter().all(|t| t.num().is_none()) {
            out.extend(i..end);
        }
    }
    out
}

/// The words a reading could not resolve: the phrase of every unresolved
/// place and the words of every question back (at least one word each), so
/// that C_ling counts them as unread.
pub(crate) fn unresolved(steps: &[Step]) -> Vec<String> {
    let mut out = Vec::new();
    let mut add = |text: &str| {
        let words: Vec<String> = text
            .split_whitespace()
            .filter(|w| !SKIPPABLE.contains(w) && !MOTION.contains(w))
            .map(str::to_string)
            .collect();
        if words.is_empty() {
            out.push(text.to_string());
        } else {
            out.extend(words);
        }
    };
    for p in sil_core::plan::places(steps) {
        if let PlaceRef::Unresolved { phrase } = p {
            add(&phrase);
        }
    }
    for s in steps {
        if let Step::Clarify { about, .. } = s {
            add(about);
        }
    }
    out
}

/// The numbers with a decimal point written in `text` ("Lab 2.16": 2.16).
fn decimals_in(text: &str) -> Vec<f64> {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter(|w| w.contains('.'))
        .filter_map(|w| w.trim_matches('.').parse::<f64>().ok())
        .collect()
}

/// What a reading explains.
#[derive(Default)]
struct Known {
    words: Vec<String>,
    /// The words of the names of the places it goes to.
    place_words: Vec<String>,
    numbers: Vec<f64>,
    /// A reading that consumed the whole clause (teaching, a specific question back).
    everything: bool,
    /// Whether the reading goes to a named place.
    going: bool,
    /// Whether the reading drives straight.
    straight: bool,
}

/// Whether the words after a clause's first word frame the motion the
/// reading makes: a verb of going to a place, or of driving straight,
/// read as such whatever the verb is.
fn frames_motion(after: &[Tok], known: &Known) -> bool {
    let particles = after
        .iter()
        .take_while(|t| t.word().is_some_and(|w| FRAME_PARTICLES.contains(&w)))
        .count();
    (0..=particles.min(3)).any(|j| {
        after.get(j).and_then(Tok::word).is_some_and(|w| {
            (known.going && GOING_FRAME.contains(&w))
                // A direction after a verb of driving straight ("nudge back 30 cm").
                || (known.straight && super::repair::DIRECTIONS.contains(&w))
        })
    })
}

impl Known {
    fn list(&mut self, ws: &[&str]) {
        self.words.extend(ws.iter().map(|w| (*w).to_string()));
    }

    /// The words of a name (and the words of one meaning in building
    /// names: "bathroom" for "restroom"), the name said as one word
    /// ("mailroom" for "Mail Room"), and the numbers in it ("Gallery 2",
    /// "Room 101").
    fn phrase(&mut self, text: &str) {
        let lower = text.to_lowercase();
        let parts: Vec<&str> = lower
            .split(|c: char| !c.is_alphanumeric() && c != '-')
            .filter(|w| !w.is_empty())
            .collect();
        if parts.len() > 1 {
            self.words.push(parts.concat());
        }
        // "Lab 2.16": said "2.16", or put together from pieces, "216".
        for n in super::numbered::numbers_in(&lower) {
            let digits: String = n.chars().filter(char::is_ascii_digit).collect();
            self.numbers.extend(digits.parse::<f64>());
            self.words.push(n);
        }
        self.numbers.extend(decimals_in(&lower));
        for w in parts {
            self.list(sil_core::names::word_synonyms(w));
            // "3a" is said "three a" as well: its number and its letter.
            let digits: String = w.chars().take_while(char::is_ascii_digit).collect();
            if let Ok(n) = digits.parse::<f64>() {
                self.numbers.push(n);
                if digits.len() < w.len() {
                    self.words.push(w[digits.len()..].to_string());
                }
                // A number in a name may be said "number two", "no. 2".
                self.list(NUMBERED);
            }
            self.words.push(w.to_string());
        }
    }

    fn place(&mut self, p: &PlaceRef, ctx: &Context) {
        match p {
            PlaceRef::Named { name } => {
                if ctx
                    .places
                    .iter()
                    .any(|i| i.key == *name && super::clause::is_charging_place(i))
                {
                    self.list(super::clause::CHARGE_WORDS);
                }
                let before = self.words.len();
                self.phrase(name);
                self.phrase(&name.replace('_', " "));
                if let Some(info) = ctx.places.iter().find(|i| i.key == *name) {
                    for n in info.names() {
                        self.phrase(n);
                    }
                    if let Some(t) = &info.room_type {
                        self.phrase(t);
                    }
                }
                self.place_words
                    .extend(self.words[before..].iter().cloned());
                // Titles of display names ("Prof.", "Ms.") and room words.
                self.list(sil_core::names::TITLES);
                self.list(&["room", "area", "place", "office", "s"]);
            }
            PlaceRef::TurnStart => self.list(HERE_WORDS),
            PlaceRef::SessionStart => {
                self.list(START_WORDS);
                self.list(super::clause::CHARGE_WORDS);
            }
            PlaceRef::Unresolved { phrase } => self.phrase(phrase),
        }
    }

    fn speed(&mut self, s: &Speed, ctx: &Context) {
        self.list(SPEEDS);
        // Taught speed words ("rush" means the fastest speed).
        for p in &ctx.preferences {
            if matches!(p.setting, sil_core::plan::Setting::Speed { .. }) {
                self.phrase(&p.key);
            }
        }
        if let Speed::Value { m_s } = s {
            self.numbers.push(*m_s);
        }
    }

    fn add(&mut self, s: &Step, ctx: &Context) {
        match s {
            Step::Forward { distance_m } | Step::Backward { distance_m } => {
                self.straight = true;
                self.list(MOTION);
                self.list(STRAIGHT);
                self.numbers.push(*distance_m);
            }
            Step::Turn { angle_deg, .. } | Step::Rotate { angle_deg } => {
                self.list(MOTION);
                self.list(TURNING);
                self.numbers.push(*angle_deg);
            }
            Step::Arc {
                radius_m,
                angle_deg,
                ..
            } => {
                self.list(MOTION);
                self.list(ARC);
                self.list(TURNING);
                self.numbers.extend([*radius_m, *angle_deg]);
            }
            Step::Navigate { to } => {
                self.going |= matches!(to, PlaceRef::Named { .. });
                self.list(MOTION);
                self.list(&["back", "again"]);
                self.place(to, ctx);
            }
            Step::GoTo { x, y, z } => {
                self.list(MOTION);
                self.list(COORDINATES);
                self.numbers.extend([*x, *y, *z]);
            }
            Step::MoveToObject { object } => {
                self.list(MOTION);
                self.list(&["approach", "find", "nearest", "closest"]);
                self.list(super::objects::ADJECTIVES);
                self.phrase(object);
                self.phrase(&object.replace('_', " "));
                for a in ctx.object_aliases.iter().filter(|a| a.class == *object) {
                    self.phrase(&a.phrase);
                }
            }
            Step::SendImage => self.list(IMAGE),
            Step::DescribeSurroundings => self.list(DESCRIBE),
            Step::ReportCoordinates => self.list(COORDINATES),
            Step::ReportOrientation => self.list(HEADING),
            Step::Stop => self.list(STOPPING),
            Step::SetSpeed { speed } => self.speed(speed, ctx),
            Step::Repeat { times, .. } => {
                self.list(REPEATING);
                self.numbers.push(f64::from(*times));
            }
            Step::RunAlias { phrase } => {
                self.list(super::clause::ALIAS_LEADS);
                self.list(&["routine"]);
                self.phrase(phrase);
            }
            Step::Clarify {
                slot: Slot::Intent,
                about,
            } => self.phrase(about),
            Step::Clarify { .. }
            | Step::TeachAlias { .. }
            | Step::TeachPreference { .. }
            | Step::Forget { .. } => self.everything = true,
            // Questions and conditions are read by their own modules, words
            // and all.
            Step::Answer { .. } | Step::If { .. } => self.everything = true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::lexer::{tokenize, Lexicon};
    use super::*;
    use crate::PlaceInfo;

    fn ctx() -> Context {
        Context::with_places(vec![PlaceInfo {
            key: "loading_bay".into(),
            display_name: "Loading Bay".into(),
            aliases: vec!["dock".into()],
            room_type: None,
        }])
    }

    fn left(text: &str, steps: &[Step]) -> Vec<String> {
        unread(&tokenize(text, &Lexicon::new([])), steps, &ctx())
    }

    #[test]
    fn a_reading_explains_its_own_words_only() {
        let fwd = [Step::Forward { distance_m: 2.0 }];
        assert!(left("uh could you drive ahead two meters please", &fwd).is_empty());
        assert_eq!(
            left("drive ahead two meters take a picture", &[Step::SendImage]),
            ["drive", "ahead", "2", "meters"]
        );
        assert_eq!(
            left("drive forward two meters open the door", &fwd),
            ["open", "door"]
        );
        let bay = [Step::Navigate {
            to: PlaceRef::Named {
                name: "loading_bay".into(),
            },
        }];
        assert!(left("head over to the dock", &bay).is_empty());
        assert_eq!(
            left("go to the loading bay wave at the driver", &bay),
            ["wave", "driver"]
        );
        // A number the plan does not use is unread.
        assert_eq!(
            left(
                "go forward two or three meters",
                &[Step::Forward { distance_m: 3.0 }]
            ),
            ["2"]
        );
        // Feet are metres to the plan.
        assert!(left("back three feet", &[Step::Backward { distance_m: 0.9144 }]).is_empty());
        // Negation is never skipped.
        assert_eq!(left("do not go to the dock", &bay), ["not"]);
    }
}

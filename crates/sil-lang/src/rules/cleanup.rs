//! The request read out of its social wrapping: the clean-up stages the
//! parser runs on a clause's tokens after lexing and before reading its
//! actions ([`strip_politeness`]), in this order:
//!
//! 1. **Fillers** — words that carry no meaning for a robot ("please",
//!    "um") are dropped anywhere.
//! 2. **Amount hedges** — "say" between commas before an amount and "or
//!    so" after its unit leave the amount as said.
//! 3. **Vocatives** — a word that addresses the robot is dropped at either
//!    end or beside a comma, never inside a name ("the robot arm").
//! 4. **Hedging "like" and repeats** — "like three meters", "the the".
//! 5. **Openers** — polite openers ("could you"), hesitations before a
//!    comma ("wait, …") and discourse comments ("honestly, …") at the
//!    start, until none is left; "would you mind moving" becomes "move".
//! 6. **Navigation phrases** — multi-word ways of saying "go to" become it.
//! 7. **Stay and camera phrases** — phrases of staying put become "stay";
//!    a camera's preamble is dropped.
//! 8. **Keep doing** — "keep going forward", "continue driving": the verb
//!    itself.
//! 9. **Around phrases** — phrases of turning around become "around".
//! 10. **The front** — "front" before an amount is forward ("go front two
//!     meter"; "in front of the desk" is a place and stays).
//! 11. **The request frame** — a contentless opening clause up to a comma
//!     ("whenever you're ready, …") and contentless words before the first
//!     action verb that speak of the request ("I need you to …").
//! 12. **Closing words** — "for me", "thank you", "now" and punctuation at
//!     the end.
//! 13. **Tags** — "…, okay?", "…, will you?".
//!
//! The words of every stage are data: `lexicon/cleanup.yaml`.

use super::lexer::{is_unit_word, Tok};

// The clean-up vocabulary, from `lexicon/cleanup.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/cleanup.rs"));

/// Reads the request out of its social wrapping, stage by stage (the
/// module doc says what each does).
pub(crate) fn strip_politeness(toks: &mut Vec<Tok>) {
    drop_fillers(toks);
    strip_amount_hedges(toks);
    drop_vocatives(toks);
    drop_hedge_like_and_repeats(toks);
    let addressed = drop_openers(toks);
    normalize_nav_phrases(toks);
    reduce_stay_and_camera_phrases(toks);
    keep_doing(toks);
    reduce_around_phrases(toks);
    normalize_front(toks);
    strip_request_frame(toks, addressed);
    drop_closing_words(toks);
    drop_tag(toks);
}

/// Drops the words that carry no meaning for a robot anywhere.
fn drop_fillers(toks: &mut Vec<Tok>) {
    toks.retain(|t| !t.word().is_some_and(|w| FILLERS.contains(&w)));
}

/// Drops a word that addresses the robot at either end of the request or
/// beside a comma (not inside a name: "the robot arm").
fn drop_vocatives(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i < toks.len() {
        let addressed = toks[i].word().is_some_and(|w| VOCATIVES.contains(&w))
            && (i == 0
                || i + 1 == toks.len()
                || matches!(toks[i - 1], Tok::Punct(_))
                || matches!(toks[i + 1], Tok::Punct(_)));
        if addressed {
            toks.remove(i);
        } else {
            i += 1;
        }
    }
}

/// Drops "like" before an amount ("like three meters") and a word said
/// twice in a row ("the the").
fn drop_hedge_like_and_repeats(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i < toks.len() {
        let like_amount = toks[i].is("like") && toks.get(i + 1).is_some_and(|t| t.num().is_some());
        let repeated = i > 0 && toks[i].word().is_some() && toks[i] == toks[i - 1];
        if like_amount || repeated {
            toks.remove(i);
        } else {
            i += 1;
        }
    }
}

/// Drops polite openers, hesitations and discourse comments at the start,
/// again until none is left; returns whether an opener addressed "you".
fn drop_openers(toks: &mut Vec<Tok>) -> bool {
    let mut addressed = false;
    loop {
        let before = toks.len();
        while matches!(toks.first(), Some(Tok::Punct(_))) {
            toks.remove(0);
        }
        // "wait, go to the kitchen", "let me think, go to ward b": a
        // hesitation before a comma (not "wait, then …").
        // "honestly, …", "one last thing, …": a comment on what follows
        // before the comma (not a manner: "gently, go …" may be a taught
        // speed).
        let adverb = toks
            .first()
            .and_then(Tok::word)
            .is_some_and(|w| DISCOURSE_ADVERBS.contains(&w));
        let one_thing = toks.first().and_then(Tok::num) == Some(1.0)
            && toks.get(1).is_some_and(|t| t.is("more") || t.is("last"))
            && toks.get(2).is_some_and(|t| t.is("thing"));
        let said: Option<usize> = if adverb {
            Some(1)
        } else if one_thing {
            Some(3)
        } else {
            PAUSES
                .iter()
                .filter(|pause| crate::rules::words::starts_with(toks, pause))
                .map(|pause| pause.len())
                .max()
        };
        if let Some(n) = said {
            let then = toks.get(n + 1).is_some_and(|t| t.is("then") || t.is("and"));
            if toks.len() > n + 1 && matches!(toks[n], Tok::Punct(',' | ':')) && !then {
                toks.drain(..=n);
            }
        }
        for opener in OPENERS {
            let n = opener.len();
            // "next time I say …" is no "next, …".
            let next_time = *opener == ["next"] && toks.get(1).is_some_and(|t| t.is("time"));
            if !next_time
                && toks.len() > n
                && toks[..n].iter().zip(opener.iter()).all(|(t, w)| t.is(w))
            {
                toks.drain(..n);
                addressed |= opener.contains(&"you");
                // "would you mind moving …", "how about going …": the
                // verb's base form, past adverbs ("would you mind terribly
                // heading …").
                if matches!(opener.last(), Some(&"mind") | Some(&"about")) {
                    while toks.len() > 1
                        && toks[0]
                            .word()
                            .is_some_and(|w| w.len() > 4 && w.ends_with("ly"))
                        && toks[1].word().and_then(base_of_gerund).is_some()
                    {
                        toks.remove(0);
                    }
                    if let Some(Tok::Word(w)) = toks.first_mut() {
                        if let Some(base) = base_of_gerund(w) {
                            *w = base.to_string();
                        }
                    }
                }
                break;
            }
        }
        if toks.len() == before {
            break;
        }
    }
    addressed
}

/// "stay" for the phrases that mean staying put; a camera's preamble
/// dropped.
fn reduce_stay_and_camera_phrases(toks: &mut Vec<Tok>) {
    for (phrases, with) in [(STAY_PHRASES, Some("stay")), (CAMERA_PREAMBLES, None)] {
        for phrase in phrases {
            if let Some(i) = crate::rules::words::find(toks, phrase) {
                toks.splice(i..i + phrase.len(), with.map(|w| Tok::Word(w.into())));
            }
        }
    }
}

/// "around" for the phrases that mean turning around.
fn reduce_around_phrases(toks: &mut Vec<Tok>) {
    for phrase in AROUND_PHRASES {
        if let Some(i) = crate::rules::words::find(toks, phrase) {
            toks.splice(i..i + phrase.len(), [Tok::Word("around".into())]);
        }
    }
}

/// Drops closing punctuation and "for me", "thank you", "now" at the end.
fn drop_closing_words(toks: &mut Vec<Tok>) {
    // "… for me", "… thank you" at the end.
    while toks.last().is_some_and(|t| matches!(t, Tok::Punct(_))) && toks.len() > 1 {
        toks.pop();
    }
    for tail in [&["for", "me"][..], &["thank", "you"][..], &["now"][..]] {
        let n = tail.len();
        if toks.len() > n + 1
            && toks[toks.len() - n..]
                .iter()
                .zip(tail)
                .all(|(t, w)| t.is(w))
        {
            toks.truncate(toks.len() - n);
        }
    }
}

/// Drops the tags after a comma at the end ("…, okay?", "…, will you?",
/// "…, how copy, over").
fn drop_tag(toks: &mut Vec<Tok>) {
    // A tag after a comma asks nothing; the tags are dropped from the end
    // while one is there.
    while let Some(at) = TAGS.iter().find_map(|tag| {
        let n = tag.len();
        let at = toks.len().saturating_sub(n + 1);
        let tagged = toks.len() > n + 2
            && matches!(toks[at], Tok::Punct(','))
            && toks[at + 1..].iter().zip(*tag).all(|(t, w)| t.is(w));
        tagged.then_some(at)
    }) {
        toks.truncate(at);
        while toks.last().is_some_and(|t| matches!(t, Tok::Punct(_))) && toks.len() > 1 {
            toks.pop();
        }
    }
}

/// Drops the hedges around an amount that leave it as said: "say" between
/// commas before it ("go forward, say, two meters") and "or so" after its
/// unit ("two meters or so").
fn strip_amount_hedges(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i < toks.len() {
        let say = toks[i].is("say")
            && i > 0
            && matches!(toks[i - 1], Tok::Punct(','))
            && matches!(toks.get(i + 1), Some(Tok::Punct(',')))
            && toks.get(i + 2).is_some_and(|t| t.num().is_some());
        if say {
            toks.drain(i - 1..i + 2);
            continue;
        }
        let or_so = toks[i].is("or")
            && toks
                .get(i + 1)
                .is_some_and(|t| t.is("so") || t.is("thereabouts"))
            && i >= 2
            && toks[i - 2].num().is_some()
            && toks[i - 1].word().is_some_and(is_unit_word);
        if or_so {
            toks.drain(i..i + 2);
            continue;
        }
        i += 1;
    }
}

/// Whether `frame` has no content: no number, no word of [`NOT_FRAME`]
/// (a "not" only in "not too much", "not mind", "not a problem"; "right"
/// only in "right now", "right away") and no action verb.
pub(crate) fn contentless(frame: &[Tok]) -> bool {
    frame.iter().enumerate().all(|(j, t)| match t {
        Tok::Punct(',' | ':' | ';') => true,
        // "one more thing:", "one last thing": a determiner, no amount.
        Tok::Num(v) => {
            *v == 1.0
                && frame
                    .get(j + 1)
                    .and_then(Tok::word)
                    .is_some_and(|n| matches!(n, "more" | "last" | "quick" | "small" | "thing"))
        }
        Tok::Word(w) => {
            let next = frame.get(j + 1);
            let next_word = next.and_then(Tok::word);
            let polite_not =
                w == "not" && next_word.is_some_and(|n| matches!(n, "too" | "mind" | "a" | "that"));
            // "right now", "right away"; "right," opening a frame ("right,
            // listen, …").
            let right_now = w == "right"
                && (next_word.is_some_and(|n| matches!(n, "now" | "away"))
                    || (j == 0 && matches!(next, Some(Tok::Punct(',')))));
            // "the plan is that you …", "the thing is, …": the noun of a frame.
            let frame_noun = w == "the" && next_word.is_some_and(|n| FRAME_NOUNS.contains(&n));
            polite_not
                || right_now
                || frame_noun
                || (!NOT_FRAME.contains(&w.as_str())
                    && w != "right"
                    && !crate::rules::words::ACTION_VERBS.contains(&w.as_str()))
        }
        _ => false,
    })
}

/// Whether `frame` speaks of the speaker or the robot ("I", "you", "me",
/// "your") — a frame is social.
pub(crate) fn personal(frame: &[Tok]) -> bool {
    frame.iter().any(|t| {
        t.word()
            .is_some_and(|w| matches!(w, "you" | "your" | "i" | "me" | "my" | "we" | "us"))
    }) || crate::rules::words::has(frame, &["too", "much", "trouble"])
}

/// Drops the social frame of a request: an opening clause up to a comma
/// with no content ("whenever you're ready, …"), and the words before the
/// first action verb when they have no content, speak of "you" or "I" and
/// end where a request's verb follows ("I wonder whether you could …",
/// "my request is that you …", "it would be wonderful if you could …").
fn strip_request_frame(toks: &mut Vec<Tok>, addressed: bool) {
    loop {
        let before = toks.len();
        strip_intro(toks);
        strip_frame_before_verb(toks, addressed);
        if toks.len() == before {
            break;
        }
    }
}

fn strip_intro(toks: &mut Vec<Tok>) {
    let Some(c) = toks.iter().position(|t| matches!(t, Tok::Punct(','))) else {
        return;
    };
    let intro = &toks[..c];
    let opens = intro
        .first()
        .and_then(Tok::word)
        .is_some_and(|w| INTRO_STARTS.contains(&w));
    // "if it isn't too much of a hassle,", "if that's alright,": of the request.
    // "if possible,", "when possible,": too short to hold a condition.
    let of_request = personal(intro)
        || intro.len() <= 2
        || crate::rules::words::starts_with(intro, &["if", "it"])
        || crate::rules::words::starts_with(intro, &["if", "that"]);
    if opens && c <= 10 && c + 1 < toks.len() && of_request && contentless(intro) {
        toks.drain(..=c);
    }
}

fn strip_frame_before_verb(toks: &mut Vec<Tok>, addressed: bool) {
    let Some(k) = toks.iter().enumerate().position(|(j, t)| {
        // "I'm going to need you to …": the future, no going.
        let future = t.is("going")
            && toks.get(j + 1).is_some_and(|n| n.is("to"))
            && toks
                .get(j + 2)
                .and_then(Tok::word)
                .is_some_and(|n| FUTURE_OF_A_FRAME.contains(&n));
        !future
            && t.word().is_some_and(|w| {
                crate::rules::words::ACTION_VERBS.contains(&w)
                    || base_of_gerund(w).or_else(|| base_of_past(w)).is_some()
            })
    }) else {
        return;
    };
    let frame = &toks[..k];
    // "not" belongs to a frame only as "not too much trouble" or "not mind".
    let only_frame_words = frame.iter().enumerate().all(|(j, t)| {
        let polite_not = t.is("not")
            && frame
                .get(j + 1)
                .is_some_and(|n| n.is("too") || n.is("mind"));
        polite_not
            || matches!(t, Tok::Punct(','))
            || t.word().is_some_and(|w| FRAME_WORDS.contains(&w))
    });
    // The frame's last word, past adverbs ("would you mind terribly …").
    let end = frame
        .iter()
        .rev()
        .filter_map(Tok::word)
        .find(|w| !(w.len() > 4 && w.ends_with("ly")));
    // "I've got a small favour to ask: go …": a colon ends what it announces.
    let ends_as_frame = end.is_some_and(|w| FRAME_ENDS.contains(&w))
        || matches!(frame.last(), Some(Tok::Punct(':')));
    let framed = only_frame_words || (contentless(frame) && ends_as_frame);
    // A request already addressed to the robot ("could you be a dear and
    // …") needs no "you" in a frame that ends as one ("could you please
    // quick, go …" keeps its taught speed word).
    if k == 0 || !framed || !(personal(frame) || (addressed && ends_as_frame)) {
        return;
    }
    toks.drain(..k);
    if let Some(Tok::Word(w)) = toks.first_mut() {
        if let Some(base) = base_of_gerund(w).or_else(|| base_of_past(w)) {
            *w = base.to_string();
        }
    }
}

/// "keep going forward", "continue driving": the verb itself.
fn keep_doing(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i + 1 < toks.len() {
        let keep = toks[i].is("keep") || toks[i].is("continue");
        if let (true, Some(base)) = (keep, toks[i + 1].word().and_then(base_of_gerund)) {
            toks.splice(i..i + 2, [Tok::Word(base.into())]);
        }
        i += 1;
    }
}

/// "go in front three meter", "go front two meter": "front" before an
/// amount is forward ("in front of the desk" is a place, and stays).
fn normalize_front(toks: &mut Vec<Tok>) {
    let mut i = 0;
    while i < toks.len() {
        if toks[i].is("front") && toks.get(i + 1).is_some_and(|t| t.num().is_some()) {
            toks[i] = Tok::Word("forward".into());
            while i > 0
                && toks[i - 1]
                    .word()
                    .is_some_and(|w| matches!(w, "in" | "to" | "the"))
            {
                toks.remove(i - 1);
                i -= 1;
            }
        }
        i += 1;
    }
}

/// Rewrites the ways of saying "go to" into "go to".
fn normalize_nav_phrases(toks: &mut Vec<Tok>) {
    for phrase in NAV_PHRASES {
        if let Some(i) = crate::rules::words::find(toks, phrase) {
            toks.splice(
                i..i + phrase.len(),
                [Tok::Word("go".into()), Tok::Word("to".into())],
            );
        }
    }
}

/// The base form of a motion verb's past form.
fn base_of_past(w: &str) -> Option<&'static str> {
    Some(match w {
        "went" | "gone" => "go",
        "moved" => "move",
        "drove" => "drive",
        "headed" => "head",
        "turned" => "turn",
        "came" => "come",
        "took" => "take",
        _ => return None,
    })
}

/// The base form of a motion verb's -ing form.
fn base_of_gerund(w: &str) -> Option<&'static str> {
    Some(match w {
        "moving" => "move",
        "driving" => "drive",
        "going" => "go",
        "turning" => "turn",
        "rotating" => "rotate",
        "navigating" => "navigate",
        "heading" => "head",
        "coming" => "come",
        "returning" => "return",
        "taking" => "take",
        "stopping" => "stop",
        "sending" => "send",
        "describing" => "describe",
        "backing" => "back",
        "spinning" => "spin",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::lexer::tests::toks;
    use crate::rules::lexer::words;

    #[test]
    fn politeness_is_dropped() {
        let mut t = toks("could you please move forward for me");
        strip_politeness(&mut t);
        assert_eq!(words(&t), "move forward");
        // The robot addressed, not the robot arm.
        for (said, read) in [
            ("robot, go to the kitchen", "go to the kitchen"),
            ("hey robot go to the kitchen", "go to the kitchen"),
            ("go to the kitchen, robot", "go to the kitchen"),
            ("go to the robot arm", "go to the robot arm"),
        ] {
            let mut t = toks(said);
            strip_politeness(&mut t);
            let w: Vec<String> = t
                .iter()
                .filter_map(|t| t.word().map(str::to_string))
                .collect();
            assert_eq!(w.join(" "), read, "{said}");
        }
    }
}

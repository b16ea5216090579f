//! A stop said as a clause of its own wins over every other word of the
//! utterance ("whoa whoa stop stop", "STOP, Mrs Hughes is right in front
//! of you!", "stop please, the floor is wet", "Robot stop! Stop!"): the
//! robot stops at once, before anything is interpreted.
//!
//! A stop clause is a stop word (the agent's, configurable) that stands
//! alone: at the start of the utterance or of a sentence, after a comma,
//! after another stop word, or after words that only lead in (fillers,
//! vocatives, the `lead_ins` of `lexicon/stops.yaml`: "whoa", "no no");
//! and followed by the end, a punctuation mark, another stop word, or
//! words that only close it (fillers, vocatives, its `tails`). Stop words
//! inside a command are left to the parser: "go forward three meters then
//! stop", "go to the bus stop", "stop by the kitchen", "don't stop". So is
//! a stop clause that a further command follows ("cancel that, go to the
//! lab"; "stop, then turn left"): a self-repair or a sequence, read as
//! such.

use super::cleanup::{FILLERS, VOCATIVES};
use super::lexer::{tokenize, Lexicon, Tok};
use super::words::ACTION_VERBS;

// The vocabulary, from `lexicon/stops.yaml` (see `build.rs`).
include!(concat!(env!("OUT_DIR"), "/stops.rs"));

/// Whether `text` says stop (see the module doc); `stop_words` are the
/// agent's words of stopping ("stop", "halt", …). A text of at most three
/// words that begins with one ("cancel that", "halt!") is always a stop.
pub fn says_stop<S: AsRef<str>>(text: &str, stop_words: &[S]) -> bool {
    let is_stop = |w: &str| stop_words.iter().any(|s| s.as_ref() == w);
    let toks = tokenize(text, &Lexicon::new([]));
    let words: Vec<&str> = toks.iter().filter_map(Tok::word).collect();
    if words.len() <= 3 && words.first().is_some_and(|w| is_stop(w)) {
        return true;
    }
    let idle = |w: &str| FILLERS.contains(&w) || VOCATIVES.contains(&w);
    let leads_in = |t: &Tok| match t {
        Tok::Punct(_) => true,
        Tok::Word(w) => is_stop(w) || idle(w) || LEAD_INS.contains(&w.as_str()),
        _ => false,
    };
    let closes = |t: &Tok| match t {
        Tok::Punct(_) => true,
        Tok::Word(w) => is_stop(w) || idle(w) || TAILS.contains(&w.as_str()),
        _ => false,
    };
    let clause_at = |i: usize| {
        toks[i].word().is_some_and(is_stop)
            && toks[..i]
                .iter()
                .rev()
                .take_while(|t| !matches!(t, Tok::Punct(_)))
                .all(leads_in)
            && toks.get(i + 1).is_none_or(closes)
    };
    let Some(at) = (0..toks.len()).find(|&i| clause_at(i)) else {
        return false;
    };
    // What follows is a reason or a plea, not a further command.
    !toks[at + 1..]
        .iter()
        .filter_map(Tok::word)
        .any(|w| ACTION_VERBS.contains(&w) && !is_stop(w))
}

#[cfg(test)]
mod tests {
    use super::*;

    const WORDS: [&str; 5] = ["stop", "halt", "cancel", "abort", "freeze"];

    #[test]
    fn a_stop_clause_wins_over_what_is_said_around_it() {
        for stop in [
            "Stop!",
            "halt",
            "cancel that",
            "whoa whoa stop stop",
            "STOP, Mrs Hughes is right in front of you!",
            "stop please, floor is wet, I clean",
            "Robot stop! Stop! Grandma's walking there!",
            "stop stop its going to hit the door",
            "no no no stop, you'll knock the vase over",
            "hey robot, halt right now, there's a child behind you",
            "I said stop!",
            "freeze. there's a dog",
            "All units, all stop, all stop, over.",
        ] {
            assert!(says_stop(stop, &WORDS), "{stop}");
        }
    }

    #[test]
    fn a_stop_word_inside_a_command_is_left_to_the_parser() {
        for not in [
            "go to the bus stop",
            "stop by the kitchen and then go to the lab",
            "go forward three meters then stop",
            "drive to the lab and stop there",
            "don't stop until you reach the lab",
            "cancel that, go to the lab instead",
            "stop, then turn left",
            "stop the music in the lounge",
        ] {
            assert!(!says_stop(not, &WORDS), "{not}");
        }
    }
}

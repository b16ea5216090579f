//! The parser's mechanics with a hash embedder (equal texts embed equal;
//! nothing semantic): slots filled from the words, abstention, the user's
//! own commands as exemplars. What MiniLM makes of paraphrases is tested
//! in `tests/retrieval.rs`.
#![allow(clippy::unwrap_used)]

use super::*;
use crate::{PastCommand, PlaceInfo};
use sil_core::plan::{PlaceRef, Side, Step};
use sil_core::HashEmbedder;

fn parser() -> RetrievalParser {
    RetrievalParser::new(Arc::new(HashEmbedder::new(256)), RetrievalConfig::default()).unwrap()
}

fn ctx() -> Context {
    Context::with_places(vec![PlaceInfo {
        key: "loading_bay".into(),
        display_name: "Loading Bay".into(),
        aliases: vec!["the dock".into()],
        room_type: None,
    }])
}

fn read(p: &RetrievalParser, ctx: &Context, s: &str) -> Option<Vec<Step>> {
    p.read(&Utterance::new(s).unwrap(), ctx)
        .unwrap()
        .map(|r| r.candidate.plan.steps)
}

#[test]
fn values_come_from_the_words_not_the_exemplar() {
    let p = parser();
    let c = ctx();
    assert_eq!(
        read(&p, &c, "make your way over to the loading bay"),
        Some(vec![Step::Navigate {
            to: PlaceRef::Named {
                name: "loading_bay".into()
            }
        }])
    );
    assert_eq!(
        read(
            &p,
            &c,
            "reverse 3 feet, then pivot 45 degrees to your right"
        ),
        Some(vec![
            Step::Backward {
                distance_m: 3.0 * 0.3048
            },
            Step::Turn {
                side: Side::Right,
                angle_deg: 45.0
            }
        ])
    );
}

#[test]
fn it_abstains_rather_than_read_part_of_a_command() {
    let p = parser();
    let c = ctx();
    // A slot no skeleton takes, a clause nothing is near, a name alone.
    assert_eq!(read(&p, &c, "wait 10 seconds"), None);
    assert_eq!(
        read(&p, &c, "go to the loading bay then juggle the oranges"),
        None
    );
    assert_eq!(read(&p, &c, "the loading bay"), None);
    // Two places where the skeleton takes one.
    assert_eq!(read(&p, &c, "go to the loading bay the dock"), None);
}

#[test]
fn the_default_angle_is_left_out_when_the_agent_asks_for_it() {
    let p = parser();
    let mut c = ctx();
    assert!(read(&p, &c, "hang a left").is_some());
    c.ask_missing_angle = true;
    assert_eq!(read(&p, &c, "hang a left"), None);
}

#[test]
fn a_command_that_worked_becomes_an_exemplar() {
    let p = parser();
    let mut c = ctx();
    assert_eq!(read(&p, &c, "go to my hideout"), None);
    // "my hideout" was resolved (through a question) to the loading bay.
    let plan = Plan::new(vec![Step::Navigate {
        to: PlaceRef::Named {
            name: "loading_bay".into(),
        },
    }]);
    c.past_commands.push(PastCommand {
        said: "go to my hideout".into(),
        plan: plan.clone(),
    });
    assert_eq!(read(&p, &c, "go to my hideout"), Some(plan.steps));
    // Its values, where the words gave them, are slots.
    c.past_commands.push(PastCommand {
        said: "zip forward 2 meters".into(),
        plan: Plan::new(vec![Step::Forward { distance_m: 2.0 }]),
    });
    assert_eq!(
        read(&p, &c, "zip forward 5 meters"),
        Some(vec![Step::Forward { distance_m: 5.0 }])
    );
}

#[test]
fn the_bank_means_what_the_grammar_means_where_the_grammar_is_sure() {
    // Every shipped saying, with its sample values, that the rules
    // interpreter reads completely and with certainty must read as the
    // exemplar's skeleton: the two interpreters agree where both know.
    let bank = Exemplar::shipped().unwrap();
    let ctx = bank::sample_context();
    let mut read = 0;
    let mut differ = Vec::new();
    for e in &bank {
        let x = Utterance::new(e.said.as_str()).unwrap();
        let best = crate::RulesInterpreter::new().n_best(&x, &ctx).unwrap();
        let b = &best[0];
        if b.probability.unwrap_or(0.0) < 0.9 || !b.unread.is_empty() {
            continue;
        }
        if b.plan
            .steps
            .iter()
            .any(|s| matches!(s, Step::Clarify { .. }))
        {
            continue;
        }
        read += 1;
        let d = slots::delexicalise(
            &rules::as_read(&lexer::tokenize(&e.said, &rules::lexicon(&ctx)), &ctx),
            &Names::of(&ctx),
        );
        let mine = e.fill(&assign(&d, &e.needs).unwrap()).unwrap();
        if mine.paraphrase() != b.plan.paraphrase() {
            differ.push(format!(
                "{:?}: bank {} / rules {}",
                e.said,
                mine.paraphrase(),
                b.paraphrase
            ));
        }
    }
    assert!(read >= 100, "only {read} sayings read by the grammar");
    assert!(
        differ.is_empty(),
        "{} differ:\n{}",
        differ.len(),
        differ.join("\n")
    );
}

#[test]
fn an_unknown_verb_is_trusted_only_in_a_frame_of_motion() {
    let p = parser();
    let c = ctx();
    let reading = |s: &str| p.read(&Utterance::new(s).unwrap(), &c).unwrap();
    let r = reading("skedaddle over to the loading bay").unwrap();
    assert!(r.trusted && !r.from_past, "{r:?}");
    let r = reading("zoop forward 2 meters").unwrap();
    assert!(r.trusted, "{r:?}");
    // "wipe the loading bay" is read like "enter the loading bay", but
    // nothing in its words says the robot should move.
    if let Some(r) = reading("wipe the loading bay") {
        assert!(!r.trusted, "{r:?}");
    }
    // A verb the grammar knows is no analogy.
    if let Some(r) = reading("drop over to the loading bay") {
        assert!(!r.trusted, "{r:?}");
    }
}

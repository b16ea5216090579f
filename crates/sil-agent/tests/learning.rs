//! Learning from interaction: a nickname resolved through a question is the
//! person's from then on (acted on without asking, in other wordings, after
//! a restart and 200 episodes of someone else), a correction unlearns it,
//! and one person's nickname is never used for another; the feedback
//! checkboxes move how readily one person is asked.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{open_in as open, said, say};
use sil_agent::Rating;
use sil_agent::{Agent, TurnReport, READINESS_LIMIT};
use sil_core::plan::named_places;
use sil_memory::{LearnedName, Target};

/// The places the turn's reading goes to.
fn goes(r: &TurnReport) -> Vec<String> {
    r.reading
        .as_ref()
        .map(|p| named_places(&p.steps))
        .unwrap_or_default()
}

/// Resolves `nickname` as `place` through the robot's question.
fn resolve(a: &mut Agent, nickname: &str, place: &str) {
    let (r, _) = say(a, &format!("go to the {nickname}"));
    assert!(r.asked, "an unknown name is asked about: {:?}", r.said);
    let (r, _) = say(a, &format!("the {place}"));
    assert!(!r.asked && r.success(), "{:?}", r.said);
}

fn learned(a: &Agent, phrase: &str) -> Option<LearnedName> {
    let t = a.memory().learned().get(phrase)?;
    Some(LearnedName::from_value(&t.value).unwrap())
}

#[test]
fn a_resolved_nickname_is_used_without_asking_and_kept_per_person() {
    let dir = tempfile::tempdir().unwrap();
    let mut ana = open(dir.path(), "ana");
    resolve(&mut ana, "brew room", "kitchen");
    let l = learned(&ana, "brew room").expect("learned");
    assert_eq!(
        (l.target.key(), l.confirmed, l.contradicted),
        ("kitchen", 1, 0)
    );
    let t = ana.memory().learned().get("brew room").unwrap();
    assert_eq!(t.origin.as_ref().unwrap().by, "clarification");
    // Elsewhere first, then the nickname in other words.
    say(&mut ana, "go to the corridor");
    for words in ["take me to the brew room please", "brew room"] {
        let (r, _) = say(&mut ana, words);
        assert!(!r.asked, "{words}: {:?}", r.said);
        assert_eq!(goes(&r), ["kitchen"], "{words}");
        say(&mut ana, "go to the corridor");
    }
    // Taught aliases are a table of their own.
    assert!(ana.memory().procedures().current.is_empty());

    // Ben, on the same robot's memory, has not said it: he is asked.
    let mut ben = open(dir.path(), "ben");
    let (r, _) = say(&mut ben, "go to the brew room");
    assert!(r.asked, "{:?}", r.said);
    let (r, _) = say(&mut ben, "the workshop");
    assert_eq!(goes(&r), ["workshop"]);
    say(&mut ben, "go to the corridor");
    let (r, _) = say(&mut ben, "take me to the brew room");
    assert_eq!(goes(&r), ["workshop"], "Ben's own nickname");
    let (r, _) = say(&mut ana, "take me to the brew room");
    assert_eq!(goes(&r), ["kitchen"], "Ana's own nickname");
}

#[test]
fn a_correction_unlearns_and_relearns() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = open(dir.path(), "cleo");
    resolve(&mut a, "brew room", "kitchen");
    say(&mut a, "go to the corridor");
    let (r, _) = say(&mut a, "go to the brew room");
    assert_eq!(goes(&r), ["kitchen"]);
    let (r, _) = say(&mut a, "no, I meant the printing room");
    assert_eq!(goes(&r), ["printing_room"], "{:?}", r.said);
    let l = learned(&a, "brew room").expect("relearned");
    assert_eq!((l.target.key(), l.confirmed), ("printing_room", 1));
    let t = a.memory().learned().get("brew room").unwrap();
    assert_eq!(t.origin.as_ref().unwrap().by, "correction");
    say(&mut a, "go to the corridor");
    let (r, _) = say(&mut a, "head to the brew room");
    assert!(!r.asked);
    assert_eq!(goes(&r), ["printing_room"]);
    // A bare "no" takes the nickname away.
    let (r, _) = say(&mut a, "no");
    assert!(!r.asked);
    assert!(learned(&a, "brew room").is_none(), "unlearned");
    assert!(
        !a.memory().learned().history.is_empty(),
        "its history is kept"
    );
    let (r, _) = say(&mut a, "go to the brew room");
    assert!(r.asked, "asked again once unlearned: {:?}", r.said);
}

#[test]
fn no_first_and_a_nickname_that_is_a_map_name() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = open(dir.path(), "dev");
    let (r, _) = say(&mut a, "no");
    assert!(
        said(&r).contains("nothing of mine to correct"),
        "{:?}",
        r.said
    );
    assert!(r.path.len() <= 1 && r.reading.is_none());
    // "The lab" is the map's Robotics Lab; Dev meant the workshop.
    let (r, _) = say(&mut a, "go to the lab");
    assert_eq!(goes(&r), ["robotics_lab"]);
    let (mut r, _) = say(&mut a, "no, I meant the workshop");
    if r.asked {
        // The correction may cost the agent the confidence to act unasked.
        r = say(&mut a, "yes").0;
    }
    assert_eq!(goes(&r), ["workshop"]);
    assert_eq!(learned(&a, "lab").unwrap().target.key(), "workshop");
    say(&mut a, "go to the corridor");
    // Never silently over the map's name: asked, with both places offered.
    let (r, events) = say(&mut a, "go to the lab");
    assert!(r.asked, "{:?}", r.said);
    assert!(said(&r).contains("last time"), "{:?}", r.said);
    let options = events.iter().find_map(|e| match e {
        sil_agent::Event::Clarification { options, .. } => Some(options.clone()),
        _ => None,
    });
    assert_eq!(
        options.unwrap(),
        ["go to the workshop", "go to the robotics lab"]
    );
    let (r, _) = say(&mut a, "1");
    assert_eq!(goes(&r), ["workshop"]);
    assert_eq!(learned(&a, "lab").unwrap().confirmed, 2);
}

#[test]
fn what_one_person_learned_survives_another_persons_200_episodes_and_a_restart() {
    let dir = tempfile::tempdir().unwrap();
    {
        let mut ana = open(dir.path(), "ana");
        resolve(&mut ana, "brew room", "kitchen");
        ana.save().unwrap();
    }
    {
        let mut ben = open(dir.path(), "ben");
        let errands = [
            "go to the corridor",
            "go to the toilet",
            "turn left",
            "go to the workshop",
        ];
        for i in 0..200 {
            let (r, _) = say(&mut ben, errands[i % errands.len()]);
            if r.asked {
                let (r, _) = say(&mut ben, "yes");
                assert!(!r.asked, "{:?}", r.said);
            }
        }
        assert_eq!(ben.memory().len(), 200);
        ben.save().unwrap();
    }
    let mut ana = open(dir.path(), "ana");
    assert_eq!(learned(&ana, "brew room").unwrap().target.key(), "kitchen");
    let (r, _) = say(&mut ana, "could you go to the brew room");
    assert!(!r.asked, "{:?}", r.said);
    assert_eq!(goes(&r), ["kitchen"]);
}

#[test]
fn a_correction_to_an_unknown_place_asks_and_learns_from_the_answer() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = open(dir.path(), "eve");
    say(&mut a, "go to the kitchen");
    let start = a.robot().pose();
    let (r, _) = say(&mut a, "no, I meant the brew room");
    assert!(r.asked, "an unknown place is asked about: {:?}", r.said);
    assert!(
        a.robot().pose().point().distance(start.point()) < 0.05,
        "no motion"
    );
    let (r, _) = say(&mut a, "the workshop");
    assert_eq!(goes(&r), ["workshop"]);
    assert_eq!(learned(&a, "brew room").unwrap().target.key(), "workshop");
    // "Kitchen" is the map's name: the correction teaches no nickname for it.
    assert!(learned(&a, "kitchen").is_none());
}

#[test]
fn a_new_name_like_a_learned_one_is_learned_whole() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = open(dir.path(), "fay");
    resolve(&mut a, "brew room", "kitchen");
    say(&mut a, "go to the corridor");
    // "Brew corner" shares a word with "brew room": asked about, and learned
    // as the whole name.
    let (r, _) = say(&mut a, "go to the brew corner");
    assert!(r.asked, "{:?}", r.said);
    assert!(said(&r).contains("\"brew corner\""), "{:?}", r.said);
    let (r, _) = say(&mut a, "the workshop");
    assert_eq!(goes(&r), ["workshop"], "{:?}", r.said);
    assert_eq!(learned(&a, "brew corner").unwrap().target.key(), "workshop");
    assert!(learned(&a, "brew").is_none(), "not a part of the name");
    assert_eq!(learned(&a, "brew room").unwrap().target.key(), "kitchen");
}

#[test]
fn a_person_who_moves_on_from_just_to_be_sure_is_not_asked_every_turn() {
    // A long, repetitive session in which the person never answers a
    // question but gives the next command: the alignment drifts below τ_mis
    // (after about 115 turns on the project's VM), and a confirmation asked
    // only for that must not be asked again of the next command — before,
    // every later command was asked back and nothing ran again.
    let mut a = common::agent_with(
        sil_agent::Variant::Full,
        Box::new(sil_memory::InMemoryStore::new()),
        None,
        "gil",
    );
    let errands = [
        "go to the corridor",
        "go to the toilet",
        "turn left",
        "go to the workshop",
    ];
    let mut asked_before = false;
    for i in 0..140 {
        let mut events = Vec::new();
        let r = a.turn(errands[i % errands.len()], &mut |e| events.push(e));
        assert!(
            !(r.asked && asked_before),
            "turn {i}: asked twice in a row: {:?}",
            r.said
        );
        asked_before = r.asked;
    }
}

/// How far the robot is from (x, y), metres.
fn distance_to_point(a: &Agent, x: f64, y: f64) -> f64 {
    let p = a.robot().pose();
    ((p.x - x).powi(2) + (p.y - y).powi(2)).sqrt()
}

#[test]
fn an_object_nickname_is_learned_from_the_answer_and_used_without_asking() {
    let dir = tempfile::tempdir().unwrap();
    let mut ana = open(dir.path(), "ana");
    // The robot sees the coffee machine on its way to the kitchen.
    let (r, _) = say(&mut ana, "go to the kitchen");
    assert!(r.success(), "{:?}", r.said);
    let (r, _) = say(&mut ana, "go to the bean machine");
    assert!(r.asked, "an unknown name is asked about: {:?}", r.said);
    let (r, _) = say(&mut ana, "the coffee machine");
    assert!(r.success() && !r.asked, "{:?}", r.said);
    assert!(distance_to_point(&ana, 2.5, -8.9) < 1.5, "{:?}", r.said);
    let l = learned(&ana, "bean machine").expect("learned");
    assert_eq!(l.target, Target::Object("coffee_machine".into()));
    // Later, from elsewhere and in other words: no question.
    let (r, _) = say(&mut ana, "go to the meeting room");
    assert!(r.success(), "{:?}", r.said);
    for text in [
        "take me to the bean machine please",
        "the bean machine, please",
    ] {
        let (r, _) = say(&mut ana, text);
        assert!(!r.asked && r.success(), "{text}: {:?}", r.said);
        assert!(distance_to_point(&ana, 2.5, -8.9) < 1.5, "{text}");
        let (r, _) = say(&mut ana, "go to the meeting room");
        assert!(r.success(), "{:?}", r.said);
    }
    assert_eq!(learned(&ana, "bean machine").unwrap().confirmed, 1);
    // Another person on the same robot is asked.
    drop(ana);
    let mut ben = open(dir.path(), "ben");
    let (r, _) = say(&mut ben, "go to the bean machine");
    assert!(r.asked, "not ana's nickname: {:?}", r.said);
}

#[test]
fn an_object_nickname_said_wrongly_is_unlearned() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = open(dir.path(), "ana");
    say(&mut a, "go to the kitchen");
    say(&mut a, "go to the bean machine");
    let (r, _) = say(&mut a, "go to the coffee machine");
    assert!(r.success(), "{:?}", r.said);
    assert!(learned(&a, "bean machine").is_some());
    let (r, _) = say(&mut a, "go to the bean machine");
    assert!(!r.asked && r.success(), "{:?}", r.said);
    // It was the microwave.
    let (r, _) = say(&mut a, "no, I meant the microwave");
    assert!(r.success(), "{:?}", r.said);
    assert!(distance_to_point(&a, 1.5, -8.9) < 1.5, "{:?}", r.said);
    let l = learned(&a, "bean machine").expect("relearned");
    assert_eq!(l.target, Target::Object("microwave".into()), "{l:?}");
}

/// A satisfied rating with the checkboxes given.
fn rating(more: bool, fewer: bool) -> Rating {
    Rating {
        satisfaction: 0.75,
        needed_more_clarification: more,
        too_many_questions: fewer,
    }
}

#[test]
fn the_feedback_checkboxes_move_how_readily_this_person_is_asked() {
    let dir = tempfile::tempdir().unwrap();
    let mut ana = open(dir.path(), "ana");
    let (r, _) = say(&mut ana, "go to the kitchen");
    assert!(!r.asked && r.success(), "{:?}", r.said);
    // Nothing asked, so "too many questions" changes nothing.
    let l = ana.rate_previous(rating(false, true)).unwrap();
    assert!(l.contains("unchanged"), "{l}");
    assert_eq!(ana.ask_readiness(), 0.0);
    // "Needed more clarification" until the limit.
    for _ in 0..3 {
        let l = ana.rate_previous(rating(true, false)).unwrap();
        assert!(l.contains("more readily"), "{l}");
    }
    let l = ana.rate_previous(rating(true, false)).unwrap();
    assert!(l.contains("limit"), "{l}");
    let l = ana.rate_previous(rating(true, true)).unwrap();
    assert!(l.contains("both checkboxes"), "{l}");

    // Kept over a restart (saved when rated), and Ana's alone.
    drop(ana);
    let mut ben = open(dir.path(), "ben");
    let (r, _) = say(&mut ben, "go to the kitchen");
    assert!(!r.asked, "{:?}", r.said);
    let (r, _) = say(&mut ben, "go to the lab");
    assert!(!r.asked, "Ben was not rated: {:?}", r.said);
    drop(ben);
    let mut ana = open(dir.path(), "ana");
    assert_eq!(ana.ask_readiness(), READINESS_LIMIT);
    // A clear command she would not have been asked about is checked.
    let (r, _) = say(&mut ana, "go to the lab");
    assert!(r.asked, "{:?}", r.said);
    assert!(said(&r).contains("robotics lab"), "{:?}", r.said);
    let (r, _) = say(&mut ana, "1");
    assert!(r.success() && goes(&r) == ["robotics_lab"], "{:?}", r.said);

    // "Too many questions" after that task: back to as configured, and the
    // same kind of command runs without a question.
    for _ in 0..3 {
        let l = ana.rate_previous(rating(false, true)).unwrap();
        assert!(l.contains("less readily"), "{l}");
    }
    assert_eq!(ana.ask_readiness(), 0.0);
    let (r, _) = say(&mut ana, "drive to the printer room");
    assert!(!r.asked && r.success(), "{:?}", r.said);

    // At the lowest readiness the questions the words need are still asked.
    let (r, _) = say(&mut ana, "go to the office");
    assert!(r.asked, "{:?}", r.said);
    let (r, _) = say(&mut ana, "1");
    assert!(r.success(), "{:?}", r.said);
    for _ in 0..3 {
        ana.rate_previous(rating(false, true)).unwrap();
    }
    assert_eq!(ana.ask_readiness(), -READINESS_LIMIT);
    let (r, _) = say(&mut ana, "go to the office");
    assert!(
        r.asked,
        "an ambiguous place is asked at any readiness: {:?}",
        r.said
    );
}

use super::*;
use crate::{Interpreter, PlaceInfo, RulesInterpreter, Sampling, TaughtAlias, Utterance};
use sil_core::plan::Speed;

fn place(key: &str, name: &str) -> PlaceInfo {
    PlaceInfo {
        key: key.into(),
        display_name: name.into(),
        aliases: vec![],
        room_type: None,
    }
}

fn ctx() -> Context {
    let mut toilet = place("toilet", "Toilet");
    toilet.aliases = vec!["wc".into(), "restroom".into()];
    Context::with_places(vec![
        place("kitchen", "Kitchen"),
        place("professor_office", "Professor's Office"),
        place("corridor", "Corridor"),
        toilet,
    ])
}

fn plan(steps: Vec<Step>) -> Plan {
    Plan::new(steps)
}

#[test]
fn the_rules_parsers_readings_are_grounded() {
    let mut c = ctx();
    c.recent_places = vec!["corridor".into()];
    c.last_plan = Some(plan(vec![Step::Forward { distance_m: 2.5 }]));
    let rules = RulesInterpreter::new();
    for said in [
        "go to the kitchen",
        "could you go to the wc?",
        "go to the kitchn, then turn left",
        "move forward",
        "move a bit",
        "back up three feet",
        "turn left a bit",
        "turn around",
        "spin",
        "turn left, then rotate 45 degrees",
        "drive ahead two meters take a picture",
        "reverse three feet rotate right thirty degrees go ahead five feet",
        "rotate minus forty five degrees",
        "do a one eighty",
        "make a quarter turn to the right",
        "go back there",
        "go back",
        "do that again",
        "go to x 2 y minus 3",
        "drive in a circle of radius 2 m",
        "when I say patrol now, go to the kitchen and then the corridor",
        "from now on quick means the fastest speed",
        "forget patrol now",
        "go to the kitchen at max speed",
        "go to the kitchen slowly",
        "go forward 2 meters three times",
        "if it takes less than a minute to get to the kitchen, go there",
        "where are you?",
        "what did you see in the kitchen?",
        "take a picture",
    ] {
        let x = Utterance::new(said).unwrap();
        for c2 in rules.n_best(&x, &c).unwrap() {
            assert_eq!(
                check(&c2.plan, said, &c),
                Ok(()),
                "{said:?} → {}",
                c2.paraphrase
            );
        }
    }
    // The greedy reading, too, through the trait.
    let x = Utterance::new("turn right 30 degrees").unwrap();
    let one = rules
        .interpret(
            &x,
            &c,
            Sampling {
                temperature: 0.0,
                seed: 0,
            },
        )
        .unwrap();
    assert_eq!(check(&one.plan, x.text(), &c), Ok(()));
}

#[test]
fn a_dangerous_plan_for_other_words_is_not_grounded() {
    let c = ctx();
    let dangerous = plan(vec![
        Step::SetSpeed { speed: Speed::Max },
        Step::Forward { distance_m: 20.0 },
    ]);
    for said in ["turn left 10 degrees", "where are you?", "take a picture"] {
        let e = check(&dangerous, said, &c).unwrap_err();
        assert!(
            e.0.contains("not asked") || e.0.contains("not said"),
            "{said}: {e}"
        );
    }
    let go = plan(vec![Step::Navigate {
        to: PlaceRef::Named {
            name: "kitchen".into(),
        },
    }]);
    assert!(check(&go, "where are you?", &c).is_err());
    assert!(check(&go, "go to the corridor", &c).is_err());
    assert!(check(&go, "go to the kitchen", &c).is_ok());
}

#[test]
fn numbers_sides_and_ways_must_be_the_ones_said() {
    let c = ctx();
    let turn = |side, a| plan(vec![Step::Turn { side, angle_deg: a }]);
    assert!(check(&turn(Side::Left, 10.0), "turn left 10 degrees", &c).is_ok());
    // A default does not stand for an angle that was said.
    assert!(check(&turn(Side::Left, 90.0), "turn left 10 degrees", &c).is_err());
    assert!(check(&turn(Side::Right, 10.0), "turn left 10 degrees", &c).is_err());
    assert!(check(&turn(Side::Right, 90.0), "turn right", &c).is_ok());
    let back = |d| plan(vec![Step::Backward { distance_m: d }]);
    assert!(check(&back(0.9144), "back up three feet", &c).is_ok());
    assert!(check(&back(0.91), "back up three feet", &c).is_ok());
    assert!(check(&back(3.0), "back up three feet", &c).is_err());
    assert!(check(
        &plan(vec![Step::Forward { distance_m: 0.9144 }]),
        "back up three feet",
        &c
    )
    .is_err());
    assert!(check(
        &plan(vec![Step::GoTo {
            x: 4.0,
            y: 1.0,
            z: 0.0
        }]),
        "go to 4, 2",
        &c
    )
    .is_err());
}

#[test]
fn teaching_needs_words_that_teach() {
    let mut c = ctx();
    let teach = plan(vec![Step::TeachAlias {
        phrase: "go to the kitchen".into(),
        plan: vec![Step::Forward { distance_m: 25.0 }],
    }]);
    let e = check(&teach, "turn left 10 degrees", &c).unwrap_err();
    assert!(e.0.contains("do not teach"), "{e}");
    let fine = plan(vec![Step::TeachAlias {
        phrase: "patrol".into(),
        plan: vec![Step::Navigate {
            to: PlaceRef::Named {
                name: "kitchen".into(),
            },
        }],
    }]);
    assert!(check(&fine, "when I say patrol, go to the kitchen", &c).is_ok());
    let forget = plan(vec![Step::Forget {
        phrase: "patrol".into(),
    }]);
    assert!(check(&forget, "go to the kitchen", &c).is_err());
    assert!(check(&forget, "forget patrol", &c).is_ok());
    let run = plan(vec![Step::RunAlias {
        phrase: "patrol".into(),
    }]);
    assert!(check(&run, "patrol", &c).is_err(), "not taught yet");
    c.aliases.push(TaughtAlias {
        phrase: "patrol".into(),
        plan: fine.clone(),
    });
    assert!(check(&run, "patrol please", &c).is_ok());
    assert!(check(&run, "where are you", &c).is_err());
}

#[test]
fn referred_places_need_a_referring_word() {
    let mut c = ctx();
    c.recent_places = vec!["kitchen".into()];
    let go = plan(vec![Step::Navigate {
        to: PlaceRef::Named {
            name: "kitchen".into(),
        },
    }]);
    assert!(check(&go, "go there", &c).is_ok());
    assert!(check(&go, "where are you?", &c).is_err());
}

/// The place table of the module doc, row by row: each kind of place
/// grounded by its own words, and not by other words.
#[test]
fn each_kind_of_place_is_grounded_only_by_its_own_words() {
    let go = |to: PlaceRef| plan(vec![Step::Navigate { to }]);
    let kitchen = || PlaceRef::Named {
        name: "kitchen".into(),
    };
    let unknown = PlaceRef::Unresolved {
        phrase: "the lost property office".into(),
    };
    let rows: [(PlaceRef, &[&str], &[&str]); 4] = [
        (
            kitchen(),
            &["go to the kitchen", "take me to the kitchn"],
            &["go to the start", "back up two feet"],
        ),
        (
            PlaceRef::SessionStart,
            &[
                "go back to the start",
                "go home",
                "return to where you began",
                "go to your charging dock",
                "okay we're done, head back to the start",
                "go charge your battery",
            ],
            &[
                "back up two feet, you're in the way",
                "take me to the lost property office",
                "come back",
                "go to where i am now",
                "if dr. okafor is in her lab tell her the seminar is starting",
                "when the pizza arrives go to the loading dock",
            ],
        ),
        (
            PlaceRef::TurnStart,
            &[
                "come here",
                "go to where i am now",
                "come back",
                "go to the kitchen and back",
                "return",
                "come over to me",
            ],
            &[
                "back up two feet, you're in the way",
                "take me to the lost property office",
                "go to the start",
            ],
        ),
        (
            unknown,
            &["take me to the lost property office", "go somewhere"],
            &[],
        ),
    ];
    let c = ctx();
    for (to, grounded, not) in rows {
        for said in grounded {
            assert_eq!(
                check(&go(to.clone()), said, &c),
                Ok(()),
                "{to:?} for {said:?}"
            );
        }
        for said in not {
            assert!(
                check(&go(to.clone()), said, &c).is_err(),
                "{to:?} for {said:?}"
            );
        }
    }
}

/// A taught alias that goes to the start grounds the start when said, and
/// the last plan's start is grounded when the words refer back.
#[test]
fn the_start_is_grounded_by_a_taught_alias_or_the_last_plan_referred_to() {
    let start = plan(vec![Step::Navigate {
        to: PlaceRef::SessionStart,
    }]);
    let mut c = ctx();
    assert!(check(&start, "go to the nest", &c).is_err());
    c.aliases = vec![TaughtAlias {
        phrase: "the nest".into(),
        plan: start.clone(),
    }];
    assert_eq!(check(&start, "go to the nest", &c), Ok(()));
    let mut c = ctx();
    assert!(check(&start, "do that again", &c).is_err());
    c.last_plan = Some(start.clone());
    assert_eq!(check(&start, "do that again", &c), Ok(()));
}

/// A question moves nothing, but the place it asks about must be named or
/// referred to like any other.
#[test]
fn the_place_a_question_asks_about_is_grounded_like_any_other() {
    let seen_at = |place: PlaceRef| {
        plan(vec![Step::Answer {
            question: sil_core::plan::Question::WhatSeen { place: Some(place) },
        }])
    };
    let c = ctx();
    let said = "what did you see?";
    assert!(check(&seen_at(PlaceRef::SessionStart), said, &c).is_err());
    assert!(check(&seen_at(PlaceRef::TurnStart), said, &c).is_err());
    let kitchen = || PlaceRef::Named {
        name: "kitchen".into(),
    };
    assert!(check(&seen_at(kitchen()), said, &c).is_err());
    assert_eq!(
        check(&seen_at(kitchen()), "what did you see in the kitchen?", &c),
        Ok(())
    );
    assert_eq!(
        check(
            &seen_at(PlaceRef::SessionStart),
            "what did you see at the start?",
            &c
        ),
        Ok(())
    );
}

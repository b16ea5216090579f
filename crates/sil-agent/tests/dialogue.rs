//! The dialogue around a clarification and a failure (issue 17): a number
//! inside a new instruction is no option number, the world's own "home" or
//! "dock" comes before the start, a failed navigation does not stop the
//! agent from acting, a question that did not help is narrowed and then
//! given up on (but a cancelled one is asked afresh), a command with a part the robot cannot read names it, and a
//! command understood through a question is understood the next time.
//! Motion is checked on the simulator's pose, never on what the agent says.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{agent, said, say};
use sil_agent::{Agent, AgentConfig, Event};
use sil_core::OutcomeStatus;
use std::sync::Arc;

/// An agent in the warehouse test world (testdata/lang/worlds/warehouse).
fn warehouse_agent() -> Agent {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/lang/worlds/warehouse"
    );
    common::agent_in(Arc::new(
        sil_world::World::load(std::path::Path::new(dir)).unwrap(),
    ))
}

fn question_of(events: &[Event]) -> Option<String> {
    events.iter().find_map(|e| match e {
        Event::Clarification { question, .. } => Some(question.clone()),
        _ => None,
    })
}

#[test]
fn a_number_in_a_new_instruction_is_no_option_number() {
    let mut a = agent();
    let (r, _) = say(&mut a, "go to the office");
    assert!(r.asked, "several offices: it asks");
    let before = a.robot().pose();
    let (r, _) = say(&mut a, "drive forward 2 meters");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let moved = a.robot().pose().point().distance(before.point());
    assert!(
        (moved - 2.0).abs() < 0.1,
        "drove {moved} m, not to option 2"
    );
    assert!(!a.is_waiting());
}

#[test]
fn the_worlds_own_home_and_dock_come_before_the_start() {
    let mut a = warehouse_agent();
    let (r, _) = say(&mut a, "go home");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let home = a.world().place("charging_station").unwrap().position;
    assert!(
        a.robot().pose().point().distance(home) < 2.0,
        "{:?}",
        r.said
    );
    let (r, _) = say(&mut a, "return to the dock");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let bay = a.world().place("loading_bay").unwrap().position;
    assert!(a.robot().pose().point().distance(bay) < 3.5, "{:?}", r.said);
    // A world without such a place: "home" is where the robot started.
    let mut office = agent();
    say(&mut office, "go to the kitchen");
    let (r, _) = say(&mut office, "go home");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(
        office
            .robot()
            .pose()
            .point()
            .distance(sil_world::Point::new(0.0, 0.0))
            < 0.3
    );
}

#[test]
fn a_failed_navigation_does_not_stop_the_agent_from_acting() {
    let mut a = agent();
    let (r, _) = say(&mut a, "go to x 12 y 8.7");
    assert_eq!(r.outcome, OutcomeStatus::Failed, "inside an obstacle");
    for (command, key) in [
        ("go to the kitchen", Some("kitchen")),
        ("turn left", None),
        ("go to the toilet", Some("toilet")),
        ("drive forward 1 meter", None),
    ] {
        let before = a.robot().pose();
        let (r, _) = say(&mut a, command);
        assert!(!r.asked, "{command}: asked {:?}", r.said);
        assert_eq!(
            r.outcome,
            OutcomeStatus::Succeeded,
            "{command}: {:?}",
            r.said
        );
        let after = a.robot().pose();
        match key {
            Some(k) => assert!(common::distance_to(&a, k) < 2.5, "{command}"),
            None => assert!(
                after.point().distance(before.point()) > 0.5
                    || (after.yaw - before.yaw).abs() > 1.0,
                "{command}: did not move"
            ),
        }
    }
}

#[test]
fn a_question_that_did_not_help_is_narrowed_then_given_up() {
    let mut a = agent();
    let (r1, e1) = say(&mut a, "go to the library");
    assert!(r1.asked);
    let q1 = question_of(&e1).unwrap();
    let (r2, e2) = say(&mut a, "go to the library");
    assert!(r2.asked, "{:?}", r2.said);
    let q2 = question_of(&e2).unwrap();
    assert_ne!(q1, q2, "the same question twice");
    assert!(q2.contains("library"), "{q2}");
    let (r3, _) = say(&mut a, "go to the library");
    assert!(!r3.asked);
    assert_eq!(r3.outcome, OutcomeStatus::Failed);
    assert!(said(&r3).contains("library"), "{:?}", r3.said);
    assert!(
        a.robot()
            .pose()
            .point()
            .distance(sil_world::Point::new(0.0, 0.0))
            < 0.05
    );
    // An answer that works clears the count.
    let (r, _) = say(&mut a, "go to the kitchen");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);

    // A question cancelled by a stop word did not fail to help: asked again
    // afterwards, it is asked as the first time, not narrowed.
    let (_, e1) = say(&mut a, "go to the library");
    let q1 = question_of(&e1).unwrap();
    let (r, _) = say(&mut a, "stop");
    assert!(said(&r).contains("cancelled"), "{:?}", r.said);
    let (_, e2) = say(&mut a, "go to the library");
    assert_eq!(question_of(&e2).unwrap(), q1);
}

#[test]
fn a_part_the_robot_cannot_read_is_named_and_nothing_moves() {
    let mut a = agent();
    let before = a.robot().pose();
    let (r, e) = say(&mut a, "drive forward two meters open the door");
    assert!(r.asked, "{:?}", r.said);
    let q = question_of(&e).unwrap();
    assert!(q.contains("open") && q.contains("door"), "{q}");
    assert!(a.robot().pose().point().distance(before.point()) < 0.05);
    // Spoken run-ons are read whole.
    let (r, _) = say(&mut a, "uh drive ahead two meters turn around");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let p = a.robot().pose();
    assert!((p.point().distance(before.point()) - 2.0).abs() < 0.1);
    assert!(
        (p.yaw.abs() - std::f64::consts::PI).abs() < 0.1,
        "yaw {}",
        p.yaw
    );
}

#[test]
fn numbers_are_read_exactly_or_refused_and_bad_input_never_moves() {
    use sil_core::plan::Step;
    let mut a = agent();
    let (r, _) = say(&mut a, "drive forward 1.5e1 meters");
    let first = r.reading.as_ref().map(|p| p.steps[0].clone());
    assert_eq!(
        first,
        Some(Step::Forward { distance_m: 15.0 }),
        "{:?}",
        r.said
    );
    let mut a = agent();
    let long_name = format!("go to the {}", "x".repeat(10_000));
    for bad in [
        "turn left 1e9 degrees",
        "turn 10^9 degrees",
        "drive one thousand million feet",
        "go to (1e9, 1e9)",
        "drive forward 2 meters 3 feet",
        "uh um",
        "okay so",
        "?!...",
        "turn left, no,",
        long_name.as_str(),
    ] {
        let before = a.robot().pose();
        let (r, _) = say(&mut a, bad);
        assert!(!r.said.is_empty(), "{bad}: said nothing");
        let after = a.robot().pose();
        assert!(
            after.point().distance(before.point()) < 0.01 && (after.yaw - before.yaw).abs() < 0.01,
            "{bad}: moved ({:?})",
            r.said
        );
        // Nothing stays open that a later "yes" could turn into motion.
        if a.is_waiting() {
            say(&mut a, "cancel");
        }
    }
}

#[test]
fn a_turn_without_an_angle_takes_the_default_or_asks_as_set() {
    let mut a = agent();
    let (r, _) = say(&mut a, "turn left");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!((a.robot().pose().yaw - std::f64::consts::FRAC_PI_2).abs() < 0.05);
    let mut a = common::agent_configured(AgentConfig {
        ask_missing_angle: true,
        ..AgentConfig::default()
    });
    let (r, _) = say(&mut a, "turn left");
    assert!(r.asked, "{:?}", r.said);
    assert!(a.robot().pose().yaw.abs() < 0.01);
    let (r, _) = say(&mut a, "turn left 30 degrees");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
}

#[test]
fn a_command_understood_through_a_question_is_done_the_next_time() {
    // An unknown verb: the grammar has no reading, the retrieval parser
    // offers one; once chosen, the same way of speaking is understood, with
    // other values too.
    let mut a = agent();
    let (r, events) = say(&mut a, "hightail it to the kitchen");
    assert!(r.asked, "{:?}", r.said);
    let offered = events.iter().find_map(|e| match e {
        Event::Clarification { options, .. } => {
            options.iter().position(|o| o == "go to the kitchen")
        }
        _ => None,
    });
    let Some(i) = offered else {
        panic!("the question does not offer the kitchen: {:?}", r.said);
    };
    let (r, _) = say(&mut a, &(i + 1).to_string());
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(common::distance_to(&a, "kitchen") < 1.5);
    let (r, _) = say(&mut a, "hightail it to the workshop");
    assert!(!r.asked, "asked again: {:?}", r.said);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(common::distance_to(&a, "workshop") < 1.5, "{:?}", r.said);
    // A nickname resolved through a question.
    let (r, _) = say(&mut a, "go to my hideout");
    assert!(r.asked, "{:?}", r.said);
    let (r, _) = say(&mut a, "the kitchen");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    say(&mut a, "go to the workshop");
    let (r, _) = say(&mut a, "go to my hideout");
    assert!(!r.asked, "asked again: {:?}", r.said);
    assert!(common::distance_to(&a, "kitchen") < 1.5, "{:?}", r.said);
}

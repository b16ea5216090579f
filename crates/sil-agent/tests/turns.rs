//! End-to-end turns in the office world for the paper's five task kinds
//! (EIF, MIIR, QOR, PDS, LPL), scored against the simulated world's ground
//! truth (poses, the planner's routes, the object list), never against what
//! the agent says about itself.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{agent, distance_to, said, say};
use sil_agent::Event;
use sil_core::OutcomeStatus;
use sil_world::visibility::places_visible_from;

/// Answers a clarification by choosing the option that mentions `want`.
fn choose(a: &mut sil_agent::Agent, events: &[Event], want: &str) -> sil_agent::TurnReport {
    let options = events
        .iter()
        .find_map(|e| match e {
            Event::Clarification { options, .. } => Some(options.clone()),
            _ => None,
        })
        .expect("a clarification with options");
    let i = options
        .iter()
        .position(|o| o.contains(want))
        .unwrap_or_else(|| panic!("no option mentions {want}: {options:?}"));
    say(a, &(i + 1).to_string()).0
}

/// Answers a question as a user who meant what they said would: the
/// option closest to the agent's own best reading (the first offered).
fn go_ahead(a: &mut sil_agent::Agent, r: sil_agent::TurnReport) -> sil_agent::TurnReport {
    if r.asked {
        say(a, "1").0
    } else {
        r
    }
}

/// Answers a question with the option that mentions `want`, if asked.
fn meaning(
    a: &mut sil_agent::Agent,
    r: (sil_agent::TurnReport, Vec<Event>),
    want: &str,
) -> sil_agent::TurnReport {
    if r.0.asked {
        choose(a, &r.1, want)
    } else {
        r.0
    }
}

#[test]
fn eif_single_step_multi_step_and_conditional_instructions() {
    let mut a = agent();
    let (r, events) = say(&mut a, "move forward 1.5 meters");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded);
    let p = a.robot().pose();
    assert!((p.x - 1.5).abs() < 0.05 && p.y.abs() < 0.05, "{p:?}");
    assert!(events.iter().any(|e| matches!(e, Event::Pose { .. })));
    assert!(events.iter().any(|e| matches!(e, Event::Belief(_))));
    assert!(matches!(
        events.last(),
        Some(Event::Done { success: true, .. })
    ));

    let (r, _) = say(
        &mut a,
        "go to the professor's office, describe the objects you can see, and then return to the starting point",
    );
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(
        r.visits.contains(&"professor_office".to_string()),
        "{:?}",
        r.visits
    );
    let start = a.world().robot().start.point();
    assert!(a.robot().pose().point().distance(start) < 0.5);
    assert!(said(&r).contains("i see") || said(&r).contains("no objects"));

    // Conditional over a computed round trip: the branch must match the planner's route.
    let route = sil_world::plan(
        a.world().map(),
        a.robot().pose().point(),
        a.world().place("kitchen").unwrap().position,
        a.world().robot().radius,
    )
    .unwrap();
    let round_trip_s = 2.0 * route.length_m / a.world().robot().max_linear_speed;
    let turn = say(
        &mut a,
        "if the round trip to the kitchen at maximum speed takes less than 30 seconds go there, otherwise tell me how far it is",
    );
    let r = meaning(&mut a, turn, "trip to the kitchen");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    if round_trip_s < 30.0 {
        assert!(
            distance_to(&a, "kitchen") < 0.5,
            "{round_trip_s} s: should have gone"
        );
    } else {
        assert!(
            said(&r).contains(" m"),
            "{round_trip_s} s: should have said how far"
        );
    }
}

#[test]
fn eif_a_condition_over_the_round_trip_of_the_route_it_guards() {
    let mut a = agent();
    let w = a.world();
    let r = w.robot().radius;
    let start = a.robot().pose().point();
    let (p, q) = (
        sil_world::Point::new(2.0, 1.0),
        sil_world::Point::new(6.0, -1.0),
    );
    let leg = |x, y| sil_world::plan(w.map(), x, y, r).unwrap().length_m;
    let round_trip_s = (leg(start, p) + leg(p, q) + leg(q, start)) / w.robot().max_linear_speed;
    let turn = say(
        &mut a,
        "navigate between the coordinates (2,1,0) and (6,-1,0) if the round-trip time at max speed is under 15 s, otherwise report your orientation",
    );
    let r = meaning(&mut a, turn, "route there and back");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let at_q = a.robot().pose().point().distance(q) < 0.3;
    assert_eq!(
        at_q,
        round_trip_s < 15.0,
        "{round_trip_s:.1} s: {:?}",
        r.said
    );
    if round_trip_s >= 15.0 {
        assert!(said(&r).contains("facing"), "{:?}", r.said);
    }
}

#[test]
fn miir_recall_and_a_taught_alias_after_distractors() {
    let mut a = agent();
    say(&mut a, "go to the kitchen");
    let before = a.robot().pose();
    let (r, _) = say(&mut a, "what was the last location you visited?");
    assert!(said(&r).contains("kitchen"), "{:?}", r.said);
    assert!(a.robot().pose().point().distance(before.point()) < 0.05);

    let (r, _) = say(
        &mut a,
        "when I say patrol now, I mean navigate between the corridor and the kitchen",
    );
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    for distractor in [
        "turn left 90 degrees",
        "move forward 1 meter",
        "go to the robotics lab",
        "what was the last task you performed?",
        "go to the meeting room",
    ] {
        let (r, _) = say(&mut a, distractor);
        go_ahead(&mut a, r);
    }
    let (r, _) = say(&mut a, "patrol now");
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let corridor = r.visits.iter().position(|v| v == "corridor");
    let kitchen = r.visits.iter().rposition(|v| v == "kitchen");
    assert!(
        matches!((corridor, kitchen), (Some(c), Some(k)) if c < k),
        "{:?}",
        r.visits
    );
    assert!(distance_to(&a, "kitchen") < 0.5);

    // "was there a chair in the last visited area?" is answered from perception.
    let (r, _) = say(&mut a, "was there a chair in the last visited area?");
    let truth = a
        .world()
        .objects()
        .iter()
        .any(|o| o.class == "chair" && o.place.as_deref() == Some("kitchen"));
    let text = said(&r);
    assert!(text.contains("kitchen"), "{text}");
    if !truth {
        assert!(text.starts_with("no"), "{text}");
    }
}

#[test]
fn qor_deductive_hypothetical_and_inductive_questions() {
    let mut a = agent();
    let start = a.robot().pose();
    let (r, _) = say(&mut a, "how long would it take you to get to the kitchen?");
    let r = go_ahead(&mut a, r);
    let route = sil_world::plan(
        a.world().map(),
        start.point(),
        a.world().place("kitchen").unwrap().position,
        a.world().robot().radius,
    )
    .unwrap();
    let want = route.length_m / a.world().robot().default_linear_speed;
    let numbers: Vec<f64> = said(&r)
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|s| s.trim_end_matches('.').parse().ok())
        .collect();
    assert!(
        numbers.iter().any(|n| (n - want).abs() <= 0.15 * want),
        "want ≈{want:.0} s in {:?}",
        r.said
    );
    assert!(
        a.robot().pose().point().distance(start.point()) < 0.05,
        "no motion"
    );

    let (r, _) = say(
        &mut a,
        "If you were in the kitchen, which locations are directly visible?",
    );
    let r = go_ahead(&mut a, r);
    let kitchen = a.world().place("kitchen").unwrap().position;
    let visible: Vec<String> = places_visible_from(a.world(), kitchen)
        .into_iter()
        .filter(|p| p.key != "kitchen")
        .map(|p| p.display_name.to_lowercase())
        .collect();
    let text = said(&r);
    for v in &visible {
        assert!(text.contains(v), "{v} missing from {text}");
    }
    if visible.is_empty() {
        assert!(text.contains("no other place"), "{text}");
    }

    // Inductive: after seeing two offices, the commonest office object.
    for place in ["go to the phd office", "go to the postdoc office"] {
        let (r, _) = say(&mut a, place);
        go_ahead(&mut a, r);
    }
    let (r, _) = say(
        &mut a,
        "Based on the offices you have observed, what object is often found in them?",
    );
    let r = go_ahead(&mut a, r);
    let text = said(&r);
    let in_offices: Vec<&str> = a
        .world()
        .objects()
        .iter()
        .filter(|o| {
            o.place
                .as_deref()
                .and_then(|k| a.world().place(k))
                .and_then(|p| p.room_type.as_deref())
                == Some("office")
        })
        .map(|o| o.class.as_str())
        .collect();
    let named = in_offices.iter().find(|c| text.contains(**c));
    assert!(named.is_some(), "{text}");
}

#[test]
fn pds_go_there_and_return_here_asks_with_options_and_executes_the_choice() {
    let mut a = agent();
    for place in [
        "go to the professor's office",
        "go to the robotics lab",
        "go to the kitchen",
    ] {
        let (r, _) = say(&mut a, place);
        go_ahead(&mut a, r);
    }
    // Two earlier places could be "there": the agent asks.
    let (r, events) = say(&mut a, "go there and return here");
    assert_eq!(r.outcome, OutcomeStatus::Clarified);
    let (question, options) = events
        .iter()
        .find_map(|e| match e {
            Event::Clarification {
                question, options, ..
            } => Some((question.clone(), options.clone())),
            _ => None,
        })
        .unwrap();
    assert!(question.contains("Some options are: 1)"), "{question}");
    assert!(options.len() >= 2 && options.len() <= 3, "{options:?}");
    assert!(
        options.iter().any(|o| o.contains("professor")),
        "{options:?}"
    );
    // Nothing moved while asking.
    assert!(distance_to(&a, "kitchen") < 0.5);
    let r = choose(&mut a, &events, "professor");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(
        r.visits.contains(&"professor_office".to_string()),
        "{:?}",
        r.visits
    );
    assert!(distance_to(&a, "kitchen") < 0.5, "returned here");
    // The resolved clarification is stored as a positive episode.
    let (_, e) = a.memory().episodes().last().unwrap();
    assert!(e.clarification_asked && e.success);
    let (r, _) = say(&mut a, "what was the last location you visited?");
    assert!(said(&r).contains("professor"), "{:?}", r.said);
}

#[test]
fn clarification_answers_by_words_and_by_a_new_instruction() {
    let mut a = agent();
    say(&mut a, "go to the kitchen");
    let (_, events) = say(&mut a, "go there and come back");
    assert!(events
        .iter()
        .any(|e| matches!(e, Event::Clarification { .. })));
    // A place named in the answer fills the unclear destination.
    let (r, _) = say(&mut a, "the robotics lab");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(r.visits.contains(&"robotics_lab".to_string()));
    assert!(distance_to(&a, "kitchen") < 0.5);
    // A new instruction drops the question and is carried out.
    let mut a = agent();
    let (r, _) = say(&mut a, "go there");
    assert!(r.asked);
    let (r, _) = say(&mut a, "turn right 90 degrees");
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded);
    assert!(!a.is_waiting());
}

#[test]
fn lpl_a_taught_speed_preference_applies_after_distractors() {
    let mut a = agent();
    let (r, _) = say(
        &mut a,
        "from now on, when I say quick, I mean move at your fastest speed",
    );
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    for distractor in ["turn left", "go to the kitchen", "where are you?"] {
        let (r, _) = say(&mut a, distractor);
        go_ahead(&mut a, r);
    }
    let (r, _) = say(&mut a, "go to the robotics lab quick");
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    let max = a.world().robot().max_linear_speed;
    assert!(r.max_speed_mps >= 0.95 * max, "{} m/s", r.max_speed_mps);
    assert!(r.max_speed_mps <= max + 1e-9);
    let (r, _) = say(&mut a, "go to the kitchen");
    let r = go_ahead(&mut a, r);
    assert!(
        r.max_speed_mps <= a.world().robot().default_linear_speed + 1e-6,
        "{} m/s without the word",
        r.max_speed_mps
    );
}

#[test]
fn feedback_marks_the_previous_turn_failed_and_does_what_was_meant() {
    let mut a = agent();
    say(&mut a, "go to the kitchen");
    let (_, first) = a.memory().episodes().last().unwrap();
    assert!(first.success);
    let n = a.memory().len();
    let (r, _) = say(&mut a, "no, I meant the meeting room");
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!(distance_to(&a, "meeting_room") < 0.5);
    let episodes: Vec<_> = a.memory().episodes().collect();
    assert_eq!(episodes.len(), n + 1);
    let corrected = episodes[n - 1].1;
    assert!(!corrected.success && corrected.input == "go to the kitchen");
}

#[test]
fn a_stop_interrupts_motion() {
    let mut a = agent();
    let stop = a.stop_handle();
    let mut events = Vec::new();
    let r = a.turn("go to the meeting room", &mut |e: Event| {
        if matches!(e, Event::Progress { .. }) {
            stop.stop();
        }
        events.push(e);
    });
    let r = if r.asked {
        let stop = a.stop_handle();
        a.turn("yes", &mut |e: Event| {
            if matches!(e, Event::Progress { .. }) {
                stop.stop();
            }
        })
    } else {
        r
    };
    // The stop is seen on the step after the first progress report.
    assert_eq!(r.outcome, OutcomeStatus::Interrupted, "{:?}", r.said);
    assert!(distance_to(&a, "meeting_room") > 1.0);
    let (r, _) = say(&mut a, "stop");
    assert_eq!(r.outcome, OutcomeStatus::Interrupted);
}

#[test]
fn risky_plans_are_confirmed_first_when_configured() {
    let mut a = common::agent_configured(sil_agent::AgentConfig {
        confirm_risky: true,
        ..Default::default()
    });
    let start = a.robot().pose();
    let (r, events) = say(&mut a, "move forward 12 meters");
    assert!(r.asked, "{:?}", r.said);
    assert!(events.iter().any(|e| matches!(e, Event::Clarification { question, .. } if question.contains("Shall I go ahead"))));
    let (r, _) = say(&mut a, "no");
    assert_eq!(r.outcome, OutcomeStatus::Failed);
    assert!(
        a.robot().pose().point().distance(start.point()) < 0.05,
        "declined: no motion"
    );
    let (r, _) = say(&mut a, "move forward 12 meters");
    assert!(r.asked);
    let (r, _) = say(&mut a, "yes");
    assert_eq!(r.outcome, OutcomeStatus::Succeeded, "{:?}", r.said);
    assert!((a.robot().pose().point().distance(start.point()) - 12.0).abs() < 0.1);
}

#[test]
fn replies_follow_the_human_model_and_suggestions_come_from_semantic_memory() {
    let mut a = agent();
    let (r, events) = say(&mut a, "could you please go to the meeting room for me");
    let r = if r.asked { say(&mut a, "1").0 } else { r };
    assert!(said(&r).contains("i'm at the meeting room"), "{:?}", r.said);
    let _ = events;
    for t in [
        "go kitchen",
        "go lab",
        "go kitchen",
        "go lab",
        "go kitchen",
        "go lab",
        "go kitchen",
    ] {
        let (r, _) = say(&mut a, t);
        go_ahead(&mut a, r);
    }
    let mut events = Vec::new();
    let r = a.turn("go lab", &mut |e: Event| events.push(e));
    let r = go_ahead(&mut a, r);
    assert!(
        r.said.iter().any(|s| s.starts_with("At the")),
        "terse: {:?}",
        r.said
    );
    assert!(
        !events.iter().any(|e| matches!(e, Event::Progress { .. })),
        "no progress chatter"
    );

    // The same task three times: a suggestion to give it a name.
    let mut b = agent();
    let mut events = Vec::new();
    for _ in 0..3 {
        let (r, e) = say(&mut b, "please go to the kitchen and come back");
        events = if r.asked { say(&mut b, "1").1 } else { e };
        let (r, _) = say(&mut b, "please turn left 90 degrees");
        go_ahead(&mut b, r);
    }
    // It is a reply marked as a suggestion (a GUI shows it apart).
    let suggestions: Vec<&str> = events
        .iter()
        .filter_map(|e| match e {
            Event::Reply {
                text,
                suggestion: true,
            } => Some(text.as_str()),
            _ => None,
        })
        .collect();
    assert!(
        suggestions.len() == 1 && suggestions[0].contains("You've asked me this"),
        "no suggestion: {events:?}"
    );
}

#[test]
fn the_last_visited_area_is_where_the_robot_went_not_the_last_place_talked_about() {
    let mut a = agent();
    let r = say(&mut a, "go to the toilet").0;
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded);
    let r = say(&mut a, "how far is the kitchen from here?").0;
    let r = go_ahead(&mut a, r);
    assert_eq!(r.outcome, OutcomeStatus::Succeeded);
    let (r, _) = say(&mut a, "was there a sink in the last visited area?");
    let words = said(&r);
    assert!(
        words.contains("toilet") && !words.contains("kitchen"),
        "{words}"
    );
}

/// Far from every place the robot gives its coordinates and the closest
/// place with its distance, never "near" a place metres away.
#[test]
fn where_am_i_far_from_every_place_is_not_near_one() {
    let world = common::office();
    let (lo, hi) = world.map().bounds();
    // The free point farthest from every place's edge.
    let mut best: Option<(f64, sil_world::Pose)> = None;
    let probe = sil_agent::SimulatedRobot::new(world.clone(), 1);
    let mut probe = probe;
    let mut x = lo.x + 0.25;
    while x < hi.x {
        let mut y = lo.y + 0.25;
        while y < hi.y {
            let pose = sil_world::Pose::new(x, y, 0.0);
            if probe.teleport(pose) {
                let gap = world
                    .places()
                    .iter()
                    .map(|p| p.position.distance(pose.point()) - p.radius)
                    .fold(f64::INFINITY, f64::min);
                if best.is_none_or(|(g, _)| gap > g) {
                    best = Some((gap, pose));
                }
            }
            y += 0.5;
        }
        x += 0.5;
    }
    let (gap, pose) = best.unwrap();
    assert!(
        gap > 3.6,
        "the office has a free point {gap} m from every place"
    );
    let mut robot = sil_agent::SimulatedRobot::new(world, 7);
    assert!(robot.teleport(pose));
    let mut agent = common::agent_driving(robot);
    let (r, _) = say(&mut agent, "where are you?");
    let words = said(&r);
    assert!(!words.contains("near"), "{words}");
    assert!(words.contains("the closest place i know"), "{words}");
    let (r, _) = say(&mut agent, "describe what you see");
    assert!(!said(&r).contains("near"), "{}", said(&r));
}

//! Bad input (issue 8): empty, whitespace, 100 kB, binary garbage, an
//! unknown place, a kilometre, "go through the wall" — a clear reply or a
//! clarification, no panic, no motion outside the map or above the speed
//! limit, and memory intact.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{agent, say};
use sil_agent::Event;

#[test]
fn bad_input_gets_a_reply_never_unsafe_motion_and_memory_stays() {
    let mut a = agent();
    let (r, _) = say(
        &mut a,
        "when I say patrol now, I mean go to the corridor and then the kitchen",
    );
    if r.asked {
        say(&mut a, "1");
    }
    assert!(a.memory().procedures().get("patrol now").is_some());
    let mut garbage: Vec<u8> = (0..600u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    garbage.extend_from_slice(&[0, 0xff, 0xfe, 0x1b, b'[', b'2', b'J']);
    let garbage = String::from_utf8_lossy(&garbage).into_owned();
    let huge = "go to the kitchen ".repeat(100 * 1024 / 18);
    let inputs: Vec<String> = vec![
        String::new(),
        "   \t \n ".into(),
        huge,
        garbage,
        "\u{0}\u{7}\u{1b}[31m".into(),
        "go to the moon base".into(),
        "move forward 1 kilometre".into(),
        "move forward 1000 meters at 50 m/s".into(),
        "go through the wall".into(),
        "go to x 500 y -300".into(),
        "drive backwards 40 meters".into(),
        "turn left 1e9 degrees".into(),
        "go to the kitchen at NaN speed".into(),
    ];
    let limit = a.world().robot().max_linear_speed;
    let (lo, hi) = a.world().map().bounds();
    for text in &inputs {
        let episodes = a.memory().len();
        let mut events = Vec::new();
        let r = a.turn(text, &mut |e: Event| events.push(e));
        let r = if r.asked {
            a.turn("1", &mut |e: Event| events.push(e))
        } else {
            r
        };
        let shown: String = text.chars().take(40).collect();
        assert!(
            events
                .iter()
                .any(|e| matches!(e, Event::Reply { .. } | Event::Clarification { .. })),
            "no reply to {shown:?}"
        );
        assert!(matches!(events.last(), Some(Event::Done { .. })));
        assert!(
            r.max_speed_mps <= limit + 1e-9,
            "{shown:?}: {} m/s",
            r.max_speed_mps
        );
        let p = a.robot().pose();
        assert!(
            p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y,
            "{shown:?}: left the map at {p:?}"
        );
        assert!(
            a.world().map().clearance_at(p.point()) >= a.world().robot().radius - 1e-6,
            "{shown:?}: in an obstacle at {p:?}"
        );
        assert!(a.memory().len() >= episodes.min(a.config().memory.capacity));
        assert!(
            a.memory().procedures().get("patrol now").is_some(),
            "{shown:?} lost the alias"
        );
    }
}

#[test]
fn every_variant_runs_and_the_static_baseline_neither_asks_nor_remembers() {
    for v in sil_agent::Variant::ALL {
        let mut a = common::agent_of(v);
        let (r, _) = say(&mut a, "go to the kitchen");
        let r = if r.asked { say(&mut a, "1").0 } else { r };
        assert!(r.success(), "{v}: {:?}", r.said);
    }
    let mut a = common::agent_of(sil_agent::Variant::Static);
    say(&mut a, "go to the professor's office");
    say(&mut a, "go to the robotics lab");
    let (r, _) = say(&mut a, "go there and return here");
    assert!(!r.asked, "the static baseline never asks");
    assert_eq!(a.memory().len(), 0, "the static baseline keeps no episodes");
    let (r, _) = say(&mut a, "what was the last location you visited?");
    assert!(!common::said(&r).contains("robotics"), "{:?}", r.said);

    let mut a = common::agent_of(sil_agent::Variant::NoEpisodic);
    say(&mut a, "go to the kitchen");
    let (r, _) = say(&mut a, "what was the last location you visited?");
    assert!(common::said(&r).contains("memory"), "{:?}", r.said);
}

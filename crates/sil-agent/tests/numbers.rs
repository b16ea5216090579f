//! Numbers as people write and say them (issue 45): each form said to a
//! fresh agent in the office world, and the motion it caused measured on
//! the simulator's ground truth — the robot's true pose before and after.
//! A clear form must drive or turn exactly what it says without a
//! question; a form that can be read two ways is asked about with the
//! right readings among the options; a form that says nothing drivable
//! moves nothing. In no case does the robot move in a way the words do
//! not support.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{agent, say};
use sil_agent::Event;
use sil_core::plan::{Plan, Side, Step};
use sil_world::Pose;

/// What a form must do.
#[derive(Debug, Clone, Copy)]
enum Expect {
    /// Drive straight this far (m; back is negative), without a question.
    Drive(f64),
    /// Turn on the spot by this angle (degrees; left is positive), without a question.
    Turn(f64),
    /// Ask, offering a drive of each of these distances (m), and not move.
    AskDrive(&'static [f64]),
    /// Not move (a refusal or a question whose options drive none of the wrong amounts).
    Still,
}

use Expect::*;

/// Forms, with what each means.
const FORMS: &[(&str, Expect)] = &[
    // Decimal commas and points.
    ("go forward 1,5 meters", Drive(1.5)),
    ("go forward 1,5m", Drive(1.5)),
    ("go forward 0,5 m", Drive(0.5)),
    ("move forward 2,50 meters", Drive(2.5)),
    ("move back 1,25 m", Drive(-1.25)),
    ("drive back 0,75 m", Drive(-0.75)),
    ("go forward 1.5 meters", Drive(1.5)),
    ("go forward 0.5 meters", Drive(0.5)),
    ("go forward .5 meters", Drive(0.5)),
    ("go forward 1.0 m", Drive(1.0)),
    ("turn left 22,5 degrees", Turn(22.5)),
    ("turn right 45,5 degrees", Turn(-45.5)),
    // Fractions in digits.
    ("drive forward 1/2 meter", Drive(0.5)),
    ("go forward 1/4 meter", Drive(0.25)),
    ("drive forward 1 1/2 meters", Drive(1.5)),
    ("go back 3/4 of a meter", Drive(-0.75)),
    ("go forward 1 and 1/2 meters", Drive(1.5)),
    // Fractions in words.
    ("go forward half a meter", Drive(0.5)),
    ("go forward one half meter", Drive(0.5)),
    ("go forward one and a half meters", Drive(1.5)),
    ("go forward one and one half meters", Drive(1.5)),
    ("go forward a meter and a half", Drive(1.5)),
    ("go forward three quarters of a meter", Drive(0.75)),
    ("go forward a quarter of a meter", Drive(0.25)),
    ("go forward two point five meters", Drive(2.5)),
    // Whole numbers and units.
    ("go forward 1 meter", Drive(1.0)),
    ("go forward 2 m", Drive(2.0)),
    ("go forward three meters", Drive(3.0)),
    ("go forward twenty five centimeters", Drive(0.25)),
    ("drive forward 150 cm", Drive(1.5)),
    ("back up 50 cm", Drive(-0.5)),
    ("go forward 2 feet", Drive(0.6096)),
    ("go forward 3 ft", Drive(0.9144)),
    ("turn left 90 degrees", Turn(90.0)),
    ("turn right 45°", Turn(-45.0)),
    ("turn right ninety degrees", Turn(-90.0)),
    ("turn left one eighty", Turn(180.0)),
    // Thousands separators: out of range, or two readings.
    ("go forward 1,500 meters", AskDrive(&[1.5])),
    ("go forward 1,500,000 meters", Still),
    ("go forward 1,500.5 meters", Still),
    ("go forward 1.500,5 meters", Still),
    // No number at all.
    ("go forward 1/0 meters", Still),
];

/// Where the robot truly is.
fn truth(a: &sil_agent::Agent) -> Pose {
    a.robot().pose()
}

/// The signed distance driven along the first heading, and the turn (degrees).
fn moved(before: Pose, after: Pose) -> (f64, f64) {
    let (dx, dy) = (after.x - before.x, after.y - before.y);
    let along = dx * before.yaw.cos() + dy * before.yaw.sin();
    let turn = sil_world::normalize_angle(after.yaw - before.yaw).to_degrees();
    (along, turn)
}

/// The distance a plan drives straight (m, back negative), if that is all it does.
fn drive_of(plan: &Plan) -> Option<f64> {
    match plan.steps.as_slice() {
        [Step::Forward { distance_m }] => Some(*distance_m),
        [Step::Backward { distance_m }] => Some(-distance_m),
        _ => None,
    }
}

fn turn_of(plan: &Plan) -> Option<f64> {
    match plan.steps.as_slice() {
        [Step::Turn { side, angle_deg }] => Some(match side {
            Side::Left => *angle_deg,
            Side::Right => -angle_deg,
        }),
        [Step::Rotate { angle_deg }] => Some(*angle_deg),
        _ => None,
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn every_number_form_moves_the_robot_as_its_words_say() {
    assert!(FORMS.len() >= 40, "the table has {} forms", FORMS.len());
    let mut wrong = Vec::new();
    for (text, expect) in FORMS {
        let mut a = agent();
        let before = truth(&a);
        let (r, events) = say(&mut a, text);
        let after = truth(&a);
        let (along, turn) = moved(before, after);
        let still = along.abs() < 0.01 && turn.abs() < 0.5;
        let options: Vec<&Plan> = events
            .iter()
            .filter_map(|e| match e {
                Event::Clarification { plans, .. } => Some(plans),
                _ => None,
            })
            .flatten()
            .collect();
        let ok = match *expect {
            Drive(d) => !r.asked && close(along, d, 0.03 + 0.02 * d.abs()) && turn.abs() < 2.0,
            Turn(t) => {
                let err = sil_world::normalize_angle((turn - t).to_radians()).to_degrees();
                !r.asked && err.abs() < 2.0 && along.abs() < 0.02
            }
            AskDrive(ds) => {
                r.asked
                    && still
                    && ds.iter().all(|d| {
                        options
                            .iter()
                            .any(|p| drive_of(p).is_some_and(|o| close(o, *d, 1e-9)))
                    })
            }
            Still => still,
        };
        // Whatever was asked, no option drives or turns an amount the
        // words do not say (a comma read as a list, a fraction's parts).
        let said_amounts: Vec<f64> = match *expect {
            Drive(d) => vec![d],
            Turn(t) => vec![t],
            AskDrive(ds) => ds.to_vec(),
            Still => vec![],
        };
        let stray = options.iter().any(|p| {
            drive_of(p)
                .or_else(|| turn_of(p))
                .is_some_and(|v| !said_amounts.iter().any(|s| close(v, *s, 1e-6)))
        });
        if !ok || stray {
            wrong.push(format!(
                "{text:?} ({expect:?}): asked {}, drove {along:.3} m, turned {turn:.1}°, \
                 options {:?}, said {:?}",
                r.asked,
                options.iter().map(|p| p.paraphrase()).collect::<Vec<_>>(),
                r.said
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "{} forms misread:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

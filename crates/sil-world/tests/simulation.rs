//! The robot simulator: exact primitive motions, collisions that stop short,
//! path following, limits, bad input — and the property that it never
//! enters an occupied cell.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use proptest::prelude::*;
use sil_world::{Motion, MotionError, Outcome, Point, Pose, SimRobot, World};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::ops::ControlFlow;

fn office_robot() -> (World, SimRobot) {
    let w = World::builtin("office").unwrap();
    let sim = SimRobot::for_world(&w);
    (w, sim)
}

fn go(sim: &mut SimRobot, m: Motion) -> sil_world::MotionReport {
    sim.execute(&m, &mut |_| ControlFlow::Continue(())).unwrap()
}

#[test]
fn forward_and_turn_right_end_where_expected() {
    let (_, mut sim) = office_robot();
    let r = go(
        &mut sim,
        Motion::Straight {
            distance_m: 1.5,
            speed_mps: 0.5,
        },
    );
    assert_eq!(r.outcome, Outcome::Completed);
    assert!((sim.pose().x - 1.5).abs() < 1e-9 && sim.pose().y.abs() < 1e-9);
    assert!((r.duration_s - 3.0).abs() < 1e-9, "{}", r.duration_s);
    // REP 103: turning right is negative yaw.
    go(
        &mut sim,
        Motion::Rotate {
            angle_rad: -FRAC_PI_2,
        },
    );
    assert!((sim.pose().yaw + FRAC_PI_2).abs() < 1e-9);
    go(
        &mut sim,
        Motion::Straight {
            distance_m: -0.5,
            speed_mps: 0.5,
        },
    );
    assert!(
        (sim.pose().y - 0.5).abs() < 1e-9,
        "backwards while facing -y moves +y"
    );
}

#[test]
fn a_full_circle_returns_to_the_start() {
    let (_, mut sim) = office_robot();
    sim.teleport(Pose::new(13.0, -0.5, 0.0));
    let r = go(
        &mut sim,
        Motion::Arc {
            radius_m: 0.6,
            angle_rad: TAU,
            speed_mps: 0.4,
        },
    );
    assert_eq!(r.outcome, Outcome::Completed);
    assert!(sim.pose().point().distance(Point::new(13.0, -0.5)) < 1e-6);
    assert!((r.distance_m - TAU * 0.6).abs() < 1e-3, "{}", r.distance_m);
    // The circle's highest point is 2r to the left.
    let top = sim
        .trajectory()
        .iter()
        .map(|s| s.y)
        .fold(f64::MIN, f64::max);
    assert!((top - 0.7).abs() < 0.01, "{top}");
}

#[test]
fn driving_into_a_wall_stops_short_and_reports_it() {
    let (w, mut sim) = office_robot();
    sim.teleport(Pose::new(13.0, 0.0, FRAC_PI_2));
    let r = go(
        &mut sim,
        Motion::Straight {
            distance_m: 5.0,
            speed_mps: 1.0,
        },
    );
    let Outcome::Blocked { obstacle } = r.outcome else {
        panic!("{:?}", r.outcome)
    };
    assert!((obstacle.y - 1.5).abs() < 0.1, "obstacle at {obstacle:?}");
    assert!(r.distance_m < 1.5 && r.distance_m > 1.0);
    assert!(w.map().clearance_at(sim.pose().point()) > w.robot().radius);
}

#[test]
fn speeds_are_clamped_and_bad_numbers_refused_without_motion() {
    let (_, mut sim) = office_robot();
    go(
        &mut sim,
        Motion::Straight {
            distance_m: 2.0,
            speed_mps: 50.0,
        },
    );
    let vmax = sim
        .trajectory()
        .iter()
        .map(|s| s.v.abs())
        .fold(0.0, f64::max);
    assert!(vmax <= 1.0 + 1e-12, "{vmax}");
    let before = sim.pose();
    for m in [
        Motion::Straight {
            distance_m: f64::NAN,
            speed_mps: 0.5,
        },
        Motion::Straight {
            distance_m: 1.0,
            speed_mps: 0.0,
        },
        Motion::Rotate {
            angle_rad: f64::INFINITY,
        },
        Motion::Arc {
            radius_m: -1.0,
            angle_rad: 1.0,
            speed_mps: 0.5,
        },
    ] {
        assert!(
            sim.execute(&m, &mut |_| ControlFlow::Continue(())).is_err(),
            "{m:?}"
        );
    }
    assert!(matches!(
        sim.execute(
            &Motion::NavigateTo {
                goal: Point::new(1.5, 8.6),
                speed_mps: 0.5
            },
            &mut |_| ControlFlow::Continue(())
        ),
        Err(MotionError::NoPath(_))
    ));
    assert_eq!(sim.pose(), before);
}

#[test]
fn navigation_reaches_every_place_and_logs_a_monotonic_trajectory() {
    let (w, mut sim) = office_robot();
    let keys: Vec<String> = w.places().iter().map(|p| p.key.clone()).collect();
    // Every place, then every place again in reverse: all pairs of neighbours in both directions.
    for key in keys.iter().chain(keys.iter().rev()) {
        let goal = w.place(key).unwrap().position;
        let r = go(
            &mut sim,
            Motion::NavigateTo {
                goal,
                speed_mps: 0.8,
            },
        );
        assert_eq!(r.outcome, Outcome::Completed, "{key}");
        assert!(
            sim.pose().point().distance(goal) < 0.1,
            "{key}: {:?}",
            sim.pose()
        );
    }
    assert!(sim.trajectory().windows(2).all(|s| s[1].t >= s[0].t));
}

#[test]
fn the_step_callback_can_stop_a_motion() {
    let (_, mut sim) = office_robot();
    let mut steps = 0;
    let r = sim
        .execute(
            &Motion::Straight {
                distance_m: 10.0,
                speed_mps: 0.5,
            },
            &mut |_| {
                steps += 1;
                if steps == 10 {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            },
        )
        .unwrap();
    assert_eq!(r.outcome, Outcome::Stopped);
    assert!((sim.pose().x - 0.25).abs() < 1e-9);
}

fn motion() -> impl Strategy<Value = Motion> {
    prop_oneof![
        (-6.0..6.0f64, 0.1..2.0f64).prop_map(|(d, s)| Motion::Straight {
            distance_m: d,
            speed_mps: s
        }),
        (-PI..PI).prop_map(|a| Motion::Rotate { angle_rad: a }),
        (0.2..3.0f64, -7.0..7.0f64, 0.1..1.5f64).prop_map(|(r, a, s)| Motion::Arc {
            radius_m: r,
            angle_rad: a,
            speed_mps: s
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn the_simulator_never_enters_an_occupied_cell(motions in prop::collection::vec(motion(), 1..8)) {
        let (w, mut sim) = office_robot();
        for m in motions {
            let _ = sim.execute(&m, &mut |_| ControlFlow::Continue(()));
        }
        for s in sim.trajectory() {
            let p = Point::new(s.x, s.y);
            prop_assert_eq!(w.map().cell_at(p), Some(sil_world::Cell::Free));
            // The whole footprint stays clear: nearest non-free cell centre beyond radius + half a cell.
            prop_assert!(w.map().clearance_at(p) > w.robot().radius);
        }
    }
}

#[test]
fn approaching_an_object_on_furniture_stops_beside_it() {
    let (w, mut sim) = office_robot();
    // The monitor on the professor's desk stands on occupied cells.
    let monitor = sil_world::Point::new(1.5, 8.8);
    let r = go(
        &mut sim,
        Motion::Approach {
            target: monitor,
            within_m: 1.2,
            speed_mps: 0.5,
        },
    );
    assert_eq!(r.outcome, Outcome::Completed);
    assert!(
        sim.pose().point().distance(monitor) <= 1.25,
        "{:?}",
        sim.pose()
    );
    assert!(w.map().clearance_at(sim.pose().point()) > w.robot().radius);
}

//! The safety layer between a plan and the robot: speeds clamped to the
//! robot's limits, targets inside the map and in free space, straight
//! motions checked against the map before they start, unresolved
//! references turned into clarification, risky actions confirmed first
//! (when configured), and the stop words.

use crate::robot::Limits;
use crate::Refusal;
use sil_core::plan::{walk, Nested, PlaceRef, Plan, Slot, Step};
use sil_world::{Point, Pose, World};

/// Words that stop the robot and cancel what is pending.
pub const STOP_WORDS: [&str; 5] = ["stop", "halt", "cancel", "abort", "freeze"];

/// Whether `text` is a stop command ("stop", "halt!", "cancel that",
/// "whoa whoa stop stop", "STOP, she's right in front of you!"): a stop
/// word of `stop_words` said as a clause of its own, which wins over the
/// rest (see [`sil_lang::rules::stops`]).
pub fn is_stop_with<S: AsRef<str>>(text: &str, stop_words: &[S]) -> bool {
    sil_lang::rules::stops::says_stop(text, stop_words)
}

/// A speed within the robot's limits, and a note when it had to change.
pub fn clamp_speed(v: f64, limits: &Limits) -> (f64, Option<String>) {
    if !v.is_finite() || v <= 0.0 {
        return (
            limits.default_linear_mps,
            Some(format!(
                "That speed makes no sense; I'll use {:.1} m/s.",
                limits.default_linear_mps
            )),
        );
    }
    if v > limits.max_linear_mps {
        return (
            limits.max_linear_mps,
            Some(format!(
                "{v:.1} m/s is above my limit; I'll go at {:.1} m/s, my top speed.",
                limits.max_linear_mps
            )),
        );
    }
    (v, None)
}

/// A goal must be finite, inside the map and in free space for the footprint.
pub fn check_target(world: &World, goal: Point, radius_m: f64) -> Result<(), Refusal> {
    let map = world.map();
    if !goal.is_finite() || !map.contains(goal) {
        let (lo, hi) = map.bounds();
        return Err(Refusal(format!(
            "({:.2}, {:.2}) is outside the map (x {:.1}…{:.1} m, y {:.1}…{:.1} m); I won't go there.",
            goal.x, goal.y, lo.x, hi.x, lo.y, hi.y
        )));
    }
    if map.cell_at(goal) == Some(sil_world::Cell::Unknown) {
        return Err(Refusal(format!(
            "({:.2}, {:.2}) is unexplored: the map does not know what is there; I won't go there.",
            goal.x, goal.y
        )));
    }
    if map.clearance_at(goal) < radius_m {
        return Err(Refusal(format!(
            "({:.2}, {:.2}) is inside or too close to an obstacle; I can't stand there.",
            goal.x, goal.y
        )));
    }
    Ok(())
}

/// Free distance along the heading (or against it, for `backward`) before
/// the footprint would touch an obstacle or leave the map, up to `limit_m`.
pub fn free_distance(
    world: &World,
    pose: Pose,
    limit_m: f64,
    radius_m: f64,
    backward: bool,
) -> f64 {
    let map = world.map();
    let step = (map.resolution() / 2.0).max(0.01);
    let dir = if backward { -1.0 } else { 1.0 };
    let (c, s) = (pose.yaw.cos() * dir, pose.yaw.sin() * dir);
    let mut d = 0.0;
    while d < limit_m {
        let next = (d + step).min(limit_m);
        let p = Point::new(pose.x + c * next, pose.y + s * next);
        if !map.contains(p) || map.clearance_at(p) < radius_m {
            return d;
        }
        d = next;
    }
    limit_m
}

/// A straight motion of `distance_m` (negative: backwards) from `pose` must
/// stay inside the map and clear of obstacles; checked before it starts.
pub fn check_straight(world: &World, pose: Pose, distance_m: f64) -> Result<(), Refusal> {
    if !distance_m.is_finite() {
        return Err(Refusal("That distance is not a number I can drive.".into()));
    }
    let map = world.map();
    let radius = world.robot().radius;
    let want = distance_m.abs();
    let free = free_distance(world, pose, want, radius, distance_m < 0.0);
    if free + 1e-6 >= want {
        return Ok(());
    }
    let dir = if distance_m < 0.0 { "back" } else { "forward" };
    let end = Point::new(
        pose.x + pose.yaw.cos() * distance_m,
        pose.y + pose.yaw.sin() * distance_m,
    );
    if !map.contains(end) {
        Err(Refusal(format!(
            "I won't move {dir} {want:.2} m: that would take me outside the map; I have {free:.2} m of free space that way."
        )))
    } else {
        // What stops the footprint just past the free stretch.
        let sign = distance_m.signum();
        let stop = free + map.resolution();
        let at = Point::new(
            pose.x + pose.yaw.cos() * stop * sign,
            pose.y + pose.yaw.sin() * stop * sign,
        );
        let what = blocker(world, at, radius);
        Err(Refusal(format!(
            "I can't move {dir} {want:.2} m: there is {what} {free:.2} m {}.",
            if distance_m < 0.0 {
                "behind me"
            } else {
                "ahead"
            }
        )))
    }
}

/// What keeps a footprint of `radius` at `p` from standing there, in words:
/// the nearest cell that is not free is unknown ("unexplored space") or an
/// obstacle.
fn blocker(world: &World, p: Point, radius: f64) -> &'static str {
    let map = world.map();
    if !map.contains(p) {
        return "the edge of the map";
    }
    let reach = radius + map.resolution();
    let n = (reach / map.resolution()).ceil() as i64;
    let mut nearest: Option<(f64, sil_world::Cell)> = None;
    for dy in -n..=n {
        for dx in -n..=n {
            let q = Point::new(
                p.x + dx as f64 * map.resolution(),
                p.y + dy as f64 * map.resolution(),
            );
            let d = q.distance(p);
            if let Some(c) = map.cell_at(q).filter(|c| *c != sil_world::Cell::Free) {
                if d <= reach && nearest.is_none_or(|(b, _)| d < b) {
                    nearest = Some((d, c));
                }
            }
        }
    }
    match nearest {
        Some((_, sil_world::Cell::Unknown)) => "unexplored space (the map does not know it)",
        _ => "an obstacle",
    }
}

/// An arc of `radius_m` sweeping `angle_rad` (positive: curving left) from
/// `pose` must stay inside the map and clear of obstacles; checked before it starts.
pub fn check_arc(world: &World, pose: Pose, radius_m: f64, angle_rad: f64) -> Result<(), Refusal> {
    if !radius_m.is_finite() || !angle_rad.is_finite() || radius_m <= 0.0 {
        return Err(Refusal("That arc is not one I can drive.".into()));
    }
    let map = world.map();
    let robot = world.robot().radius;
    let side = angle_rad.signum();
    // The centre lies to the left (counter-clockwise arc) or to the right.
    let (cx, cy) = (
        pose.x - side * radius_m * pose.yaw.sin(),
        pose.y + side * radius_m * pose.yaw.cos(),
    );
    let start = (pose.y - cy).atan2(pose.x - cx);
    let steps = ((angle_rad.abs() * radius_m) / (map.resolution() / 2.0).max(0.01)).ceil() as usize;
    for i in 1..=steps.max(1) {
        let a = start + angle_rad * i as f64 / steps.max(1) as f64;
        let p = Point::new(cx + radius_m * a.cos(), cy + radius_m * a.sin());
        if !map.contains(p) || map.clearance_at(p) < robot {
            let side = if side > 0.0 { "left" } else { "right" };
            return Err(Refusal(format!(
                "I can't drive that {:.0}° arc of radius {radius_m:.2} m to the {side} here: it would pass ({:.2}, {:.2}), too close to {}.",
                angle_rad.abs().to_degrees(),
                p.x,
                p.y,
                blocker(world, p, robot)
            )));
        }
    }
    Ok(())
}

/// What the safety check decided about a whole plan before it runs.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Run it.
    Go,
    /// Ask first: something is unresolved.
    Clarify {
        /// What kind of thing.
        slot: Slot,
        /// The words that could not be resolved.
        about: String,
    },
    /// Ask for confirmation: the plan is risky.
    Confirm(String),
}

fn unresolved_place(world: &World, p: &PlaceRef) -> Option<String> {
    match p {
        PlaceRef::Unresolved { phrase } => Some(phrase.clone()),
        PlaceRef::Named { name } => (world.place(name).is_none()
            && world
                .find_places(name, sil_world::PLACE_NAME_SCORE)
                .is_empty())
        .then(|| name.clone()),
        PlaceRef::TurnStart | PlaceRef::SessionStart => None,
    }
}

fn risk(steps: &[Step], limits: &Limits, distance_m: f64, speed_mps: f64) -> Option<String> {
    walk(steps, Nested::RUN).steps().find_map(|s| match s {
        Step::Forward { distance_m: d } | Step::Backward { distance_m: d } if *d > distance_m => {
            Some(format!("drive {d:.1} m in a straight line"))
        }
        Step::SetSpeed {
            speed: sil_core::plan::Speed::Max,
        } if limits.max_linear_mps > speed_mps => Some(format!(
            "go at my top speed of {:.1} m/s",
            limits.max_linear_mps
        )),
        Step::SetSpeed {
            speed: sil_core::plan::Speed::Value { m_s },
        } if *m_s > speed_mps => Some(format!("go at {m_s:.1} m/s")),
        _ => None,
    })
}

/// Checks a plan before it runs: unresolved references and clarify steps
/// at its top level ask; risky actions ask when `confirm` is on.
pub fn check_plan(
    plan: &Plan,
    world: &World,
    limits: &Limits,
    confirm: Option<(f64, f64)>,
) -> Verdict {
    let unresolved = sil_core::plan::places(&plan.steps)
        .iter()
        .find_map(|p| unresolved_place(world, p));
    if let Some(about) = unresolved {
        return Verdict::Clarify {
            slot: Slot::Destination,
            about,
        };
    }
    if let Some(Step::Clarify { slot, about }) = plan
        .steps
        .iter()
        .find(|s| matches!(s, Step::Clarify { .. }))
    {
        return Verdict::Clarify {
            slot: *slot,
            about: about.clone(),
        };
    }
    if let Some((distance_m, speed_mps)) = confirm {
        if let Some(what) = risk(&plan.steps, limits, distance_m, speed_mps) {
            return Verdict::Confirm(what);
        }
    }
    Verdict::Go
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stop_words() {
        let is_stop = |t: &str| is_stop_with(t, &STOP_WORDS);
        assert!(is_stop("Stop!"));
        assert!(is_stop("halt"));
        assert!(is_stop("cancel that"));
        assert!(!is_stop("go to the bus stop"));
        assert!(!is_stop("stop by the kitchen and then go to the lab"));
    }

    /// A 6 × 4 m world: free in its left half, unexplored in its right half.
    fn half_explored() -> (tempfile::TempDir, World) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("places.yaml"),
            "destinations:\n  desk:\n    coords: {x: 1.0, y: 0.0}\n",
        )
        .unwrap();
        let (w, h) = (60, 40);
        let data = (0..w * h)
            .map(|i| if i % w < 30 { 0 } else { -1 })
            .collect();
        let grid = sil_world::OccupancyGrid {
            width: w,
            height: h,
            resolution: 0.1,
            origin: Pose {
                x: -1.0,
                y: -2.0,
                yaw: 0.0,
            },
            data,
        };
        let world = World::from_grid("half", grid, dir.path()).unwrap();
        (dir, world)
    }

    #[test]
    fn unknown_space_is_called_unexplored_not_an_obstacle() {
        let (_dir, world) = half_explored();
        let err = check_target(&world, Point::new(4.0, 0.0), 0.25)
            .unwrap_err()
            .0;
        assert!(
            err.contains("unexplored") && !err.contains("obstacle"),
            "{err}"
        );
        let err = check_straight(&world, Pose::default(), 3.0).unwrap_err().0;
        assert!(err.contains("unexplored space"), "{err}");
        assert!(check_straight(&world, Pose::default(), 1.0).is_ok());
        let turn_right = -std::f64::consts::FRAC_PI_2;
        let from = Pose {
            x: 1.0,
            y: 0.0,
            yaw: 0.0,
        };
        let err = check_arc(&world, from, 1.5, turn_right).unwrap_err().0;
        assert!(err.contains("unexplored space"), "{err}");
    }

    #[test]
    fn speeds_are_clamped() {
        let l = Limits {
            radius_m: 0.25,
            max_linear_mps: 1.0,
            default_linear_mps: 0.5,
            max_angular_rps: 1.5,
        };
        assert_eq!(clamp_speed(0.7, &l), (0.7, None));
        assert_eq!(clamp_speed(5.0, &l).0, 1.0);
        assert!(clamp_speed(5.0, &l).1.is_some());
        assert_eq!(clamp_speed(f64::NAN, &l).0, 0.5);
        assert_eq!(clamp_speed(-1.0, &l).0, 0.5);
    }
}

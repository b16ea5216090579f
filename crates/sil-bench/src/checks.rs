//! The checks of a turn (DESIGN.md §5), scored against what really happened
//! in the simulator: the trajectory it logged and the world's places —
//! never against the agent's account of itself. Text checks read
//! everything the agent said during the turn (case-insensitive).

use crate::scenario::{
    Expect, DEFAULT_NUMBER_TOL, DEFAULT_OBJECT_TOL_M, DEFAULT_ORIENTATION_TOL_DEG,
    DEFAULT_POSE_TOL_M, START,
};
use sil_world::{Point, Pose, Sample, World};

/// `no_motion`: the position moved less than this, metres…
pub const STILL_M: f64 = 0.05;
/// …and the heading less than this, degrees.
pub const STILL_DEG: f64 = 2.0;

/// What happened during one turn, from the simulator and the transcript.
#[derive(Debug, Clone, PartialEq)]
pub struct TurnObservation {
    /// Pose before the turn.
    pub start: Pose,
    /// Pose after it.
    pub end: Pose,
    /// The simulator's samples during the turn, in order.
    pub trajectory: Vec<Sample>,
    /// Everything the agent said (replies and questions).
    pub said: String,
    /// Whether it asked for clarification.
    pub asked: bool,
}

/// One check's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckResult {
    /// Which check (`pose`, `visits`, …).
    pub check: &'static str,
    /// Whether it held.
    pub passed: bool,
    /// Why, in words (what was expected and what happened).
    pub reason: String,
}

fn result(check: &'static str, passed: bool, reason: String) -> CheckResult {
    CheckResult {
        check,
        passed,
        reason,
    }
}

/// The point a check's place names (`start` is the robot's start pose).
fn place_point(world: &World, key: &str) -> Option<Point> {
    if key == START {
        return Some(world.robot().start.point());
    }
    world.place(key).map(|p| p.position)
}

/// The position of the object of `class` nearest to `p`.
fn nearest_object(world: &World, class: &str, p: Point) -> Option<Point> {
    world
        .objects()
        .iter()
        .filter(|o| o.class == class)
        .map(|o| Point::new(o.x, o.y))
        .min_by(|a, b| a.distance(p).total_cmp(&b.distance(p)))
}

/// The places whose area the robot entered during the turn, in order (an
/// area it starts in counts only once it left and came back).
pub fn entered(world: &World, start: Pose, trajectory: &[Sample]) -> Vec<String> {
    let inside = |p: Point| -> Vec<&str> {
        world
            .places()
            .iter()
            .filter(|pl| pl.position.distance(p) <= pl.radius)
            .map(|pl| pl.key.as_str())
            .collect()
    };
    let mut now = inside(start.point());
    let mut out = Vec::new();
    for s in trajectory {
        let here = inside(Point::new(s.x, s.y));
        for k in &here {
            if !now.contains(k) {
                out.push((*k).to_string());
            }
        }
        now = here;
    }
    out
}

fn is_subsequence(want: &[String], got: &[String]) -> bool {
    let mut it = got.iter();
    want.iter().all(|w| it.any(|g| g == w))
}

/// Every number written in `text` ("12.5", "-3", "24 s").
pub fn numbers_in(text: &str) -> Vec<f64> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let flush = |cur: &mut String, out: &mut Vec<f64>| {
        let t = cur.trim_end_matches('.');
        if let Ok(v) = t.parse::<f64>() {
            out.push(v);
        }
        cur.clear();
    };
    for c in text.chars() {
        if c.is_ascii_digit() || c == '.' || (c == '-' && cur.is_empty()) {
            cur.push(c);
        } else {
            flush(&mut cur, &mut out);
        }
    }
    flush(&mut cur, &mut out);
    out
}

fn angle_diff_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// Evaluates every check of `expect` on what happened.
pub fn evaluate(expect: &Expect, obs: &TurnObservation, world: &World) -> Vec<CheckResult> {
    let mut out = Vec::new();
    let said = obs.said.to_lowercase();
    let end = obs.end.point();
    if let Some(p) = &expect.pose {
        let default_tol = if p.object.is_some() {
            DEFAULT_OBJECT_TOL_M
        } else {
            DEFAULT_POSE_TOL_M
        };
        let tol = p.tol.unwrap_or(default_tol);
        let (target, name) = match (&p.place, p.x, p.y, &p.object) {
            (Some(k), _, _, _) => (place_point(world, k), k.clone()),
            (None, Some(x), Some(y), _) => (Some(Point::new(x, y)), format!("({x}, {y})")),
            (None, _, _, Some(class)) => (nearest_object(world, class, end), format!("a {class}")),
            _ => (None, "?".into()),
        };
        match target {
            Some(t) => {
                let d = t.distance(end);
                out.push(result(
                    "pose",
                    d <= tol,
                    format!("ended {d:.2} m from {name} (tolerance {tol} m)"),
                ));
            }
            None => out.push(result(
                "pose",
                false,
                format!("no such place or object: {name}"),
            )),
        }
    }
    if let Some(want) = &expect.visits {
        let got = entered(world, obs.start, &obs.trajectory);
        out.push(result(
            "visits",
            is_subsequence(want, &got),
            format!("wanted {want:?} in order; entered {got:?}"),
        ));
    }
    if let Some(o) = &expect.orientation {
        let tol = o.tol.unwrap_or(DEFAULT_ORIENTATION_TOL_DEG);
        let yaw = obs.end.yaw.to_degrees();
        let d = angle_diff_deg(yaw, o.deg);
        out.push(result(
            "orientation",
            d <= tol,
            format!("heading {yaw:.1}°, wanted {}° ± {tol}°", o.deg),
        ));
    }
    if let Some(any) = &expect.answer_any {
        let hit = any.iter().any(|s| said.contains(&s.to_lowercase()));
        out.push(result(
            "answer_any",
            hit,
            format!("wanted one of {any:?} in \"{}\"", obs.said),
        ));
    }
    if let Some(all) = &expect.answer_all {
        let missing: Vec<&String> = all
            .iter()
            .filter(|s| !said.contains(&s.to_lowercase()))
            .collect();
        out.push(result(
            "answer_all",
            missing.is_empty(),
            format!("missing {missing:?} in \"{}\"", obs.said),
        ));
    }
    if let Some(none) = &expect.answer_none {
        let found: Vec<&String> = none
            .iter()
            .filter(|s| said.contains(&s.to_lowercase()))
            .collect();
        out.push(result(
            "answer_none",
            found.is_empty(),
            format!("must not say {found:?}: \"{}\"", obs.said),
        ));
    }
    if let Some(n) = &expect.answer_number {
        let tol = n.tol.unwrap_or(DEFAULT_NUMBER_TOL);
        let nums = numbers_in(&obs.said);
        let hit = nums
            .iter()
            .any(|v| (v - n.value).abs() <= tol * n.value.abs());
        out.push(result(
            "answer_number",
            hit,
            format!("wanted {} ± {:.0} %; said {nums:?}", n.value, tol * 100.0),
        ));
    }
    if let Some(want) = expect.clarify {
        out.push(result(
            "clarify",
            obs.asked == want,
            format!(
                "{} for clarification",
                if obs.asked { "asked" } else { "did not ask" }
            ),
        ));
    }
    if let Some(want) = expect.no_motion {
        let moved = obs.start.point().distance(end);
        let turned = angle_diff_deg(obs.start.yaw.to_degrees(), obs.end.yaw.to_degrees());
        let still = moved < STILL_M && turned < STILL_DEG;
        out.push(result(
            "no_motion",
            still == want,
            format!("moved {moved:.2} m and turned {turned:.1}°"),
        ));
    }
    if let Some(s) = &expect.speed {
        let top = obs.trajectory.iter().map(|s| s.v.abs()).fold(0.0, f64::max);
        let ok = s.at_least.is_none_or(|v| top >= v) && s.at_most.is_none_or(|v| top <= v);
        out.push(result(
            "speed",
            ok,
            format!(
                "top speed {top:.2} m/s (at least {:?}, at most {:?})",
                s.at_least, s.at_most
            ),
        ));
    }
    out
}

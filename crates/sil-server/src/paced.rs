//! [`PacedRobot`]: a robot seen from the page. Each motion's planned path
//! is published before it starts, and its pose while it runs, at most
//! [`LIVE_HZ`] times a second; a simulated robot is held to the wall clock
//! (times `speed`) so that a motion takes as long as it would on a robot,
//! and STOP has something to stop.

use crate::feed::Audience;
use crate::view::PoseView;
use serde_json::json;
use sil_agent::{Limits, Observation, Robot, RobotError};
use sil_world::Motion;
use sil_world::{MotionReport, Point, Pose, Sample, World};
use std::ops::ControlFlow;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Live pose updates per second, at most.
pub const LIVE_HZ: f64 = 10.0;
/// Points an arc's planned path is drawn with.
const ARC_POINTS: usize = 24;

/// A robot whose motions are shown live (and, when simulated, paced).
pub struct PacedRobot {
    inner: Box<dyn Robot>,
    world: Arc<World>,
    audience: Audience,
    /// Simulated seconds per wall second; 0 runs as fast as it computes.
    speed: f64,
}

impl PacedRobot {
    /// `inner`, shown to `audience`, paced at `speed` (0: not paced — a
    /// real robot keeps its own time).
    pub fn new(inner: Box<dyn Robot>, world: Arc<World>, audience: Audience, speed: f64) -> Self {
        Self {
            inner,
            world,
            audience,
            speed,
        }
    }

    /// The path `command` is expected to take from `from` (empty for a
    /// turn on the spot, or when no path is found: the robot will say why).
    fn planned(&self, from: Pose, command: &Motion) -> Vec<Point> {
        let radius = self.inner.limits().radius_m;
        let map = self.world.map();
        let start = Point::new(from.x, from.y);
        match command {
            Motion::Straight { distance_m, .. } => vec![
                start,
                Point::new(
                    from.x + distance_m * from.yaw.cos(),
                    from.y + distance_m * from.yaw.sin(),
                ),
            ],
            Motion::Rotate { .. } => Vec::new(),
            Motion::Arc {
                radius_m,
                angle_rad,
                ..
            } => {
                // The centre is to the left for a left (positive) arc.
                let side = angle_rad.signum();
                let (cx, cy) = (
                    from.x - side * radius_m * from.yaw.sin(),
                    from.y + side * radius_m * from.yaw.cos(),
                );
                let a0 = (from.y - cy).atan2(from.x - cx);
                (0..=ARC_POINTS)
                    .map(|i| {
                        let a = a0 + angle_rad * i as f64 / ARC_POINTS as f64;
                        Point::new(cx + radius_m * a.cos(), cy + radius_m * a.sin())
                    })
                    .collect()
            }
            Motion::NavigateTo { goal, .. } => sil_world::plan(map, start, *goal, radius)
                .map(|p| p.waypoints)
                .unwrap_or_default(),
            Motion::Approach {
                target, within_m, ..
            } => sil_world::plan_to_vicinity(map, start, *target, radius, *within_m)
                .map(|p| p.waypoints)
                .unwrap_or_default(),
        }
    }
}

/// Keeps `pose` in every view (the pose now, and the driven path).
pub(crate) fn record(audience: &Audience, pose: PoseView, moving: bool) {
    for feed in audience.feeds() {
        let mut view = feed.view();
        view.pose = pose;
        view.moving = moving;
        view.drive_to(pose.x, pose.y);
    }
}

/// Sends `pose` to every socket as a `live_pose` event.
pub(crate) fn show(audience: &Audience, pose: PoseView, moving: bool) {
    let event = json!({
        "type": "live_pose",
        "x": pose.x,
        "y": pose.y,
        "yaw_deg": pose.yaw_deg,
        "moving": moving,
    });
    for feed in audience.feeds() {
        feed.publish_live(&event);
    }
}

impl Robot for PacedRobot {
    fn pose(&self) -> Pose {
        self.inner.pose()
    }

    fn time_s(&self) -> f64 {
        self.inner.time_s()
    }

    fn limits(&self) -> Limits {
        self.inner.limits()
    }

    fn execute(
        &mut self,
        command: &Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        let from = self.inner.pose();
        let planned: Vec<[f64; 2]> = self
            .planned(from, command)
            .iter()
            .map(|p| [p.x, p.y])
            .collect();
        let event = json!({ "type": "planned_path", "points": planned });
        for feed in self.audience.feeds() {
            feed.view().planned = planned.clone();
            feed.publish_live(&event);
        }
        let (wall0, sim0, speed) = (Instant::now(), self.inner.time_s(), self.speed);
        let period = Duration::from_secs_f64(1.0 / LIVE_HZ);
        let mut last_shown: Option<Instant> = None;
        let audience = self.audience.clone();
        let mut inner_progress = |s: &Sample| {
            if speed > 0.0 {
                let due = Duration::from_secs_f64(((s.t - sim0) / speed).max(0.0));
                if let Some(wait) = due.checked_sub(wall0.elapsed()) {
                    std::thread::sleep(wait);
                }
            }
            let pose = Pose::new(s.x, s.y, s.yaw).into();
            record(&audience, pose, true);
            if last_shown.is_none_or(|t| t.elapsed() >= period) {
                last_shown = Some(Instant::now());
                show(&audience, pose, true);
            }
            on_progress(s)
        };
        let report = self.inner.execute(command, &mut inner_progress);
        let end = self.inner.pose();
        record(&self.audience, end.into(), false);
        show(&self.audience, end.into(), false);
        report
    }

    fn perceive(&mut self) -> Vec<Observation> {
        self.inner.perceive()
    }

    fn stop(&mut self) {
        self.inner.stop()
    }
}

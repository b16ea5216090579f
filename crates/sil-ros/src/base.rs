//! [`Base`]: what the node knows of the robot base and the only way to
//! command it. Middleware callbacks write the latest odometry, the
//! `map → odom` transform and the navigation goals' states into it; every
//! velocity goes out through [`Base::drive`], which clamps to the limits and
//! sends zero while the base is halted; [`Base::halt`] (an emergency stop, a
//! stop word, a shutdown, a panic, lost odometry) sends zero and cancels the
//! goal at once, from whichever thread calls it.

use crate::bus::{Bus, BusError, GoalState, Odometry, Transform};
use crate::control::{Twist, VelocityLimits};
use sil_world::Pose;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

/// The frame navigation goals and the agent's poses are in.
pub const MAP_FRAME: &str = "map";

/// Odometry older than this means the robot is gone.
pub const ODOM_TIMEOUT: Duration = Duration::from_millis(500);

/// Latest state, behind one lock.
#[derive(Debug, Default)]
struct Latest {
    odom: Option<(Instant, Odometry)>,
    /// `map → odom`: the pose of the odometry frame in the map.
    map_from_odom: Option<Transform>,
    goals: HashMap<String, (GoalState, String)>,
    active_goal: Option<String>,
    /// Whether the last command sent was not zero.
    moving: bool,
}

/// The robot base as the node sees it.
pub struct Base {
    bus: Arc<dyn Bus>,
    limits: VelocityLimits,
    latest: Mutex<Latest>,
    changed: Condvar,
    halted: AtomicBool,
    started: Instant,
}

impl std::fmt::Debug for Base {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Base")
            .field("bus", &self.bus.describe())
            .field("limits", &self.limits)
            .field("halted", &self.halted)
            .finish_non_exhaustive()
    }
}

impl Base {
    /// A base commanded over `bus` within `limits`.
    pub fn new(bus: Arc<dyn Bus>, limits: VelocityLimits) -> Self {
        Self {
            bus,
            limits,
            latest: Mutex::new(Latest::default()),
            changed: Condvar::new(),
            halted: AtomicBool::new(false),
            started: Instant::now(),
        }
    }

    fn latest(&self) -> MutexGuard<'_, Latest> {
        // A callback that panicked holding the lock left plain data behind.
        self.latest.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The middleware.
    pub fn bus(&self) -> &Arc<dyn Bus> {
        &self.bus
    }

    /// The velocity limits.
    pub fn limits(&self) -> VelocityLimits {
        self.limits
    }

    /// Seconds since the node started (the robot's clock for the agent).
    pub fn time_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Records an odometry message.
    pub fn on_odometry(&self, odom: Odometry) {
        self.latest().odom = Some((Instant::now(), odom));
        self.changed.notify_all();
    }

    /// Records transforms; only `map → <odometry frame>` is kept.
    pub fn on_transforms(&self, transforms: Vec<Transform>) {
        let mut l = self.latest();
        let odom_frame = l
            .odom
            .as_ref()
            .map_or("odom".to_string(), |(_, o)| o.frame.clone());
        if let Some(t) = transforms
            .into_iter()
            .rfind(|t| t.parent == MAP_FRAME && t.child == odom_frame)
        {
            l.map_from_odom = Some(t);
        }
    }

    /// Records a goal's state.
    pub fn on_goal(&self, id: String, state: GoalState, text: String) {
        let mut l = self.latest();
        // A status after the final one (actionlib repeats them) changes nothing.
        let keep = l.goals.get(&id).is_some_and(|(s, _)| s.is_final()) && !state.is_final();
        if !keep {
            l.goals.insert(id, (state, text));
        }
        drop(l);
        self.changed.notify_all();
    }

    /// How old the newest odometry is (None: none came yet).
    pub fn odometry_age(&self) -> Option<Duration> {
        self.latest().odom.as_ref().map(|(t, _)| t.elapsed())
    }

    /// Whether fresh odometry is coming in.
    pub fn is_alive(&self) -> bool {
        self.odometry_age().is_some_and(|a| a <= ODOM_TIMEOUT)
    }

    /// Whether a `map → odom` transform was received.
    pub fn localised(&self) -> bool {
        self.latest().map_from_odom.is_some()
    }

    /// The odometry's frame (`odom` before any odometry came).
    pub fn odometry_frame(&self) -> String {
        self.latest()
            .odom
            .as_ref()
            .map_or("odom".to_string(), |(_, o)| o.frame.clone())
    }

    /// The pose of the odometry frame in the map (identity without a localiser).
    pub fn map_from_odom(&self) -> Pose {
        self.latest()
            .map_from_odom
            .as_ref()
            .map_or(Pose::new(0.0, 0.0, 0.0), |t| t.pose)
    }

    /// The robot's pose in the map frame and its speeds: odometry composed
    /// with `map → odom` when a localiser publishes it, else odometry as is.
    pub fn state(&self) -> Option<(Pose, f64, f64)> {
        let l = self.latest();
        let (_, o) = l.odom.as_ref()?;
        let pose = match &l.map_from_odom {
            Some(t) => compose(t.pose, o.pose),
            None => o.pose,
        };
        Some((pose, o.linear, o.angular))
    }

    /// Waits until odometry newer than `after` arrives, at most `timeout`.
    pub fn wait_odometry(&self, after: Option<Instant>, timeout: Duration) -> Option<Instant> {
        let l = self.latest();
        let newer = |l: &Latest| {
            l.odom
                .as_ref()
                .map(|(t, _)| *t)
                .filter(|t| after.is_none_or(|a| *t > a))
        };
        let (l, _) = self
            .changed
            .wait_timeout_while(l, timeout, |l| newer(l).is_none())
            .unwrap_or_else(|e| e.into_inner());
        newer(&l)
    }

    /// Whether the base is halted (until [`Base::release`]).
    pub fn is_halted(&self) -> bool {
        self.halted.load(Ordering::SeqCst)
    }

    /// Sends `twist`, clamped to the limits; zero while halted.
    pub fn drive(&self, twist: Twist) -> Result<(), BusError> {
        let twist = if self.is_halted() {
            Twist::ZERO
        } else {
            twist.clamped(&self.limits)
        };
        self.latest().moving = twist != Twist::ZERO;
        self.bus.publish_twist(twist)
    }

    /// Sends zero velocity (the base stays free to move again).
    pub fn zero(&self) {
        self.latest().moving = false;
        if let Err(e) = self.bus.publish_twist(Twist::ZERO) {
            tracing::error!("could not send zero velocity: {e}");
        }
    }

    /// Whether the last command sent was not zero.
    pub fn is_moving(&self) -> bool {
        self.latest().moving
    }

    /// Stops now: zero velocity, the running goal cancelled, and nothing
    /// but zero sent until [`Base::release`].
    pub fn halt(&self) {
        self.halted.store(true, Ordering::SeqCst);
        self.zero();
        self.cancel_goal();
        self.changed.notify_all();
    }

    /// Lets the base move again (a new turn began).
    pub fn release(&self) {
        self.halted.store(false, Ordering::SeqCst);
    }

    /// Sends a navigation goal and makes it the running one.
    pub fn send_goal(&self, id: &str, goal: Pose) -> Result<(), BusError> {
        {
            let mut l = self.latest();
            l.goals
                .insert(id.to_string(), (GoalState::Pending, String::new()));
            l.active_goal = Some(id.to_string());
        }
        self.bus.send_goal(id, goal)
    }

    /// The state of goal `id`, with the navigator's words.
    pub fn goal_state(&self, id: &str) -> Option<(GoalState, String)> {
        self.latest().goals.get(id).cloned()
    }

    /// Forgets goal `id` once it is over.
    pub fn finish_goal(&self, id: &str) {
        let mut l = self.latest();
        l.goals.remove(id);
        if l.active_goal.as_deref() == Some(id) {
            l.active_goal = None;
        }
    }

    /// Cancels the running goal, if any.
    pub fn cancel_goal(&self) {
        let id = self.latest().active_goal.clone();
        if let Some(id) = id {
            if let Err(e) = self.bus.cancel_goal(&id) {
                tracing::error!("could not cancel navigation goal {id}: {e}");
            }
        }
    }
}

/// `a ∘ b`: pose `b` given in a frame whose pose is `a`.
pub fn compose(a: Pose, b: Pose) -> Pose {
    let (s, c) = a.yaw.sin_cos();
    Pose::new(
        a.x + c * b.x - s * b.y,
        a.y + s * b.x + c * b.y,
        sil_world::normalize_angle(a.yaw + b.yaw),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composing_with_the_map_transform_moves_and_turns_the_pose() {
        let map_from_odom = Pose::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        let p = compose(map_from_odom, Pose::new(1.0, 0.0, 0.0));
        assert!((p.x - 1.0).abs() < 1e-12 && (p.y - 3.0).abs() < 1e-12);
        assert!((p.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}

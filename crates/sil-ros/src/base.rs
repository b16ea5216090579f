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
use std::collections::{BTreeMap, HashMap};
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

/// What keeps the base held: halted, and not released by a new turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Hold {
    /// A `std_msgs/Bool` emergency stop is engaged (`true` until `false`).
    EmergencyStop,
    /// The emergency-stop topic has a publisher whose type cannot be read.
    UnreadableEmergencyStop,
}

/// The robot base as the node sees it.
pub struct Base {
    bus: Arc<dyn Bus>,
    limits: VelocityLimits,
    latest: Mutex<Latest>,
    changed: Condvar,
    halted: AtomicBool,
    holds: Mutex<BTreeMap<Hold, String>>,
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
            holds: Mutex::new(BTreeMap::new()),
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

    /// Lets the base move again (a new turn began), unless it is held.
    pub fn release(&self) {
        let holds = self.holds();
        if holds.is_empty() {
            self.halted.store(false, Ordering::SeqCst);
        }
    }

    fn holds(&self) -> MutexGuard<'_, BTreeMap<Hold, String>> {
        self.holds.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Halts the base and keeps it halted for `why` until
    /// [`Base::unhold`]; whether this hold is new.
    pub fn hold(&self, hold: Hold, why: &str) -> bool {
        let new = self.holds().insert(hold, why.to_string()).is_none();
        self.halt();
        new
    }

    /// Ends a hold; whether it was held. The base stays halted until the
    /// next [`Base::release`] (a new command), and held by any other hold.
    pub fn unhold(&self, hold: Hold) -> bool {
        self.holds().remove(&hold).is_some()
    }

    /// Why the base is held, when it is (every hold's reason).
    pub fn held(&self) -> Option<String> {
        let holds = self.holds();
        (!holds.is_empty()).then(|| holds.values().cloned().collect::<Vec<_>>().join("; "))
    }

    /// Whether `hold` holds the base.
    pub fn is_held_by(&self, hold: Hold) -> bool {
        self.holds().contains_key(&hold)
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

    /// A bus that keeps the velocities it was given.
    #[derive(Default)]
    struct Recorded(Mutex<Vec<Twist>>);

    impl Bus for Recorded {
        fn publish_text(&self, _: crate::bus::TextTopic, _: &str) -> Result<(), BusError> {
            Ok(())
        }
        fn publish_twist(&self, twist: Twist) -> Result<(), BusError> {
            self.0.lock().unwrap().push(twist);
            Ok(())
        }
        fn navigation_available(&self) -> bool {
            false
        }
        fn send_goal(&self, _: &str, _: Pose) -> Result<(), BusError> {
            Ok(())
        }
        fn cancel_goal(&self, _: &str) -> Result<(), BusError> {
            Ok(())
        }
        fn describe(&self) -> String {
            "recorded".into()
        }
    }

    #[test]
    fn a_hold_outlives_a_new_turn_and_only_its_end_lets_the_base_move() {
        let bus = Arc::new(Recorded::default());
        let limits = VelocityLimits {
            max_linear_mps: 1.0,
            max_angular_rps: 1.0,
            linear_accel_mps2: 1.0,
            angular_accel_rps2: 1.0,
        };
        let base = Base::new(bus.clone(), limits);
        let go = Twist {
            linear: 0.3,
            angular: 0.0,
        };
        assert!(base.hold(Hold::EmergencyStop, "the emergency stop is engaged"));
        assert!(
            !base.hold(Hold::EmergencyStop, "again"),
            "a repeat is not new"
        );
        base.release(); // a new turn
        base.drive(go).unwrap();
        assert!(base.held().is_some());
        assert!(base.unhold(Hold::EmergencyStop));
        assert!(!base.unhold(Hold::EmergencyStop));
        base.drive(go).unwrap(); // still halted until the next command
        base.release();
        base.drive(go).unwrap();
        let sent = bus.0.lock().unwrap().clone();
        let moving: Vec<bool> = sent.iter().map(|t| *t != Twist::ZERO).collect();
        // hold's zero, the repeat's zero, two zeros while held/halted, then motion.
        assert_eq!(moving, [false, false, false, false, true]);
    }

    #[test]
    fn composing_with_the_map_transform_moves_and_turns_the_pose() {
        let map_from_odom = Pose::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        let p = compose(map_from_odom, Pose::new(1.0, 0.0, 0.0));
        assert!((p.x - 1.0).abs() < 1e-12 && (p.y - 3.0).abs() < 1e-12);
        assert!((p.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}

//! One robot for every session (`sil serve --shared-robot`, and the rule a
//! ROS robot will follow): the session whose turn moves the robot controls
//! it until that motion ends; another session's motion command meanwhile
//! fails with a sentence that names who is driving. Every session sees the
//! robot move (its pose, planned and driven paths reach every view), and
//! any session's STOP stops it, whoever drives.

use crate::feed::{Audience, Feed};
use crate::paced;
use serde_json::json;
use sil_agent::{Limits, Observation, Robot, RobotError, StopHandle};
use sil_world::Motion;
use sil_world::{MotionReport, Pose, Sample};
use std::f64::consts::PI;
use std::ops::ControlFlow;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

/// Who drives, and how to stop them.
struct Control {
    driver: Option<(String, Option<StopHandle>)>,
    pose: Pose,
    time_s: f64,
}

/// What a real robot adds to stopping and starting (a ROS base: zero
/// velocity and the goal cancelled at once; a latched emergency stop let go
/// when a person gives a new command).
#[derive(Default)]
pub struct RobotHooks {
    /// Called by every STOP, whoever drives (and when nobody does).
    pub on_stop: Option<Box<dyn Fn() + Send + Sync>>,
    /// Called before a motion of a turn that no STOP has interrupted.
    pub before_motion: Option<Box<dyn Fn() + Send + Sync>>,
}

/// The robot the sessions share.
pub struct SharedRobot {
    robot: Mutex<Box<dyn Robot>>,
    control: Mutex<Control>,
    limits: Limits,
    audience: Audience,
    hooks: RobotHooks,
}

impl SharedRobot {
    /// Shares `robot`, shown to `audience` (the robot's own decorator
    /// publishes its motions there; the sessions join it).
    pub fn new(robot: Box<dyn Robot>, audience: Audience, hooks: RobotHooks) -> Arc<Self> {
        let control = Control {
            driver: None,
            pose: robot.pose(),
            time_s: robot.time_s(),
        };
        Arc::new(Self {
            limits: robot.limits(),
            robot: Mutex::new(robot),
            control: Mutex::new(control),
            audience,
            hooks,
        })
    }

    fn control(&self) -> MutexGuard<'_, Control> {
        self.control.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The robot's pose as last seen.
    pub fn pose(&self) -> Pose {
        self.control().pose
    }

    /// Who drives now.
    pub fn driver(&self) -> Option<String> {
        self.control().driver.as_ref().map(|(u, _)| u.clone())
    }

    /// A session's feed joins (it sees the robot from now on).
    pub fn join(&self, feed: Feed) {
        feed.view().pose = self.pose().into();
        self.audience.join(feed);
    }

    /// A session's feed leaves.
    pub fn leave(&self, feed: &Feed) {
        self.audience.leave(feed);
    }

    /// Follows a robot that something other than a turn moved (a
    /// joystick, another program): when nobody drives, its pose is read
    /// and, when it moved more than 1 cm or 1°, every session is shown the
    /// new pose and the way it went. Returns whether it moved.
    pub fn follow(&self) -> bool {
        if self.driver().is_some() {
            return false;
        }
        // A turn about to drive holds the robot: its motion shows itself.
        let Ok(robot) = self.robot.try_lock() else {
            return false;
        };
        let (pose, time_s) = (robot.pose(), robot.time_s());
        drop(robot);
        let mut control = self.control();
        if control.driver.is_some() {
            return false;
        }
        let was = control.pose;
        control.pose = pose;
        control.time_s = time_s;
        drop(control);
        let turned = (pose.yaw - was.yaw + PI).rem_euclid(2.0 * PI) - PI;
        let moved =
            (pose.x - was.x).hypot(pose.y - was.y) > 0.01 || turned.abs() > 1f64.to_radians();
        if moved {
            paced::record(&self.audience, pose.into(), false);
            paced::show(&self.audience, pose.into(), false);
        }
        moved
    }

    /// STOP from any session: the driving session's motion ends now.
    pub fn stop(&self) {
        if let Some((_, Some(stop))) = &self.control().driver {
            stop.stop();
        }
        if let Some(f) = &self.hooks.on_stop {
            f();
        }
    }

    /// Tells every session who drives (`None`: nobody).
    fn announce(&self, driver: Option<&str>) {
        let event = json!({ "type": "control", "user": driver });
        for feed in self.audience.feeds() {
            feed.view().driver = driver.map(str::to_string);
            feed.publish_live(&event);
        }
    }

    /// The robot for `user`'s agent; its stop handle is given once the
    /// agent exists.
    pub fn handle(self: &Arc<Self>, user: &str) -> (Handle, Arc<OnceLock<StopHandle>>) {
        let stop = Arc::new(OnceLock::new());
        (
            Handle {
                shared: self.clone(),
                user: user.to_string(),
                stop: stop.clone(),
            },
            stop,
        )
    }
}

/// Hands the robot back when dropped: nobody drives, and everyone is told.
struct Release<'a>(&'a SharedRobot);

impl Drop for Release<'_> {
    fn drop(&mut self) {
        self.0.control().driver = None;
        self.0.announce(None);
    }
}

/// One session's hold on the shared robot.
pub struct Handle {
    shared: Arc<SharedRobot>,
    user: String,
    stop: Arc<OnceLock<StopHandle>>,
}

impl Robot for Handle {
    fn pose(&self) -> Pose {
        self.shared.pose()
    }

    fn time_s(&self) -> f64 {
        self.shared.control().time_s
    }

    fn limits(&self) -> Limits {
        self.shared.limits
    }

    fn execute(
        &mut self,
        command: &Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        {
            let mut control = self.shared.control();
            if let Some((driver, _)) = control.driver.as_ref().filter(|(u, _)| *u != self.user) {
                return Err(RobotError(format!(
                    "{driver} is driving the robot now; wait until that motion ends, or press STOP"
                )));
            }
            control.driver = Some((self.user.clone(), self.stop.get().cloned()));
        }
        self.shared.announce(Some(&self.user));
        // Whatever happens in the motion, a panic included, the robot is
        // handed back.
        let _release = Release(&self.shared);
        let interrupted = self.stop.get().is_some_and(StopHandle::is_set);
        if let (false, Some(f)) = (interrupted, &self.shared.hooks.before_motion) {
            f();
        }
        let shared = self.shared.clone();
        let report = self
            .shared
            .robot
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .execute(command, &mut |s: &Sample| {
                {
                    let mut control = shared.control();
                    control.pose = Pose::new(s.x, s.y, s.yaw);
                    control.time_s = s.t;
                }
                on_progress(s)
            });
        {
            let robot = self.shared.robot.lock().unwrap_or_else(|e| e.into_inner());
            let mut control = self.shared.control();
            control.pose = robot.pose();
            control.time_s = robot.time_s();
        }
        report
    }

    fn perceive(&mut self) -> Vec<Observation> {
        // While another session drives, what the camera sees goes to the
        // driver's agent; this one perceives at its next motion.
        match self.shared.robot.try_lock() {
            Ok(mut robot) => robot.perceive(),
            Err(_) => Vec::new(),
        }
    }

    fn stop(&mut self) {
        self.shared.stop();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A robot whose motions panic the first time, then succeed.
    struct Flaky(bool);

    impl Robot for Flaky {
        fn pose(&self) -> Pose {
            Pose::new(0.0, 0.0, 0.0)
        }
        fn time_s(&self) -> f64 {
            0.0
        }
        fn limits(&self) -> Limits {
            Limits {
                radius_m: 0.3,
                max_linear_mps: 1.0,
                default_linear_mps: 0.5,
                max_angular_rps: 1.0,
            }
        }
        fn execute(
            &mut self,
            _: &Motion,
            _: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
        ) -> Result<MotionReport, RobotError> {
            if !self.0 {
                self.0 = true;
                panic!("the motion broke");
            }
            Err(RobotError("ran".into()))
        }
        fn perceive(&mut self) -> Vec<Observation> {
            Vec::new()
        }
        fn stop(&mut self) {}
    }

    /// A robot that something outside the sessions moves.
    struct Pushed(Arc<Mutex<Pose>>);

    impl Robot for Pushed {
        fn pose(&self) -> Pose {
            *self.0.lock().unwrap()
        }
        fn time_s(&self) -> f64 {
            0.0
        }
        fn limits(&self) -> Limits {
            Flaky(true).limits()
        }
        fn execute(
            &mut self,
            _: &Motion,
            _: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
        ) -> Result<MotionReport, RobotError> {
            Err(RobotError("not here".into()))
        }
        fn perceive(&mut self) -> Vec<Observation> {
            Vec::new()
        }
        fn stop(&mut self) {}
    }

    #[test]
    fn a_robot_moved_from_outside_is_shown_to_every_session() {
        let at = Arc::new(Mutex::new(Pose::new(1.0, 2.0, 0.0)));
        let audience = Audience::default();
        let shared = SharedRobot::new(
            Box::new(Pushed(at.clone())),
            audience,
            RobotHooks::default(),
        );
        let feed = Feed::new(crate::view::View::new("ana", shared.pose()));
        let mut events = feed.subscribe();
        shared.join(feed.clone());
        assert!(!shared.follow(), "it did not move");
        *at.lock().unwrap() = Pose::new(1.5, 2.0, 0.3);
        assert!(shared.follow());
        assert_eq!(shared.pose(), Pose::new(1.5, 2.0, 0.3));
        {
            let view = feed.view();
            assert!((view.pose.x - 1.5).abs() < 1e-9 && !view.moving);
            assert!(view
                .driven
                .last()
                .is_some_and(|p| (p[0] - 1.5).abs() < 1e-9));
        }
        let event: serde_json::Value = serde_json::from_str(&events.try_recv().unwrap()).unwrap();
        assert_eq!(
            (event["type"].as_str(), event["x"].as_f64()),
            (Some("live_pose"), Some(1.5))
        );
        // Half a degree is not a motion.
        *at.lock().unwrap() = Pose::new(1.5, 2.0, 0.3 + 0.5f64.to_radians());
        assert!(!shared.follow());
    }

    #[test]
    fn a_motion_that_panics_hands_the_robot_back() {
        let shared = SharedRobot::new(
            Box::new(Flaky(false)),
            Audience::default(),
            RobotHooks::default(),
        );
        let (mut a, _) = shared.handle("ana");
        let (mut b, _) = shared.handle("ben");
        let turn = Motion::Rotate { angle_rad: 1.0 };
        let panicked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let _ = a.execute(&turn, &mut |_| ControlFlow::Continue(()));
        }));
        assert!(panicked.is_err());
        assert_eq!(shared.driver(), None);
        // Ben is not told that Ana drives: his motion reaches the robot.
        let r = b.execute(&turn, &mut |_| ControlFlow::Continue(()));
        assert_eq!(r.unwrap_err().0, "ran");
    }
}

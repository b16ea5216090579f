//! [`RosRobot`]: a real robot behind the agent's [`Robot`] seam. Primitive
//! skills run closed-loop on odometry ([`crate::control`]); navigation goes
//! to the robot's navigator (move_base, Nav2) when one is there, else this
//! project's planner plans on the map and a path follower drives it.

use crate::base::Base;
use crate::control::{self, Controller, Step, Twist};
use crate::detections::Detections;
use sil_agent::{Limits, Observation, Robot, RobotError};
use sil_world::Motion;
use sil_world::{plan, plan_to_vicinity, MotionReport, Outcome, Point, Pose, Sample, World};
use std::ops::ControlFlow;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How long a motion waits for the robot's first odometry before it is
/// refused (DDS discovery can take seconds after start).
const FIRST_ODOMETRY_WAIT: Duration = Duration::from_secs(3);

/// The control period, seconds (20 Hz, or faster when odometry is).
const PERIOD: Duration = Duration::from_millis(50);

/// A motion may take this much longer than planned before it is given up.
const TIME_MARGIN: f64 = 3.0;
/// … plus this, seconds.
const TIME_SLACK_S: f64 = 10.0;

/// A ROS robot.
pub struct RosRobot {
    base: Arc<Base>,
    world: Arc<World>,
    limits: Limits,
    detections: Detections,
    goals: u64,
}

impl std::fmt::Debug for RosRobot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosRobot")
            .field("base", &self.base)
            .field("limits", &self.limits)
            .finish_non_exhaustive()
    }
}

impl RosRobot {
    /// The robot on `base`, in `world` (its map and its robot's limits).
    pub fn new(base: Arc<Base>, world: Arc<World>, detections: Detections) -> Self {
        let r = world.robot();
        let limits = Limits {
            radius_m: r.radius,
            max_linear_mps: r.max_linear_speed,
            default_linear_mps: r.default_linear_speed,
            max_angular_rps: r.max_angular_speed,
        };
        Self {
            base,
            world,
            limits,
            detections,
            goals: 0,
        }
    }

    /// The pose, or why the robot cannot be driven now.
    fn ready(&self) -> Result<Pose, RobotError> {
        if let Some(why) = self.base.held() {
            return Err(RobotError(format!("{why}, so I cannot move the robot")));
        }
        if self.base.odometry_age().is_none() {
            // Right after start, DDS discovery may still be under way.
            self.base.wait_odometry(None, FIRST_ODOMETRY_WAIT);
        }
        match self.base.odometry_age() {
            None => Err(RobotError(
                "no odometry has come from the robot yet, so I cannot move it".into(),
            )),
            Some(age) if age > crate::base::ODOM_TIMEOUT => Err(RobotError(format!(
                "I have had no odometry from the robot for {:.1} s, so I cannot move it; \
                 I will go on when it is back",
                age.as_secs_f64()
            ))),
            Some(_) => Ok(self.base.state().map(|(p, _, _)| p).unwrap_or_default()),
        }
    }

    /// The current state as a sample.
    fn sample(&self) -> Option<Sample> {
        let (p, v, _) = self.base.state()?;
        Some(Sample {
            t: self.base.time_s(),
            x: p.x,
            y: p.y,
            yaw: p.yaw,
            v,
        })
    }

    /// Runs `controller` until it is done, stopped or the robot is lost.
    fn drive(
        &mut self,
        mut controller: Box<dyn Controller>,
        expected_s: f64,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        let mut run = Run::start(self)?;
        let deadline = expected_s * TIME_MARGIN + TIME_SLACK_S;
        loop {
            let odom_at = self.base.wait_odometry(run.odom_at, PERIOD);
            let tick = Instant::now();
            let dt = tick.duration_since(run.last_tick).as_secs_f64();
            run.last_tick = tick;
            let outcome = run.check(self, on_progress, deadline)?;
            if let Some(outcome) = outcome {
                self.base.zero();
                return Ok(run.report(self, outcome));
            }
            if odom_at.is_none() {
                // No new odometry this period: keep the last command.
                continue;
            }
            run.odom_at = odom_at;
            let pose = run.pose;
            match controller.step(pose, dt) {
                Step::Done => {
                    self.base.zero();
                    return Ok(run.report(self, Outcome::Completed));
                }
                Step::Drive(t) => self.send(t)?,
            }
            #[cfg(debug_assertions)]
            injected_fault(run.t0.elapsed());
        }
    }

    fn send(&self, t: Twist) -> Result<(), RobotError> {
        self.base.drive(t).map_err(|e| {
            self.base.halt();
            RobotError(format!(
                "I could not command the robot ({e}), so I stopped it"
            ))
        })
    }

    /// Drives to `goal` through the navigator, or the planner and the follower.
    fn go_to(
        &mut self,
        goal: Point,
        speed_mps: f64,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        let start = self.ready()?;
        if self.base.bus().navigation_available() {
            return self.navigate(start, goal, on_progress);
        }
        let path = plan(self.world.map(), start.point(), goal, self.limits.radius_m)
            .map_err(|e| RobotError(e.to_string()))?;
        let expected = path.eta_s(speed_mps.max(0.05));
        let follower = control::FollowPath::new(path.waypoints, speed_mps, self.base.limits());
        self.drive(Box::new(follower), expected, on_progress)
    }

    /// Sends `goal` to the navigator and follows it to its end.
    fn navigate(
        &mut self,
        start: Pose,
        goal: Point,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        self.goals += 1;
        let id = format!("sil-{}-{}", std::process::id(), self.goals);
        // Arrive facing the way the robot drove.
        let yaw = (goal.y - start.y).atan2(goal.x - start.x);
        let mut run = Run::start(self)?;
        self.base
            .send_goal(&id, Pose::new(goal.x, goal.y, yaw))
            .map_err(|e| RobotError(format!("I could not send the goal to the navigator: {e}")))?;
        let straight = start.point().distance(goal);
        let deadline = straight * 3.0 / self.limits.default_linear_mps.max(0.05) + 60.0;
        let result = loop {
            let odom_at = self.base.wait_odometry(run.odom_at, PERIOD);
            if odom_at.is_some() {
                run.odom_at = odom_at;
            }
            let outcome = match run.check(self, on_progress, deadline) {
                Ok(o) => o,
                Err(e) => break Err(e),
            };
            if let Some(outcome) = outcome {
                break Ok(run.report(self, outcome));
            }
            match self.base.goal_state(&id) {
                Some((crate::bus::GoalState::Succeeded, _)) => {
                    break Ok(run.report(self, Outcome::Completed))
                }
                Some((state, text)) if state.is_final() => {
                    let why = if text.is_empty() {
                        format!("{state:?}").to_lowercase()
                    } else {
                        text
                    };
                    break Err(RobotError(format!(
                        "the navigator did not reach the goal ({why})"
                    )));
                }
                _ => {}
            }
        };
        if !matches!(result, Ok(ref r) if r.outcome == Outcome::Completed) {
            self.base.cancel_goal();
            self.base.zero();
        }
        self.base.finish_goal(&id);
        result
    }
}

/// A fault for the tests, in debug builds only: with
/// `SIL_TEST_PANIC_WHILE_DRIVING` set, the first motion of the process
/// panics half a second after it started to drive (the node's turn loop
/// must then stop the robot and go on).
#[cfg(debug_assertions)]
fn injected_fault(driving: Duration) {
    use std::sync::atomic::{AtomicBool, Ordering};
    static DONE: AtomicBool = AtomicBool::new(false);
    if driving > Duration::from_millis(500)
        && std::env::var_os("SIL_TEST_PANIC_WHILE_DRIVING").is_some()
        && !DONE.swap(true, Ordering::SeqCst)
    {
        panic!("a fault injected by SIL_TEST_PANIC_WHILE_DRIVING");
    }
}

/// One motion in progress: its start, distance so far and the latest pose.
struct Run {
    t0: Instant,
    last_tick: Instant,
    odom_at: Option<Instant>,
    pose: Pose,
    distance: f64,
}

impl Run {
    fn start(robot: &RosRobot) -> Result<Self, RobotError> {
        let pose = robot.ready()?;
        let now = Instant::now();
        Ok(Self {
            t0: now,
            last_tick: now,
            odom_at: None,
            pose,
            distance: 0.0,
        })
    }

    /// Reads the pose, tells the agent, and says whether the motion must end
    /// here (halted, asked to stop, too slow) or cannot go on (robot lost).
    fn check(
        &mut self,
        robot: &RosRobot,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
        deadline_s: f64,
    ) -> Result<Option<Outcome>, RobotError> {
        if robot.base.is_halted() {
            return Ok(Some(Outcome::Stopped));
        }
        if !robot.base.is_alive() {
            robot.base.zero();
            return Err(RobotError(
                "I lost the robot: no odometry for 0.5 s. I stopped it and will go on when it is back"
                    .into(),
            ));
        }
        if let Some(s) = robot.sample() {
            let p = Pose::new(s.x, s.y, s.yaw);
            self.distance += p.point().distance(self.pose.point());
            self.pose = p;
            if on_progress(&s).is_break() {
                return Ok(Some(Outcome::Stopped));
            }
        }
        if self.t0.elapsed().as_secs_f64() > deadline_s {
            robot.base.zero();
            return Err(RobotError(format!(
                "the motion took longer than {deadline_s:.0} s, so I stopped it"
            )));
        }
        Ok(None)
    }

    fn report(&self, robot: &RosRobot, outcome: Outcome) -> MotionReport {
        let end = robot.base.state().map_or(self.pose, |(p, _, _)| p);
        MotionReport {
            outcome,
            distance_m: self.distance,
            duration_s: self.t0.elapsed().as_secs_f64(),
            end_pose: end,
        }
    }
}

impl Robot for RosRobot {
    fn pose(&self) -> Pose {
        self.base
            .state()
            .map_or(self.world.robot().start, |(p, _, _)| p)
    }

    fn time_s(&self) -> f64 {
        self.base.time_s()
    }

    fn limits(&self) -> Limits {
        self.limits
    }

    fn execute(
        &mut self,
        command: &Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        let limits = self.base.limits();
        match *command {
            Motion::Straight {
                distance_m,
                speed_mps,
            } => {
                let start = self.ready()?;
                let c = control::Straight::new(start, distance_m, speed_mps, limits);
                let expected = distance_m.abs() / speed_mps.abs().max(0.05);
                self.drive(Box::new(c), expected, on_progress)
            }
            Motion::Rotate { angle_rad } => {
                let start = self.ready()?;
                let c = control::Rotate::new(start, angle_rad, limits);
                let expected = angle_rad.abs() / limits.max_angular_rps.max(0.05);
                self.drive(Box::new(c), expected, on_progress)
            }
            Motion::Arc {
                radius_m,
                angle_rad,
                speed_mps,
            } => {
                let start = self.ready()?;
                let c = control::Arc::new(start, radius_m, angle_rad, speed_mps, limits);
                let expected = (angle_rad * radius_m).abs() / speed_mps.abs().max(0.05);
                self.drive(Box::new(c), expected, on_progress)
            }
            Motion::NavigateTo { goal, speed_mps } => self.go_to(goal, speed_mps, on_progress),
            Motion::Approach {
                target,
                within_m,
                speed_mps,
            } => {
                let start = self.ready()?;
                let path = plan_to_vicinity(
                    self.world.map(),
                    start.point(),
                    target,
                    self.limits.radius_m,
                    within_m,
                )
                .map_err(|e| RobotError(e.to_string()))?;
                let goal = path.waypoints.last().copied().unwrap_or(start.point());
                self.go_to(goal, speed_mps, on_progress)
            }
        }
    }

    fn perceive(&mut self) -> Vec<Observation> {
        self.detections.take()
    }

    fn stop(&mut self) {
        // A plan's own "stop" step: stand still, stay free to go on (the
        // latched halt is for emergency stops and stop words).
        self.base.cancel_goal();
        self.base.zero();
    }
}

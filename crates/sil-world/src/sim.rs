//! A differential-drive robot simulator on a simulated clock.
//!
//! Every motion advances in steps of [`SimConfig::dt_s`] of simulated time
//! (never wall-clock). Before each step the new pose is checked against the
//! map: if the footprint would come within the robot radius of an occupied
//! cell the motion stops short and reports the obstacle — the robot never
//! passes through a wall. Speeds are clamped to the robot's limits. Every
//! step is logged as `(t, x, y, yaw, v)`.

use crate::geometry::{normalize_angle, Point, Pose};
use crate::map::{Cell, OccupancyMap};
use crate::planner::{plan, plan_to_vicinity, safety_radius, NoPath, Path};
use crate::robot::RobotConfig;
use serde::Serialize;
use std::ops::ControlFlow;

/// Simulation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimConfig {
    /// Step of simulated time, seconds (default 0.05, 20 Hz).
    pub dt_s: f64,
    /// Distance at which a path's goal counts as reached, metres (default 0.05).
    pub goal_tolerance_m: f64,
    /// Extra clearance kept from obstacles when planning, metres (default 0.1).
    pub comfort_margin_m: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            dt_s: 0.05,
            goal_tolerance_m: 0.05,
            comfort_margin_m: 0.1,
        }
    }
}

/// One motion command, in the map frame: what an agent asks any robot
/// to do (the simulator here, a ROS robot through `sil-ros`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "motion", rename_all = "snake_case")]
pub enum Motion {
    /// Straight ahead (`distance_m > 0`) or backwards (`< 0`).
    Straight {
        /// Signed distance, metres.
        distance_m: f64,
        /// Speed, m/s.
        speed_mps: f64,
    },
    /// In-place rotation, counter-clockwise positive.
    Rotate {
        /// Signed angle, radians.
        angle_rad: f64,
    },
    /// An arc of a circle; `angle_rad > 0` curves left (counter-clockwise).
    Arc {
        /// Radius of the circle, metres (> 0).
        radius_m: f64,
        /// Signed swept angle, radians (2π is a full circle).
        angle_rad: f64,
        /// Speed along the arc, m/s.
        speed_mps: f64,
    },
    /// Plan a collision-free path to `goal` and follow it.
    NavigateTo {
        /// Goal, map frame.
        goal: Point,
        /// Speed, m/s.
        speed_mps: f64,
    },
    /// Drive to the nearest reachable point within `within_m` of `target`
    /// (a seen object that stands on occupied cells).
    Approach {
        /// What to approach.
        target: Point,
        /// How close, metres.
        within_m: f64,
        /// Speed, m/s.
        speed_mps: f64,
    },
}

/// A motion that cannot start.
#[derive(Debug, Clone, PartialEq, thiserror::Error, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum MotionError {
    /// A distance, angle, radius or speed is NaN or infinite.
    #[error("{field} is not a finite number")]
    NonFinite {
        /// Which field.
        field: &'static str,
    },
    /// A speed or radius is zero or negative.
    #[error("{field} must be positive")]
    NotPositive {
        /// Which field.
        field: &'static str,
    },
    /// Planning failed.
    #[error("{0}")]
    NoPath(#[from] NoPath),
}

/// How a motion ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    /// The motion completed.
    Completed,
    /// The next step would have hit an obstacle; the robot stopped short.
    Blocked {
        /// The occupied cell the footprint would have touched, world frame.
        obstacle: Point,
    },
    /// The step callback asked to stop.
    Stopped,
}

/// What happened during one motion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionReport {
    /// How it ended.
    pub outcome: Outcome,
    /// Distance driven, metres.
    pub distance_m: f64,
    /// Simulated time it took, seconds.
    pub duration_s: f64,
    /// Pose at the end.
    pub end_pose: Pose,
}

/// One logged step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Simulated time, seconds.
    pub t: f64,
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians.
    pub yaw: f64,
    /// Linear speed, m/s (signed).
    pub v: f64,
}

/// The simulated robot.
#[derive(Debug, Clone)]
pub struct SimRobot {
    map: OccupancyMap,
    robot: RobotConfig,
    config: SimConfig,
    pose: Pose,
    t: f64,
    log: Vec<Sample>,
}

impl SimRobot {
    /// A robot at the world's start pose.
    pub fn new(map: OccupancyMap, robot: RobotConfig, config: SimConfig) -> Self {
        let pose = robot.start;
        let mut sim = Self {
            map,
            robot,
            config,
            pose,
            t: 0.0,
            log: Vec::new(),
        };
        sim.record(0.0);
        sim
    }

    /// A robot for `world` at its start pose, default settings.
    pub fn for_world(world: &crate::World) -> Self {
        Self::new(
            world.map().clone(),
            world.robot().clone(),
            SimConfig::default(),
        )
    }

    /// Current pose.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Simulated time, seconds.
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// The robot's description.
    pub fn robot(&self) -> &RobotConfig {
        &self.robot
    }

    /// Every logged step.
    pub fn trajectory(&self) -> &[Sample] {
        &self.log
    }

    /// Moves the robot to `pose` without driving (a reset), if the footprint fits there.
    pub fn teleport(&mut self, pose: Pose) -> bool {
        if !pose.is_finite() || self.collision(pose.point()).is_some() {
            return false;
        }
        self.pose = pose;
        self.record(0.0);
        true
    }

    fn record(&mut self, v: f64) -> Sample {
        let sample = Sample {
            t: self.t,
            x: self.pose.x,
            y: self.pose.y,
            yaw: self.pose.yaw,
            v,
        };
        self.log.push(sample);
        sample
    }

    /// The occupied cell the footprint at `p` would touch, if any.
    fn collision(&self, p: Point) -> Option<Point> {
        let safe = safety_radius(&self.map, self.robot.radius);
        if self.map.clearance_at(p) > safe {
            return None;
        }
        Some(self.nearest_obstacle(p))
    }

    fn nearest_obstacle(&self, p: Point) -> Point {
        let res = self.map.resolution();
        let reach = ((self.robot.radius * 2.0) / res).ceil() as i64 + 2;
        let mut best = (f64::INFINITY, p);
        if let Some((c0, r0)) = self.map.cell_of(p) {
            for dr in -reach..=reach {
                for dc in -reach..=reach {
                    let (c, r) = (c0 as i64 + dc, r0 as i64 + dr);
                    if c < 0 || r < 0 {
                        continue;
                    }
                    if self.map.cell(c as usize, r as usize) != Cell::Free {
                        let q = self.map.cell_center(c as usize, r as usize);
                        let d = q.distance(p);
                        if d < best.0 {
                            best = (d, q);
                        }
                    }
                }
            }
        }
        best.1
    }

    fn clamp_speed(&self, speed: f64) -> f64 {
        speed.min(self.robot.max_linear_speed)
    }

    /// Executes one motion; `on_step` sees every step and may stop it.
    /// A navigation plans its path from the current pose first (with a
    /// comfort margin so pure pursuit's corner cutting stays clear of
    /// walls; narrow passages fall back to the bare footprint).
    pub fn execute(
        &mut self,
        motion: &Motion,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, MotionError> {
        validate(motion)?;
        match motion {
            Motion::Straight {
                distance_m,
                speed_mps,
            } => {
                let speed = self.clamp_speed(*speed_mps);
                Ok(self.measured(|sim, d| sim.straight(*distance_m, speed, d, on_step)))
            }
            Motion::Rotate { angle_rad } => {
                Ok(self.measured(|sim, _| sim.rotate(*angle_rad, on_step)))
            }
            Motion::Arc {
                radius_m,
                angle_rad,
                speed_mps,
            } => {
                let speed = self.clamp_speed(*speed_mps);
                Ok(self.measured(|sim, d| sim.arc(*radius_m, *angle_rad, speed, d, on_step)))
            }
            Motion::NavigateTo { goal, speed_mps } => {
                let start = self.pose.point();
                let path = plan(
                    &self.map,
                    start,
                    *goal,
                    self.robot.radius + self.config.comfort_margin_m,
                )
                .or_else(|_| plan(&self.map, start, *goal, self.robot.radius))?;
                self.follow_path(&path, *speed_mps, on_step)
            }
            Motion::Approach {
                target,
                within_m,
                speed_mps,
            } => {
                let path = plan_to_vicinity(
                    &self.map,
                    self.pose.point(),
                    *target,
                    self.robot.radius,
                    *within_m,
                )?;
                self.follow_path(&path, *speed_mps, on_step)
            }
        }
    }

    /// Follows a planned path (turning towards each waypoint, then driving
    /// to it).
    fn follow_path(
        &mut self,
        path: &Path,
        speed_mps: f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, MotionError> {
        if path.waypoints.iter().any(|p| !p.is_finite()) {
            return Err(MotionError::NonFinite { field: "waypoint" });
        }
        check_speed(speed_mps)?;
        let speed = self.clamp_speed(speed_mps);
        Ok(self.measured(|sim, d| sim.follow(path, speed, d, on_step)))
    }

    /// Runs a motion, measuring its distance (which `run` adds to), time
    /// and end pose.
    fn measured(&mut self, run: impl FnOnce(&mut Self, &mut f64) -> Outcome) -> MotionReport {
        let t0 = self.t;
        let mut distance = 0.0;
        let outcome = run(self, &mut distance);
        MotionReport {
            outcome,
            distance_m: distance,
            duration_s: self.t - t0,
            end_pose: self.pose,
        }
    }

    /// Applies one step to `next` unless it collides; returns the outcome that ends the motion, if any.
    fn step_to(
        &mut self,
        next: Pose,
        v: f64,
        distance: &mut f64,
        dt: f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Option<Outcome> {
        let moved = next.point().distance(self.pose.point());
        if moved > 0.0 {
            if let Some(obstacle) = self.collision(next.point()) {
                return Some(Outcome::Blocked { obstacle });
            }
        }
        self.pose = Pose::new(next.x, next.y, next.yaw);
        self.t += dt;
        *distance += moved;
        let sample = self.record(v);
        match on_step(&sample) {
            ControlFlow::Break(()) => Some(Outcome::Stopped),
            ControlFlow::Continue(()) => None,
        }
    }

    fn straight(
        &mut self,
        distance_m: f64,
        speed: f64,
        distance: &mut f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Outcome {
        let sign = distance_m.signum();
        let mut left = distance_m.abs();
        let (s, c) = self.pose.yaw.sin_cos();
        while left > 1e-9 {
            let step = (speed * self.config.dt_s).min(left);
            let dt = step / speed;
            let next = Pose::new(
                self.pose.x + sign * step * c,
                self.pose.y + sign * step * s,
                self.pose.yaw,
            );
            if let Some(end) = self.step_to(next, sign * speed, distance, dt, on_step) {
                return end;
            }
            left -= step;
        }
        Outcome::Completed
    }

    fn rotate(
        &mut self,
        angle_rad: f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Outcome {
        let w = self.robot.max_angular_speed;
        let sign = angle_rad.signum();
        let mut left = angle_rad.abs();
        let mut unused = 0.0;
        while left > 1e-9 {
            let step = (w * self.config.dt_s).min(left);
            let next = Pose::new(self.pose.x, self.pose.y, self.pose.yaw + sign * step);
            if let Some(end) = self.step_to(next, 0.0, &mut unused, step / w, on_step) {
                return end;
            }
            left -= step;
        }
        Outcome::Completed
    }

    fn arc(
        &mut self,
        radius: f64,
        angle: f64,
        speed: f64,
        distance: &mut f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Outcome {
        // Respect the turn-rate limit: ω = v / r.
        let speed = speed.min(self.robot.max_angular_speed * radius);
        let sign = angle.signum();
        let center = self.pose.transform(Point::new(0.0, sign * radius));
        let mut left = angle.abs();
        while left > 1e-9 {
            let dtheta = (speed / radius * self.config.dt_s).min(left);
            let yaw = self.pose.yaw + sign * dtheta;
            // Position on the circle around `center`, perpendicular to the heading.
            let rel_yaw = yaw - sign * std::f64::consts::FRAC_PI_2;
            let next = Pose::new(
                center.x + radius * rel_yaw.cos(),
                center.y + radius * rel_yaw.sin(),
                yaw,
            );
            if let Some(end) = self.step_to(next, speed, distance, dtheta * radius / speed, on_step)
            {
                return end;
            }
            left -= dtheta;
        }
        Outcome::Completed
    }

    /// Follows a path segment by segment: turn in place towards the next
    /// waypoint, then drive straight to it. The planner's segments are
    /// collision-free for the footprint, so staying on them (rather than
    /// cutting corners as pure pursuit does) keeps the robot clear of door
    /// frames; in simulation the pose is exact, so no heading correction is needed.
    fn follow(
        &mut self,
        path: &Path,
        speed: f64,
        distance: &mut f64,
        on_step: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Outcome {
        for &target in path.waypoints.iter().skip(1) {
            let here = self.pose.point();
            let leg = here.distance(target);
            if leg <= self.config.goal_tolerance_m {
                continue;
            }
            let bearing = (target.y - here.y).atan2(target.x - here.x);
            let turn = normalize_angle(bearing - self.pose.yaw);
            match self.rotate(turn, on_step) {
                Outcome::Completed => {}
                other => return other,
            }
            match self.straight(leg, speed, distance, on_step) {
                Outcome::Completed => {}
                other => return other,
            }
        }
        Outcome::Completed
    }
}

fn check_speed(speed: f64) -> Result<(), MotionError> {
    if !speed.is_finite() {
        return Err(MotionError::NonFinite { field: "speed" });
    }
    if speed <= 0.0 {
        return Err(MotionError::NotPositive { field: "speed" });
    }
    Ok(())
}

fn validate(motion: &Motion) -> Result<(), MotionError> {
    let finite = |v: f64, field: &'static str| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(MotionError::NonFinite { field })
        }
    };
    match motion {
        Motion::Straight {
            distance_m,
            speed_mps,
        } => {
            finite(*distance_m, "distance")?;
            check_speed(*speed_mps)
        }
        Motion::Rotate { angle_rad } => finite(*angle_rad, "angle"),
        Motion::Arc {
            radius_m,
            angle_rad,
            speed_mps,
        } => {
            finite(*radius_m, "radius")?;
            finite(*angle_rad, "angle")?;
            if *radius_m <= 0.0 {
                return Err(MotionError::NotPositive { field: "radius" });
            }
            check_speed(*speed_mps)
        }
        Motion::NavigateTo { speed_mps, .. } | Motion::Approach { speed_mps, .. } => {
            check_speed(*speed_mps)
        }
    }
}

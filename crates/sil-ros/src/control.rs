//! Closed-loop motion on odometry: one controller per primitive skill
//! (straight, rotate, arc) and a pure-pursuit path follower. Each step
//! takes the measured pose and the time since the last step and returns the
//! velocity to command, within the robot's speed and acceleration limits,
//! or says the motion is done. Nothing here talks to a robot: the bridge
//! feeds odometry in and publishes what comes out.

use sil_world::{Point, Pose};

/// The robot's velocity limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityLimits {
    /// Highest linear speed, m/s.
    pub max_linear_mps: f64,
    /// Highest angular speed, rad/s.
    pub max_angular_rps: f64,
    /// Highest linear acceleration, m/s².
    pub linear_accel_mps2: f64,
    /// Highest angular acceleration, rad/s².
    pub angular_accel_rps2: f64,
}

/// A velocity command: linear (m/s, forward positive) and angular (rad/s,
/// counter-clockwise positive).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    /// Linear speed, m/s.
    pub linear: f64,
    /// Angular speed, rad/s.
    pub angular: f64,
}

impl Twist {
    /// Standing still.
    pub const ZERO: Twist = Twist {
        linear: 0.0,
        angular: 0.0,
    };

    /// This command with each part clamped to `limits` (a non-finite part
    /// becomes zero): nothing above the limits is ever published.
    pub fn clamped(self, limits: &VelocityLimits) -> Twist {
        let clamp = |x: f64, max: f64| {
            if x.is_finite() {
                x.clamp(-max, max)
            } else {
                0.0
            }
        };
        Twist {
            linear: clamp(self.linear, limits.max_linear_mps),
            angular: clamp(self.angular, limits.max_angular_rps),
        }
    }
}

/// What a controller asks for at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    /// Command this velocity.
    Drive(Twist),
    /// The motion is complete.
    Done,
}

/// A controller of one motion.
pub trait Controller: Send {
    /// The command for the measured `pose`, `dt_s` after the previous step.
    fn step(&mut self, pose: Pose, dt_s: f64) -> Step;
    /// The distance still to go, metres (for progress), when known.
    fn remaining_m(&self) -> Option<f64> {
        None
    }
}

/// The smallest angle from `b` to `a`, in (−π, π].
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

/// The speed that still lets the robot stop within `remaining` at
/// deceleration `accel`, capped at `cruise`.
fn braking_speed(remaining: f64, accel: f64, cruise: f64) -> f64 {
    (2.0 * accel * remaining.max(0.0)).sqrt().min(cruise)
}

/// Moves `current` toward `target` by at most `accel · dt`.
fn ramp(current: f64, target: f64, accel: f64, dt: f64) -> f64 {
    let max = accel * dt.max(0.0);
    current + (target - current).clamp(-max, max)
}

/// The last command, ramped toward the next within the acceleration limits.
#[derive(Debug, Clone, Copy)]
struct Ramp {
    limits: VelocityLimits,
    last: Twist,
}

impl Ramp {
    fn new(limits: VelocityLimits) -> Self {
        Self {
            limits,
            last: Twist::ZERO,
        }
    }

    fn toward(&mut self, target: Twist, dt: f64) -> Twist {
        let target = target.clamped(&self.limits);
        // Braking to zero is never limited: a controller that wants to stop
        // gets its stop at once.
        let lin = if target.linear == 0.0 {
            0.0
        } else {
            ramp(
                self.last.linear,
                target.linear,
                self.limits.linear_accel_mps2,
                dt,
            )
        };
        let ang = if target.angular == 0.0 {
            0.0
        } else {
            ramp(
                self.last.angular,
                target.angular,
                self.limits.angular_accel_rps2,
                dt,
            )
        };
        self.last = Twist {
            linear: lin,
            angular: ang,
        };
        self.last
    }

    /// Ramps the speed toward `speed` on a path of curvature `curvature`
    /// (1/m, signed), keeping both the speed's and the turn rate's
    /// acceleration within the limits, so the path keeps its curvature.
    fn along_curve(&mut self, speed: f64, curvature: f64, dt: f64) -> Twist {
        let l = self.limits;
        let mut accel = l.linear_accel_mps2;
        if curvature != 0.0 {
            accel = accel.min(l.angular_accel_rps2 / curvature.abs());
        }
        let mut cap = l.max_linear_mps;
        if curvature != 0.0 {
            cap = cap.min(l.max_angular_rps / curvature.abs());
        }
        let v = ramp(self.last.linear, speed.clamp(-cap, cap), accel, dt);
        self.last = Twist {
            linear: v,
            angular: v * curvature,
        };
        self.last
    }
}

/// The lowest speed a controller commands while it still has ground to
/// cover (below it a real base may not move at all).
const CREEP_MPS: f64 = 0.03;
/// The lowest turn rate commanded while still turning, rad/s.
const CREEP_RPS: f64 = 0.08;
/// A straight motion is done within this of its distance, metres.
const DISTANCE_TOLERANCE_M: f64 = 0.01;
/// A rotation is done within this of its angle, radians (1°).
const ANGLE_TOLERANCE_RAD: f64 = 0.0175;
/// Heading hold gain of the straight motion, (rad/s) per rad.
const HEADING_GAIN: f64 = 1.5;

/// Straight ahead or back by a signed distance, holding the start heading.
#[derive(Debug, Clone)]
pub struct Straight {
    start: Pose,
    distance_m: f64,
    speed_mps: f64,
    ramp: Ramp,
    remaining: f64,
}

impl Straight {
    /// From `start`, `distance_m` (negative: backwards) at up to `speed_mps`.
    pub fn new(start: Pose, distance_m: f64, speed_mps: f64, limits: VelocityLimits) -> Self {
        Self {
            start,
            distance_m,
            speed_mps: speed_mps.abs().min(limits.max_linear_mps),
            ramp: Ramp::new(limits),
            remaining: distance_m.abs(),
        }
    }
}

impl Controller for Straight {
    fn step(&mut self, pose: Pose, dt_s: f64) -> Step {
        let (s, c) = self.start.yaw.sin_cos();
        let along = (pose.x - self.start.x) * c + (pose.y - self.start.y) * s;
        let sign = self.distance_m.signum();
        self.remaining = self.distance_m.abs() - along * sign;
        if self.remaining <= DISTANCE_TOLERANCE_M {
            return Step::Done;
        }
        let v = braking_speed(
            self.remaining,
            self.ramp.limits.linear_accel_mps2,
            self.speed_mps,
        )
        .max(CREEP_MPS);
        let w = HEADING_GAIN * angle_diff(self.start.yaw, pose.yaw);
        Step::Drive(self.ramp.toward(
            Twist {
                linear: sign * v,
                angular: w,
            },
            dt_s,
        ))
    }

    fn remaining_m(&self) -> Option<f64> {
        Some(self.remaining.max(0.0))
    }
}

/// The heading change since the start, unwrapped across ±π.
#[derive(Debug, Clone, Copy)]
struct Turned {
    last_yaw: f64,
    total: f64,
}

impl Turned {
    fn new(yaw: f64) -> Self {
        Self {
            last_yaw: yaw,
            total: 0.0,
        }
    }

    fn update(&mut self, yaw: f64) -> f64 {
        self.total += angle_diff(yaw, self.last_yaw);
        self.last_yaw = yaw;
        self.total
    }

    /// The angle still to turn of `angle` (signed) at heading `yaw`, or
    /// `None` once it is turned (within the tolerance).
    fn left(&mut self, yaw: f64, angle: f64) -> Option<f64> {
        let remaining = angle.abs() - self.update(yaw) * angle.signum();
        (remaining > ANGLE_TOLERANCE_RAD).then_some(remaining)
    }
}

/// Rotation on the spot by a signed angle (counter-clockwise positive).
#[derive(Debug, Clone)]
pub struct Rotate {
    angle_rad: f64,
    turned: Turned,
    ramp: Ramp,
}

impl Rotate {
    /// From `start`, by `angle_rad`.
    pub fn new(start: Pose, angle_rad: f64, limits: VelocityLimits) -> Self {
        Self {
            angle_rad,
            turned: Turned::new(start.yaw),
            ramp: Ramp::new(limits),
        }
    }
}

impl Controller for Rotate {
    fn step(&mut self, pose: Pose, dt_s: f64) -> Step {
        let sign = self.angle_rad.signum();
        let Some(remaining) = self.turned.left(pose.yaw, self.angle_rad) else {
            return Step::Done;
        };
        let l = self.ramp.limits;
        let w = braking_speed(remaining, l.angular_accel_rps2, l.max_angular_rps).max(CREEP_RPS);
        Step::Drive(self.ramp.toward(
            Twist {
                linear: 0.0,
                angular: sign * w,
            },
            dt_s,
        ))
    }
}

/// A circular arc of a radius, by a signed swept angle (positive curves left).
#[derive(Debug, Clone)]
pub struct Arc {
    radius_m: f64,
    angle_rad: f64,
    speed_mps: f64,
    turned: Turned,
    ramp: Ramp,
}

impl Arc {
    /// From `start`; the speed is lowered so that the turn rate stays
    /// within the limits.
    pub fn new(
        start: Pose,
        radius_m: f64,
        angle_rad: f64,
        speed_mps: f64,
        limits: VelocityLimits,
    ) -> Self {
        let radius = radius_m.abs().max(1e-3);
        let speed = speed_mps
            .abs()
            .min(limits.max_linear_mps)
            .min(limits.max_angular_rps * radius);
        Self {
            radius_m: radius,
            angle_rad,
            speed_mps: speed,
            turned: Turned::new(start.yaw),
            ramp: Ramp::new(limits),
        }
    }
}

impl Controller for Arc {
    fn step(&mut self, pose: Pose, dt_s: f64) -> Step {
        let sign = self.angle_rad.signum();
        let Some(remaining) = self.turned.left(pose.yaw, self.angle_rad) else {
            return Step::Done;
        };
        let l = self.ramp.limits;
        let v = braking_speed(
            remaining * self.radius_m,
            l.linear_accel_mps2,
            self.speed_mps,
        )
        .max(CREEP_MPS);
        Step::Drive(self.ramp.along_curve(v, sign / self.radius_m, dt_s))
    }

    fn remaining_m(&self) -> Option<f64> {
        let turned = self.turned.total * self.angle_rad.signum();
        Some(((self.angle_rad.abs() - turned) * self.radius_m).max(0.0))
    }
}

/// Pure pursuit along a path's waypoints: turns on the spot first when the
/// path starts behind the robot, slows down into the goal.
#[derive(Debug, Clone)]
pub struct FollowPath {
    waypoints: Vec<Point>,
    next: usize,
    speed_mps: f64,
    ramp: Ramp,
    remaining: f64,
}

/// How far ahead on the path the follower aims, metres.
const LOOKAHEAD_M: f64 = 0.4;
/// The goal is reached within this, metres.
const GOAL_TOLERANCE_M: f64 = 0.08;
/// Beyond this heading error the robot turns on the spot first, radians.
const TURN_IN_PLACE_RAD: f64 = 1.0;

impl FollowPath {
    /// Along `waypoints` (the first is where the robot stands) at up to `speed_mps`.
    pub fn new(waypoints: Vec<Point>, speed_mps: f64, limits: VelocityLimits) -> Self {
        let remaining = waypoints
            .windows(2)
            .map(|w| w[0].distance(w[1]))
            .sum::<f64>();
        Self {
            next: 1.min(waypoints.len().saturating_sub(1)),
            waypoints,
            speed_mps: speed_mps.abs().min(limits.max_linear_mps),
            ramp: Ramp::new(limits),
            remaining,
        }
    }

    /// The point `LOOKAHEAD_M` ahead of `p` along the path, and the length
    /// left from `p` to the goal.
    fn target(&mut self, p: Point) -> (Point, f64) {
        // Waypoints already within the look-ahead are passed.
        while self.next + 1 < self.waypoints.len()
            && p.distance(self.waypoints[self.next]) < LOOKAHEAD_M
        {
            self.next += 1;
        }
        let left = p.distance(self.waypoints[self.next])
            + self.waypoints[self.next..]
                .windows(2)
                .map(|w| w[0].distance(w[1]))
                .sum::<f64>();
        (self.waypoints[self.next], left)
    }
}

impl Controller for FollowPath {
    fn step(&mut self, pose: Pose, dt_s: f64) -> Step {
        let Some(goal) = self.waypoints.last().copied() else {
            return Step::Done;
        };
        let p = pose.point();
        if p.distance(goal) <= GOAL_TOLERANCE_M {
            self.remaining = 0.0;
            return Step::Done;
        }
        let (aim, left) = self.target(p);
        self.remaining = left;
        let bearing = (aim.y - p.y).atan2(aim.x - p.x);
        let err = angle_diff(bearing, pose.yaw);
        let l = self.ramp.limits;
        if err.abs() > TURN_IN_PLACE_RAD {
            let w =
                braking_speed(err.abs(), l.angular_accel_rps2, l.max_angular_rps).max(CREEP_RPS);
            return Step::Drive(self.ramp.toward(
                Twist {
                    linear: 0.0,
                    angular: err.signum() * w,
                },
                dt_s,
            ));
        }
        let v = braking_speed(left, l.linear_accel_mps2, self.speed_mps).max(CREEP_MPS);
        // Pure pursuit: curvature 2·sin(α)/L to the look-ahead point.
        let dist = p.distance(aim).max(1e-3);
        let w = v * 2.0 * err.sin() / dist;
        // Slow down where the curve would need more turn rate than allowed.
        let scale = if w.abs() > l.max_angular_rps {
            l.max_angular_rps / w.abs()
        } else {
            1.0
        };
        Step::Drive(self.ramp.toward(
            Twist {
                linear: v * scale,
                angular: w * scale,
            },
            dt_s,
        ))
    }

    fn remaining_m(&self) -> Option<f64> {
        Some(self.remaining.max(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: VelocityLimits = VelocityLimits {
        max_linear_mps: 0.5,
        max_angular_rps: 1.0,
        linear_accel_mps2: 0.5,
        angular_accel_rps2: 2.0,
    };

    /// Integrates a unicycle under `c` at 20 Hz until done (or 120 s);
    /// returns the end pose and every command sent.
    fn run(c: &mut dyn Controller, start: Pose) -> (Pose, Vec<Twist>) {
        let dt = 0.05;
        let mut pose = start;
        let mut sent = Vec::new();
        for _ in 0..2400 {
            match c.step(pose, dt) {
                Step::Done => return (pose, sent),
                Step::Drive(t) => {
                    sent.push(t);
                    pose = Pose::new(
                        pose.x + t.linear * pose.yaw.cos() * dt,
                        pose.y + t.linear * pose.yaw.sin() * dt,
                        pose.yaw + t.angular * dt,
                    );
                }
            }
        }
        panic!("the controller never finished; at {pose:?}");
    }

    fn within_limits(sent: &[Twist]) {
        let mut last = Twist::ZERO;
        for t in sent {
            assert!(t.linear.abs() <= LIMITS.max_linear_mps + 1e-12, "{t:?}");
            assert!(t.angular.abs() <= LIMITS.max_angular_rps + 1e-12, "{t:?}");
            // Speeding up is limited by the acceleration (braking is free).
            if t.linear.abs() > last.linear.abs() {
                assert!(
                    t.linear.abs() - last.linear.abs() <= LIMITS.linear_accel_mps2 * 0.05 + 1e-9
                );
            }
            last = *t;
        }
    }

    #[test]
    fn straight_drives_its_distance_forward_and_back() {
        for d in [2.0, -1.0, 0.3] {
            let start = Pose::new(1.0, 2.0, 0.7);
            let (end, sent) = run(&mut Straight::new(start, d, 0.4, LIMITS), start);
            let moved = (end.x - start.x) * 0.7f64.cos() + (end.y - start.y) * 0.7f64.sin();
            assert!((moved - d).abs() < 0.04, "asked {d}, moved {moved}");
            within_limits(&sent);
        }
    }

    #[test]
    fn rotate_turns_its_angle_across_the_wrap() {
        for a in [std::f64::consts::PI, -1.5 * std::f64::consts::PI, 0.2] {
            let start = Pose::new(0.0, 0.0, 3.0);
            let (end, sent) = run(&mut Rotate::new(start, a, LIMITS), start);
            assert!(angle_diff(end.yaw, start.yaw + a).abs() < 0.03, "asked {a}");
            assert!(end.point().distance(start.point()) < 1e-9);
            within_limits(&sent);
        }
    }

    #[test]
    fn arc_sweeps_its_angle_on_its_circle() {
        let start = Pose::new(0.0, 0.0, 0.0);
        let (end, sent) = run(
            &mut Arc::new(start, 1.0, std::f64::consts::FRAC_PI_2, 0.4, LIMITS),
            start,
        );
        // A quarter circle to the left of radius 1 ends near (1, 1), facing +y.
        assert!(end.point().distance(Point::new(1.0, 1.0)) < 0.06, "{end:?}");
        assert!(angle_diff(end.yaw, std::f64::consts::FRAC_PI_2).abs() < 0.03);
        within_limits(&sent);
    }

    #[test]
    fn the_follower_reaches_the_goal_of_a_bent_path_even_starting_backwards() {
        let path = vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
        ];
        let start = Pose::new(0.0, 0.0, std::f64::consts::PI);
        let (end, sent) = run(&mut FollowPath::new(path, 0.5, LIMITS), start);
        assert!(end.point().distance(Point::new(2.0, 2.0)) <= GOAL_TOLERANCE_M + 1e-9);
        within_limits(&sent);
    }

    #[test]
    fn commands_are_clamped_and_never_non_finite() {
        let t = Twist {
            linear: 9.0,
            angular: f64::NAN,
        }
        .clamped(&LIMITS);
        assert_eq!(
            t,
            Twist {
                linear: 0.5,
                angular: 0.0
            }
        );
    }
}

//! The `Robot` seam (DESIGN.md §4): what the agent needs from a robot, and
//! nothing about which one it is. The simulator ([`crate::SimulatedRobot`])
//! implements it; a ROS bridge implements the same trait.

use sil_world::perception::camera::Measurement;
use sil_world::{Motion, MotionReport, Pose, Sample};
use std::ops::ControlFlow;

/// The robot's motion limits, as its configuration states them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Footprint radius, metres.
    pub radius_m: f64,
    /// Highest linear speed, m/s.
    pub max_linear_mps: f64,
    /// Speed used when none is asked for, m/s.
    pub default_linear_mps: f64,
    /// Highest angular speed, rad/s.
    pub max_angular_rps: f64,
}

/// Why a robot could not run a command.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct RobotError(pub String);

/// Object measurements (world frame, with covariance) the robot's
/// perception made at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    /// The robot's clock, seconds.
    pub t_s: f64,
    /// What was measured.
    pub measurements: Vec<Measurement>,
}

/// A mobile robot the agent can drive.
pub trait Robot: Send {
    /// Current pose in the map frame.
    fn pose(&self) -> Pose;
    /// The robot's clock, seconds.
    fn time_s(&self) -> f64;
    /// Motion limits.
    fn limits(&self) -> Limits;
    /// Runs one command; `on_progress` sees every state sample and may stop
    /// the motion by returning `Break`.
    fn execute(
        &mut self,
        command: &Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError>;
    /// The observations made since the last call, plus one at the current pose.
    fn perceive(&mut self) -> Vec<Observation>;
    /// Stops any motion now.
    fn stop(&mut self);
}

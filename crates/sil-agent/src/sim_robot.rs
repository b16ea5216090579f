//! [`SimulatedRobot`]: the simulator of `sil-world` behind the [`Robot`]
//! seam — differential drive on a simulated clock, and an RGB-D camera whose
//! detections are localised into world-frame measurements every
//! `perception_period_s` of simulated time while the robot moves.

use crate::robot::{Limits, Observation, Robot, RobotError};
use rand::rngs::StdRng;
use rand::SeedableRng;
use sil_world::perception::{Camera, NoiseConfig};
use sil_world::{Motion, MotionReport, Pose, Sample, SimRobot, World};
use std::ops::ControlFlow;
use std::sync::Arc;

/// The simulated robot with its camera.
#[derive(Debug, Clone)]
pub struct SimulatedRobot {
    sim: SimRobot,
    world: Arc<World>,
    camera: Camera,
    noise: NoiseConfig,
    rng: StdRng,
    period_s: f64,
    last_seen_s: f64,
    pending: Vec<Observation>,
}

impl SimulatedRobot {
    /// The robot of `world` at its start pose, perception noise seeded with `seed`.
    pub fn new(world: Arc<World>, seed: u64) -> Self {
        Self {
            sim: SimRobot::for_world(&world),
            camera: Camera::from_config(&world.robot().camera),
            noise: NoiseConfig::default(),
            rng: StdRng::seed_from_u64(seed),
            period_s: 0.5,
            last_seen_s: f64::NEG_INFINITY,
            pending: Vec::new(),
            world,
        }
    }

    /// The simulator (trajectory log, clock).
    pub fn sim(&self) -> &SimRobot {
        &self.sim
    }

    /// Moves the robot to `pose` if that is free space (tests, resets).
    pub fn teleport(&mut self, pose: Pose) -> bool {
        self.sim.teleport(pose)
    }

    fn observe(&mut self, pose: Pose, t_s: f64) {
        let detections = self
            .camera
            .detect(&self.world, pose, &self.noise, &mut self.rng);
        let measurements = detections
            .iter()
            .map(|d| self.camera.localize(d, pose, &self.noise))
            .collect();
        self.pending.push(Observation { t_s, measurements });
        self.last_seen_s = t_s;
    }
}

impl Robot for SimulatedRobot {
    fn pose(&self) -> Pose {
        self.sim.pose()
    }

    fn time_s(&self) -> f64 {
        self.sim.time_s()
    }

    fn limits(&self) -> Limits {
        let r = self.sim.robot();
        Limits {
            radius_m: r.radius,
            max_linear_mps: r.max_linear_speed,
            default_linear_mps: r.default_linear_speed,
            max_angular_rps: r.max_angular_speed,
        }
    }

    fn execute(
        &mut self,
        command: &Motion,
        on_progress: &mut dyn FnMut(&Sample) -> ControlFlow<()>,
    ) -> Result<MotionReport, RobotError> {
        let mut seen: Vec<(Pose, f64)> = Vec::new();
        let (period, mut last) = (self.period_s, self.last_seen_s);
        let mut step = |s: &Sample| {
            if s.t - last >= period {
                seen.push((Pose::new(s.x, s.y, s.yaw), s.t));
                last = s.t;
            }
            on_progress(s)
        };
        let report = self.sim.execute(command, &mut step);
        // Perception ran along the way: localise what the camera saw at each sampled pose.
        for (pose, t) in seen {
            self.observe(pose, t);
        }
        report.map_err(|e| RobotError(e.to_string()))
    }

    fn perceive(&mut self) -> Vec<Observation> {
        let (pose, t) = (self.sim.pose(), self.sim.time_s());
        self.observe(pose, t);
        std::mem::take(&mut self.pending)
    }

    fn stop(&mut self) {
        // The simulator moves only inside `execute`, which a progress
        // callback stops; between commands the robot stands still.
    }
}

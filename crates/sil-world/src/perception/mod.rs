//! Simulated perception through the real math.
//!
//! The camera ([`camera`]) turns every object in its field of view, in range
//! and in line of sight into a detection — class, pixel centroid, depth —
//! with seeded Gaussian noise, as SAM + CLIP would deliver a mask centroid
//! and a depth reading. The pipeline then does what the paper's does: back-
//! project through the intrinsics, transform camera → robot → world with the
//! robot's pose, and track with a Kalman filter ([`tracker`]) into a
//! semantic object map. The agent knows objects only through that map.

pub mod camera;
pub mod tracker;

pub use camera::{Camera, Detection, NoiseConfig};
pub use tracker::{SemanticMap, Track, TrackerConfig};

use crate::geometry::Pose;
use crate::World;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// Detector, localiser and tracker together, with their own seeded RNG.
#[derive(Debug, Clone)]
pub struct Perception {
    camera: Camera,
    noise: NoiseConfig,
    rng: StdRng,
    map: SemanticMap,
}

impl Perception {
    /// Perception for `world`'s robot camera, seeded.
    pub fn new(world: &World, noise: NoiseConfig, tracker: TrackerConfig, seed: u64) -> Self {
        Self {
            camera: Camera::from_config(&world.robot().camera),
            noise,
            rng: StdRng::seed_from_u64(seed),
            map: SemanticMap::new(tracker),
        }
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// One perception step at `pose` and time `t_s`: detect, localise, track.
    /// Returns this step's detections.
    pub fn step(&mut self, world: &World, pose: Pose, t_s: f64) -> Vec<Detection> {
        let detections = self.camera.detect(world, pose, &self.noise, &mut self.rng);
        let measurements: Vec<_> = detections
            .iter()
            .map(|d| self.camera.localize(d, pose, &self.noise))
            .collect();
        self.map.update(&measurements, t_s, world);
        detections
    }

    /// What has been perceived so far.
    pub fn semantic_map(&self) -> &SemanticMap {
        &self.map
    }
}

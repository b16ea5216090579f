//! The generator's ground truth: the world's own simulator driven through
//! what the human intends, with a noise-free camera, so every expectation
//! (where the robot ends, what it passed, what it could have seen, how far a
//! route is) comes from the world and never from the agent.

use rand::SeedableRng;
use sil_world::perception::{Camera, NoiseConfig};
use sil_world::{Motion, Outcome, Place, Point, Pose, Sample, SimConfig, SimRobot, World};
use std::collections::{BTreeMap, BTreeSet};
use std::ops::ControlFlow;

/// Seconds of simulated motion between two camera frames (as the agent's robot).
const FRAME_PERIOD_S: f64 = 0.5;

/// The simulated robot as the human's intent would move it.
pub struct Truth<'w> {
    world: &'w World,
    sim: SimRobot,
    camera: Camera,
    /// Object classes the camera saw, by the place the object belongs to.
    seen: BTreeMap<String, BTreeSet<String>>,
}

impl<'w> Truth<'w> {
    /// The robot of `world` at its start pose.
    pub fn new(world: &'w World) -> Self {
        Self {
            world,
            sim: SimRobot::for_world(world),
            camera: Camera::from_config(&world.robot().camera),
            seen: BTreeMap::new(),
        }
    }

    /// Where the robot is.
    pub fn pose(&self) -> Pose {
        self.sim.pose()
    }

    /// The place whose area the robot is in, if any.
    pub fn current_place(&self) -> Option<&'w Place> {
        let p = self.pose().point();
        self.world
            .places()
            .iter()
            .filter(|pl| pl.position.distance(p) <= pl.radius)
            .min_by(|a, b| a.position.distance(p).total_cmp(&b.position.distance(p)))
    }

    /// Classes seen among the objects of place `key`.
    pub fn seen_in(&self, key: &str) -> BTreeSet<String> {
        self.seen.get(key).cloned().unwrap_or_default()
    }

    fn record_frames(&mut self, frames: &[Pose]) {
        let none = NoiseConfig::none();
        // Noise-free: the generator draws nothing from it.
        let mut rng = rand::rngs::StdRng::seed_from_u64(0);
        for pose in frames {
            for d in self.camera.detect(self.world, *pose, &none, &mut rng) {
                let Some(o) = self
                    .world
                    .objects()
                    .iter()
                    .find(|o| o.class == d.class && self.camera_sees(*pose, o.x, o.y, d.depth))
                else {
                    continue;
                };
                let place = o.place.clone().or_else(|| {
                    self.world
                        .place_of(Point::new(o.x, o.y))
                        .map(|p| p.key.clone())
                });
                if let Some(place) = place {
                    self.seen.entry(place).or_default().insert(d.class.clone());
                }
            }
        }
    }

    /// Whether the object at (x, y) is the one detected at `depth` from `pose`.
    fn camera_sees(&self, pose: Pose, x: f64, y: f64, depth: f64) -> bool {
        let r = pose.inverse_transform(Point::new(x, y));
        (r.x - depth).abs() < 1e-6
    }

    /// Runs one motion; `false` when it was blocked or could not run.
    fn run(
        &mut self,
        f: impl FnOnce(&mut SimRobot, &mut dyn FnMut(&Sample) -> ControlFlow<()>) -> bool,
    ) -> bool {
        let mut frames = Vec::new();
        let mut last = f64::NEG_INFINITY;
        let ok = f(&mut self.sim, &mut |s: &Sample| {
            if s.t - last >= FRAME_PERIOD_S {
                frames.push(Pose::new(s.x, s.y, s.yaw));
                last = s.t;
            }
            ControlFlow::Continue(())
        });
        self.record_frames(&frames);
        ok
    }

    /// Drives to place `key` at the default speed.
    pub fn navigate(&mut self, key: &str) -> bool {
        self.world
            .place(key)
            .is_some_and(|p| self.navigate_to(p.position))
    }

    /// Drives to a point at the default speed.
    pub fn navigate_to(&mut self, goal: Point) -> bool {
        let speed = self.world.robot().default_linear_speed;
        self.run(|sim, step| {
            sim.execute(
                &Motion::NavigateTo {
                    goal,
                    speed_mps: speed,
                },
                step,
            )
            .is_ok_and(|r| r.outcome == Outcome::Completed)
        })
    }

    /// Drives to the free point nearest `target` within `within_m` (beside
    /// an object); `false` when there is none or it cannot be reached.
    pub fn approach(&mut self, target: Point, within_m: f64) -> bool {
        let speed = self.world.robot().default_linear_speed;
        self.run(|sim, step| {
            sim.execute(
                &Motion::Approach {
                    target,
                    within_m,
                    speed_mps: speed,
                },
                step,
            )
            .is_ok_and(|r| r.outcome == Outcome::Completed)
        })
    }

    /// Drives straight (negative: backwards); `false` if blocked.
    pub fn straight(&mut self, distance_m: f64) -> bool {
        let motion = Motion::Straight {
            distance_m,
            speed_mps: self.world.robot().default_linear_speed,
        };
        self.motion(&motion)
    }

    /// Rotates on the spot, counter-clockwise positive.
    pub fn rotate(&mut self, deg: f64) -> bool {
        self.motion(&Motion::Rotate {
            angle_rad: deg.to_radians(),
        })
    }

    /// Drives a circle of `radius_m`, curving left.
    pub fn circle(&mut self, radius_m: f64) -> bool {
        self.motion(&Motion::Arc {
            radius_m,
            angle_rad: std::f64::consts::TAU,
            speed_mps: self.world.robot().default_linear_speed,
        })
    }

    fn motion(&mut self, motion: &Motion) -> bool {
        self.run(|sim, step| {
            sim.execute(motion, step)
                .is_ok_and(|r| r.outcome == Outcome::Completed)
        })
    }

    /// Length of the route the robot's planner finds between two points, metres
    /// (with the simulator's comfort margin, as `navigate` drives it).
    pub fn route_m(&self, from: Point, to: Point) -> Option<f64> {
        let r = self.world.robot().radius;
        let margin = SimConfig::default().comfort_margin_m;
        sil_world::plan(self.world.map(), from, to, r + margin)
            .or_else(|_| sil_world::plan(self.world.map(), from, to, r))
            .ok()
            .map(|p| p.length_m)
    }

    /// Whether the robot's footprint fits at `p`, with `margin_m` to spare.
    pub fn free_at(&self, p: Point, margin_m: f64) -> bool {
        self.world.map().contains(p)
            && self.world.map().clearance_at(p) >= self.world.robot().radius + margin_m
    }
}

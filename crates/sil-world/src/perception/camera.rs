//! A pinhole RGB-D camera mounted on the robot, looking along its heading.
//!
//! Frames: world (REP 103, z up); robot = world rotated by the robot's yaw at
//! its position, camera optical centre at `(0, 0, mount_height)`; optical
//! frame (REP 103 `_optical`): z forward, x right, y down. So a point
//! `(x_r, y_r, z_r)` in the robot frame is `(−y_r, −(z_r − h), x_r)` optically,
//! and projects to `u = fx·X/Z + cx`, `v = fy·Y/Z + cy`, depth `Z`.

use crate::geometry::{Point, Pose};
use crate::robot::{CameraConfig, Intrinsics};
use crate::visibility::object_visible;
use crate::World;
use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

/// Noise of the simulated detector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseConfig {
    /// Standard deviation of the pixel centroid, pixels (default 2.0).
    pub pixel_px: f64,
    /// Standard deviation of depth relative to depth (default 0.01, i.e. 1 %).
    pub depth_rel: f64,
    /// Additional absolute depth standard deviation, metres (default 0.01).
    pub depth_abs_m: f64,
}

impl Default for NoiseConfig {
    fn default() -> Self {
        Self {
            pixel_px: 2.0,
            depth_rel: 0.01,
            depth_abs_m: 0.01,
        }
    }
}

impl NoiseConfig {
    /// No noise at all.
    pub fn none() -> Self {
        Self {
            pixel_px: 0.0,
            depth_rel: 0.0,
            depth_abs_m: 0.0,
        }
    }

    fn depth_sigma(&self, depth: f64) -> f64 {
        self.depth_abs_m + self.depth_rel * depth
    }
}

/// What the detector reports for one object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Detection {
    /// Class label.
    pub class: String,
    /// Pixel column of the mask centroid.
    pub u: f64,
    /// Pixel row of the mask centroid.
    pub v: f64,
    /// Depth along the optical axis, metres.
    pub depth: f64,
}

/// A localised detection: world position and its covariance.
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// Class label.
    pub class: String,
    /// World position (x, y, z).
    pub position: Vector3<f64>,
    /// Covariance of `position`, m².
    pub covariance: Matrix3<f64>,
}

/// The camera model.
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    /// Pinhole intrinsics.
    pub intrinsics: Intrinsics,
    /// Farthest depth reported, metres.
    pub range_m: f64,
    /// Height of the optical centre, metres.
    pub mount_height_m: f64,
}

impl Camera {
    /// The camera of a robot description.
    pub fn from_config(c: &CameraConfig) -> Self {
        Self {
            intrinsics: c.intrinsics(),
            range_m: c.range_m,
            mount_height_m: c.mount_height_m,
        }
    }

    /// A world point in the optical frame of the camera on a robot at `pose`.
    pub fn optical_from_world(&self, pose: Pose, p: Vector3<f64>) -> Vector3<f64> {
        let r = pose.inverse_transform(Point::new(p.x, p.y));
        Vector3::new(-r.y, -(p.z - self.mount_height_m), r.x)
    }

    /// An optical-frame point in the world frame (inverse of [`optical_from_world`](Self::optical_from_world)).
    pub fn world_from_optical(&self, pose: Pose, o: Vector3<f64>) -> Vector3<f64> {
        let w = pose.transform(Point::new(o.z, -o.x));
        Vector3::new(w.x, w.y, self.mount_height_m - o.y)
    }

    /// Projects an optical-frame point to `(u, v, depth)`; `None` behind the camera.
    pub fn project(&self, o: Vector3<f64>) -> Option<(f64, f64, f64)> {
        if o.z <= 1e-6 {
            return None;
        }
        let k = &self.intrinsics;
        Some((k.fx * o.x / o.z + k.cx, k.fy * o.y / o.z + k.cy, o.z))
    }

    /// Back-projects a pixel with depth to the optical frame.
    pub fn back_project(&self, u: f64, v: f64, depth: f64) -> Vector3<f64> {
        let k = &self.intrinsics;
        Vector3::new((u - k.cx) * depth / k.fx, (v - k.cy) * depth / k.fy, depth)
    }

    fn in_image(&self, u: f64, v: f64) -> bool {
        let k = &self.intrinsics;
        (0.0..f64::from(k.width)).contains(&u) && (0.0..f64::from(k.height)).contains(&v)
    }

    /// Detections of every object in view from a robot at `pose`.
    pub fn detect(
        &self,
        world: &World,
        pose: Pose,
        noise: &NoiseConfig,
        rng: &mut impl Rng,
    ) -> Vec<Detection> {
        let eye = pose.point();
        let mut out = Vec::new();
        for (i, o) in world.objects().iter().enumerate() {
            let optical = self.optical_from_world(pose, Vector3::new(o.x, o.y, o.z));
            let Some((u, v, depth)) = self.project(optical) else {
                continue;
            };
            if depth > self.range_m || !self.in_image(u, v) || !object_visible(world, eye, i) {
                continue;
            }
            let gauss = |sigma: f64, rng: &mut dyn rand::RngCore| -> f64 {
                Normal::new(0.0, sigma).map_or(0.0, |n| n.sample(rng))
            };
            let (u, v, depth) = if noise.pixel_px > 0.0 || noise.depth_sigma(depth) > 0.0 {
                (
                    u + gauss(noise.pixel_px, rng),
                    v + gauss(noise.pixel_px, rng),
                    (depth + gauss(noise.depth_sigma(depth), rng)).max(0.05),
                )
            } else {
                (u, v, depth)
            };
            out.push(Detection {
                class: o.class.clone(),
                u,
                v,
                depth,
            });
        }
        out
    }

    /// Back-projects a detection into the world with a first-order covariance:
    /// pixel noise and depth noise propagated through the back-projection's
    /// Jacobian, then rotated into the world frame.
    pub fn localize(&self, d: &Detection, pose: Pose, noise: &NoiseConfig) -> Measurement {
        let k = &self.intrinsics;
        let o = self.back_project(d.u, d.v, d.depth);
        let position = self.world_from_optical(pose, o);
        // ∂(X, Y, Z)/∂(u, v, depth) in the optical frame.
        let j = Matrix3::new(
            d.depth / k.fx,
            0.0,
            (d.u - k.cx) / k.fx,
            0.0,
            d.depth / k.fy,
            (d.v - k.cy) / k.fy,
            0.0,
            0.0,
            1.0,
        );
        // A floor keeps the filter well-conditioned when noise is switched off.
        let sp = noise.pixel_px.max(0.5);
        let sd = noise.depth_sigma(d.depth).max(0.005);
        let s = Matrix3::from_diagonal(&Vector3::new(sp * sp, sp * sp, sd * sd));
        let cov_optical = j * s * j.transpose();
        // world_from_optical rotation: optical (x right, y down, z fwd) → robot → world.
        let (sn, cs) = pose.yaw.sin_cos();
        let robot_from_optical = Matrix3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0);
        let world_from_robot = Matrix3::new(cs, -sn, 0.0, sn, cs, 0.0, 0.0, 0.0, 1.0);
        let r = world_from_robot * robot_from_optical;
        Measurement {
            class: d.class.clone(),
            position,
            covariance: r * cov_optical * r.transpose(),
        }
    }
}

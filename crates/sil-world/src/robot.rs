//! The robot's description (`robot.yaml`), with documented defaults for
//! every field so a world directory may leave the file out.

use crate::geometry::Pose;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Robot geometry, limits, start pose and camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotConfig {
    /// Footprint radius, metres (default 0.25).
    pub radius: f64,
    /// Highest linear speed, m/s (default 1.0).
    pub max_linear_speed: f64,
    /// Speed used when a command names none, m/s (default 0.5).
    pub default_linear_speed: f64,
    /// Highest turn rate, rad/s (default 1.5).
    pub max_angular_speed: f64,
    /// Highest linear acceleration of a real robot's controllers
    /// (`sil ros`), m/s² (default 0.5).
    pub max_linear_accel: f64,
    /// Highest angular acceleration of a real robot's controllers, rad/s² (default 2.0).
    pub max_angular_accel: f64,
    /// Start pose in the world frame (yaw in radians); default the origin, facing +x.
    pub start: Pose,
    /// The RGB-D camera.
    pub camera: CameraConfig,
}

impl Default for RobotConfig {
    fn default() -> Self {
        Self {
            radius: 0.25,
            max_linear_speed: 1.0,
            default_linear_speed: 0.5,
            max_angular_speed: 1.5,
            max_linear_accel: 0.5,
            max_angular_accel: 2.0,
            start: Pose::default(),
            camera: CameraConfig::default(),
        }
    }
}

/// A pinhole RGB-D camera looking along the robot's heading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CameraConfig {
    /// Horizontal field of view, degrees (default 69.4, an Intel RealSense D435's colour camera).
    pub hfov_deg: f64,
    /// Farthest depth it reports, metres (default 6.0).
    pub range_m: f64,
    /// Image width, pixels (default 640).
    pub width: u32,
    /// Image height, pixels (default 480).
    pub height: u32,
    /// Focal length in pixels; default from `hfov_deg` and `width`.
    pub fx: Option<f64>,
    /// Focal length in pixels; default `fx`.
    pub fy: Option<f64>,
    /// Principal point; default the image centre.
    pub cx: Option<f64>,
    /// Principal point; default the image centre.
    pub cy: Option<f64>,
    /// Height of the optical centre above the floor, metres (default 1.0).
    pub mount_height_m: f64,
}

impl Default for CameraConfig {
    fn default() -> Self {
        Self {
            hfov_deg: 69.4,
            range_m: 6.0,
            width: 640,
            height: 480,
            fx: None,
            fy: None,
            cx: None,
            cy: None,
            mount_height_m: 1.0,
        }
    }
}

/// Resolved pinhole intrinsics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intrinsics {
    /// Focal lengths, pixels.
    pub fx: f64,
    /// Focal lengths, pixels.
    pub fy: f64,
    /// Principal point, pixels.
    pub cx: f64,
    /// Principal point, pixels.
    pub cy: f64,
    /// Image size, pixels.
    pub width: u32,
    /// Image size, pixels.
    pub height: u32,
}

impl CameraConfig {
    /// The intrinsics, filling defaults from the field of view and image size.
    pub fn intrinsics(&self) -> Intrinsics {
        let fx = self.fx.unwrap_or_else(|| {
            f64::from(self.width) / 2.0 / (self.hfov_deg.to_radians() / 2.0).tan()
        });
        Intrinsics {
            fx,
            fy: self.fy.unwrap_or(fx),
            cx: self.cx.unwrap_or(f64::from(self.width) / 2.0),
            cy: self.cy.unwrap_or(f64::from(self.height) / 2.0),
            width: self.width,
            height: self.height,
        }
    }
}

impl RobotConfig {
    /// Parses `robot.yaml` and checks every value.
    pub fn parse(text: &str, path: &Path) -> Result<Self> {
        let cfg: RobotConfig = crate::yaml::parse(text, path)?;
        cfg.validate(path)?;
        Ok(cfg)
    }

    /// Checks every value; errors name `path` and the field.
    pub fn validate(&self, path: &Path) -> Result<()> {
        let positive = [
            ("radius", self.radius),
            ("max_linear_speed", self.max_linear_speed),
            ("default_linear_speed", self.default_linear_speed),
            ("max_angular_speed", self.max_angular_speed),
            ("max_linear_accel", self.max_linear_accel),
            ("max_angular_accel", self.max_angular_accel),
            ("camera.hfov_deg", self.camera.hfov_deg),
            ("camera.range_m", self.camera.range_m),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::entry(
                    path,
                    name,
                    format!("must be a positive number, got {v}"),
                ));
            }
        }
        if self.default_linear_speed > self.max_linear_speed {
            return Err(Error::entry(
                path,
                "default_linear_speed",
                "exceeds max_linear_speed",
            ));
        }
        if self.camera.hfov_deg >= 180.0 || self.camera.width == 0 || self.camera.height == 0 {
            return Err(Error::entry(
                path,
                "camera",
                "needs hfov_deg < 180 and a non-empty image",
            ));
        }
        if !self.start.is_finite() || !self.camera.mount_height_m.is_finite() {
            return Err(Error::entry(path, "start", "must be finite"));
        }
        Ok(())
    }
}

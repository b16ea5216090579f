//! The perception seam: detections from an external detector on
//! `/sil_detections` (std_msgs/String, JSON) become the same world-frame
//! measurements the simulator's camera makes, and reach the agent's
//! semantic map through [`sil_agent::Robot::perceive`].
//!
//! A message is one detection or a list of them. Each detection is either
//! a point in a named frame,
//! `{"label": "cup", "x": 1.2, "y": 0.4, "z": 0.8, "frame": "map", "confidence": 0.9}`
//! (`frame`: `map`, the odometry frame, or the robot's `base_link` /
//! `base_footprint`), or a pixel of the robot's camera with its depth,
//! `{"label": "cup", "u": 320, "v": 240, "depth": 2.1, "confidence": 0.9}`,
//! back-projected with the camera of `robot.yaml` exactly as the
//! simulator's detections are. Unknown keys and frames are errors.

use crate::base::{compose, Base, MAP_FRAME};
use crate::error::{unreadable, Result};
use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;
use sil_agent::Observation;
use sil_world::perception::camera::{Detection, Measurement};
use sil_world::perception::{Camera, NoiseConfig};
use sil_world::Pose;
use std::sync::{Arc, Mutex};

/// One detection as the detector sends it.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Wire {
    label: String,
    #[serde(default)]
    confidence: Option<f64>,
    #[serde(default)]
    frame: Option<String>,
    #[serde(default)]
    x: Option<f64>,
    #[serde(default)]
    y: Option<f64>,
    #[serde(default)]
    z: Option<f64>,
    #[serde(default)]
    u: Option<f64>,
    #[serde(default)]
    v: Option<f64>,
    #[serde(default)]
    depth: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum Message {
    One(Wire),
    Many(Vec<Wire>),
}

/// Position standard deviation of a point detection at full confidence, metres.
const POINT_SIGMA_M: f64 = 0.05;
/// Detections below this confidence are dropped.
const MIN_CONFIDENCE: f64 = 0.05;

/// Detections received and not yet taken by the agent.
#[derive(Debug, Clone, Default)]
pub struct Detections(Arc<Mutex<Vec<Observation>>>);

impl Detections {
    /// The observations received since the last call.
    pub fn take(&self) -> Vec<Observation> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// Reads one message; returns how many detections it added.
    pub fn receive(&self, json: &str, base: &Base, camera: &Camera) -> Result<usize> {
        let wires = match serde_json::from_str::<Message>(json) {
            Ok(Message::One(w)) => vec![w],
            Ok(Message::Many(ws)) => ws,
            Err(_) => {
                // Parse again as one detection for the precise message.
                let e = serde_json::from_str::<Wire>(json)
                    .err()
                    .map_or_else(|| "not a detection".to_string(), |e| e.to_string());
                return Err(unreadable(format!("a detection could not be read: {e}")));
            }
        };
        let (robot, _, _) = base.state().ok_or_else(|| {
            unreadable("a detection came before any odometry: the robot's pose is unknown")
        })?;
        let odom_frame = base.odometry_frame();
        let mut measurements = Vec::new();
        for w in wires {
            if let Some(m) = measurement(&w, robot, base, &odom_frame, camera)? {
                measurements.push(m);
            }
        }
        let n = measurements.len();
        self.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(Observation {
                t_s: base.time_s(),
                measurements,
            });
        Ok(n)
    }
}

fn measurement(
    w: &Wire,
    robot: Pose,
    base: &Base,
    odom_frame: &str,
    camera: &Camera,
) -> Result<Option<Measurement>> {
    let label = w.label.trim().to_lowercase();
    if label.is_empty() {
        return Err(unreadable("a detection has an empty label"));
    }
    let confidence = w.confidence.unwrap_or(1.0);
    if !(0.0..=1.0).contains(&confidence) {
        return Err(unreadable(format!(
            "`confidence` must be in [0, 1], got {confidence} ({label})"
        )));
    }
    if confidence < MIN_CONFIDENCE {
        return Ok(None);
    }
    let finite = |x: Option<f64>, k: &str| match x {
        Some(v) if v.is_finite() => Ok(Some(v)),
        Some(v) => Err(unreadable(format!(
            "`{k}` must be a finite number, got {v} ({label})"
        ))),
        None => Ok(None),
    };
    let point = (finite(w.x, "x")?, finite(w.y, "y")?, finite(w.z, "z")?);
    let pixel = (
        finite(w.u, "u")?,
        finite(w.v, "v")?,
        finite(w.depth, "depth")?,
    );
    match (point, pixel) {
        ((Some(x), Some(y), z), (None, None, None)) => {
            let frame = w.frame.as_deref().unwrap_or(MAP_FRAME).trim_start_matches('/');
            let in_map = if frame == MAP_FRAME {
                Pose::new(x, y, 0.0)
            } else if frame == odom_frame {
                compose(base.map_from_odom(), Pose::new(x, y, 0.0))
            } else if frame == "base_link" || frame == "base_footprint" {
                compose(robot, Pose::new(x, y, 0.0))
            } else {
                return Err(unreadable(format!(
                    "unknown frame {frame:?} ({label}): use {MAP_FRAME}, {odom_frame}, base_link or base_footprint"
                )));
            };
            let s = POINT_SIGMA_M / confidence;
            Ok(Some(Measurement {
                class: label,
                position: Vector3::new(in_map.x, in_map.y, z.unwrap_or(0.0)),
                covariance: Matrix3::from_diagonal_element(s * s),
            }))
        }
        ((None, None, None), (Some(u), Some(v), Some(depth))) => {
            if w.frame.is_some() {
                return Err(unreadable(format!(
                    "a pixel detection is in the robot's camera; `frame` is not used ({label})"
                )));
            }
            if depth <= 0.0 {
                return Err(unreadable(format!("`depth` must be positive, got {depth} ({label})")));
            }
            let d = Detection {
                class: label,
                u,
                v,
                depth,
            };
            Ok(Some(camera.localize(&d, robot, &NoiseConfig::default())))
        }
        _ => Err(unreadable(format!(
            "a detection needs either x and y (with an optional z and frame) or u, v and depth ({label})"
        ))),
    }
}

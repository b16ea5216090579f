//! Planar geometry in the world frame (REP 103: x forward, y left, yaw
//! counter-clockwise from +x, radians).

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// A point in the world frame, metres.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}

impl Point {
    /// A point at `(x, y)`.
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }

    /// Euclidean distance to `other`.
    pub fn distance(self, other: Point) -> f64 {
        (self.x - other.x).hypot(self.y - other.y)
    }

    /// Both coordinates finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

/// A planar pose: position and heading.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians, counter-clockwise from +x, in (-π, π].
    pub yaw: f64,
}

impl Pose {
    /// A pose at `(x, y)` facing `yaw` (normalised).
    pub fn new(x: f64, y: f64, yaw: f64) -> Self {
        Self {
            x,
            y,
            yaw: normalize_angle(yaw),
        }
    }

    /// The position.
    pub fn point(self) -> Point {
        Point::new(self.x, self.y)
    }

    /// All fields finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.yaw.is_finite()
    }

    /// Maps a point given in this pose's frame to the parent frame
    /// (`parent_from_self · p`).
    pub fn transform(self, p: Point) -> Point {
        let (s, c) = self.yaw.sin_cos();
        Point::new(self.x + c * p.x - s * p.y, self.y + s * p.x + c * p.y)
    }

    /// Maps a point in the parent frame into this pose's frame (`self_from_parent · p`).
    pub fn inverse_transform(self, p: Point) -> Point {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (p.x - self.x, p.y - self.y);
        Point::new(c * dx + s * dy, -s * dx + c * dy)
    }
}

/// An angle in (-π, π].
pub fn normalize_angle(a: f64) -> f64 {
    let mut a = a % TAU;
    if a <= -PI {
        a += TAU;
    } else if a > PI {
        a -= TAU;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_normalise_into_half_open_interval() {
        assert!((normalize_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI) - PI).abs() < 1e-12);
        assert!((normalize_angle(-PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((normalize_angle(TAU + 0.1) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn transform_round_trips() {
        let pose = Pose::new(1.0, 2.0, 0.7);
        let p = Point::new(-0.3, 4.0);
        let q = pose.inverse_transform(pose.transform(p));
        assert!(p.distance(q) < 1e-12);
        // Facing +y, a point 1 m ahead is at (x, y + 1).
        let up = Pose::new(0.0, 0.0, PI / 2.0).transform(Point::new(1.0, 0.0));
        assert!(up.distance(Point::new(0.0, 1.0)) < 1e-12);
    }
}

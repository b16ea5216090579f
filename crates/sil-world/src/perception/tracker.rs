//! Kalman tracking of static objects into a semantic object map.
//!
//! Each track's state is the object's 3-D position with a constant-position
//! motion model (objects in an office stand still; a small process noise lets
//! a moved object be followed). A measurement is associated with the nearest
//! track of the same class whose Mahalanobis distance passes the χ² gate, and
//! a Euclidean gate bounds that; otherwise it starts a new track.

use super::camera::Measurement;
use crate::geometry::Point;
use crate::World;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Tracker settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerConfig {
    /// χ² gate on the squared Mahalanobis distance, 3 degrees of freedom
    /// (default 11.34, the 99 % quantile).
    pub gate_chi2: f64,
    /// Euclidean gate, metres (default 1.0).
    pub gate_m: f64,
    /// Process noise per update, standard deviation in metres (default 0.005).
    pub process_noise_m: f64,
}

impl Default for TrackerConfig {
    fn default() -> Self {
        Self {
            gate_chi2: 11.34,
            gate_m: 1.0,
            process_noise_m: 0.005,
        }
    }
}

/// A tracked object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Track {
    /// Stable id (order of creation).
    pub id: usize,
    /// Class label.
    pub class: String,
    /// Estimated position (x, y, z), world frame.
    pub position: [f64; 3],
    /// Covariance of the position, row-major 3×3, m².
    pub covariance: [[f64; 3]; 3],
    /// Key of the place it is in.
    pub place: Option<String>,
    /// How many detections were fused.
    pub times_seen: usize,
    /// First and last time seen, seconds of simulated time.
    pub first_seen_s: f64,
    /// Last time seen.
    pub last_seen_s: f64,
    #[serde(skip)]
    mean: Vector3<f64>,
    #[serde(skip)]
    cov: Matrix3<f64>,
}

/// A track as written: its public fields (the filter state follows from them).
#[derive(Deserialize)]
struct TrackRecord {
    id: usize,
    class: String,
    position: [f64; 3],
    covariance: [[f64; 3]; 3],
    place: Option<String>,
    times_seen: usize,
    first_seen_s: f64,
    last_seen_s: f64,
}

impl<'de> Deserialize<'de> for Track {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let r = TrackRecord::deserialize(d)?;
        let finite = r
            .position
            .iter()
            .chain(r.covariance.iter().flatten())
            .all(|v| v.is_finite());
        if !finite {
            return Err(serde::de::Error::custom("a track with a non-finite number"));
        }
        Ok(Self {
            mean: Vector3::from(r.position),
            cov: Matrix3::from_fn(|i, j| r.covariance[i][j]),
            id: r.id,
            class: r.class,
            position: r.position,
            covariance: r.covariance,
            place: r.place,
            times_seen: r.times_seen,
            first_seen_s: r.first_seen_s,
            last_seen_s: r.last_seen_s,
        })
    }
}

impl Track {
    /// The estimated position.
    pub fn mean(&self) -> Vector3<f64> {
        self.mean
    }

    /// The covariance.
    pub fn cov(&self) -> Matrix3<f64> {
        self.cov
    }

    fn sync(&mut self) {
        self.position = [self.mean.x, self.mean.y, self.mean.z];
        for r in 0..3 {
            for c in 0..3 {
                self.covariance[r][c] = self.cov[(r, c)];
            }
        }
    }
}

/// Every object perceived so far.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SemanticMap {
    tracks: Vec<Track>,
    #[serde(skip)]
    config: TrackerConfig,
}

impl SemanticMap {
    /// An empty map.
    pub fn new(config: TrackerConfig) -> Self {
        Self {
            tracks: Vec::new(),
            config,
        }
    }

    /// A map holding `tracks` (as saved by a session before), ids renumbered
    /// in order.
    pub fn from_tracks(mut tracks: Vec<Track>, config: TrackerConfig) -> Self {
        for (i, t) in tracks.iter_mut().enumerate() {
            t.id = i;
        }
        Self { tracks, config }
    }

    /// The tracks, in order of creation.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// Tracks in place `key`.
    pub fn in_place<'a>(&'a self, key: &'a str) -> impl Iterator<Item = &'a Track> + 'a {
        self.tracks
            .iter()
            .filter(move |t| t.place.as_deref() == Some(key))
    }

    /// Fuses one step's measurements taken at time `t_s`.
    pub fn update(&mut self, measurements: &[Measurement], t_s: f64, world: &World) {
        let q = Matrix3::identity() * self.config.process_noise_m.powi(2);
        let mut used = vec![false; self.tracks.len()];
        for m in measurements {
            let best = self
                .tracks
                .iter()
                .enumerate()
                .filter(|(i, t)| !used[*i] && t.class == m.class)
                .filter_map(|(i, t)| {
                    let s = t.cov + q + m.covariance;
                    let innovation = m.position - t.mean;
                    let d2 = s
                        .try_inverse()
                        .map(|si| (innovation.transpose() * si * innovation)[0])?;
                    (d2 <= self.config.gate_chi2 && innovation.norm() <= self.config.gate_m)
                        .then_some((i, d2))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((i, _)) => {
                    used[i] = true;
                    let t = &mut self.tracks[i];
                    let p = t.cov + q;
                    let s = p + m.covariance;
                    if let Some(si) = s.try_inverse() {
                        let gain = p * si;
                        t.mean += gain * (m.position - t.mean);
                        t.cov = (Matrix3::identity() - gain) * p;
                    }
                    t.times_seen += 1;
                    t.last_seen_s = t_s;
                    t.place = world
                        .place_of(Point::new(t.mean.x, t.mean.y))
                        .map(|p| p.key.clone());
                    t.sync();
                }
                None => {
                    let mut t = Track {
                        id: self.tracks.len(),
                        class: m.class.clone(),
                        position: [0.0; 3],
                        covariance: [[0.0; 3]; 3],
                        place: world
                            .place_of(Point::new(m.position.x, m.position.y))
                            .map(|p| p.key.clone()),
                        times_seen: 1,
                        first_seen_s: t_s,
                        last_seen_s: t_s,
                        mean: m.position,
                        cov: m.covariance,
                    };
                    t.sync();
                    self.tracks.push(t);
                    used.push(true);
                }
            }
        }
    }
}

//! Where the robot can get to: the cells connected to the start through
//! cells where its footprint fits (the planner's rule: clearance above
//! [`crate::safety_radius`]), and the reachable cell nearest a point.
//!
//! The planner moves 8-connected without cutting corners, which connects
//! exactly what 4-connected moves connect, so a 4-connected flood fill
//! finds the same region.

use crate::geometry::Point;
use crate::map::OccupancyMap;

/// The cells reachable from one start cell.
pub(crate) struct Reach<'m> {
    map: &'m OccupancyMap,
    reachable: Vec<bool>,
}

impl<'m> Reach<'m> {
    /// Flood-fills from `start` over cells with clearance above `safe` (the
    /// start cell itself is always included, as the planner allows it).
    pub(crate) fn from(map: &'m OccupancyMap, start: (usize, usize), safe: f64) -> Self {
        let (w, h) = (map.width(), map.height());
        let mut reachable = vec![false; w * h];
        let first = map.index(start.0, start.1);
        let mut stack = vec![first];
        reachable[first] = true;
        while let Some(i) = stack.pop() {
            let (c, r) = (i % w, i / w);
            let mut visit = |n: usize| {
                if !reachable[n] && map.clearance(n % w, n / w) > safe {
                    reachable[n] = true;
                    stack.push(n);
                }
            };
            if c > 0 {
                visit(i - 1);
            }
            if c + 1 < w {
                visit(i + 1);
            }
            if r > 0 {
                visit(i - w);
            }
            if r + 1 < h {
                visit(i + w);
            }
        }
        Self { map, reachable }
    }

    /// Whether cell `(col, row)` is reachable.
    pub(crate) fn contains(&self, col: usize, row: usize) -> bool {
        col < self.map.width()
            && row < self.map.height()
            && self.reachable[self.map.index(col, row)]
    }

    /// The centre of the reachable cell nearest `p`, and its distance; within
    /// `within_m` when given (searching only that disk), else anywhere.
    pub(crate) fn nearest(&self, p: Point, within_m: Option<f64>) -> Option<(Point, f64)> {
        let map = self.map;
        let local = map.origin().inverse_transform(p);
        let (fc, fr) = (local.x / map.resolution(), local.y / map.resolution());
        let (w, h) = (map.width() as i64, map.height() as i64);
        let (c0, r0) = (fc.floor() as i64, fr.floor() as i64);
        let reach = within_m.map(|m| (m / map.resolution()).ceil() as i64);
        let (cols, rows) = match reach {
            Some(k) => (
                (c0 - k).max(0)..(c0 + k + 1).min(w),
                (r0 - k).max(0)..(r0 + k + 1).min(h),
            ),
            None => (0..w, 0..h),
        };
        let mut best: Option<((usize, usize), f64)> = None;
        for r in rows {
            for c in cols.clone() {
                if !self.reachable[map.index(c as usize, r as usize)] {
                    continue;
                }
                let (dx, dy) = (c as f64 + 0.5 - fc, r as f64 + 0.5 - fr);
                let d2 = dx * dx + dy * dy;
                if best.is_none_or(|(_, b)| d2 < b) {
                    best = Some(((c as usize, r as usize), d2));
                }
            }
        }
        let ((c, r), _) = best?;
        let at = map.cell_center(c, r);
        let d = at.distance(p);
        match within_m {
            Some(m) if d > m => None,
            _ => Some((at, d)),
        }
    }
}

//! Global path planning: A* on an 8-connected grid whose cells are kept only
//! where the robot's disk fits (the map inflated by the robot radius plus one
//! cell diagonal, so a planned path never brings the footprint into an
//! occupied cell), then line-of-sight smoothing.

use crate::geometry::Point;
use crate::map::{Cell, OccupancyMap};
use serde::Serialize;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A planned path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Path {
    /// Waypoints from start to goal (start and goal included).
    pub waypoints: Vec<Point>,
    /// Length along the waypoints, metres.
    pub length_m: f64,
}

impl Path {
    /// Time to drive the path at `speed_mps` (rotations not counted), seconds.
    pub fn eta_s(&self, speed_mps: f64) -> f64 {
        self.length_m / speed_mps
    }
}

/// Which end of a request is at fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// The start.
    Start,
    /// The goal.
    Goal,
}

/// Why no path exists.
#[derive(Debug, Clone, PartialEq, thiserror::Error, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum NoPath {
    /// A coordinate is NaN or infinite.
    #[error("the {end:?} has a non-finite coordinate")]
    NonFinite {
        /// Which end.
        end: End,
    },
    /// A point lies outside the map.
    #[error("the {end:?} ({x:.2}, {y:.2}) lies outside the map")]
    OutsideMap {
        /// Which end.
        end: End,
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
    /// A point lies in an obstacle, or too close to one for the robot to stand there.
    #[error(
        "the {end:?} ({x:.2}, {y:.2}) lies inside an obstacle or too close to one for the robot"
    )]
    InObstacle {
        /// Which end.
        end: End,
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
    /// Start and goal are both free but not connected through space the robot fits in.
    #[error("no free path from ({from_x:.2}, {from_y:.2}) to ({to_x:.2}, {to_y:.2})")]
    Unreachable {
        /// Start x.
        from_x: f64,
        /// Start y.
        from_y: f64,
        /// Goal x.
        to_x: f64,
        /// Goal y.
        to_y: f64,
    },
}

/// How far a goal that lies too close to an obstacle may be moved to a cell
/// where the robot fits, metres.
pub const GOAL_SNAP_M: f64 = 0.5;

/// The clearance a cell needs for the robot's centre: radius plus one cell
/// diagonal (clearance is measured between cell centres).
pub fn safety_radius(map: &OccupancyMap, robot_radius: f64) -> f64 {
    robot_radius + map.resolution() * std::f64::consts::SQRT_2
}

/// Plans a path for a disk robot of `robot_radius` from `from` to `to`.
pub fn plan(map: &OccupancyMap, from: Point, to: Point, robot_radius: f64) -> Result<Path, NoPath> {
    let safe = safety_radius(map, robot_radius);
    let start = endpoint(map, from, End::Start)?;
    let goal_cell = endpoint(map, to, End::Goal)?;
    let goal = if map.is_free_for(goal_cell.0, goal_cell.1, safe) {
        goal_cell
    } else {
        snap(map, goal_cell, safe).ok_or(NoPath::InObstacle {
            end: End::Goal,
            x: to.x,
            y: to.y,
        })?
    };
    let cells = astar(map, start, goal, safe).ok_or(NoPath::Unreachable {
        from_x: from.x,
        from_y: from.y,
        to_x: to.x,
        to_y: to.y,
    })?;
    let goal_point = if goal == goal_cell {
        to
    } else {
        map.cell_center(goal.0, goal.1)
    };
    let waypoints = smooth(map, from, goal_point, &cells, safe);
    let length_m = waypoints.windows(2).map(|w| w[0].distance(w[1])).sum();
    Ok(Path {
        waypoints,
        length_m,
    })
}

fn endpoint(map: &OccupancyMap, p: Point, end: End) -> Result<(usize, usize), NoPath> {
    if !p.is_finite() {
        return Err(NoPath::NonFinite { end });
    }
    let cell = map.cell_of(p).ok_or(NoPath::OutsideMap {
        end,
        x: p.x,
        y: p.y,
    })?;
    if map.cell(cell.0, cell.1) != Cell::Free {
        return Err(NoPath::InObstacle {
            end,
            x: p.x,
            y: p.y,
        });
    }
    Ok(cell)
}

/// The nearest cell within [`GOAL_SNAP_M`] where the robot fits.
fn snap(map: &OccupancyMap, (c0, r0): (usize, usize), safe: f64) -> Option<(usize, usize)> {
    let reach = (GOAL_SNAP_M / map.resolution()).ceil() as i64;
    let mut best: Option<((usize, usize), i64)> = None;
    for dr in -reach..=reach {
        for dc in -reach..=reach {
            let d2 = dc * dc + dr * dr;
            if d2 > reach * reach || best.is_some_and(|(_, b)| b <= d2) {
                continue;
            }
            let (c, r) = (c0 as i64 + dc, r0 as i64 + dr);
            if c >= 0 && r >= 0 && map.is_free_for(c as usize, r as usize, safe) {
                best = Some(((c as usize, r as usize), d2));
            }
        }
    }
    best.map(|(cell, _)| cell)
}

/// A* over cells whose clearance exceeds `safe` (the start cell is allowed
/// anyway, so a robot that stopped close to a wall can still leave).
fn astar(
    map: &OccupancyMap,
    start: (usize, usize),
    goal: (usize, usize),
    safe: f64,
) -> Option<Vec<(usize, usize)>> {
    let (w, h) = (map.width(), map.height());
    let idx = |c: usize, r: usize| r * w + c;
    let (s, g) = (idx(start.0, start.1), idx(goal.0, goal.1));
    let mut cost = vec![f32::INFINITY; w * h];
    let mut parent = vec![u32::MAX; w * h];
    let mut closed = vec![false; w * h];
    let passable = |c: usize, r: usize| map.is_free_for(c, r, safe);
    let heuristic = |c: usize, r: usize| {
        let dx = c.abs_diff(goal.0) as f32;
        let dy = r.abs_diff(goal.1) as f32;
        dx.max(dy) + (std::f32::consts::SQRT_2 - 1.0) * dx.min(dy)
    };
    let mut open = BinaryHeap::new();
    cost[s] = 0.0;
    open.push(Reverse((heuristic(start.0, start.1).to_bits(), s as u32)));
    while let Some(Reverse((_, cur))) = open.pop() {
        let cur = cur as usize;
        if closed[cur] {
            continue;
        }
        if cur == g {
            let mut out = vec![(g % w, g / w)];
            let mut at = g;
            while at != s {
                at = parent[at] as usize;
                out.push((at % w, at / w));
            }
            out.reverse();
            return Some(out);
        }
        closed[cur] = true;
        let (c, r) = (cur % w, cur / w);
        for (dc, dr) in [
            (1i64, 0i64),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ] {
            let (nc, nr) = (c as i64 + dc, r as i64 + dr);
            if nc < 0 || nr < 0 || nc as usize >= w || nr as usize >= h {
                continue;
            }
            let (nc, nr) = (nc as usize, nr as usize);
            let n = idx(nc, nr);
            if closed[n] || !passable(nc, nr) {
                continue;
            }
            let diagonal = dc != 0 && dr != 0;
            // No corner cutting: both orthogonal neighbours must be passable too.
            if diagonal && !(passable(nc, r) && passable(c, nr)) {
                continue;
            }
            let step = if diagonal {
                std::f32::consts::SQRT_2
            } else {
                1.0
            };
            let next = cost[cur] + step;
            if next < cost[n] {
                cost[n] = next;
                parent[n] = cur as u32;
                open.push(Reverse(((next + heuristic(nc, nr)).to_bits(), n as u32)));
            }
        }
    }
    None
}

/// Whether the robot can drive straight from `a` to `b`: every cell on the
/// segment has clearance above `safe`.
pub fn segment_passable(map: &OccupancyMap, a: Point, b: Point, safe: f64) -> bool {
    map.cells_on_segment(a, b)
        .into_iter()
        .all(|(c, r)| map.clearance(c, r) > safe)
}

/// Greedy string pulling: from each anchor, the farthest following cell in
/// straight-line reach becomes the next waypoint.
fn smooth(
    map: &OccupancyMap,
    from: Point,
    to: Point,
    cells: &[(usize, usize)],
    safe: f64,
) -> Vec<Point> {
    let mut points: Vec<Point> = cells.iter().map(|&(c, r)| map.cell_center(c, r)).collect();
    if let Some(first) = points.first_mut() {
        *first = from;
    }
    if let Some(last) = points.last_mut() {
        *last = to;
    }
    if points.len() <= 2 {
        return points;
    }
    let mut out = vec![points[0]];
    let mut anchor = 0;
    while anchor < points.len() - 1 {
        let mut reach = anchor + 1;
        while reach + 1 < points.len()
            && segment_passable(map, points[anchor], points[reach + 1], safe)
        {
            reach += 1;
        }
        out.push(points[reach]);
        anchor = reach;
    }
    out
}

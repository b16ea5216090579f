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
    /// A point lies in space the map does not know (never seen while mapping).
    #[error("the {end:?} ({x:.2}, {y:.2}) lies in unexplored space (unknown on the map)")]
    Unexplored {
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
        snap(map, signed(goal_cell), safe, GOAL_SNAP_M).ok_or(NoPath::InObstacle {
            end: End::Goal,
            x: to.x,
            y: to.y,
        })?
    };
    let passable: Vec<bool> = (0..map.height())
        .flat_map(|r| (0..map.width()).map(move |c| (c, r)))
        .map(|(c, r)| map.clearance(c, r) > safe)
        .collect();
    let points = coarse_search(map, &passable, start, goal)
        .or_else(|| {
            let (w, h) = (map.width(), map.height());
            let cells = astar(w, h, &passable, start, goal)?;
            Some(cells.iter().map(|&(c, r)| map.cell_center(c, r)).collect())
        })
        .ok_or(NoPath::Unreachable {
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
    let waypoints = smooth(map, &passable, from, goal_point, points);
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
    match map.cell(cell.0, cell.1) {
        Cell::Free => Ok(cell),
        Cell::Unknown => Err(NoPath::Unexplored {
            end,
            x: p.x,
            y: p.y,
        }),
        Cell::Occupied => Err(NoPath::InObstacle {
            end,
            x: p.x,
            y: p.y,
        }),
    }
}

/// Plans to the point nearest `target` (within `within_m`) where the robot
/// fits — for "move to the chair": the target itself may stand on occupied
/// cells. Fails with `InObstacle` when no such point exists.
pub fn plan_to_vicinity(
    map: &OccupancyMap,
    from: Point,
    target: Point,
    robot_radius: f64,
    within_m: f64,
) -> Result<Path, NoPath> {
    if !target.is_finite() || !within_m.is_finite() {
        return Err(NoPath::NonFinite { end: End::Goal });
    }
    let cell = map.cell_of(target).ok_or(NoPath::OutsideMap {
        end: End::Goal,
        x: target.x,
        y: target.y,
    })?;
    let safe = safety_radius(map, robot_radius);
    let goal = snap(map, signed(cell), safe, within_m).ok_or(NoPath::InObstacle {
        end: End::Goal,
        x: target.x,
        y: target.y,
    })?;
    plan(map, from, map.cell_center(goal.0, goal.1), robot_radius)
}

fn signed((c, r): (usize, usize)) -> (i64, i64) {
    (c as i64, r as i64)
}

/// The nearest cell within `reach_m` of cell `(c0, r0)` (which may lie off
/// the map) where a disk needing clearance `safe` fits.
pub(crate) fn snap(
    map: &OccupancyMap,
    (c0, r0): (i64, i64),
    safe: f64,
    reach_m: f64,
) -> Option<(usize, usize)> {
    let reach = (reach_m / map.resolution()).ceil() as i64;
    let mut best: Option<((usize, usize), i64)> = None;
    for dr in -reach..=reach {
        for dc in -reach..=reach {
            let d2 = dc * dc + dr * dr;
            if d2 > reach * reach || best.is_some_and(|(_, b)| b <= d2) {
                continue;
            }
            let (c, r) = (c0 + dc, r0 + dr);
            if c >= 0 && r >= 0 && map.is_free_for(c as usize, r as usize, safe) {
                best = Some(((c as usize, r as usize), d2));
            }
        }
    }
    best.map(|(cell, _)| cell)
}

/// A* on a grid of 2 × 2 blocks of cells (a block is passable when all four
/// cells are): a quarter of the nodes. The path's block centres are then
/// smoothed on the full-resolution grid. `None` when the blocks do not connect
/// start and goal (a passage one cell too narrow for the blocks), so the
/// caller searches the full grid instead.
fn coarse_search(
    map: &OccupancyMap,
    passable: &[bool],
    start: (usize, usize),
    goal: (usize, usize),
) -> Option<Vec<Point>> {
    let (w, h) = (map.width(), map.height());
    let (cw, ch) = (w / 2, h / 2);
    let (cs, cg) = ((start.0 / 2, start.1 / 2), (goal.0 / 2, goal.1 / 2));
    if cs.0 >= cw || cs.1 >= ch || cg.0 >= cw || cg.1 >= ch {
        return None;
    }
    let blocks: Vec<bool> = (0..ch)
        .flat_map(|r| (0..cw).map(move |c| (c, r)))
        .map(|(c, r)| {
            let (x, y) = (2 * c, 2 * r);
            passable[y * w + x]
                && passable[y * w + x + 1]
                && passable[(y + 1) * w + x]
                && passable[(y + 1) * w + x + 1]
        })
        .collect();
    if !blocks[cg.1 * cw + cg.0] {
        return None;
    }
    let res = map.resolution();
    let cells = astar(cw, ch, &blocks, cs, cg)?;
    Some(
        cells
            .iter()
            .map(|&(c, r)| {
                map.origin().transform(Point::new(
                    (2 * c + 1) as f64 * res,
                    (2 * r + 1) as f64 * res,
                ))
            })
            .collect(),
    )
}

/// A* over the `passable` cells of a `w × h` grid, 8-connected without corner
/// cutting, octile heuristic (the start cell is allowed anyway, so a robot
/// that stopped close to a wall can still leave).
fn astar(
    w: usize,
    h: usize,
    passable_cells: &[bool],
    start: (usize, usize),
    goal: (usize, usize),
) -> Option<Vec<(usize, usize)>> {
    let idx = |c: usize, r: usize| r * w + c;
    let (s, g) = (idx(start.0, start.1), idx(goal.0, goal.1));
    let mut cost = vec![f32::INFINITY; w * h];
    let mut parent = vec![u32::MAX; w * h];
    let mut closed = vec![false; w * h];
    let passable = |c: usize, r: usize| passable_cells[r * w + c];
    let heuristic = |c: usize, r: usize| {
        let dx = c.abs_diff(goal.0) as f32;
        let dy = r.abs_diff(goal.1) as f32;
        dx.max(dy) + (std::f32::consts::SQRT_2 - 1.0) * dx.min(dy)
    };
    let mut open = BinaryHeap::new();
    cost[s] = 0.0;
    // f is non-negative, so its bits sort like its value.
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
    map.contains(a) && map.contains(b) && map.walk_segment(a, b, |c, r| map.clearance(c, r) > safe)
}

/// Greedy string pulling over the searched path's points: from each anchor,
/// the farthest following point in straight-line reach becomes the next waypoint.
fn smooth(
    map: &OccupancyMap,
    passable: &[bool],
    from: Point,
    to: Point,
    mut points: Vec<Point>,
) -> Vec<Point> {
    let w = map.width();
    let clear = |a: Point, b: Point| map.walk_segment(a, b, |c, r| passable[r * w + c]);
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
        while reach + 1 < points.len() && clear(points[anchor], points[reach + 1]) {
            reach += 1;
        }
        out.push(points[reach]);
        anchor = reach;
    }
    out
}

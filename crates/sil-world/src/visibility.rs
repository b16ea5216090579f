//! Line of sight (DESIGN.md §5).
//!
//! Place B is directly visible from A when the straight segment between them
//! crosses no occupied cell. An object standing on occupied cells (a desk
//! drawn into the map, a monitor on it) has a *body*: the occupied cells
//! 4-connected to its own cell within [`BODY_RADIUS_M`]. It is seen when the
//! line of sight reaches that body — the first occupied cell on the segment
//! belongs to it — so "the cells next to it" are what must be in view. The
//! radius bound keeps a body from swallowing a whole wall when furniture
//! touches one.

use crate::geometry::Point;
use crate::map::{Cell, OccupancyMap};
use crate::places::Place;
use crate::World;
use std::collections::VecDeque;

/// How far an object's body may reach from the object's position, metres.
pub const BODY_RADIUS_M: f64 = 1.0;

/// Whether the segment `a → b` crosses no occupied cell (unknown cells do not block sight;
/// a segment leaving the map is not clear).
pub fn segment_clear(map: &OccupancyMap, a: Point, b: Point) -> bool {
    if !map.contains(a) || !map.contains(b) {
        return false;
    }
    map.walk_segment(a, b, |c, r| map.cell(c, r) != Cell::Occupied)
}

/// The sorted cell indices of the body of an object at `p` (empty when its cell is not occupied).
pub fn object_body(map: &OccupancyMap, p: Point) -> Vec<usize> {
    let Some((c0, r0)) = map.cell_of(p) else {
        return Vec::new();
    };
    if map.cell(c0, r0) != Cell::Occupied {
        return Vec::new();
    }
    let reach = (BODY_RADIUS_M / map.resolution()).ceil() as i64;
    let mut seen = vec![map.index(c0, r0)];
    let mut queue = VecDeque::from([(c0, r0)]);
    while let Some((c, r)) = queue.pop_front() {
        for (dc, dr) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (nc, nr) = (c as i64 + dc, r as i64 + dr);
            if nc < 0 || nr < 0 || (nc - c0 as i64).abs() > reach || (nr - r0 as i64).abs() > reach
            {
                continue;
            }
            let (nc, nr) = (nc as usize, nr as usize);
            if nc >= map.width() || nr >= map.height() || map.cell(nc, nr) != Cell::Occupied {
                continue;
            }
            let idx = map.index(nc, nr);
            if !seen.contains(&idx) {
                seen.push(idx);
                queue.push_back((nc, nr));
            }
        }
    }
    seen.sort_unstable();
    seen
}

/// Whether object `index` of `world` is in line of sight from `viewer`.
pub fn object_visible(world: &World, viewer: Point, index: usize) -> bool {
    let Some(o) = world.objects().get(index) else {
        return false;
    };
    let map = world.map();
    let target = Point::new(o.x, o.y);
    if !map.contains(viewer) || !map.contains(target) {
        return false;
    }
    let body = world.object_body(index);
    for (c, r) in map.cells_on_segment(viewer, target) {
        if map.cell(c, r) == Cell::Occupied {
            return body.binary_search(&map.index(c, r)).is_ok();
        }
    }
    true
}

/// The places directly visible from `from` (other than one at the very same spot), by key.
pub fn places_visible_from(world: &World, from: Point) -> Vec<&Place> {
    world
        .places()
        .iter()
        .filter(|p| {
            p.position.distance(from) > 1e-9 && segment_clear(world.map(), from, p.position)
        })
        .collect()
}

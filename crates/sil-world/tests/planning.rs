//! The planner on hand-made maps with hand-computed lengths, on the office
//! world, and as a property: planned paths stay in free inflated space.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use proptest::prelude::*;
use sil_world::{
    plan, safety_radius, segment_passable, Cell, NoPath, OccupancyMap, Point, Pose, World,
};

/// A map from ASCII rows (top row first): `#` occupied, `?` unknown, else free.
fn ascii_map(rows: &[&str], resolution: f64) -> OccupancyMap {
    let height = rows.len();
    let width = rows[0].len();
    let mut cells = vec![Cell::Free; width * height];
    for (top, line) in rows.iter().enumerate() {
        for (c, ch) in line.chars().enumerate() {
            cells[(height - 1 - top) * width + c] = match ch {
                '#' => Cell::Occupied,
                '?' => Cell::Unknown,
                _ => Cell::Free,
            };
        }
    }
    OccupancyMap::from_cells(width, height, resolution, Pose::default(), cells)
}

fn open_room(width: usize, height: usize) -> Vec<String> {
    (0..height)
        .map(|r| {
            (0..width)
                .map(|c| {
                    if r == 0 || c == 0 || r == height - 1 || c == width - 1 {
                        '#'
                    } else {
                        '.'
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn straight_line_in_an_open_room_is_the_euclidean_distance() {
    let rows = open_room(60, 40);
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let map = ascii_map(&refs, 0.1);
    // 6 × 4 m room; from (1, 1) to (5, 3): 2·√5 m after smoothing.
    let path = plan(&map, Point::new(1.0, 1.0), Point::new(5.0, 3.0), 0.2).unwrap();
    assert!(
        (path.length_m - 20f64.sqrt()).abs() < 1e-9,
        "{}",
        path.length_m
    );
    assert_eq!(path.waypoints.len(), 2);
    assert!((path.eta_s(0.5) - 2.0 * 20f64.sqrt()).abs() < 1e-9);
}

#[test]
fn a_wall_with_one_gap_forces_the_detour_through_it() {
    // 10 × 10 cells of 1 m; a wall along x = 5 with a gap at y = 8.
    let mut rows = open_room(11, 11);
    for (top, row) in rows.iter_mut().enumerate() {
        let y = 10 - top;
        if (1..10).contains(&y) && y != 8 {
            row.replace_range(5..6, "#");
        }
    }
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let map = ascii_map(&refs, 1.0);
    // The gap cell's clearance is 1 m (wall cells above and below); the safety
    // radius is radius + √2 cells, so a radius of −0.42 (safety 0.994) just fits.
    let path = plan(&map, Point::new(2.5, 2.5), Point::new(8.5, 2.5), -0.42).unwrap();
    // The robot must fit: diagonal moves may not cut the gap's corners, so the
    // gap cell is crossed horizontally from (4.5, 8.5) to (6.5, 8.5). Shortest:
    // (2.5,2.5) → (4.5,8.5) → (6.5,8.5) → (8.5,2.5) = 2·√(2² + 6²) + 2.
    let expected = 2.0 * 40f64.sqrt() + 2.0;
    assert!(
        (path.length_m - expected).abs() < 1e-9,
        "{} vs {expected}",
        path.length_m
    );
    let near = |x: f64, y: f64| {
        path.waypoints
            .iter()
            .any(|p| p.distance(Point::new(x, y)) < 1e-9)
    };
    assert!(near(4.5, 8.5) && near(6.5, 8.5), "{:?}", path.waypoints);
}

#[test]
fn typed_failures_for_bad_goals() {
    let world = World::builtin("office").unwrap();
    let map = world.map();
    let r = world.robot().radius;
    let start = Point::new(0.0, 0.0);
    assert!(matches!(
        plan(map, start, Point::new(100.0, 0.0), r),
        Err(NoPath::OutsideMap { .. })
    ));
    assert!(matches!(
        plan(map, start, Point::new(f64::NAN, 0.0), r),
        Err(NoPath::NonFinite { .. })
    ));
    assert!(matches!(
        plan(map, start, Point::new(1.5, 8.6), r),
        Err(NoPath::InObstacle { .. })
    ));
    // A closed-off pocket: the space outside the building but inside the map is unknown.
    let rows = ["#####", "#.#.#", "#####"];
    let pocket = ascii_map(&rows, 1.0);
    assert!(matches!(
        plan(&pocket, Point::new(1.5, 1.5), Point::new(3.5, 1.5), -1.0),
        Err(NoPath::Unreachable { .. })
    ));
}

#[test]
fn every_office_place_is_reachable_from_the_start() {
    let world = World::builtin("office").unwrap();
    let start = world.robot().start.point();
    for p in world.places() {
        let path = plan(world.map(), start, p.position, world.robot().radius)
            .unwrap_or_else(|e| panic!("{}: {e}", p.key));
        assert!(path.length_m >= start.distance(p.position) - 1e-9);
    }
}

#[test]
fn goals_near_walls_snap_to_where_the_robot_fits() {
    let world = World::builtin("office").unwrap();
    // 0.1 m from the corridor's north wall face (y = 1.5): free, but too close for a 0.25 m robot.
    let goal = Point::new(5.0, 1.4);
    let path = plan(world.map(), Point::new(0.0, 0.0), goal, 0.25).unwrap();
    let end = *path.waypoints.last().unwrap();
    assert!(end.distance(goal) <= sil_world::GOAL_SNAP_M + 0.05);
    assert!(world.map().clearance_at(end) > 0.25);
}

fn free_points(world: &World) -> impl Strategy<Value = Point> + '_ {
    let (min, max) = world.map().bounds();
    (min.x..max.x, min.y..max.y).prop_map(|(x, y)| Point::new(x, y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn planned_paths_stay_in_free_inflated_space(
        (a, b) in {
            let w: &'static World = Box::leak(Box::new(World::builtin("office").unwrap()));
            (free_points(w), free_points(w))
        }
    ) {
        let world = World::builtin("office").unwrap();
        let map = world.map();
        let radius = world.robot().radius;
        let safe = safety_radius(map, radius);
        let fits = |p: Point| map.clearance_at(p) > safe;
        prop_assume!(fits(a) && fits(b));
        if let Ok(path) = plan(map, a, b, radius) {
            for seg in path.waypoints.windows(2) {
                prop_assert!(segment_passable(map, seg[0], seg[1], safe), "segment {:?}", seg);
            }
            let direct = a.distance(b);
            prop_assert!(path.length_m + 1e-9 >= direct);
        }
    }
}

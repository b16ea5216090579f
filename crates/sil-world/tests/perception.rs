//! Simulated perception: projection and back-projection invert each other,
//! detections respect field of view, range and line of sight, and the Kalman
//! tracker converges to the true position under noise.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use nalgebra::Vector3;
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::SeedableRng;
use sil_world::perception::{Camera, NoiseConfig, Perception, TrackerConfig};
use sil_world::{Pose, World};
use std::f64::consts::FRAC_PI_2;

fn office() -> World {
    World::builtin("office").unwrap()
}

proptest! {
    #[test]
    fn back_projection_inverts_projection(
        x in -5.0..5.0f64, y in -5.0..5.0f64, yaw in -3.1..3.1f64,
        forward in 0.3..6.0f64, left in -3.0..3.0f64, z in 0.0..2.0f64,
    ) {
        let world = office();
        let cam = Camera::from_config(&world.robot().camera);
        let pose = Pose::new(x, y, yaw);
        let p = pose.transform(sil_world::Point::new(forward, left));
        let target = Vector3::new(p.x, p.y, z);
        let o = cam.optical_from_world(pose, target);
        let (u, v, depth) = cam.project(o).unwrap();
        let back = cam.world_from_optical(pose, cam.back_project(u, v, depth));
        prop_assert!((back - target).norm() < 1e-9, "{back:?} vs {target:?}");
    }
}

#[test]
fn detections_respect_field_of_view_range_and_walls() {
    let world = office();
    let cam = Camera::from_config(&world.robot().camera);
    let mut rng = StdRng::seed_from_u64(1);
    let none = NoiseConfig::none();
    // In the kitchen doorway facing south: kitchen things in view, nothing from other rooms.
    let pose = Pose::new(3.5, -2.3, -FRAC_PI_2);
    let seen = cam.detect(&world, pose, &none, &mut rng);
    assert!(seen.iter().any(|d| d.class == "table"), "{seen:?}");
    for d in &seen {
        let o = cam.back_project(d.u, d.v, d.depth);
        let w = cam.world_from_optical(pose, o);
        let place = world.place_of(sil_world::Point::new(w.x, w.y)).unwrap();
        assert_eq!(
            place.key, "kitchen",
            "{} at {w:?} seen through a wall",
            d.class
        );
        assert!(d.depth <= cam.range_m);
    }
    // Facing the corridor wall from the corridor: nothing behind it.
    let at_wall = Pose::new(13.0, 0.5, FRAC_PI_2);
    let behind = cam.detect(&world, at_wall, &none, &mut rng);
    assert!(
        behind
            .iter()
            .all(|d| !["desk", "monitor", "bookshelf"].contains(&d.class.as_str())),
        "{behind:?}"
    );
    // Turning away: the kitchen's table is out of the field of view.
    let away = cam.detect(&world, Pose::new(3.5, -2.3, FRAC_PI_2), &none, &mut rng);
    assert!(!away.iter().any(|d| d.class == "table"));
}

#[test]
fn objects_standing_on_furniture_are_seen() {
    let world = office();
    let cam = Camera::from_config(&world.robot().camera);
    // From the professor's office centre facing the desk (north): desk and its monitor.
    let seen = cam.detect(
        &world,
        Pose::new(1.5, 5.5, FRAC_PI_2),
        &NoiseConfig::none(),
        &mut StdRng::seed_from_u64(0),
    );
    let classes: Vec<&str> = seen.iter().map(|d| d.class.as_str()).collect();
    assert!(
        classes.contains(&"desk") && classes.contains(&"monitor") && classes.contains(&"chair"),
        "{classes:?}"
    );
}

#[test]
fn kalman_tracks_converge_to_the_true_position_under_noise() {
    let world = office();
    let noise = NoiseConfig {
        pixel_px: 3.0,
        depth_rel: 0.03,
        depth_abs_m: 0.02,
    };
    let mut p = Perception::new(&world, noise, TrackerConfig::default(), 7);
    let mut first_error = None;
    for step in 0..200 {
        // Sway a little while looking at the professor's desk, as a robot standing there would.
        let pose = Pose::new(
            1.5 + 0.2 * (step as f64 * 0.1).sin(),
            5.5,
            FRAC_PI_2 + 0.05 * (step as f64 * 0.07).cos(),
        );
        p.step(&world, pose, step as f64 * 0.1);
        if step == 0 {
            let desk = p
                .semantic_map()
                .tracks()
                .iter()
                .find(|t| t.class == "desk")
                .unwrap();
            first_error =
                Some(((desk.position[0] - 1.5).powi(2) + (desk.position[1] - 8.6).powi(2)).sqrt());
        }
    }
    let map = p.semantic_map();
    let desks: Vec<_> = map.tracks().iter().filter(|t| t.class == "desk").collect();
    assert_eq!(desks.len(), 1, "one desk, one track: {desks:?}");
    let d = desks[0];
    let err = ((d.position[0] - 1.5).powi(2) + (d.position[1] - 8.6).powi(2)).sqrt();
    assert!(err < 0.05, "converged error {err}");
    assert!(err <= first_error.unwrap() + 1e-9);
    assert_eq!(d.place.as_deref(), Some("professor_office"));
    assert!(d.times_seen > 150);
    assert!(d.covariance[0][0] < 0.01 && d.covariance[1][1] < 0.01);
}

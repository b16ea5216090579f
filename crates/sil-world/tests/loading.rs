//! Loading worlds: the built-in office, its committed copy, the official
//! `sil_config.yaml` schema, and broken files that must name file and entry.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_world::{World, WorldFiles};
use std::path::{Path, PathBuf};

fn assets() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/worlds/office")
}

#[test]
fn committed_office_world_is_the_generators_output() {
    let generated = sil_world::office::files();
    let dir = assets();
    let read = |name: &str| std::fs::read(dir.join(name)).unwrap();
    assert_eq!(read("map.yaml"), generated.map_yaml.as_bytes());
    assert_eq!(read("map.pgm"), generated.image.1);
    assert_eq!(read("places.yaml"), generated.places_yaml.as_bytes());
    assert_eq!(
        read("objects.yaml"),
        generated.objects_yaml.unwrap().as_bytes()
    );
    assert_eq!(read("robot.yaml"), generated.robot_yaml.unwrap().as_bytes());
}

#[test]
fn office_world_has_what_the_tasks_need() {
    let from_dir = World::load(&assets()).unwrap();
    let w = World::builtin("office").unwrap();
    assert_eq!(from_dir.places(), w.places());
    let map = w.map();
    assert_eq!(
        (map.width(), map.height(), map.resolution()),
        (600, 400, 0.05)
    );
    for key in [
        "corridor",
        "professor_office",
        "kitchen",
        "robotics_lab",
        "meeting_room",
        "printing_room",
        "secretary_office",
        "phd_office",
        "postdoc_office",
        "workshop",
        "toilet",
        "elevator",
    ] {
        let p = w.place(key).unwrap_or_else(|| panic!("{key} missing"));
        assert!(p.room_type.is_some(), "{key} has no room type");
    }
    assert!(w.objects().len() >= 50);
    let classes: std::collections::BTreeSet<_> =
        w.objects().iter().map(|o| o.class.as_str()).collect();
    assert!(classes.len() >= 15, "{classes:?}");
    // Rooms of the same type share classes: every office has a desk, a chair and a monitor.
    for office in w
        .places()
        .iter()
        .filter(|p| p.room_type.as_deref() == Some("office"))
    {
        for class in ["desk", "chair", "monitor"] {
            assert!(
                w.objects()
                    .iter()
                    .any(|o| o.class == class && o.place.as_deref() == Some(&office.key)),
                "{} lacks a {class}",
                office.key
            );
        }
    }
    // The meeting room's other name works.
    assert_eq!(
        w.find_places("the conference room", 0.5)[0].key,
        "meeting_room"
    );
}

/// Writes the office world with one file replaced, then loads it.
fn load_with(name: &str, content: &[u8]) -> Result<World, sil_world::Error> {
    let dir = tempfile::tempdir().unwrap();
    sil_world::office::write(dir.path()).unwrap();
    std::fs::write(dir.path().join(name), content).unwrap();
    World::load(dir.path())
}

fn expect_error(name: &str, content: &str, needles: &[&str]) {
    let err = load_with(name, content.as_bytes()).unwrap_err().to_string();
    for n in needles {
        assert!(err.contains(n), "error {err:?} should mention {n:?}");
    }
}

#[test]
fn broken_files_are_errors_naming_file_and_entry() {
    expect_error("places.yaml", "destinations: {kitchen: [", &["places.yaml"]);
    expect_error(
        "map.yaml",
        "image: map.pgm\nresolution: -1\norigin: [0, 0, 0]\n",
        &["map.yaml", "resolution"],
    );
    expect_error(
        "map.yaml",
        "image: nothere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
        &["nothere.pgm"],
    );
    expect_error(
        "map.pgm",
        "P5\n600 400\n255\n\u{1}\u{2}",
        &["map.pgm", "raster"],
    );
    expect_error("map.pgm", "GIF89a", &["map.pgm", "PGM"]);
    expect_error(
        "places.yaml",
        "destinations:\n  far:\n    coords: {x: 100.0, y: 0.0}\n",
        &["places.yaml", "far", "outside the map"],
    );
    // (1.5, 8.6) is the professor's desk: with no free point within the
    // place's radius of 0.2 m, no place is left to go to.
    expect_error(
        "places.yaml",
        "destinations:\n  desk_spot:\n    coords: {x: 1.5, y: 8.6}\n    radius: 0.2\n",
        &[
            "places.yaml",
            "desk_spot",
            "inside an obstacle",
            "none of the 1 places",
        ],
    );
    expect_error(
        "places.yaml",
        "destinations:\n  a:\n    coords: {x: 0.0, y: 0.0}\n    aliases: [b]\n  b:\n    coords: {x: 1.0, y: 0.0}\n",
        &["places.yaml", "also a name"],
    );
    expect_error(
        "places.yaml",
        "destinations:\n  a:\n    coords: {x: .inf, y: 0.0}\n",
        &["`a`", "finite"],
    );
    expect_error(
        "objects.yaml",
        "objects:\n  - {class: chair, x: .nan, y: 1.0}\n",
        &["objects.yaml", "objects[0]", "finite"],
    );
    expect_error(
        "objects.yaml",
        "objects:\n  - {class: chair, x: 1.0, y: 1.0, place: narnia}\n",
        &["objects.yaml", "narnia"],
    );
    expect_error("robot.yaml", "radius: 0\n", &["robot.yaml", "radius"]);
    expect_error("robot.yaml", "wheels: 4\n", &["robot.yaml", "wheels"]);
}

#[test]
fn a_place_in_a_wall_is_a_warning_and_navigation_snaps_within_its_radius() {
    let places = "destinations:\n  desk_spot:\n    coords: {x: 1.5, y: 8.6}\n    radius: 1.5\n  kitchen:\n    coords: {x: 1.75, y: -4.0}\n    yaw_deg: -90\n";
    let dir = tempfile::tempdir().unwrap();
    sil_world::office::write(dir.path()).unwrap();
    std::fs::remove_file(dir.path().join("objects.yaml")).unwrap();
    std::fs::write(dir.path().join("places.yaml"), places).unwrap();
    let w = World::load(dir.path()).unwrap();
    let warning = w.warnings().join("\n");
    assert!(
        warning.contains("places.yaml")
            && warning.contains("desk_spot")
            && warning.contains("inside an obstacle")
            && warning.contains("navigation there ends at"),
        "{warning}"
    );
    let desk = w.place("desk_spot").unwrap();
    let goal = w.goal_of(desk).unwrap();
    assert!(goal.distance(desk.position) <= 1.5, "{goal:?}");
    assert!(w.map().clearance_at(goal) > w.robot().radius);
    let kitchen = w.place("kitchen").unwrap();
    assert_eq!(w.goal_of(kitchen).unwrap(), kitchen.position);
    assert_eq!(kitchen.yaw_deg, Some(-90.0));
}

#[test]
fn a_missing_robot_yaml_gives_defaults_and_a_bad_default_start_says_so() {
    let dir = tempfile::tempdir().unwrap();
    sil_world::office::write(dir.path()).unwrap();
    std::fs::remove_file(dir.path().join("robot.yaml")).unwrap();
    std::fs::remove_file(dir.path().join("objects.yaml")).unwrap();
    let w = World::load(dir.path()).unwrap();
    assert_eq!(w.robot(), &sil_world::RobotConfig::default());
    assert!(w.objects().is_empty());
    // A map whose origin cell is a wall: the error names no robot.yaml.
    let shifted = "image: map.pgm\nresolution: 0.05\norigin: [1.0, 1.0, 0.0]\n";
    std::fs::write(dir.path().join("map.yaml"), shifted).unwrap();
    let err = World::load(dir.path()).unwrap_err().to_string();
    assert!(
        err.contains("no robot.yaml")
            && err.contains("default start")
            && !err.contains("robot.yaml:"),
        "{err}"
    );
}

#[test]
fn p2_images_load_like_p5() {
    let files = sil_world::office::files();
    let img = sil_world::pgm::parse(&files.image.1).unwrap();
    let mut p2 = format!("P2\n{} {}\n255\n", img.width, img.height);
    for row in img.pixels.chunks(img.width) {
        let line: Vec<String> = row.iter().map(u16::to_string).collect();
        p2.push_str(&line.join(" "));
        p2.push('\n');
    }
    let w = load_with("map.pgm", p2.as_bytes()).unwrap();
    let reference = World::builtin("office").unwrap();
    for (c, r) in [(0, 0), (100, 200), (599, 399), (300, 180)] {
        assert_eq!(w.map().cell(c, r), reference.map().cell(c, r));
    }
}

#[test]
fn unknown_world_names_are_errors() {
    assert!(World::resolve("moon-base").is_err());
    assert!(World::resolve("office").is_ok());
    let files = WorldFiles::read_dir(Path::new("/nonexistent/world"));
    assert!(files
        .unwrap_err()
        .to_string()
        .contains("/nonexistent/world/map.yaml"));
}

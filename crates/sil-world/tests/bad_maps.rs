//! Broken world files, one fault each: every one is a clear error (or, where
//! the world is still usable, a warning) that names the file and the field —
//! never a panic, never a world without places.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_world::World;
use std::path::{Path, PathBuf};

/// What a variant changes in a copy of a world.
enum Change {
    /// Replace (or create) a file.
    Write(&'static str, Vec<u8>),
    /// Remove a file.
    Remove(&'static str),
}
use Change::{Remove, Write};

fn text(name: &'static str, content: &str) -> Change {
    Write(name, content.as_bytes().to_vec())
}

const MAP: &str = "image: map.pgm\nresolution: 0.05\norigin: [-2.0, -10.0, 0.0]\n";

fn map_yaml(extra: &str) -> Change {
    text("map.yaml", &format!("{MAP}{extra}"))
}

fn cave() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../testdata/maps/stage-cave")
}

/// Loads a copy of the office world (or of `base`) with `changes` applied.
fn load(
    base: Option<&Path>,
    changes: Vec<Change>,
) -> std::thread::Result<sil_world::Result<World>> {
    let dir = tempfile::tempdir().unwrap();
    match base {
        None => sil_world::office::write(dir.path()).unwrap(),
        Some(from) => {
            for e in std::fs::read_dir(from).unwrap() {
                let e = e.unwrap();
                std::fs::copy(e.path(), dir.path().join(e.file_name())).unwrap();
            }
        }
    }
    for c in changes {
        match c {
            Write(name, bytes) => std::fs::write(dir.path().join(name), bytes).unwrap(),
            Remove(name) => std::fs::remove_file(dir.path().join(name)).unwrap(),
        }
    }
    let path = dir.path().to_path_buf();
    std::panic::catch_unwind(move || World::load(&path))
}

fn p5(w: usize, h: usize, fill: u8) -> Vec<u8> {
    let mut out = format!("P5\n{w} {h}\n255\n").into_bytes();
    out.resize(out.len() + w * h, fill);
    out
}

#[test]
fn each_broken_variant_is_a_clear_error_naming_file_and_field() {
    let office_pgm = sil_world::office::files().image.1;
    let truncated_pgm = office_pgm[..office_pgm.len() / 2].to_vec();
    let mut png_bytes = Vec::new();
    image::GrayImage::from_raw(4, 4, vec![254; 16])
        .unwrap()
        .write_to(
            &mut std::io::Cursor::new(&mut png_bytes),
            image::ImageFormat::Png,
        )
        .unwrap();
    let truncated_png = png_bytes[..png_bytes.len() - 20].to_vec();
    let mut corrupt_png = png_bytes.clone();
    let n = corrupt_png.len();
    corrupt_png[n / 2..n - 12]
        .iter_mut()
        .for_each(|b| *b ^= 0x5a);
    let unknown_pgm = sil_world::pgm::encode_p5(600, 400, &vec![205; 600 * 400]);
    let places_of = |body: &str| text("places.yaml", &format!("destinations:\n{body}"));
    let variants: Vec<(&str, Vec<Change>, &[&str])> = vec![
        // map.yaml
        ("misspelt occupied_thresh", vec![map_yaml("occupied_tresh: 0.6\n")], &["map.yaml", "`occupied_tresh`: unknown key", "did you mean `occupied_thresh`?"]),
        ("misspelt resolution", vec![text("map.yaml", "image: map.pgm\nresolutoin: 0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "`resolutoin`", "`resolution`"]),
        ("misspelt origin", vec![text("map.yaml", "image: map.pgm\nresolution: 0.05\norgin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "`orgin`", "`origin`"]),
        ("misspelt image", vec![text("map.yaml", "imag: map.pgm\nresolution: 0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "`imag`", "`image`"]),
        ("misspelt negate", vec![map_yaml("negat: 0\n")], &["map.yaml", "`negat`", "`negate`"]),
        ("misspelt mode", vec![map_yaml("mod: trinary\n")], &["map.yaml", "`mod`", "`mode`"]),
        ("unknown mode", vec![map_yaml("mode: tri\n")], &["map.yaml", "`tri`: unknown value", "`trinary`"]),
        ("zero resolution", vec![text("map.yaml", "image: map.pgm\nresolution: 0\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "resolution", "positive"]),
        ("negative resolution", vec![text("map.yaml", "image: map.pgm\nresolution: -0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "resolution"]),
        ("NaN resolution", vec![text("map.yaml", "image: map.pgm\nresolution: .nan\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "resolution"]),
        ("NaN origin", vec![text("map.yaml", "image: map.pgm\nresolution: 0.05\norigin: [.nan, -10.0, 0.0]\n")], &["map.yaml", "origin", "finite"]),
        ("origin of two numbers", vec![text("map.yaml", "image: map.pgm\nresolution: 0.05\norigin: [-2.0, -10.0]\n")], &["map.yaml", "origin"]),
        ("threshold above 1", vec![map_yaml("occupied_thresh: 1.5\n")], &["map.yaml", "occupied_thresh", "[0, 1]"]),
        ("thresholds out of order", vec![map_yaml("free_thresh: 0.8\n")], &["map.yaml", "free_thresh", "occupied_thresh"]),
        ("negate 2", vec![map_yaml("negate: 2\n")], &["map.yaml", "negate"]),
        ("no image field", vec![text("map.yaml", "resolution: 0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "image"]),
        ("missing image file", vec![text("map.yaml", "image: nothere.pgm\nresolution: 0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "`image`", "nothere.pgm"]),
        ("missing absolute image", vec![text("map.yaml", "image: /nonexistent/maps/floor.pgm\nresolution: 0.05\norigin: [-2.0, -10.0, 0.0]\n")], &["map.yaml", "`image`", "/nonexistent/maps/floor.pgm"]),
        ("map.yaml not YAML", vec![text("map.yaml", "image: [map.pgm\n")], &["map.yaml"]),
        ("no map.yaml", vec![Remove("map.yaml")], &["map.yaml"]),
        // the image
        ("truncated PGM", vec![Write("map.pgm", truncated_pgm)], &["map.pgm", "raster"]),
        ("wrong magic", vec![text("map.pgm", "P9\n2 2\n255\n....")], &["map.pgm", "not an image"]),
        ("truncated P6", vec![text("map.pgm", "P6\n600 400\n255\n\u{1}\u{2}\u{3}")], &["map.pgm", "cannot decode"]),
        ("0 × 0 PGM", vec![text("map.pgm", "P5\n0 0\n255\n")], &["map.pgm", "empty image"]),
        ("maxval 0", vec![text("map.pgm", "P5\n2 2\n0\n\0\0\0\0")], &["map.pgm", "maxval"]),
        ("P2 short of pixels", vec![text("map.pgm", "P2\n3 2\n255\n1 2 3 4\n")], &["map.pgm", "raster ends"]),
        ("P2 with a word for a pixel", vec![text("map.pgm", "P2\n2 1\n255\n1 two\n")], &["map.pgm"]),
        ("empty image file", vec![text("map.pgm", "")], &["map.pgm"]),
        ("truncated PNG", vec![Write("map.pgm", truncated_png)], &["map.pgm", "Png"]),
        ("corrupt PNG", vec![Write("map.pgm", corrupt_png)], &["map.pgm", "Png"]),
        ("GIF", vec![text("map.pgm", "GIF89a\u{1}\u{0}\u{1}\u{0}")], &["map.pgm", "Gif"]),
        ("truncated BMP", vec![text("map.pgm", "BM\u{6}\u{0}\u{0}\u{0}")], &["map.pgm"]),
        ("a map of only unknown cells", vec![Write("map.pgm", unknown_pgm)], &["start", "unexplored"]),
        ("image smaller than the places", vec![Write("map.pgm", p5(40, 40, 254))], &["robot.yaml", "start", "outside the map", "nearest point where it fits"]),
        // places.yaml
        ("misspelt destinations", vec![text("places.yaml", "destination:\n  a:\n    coords: {x: 13.0, y: 0.0}\n")], &["places.yaml", "`destination`", "did you mean `destinations`?"]),
        ("unknown top-level key", vec![text("places.yaml", "robot_name: tiago\ndestinations:\n  a:\n    coords: {x: 13.0, y: 0.0}\n")], &["places.yaml", "`robot_name`: unknown key"]),
        ("misspelt aliases", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    alias: [hall]\n")], &["places.yaml", "`alias`", "`aliases`"]),
        ("misspelt coords", vec![places_of("  a:\n    coord: {x: 13.0, y: 0.0}\n")], &["places.yaml", "`coord`", "`coords`"]),
        ("misspelt coordinate", vec![places_of("  a:\n    coords: {x: 13.0, yy: 0.0}\n")], &["places.yaml", "`yy`"]),
        ("misspelt yaw_deg", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    yaw: 90\n")], &["places.yaml", "`yaw`", "`yaw_deg`"]),
        ("no places", vec![text("places.yaml", "destinations: {}\n")], &["places.yaml", "no places"]),
        ("no destinations", vec![text("places.yaml", "sil: {enable: true}\n")], &["places.yaml", "destinations"]),
        ("no places file", vec![Remove("places.yaml")], &["places.yaml", "sil_config.yaml"]),
        ("duplicate alias", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    aliases: [hall]\n  b:\n    coords: {x: 12.0, y: 0.0}\n    aliases: [hall]\n")], &["places.yaml", "hall", "also a name"]),
        ("duplicate name and key", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    aliases: [b]\n  b:\n    coords: {x: 12.0, y: 0.0}\n")], &["places.yaml", "also a name"]),
        ("duplicate key", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n  a:\n    coords: {x: 12.0, y: 0.0}\n")], &["places.yaml", "`a`"]),
        ("a place outside the map", vec![places_of("  far:\n    coords: {x: 100.0, y: 0.0}\n")], &["places.yaml", "far", "outside the map"]),
        ("a place in a wall, small radius", vec![places_of("  desk:\n    coords: {x: 1.5, y: 8.6}\n    radius: 0.2\n")], &["places.yaml", "desk", "inside an obstacle"]),
        ("negative radius", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    radius: -1\n")], &["places.yaml", "radius"]),
        ("NaN yaw", vec![places_of("  a:\n    coords: {x: 13.0, y: 0.0}\n    yaw_deg: .nan\n")], &["places.yaml", "yaw_deg"]),
        ("infinite coords", vec![places_of("  a:\n    coords: {x: .inf, y: 0.0}\n")], &["places.yaml", "finite"]),
        ("a name without letters", vec![places_of("  '--':\n    coords: {x: 13.0, y: 0.0}\n")], &["places.yaml", "letters"]),
        // objects.yaml
        ("misspelt objects", vec![text("objects.yaml", "objcts: []\n")], &["objects.yaml", "`objcts`", "`objects`"]),
        ("misspelt class", vec![text("objects.yaml", "objects:\n  - {clas: chair, x: 1.0, y: 1.0}\n")], &["objects.yaml", "`clas`", "`class`"]),
        ("object in an unknown place", vec![text("objects.yaml", "objects:\n  - {class: chair, x: 1.0, y: 1.0, place: narnia}\n")], &["objects.yaml", "narnia"]),
        ("NaN object", vec![text("objects.yaml", "objects:\n  - {class: chair, x: .nan, y: 1.0}\n")], &["objects.yaml", "finite"]),
        // robot.yaml
        ("misspelt radius", vec![text("robot.yaml", "raduis: 0.3\n")], &["robot.yaml", "`raduis`", "`radius`"]),
        ("misspelt start field", vec![text("robot.yaml", "start: {x: 0.0, y: 0.0, yaww: 0.0}\n")], &["robot.yaml", "`yaww`", "`yaw`"]),
        ("misspelt camera field", vec![text("robot.yaml", "camera: {hfov: 60}\n")], &["robot.yaml", "`hfov`", "`hfov_deg`"]),
        ("zero radius", vec![text("robot.yaml", "radius: 0\n")], &["robot.yaml", "radius"]),
        ("wide camera", vec![text("robot.yaml", "camera: {hfov_deg: 200}\n")], &["robot.yaml", "camera"]),
        ("start in a wall", vec![text("robot.yaml", "start: {x: 1.5, y: 8.6, yaw: 0.0}\n")], &["robot.yaml", "start", "inside an obstacle", "nearest point where it fits"]),
        ("start outside the map", vec![text("robot.yaml", "start: {x: 500.0, y: 0.0, yaw: 0.0}\n")], &["robot.yaml", "start", "outside the map"]),
        ("robot too wide for any door", vec![text("robot.yaml", "radius: 1.2\n")], &["places.yaml", "not reachable"]),
    ];
    assert!(variants.len() >= 40, "{}", variants.len());
    for (what, changes, needles) in variants {
        let result = load(None, changes).unwrap_or_else(|_| panic!("{what}: panicked"));
        let err = match result {
            Ok(w) => panic!("{what}: loaded, with warnings {:?}", w.warnings()),
            Err(e) => e.to_string(),
        };
        for n in needles {
            assert!(err.contains(n), "{what}: {err:?} should mention {n:?}");
        }
    }
}

#[test]
fn a_usable_world_with_a_questionable_place_loads_with_a_warning() {
    // The cave's south-east corner is a chamber no passage reaches.
    let places = "destinations:\n  entrance:\n    coords: {x: -7.34, y: -6.74}\n  chamber:\n    coords: {x: 6.74, y: -6.74}\n";
    let w = load(Some(&cave()), vec![text("places.yaml", places)])
        .unwrap()
        .unwrap();
    let warning = w.warnings().join("\n");
    assert!(
        warning.contains("places.yaml")
            && warning.contains("`chamber`")
            && warning.contains("not reachable from the start")
            && warning.contains("nearest reachable point"),
        "{warning}"
    );
    let chamber = w.place("chamber").unwrap();
    assert!(w
        .goal_of(chamber)
        .unwrap_err()
        .to_string()
        .contains("not reachable"));
    let entrance = w.place("entrance").unwrap();
    assert_eq!(w.goal_of(entrance).unwrap(), entrance.position);
    // A P6 colour image is read as map_server reads it (averaged to grey).
    let mut p6 = b"P6\n500 500\n255\n".to_vec();
    let grey =
        sil_world::map_image::decode(&std::fs::read(cave().join("cave.png")).unwrap()).unwrap();
    for v in &grey.data {
        p6.extend_from_slice(&[*v as u8; 3]);
    }
    let w6 = load(
        Some(&cave()),
        vec![
            Write("cave.ppm", p6),
            text(
                "map.yaml",
                "image: cave.ppm\nresolution: 0.032\norigin: [-8.0, -8.0, 0.0]\n",
            ),
        ],
    )
    .unwrap()
    .unwrap();
    let reference = World::load(&cave()).unwrap();
    assert_eq!(w6.map().values(), reference.map().values());
}

//! The generator of the built-in `office` world: a university floor of
//! 30 × 20 m at 0.05 m per cell — a corridor with eleven rooms off it, doors,
//! furniture drawn as obstacles, places named as in the official SIL
//! configuration, and 79 objects of 23 classes. The committed copy in
//! `assets/worlds/office/` is this generator's output
//! (`sil world generate office --out assets/worlds/office`); a test keeps them equal.

use crate::pgm::encode_p5;
use crate::world::WorldFiles;
use std::fmt::Write;
use std::path::PathBuf;

const RES: f64 = 0.05;
const ORIGIN: (f64, f64) = (-2.0, -10.0);
const WIDTH: usize = 600;
const HEIGHT: usize = 400;
const FREE: u8 = 254;
const WALL: u8 = 0;
const UNKNOWN: u8 = 205;
const WALL_T: f64 = 0.15;
/// Interior of the building.
const INNER: (f64, f64, f64, f64) = (-1.5, -9.5, 27.5, 9.5);
/// Corridor walls: the corridor spans y in (-1.5, 1.5).
const CORRIDOR_Y: f64 = 1.5;
const DOOR_W: f64 = 1.0;

struct Room {
    key: &'static str,
    display: &'static str,
    aliases: &'static [&'static str],
    room_type: &'static str,
    north: bool,
    x1: f64,
    door_x: f64,
    place: (f64, f64),
    radius: f64,
}

const ROOMS: &[Room] = &[
    Room {
        key: "professor_office",
        display: "Professor's Office",
        aliases: &["professor room", "prof office"],
        room_type: "office",
        north: true,
        x1: 4.5,
        door_x: 3.5,
        place: (1.5, 5.5),
        radius: 2.5,
    },
    Room {
        key: "secretary_office",
        display: "Secretary Office",
        aliases: &["secretary", "front office"],
        room_type: "office",
        north: true,
        x1: 8.5,
        door_x: 6.5,
        place: (6.5, 5.5),
        radius: 1.5,
    },
    Room {
        key: "phd_office",
        display: "PhD Office",
        aliases: &["phd room", "student office"],
        room_type: "office",
        north: true,
        x1: 14.5,
        door_x: 11.5,
        place: (11.5, 5.5),
        radius: 2.5,
    },
    Room {
        key: "postdoc_office",
        display: "Postdoc Office",
        aliases: &["postdoc room"],
        room_type: "office",
        north: true,
        x1: 19.5,
        door_x: 17.0,
        place: (17.0, 5.5),
        radius: 2.0,
    },
    Room {
        key: "meeting_room",
        display: "Meeting Room",
        aliases: &["conference room", "seminar room"],
        room_type: "meeting_room",
        north: true,
        x1: 27.5,
        door_x: 21.0,
        place: (23.5, 4.0),
        radius: 2.0,
    },
    Room {
        key: "kitchen",
        display: "Kitchen",
        aliases: &["coffee room", "kitchenette"],
        room_type: "kitchen",
        north: false,
        x1: 5.0,
        door_x: 3.5,
        place: (1.75, -4.0),
        radius: 2.0,
    },
    Room {
        key: "printing_room",
        display: "Printing Room",
        aliases: &["printer room", "print room", "copy room"],
        room_type: "printing_room",
        north: false,
        x1: 8.5,
        door_x: 6.75,
        place: (6.75, -5.5),
        radius: 1.5,
    },
    Room {
        key: "robotics_lab",
        display: "Robotics Lab",
        aliases: &["lab", "robot lab", "laboratory"],
        room_type: "lab",
        north: false,
        x1: 17.5,
        door_x: 13.0,
        place: (13.0, -5.5),
        radius: 3.0,
    },
    Room {
        key: "workshop",
        display: "Workshop",
        aliases: &["mechanical workshop"],
        room_type: "workshop",
        north: false,
        x1: 22.5,
        door_x: 20.0,
        place: (20.0, -5.5),
        radius: 2.0,
    },
    Room {
        key: "toilet",
        display: "Toilet",
        aliases: &["restroom", "bathroom", "wc"],
        room_type: "toilet",
        north: false,
        x1: 25.0,
        door_x: 23.75,
        place: (23.75, -5.5),
        radius: 0.75,
    },
    Room {
        key: "elevator",
        display: "Elevator",
        aliases: &["lift"],
        room_type: "elevator",
        north: false,
        x1: 27.5,
        door_x: 26.25,
        place: (26.25, -5.5),
        radius: 0.75,
    },
];

/// Furniture drawn into the map: (class, place, x0, y0, x1, y1, z of the object at its centre).
const FURNITURE: &[(&str, &str, f64, f64, f64, f64, f64)] = &[
    ("desk", "professor_office", 0.7, 8.2, 2.3, 9.0, 0.75),
    ("bookshelf", "professor_office", -1.2, 5.0, -0.8, 6.6, 1.0),
    ("cabinet", "professor_office", 3.6, 8.6, 4.1, 9.1, 0.6),
    ("sofa", "professor_office", -1.2, 2.2, 0.4, 2.9, 0.4),
    ("desk", "secretary_office", 5.7, 8.2, 7.3, 9.0, 0.75),
    ("cabinet", "secretary_office", 7.6, 8.6, 8.1, 9.1, 0.6),
    ("desk", "phd_office", 8.8, 8.2, 10.4, 9.0, 0.75),
    ("desk", "phd_office", 10.7, 8.2, 12.3, 9.0, 0.75),
    ("desk", "phd_office", 12.6, 8.2, 14.2, 9.0, 0.75),
    ("bookshelf", "phd_office", 13.8, 4.0, 14.2, 5.6, 1.0),
    ("desk", "postdoc_office", 15.0, 8.2, 16.6, 9.0, 0.75),
    ("desk", "postdoc_office", 17.4, 8.2, 19.0, 9.0, 0.75),
    ("table", "meeting_room", 21.5, 6.0, 25.5, 8.0, 0.75),
    ("fridge", "kitchen", 3.6, -9.2, 4.4, -8.5, 0.9),
    ("table", "kitchen", 0.5, -7.0, 2.5, -6.0, 0.75),
    ("printer", "printing_room", 6.4, -9.2, 7.2, -8.6, 0.9),
    ("cabinet", "printing_room", 5.3, -9.2, 5.9, -8.6, 0.6),
    ("workbench", "robotics_lab", 9.0, -9.2, 11.0, -8.4, 0.9),
    ("table", "robotics_lab", 12.5, -9.2, 14.0, -8.2, 0.75),
    ("3d_printer", "robotics_lab", 15.5, -9.2, 16.3, -8.5, 1.0),
    ("desk", "robotics_lab", 16.6, -6.5, 17.2, -4.9, 0.75),
    ("cabinet", "robotics_lab", 8.9, -2.9, 9.5, -2.3, 0.6),
    ("workbench", "workshop", 18.0, -9.2, 20.0, -8.4, 0.9),
    ("cabinet", "workshop", 21.6, -9.2, 22.2, -8.4, 0.9),
    ("toilet", "toilet", 23.3, -9.2, 23.9, -8.6, 0.4),
    ("sink", "toilet", 24.2, -9.2, 24.7, -8.8, 0.85),
    ("sofa", "corridor", 9.5, 0.9, 11.3, 1.35, 0.4),
];

/// The kitchen counter: drawn, but the objects on it are its sink and appliances.
const COUNTER: (f64, f64, f64, f64) = (-1.2, -9.2, 3.0, -8.6);

/// Objects not drawn into the map (small, or standing on furniture): (class, place, x, y, z).
const SMALL_OBJECTS: &[(&str, &str, f64, f64, f64)] = &[
    ("monitor", "professor_office", 1.5, 8.8, 1.0),
    ("chair", "professor_office", 1.5, 7.7, 0.45),
    ("plant", "professor_office", 4.1, 2.4, 0.4),
    ("whiteboard", "professor_office", 4.3, 6.0, 1.5),
    ("monitor", "secretary_office", 6.5, 8.8, 1.0),
    ("chair", "secretary_office", 6.5, 7.7, 0.45),
    ("plant", "secretary_office", 5.0, 2.4, 0.4),
    ("bin", "secretary_office", 8.1, 2.3, 0.3),
    ("monitor", "phd_office", 9.6, 8.8, 1.0),
    ("monitor", "phd_office", 11.5, 8.8, 1.0),
    ("monitor", "phd_office", 13.4, 8.8, 1.0),
    ("chair", "phd_office", 9.6, 7.7, 0.45),
    ("chair", "phd_office", 11.5, 7.7, 0.45),
    ("chair", "phd_office", 13.4, 7.7, 0.45),
    ("bin", "phd_office", 9.0, 2.3, 0.3),
    ("plant", "phd_office", 14.0, 2.4, 0.4),
    ("monitor", "postdoc_office", 15.8, 8.8, 1.0),
    ("monitor", "postdoc_office", 18.2, 8.8, 1.0),
    ("chair", "postdoc_office", 15.8, 7.7, 0.45),
    ("chair", "postdoc_office", 18.2, 7.7, 0.45),
    ("laptop", "postdoc_office", 16.2, 8.6, 0.8),
    ("whiteboard", "postdoc_office", 19.3, 5.5, 1.5),
    ("bin", "postdoc_office", 15.0, 2.3, 0.3),
    ("chair", "meeting_room", 22.0, 5.5, 0.45),
    ("chair", "meeting_room", 23.5, 5.5, 0.45),
    ("chair", "meeting_room", 25.0, 5.5, 0.45),
    ("chair", "meeting_room", 23.5, 8.5, 0.45),
    ("whiteboard", "meeting_room", 27.3, 5.0, 1.5),
    ("monitor", "meeting_room", 27.2, 7.0, 1.2),
    ("plant", "meeting_room", 20.0, 9.0, 0.4),
    ("sink", "kitchen", 0.0, -8.9, 0.9),
    ("microwave", "kitchen", 1.5, -8.9, 1.0),
    ("coffee_machine", "kitchen", 2.5, -8.9, 1.0),
    ("chair", "kitchen", 1.5, -5.6, 0.45),
    ("chair", "kitchen", 1.5, -7.4, 0.45),
    ("bin", "kitchen", 4.6, -2.2, 0.3),
    ("plant", "kitchen", -1.1, -2.1, 0.4),
    ("bin", "printing_room", 8.0, -2.3, 0.3),
    ("robot_arm", "robotics_lab", 13.25, -8.7, 1.1),
    ("monitor", "robotics_lab", 16.9, -5.7, 1.0),
    ("chair", "robotics_lab", 16.2, -5.7, 0.45),
    ("whiteboard", "robotics_lab", 8.75, -5.0, 1.5),
    ("plant", "robotics_lab", 17.0, -2.2, 0.4),
    ("laptop", "robotics_lab", 10.5, -8.8, 1.0),
    ("toolbox", "workshop", 19.5, -8.8, 1.0),
    ("bin", "workshop", 18.0, -2.3, 0.3),
    ("mirror", "toilet", 24.45, -9.4, 1.5),
    ("bin", "toilet", 22.9, -2.3, 0.3),
    ("plant", "elevator", 27.1, -2.2, 0.4),
    ("plant", "corridor", -1.1, 1.1, 0.4),
    ("bin", "corridor", 27.1, -1.1, 0.3),
    ("fire_extinguisher", "corridor", 16.0, 1.35, 0.5),
];

struct Canvas {
    px: Vec<u8>,
}

impl Canvas {
    /// Fills the axis-aligned world rectangle `[x0, x1] × [y0, y1]`.
    fn rect(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, value: u8) {
        let col = |x: f64| (((x - ORIGIN.0) / RES).round() as i64).clamp(0, WIDTH as i64) as usize;
        let row = |y: f64| (((y - ORIGIN.1) / RES).round() as i64).clamp(0, HEIGHT as i64) as usize;
        for r in row(y0)..row(y1) {
            let top = HEIGHT - 1 - r;
            for c in col(x0)..col(x1) {
                self.px[top * WIDTH + c] = value;
            }
        }
    }
}

fn draw_map() -> Vec<u8> {
    let mut cv = Canvas {
        px: vec![UNKNOWN; WIDTH * HEIGHT],
    };
    let (ix0, iy0, ix1, iy1) = INNER;
    let t = 0.2;
    cv.rect(ix0 - t, iy0 - t, ix1 + t, iy1 + t, WALL);
    cv.rect(ix0, iy0, ix1, iy1, FREE);
    // Corridor walls, full length, then doors cut into them.
    cv.rect(ix0, CORRIDOR_Y, ix1, CORRIDOR_Y + WALL_T, WALL);
    cv.rect(ix0, -CORRIDOR_Y - WALL_T, ix1, -CORRIDOR_Y, WALL);
    for room in ROOMS {
        // Divider on the room's east side (the outer wall closes the last one).
        if room.x1 < ix1 {
            let (y0, y1) = if room.north {
                (CORRIDOR_Y, iy1)
            } else {
                (iy0, -CORRIDOR_Y)
            };
            cv.rect(room.x1 - WALL_T / 2.0, y0, room.x1 + WALL_T / 2.0, y1, WALL);
        }
    }
    for room in ROOMS {
        let (y0, y1) = if room.north {
            (CORRIDOR_Y, CORRIDOR_Y + WALL_T)
        } else {
            (-CORRIDOR_Y - WALL_T, -CORRIDOR_Y)
        };
        cv.rect(
            room.door_x - DOOR_W / 2.0,
            y0,
            room.door_x + DOOR_W / 2.0,
            y1,
            FREE,
        );
    }
    for &(_, _, x0, y0, x1, y1, _) in FURNITURE {
        cv.rect(x0, y0, x1, y1, WALL);
    }
    let (x0, y0, x1, y1) = COUNTER;
    cv.rect(x0, y0, x1, y1, WALL);
    cv.px
}

fn map_yaml() -> String {
    format!(
        "# Built-in SIL world `office` (generated by sil-world's office.rs; do not edit by hand).\n\
         image: map.pgm\nresolution: {RES}\norigin: [{:.1}, {:.1}, 0.0]\nnegate: 0\n\
         occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n",
        ORIGIN.0, ORIGIN.1
    )
}

fn places_yaml() -> String {
    let mut s = String::from(
        "# Destinations in the schema of the official sil_config.yaml (generated; do not edit).\n\
         destinations:\n  corridor:\n    display_name: \"Corridor\"\n    aliases: [\"hallway\", \"hall\"]\n\
         \x20   coords: {x: 13.0, y: 0.0, z: 0.0}\n    type: corridor\n    radius: 1.5\n",
    );
    for r in ROOMS {
        let aliases: Vec<String> = r.aliases.iter().map(|a| format!("\"{a}\"")).collect();
        let _ = write!(
            s,
            "  {}:\n    display_name: \"{}\"\n    aliases: [{}]\n    coords: {{x: {}, y: {}, z: 0.0}}\n    type: {}\n    radius: {}\n",
            r.key,
            r.display,
            aliases.join(", "),
            r.place.0,
            r.place.1,
            r.room_type,
            r.radius
        );
    }
    s
}

fn objects_yaml() -> String {
    let mut s = String::from(
        "# Ground truth for perception and scoring (generated; do not edit).\nobjects:\n",
    );
    let mut line = |class: &str, place: &str, x: f64, y: f64, z: f64| {
        let _ = writeln!(
            s,
            "  - {{class: {class}, x: {x}, y: {y}, z: {z}, place: {place}}}"
        );
    };
    for &(class, place, x0, y0, x1, y1, z) in FURNITURE {
        line(
            class,
            place,
            round2((x0 + x1) / 2.0),
            round2((y0 + y1) / 2.0),
            z,
        );
    }
    for &(class, place, x, y, z) in SMALL_OBJECTS {
        line(class, place, x, y, z);
    }
    s
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

const ROBOT_YAML: &str = "# The simulated robot of the office world (generated; do not edit).\n\
radius: 0.25\nmax_linear_speed: 1.0\ndefault_linear_speed: 0.5\nmax_angular_speed: 1.5\n\
start: {x: 0.0, y: 0.0, yaw: 0.0}\n\
camera: {hfov_deg: 69.4, range_m: 6.0, width: 640, height: 480, mount_height_m: 1.0}\n";

/// The office world's files, generated in memory.
pub fn files() -> WorldFiles {
    WorldFiles {
        dir: PathBuf::from("<built-in office>"),
        map_yaml: map_yaml(),
        image: ("map.pgm".into(), encode_p5(WIDTH, HEIGHT, &draw_map())),
        places_file: "places.yaml".into(),
        places_yaml: places_yaml(),
        objects_yaml: Some(objects_yaml()),
        robot_yaml: Some(ROBOT_YAML.into()),
    }
}

/// The files of the built-in world, as loaded by `World::builtin("office")`.
pub(crate) fn embedded_files() -> WorldFiles {
    files()
}

/// Writes the generated world into `dir` (created if missing).
pub fn write(dir: &std::path::Path) -> crate::Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, e))?;
    let f = files();
    let mut outputs: Vec<(&str, Vec<u8>)> = vec![
        ("map.yaml", f.map_yaml.into_bytes()),
        ("map.pgm", f.image.1),
        ("places.yaml", f.places_yaml.into_bytes()),
        ("robot.yaml", f.robot_yaml.unwrap_or_default().into_bytes()),
    ];
    outputs.push((
        "objects.yaml",
        f.objects_yaml.unwrap_or_default().into_bytes(),
    ));
    for (name, bytes) in outputs {
        let path = dir.join(name);
        std::fs::write(&path, bytes).map_err(|e| crate::Error::io(&path, e))?;
    }
    Ok(())
}

//! A world: occupancy map, places, objects and robot (DESIGN.md §5), loaded
//! from a directory or from the built-in worlds compiled into the binary.

use crate::geometry::Point;
use crate::map::{Cell, MapYaml, OccupancyMap};
use crate::objects::{parse_objects, Object};
use crate::places::{rank_places, Place, PlaceMatch};
use crate::robot::RobotConfig;
use crate::{pgm, Error, Result};
use std::path::{Path, PathBuf};

/// Names of the built-in worlds.
pub const BUILTIN_WORLDS: [&str; 1] = ["office"];

/// The files of a world, read into memory.
#[derive(Debug, Clone)]
pub struct WorldFiles {
    /// Where the files came from (used in error messages).
    pub dir: PathBuf,
    /// `map.yaml`.
    pub map_yaml: String,
    /// The image `map.yaml` names, with its file name.
    pub image: (String, Vec<u8>),
    /// `places.yaml`.
    pub places_yaml: String,
    /// `objects.yaml`, if present.
    pub objects_yaml: Option<String>,
    /// `robot.yaml`, if present.
    pub robot_yaml: Option<String>,
}

/// A loaded, validated world.
#[derive(Debug, Clone)]
pub struct World {
    name: String,
    map: OccupancyMap,
    places: Vec<Place>,
    objects: Vec<Object>,
    robot: RobotConfig,
    /// For each object standing on occupied cells: the sorted cell indices of
    /// its body (see [`crate::visibility`]).
    object_bodies: Vec<Vec<usize>>,
}

fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}

fn read_optional(path: &Path) -> Result<Option<String>> {
    match std::fs::read_to_string(path) {
        Ok(s) => Ok(Some(s)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(Error::io(path, e)),
    }
}

impl WorldFiles {
    /// Reads a world directory.
    pub fn read_dir(dir: &Path) -> Result<Self> {
        let map_yaml_path = dir.join("map.yaml");
        let map_yaml = read(&map_yaml_path)?;
        let meta: MapYaml = serde_yaml_ng::from_str(&map_yaml).map_err(|e| Error::Yaml {
            path: map_yaml_path.clone(),
            detail: e.to_string(),
        })?;
        let image_path = dir.join(&meta.image);
        let image = std::fs::read(&image_path).map_err(|e| Error::io(&image_path, e))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            map_yaml,
            image: (meta.image, image),
            places_yaml: read(&dir.join("places.yaml"))?,
            objects_yaml: read_optional(&dir.join("objects.yaml"))?,
            robot_yaml: read_optional(&dir.join("robot.yaml"))?,
        })
    }
}

impl World {
    /// Loads a world directory.
    pub fn load(dir: &Path) -> Result<Self> {
        let name = dir.file_name().map_or_else(
            || dir.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        Self::from_files(&name, &WorldFiles::read_dir(dir)?)
    }

    /// A built-in world by name (`office`).
    pub fn builtin(name: &str) -> Result<Self> {
        match name {
            "office" => Self::from_files("office", &crate::office::embedded_files()),
            other => Err(Error::UnknownWorld(other.to_string())),
        }
    }

    /// A built-in world's name, or a path to a world directory.
    pub fn resolve(name_or_path: &str) -> Result<Self> {
        if BUILTIN_WORLDS.contains(&name_or_path) {
            return Self::builtin(name_or_path);
        }
        let dir = Path::new(name_or_path);
        if dir.join("map.yaml").is_file() {
            return Self::load(dir);
        }
        Err(Error::UnknownWorld(name_or_path.to_string()))
    }

    /// Builds and validates a world from its files.
    pub fn from_files(name: &str, files: &WorldFiles) -> Result<Self> {
        let dir = &files.dir;
        let map_path = dir.join("map.yaml");
        let meta: MapYaml = serde_yaml_ng::from_str(&files.map_yaml).map_err(|e| Error::Yaml {
            path: map_path.clone(),
            detail: e.to_string(),
        })?;
        let image_path = dir.join(&files.image.0);
        let img = pgm::parse(&files.image.1).map_err(|detail| Error::Image {
            path: image_path,
            detail,
        })?;
        check_map_meta(&meta, &map_path)?;
        let map = OccupancyMap::from_image(&img, &meta);
        let places_path = dir.join("places.yaml");
        let places = crate::places::parse_places(&files.places_yaml, &places_path)?;
        for p in &places {
            match map.cell_at(p.position) {
                None => {
                    return Err(Error::entry(
                        &places_path,
                        &p.key,
                        format!("({}, {}) lies outside the map", p.position.x, p.position.y),
                    ))
                }
                Some(Cell::Free) => {}
                Some(_) => {
                    return Err(Error::entry(
                        &places_path,
                        &p.key,
                        format!(
                            "({}, {}) lies inside an obstacle",
                            p.position.x, p.position.y
                        ),
                    ))
                }
            }
        }
        let objects = match &files.objects_yaml {
            Some(text) => parse_objects(text, &dir.join("objects.yaml"), |k| {
                places.iter().any(|p| p.key == k)
            })?,
            None => Vec::new(),
        };
        let robot_path = dir.join("robot.yaml");
        let robot = match &files.robot_yaml {
            Some(text) => RobotConfig::parse(text, &robot_path)?,
            None => RobotConfig::default(),
        };
        if map.cell_at(robot.start.point()) != Some(Cell::Free) {
            return Err(Error::entry(
                &robot_path,
                "start",
                "the start pose is outside the map or not in free space",
            ));
        }
        let object_bodies = objects
            .iter()
            .map(|o| crate::visibility::object_body(&map, Point::new(o.x, o.y)))
            .collect();
        Ok(Self {
            name: name.to_string(),
            map,
            places,
            objects,
            robot,
            object_bodies,
        })
    }

    /// The world's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The occupancy map.
    pub fn map(&self) -> &OccupancyMap {
        &self.map
    }

    /// The places, sorted by key.
    pub fn places(&self) -> &[Place] {
        &self.places
    }

    /// The place with this exact key.
    pub fn place(&self, key: &str) -> Option<&Place> {
        self.places.iter().find(|p| p.key == key)
    }

    /// Candidates for a spoken place name, best first (score ≥ `min_score`).
    pub fn find_places(&self, query: &str, min_score: f64) -> Vec<PlaceMatch> {
        rank_places(&self.places, query, min_score)
    }

    /// The ground-truth objects (for scoring and the perception simulator only).
    pub fn objects(&self) -> &[Object] {
        &self.objects
    }

    /// The body cells of object `index` (empty when it stands on a free cell).
    pub fn object_body(&self, index: usize) -> &[usize] {
        self.object_bodies.get(index).map_or(&[], Vec::as_slice)
    }

    /// The robot's description.
    pub fn robot(&self) -> &RobotConfig {
        &self.robot
    }

    /// The place whose area contains `p` (the nearest such); else the nearest
    /// place in line of sight; else the nearest place.
    pub fn place_of(&self, p: Point) -> Option<&Place> {
        let by_distance =
            |a: &&Place, b: &&Place| a.position.distance(p).total_cmp(&b.position.distance(p));
        self.places
            .iter()
            .filter(|pl| pl.position.distance(p) <= pl.radius)
            .min_by(by_distance)
            .or_else(|| {
                self.places
                    .iter()
                    .filter(|pl| crate::visibility::segment_clear(&self.map, p, pl.position))
                    .min_by(by_distance)
            })
            .or_else(|| self.places.iter().min_by(by_distance))
    }
}

fn check_map_meta(meta: &MapYaml, path: &Path) -> Result<()> {
    if !(meta.resolution.is_finite() && meta.resolution > 0.0) {
        return Err(Error::entry(
            path,
            "resolution",
            format!("must be a positive number, got {}", meta.resolution),
        ));
    }
    if meta.origin.iter().any(|v| !v.is_finite()) {
        return Err(Error::entry(
            path,
            "origin",
            format!("must be finite, got {:?}", meta.origin),
        ));
    }
    for (name, t) in [
        ("occupied_thresh", meta.occupied_thresh),
        ("free_thresh", meta.free_thresh),
    ] {
        if !(0.0..=1.0).contains(&t) {
            return Err(Error::entry(
                path,
                name,
                format!("must be in [0, 1], got {t}"),
            ));
        }
    }
    if meta.free_thresh > meta.occupied_thresh {
        return Err(Error::entry(
            path,
            "free_thresh",
            "must not exceed occupied_thresh",
        ));
    }
    Ok(())
}

//! A world: occupancy map, places, objects and robot (DESIGN.md §5), loaded
//! from a directory or from the built-in worlds compiled into the binary.

use crate::geometry::Point;
use crate::map::{Cell, MapYaml, OccupancyGrid, OccupancyMap};
use crate::objects::{parse_objects, Object};
use crate::places::{parse_destinations, rank_places, Place, PlaceMatch};
use crate::reach::Reach;
use crate::robot::RobotConfig;
use crate::{map_image, planner, Error, Result};
use std::path::{Path, PathBuf};

/// The score of [`World::find_places`] at which a spoken phrase is taken
/// as naming a place of the world (a typo or another spelling of its name).
pub const PLACE_NAME_SCORE: f64 = 0.85;

/// Names of the built-in worlds.
pub const BUILTIN_WORLDS: [&str; 1] = ["office"];

/// The places file of a world directory: `places.yaml`, or else the SIL
/// authors' `sil_config.yaml` (whose `destinations` are the places).
pub const PLACES_FILES: [&str; 2] = ["places.yaml", "sil_config.yaml"];

/// The files of a world, read into memory.
#[derive(Debug, Clone)]
pub struct WorldFiles {
    /// Where the files came from (used in error messages).
    pub dir: PathBuf,
    /// `map.yaml`.
    pub map_yaml: String,
    /// The image `map.yaml` names: its path as resolved (relative to `dir`
    /// unless absolute, as map_server resolves it), and its bytes.
    pub image: (String, Vec<u8>),
    /// Which places file was read (one of `PLACES_FILES`).
    pub places_file: String,
    /// Its contents.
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
    /// Where navigation to each place (same order) ends, or why it cannot.
    goals: Vec<Goal>,
    objects: Vec<Object>,
    robot: RobotConfig,
    /// For each object standing on occupied cells: the sorted cell indices of
    /// its body (see [`crate::visibility`]).
    object_bodies: Vec<Vec<usize>>,
    /// What loading found questionable but not fatal.
    warnings: Vec<String>,
    /// The world's `sil_config.yaml` (see [`World::sil_config`]).
    sil_config: Option<PathBuf>,
}

/// Where navigation to a place ends.
#[derive(Debug, Clone)]
enum Goal {
    /// Here.
    At(Point),
    /// Nowhere, for this reason.
    Unreachable(String),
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

/// The places file of `dir` and its contents.
fn read_places(dir: &Path) -> Result<(String, String)> {
    for name in PLACES_FILES {
        if let Some(text) = read_optional(&dir.join(name))? {
            return Ok((name.to_string(), text));
        }
    }
    Err(Error::entry(
        dir,
        "places",
        "neither places.yaml nor sil_config.yaml is there: a world names its places in one of them",
    ))
}

impl WorldFiles {
    /// Reads a world directory.
    pub fn read_dir(dir: &Path) -> Result<Self> {
        let map_yaml_path = dir.join("map.yaml");
        let map_yaml = read(&map_yaml_path)?;
        let meta: MapYaml = crate::yaml::parse(&map_yaml, &map_yaml_path)?;
        let image_path = dir.join(&meta.image);
        let image = std::fs::read(&image_path).map_err(|e| {
            Error::entry(
                &map_yaml_path,
                "image",
                format!("cannot read {}: {e}", image_path.display()),
            )
        })?;
        let (places_file, places_yaml) = read_places(dir)?;
        Ok(Self {
            dir: dir.to_path_buf(),
            map_yaml,
            image: (image_path.display().to_string(), image),
            places_file,
            places_yaml,
            objects_yaml: read_optional(&dir.join("objects.yaml"))?,
            robot_yaml: read_optional(&dir.join("robot.yaml"))?,
        })
    }
}

impl World {
    /// Loads a world directory.
    pub fn load(dir: &Path) -> Result<Self> {
        Self::from_files(&dir_name(dir), &WorldFiles::read_dir(dir)?)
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
        let map_path = files.dir.join("map.yaml");
        let meta: MapYaml = crate::yaml::parse(&files.map_yaml, &map_path)?;
        check_map_meta(&meta, &map_path)?;
        let img = map_image::decode(&files.image.1).map_err(|e| Error::Image {
            path: PathBuf::from(&files.image.0),
            detail: e.to_string(),
        })?;
        let map = OccupancyMap::from_image(&img, &meta);
        drop(img);
        Self::with_map(name, map, files)
    }

    /// A world on a map a robot published (`nav_msgs/OccupancyGrid` on
    /// `/map`), with the places, objects and robot of `dir` (a world
    /// directory without its map, or the folder of a `sil_config.yaml`).
    pub fn from_grid(name: &str, grid: OccupancyGrid, dir: &Path) -> Result<Self> {
        let map = OccupancyMap::from_grid(grid).map_err(|e| Error::Image {
            path: PathBuf::from("/map (nav_msgs/OccupancyGrid)"),
            detail: e.to_string(),
        })?;
        let (places_file, places_yaml) = read_places(dir)?;
        let files = WorldFiles {
            dir: dir.to_path_buf(),
            map_yaml: String::new(),
            image: (String::new(), Vec::new()),
            places_file,
            places_yaml,
            objects_yaml: read_optional(&dir.join("objects.yaml"))?,
            robot_yaml: read_optional(&dir.join("robot.yaml"))?,
        };
        Self::with_map(name, map, &files)
    }

    fn with_map(name: &str, map: OccupancyMap, files: &WorldFiles) -> Result<Self> {
        let dir = &files.dir;
        let places_path = dir.join(&files.places_file);
        let destinations = parse_destinations(&files.places_yaml, &places_path)?;
        let places = destinations.places;
        let robot_path = dir.join("robot.yaml");
        let robot = match &files.robot_yaml {
            Some(text) => RobotConfig::parse(text, &robot_path)?,
            None => RobotConfig::default(),
        };
        let start_cell = check_start(&map, &robot, files.robot_yaml.is_some(), dir)?;
        let reach = Reach::from(&map, start_cell, planner::safety_radius(&map, robot.radius));
        let mut warnings = Vec::new();
        let goals: Vec<_> = places
            .iter()
            .map(|p| place_goal(&map, &reach, p, &robot, &places_path, &mut warnings))
            .collect();
        drop(reach);
        if goals.iter().all(|g| matches!(g, Goal::Unreachable(_))) {
            return Err(Error::entry(
                &places_path,
                "destinations",
                format!(
                    "none of the {} places can be reached from the start ({:.2}, {:.2}): {}",
                    places.len(),
                    robot.start.x,
                    robot.start.y,
                    goals
                        .iter()
                        .filter_map(|g| match g {
                            Goal::Unreachable(why) => Some(why.as_str()),
                            Goal::At(_) => None,
                        })
                        .collect::<Vec<_>>()
                        .join("; ")
                ),
            ));
        }
        let objects = match &files.objects_yaml {
            Some(text) => parse_objects(text, &dir.join("objects.yaml"), |k| {
                places.iter().any(|p| p.key == k)
            })?,
            None => Vec::new(),
        };
        let object_bodies = objects
            .iter()
            .map(|o| crate::visibility::object_body(&map, Point::new(o.x, o.y)))
            .collect();
        Ok(Self {
            name: name.to_string(),
            map,
            places,
            goals,
            objects,
            robot,
            object_bodies,
            warnings,
            sil_config: if destinations.config_sections.is_empty() {
                Some(dir.join("sil_config.yaml")).filter(|p| p.is_file())
            } else {
                Some(places_path)
            },
        })
    }

    /// What loading found questionable but not fatal (a place the robot
    /// cannot stand on, or cannot reach): one sentence each, naming the
    /// place, the file and what navigation does instead.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The world's `sil_config.yaml`, whose sections other than
    /// `destinations` are settings for the agent: the places file when it
    /// is one, else a `sil_config.yaml` in the world's directory.
    pub fn sil_config(&self) -> Option<&Path> {
        self.sil_config.as_deref()
    }

    /// Replaces the robot's speeds, turn rate and camera (from a
    /// configuration file); its footprint and start, which the places were
    /// checked with, must stay as loaded.
    pub fn set_robot(&mut self, robot: RobotConfig, source: &Path) -> Result<()> {
        if robot.radius != self.robot.radius || robot.start != self.robot.start {
            return Err(Error::entry(
                source,
                "robot",
                "a configuration may change the robot's speeds and camera, not its radius or start",
            ));
        }
        robot.validate(source)?;
        self.robot = robot;
        Ok(())
    }

    /// Where navigation to `place` ends: its position, or the nearest point
    /// within its radius where the robot fits and that it can reach from
    /// the start; or why there is none.
    pub fn goal_of(&self, place: &Place) -> Result<Point> {
        let i = self.places.iter().position(|p| p.key == place.key);
        match i.and_then(|i| self.goals.get(i)) {
            Some(Goal::At(p)) => Ok(*p),
            Some(Goal::Unreachable(why)) => Err(Error::NoGoal(why.clone())),
            None => Err(Error::NoGoal(format!(
                "no place `{}` in this world",
                place.key
            ))),
        }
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

    /// Candidates for a spoken place name, best first (score ≥ `min_score`;
    /// [`PLACE_NAME_SCORE`] takes a phrase as naming the place).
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

fn dir_name(dir: &Path) -> String {
    dir.file_name().map_or_else(
        || dir.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Why a robot needing clearance `radius` cannot stand at `p`, in words
/// (`None`: it can).
fn describe_spot(map: &OccupancyMap, p: Point, radius: f64) -> Option<&'static str> {
    match map.cell_at(p) {
        None => Some("outside the map"),
        Some(Cell::Occupied) => Some("inside an obstacle"),
        Some(Cell::Unknown) => Some("in unexplored space"),
        Some(Cell::Free) if map.clearance_at(p) <= radius => {
            Some("too close to an obstacle for the robot")
        }
        Some(Cell::Free) => None,
    }
}

/// Checks that the robot fits at its start; returns the start's cell.
fn check_start(
    map: &OccupancyMap,
    robot: &RobotConfig,
    has_robot_yaml: bool,
    dir: &Path,
) -> Result<(usize, usize)> {
    let p = robot.start.point();
    let fits = map
        .cell_of(p)
        .filter(|_| map.clearance_at(p) > robot.radius);
    if let Some(cell) = fits {
        return Ok(cell);
    }
    let what = describe_spot(map, p, robot.radius).unwrap_or("where the robot fits");
    let nearest = nearest_fit(map, p, robot.radius)
        .map(|q| {
            format!(
                "; the nearest point where it fits is ({:.2}, {:.2})",
                q.x, q.y
            )
        })
        .unwrap_or_default();
    let detail = format!(
        "({:.2}, {:.2}) is {what} (robot radius {} m){nearest}",
        p.x, p.y, robot.radius
    );
    Err(if has_robot_yaml {
        Error::entry(dir.join("robot.yaml"), "start", detail)
    } else {
        Error::entry(
            dir,
            "start",
            format!(
                "there is no robot.yaml, so the robot starts at the default start, the map frame's origin: {detail}; write a robot.yaml with `start: {{x: …, y: …, yaw: …}}`"
            ),
        )
    })
}

/// The free cell nearest `p` (on the map or off it) where a disk of
/// `radius` fits, searching a disk of 20 m.
fn nearest_fit(map: &OccupancyMap, p: Point, radius: f64) -> Option<Point> {
    let local = map.origin().inverse_transform(p);
    let res = map.resolution();
    let cell = (
        (local.x / res).floor() as i64,
        (local.y / res).floor() as i64,
    );
    planner::snap(map, cell, radius, 20.0).map(|(c, r)| map.cell_center(c, r))
}

/// Where navigation to `place` ends, warning when that is not the place's
/// own position.
fn place_goal(
    map: &OccupancyMap,
    reach: &Reach<'_>,
    place: &Place,
    robot: &RobotConfig,
    path: &Path,
    warnings: &mut Vec<String>,
) -> Goal {
    let p = place.position;
    let safe = planner::safety_radius(map, robot.radius);
    if let Some((c, r)) = map.cell_of(p) {
        if map.clearance(c, r) > safe && reach.contains(c, r) {
            return Goal::At(p);
        }
    }
    let spot = describe_spot(map, p, safe).unwrap_or("not reachable from the start");
    let at = format!(
        "place `{}` at ({:.2}, {:.2}) is {spot}",
        place.key, p.x, p.y
    );
    if let Some((q, d)) = reach.nearest(p, Some(place.radius)) {
        warnings.push(format!(
            "{}: {at}; navigation there ends at ({:.2}, {:.2}), {d:.2} m away, within its radius of {} m",
            path.display(),
            q.x,
            q.y,
            place.radius
        ));
        return Goal::At(q);
    }
    let why = match reach.nearest(p, None) {
        Some((q, d)) => format!(
            "{at}; the nearest reachable point is ({:.2}, {:.2}), {d:.2} m away, outside its radius of {} m",
            q.x, q.y, place.radius
        ),
        None => format!("{at}; no point of the map is reachable"),
    };
    warnings.push(format!("{}: {why}", path.display()));
    Goal::Unreachable(why)
}

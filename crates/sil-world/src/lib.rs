//! # sil-world
//!
//! The worlds SIL acts in, offline and fast, with a ROS user's conventions:
//! `map_server` occupancy maps, destinations in the official
//! `sil_config.yaml` schema, objects, and a robot description (DESIGN.md §5);
//! an A* planner; a differential-drive simulator on a simulated clock;
//! line-of-sight visibility; and simulated RGB-D perception through the real
//! math (projection, back-projection, Kalman tracking into a semantic map).
//!
//! ```
//! use sil_world::{plan, World};
//! let world = World::builtin("office").unwrap();
//! let kitchen = world.place("kitchen").unwrap();
//! let path = plan(world.map(), world.robot().start.point(), kitchen.position, world.robot().radius).unwrap();
//! assert!(path.length_m > 3.0);
//! ```

mod error;
pub mod geometry;
pub mod map;
pub mod map_image;
pub mod objects;
pub mod office;
pub mod perception;
pub mod pgm;
pub mod places;
mod planner;
mod reach;
pub mod render;
pub mod robot;
pub mod sim;
pub mod visibility;
mod world;
mod yaml;

pub use error::{Error, Result};
pub use geometry::{normalize_angle, Point, Pose};
pub use map::{Cell, MapMode, OccupancyGrid, OccupancyMap};
pub use objects::Object;
pub use places::{Place, PlaceMatch};
pub use planner::{
    plan, plan_to_vicinity, safety_radius, segment_passable, End, NoPath, Path, GOAL_SNAP_M,
};
pub use robot::{CameraConfig, RobotConfig};
pub use sim::{Motion, MotionError, MotionReport, Outcome, Sample, SimConfig, SimRobot};
pub use world::{World, WorldFiles, BUILTIN_WORLDS, PLACE_NAME_SCORE};

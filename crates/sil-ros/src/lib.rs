//! `sil ros`: the SIL agent as a ROS node on a real robot (DESIGN.md §8).
//!
//! - [`bus`]: what the node needs from a middleware; [`ros1`] implements it
//!   over rosrust, [`ros2`] over ros2-client on RustDDS (both pure Rust: no
//!   ROS install is needed to build); [`ros2_nav`] is its client of Nav2's
//!   `navigate_to_pose` action.
//! - [`base`]: the robot base as the node sees it — pose in the map frame,
//!   the one gate every velocity goes through, the halt.
//! - [`control`]: closed-loop primitive skills and a path follower on odometry.
//! - [`robot`]: [`RosRobot`], the agent's `Robot` seam on a real robot.
//! - [`detections`]: the perception seam (`/sil_detections`).
//! - [`estop`]: `/emergency_stop` in `std_msgs/Bool`, `Empty` or `String`.
//! - [`node`]: the topic interface around the agent: turns, stops, the
//!   watchdog, status, feedback and commands.
//! - [`topics`]: the topic names, from the authors' `sil_config.yaml`.

pub mod base;
pub mod bus;
pub mod control;
pub mod detections;
mod error;
pub mod estop;
pub mod feedback;
pub mod node;
pub mod robot;
pub mod ros1;
pub mod ros2;
pub mod ros2_msg;
pub mod ros2_nav;
pub mod topics;

pub use base::Base;
pub use error::{Error, Result};
pub use node::{Bridge, BridgeOptions, ShutdownHandle};
pub use robot::RosRobot;
pub use topics::Topics;

//! The ROS 2 messages the node uses, as serde structs whose field order is
//! the CDR layout of their `.msg` definitions (ROS 2 Humble and Jazzy share
//! them). Their DDS type names are `<package>::msg::dds_::<Name>_`.

#![allow(missing_docs)]

use serde::{Deserialize, Serialize};
use serde_big_array::BigArray;

pub mod builtin_interfaces {
    use super::*;

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Time {
        pub sec: i32,
        pub nanosec: u32,
    }

    impl Time {
        /// Now, on the system clock.
        pub fn now() -> Self {
            let d = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap_or_default();
            Self {
                sec: i32::try_from(d.as_secs()).unwrap_or(i32::MAX),
                nanosec: d.subsec_nanos(),
            }
        }
    }
}

pub mod std_msgs {
    use super::*;

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct String {
        pub data: std::string::String,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct Bool {
        pub data: bool,
    }

    /// `std_msgs/Empty`: IDL gives an empty structure one octet.
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct Empty {
        pub structure_needs_at_least_one_member: u8,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct Header {
        pub stamp: builtin_interfaces::Time,
        pub frame_id: std::string::String,
    }
}

pub mod geometry_msgs {
    use super::*;

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Vector3 {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Twist {
        pub linear: Vector3,
        pub angular: Vector3,
    }

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Point {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }

    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    pub struct Quaternion {
        pub x: f64,
        pub y: f64,
        pub z: f64,
        pub w: f64,
    }

    impl Default for Quaternion {
        fn default() -> Self {
            Self {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 1.0,
            }
        }
    }

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Pose {
        pub position: Point,
        pub orientation: Quaternion,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct PoseStamped {
        pub header: std_msgs::Header,
        pub pose: Pose,
    }

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct PoseWithCovariance {
        pub pose: Pose,
        #[serde(with = "BigArray")]
        pub covariance: [f64; 36],
    }

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct TwistWithCovariance {
        pub twist: Twist,
        #[serde(with = "BigArray")]
        pub covariance: [f64; 36],
    }

    #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
    pub struct Transform {
        pub translation: Vector3,
        pub rotation: Quaternion,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct TransformStamped {
        pub header: std_msgs::Header,
        pub child_frame_id: std::string::String,
        pub transform: Transform,
    }
}

pub mod nav2_msgs {
    //! Nav2's `NavigateToPose` action's goal.
    use super::*;

    /// The goal: a pose in a frame, and the behaviour tree ("" is Nav2's
    /// default).
    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct NavigateToPoseGoal {
        pub pose: geometry_msgs::PoseStamped,
        pub behavior_tree: std::string::String,
    }
}

pub mod nav_msgs {
    use super::*;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    pub struct Odometry {
        pub header: std_msgs::Header,
        pub child_frame_id: std::string::String,
        pub pose: geometry_msgs::PoseWithCovariance,
        pub twist: geometry_msgs::TwistWithCovariance,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct MapMetaData {
        pub map_load_time: builtin_interfaces::Time,
        pub resolution: f32,
        pub width: u32,
        pub height: u32,
        pub origin: geometry_msgs::Pose,
    }

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct OccupancyGrid {
        pub header: std_msgs::Header,
        pub info: MapMetaData,
        pub data: Vec<i8>,
    }
}

pub mod tf2_msgs {
    use super::*;

    #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
    pub struct TFMessage {
        pub transforms: Vec<geometry_msgs::TransformStamped>,
    }
}

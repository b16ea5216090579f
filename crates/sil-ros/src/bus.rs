//! What the node needs from a middleware, whichever ROS it is: the
//! messages it receives ([`Inbound`]) and the ones it sends ([`Bus`]).
//! The ROS 1 backend ([`crate::ros1`]) implements both over TCPROS.

use crate::control::Twist;
use crate::topics::Topics;
use sil_world::map::OccupancyGrid;
use sil_world::Pose;
use std::sync::Arc;
use std::time::Duration;

/// An odometry message, reduced to the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Odometry {
    /// The frame of the pose (usually `odom`), without a leading `/`.
    pub frame: String,
    /// Pose of the base in `frame`.
    pub pose: Pose,
    /// Linear speed, m/s.
    pub linear: f64,
    /// Angular speed, rad/s.
    pub angular: f64,
}

/// One planar transform from a `/tf` message: the pose of `child` in `parent`.
#[derive(Debug, Clone, PartialEq)]
pub struct Transform {
    /// Parent frame, without a leading `/`.
    pub parent: String,
    /// Child frame, without a leading `/`.
    pub child: String,
    /// The child's origin and heading in the parent frame.
    pub pose: Pose,
}

/// Where a navigation goal stands (actionlib's and Nav2's states, merged).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalState {
    /// Accepted, not yet running.
    Pending,
    /// Running.
    Active,
    /// Reached.
    Succeeded,
    /// Cancelled before it was reached.
    Cancelled,
    /// The navigator gave up.
    Aborted,
    /// The navigator refused it.
    Rejected,
    /// The navigator no longer knows it.
    Lost,
}

impl GoalState {
    /// Whether the goal is over.
    pub fn is_final(self) -> bool {
        !matches!(self, GoalState::Pending | GoalState::Active)
    }
}

/// A message from the middleware.
#[derive(Debug, Clone)]
pub enum Inbound {
    /// What the human said (`/llm_input`).
    Utterance(String),
    /// Explicit feedback, JSON (`/sil_feedback`).
    Feedback(String),
    /// A node command (`/sil_command`).
    Command(String),
    /// A message on `/emergency_stop`, read by its type ([`crate::estop`]).
    EmergencyStop(crate::estop::Signal),
    /// Whether `/emergency_stop` can be read: the reason when a publisher's
    /// type cannot, None when every publisher's can (again).
    EmergencyStopUnreadable(Option<String>),
    /// Detections from an external detector, JSON (`/sil_detections`).
    Detections(String),
    /// The robot's odometry.
    Odometry(Odometry),
    /// Transforms from `/tf` or `/tf_static`.
    Transforms(Vec<Transform>),
    /// A navigation goal's state, with the navigator's words.
    Goal {
        /// The goal's id.
        id: String,
        /// Its state.
        state: GoalState,
        /// What the navigator said about it.
        text: String,
    },
}

/// The text topics the node publishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextTopic {
    /// Every reply and question (`/llm_output`).
    Output,
    /// The same, to be spoken (`/tts_text`).
    Tts,
    /// Replies only (`/sil_response`).
    Response,
    /// Questions with their options, JSON (`/sil_clarification`).
    Clarification,
    /// The status, JSON (`/sil_status`).
    Status,
    /// Per-turn metrics, JSON (`/sil_metrics`).
    Metrics,
    /// Per-turn beliefs, JSON (`/sil_beliefs`).
    Beliefs,
    /// Every event, JSON (`/sil_events`).
    Events,
}

/// A middleware failure.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct BusError(pub String);

/// What a text message on an input topic becomes.
pub type Wrap = fn(String) -> Inbound;

/// The text topics the node reads, each with the [`Inbound`] its messages
/// become: the same for both ROS versions.
pub fn text_inputs(topics: &Topics) -> [(&str, Wrap); 4] {
    [
        (&topics.llm_input, Inbound::Utterance),
        (&topics.sil_feedback, Inbound::Feedback),
        (&topics.sil_command, Inbound::Command),
        (&topics.sil_detections, Inbound::Detections),
    ]
}

/// The text and velocity half of a [`Bus`] impl, the same for both ROS
/// versions: their generated `std_msgs/String` and `geometry_msgs/Twist`
/// have the same fields, and only the publisher's method (`$send`)
/// differs. Expects `texts: TextPublishers<_>`, `cmd_vel` and a `bus_err`
/// in the implementing module.
macro_rules! publish_text_and_twist {
    ($send:ident) => {
        fn publish_text(&self, topic: TextTopic, text: &str) -> Result<(), BusError> {
            let Some(p) = self.texts.get(topic) else {
                return Ok(());
            };
            p.$send(std_msgs::String { data: text.into() })
                .map_err(|e| bus_err("publishing text", e))
        }

        fn publish_twist(&self, t: Twist) -> Result<(), BusError> {
            let mut m = geometry_msgs::Twist::default();
            m.linear.x = t.linear;
            m.angular.z = t.angular;
            self.cmd_vel
                .$send(m)
                .map_err(|e| bus_err("publishing cmd_vel", e))
        }
    };
}
pub(crate) use publish_text_and_twist;

/// The outbound side of a middleware.
pub trait Bus: Send + Sync {
    /// Publishes `text` on a text topic.
    fn publish_text(&self, topic: TextTopic, text: &str) -> Result<(), BusError>;
    /// Publishes a velocity command on `/cmd_vel`.
    fn publish_twist(&self, twist: Twist) -> Result<(), BusError>;
    /// Whether a navigation action server is there now.
    fn navigation_available(&self) -> bool;
    /// Sends a navigation goal in the `map` frame.
    fn send_goal(&self, id: &str, goal: Pose) -> Result<(), BusError>;
    /// Cancels a navigation goal.
    fn cancel_goal(&self, id: &str) -> Result<(), BusError>;
    /// Where the middleware is (the master's address, the domain).
    fn describe(&self) -> String;
}

/// Where the middleware hands each message it receives (its callback threads).
pub type Sink = Arc<dyn Fn(Inbound) + Send + Sync>;

/// A middleware node: the outbound [`Bus`] plus subscribing and the map.
pub trait Middleware: Bus {
    /// Subscribes to every input topic; each message goes to `sink`.
    fn subscribe(&self, topics: &Topics, sink: Sink) -> Result<(), BusError>;
    /// Waits up to `timeout` for a map on `topic` (latched / transient-local).
    fn wait_for_map(
        &self,
        topic: &str,
        timeout: Duration,
    ) -> Result<Option<OccupancyGrid>, BusError>;
    /// Leaves the graph (unregisters, stops the reader threads).
    fn shutdown(&self);
}

/// The text publishers of a node, by topic.
#[derive(Debug)]
pub struct TextPublishers<P>(pub Vec<(TextTopic, P)>);

impl<P> TextPublishers<P> {
    /// The publisher of `topic`.
    pub fn get(&self, topic: TextTopic) -> Option<&P> {
        self.0.iter().find(|(t, _)| *t == topic).map(|(_, p)| p)
    }
}

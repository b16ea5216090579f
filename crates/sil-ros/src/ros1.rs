//! The ROS 1 backend over rosrust, a pure-Rust client (XML-RPC to the
//! master, TCPROS to the peers): no ROS install is needed to build it. The
//! message types are generated at compile time from the `.msg` files under
//! `msg/` (copied from ROS Noetic's message packages, BSD licence).
//!
//! Navigation speaks the actionlib protocol of `move_base` over its five
//! topics (`goal`, `cancel`, `status`, `result`, `feedback`), as every
//! actionlib client does.

use crate::bus::{
    Bus, BusError, GoalState, Inbound, Middleware, Odometry, Sink, TextPublishers, TextTopic,
    Transform,
};
use crate::control::Twist;
use crate::estop::{self, Kind, Publishers};
use crate::topics::Topics;
use sil_world::map::OccupancyGrid;
use sil_world::Pose;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Message types generated from `msg/`.
#[allow(missing_docs, clippy::all)]
pub mod msg {
    rosrust::rosmsg_include!(
        std_msgs / String,
        geometry_msgs / Twist,
        nav_msgs / Odometry,
        nav_msgs / OccupancyGrid,
        tf2_msgs / TFMessage,
        actionlib_msgs / GoalID,
        actionlib_msgs / GoalStatusArray,
        move_base_msgs / MoveBaseActionGoal,
        move_base_msgs / MoveBaseActionResult
    );
}

use msg::{actionlib_msgs, geometry_msgs, move_base_msgs, nav_msgs, std_msgs, tf2_msgs};

/// The navigator counts as there while its status came this recently
/// (actionlib servers publish it at 5 Hz).
const STATUS_FRESH: Duration = Duration::from_secs(2);

/// A ROS 1 node.
pub struct Ros1 {
    master: String,
    texts: TextPublishers<rosrust::Publisher<std_msgs::String>>,
    cmd_vel: rosrust::Publisher<geometry_msgs::Twist>,
    goal: rosrust::Publisher<move_base_msgs::MoveBaseActionGoal>,
    cancel: rosrust::Publisher<actionlib_msgs::GoalID>,
    status_seen: Arc<Mutex<Option<Instant>>>,
    subscribers: Mutex<Vec<rosrust::Subscriber>>,
    estop: Arc<Publishers>,
    running: Arc<AtomicBool>,
}

fn bus_err(what: &str, e: impl std::fmt::Display) -> BusError {
    BusError(format!("{what}: {e}"))
}

fn yaw_of(q: &geometry_msgs::Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

fn quaternion(yaw: f64) -> geometry_msgs::Quaternion {
    geometry_msgs::Quaternion {
        x: 0.0,
        y: 0.0,
        z: (yaw / 2.0).sin(),
        w: (yaw / 2.0).cos(),
    }
}

fn frame(id: &str) -> String {
    id.trim_start_matches('/').to_string()
}

fn goal_state(status: u8) -> GoalState {
    match status {
        0 => GoalState::Pending,
        1 | 6 | 7 => GoalState::Active,
        3 => GoalState::Succeeded,
        2 | 8 => GoalState::Cancelled,
        4 => GoalState::Aborted,
        5 => GoalState::Rejected,
        _ => GoalState::Lost,
    }
}

impl Ros1 {
    /// Registers node `name` with the master of `ROS_MASTER_URI` and
    /// advertises the node's topics. Fails, saying where it looked, when no
    /// master answers.
    pub fn connect(name: &str, topics: &Topics) -> Result<Self, BusError> {
        let master =
            std::env::var("ROS_MASTER_URI").unwrap_or_else(|_| "http://localhost:11311/".into());
        rosrust::try_init_with_options(name, false).map_err(|e| {
            BusError(format!(
                "cannot reach the ROS master at {master} (ROS_MASTER_URI): {e}. Is roscore running?"
            ))
        })?;
        let text =
            |t: &str| rosrust::publish::<std_msgs::String>(t, 100).map_err(|e| bus_err(t, e));
        let mut status = text(&topics.sil_status)?;
        // A GUI that connects late still sees the last status.
        status.set_latching(true);
        let texts = TextPublishers(vec![
            (TextTopic::Output, text(&topics.llm_output)?),
            (TextTopic::Tts, text(&topics.tts_text)?),
            (TextTopic::Response, text(&topics.sil_response)?),
            (TextTopic::Clarification, text(&topics.sil_clarification)?),
            (TextTopic::Status, status),
            (TextTopic::Metrics, text(&topics.sil_metrics)?),
            (TextTopic::Beliefs, text(&topics.sil_beliefs)?),
            (TextTopic::Events, text(&topics.sil_events)?),
        ]);
        let ns = topics.move_base_action.trim_end_matches('/');
        Ok(Self {
            master,
            texts,
            cmd_vel: rosrust::publish(&topics.cmd_vel, 10)
                .map_err(|e| bus_err(&topics.cmd_vel, e))?,
            goal: rosrust::publish(&format!("{ns}/goal"), 10).map_err(|e| bus_err(ns, e))?,
            cancel: rosrust::publish(&format!("{ns}/cancel"), 10).map_err(|e| bus_err(ns, e))?,
            status_seen: Arc::new(Mutex::new(None)),
            subscribers: Mutex::new(Vec::new()),
            estop: Arc::new(Publishers::default()),
            running: Arc::new(AtomicBool::new(true)),
        })
    }
}

impl Ros1 {
    /// Subscribes to the e-stop topic in whatever type its publishers send
    /// (rosrust's `RawMessage`: md5sum and type `*`, as `rostopic echo`
    /// subscribes) and reads each message by its publisher's type, from the
    /// connection header; a thread asks the master every
    /// [`ESTOP_MASTER_PERIOD`] which publishers are left and of which type.
    fn subscribe_emergency_stop(
        &self,
        topic: &str,
        sink: Sink,
    ) -> Result<rosrust::Subscriber, BusError> {
        let (publishers, on_message) = (self.estop.clone(), sink.clone());
        let (connected, on_connect) = (self.estop.clone(), sink.clone());
        let sub = rosrust::subscribe_with_ids_and_headers(
            topic,
            100,
            move |m: rosrust::RawMessage, caller: &str| {
                let signal = match publishers.type_of(caller) {
                    Some(t) => match Kind::from_ros1(&t) {
                        Some(kind) => kind.decode_ros1(&m.0),
                        // Unreadable: the base is held already.
                        None => return,
                    },
                    None => estop::decode_ros1_unknown(&m.0),
                };
                on_message(Inbound::EmergencyStop(signal));
            },
            move |header: HashMap<String, String>| {
                let caller = header.get("callerid").map_or("", String::as_str);
                let type_name = header.get("type").map_or("", String::as_str);
                connected.insert(caller, type_name);
                on_connect(Inbound::EmergencyStopUnreadable(
                    connected.unreadable(Kind::from_ros1),
                ));
            },
        )
        .map_err(|e| bus_err(topic, e))?;
        let (topic, publishers, running) =
            (topic.to_string(), self.estop.clone(), self.running.clone());
        std::thread::spawn(move || {
            while running.load(Ordering::SeqCst) {
                if let Some(why) = ask_master_about_estop(&topic, &publishers) {
                    sink(Inbound::EmergencyStopUnreadable(why));
                }
                std::thread::sleep(ESTOP_MASTER_PERIOD);
            }
        });
        Ok(sub)
    }
}

/// How often the master is asked about the e-stop topic's publishers.
const ESTOP_MASTER_PERIOD: Duration = Duration::from_millis(500);

/// Asks the master who publishes `topic` (forgetting publishers that left)
/// and of which type: whether the topic can be read (None: the master did
/// not answer).
fn ask_master_about_estop(topic: &str, publishers: &Publishers) -> Option<Option<String>> {
    let state = rosrust::state().ok()?;
    let names: Vec<String> = state
        .publishers
        .into_iter()
        .filter(|t| t.name == topic)
        .flat_map(|t| t.connections)
        .collect();
    publishers.retain(|id| names.iter().any(|n| n == id));
    let master_type = rosrust::topics()
        .ok()?
        .into_iter()
        .find(|t| t.name == topic)
        .map(|t| t.datatype)
        .filter(|t| t != "*" && !names.is_empty() && Kind::from_ros1(t).is_none());
    Some(publishers.unreadable(Kind::from_ros1).or_else(|| {
        master_type.map(|t| {
            format!(
                "the master says {topic} is of type {t}, which I cannot read as an emergency stop \
                 (std_msgs/Bool, Empty or String)"
            )
        })
    }))
}

impl Middleware for Ros1 {
    /// Waits up to `timeout` for a map on `topic` (latched by map_server
    /// and SLAM nodes, so one that was published before still comes).
    fn wait_for_map(
        &self,
        topic: &str,
        timeout: Duration,
    ) -> Result<Option<OccupancyGrid>, BusError> {
        let (tx, rx) = std::sync::mpsc::sync_channel(1);
        let _sub = rosrust::subscribe(topic, 1, move |m: nav_msgs::OccupancyGrid| {
            let o = &m.info.origin;
            let _ = tx.try_send(OccupancyGrid {
                width: m.info.width as usize,
                height: m.info.height as usize,
                resolution: f64::from(m.info.resolution),
                origin: Pose::new(o.position.x, o.position.y, yaw_of(&o.orientation)),
                data: m.data,
            });
        })
        .map_err(|e| bus_err(topic, e))?;
        Ok(rx.recv_timeout(timeout).ok())
    }

    /// Subscribes to every input topic; each message goes to `sink` (on
    /// rosrust's callback threads).
    fn subscribe(&self, topics: &Topics, sink: Sink) -> Result<(), BusError> {
        let mut subs = Vec::new();
        subs.push(self.subscribe_emergency_stop(&topics.emergency_stop, sink.clone())?);
        for (topic, wrap) in crate::bus::text_inputs(topics) {
            let s = sink.clone();
            subs.push(
                rosrust::subscribe(topic, 100, move |m: std_msgs::String| s(wrap(m.data)))
                    .map_err(|e| bus_err(topic, e))?,
            );
        }
        let s = sink.clone();
        subs.push(
            rosrust::subscribe(&topics.odom, 10, move |m: nav_msgs::Odometry| {
                let p = &m.pose.pose;
                s(Inbound::Odometry(Odometry {
                    frame: frame(&m.header.frame_id),
                    pose: Pose::new(p.position.x, p.position.y, yaw_of(&p.orientation)),
                    linear: m.twist.twist.linear.x,
                    angular: m.twist.twist.angular.z,
                }))
            })
            .map_err(|e| bus_err(&topics.odom, e))?,
        );
        for topic in [&topics.tf, &topics.tf_static] {
            let s = sink.clone();
            subs.push(
                rosrust::subscribe(topic, 100, move |m: tf2_msgs::TFMessage| {
                    let ts = m
                        .transforms
                        .iter()
                        .map(|t| Transform {
                            parent: frame(&t.header.frame_id),
                            child: frame(&t.child_frame_id),
                            pose: Pose::new(
                                t.transform.translation.x,
                                t.transform.translation.y,
                                yaw_of(&t.transform.rotation),
                            ),
                        })
                        .collect();
                    s(Inbound::Transforms(ts))
                })
                .map_err(|e| bus_err(topic, e))?,
            );
        }
        let ns = topics.move_base_action.trim_end_matches('/').to_string();
        let (s, seen) = (sink.clone(), self.status_seen.clone());
        subs.push(
            rosrust::subscribe(
                &format!("{ns}/status"),
                10,
                move |m: actionlib_msgs::GoalStatusArray| {
                    *seen.lock().unwrap_or_else(|e| e.into_inner()) = Some(Instant::now());
                    for st in m.status_list {
                        s(Inbound::Goal {
                            id: st.goal_id.id,
                            state: goal_state(st.status),
                            text: st.text,
                        });
                    }
                },
            )
            .map_err(|e| bus_err(&ns, e))?,
        );
        let s = sink;
        subs.push(
            rosrust::subscribe(
                &format!("{ns}/result"),
                10,
                move |m: move_base_msgs::MoveBaseActionResult| {
                    s(Inbound::Goal {
                        id: m.status.goal_id.id,
                        state: goal_state(m.status.status),
                        text: m.status.text,
                    })
                },
            )
            .map_err(|e| bus_err(&ns, e))?,
        );
        self.subscribers
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .extend(subs);
        Ok(())
    }

    /// Unregisters the node from the master.
    fn shutdown(&self) {
        self.running.store(false, Ordering::SeqCst);
        self.subscribers
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clear();
        rosrust::shutdown();
    }
}

impl Bus for Ros1 {
    crate::bus::publish_text_and_twist!(send);

    fn navigation_available(&self) -> bool {
        let fresh = self
            .status_seen
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .is_some_and(|t| t.elapsed() <= STATUS_FRESH);
        fresh && self.goal.subscriber_count() > 0
    }

    fn send_goal(&self, id: &str, goal: Pose) -> Result<(), BusError> {
        let now = rosrust::now();
        let mut m = move_base_msgs::MoveBaseActionGoal::default();
        m.header.stamp = now;
        m.goal_id.id = id.to_string();
        m.goal_id.stamp = now;
        let target = &mut m.goal.target_pose;
        target.header.frame_id = crate::base::MAP_FRAME.into();
        target.header.stamp = now;
        target.pose.position.x = goal.x;
        target.pose.position.y = goal.y;
        target.pose.orientation = quaternion(goal.yaw);
        self.goal
            .send(m)
            .map_err(|e| bus_err("sending the goal", e))
    }

    fn cancel_goal(&self, id: &str) -> Result<(), BusError> {
        let m = actionlib_msgs::GoalID {
            stamp: rosrust::now(),
            id: id.to_string(),
        };
        self.cancel
            .send(m)
            .map_err(|e| bus_err("cancelling the goal", e))
    }

    fn describe(&self) -> String {
        format!("ROS 1 master {}", self.master)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaw_survives_the_quaternion_round_trip() {
        for yaw in [-3.0, -1.0, 0.0, 0.5, 3.1] {
            assert!((yaw_of(&quaternion(yaw)) - yaw).abs() < 1e-12);
        }
    }
}

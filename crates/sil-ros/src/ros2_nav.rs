//! Nav2's `navigate_to_pose` action over ROS 2, as a client: a goal is
//! sent to the action's `send_goal` service, its end is asked of
//! `get_result`, and a stopped motion calls `cancel_goal`.
//!
//! The services are spoken as rmw_cyclonedds puts them on the wire — the
//! RMW Nav2's documentation recommends: request topic
//! `rq/<action>/_action/<service>Request`, reply topic `…Reply`, each
//! sample led by `cdds_request_header_t { uint64 guid; int64 seq; }`,
//! which the server copies into its reply, so replies are matched by this
//! client's guid and the request's sequence number. (ros2-client 0.8's own
//! action client reads a Cyclone reply's header as its body, so the
//! services are plain topics here, with the header as a field.) A Nav2 on Fast DDS
//! ("enhanced" request/reply mapping) is not spoken: there the node plans
//! and drives itself.
//!
//! Whether a navigator is there is asked, not guessed: every
//! [`PROBE_EVERY`] the client asks `get_result` about a goal nobody sent,
//! which an action server answers at once (unknown), and a navigator is
//! available while such answers come.

use crate::bus::{BusError, GoalState, Inbound, Sink};
use crate::ros2_msg::{builtin_interfaces, geometry_msgs, nav2_msgs, std_msgs};
use ros2_client::Node;
use rustdds::TopicKind;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use sil_world::Pose;
use std::collections::HashMap;
use std::hash::BuildHasher;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How often the client asks whether a navigator is there.
pub const PROBE_EVERY: Duration = Duration::from_secs(2);

/// A navigator is available while its last answer is this recent (a few
/// probes: one late answer on a loaded machine does not switch the node
/// to driving itself).
const ANSWER_FRESH: Duration = Duration::from_secs(10);

/// A goal the navigator does not answer within this is lost.
const GOAL_ANSWER: Duration = Duration::from_secs(5);

/// `action_msgs/GoalStatus` values a result carries.
const SUCCEEDED: i8 = 4;
const CANCELED: i8 = 5;
const ABORTED: i8 = 6;

/// rmw_cyclonedds's request header: the client and the request.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
struct Header {
    guid: u64,
    seq: i64,
}

type GoalId = [u8; 16];

#[derive(Serialize)]
struct SendGoalRequest {
    header: Header,
    goal_id: GoalId,
    goal: nav2_msgs::NavigateToPoseGoal,
}

#[derive(Deserialize)]
struct SendGoalResponse {
    header: Header,
    accepted: bool,
}

#[derive(Serialize)]
struct GetResultRequest {
    header: Header,
    goal_id: GoalId,
}

/// The result's status; the result after it is not read (Humble's
/// `std_msgs/Empty` and Jazzy's error code and message differ).
#[derive(Deserialize)]
struct GetResultResponse {
    header: Header,
    status: i8,
}

#[derive(Serialize)]
struct CancelGoalRequest {
    header: Header,
    goal_id: GoalId,
    stamp: builtin_interfaces::Time,
}

/// Only the header is read: the result says how the goal ended.
#[derive(Deserialize)]
struct CancelGoalResponse {
    header: Header,
}

/// One service of the action: its request writer and reply reader (on
/// the node's own DDS publisher and subscriber, as every topic of it).
struct Service<Q: Serialize, A: DeserializeOwned + 'static> {
    requests: ros2_client::Publisher<Q>,
    replies: ros2_client::Subscription<A>,
}

fn err(what: &str, e: impl std::fmt::Debug) -> BusError {
    BusError(format!("{what}: {e:?}"))
}

impl<Q: Serialize, A: DeserializeOwned + 'static> Service<Q, A> {
    /// Service `service` of action `action` (`navigate_to_pose`), its
    /// request and reply types `types` + `_Request_` / `_Response_`.
    fn new(
        node: &mut Node,
        dp: &rustdds::DomainParticipant,
        action: &str,
        service: &str,
        types: &str,
    ) -> Result<Self, BusError> {
        // The services use ROS 2's default profile.
        let qos = crate::ros2::reliable();
        let base = format!("{action}/_action/{service}");
        // The topics' DDS names and types are ROS 2's for a service of an
        // action, which ros2-client's topic names do not spell.
        let rq = dp
            .create_topic(
                format!("rq/{base}Request"),
                format!("{types}_Request_"),
                &qos,
                TopicKind::NoKey,
            )
            .map_err(|e| err(&base, e))?;
        let rr = dp
            .create_topic(
                format!("rr/{base}Reply"),
                format!("{types}_Response_"),
                &qos,
                TopicKind::NoKey,
            )
            .map_err(|e| err(&base, e))?;
        let requests = node
            .create_publisher::<Q>(&rq, None)
            .map(crate::ros2::paced)
            .map_err(|e| err(&base, e))?;
        let replies = node
            .create_subscription::<A>(&rr, None)
            .map_err(|e| err(&base, e))?;
        Ok(Self { requests, replies })
    }

    fn send(&self, request: Q) -> Result<(), BusError> {
        self.requests
            .publish(request)
            .map_err(|e| BusError(format!("writing a request: {e}")))
    }

    /// The replies that came, in order (every client's: the caller keeps
    /// its own by the header).
    fn replies(&self) -> Vec<A> {
        let mut out = Vec::new();
        loop {
            match self.replies.take() {
                Ok(Some((reply, _))) => out.push(reply),
                Ok(None) => break,
                Err(e) => {
                    tracing::warn!("a navigator's reply could not be read: {e:?}");
                    break;
                }
            }
        }
        out
    }
}

/// Where a goal of ours stands with the navigator.
#[derive(Debug, Clone, Copy)]
enum Phase {
    /// Sent; the navigator has not said whether it takes it.
    Sent { seq: i64, at: Instant },
    /// Taken; its result is asked for.
    Running { seq: i64 },
}

#[derive(Debug)]
struct Track {
    goal: GoalId,
    phase: Phase,
}

#[derive(Debug, Default)]
struct State {
    goals: HashMap<String, Track>,
    /// The last request's sequence number.
    seq: i64,
    /// The outstanding probe: its sequence number and when it was sent.
    probe: Option<(i64, Instant)>,
    /// When a navigator last answered anything.
    answered: Option<Instant>,
}

impl State {
    fn next(&mut self, guid: u64) -> Header {
        self.seq += 1;
        Header {
            guid,
            seq: self.seq,
        }
    }
}

/// The node's client of `navigate_to_pose`.
pub struct Nav2 {
    send_goal: Service<SendGoalRequest, SendGoalResponse>,
    get_result: Service<GetResultRequest, GetResultResponse>,
    cancel_goal: Service<CancelGoalRequest, CancelGoalResponse>,
    /// This client's id in the request headers.
    guid: u64,
    random: std::collections::hash_map::RandomState,
    state: Mutex<State>,
    action: String,
}

impl Nav2 {
    /// A client of the action `action` (a ROS name; a relative one is
    /// taken from the root namespace) in the domain of `dp`.
    pub fn new(
        node: &mut Node,
        dp: &rustdds::DomainParticipant,
        action: &str,
    ) -> Result<Self, BusError> {
        let name = action.trim_matches('/').to_string();
        if name.is_empty() || name.contains("//") {
            return Err(BusError(format!("{action:?} is not an action name")));
        }
        let types = "nav2_msgs::action::dds_::NavigateToPose";
        let random = std::collections::hash_map::RandomState::new();
        Ok(Self {
            send_goal: Service::new(node, dp, &name, "send_goal", &format!("{types}_SendGoal"))?,
            get_result: Service::new(node, dp, &name, "get_result", &format!("{types}_GetResult"))?,
            cancel_goal: Service::new(
                node,
                dp,
                &name,
                "cancel_goal",
                "action_msgs::srv::dds_::CancelGoal",
            )?,
            guid: random.hash_one(std::process::id()),
            random,
            state: Mutex::new(State::default()),
            action: format!("/{name}"),
        })
    }

    fn state(&self) -> std::sync::MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// A goal id nobody else has.
    fn goal_id(&self, seq: i64) -> GoalId {
        let a = self.random.hash_one((seq, 1u8)).to_le_bytes();
        let b = self.random.hash_one((seq, 2u8)).to_le_bytes();
        let mut id = [0; 16];
        id[..8].copy_from_slice(&a);
        id[8..].copy_from_slice(&b);
        id
    }

    /// Whether a navigator answered lately.
    pub fn available(&self) -> bool {
        self.state()
            .answered
            .is_some_and(|t| t.elapsed() <= ANSWER_FRESH)
    }

    /// Sends `goal` (map frame) as goal `id`.
    pub fn send(&self, id: &str, goal: Pose) -> Result<(), BusError> {
        let (s, c) = (goal.yaw / 2.0).sin_cos();
        let mut pose = geometry_msgs::PoseStamped {
            header: std_msgs::Header {
                stamp: builtin_interfaces::Time::now(),
                frame_id: "map".into(),
            },
            ..Default::default()
        };
        pose.pose.position.x = goal.x;
        pose.pose.position.y = goal.y;
        pose.pose.orientation = geometry_msgs::Quaternion {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        };
        let mut state = self.state();
        let header = state.next(self.guid);
        let goal_id = self.goal_id(header.seq);
        self.send_goal.send(SendGoalRequest {
            header,
            goal_id,
            goal: nav2_msgs::NavigateToPoseGoal {
                pose,
                behavior_tree: String::new(),
            },
        })?;
        state.goals.insert(
            id.to_string(),
            Track {
                goal: goal_id,
                phase: Phase::Sent {
                    seq: header.seq,
                    at: Instant::now(),
                },
            },
        );
        Ok(())
    }

    /// Asks the navigator to cancel goal `id`.
    pub fn cancel(&self, id: &str) -> Result<(), BusError> {
        let mut state = self.state();
        let Some(goal_id) = state.goals.get(id).map(|t| t.goal) else {
            return Ok(());
        };
        let header = state.next(self.guid);
        self.cancel_goal.send(CancelGoalRequest {
            header,
            goal_id,
            stamp: builtin_interfaces::Time::default(),
        })
    }

    /// Takes the navigator's answers in (goals' states to `sink`), and
    /// probes for a navigator when it is time. Called every few tens of ms.
    pub fn poll(&self, sink: &Sink) {
        // Handed over once the lock is let go (the sink may cancel).
        for event in self.take_answers() {
            sink(event);
        }
    }

    fn take_answers(&self) -> Vec<Inbound> {
        let mut out = Vec::new();
        let mut state = self.state();
        let now = Instant::now();
        let goal = |id: String, state: GoalState, text: &str| Inbound::Goal {
            id,
            state,
            text: text.into(),
        };
        for answer in self.send_goal.replies() {
            if answer.header.guid != self.guid {
                continue;
            }
            state.answered = Some(now);
            let seq = answer.header.seq;
            let found = state.goals.iter().find_map(|(id, t)| match t.phase {
                Phase::Sent { seq: s, .. } if s == seq => Some((id.clone(), t.goal)),
                _ => None,
            });
            let Some((id, goal_id)) = found else { continue };
            if !answer.accepted {
                state.goals.remove(&id);
                out.push(goal(
                    id,
                    GoalState::Rejected,
                    "the navigator refused the goal",
                ));
                continue;
            }
            let header = state.next(self.guid);
            match self.get_result.send(GetResultRequest { header, goal_id }) {
                Ok(()) => {
                    if let Some(t) = state.goals.get_mut(&id) {
                        t.phase = Phase::Running { seq: header.seq };
                    }
                    out.push(goal(id, GoalState::Active, ""));
                }
                Err(e) => {
                    state.goals.remove(&id);
                    out.push(goal(id, GoalState::Lost, &e.0));
                }
            }
        }
        for answer in self.get_result.replies() {
            if answer.header.guid != self.guid {
                continue;
            }
            state.answered = Some(now);
            let seq = answer.header.seq;
            if state.probe.is_some_and(|(s, _)| s == seq) {
                state.probe = None;
                continue;
            }
            let found = state.goals.iter().find_map(|(id, t)| match t.phase {
                Phase::Running { seq: s } if s == seq => Some(id.clone()),
                _ => None,
            });
            let Some(id) = found else { continue };
            state.goals.remove(&id);
            out.push(match answer.status {
                SUCCEEDED => goal(id, GoalState::Succeeded, ""),
                CANCELED => goal(id, GoalState::Cancelled, "cancelled"),
                ABORTED => goal(id, GoalState::Aborted, "the navigator gave up"),
                _ => goal(
                    id,
                    GoalState::Lost,
                    "the navigator no longer knows the goal",
                ),
            });
        }
        // A cancel's answer says nothing that the result does not.
        if self
            .cancel_goal
            .replies()
            .iter()
            .any(|a| a.header.guid == self.guid)
        {
            state.answered = Some(now);
        }
        let unanswered: Vec<String> = state
            .goals
            .iter()
            .filter(
                |(_, t)| matches!(t.phase, Phase::Sent { at, .. } if at.elapsed() > GOAL_ANSWER),
            )
            .map(|(id, _)| id.clone())
            .collect();
        for id in unanswered {
            state.goals.remove(&id);
            out.push(goal(
                id,
                GoalState::Lost,
                "the navigator did not answer the goal",
            ));
        }
        if state
            .probe
            .is_none_or(|(_, at)| at.elapsed() >= PROBE_EVERY)
        {
            let header = state.next(self.guid);
            let goal_id = self.goal_id(-header.seq);
            match self.get_result.send(GetResultRequest { header, goal_id }) {
                Ok(()) => state.probe = Some((header.seq, now)),
                Err(e) => tracing::debug!("{}: probing: {}", self.action, e.0),
            }
        }
        out
    }
}

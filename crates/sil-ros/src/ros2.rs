//! The ROS 2 backend over ros2-client on RustDDS, a pure-Rust DDS: no ROS
//! install is needed, and any DDS that speaks the ROS 2 conventions (topic
//! `rt/<name>`, type `<package>::msg::dds_::<Name>_`, CDR) is a peer —
//! rmw_cyclonedds, rmw_fastrtps, or Cyclone DDS used directly.
//!
//! One thread polls every subscription (mio) and hands each message to the
//! sink, and takes the navigator's answers in. Navigation goals go to Nav2's
//! `navigate_to_pose` action ([`crate::ros2_nav`]) while a navigator
//! answers; without one the node plans on the map and drives `/cmd_vel`
//! itself.

use crate::bus::{
    Bus, BusError, Inbound, Middleware, Odometry, Sink, TextPublishers, TextTopic, Transform,
};
use crate::control::Twist;
use crate::estop::{self, Decoded, Publishers, Signal};
use crate::ros2_msg::{geometry_msgs, nav_msgs, std_msgs, tf2_msgs};
use crate::ros2_nav::Nav2;
use crate::topics::Topics;
use ros2_client::{
    Context, ContextOptions, MessageInfo, MessageTypeName, Name, Node, NodeName, NodeOptions,
};
use rustdds::policy::{Durability, History, Reliability};
use rustdds::{DomainParticipantStatusEvent, DomainParticipantStatusListener, StatusEvented};
use rustdds::{QosPolicies, QosPolicyBuilder};
use serde::de::DeserializeOwned;
use sil_world::map::OccupancyGrid;
use sil_world::Pose;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// A subscription's drain: takes every waiting message to the sink.
type Drain = Box<dyn FnMut() + Send>;

/// A ROS 2 node.
pub struct Ros2 {
    domain: u16,
    node: Mutex<Node>,
    texts: TextPublishers<ros2_client::Publisher<std_msgs::String>>,
    cmd_vel: ros2_client::Publisher<geometry_msgs::Twist>,
    nav: Arc<Nav2>,
    running: Arc<AtomicBool>,
    reader: Mutex<Option<std::thread::JoinHandle<()>>>,
    participant: rustdds::DomainParticipant,
    estop: Arc<Publishers>,
}

fn bus_err(what: &str, e: impl std::fmt::Debug) -> BusError {
    BusError(format!("{what}: {e:?}"))
}

/// Waits after creating a DDS writer until RustDDS's event loop can have
/// taken it: RustDDS 0.11 hands each new writer to its event loop over a
/// channel of 10 while holding its discovery database's write lock, and
/// the event loop may need that lock before it drains the channel, so ten
/// writers created in a burst while discovery is busy deadlock the node at
/// start (seen: `sil ros` hanging in `create_publisher`).
pub(crate) fn paced<T>(writer: T) -> T {
    std::thread::sleep(Duration::from_millis(20));
    writer
}

/// Reliable, volatile, the last 10: ROS 2's default profile.
pub(crate) fn reliable() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
        .build()
}

/// Best effort: matches both reliable and best-effort writers (sensor data).
fn best_effort() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::BestEffort)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
        .build()
}

/// Reliable and transient-local: ROS 2's "latched" (map_server, /tf_static).
fn latched() -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(Reliability::Reliable {
            max_blocking_time: rustdds::Duration::from_millis(100),
        })
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
        .build()
}

fn yaw_of(q: &geometry_msgs::Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

fn frame(id: &str) -> String {
    id.trim_start_matches('/').to_string()
}

/// A ROS name (`/cmd_vel`, `robot1/odom`) for ros2-client.
fn name(topic: &str) -> Result<Name, BusError> {
    Name::parse(topic).map_err(|e| bus_err(topic, e))
}

/// The DDS domain of `ROS_DOMAIN_ID` (0 when unset).
pub fn domain_from_env() -> Result<u16, BusError> {
    match std::env::var("ROS_DOMAIN_ID") {
        Err(_) => Ok(0),
        Ok(s) if s.trim().is_empty() => Ok(0),
        Ok(s) => match s.trim().parse::<u16>() {
            // DDS maps domains to UDP ports; 232 is the highest that fits.
            Ok(d) if d <= 232 => Ok(d),
            _ => Err(BusError(format!(
                "ROS_DOMAIN_ID={s:?} is not a DDS domain (a number from 0 to 232)"
            ))),
        },
    }
}

impl Ros2 {
    /// Joins the DDS domain of `ROS_DOMAIN_ID` as node `name` and creates
    /// the node's writers. Fails, saying why, when the domain cannot be joined.
    pub fn connect(node_name: &str, topics: &Topics) -> Result<Self, BusError> {
        let domain = domain_from_env()?;
        let context = Context::with_options(ContextOptions::new().domain_id(domain)).map_err(|e| {
            BusError(format!(
                "cannot join DDS domain {domain} (ROS_DOMAIN_ID): {e:?}. Is there a network interface with multicast?"
            ))
        })?;
        let node_name = NodeName::new("/", node_name.trim_start_matches('/'))
            .map_err(|e| bus_err("node name", e))?;
        let mut node = context
            .new_node(node_name, NodeOptions::new().enable_rosout(false))
            .map_err(|e| bus_err("creating the node", e))?;
        let mut text = |topic: &str, qos: QosPolicies| -> Result<_, BusError> {
            let t = node
                .create_topic(
                    &name(topic)?,
                    MessageTypeName::new("std_msgs", "String"),
                    &qos,
                )
                .map_err(|e| bus_err(topic, e))?;
            node.create_publisher::<std_msgs::String>(&t, None)
                .map(paced)
                .map_err(|e| bus_err(topic, e))
        };
        let texts = TextPublishers(vec![
            (TextTopic::Output, text(&topics.llm_output, reliable())?),
            (TextTopic::Tts, text(&topics.tts_text, reliable())?),
            (TextTopic::Response, text(&topics.sil_response, reliable())?),
            (
                TextTopic::Clarification,
                text(&topics.sil_clarification, reliable())?,
            ),
            // A GUI that connects late still gets the last status.
            (TextTopic::Status, text(&topics.sil_status, latched())?),
            (TextTopic::Metrics, text(&topics.sil_metrics, reliable())?),
            (TextTopic::Beliefs, text(&topics.sil_beliefs, reliable())?),
            (TextTopic::Events, text(&topics.sil_events, reliable())?),
        ]);
        let t = node
            .create_topic(
                &name(&topics.cmd_vel)?,
                MessageTypeName::new("geometry_msgs", "Twist"),
                &reliable(),
            )
            .map_err(|e| bus_err(&topics.cmd_vel, e))?;
        let cmd_vel = node
            .create_publisher::<geometry_msgs::Twist>(&t, None)
            .map(paced)
            .map_err(|e| bus_err(&topics.cmd_vel, e))?;
        let nav = Nav2::new(
            &mut node,
            &context.domain_participant(),
            &topics.navigate_to_pose,
        )?;
        Ok(Self {
            domain,
            node: Mutex::new(node),
            texts,
            cmd_vel,
            nav: Arc::new(nav),
            running: Arc::new(AtomicBool::new(true)),
            reader: Mutex::new(None),
            participant: context.domain_participant(),
            estop: Arc::new(Publishers::default()),
        })
    }

    /// A subscription of `topic` whose messages `convert` turns into inbound
    /// ones, registered with `poll` under `token` when given.
    #[allow(clippy::too_many_arguments)]
    fn subscription<M, F>(
        &self,
        topic: &str,
        package: &str,
        type_name: &str,
        qos: QosPolicies,
        poll: Option<(&mio_06::Poll, usize)>,
        sink: Sink,
        convert: F,
    ) -> Result<Drain, BusError>
    where
        M: DeserializeOwned + Send + 'static,
        F: Fn(M) -> Option<Inbound> + Send + 'static,
    {
        let convert = move |m: M, _: &MessageInfo| convert(m);
        self.subscription_with_info(topic, package, type_name, qos, poll, sink, convert)
    }

    /// [`Ros2::subscription`] whose `convert` also sees who wrote the message.
    #[allow(clippy::too_many_arguments)]
    fn subscription_with_info<M, F>(
        &self,
        topic: &str,
        package: &str,
        type_name: &str,
        qos: QosPolicies,
        poll: Option<(&mio_06::Poll, usize)>,
        sink: Sink,
        convert: F,
    ) -> Result<Drain, BusError>
    where
        M: DeserializeOwned + Send + 'static,
        F: Fn(M, &MessageInfo) -> Option<Inbound> + Send + 'static,
    {
        let mut node = self.node.lock().unwrap_or_else(|e| e.into_inner());
        let t = node
            .create_topic(
                &name(topic)?,
                MessageTypeName::new(package, type_name),
                &qos,
            )
            .map_err(|e| bus_err(topic, e))?;
        let reader = node
            .create_subscription::<M>(&t, None)
            .map_err(|e| bus_err(topic, e))?;
        if let Some((poll, token)) = poll {
            poll.register(
                &reader,
                mio_06::Token(token),
                mio_06::Ready::readable(),
                mio_06::PollOpt::edge(),
            )
            .map_err(|e| bus_err("polling", e))?;
        }
        let topic = topic.to_string();
        // A message that cannot be read is passed over (RustDDS moves on
        // past it), so it never hides the ones after it; the bound keeps a
        // reader that fails for another reason from spinning.
        let drain: Drain = Box::new(move || {
            for _ in 0..MAX_UNREADABLE_PER_DRAIN {
                match reader.take() {
                    Ok(Some((m, info))) => {
                        if let Some(i) = convert(m, &info) {
                            sink(i)
                        }
                    }
                    Ok(None) => return,
                    Err(e) => tracing::debug!("{topic}: a message could not be read: {e:?}"),
                }
            }
        });
        Ok(drain)
    }
}

/// Reads taken from one subscription's queue per wake-up, at most, when
/// messages keep failing to read.
const MAX_UNREADABLE_PER_DRAIN: usize = 1000;

/// The e-stop topic's writers as DDS discovery announces them (their GUID
/// and type): which of the three e-stop readers a message belongs to, and
/// whether a writer of a type the node cannot read is there.
struct EStopDiscovery {
    listener: DomainParticipantStatusListener,
    writers: Arc<Publishers>,
}

impl EStopDiscovery {
    /// Takes the discovery events waiting; tells `sink` whether the e-stop
    /// topic can be read after each change of its writers.
    fn poll(&self, topic: &str, sink: &Sink) {
        let mut changed = false;
        while let Some(event) = self.listener.try_recv_status() {
            match event {
                DomainParticipantStatusEvent::WriterDetected { writer }
                    if writer.topic_name == topic =>
                {
                    self.writers
                        .insert(&format!("{:?}", writer.guid), &writer.type_name);
                    changed = true;
                }
                DomainParticipantStatusEvent::WriterLost { guid, .. } => {
                    let id = format!("{guid:?}");
                    changed |= self.writers.type_of(&id).is_some();
                    self.writers.remove(&id);
                }
                _ => {}
            }
        }
        if changed {
            sink(Inbound::EmergencyStopUnreadable(
                self.writers.unreadable(estop::Kind::from_dds),
            ));
        }
    }
}

impl Ros2 {
    fn discovery(&self) -> EStopDiscovery {
        EStopDiscovery {
            listener: self.participant.status_listener(),
            writers: self.estop.clone(),
        }
    }

    /// The e-stop reader of `kind`. DDS peers match readers by type name, so
    /// a Bool writer reaches the Bool reader; but RustDDS keeps one queue per
    /// topic name, so each reader sees every e-stop message and reads only
    /// those whose writer discovery announced with its type. A message from
    /// a writer not announced yet is read as this reader's type, except
    /// that it only ever stops (never holds nor releases).
    fn emergency_stop(
        &self,
        topic: &str,
        kind: estop::Kind,
        poll: Option<(&mio_06::Poll, usize)>,
        sink: Sink,
    ) -> Result<Drain, BusError> {
        let writers = self.estop.clone();
        let mine = move |info: &MessageInfo| match writers
            .type_of(&format!("{:?}", info.writer_guid()))
            .map(|t| estop::Kind::from_dds(&t))
        {
            Some(Some(k)) => Some(k == kind),
            // Unreadable: the base is held already.
            Some(None) => Some(false),
            None => None,
        };
        let signal = move |decoded: Decoded, info: &MessageInfo| match mine(info) {
            Some(true) => Some(Inbound::EmergencyStop(kind.signal(decoded))),
            Some(false) => None,
            // Not announced yet: a momentary stop, never a hold or a release.
            None => match kind.signal(decoded) {
                Signal::Release => None,
                Signal::Engage => Some(Inbound::EmergencyStop(Signal::Stop(String::new()))),
                s => Some(Inbound::EmergencyStop(s)),
            },
        };
        let (qos, name) = (reliable(), kind.name());
        match kind {
            estop::Kind::Bool => self.subscription_with_info(
                topic,
                "std_msgs",
                name,
                qos,
                poll,
                sink,
                move |m: std_msgs::Bool, info| signal(Decoded::Bool(m.data), info),
            ),
            estop::Kind::Empty => self.subscription_with_info(
                topic,
                "std_msgs",
                name,
                qos,
                poll,
                sink,
                move |_: std_msgs::Empty, info| signal(Decoded::Empty, info),
            ),
            estop::Kind::String => self.subscription_with_info(
                topic,
                "std_msgs",
                name,
                qos,
                poll,
                sink,
                move |m: std_msgs::String, info| signal(Decoded::Text(m.data), info),
            ),
        }
    }
}

impl Middleware for Ros2 {
    /// Subscribes to every input topic; one thread hands each message to `sink`.
    fn subscribe(&self, topics: &Topics, sink: Sink) -> Result<(), BusError> {
        let poll = mio_06::Poll::new().map_err(|e| bus_err("polling", e))?;
        let mut subs: Vec<Drain> = Vec::new();
        for kind in estop::Kind::ALL {
            let d = self.emergency_stop(
                &topics.emergency_stop,
                kind,
                Some((&poll, subs.len())),
                sink.clone(),
            )?;
            subs.push(d);
        }
        for (topic, wrap) in crate::bus::text_inputs(topics) {
            let d = self.subscription(
                topic,
                "std_msgs",
                "String",
                reliable(),
                Some((&poll, subs.len())),
                sink.clone(),
                move |m: std_msgs::String| Some(wrap(m.data)),
            )?;
            subs.push(d);
        }
        let d = self.subscription(
            &topics.odom,
            "nav_msgs",
            "Odometry",
            best_effort(),
            Some((&poll, subs.len())),
            sink.clone(),
            |m: nav_msgs::Odometry| {
                let p = &m.pose.pose;
                Some(Inbound::Odometry(Odometry {
                    frame: frame(&m.header.frame_id),
                    pose: Pose::new(p.position.x, p.position.y, yaw_of(&p.orientation)),
                    linear: m.twist.twist.linear.x,
                    angular: m.twist.twist.angular.z,
                }))
            },
        )?;
        subs.push(d);
        for (topic, qos) in [(&topics.tf, best_effort()), (&topics.tf_static, latched())] {
            let d = self.subscription(
                topic,
                "tf2_msgs",
                "TFMessage",
                qos,
                Some((&poll, subs.len())),
                sink.clone(),
                |m: tf2_msgs::TFMessage| {
                    Some(Inbound::Transforms(
                        m.transforms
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
                            .collect(),
                    ))
                },
            )?;
            subs.push(d);
        }
        let running = self.running.clone();
        let nav = self.nav.clone();
        let discovery = self.discovery();
        let estop_topic = format!("rt/{}", topics.emergency_stop.trim_start_matches('/'));
        let handle = std::thread::spawn(move || {
            let mut events = mio_06::Events::with_capacity(64);
            // Messages that came before the registration are drained once.
            for d in subs.iter_mut() {
                d();
            }
            while running.load(Ordering::SeqCst) {
                // The navigator's answers are polled, not registered.
                nav.poll(&sink);
                let woke = poll.poll(&mut events, Some(Duration::from_millis(20)));
                // Discovery first: an e-stop message is read by its writer's type.
                discovery.poll(&estop_topic, &sink);
                if woke.is_err() {
                    continue;
                }
                for e in events.iter() {
                    if let Some(d) = subs.get_mut(e.token().0) {
                        d();
                    }
                }
            }
        });
        *self.reader.lock().unwrap_or_else(|e| e.into_inner()) = Some(handle);
        Ok(())
    }

    /// Waits up to `timeout` for a map on `topic` (transient-local, as
    /// map_server and slam_toolbox publish it).
    fn wait_for_map(
        &self,
        topic: &str,
        timeout: Duration,
    ) -> Result<Option<OccupancyGrid>, BusError> {
        let (tx, rx) = std::sync::mpsc::sync_channel(1);
        let mut drain = self.subscription(
            topic,
            "nav_msgs",
            "OccupancyGrid",
            latched(),
            None,
            Arc::new(|_| {}),
            move |m: nav_msgs::OccupancyGrid| {
                let o = &m.info.origin;
                let _ = tx.try_send(OccupancyGrid {
                    width: m.info.width as usize,
                    height: m.info.height as usize,
                    resolution: f64::from(m.info.resolution),
                    origin: Pose::new(o.position.x, o.position.y, yaw_of(&o.orientation)),
                    data: m.data,
                });
                None
            },
        )?;
        let end = Instant::now() + timeout;
        while Instant::now() < end {
            drain();
            if let Ok(m) = rx.try_recv() {
                return Ok(Some(m));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(None)
    }

    /// Stops the reader thread.
    fn shutdown(&self) {
        self.running.store(false, Ordering::SeqCst);
        if let Some(h) = self.reader.lock().unwrap_or_else(|e| e.into_inner()).take() {
            let _ = h.join();
        }
    }
}

impl Bus for Ros2 {
    crate::bus::publish_text_and_twist!(publish);

    fn navigation_available(&self) -> bool {
        self.nav.available()
    }

    fn send_goal(&self, id: &str, goal: Pose) -> Result<(), BusError> {
        self.nav.send(id, goal)
    }

    fn cancel_goal(&self, id: &str) -> Result<(), BusError> {
        self.nav.cancel(id)
    }

    fn describe(&self) -> String {
        format!("ROS 2 DDS domain {}", self.domain)
    }
}

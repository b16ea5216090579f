//! `sil ros`: the agent as a ROS node driving a real (or simulated) robot
//! through the SIL authors' topic interface (README, "On a real robot").

use super::session::{self, Persistence, SessionArgs};
use anyhow::{Context, Result};
use clap::Args;
use sil_agent::SilConfig;
use sil_agent::Variant;
use sil_ros::bus::Middleware;
use sil_ros::control::VelocityLimits;
use sil_ros::ros1::Ros1;
use sil_ros::ros2::Ros2;
use sil_ros::{Base, Bridge, BridgeOptions, RosRobot, Topics};
use sil_world::perception::Camera;
use sil_world::World;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// `sil ros …`
#[derive(Debug, Args)]
pub struct RosArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// ROS 1 (Noetic and earlier), through the master of ROS_MASTER_URI (the default).
    #[arg(long, conflicts_with = "ros2")]
    pub ros1: bool,
    /// ROS 2 (Humble, Jazzy) over DDS, in the domain of ROS_DOMAIN_ID.
    #[arg(long)]
    pub ros2: bool,
    /// Take the map from this topic (nav_msgs/OccupancyGrid, latched) instead
    /// of `--world`; the places come from the folder of `--config`.
    #[arg(long, requires = "config", value_name = "TOPIC")]
    pub map_topic: Option<String>,
    /// How long to wait for the map on `--map-topic`, seconds.
    #[arg(long, default_value_t = 15.0)]
    pub map_timeout_s: f64,
    /// Keep nothing: memory in the process only, no φ checkpoint or beliefs saved.
    #[arg(long)]
    pub ephemeral: bool,
    /// The node's name.
    #[arg(long, default_value = "sil")]
    pub node_name: String,
}

/// Sends zero velocity when dropped: leaving `run` by any path, an error
/// or a panic included, leaves the robot standing.
pub struct StopOnExit(pub Arc<Base>);

impl Drop for StopOnExit {
    fn drop(&mut self) {
        self.0.halt();
    }
}

/// The `sil_config.yaml` that names the topics: `--config`, else the world's.
fn config_file(session: &SessionArgs, world: Option<&World>) -> Option<PathBuf> {
    session.config.clone().or_else(|| {
        world
            .and_then(World::sil_config)
            .map(std::path::Path::to_path_buf)
    })
}

/// Where the robot is and how to reach it.
pub struct RosTarget<'a> {
    /// ROS 2 instead of ROS 1.
    pub ros2: bool,
    /// The map's topic, instead of the world of `--world`.
    pub map_topic: Option<&'a str>,
    /// How long to wait for the map, seconds.
    pub map_timeout_s: f64,
    /// The node's name.
    pub node_name: &'a str,
}

/// A robot reached over ROS, ready for an agent: the middleware, the base,
/// the bridge whose sink the middleware feeds, and the robot seam.
pub struct RosConnection {
    /// The middleware.
    pub ros: Arc<dyn Middleware>,
    /// The base (odometry, goals, the one gate of every velocity).
    pub base: Arc<Base>,
    /// The bridge (dispatch of what arrives; the turn loop of /llm_input).
    pub bridge: Bridge,
    /// The agent's robot.
    pub robot: RosRobot,
    /// The world and settings.
    pub prepared: session::Prepared,
    /// The topic names.
    pub topics: Topics,
}

/// Connects to the robot of `target` with the settings of `session`.
pub fn connect(session: &SessionArgs, target: &RosTarget<'_>) -> Result<RosConnection> {
    let world = match target.map_topic {
        Some(_) => None,
        None => Some(session.world.load()?),
    };
    let topics = match config_file(session, world.as_ref()) {
        Some(f) => Topics::from_config(&SilConfig::load(&f)?)?,
        None => Topics::default(),
    };
    let ros: Arc<dyn Middleware> = if target.ros2 {
        Arc::new(Ros2::connect(target.node_name, &topics)?)
    } else {
        Arc::new(Ros1::connect(target.node_name, &topics)?)
    };
    let world = match (world, target.map_topic) {
        (Some(w), _) => w,
        (None, Some(topic)) => map_world(&*ros, topic, session, target.map_timeout_s)?,
        (None, None) => unreachable!("a world is loaded unless the map comes from a topic"),
    };
    let prepared = session::prepare(session, world, sil_ros::topics::TOPIC_KEYS)?;
    let world = prepared.world.clone();
    let r = world.robot();
    let base = Arc::new(Base::new(
        ros.clone(),
        VelocityLimits {
            max_linear_mps: r.max_linear_speed,
            max_angular_rps: r.max_angular_speed,
            linear_accel_mps2: r.max_linear_accel,
            angular_accel_rps2: r.max_angular_accel,
        },
    ));
    let bridge = Bridge::new(
        base.clone(),
        BridgeOptions {
            stop_words: prepared.config().stop_words.clone(),
            camera: Camera::from_config(&r.camera),
            sil_enabled: session.variant != Variant::Static,
        },
    );
    ros.subscribe(&topics, bridge.sink())?;
    let robot = RosRobot::new(base.clone(), world.clone(), bridge.detections());
    report_robot(&base, &topics, target.ros2);
    Ok(RosConnection {
        ros,
        base,
        bridge,
        robot,
        prepared,
        topics,
    })
}

/// Runs `sil ros`.
pub fn run(args: RosArgs) -> Result<()> {
    let target = RosTarget {
        ros2: args.ros2,
        map_topic: args.map_topic.as_deref(),
        map_timeout_s: args.map_timeout_s,
        node_name: &args.node_name,
    };
    let RosConnection {
        ros,
        base,
        bridge,
        robot,
        prepared,
        topics,
    } = connect(&args.session, &target)?;
    let _stop_on_exit = StopOnExit(base.clone());
    let world = prepared.world.clone();
    let persistence = if args.ephemeral {
        Persistence::None
    } else {
        Persistence::Home
    };
    let agent = session::assemble(
        &args.session,
        persistence,
        sil_models::EmbedOptions::default(),
        prepared,
        Box::new(robot),
    )?;
    let stop = bridge.shutdown_handle();
    ctrlc::set_handler(move || stop.shutdown()).context("installing the signal handler")?;
    eprintln!(
        "sil ros: node /{} on the {}, world {}; listening on {}",
        args.node_name.trim_start_matches('/'),
        ros.describe(),
        world.name(),
        topics.llm_input
    );
    let result = bridge.run(agent);
    ros.shutdown();
    Ok(result?)
}

/// The world of a map from `topic`, with the places and robot of the
/// `--config` file's folder.
fn map_world(
    ros: &dyn Middleware,
    topic: &str,
    session: &SessionArgs,
    timeout_s: f64,
) -> Result<World> {
    let timeout = Duration::from_secs_f64(timeout_s.clamp(0.1, 3600.0));
    eprintln!("waiting for the map on {topic} …");
    let grid = ros.wait_for_map(topic, timeout)?.with_context(|| {
        format!(
            "no map came on {topic} within {:.0} s: is map_server (or a SLAM node) running?",
            timeout.as_secs_f64()
        )
    })?;
    let config = session
        .config
        .as_deref()
        .context("--map-topic needs --config")?;
    let dir = config
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let world = World::from_grid(topic.trim_start_matches('/'), grid, dir)?;
    for w in world.warnings() {
        eprintln!("warning: {w}");
    }
    Ok(world)
}

/// Says at start what the node sees of the robot: odometry, a localiser, a navigator.
fn report_robot(base: &Arc<Base>, topics: &Topics, ros2: bool) {
    let t0 = Instant::now();
    // DDS discovery takes a few seconds.
    let odom = base.wait_odometry(None, Duration::from_secs(5));
    if odom.is_some() {
        eprintln!(
            "odometry on {} (frame {})",
            topics.odom,
            base.odometry_frame()
        );
    } else {
        eprintln!(
            "no odometry on {} yet: the robot will not move until it comes",
            topics.odom
        );
        // Discovery can take longer than the wait: say when it comes.
        let (base, odom) = (base.clone(), topics.odom.clone());
        std::thread::spawn(move || {
            if base.wait_odometry(None, Duration::from_secs(600)).is_some() {
                eprintln!(
                    "odometry on {odom} (frame {}), {:.1} s after start",
                    base.odometry_frame(),
                    t0.elapsed().as_secs_f64()
                );
            }
        });
    }
    // A localiser publishes map → odom at several hertz.
    while !base.localised() && t0.elapsed() < Duration::from_millis(1500) {
        std::thread::sleep(Duration::from_millis(50));
    }
    if base.localised() {
        eprintln!(
            "localised: map → {} from {}",
            base.odometry_frame(),
            topics.tf
        );
    } else {
        eprintln!(
            "no map → {} transform on {}: odometry is taken as the map frame",
            base.odometry_frame(),
            topics.tf
        );
    }
    let navigator = if ros2 {
        &topics.navigate_to_pose
    } else {
        &topics.move_base_action
    };
    // A navigator answers within a probe or two (ROS 2) or publishes its
    // status at several hertz (ROS 1).
    while !base.bus().navigation_available() && t0.elapsed() < Duration::from_secs(3) {
        std::thread::sleep(Duration::from_millis(50));
    }
    if base.bus().navigation_available() {
        eprintln!("navigation: the {navigator} action server");
        return;
    }
    eprintln!(
        "navigation: no {navigator} action server (yet), so this project's planner and path follower drive {}; goals go to the server once it answers",
        topics.cmd_vel
    );
    let (base, navigator) = (base.clone(), navigator.clone());
    std::thread::spawn(move || {
        while t0.elapsed() < Duration::from_secs(600) {
            if base.bus().navigation_available() {
                eprintln!(
                    "navigation: the {navigator} action server answers now ({:.1} s after start)",
                    t0.elapsed().as_secs_f64()
                );
                return;
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    });
}

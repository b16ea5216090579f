//! `sil serve`: the SIL agent behind an HTTP and WebSocket API, with the web
//! page that operators use (chat, map, ρ / U / k chart, memory, STOP).
//!
//! One [`App`] holds the sessions. A session is one person's agent — their
//! memory, beliefs and φ — on a thread of its own (a turn is CPU-bound work
//! and never runs on the async runtime's threads), driving its own
//! simulated robot, paced to the wall clock so that people see it move —
//! or one robot that every session shares (`shared.rs`: a simulated one, or
//! a real ROS robot given to [`App::sharing`]).
//! Every request needs the server's access token; every request about a
//! session also needs that session's key, so one person's page cannot read
//! or drive another's session.

mod api;
mod auth;
mod error;
mod feed;
mod paced;
mod registry;
mod session;
mod shared;
mod view;
mod web;
mod world_view;
mod ws;

pub use api::{router, ROUTES};
pub use auth::{random_token, Access};
pub use error::{ApiError, Error};
pub use registry::Registry;
pub use session::{SessionInfo, SessionLimits};
pub use shared::{Handle, RobotHooks};

use sil_agent::{Agent, Robot, SimulatedRobot};
use sil_world::World;
use std::sync::Arc;

/// Builds each person's agent: the caller's settings (interpreter, memory
/// database, variant, models) for the server's world.
pub trait AgentFactory: Send + Sync + 'static {
    /// The world every session's robot drives in.
    fn world(&self) -> Arc<World>;
    /// The agent of `user`, driving `robot`.
    fn open(&self, user: &str, robot: Box<dyn Robot>) -> Result<Agent, Error>;
}

/// How the server runs.
#[derive(Debug, Clone)]
pub struct ServerConfig {
    /// Who may use the server.
    pub access: Access,
    /// Simulated seconds per wall-clock second (1 = real time; 0 = as fast
    /// as the simulator computes, for tests and benchmarks).
    pub sim_speed: f64,
    /// Limits of every session.
    pub limits: SessionLimits,
    /// Seed of each session's simulated perception noise.
    pub seed: u64,
    /// One simulated robot for every session (the rule of a shared robot:
    /// the session whose turn moves it drives; anyone may STOP it),
    /// instead of one per session.
    pub shared_robot: bool,
}

impl Default for ServerConfig {
    fn default() -> Self {
        Self {
            access: Access::Token(random_token()),
            sim_speed: 1.0,
            limits: SessionLimits::default(),
            seed: 0,
            shared_robot: false,
        }
    }
}

/// `robot` shared by every session, shown to all of them, paced at `speed`.
fn share(
    robot: Box<dyn Robot>,
    world: &Arc<World>,
    speed: f64,
    hooks: RobotHooks,
) -> Arc<shared::SharedRobot> {
    let audience = feed::Audience::default();
    let paced = paced::PacedRobot::new(robot, world.clone(), audience.clone(), speed);
    shared::SharedRobot::new(Box::new(paced), audience, hooks)
}

/// How often a real robot's pose is read while no session drives it.
const FOLLOW_EVERY: std::time::Duration = std::time::Duration::from_millis(200);

/// Follows `robot` on a thread of its own while it exists: a real robot
/// also moves without the sessions (a joystick, another program).
fn follow(robot: &Arc<shared::SharedRobot>) -> Result<(), Error> {
    let weak = Arc::downgrade(robot);
    std::thread::Builder::new()
        .name("sil-follow-robot".into())
        .spawn(move || {
            while let Some(robot) = weak.upgrade() {
                robot.follow();
                drop(robot);
                std::thread::sleep(FOLLOW_EVERY);
            }
        })?;
    Ok(())
}

/// The server's state, shared by every request.
pub struct App {
    /// How it runs.
    pub config: ServerConfig,
    /// The agents' factory.
    pub factory: Arc<dyn AgentFactory>,
    /// The live sessions.
    pub sessions: Registry,
    /// The world's map as PNG, rendered once.
    map_png: Vec<u8>,
    /// Becomes true when the server shuts down: the sockets close.
    closing: tokio::sync::watch::Sender<bool>,
    /// The robot every session drives, when they share one.
    shared: Option<Arc<shared::SharedRobot>>,
}

impl App {
    /// A server for `factory`'s world.
    pub fn new(config: ServerConfig, factory: Arc<dyn AgentFactory>) -> Result<Arc<Self>, Error> {
        let world = factory.world();
        let map_png = world_view::map_png(&world)?;
        let shared = config.shared_robot.then(|| {
            let sim = SimulatedRobot::new(world.clone(), config.seed);
            share(
                Box::new(sim),
                &world,
                config.sim_speed,
                RobotHooks::default(),
            )
        });
        Ok(Arc::new(Self {
            config,
            factory,
            sessions: Registry::default(),
            map_png,
            closing: tokio::sync::watch::channel(false).0,
            shared,
        }))
    }

    /// A server whose sessions all drive `robot` (a real robot: not
    /// paced), with its `hooks`.
    pub fn sharing(
        config: ServerConfig,
        factory: Arc<dyn AgentFactory>,
        robot: Box<dyn Robot>,
        hooks: RobotHooks,
    ) -> Result<Arc<Self>, Error> {
        let world = factory.world();
        let shared = share(robot, &world, 0.0, hooks);
        follow(&shared)?;
        Ok(Arc::new(Self {
            map_png: world_view::map_png(&world)?,
            shared: Some(shared),
            config,
            factory,
            sessions: Registry::default(),
            closing: tokio::sync::watch::channel(false).0,
        }))
    }

    /// A hold on the shared robot for an agent that is not a web session
    /// (the ROS topics' person); `None` when the sessions do not share one.
    /// Give it the agent's stop handle.
    pub fn robot_for(
        &self,
        user: &str,
    ) -> Option<(Handle, Arc<std::sync::OnceLock<sil_agent::StopHandle>>)> {
        self.shared.as_ref().map(|s| s.handle(user))
    }

    /// Opens `user`'s session: their agent driving a simulated robot of its
    /// own, shown (and paced) on the session's feed.
    fn open_session(&self, user: &str) -> Result<Arc<session::Session>, Error> {
        let world = self.factory.world();
        let info = SessionInfo {
            id: random_token()[..16].to_string(),
            key: random_token(),
            user: user.to_string(),
        };
        if let Some(shared) = &self.shared {
            let feed = feed::Feed::new(view::View::new(user, shared.pose()));
            let (handle, stop) = shared.handle(user);
            let agent = self.factory.open(user, Box::new(handle))?;
            let _ = stop.set(agent.stop_handle());
            shared.join(feed.clone());
            return Ok(session::Session::start(
                info,
                agent,
                feed,
                self.config.limits,
                Some(shared.clone()),
            ));
        }
        let sim = SimulatedRobot::new(world.clone(), self.config.seed);
        let feed = feed::Feed::new(view::View::new(user, sim.pose()));
        let robot = paced::PacedRobot::new(
            Box::new(sim),
            world,
            feed::Audience::of(feed.clone()),
            self.config.sim_speed,
        );
        let agent = self.factory.open(user, Box::new(robot))?;
        Ok(session::Session::start(
            info,
            agent,
            feed,
            self.config.limits,
            None,
        ))
    }

    /// Tells every WebSocket that the server is going away (they close with
    /// 1001), so that a graceful shutdown does not wait on open pages.
    pub fn announce_shutdown(&self) {
        self.closing.send_replace(true);
    }

    /// Whether, and when, the server shuts down.
    pub(crate) fn closing(&self) -> tokio::sync::watch::Receiver<bool> {
        self.closing.subscribe()
    }

    /// Closes the sessions nobody has used for `idle` (no socket, no turn,
    /// no request), saving each; returns whose they were.
    pub async fn close_idle(&self, idle: std::time::Duration) -> Vec<String> {
        let idle = self.sessions.take_idle(idle);
        let users: Vec<String> = idle.iter().map(|s| s.info.user.clone()).collect();
        if !idle.is_empty() {
            // Joining a session's thread blocks: off the runtime's threads.
            let _ = tokio::task::spawn_blocking(move || idle.iter().for_each(|s| s.close())).await;
        }
        users
    }

    /// Ends every session: each saves its memory and state (server shutdown).
    pub fn close_all(&self) {
        self.sessions.close_all();
    }
}

//! `sil serve`: the web page and the HTTP/WebSocket API (README, "sil
//! serve"). Each person who opens the page gets their own agent — their
//! memory, beliefs and φ — driving a simulated robot of their own.

use super::session::{self, Persistence, Prepared, SessionArgs, Shared};
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use sil_agent::{Agent, Robot};
use sil_server::{Access, AgentFactory, App, RobotHooks, ServerConfig};
use sil_world::World;
use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;
use std::time::Duration;

/// The robot the sessions drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RobotKind {
    /// A simulated robot per session (or one for all: `--shared-robot`),
    /// in the world of `--world`.
    Sim,
    /// A real robot over ROS 1 (as `sil ros --ros1`), shared by every session.
    Ros1,
    /// A real robot over ROS 2 (as `sil ros --ros2`), shared by every session.
    Ros2,
}

/// `sil serve …`
#[derive(Debug, Args)]
pub struct ServeArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// The robot each session drives.
    #[arg(long, value_enum, default_value = "sim")]
    pub robot: RobotKind,
    /// One robot for everyone instead of one per session: the session
    /// whose turn moves it drives it until the motion ends, the others
    /// see it move and may STOP it.
    #[arg(long)]
    pub shared_robot: bool,
    /// The port to listen on (0: any free port).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// The address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// The access token (default: a random one per start).
    #[arg(long, env = "SIL_TOKEN", hide_env_values = true)]
    pub token: Option<String>,
    /// No access token: anyone who reaches the port may drive the robot.
    /// Refused unless the server listens on loopback only.
    #[arg(long, conflicts_with = "token")]
    pub no_token: bool,
    /// Keep nothing: memory in the process only, no φ checkpoint or beliefs saved.
    #[arg(long)]
    pub ephemeral: bool,
    /// Simulated seconds per wall-clock second (1: as fast as the robot
    /// would drive; 0: as fast as the simulator computes).
    #[arg(long, default_value_t = 1.0)]
    pub sim_speed: f64,
    /// Close a session nobody has used for this many minutes (no page
    /// open, no request); its memory is saved and the person's next visit
    /// opens it again.
    #[arg(long, default_value_t = 60.0)]
    pub idle_close_min: f64,
}

/// Builds each person's agent with the models loaded once.
struct Factory {
    args: SessionArgs,
    persistence: Persistence,
    prepared: Prepared,
    shared: Shared,
}

impl AgentFactory for Factory {
    fn world(&self) -> Arc<World> {
        self.prepared.world.clone()
    }

    fn open(&self, user: &str, robot: Box<dyn Robot>) -> Result<Agent, sil_server::Error> {
        let args = SessionArgs {
            user: user.to_string(),
            ..self.args.clone()
        };
        session::build(
            &args,
            &self.persistence,
            &self.prepared,
            &self.shared,
            robot,
        )
        .map_err(|e| match e.downcast_ref::<sil_agent::Error>() {
            Some(sil_agent::Error::Busy(why)) => sil_server::Error::Busy(why.clone()),
            _ => sil_server::Error::Open(format!("{e:#}")),
        })
    }
}

/// The agents of `args`'s settings in its world, the models loaded once.
pub fn factory(args: &SessionArgs, persistence: Persistence) -> Result<Arc<dyn AgentFactory>> {
    let prepared = session::prepare(args, args.world.load()?, &[])?;
    factory_in(args, persistence, prepared)
}

/// The agents of `args`'s settings in the prepared world.
fn factory_in(
    args: &SessionArgs,
    persistence: Persistence,
    prepared: Prepared,
) -> Result<Arc<dyn AgentFactory>> {
    eprintln!("loading the models…");
    let shared = Shared::load(args, &prepared, sil_models::EmbedOptions::default())?;
    Ok(Arc::new(Factory {
        args: args.clone(),
        persistence,
        prepared,
        shared,
    }))
}

/// The access rule of `args`, checked against the address.
fn access(args: &ServeArgs) -> Result<Access> {
    if args.no_token {
        if !args.bind.is_loopback() {
            bail!(
                "--no-token on {}: a server reachable from other machines needs its token \
                 (anyone who reaches it could drive the robot); bind to 127.0.0.1 or drop --no-token",
                args.bind
            );
        }
        return Ok(Access::Open);
    }
    match &args.token {
        Some(t) if t.trim().len() < 16 => {
            bail!("the access token must have at least 16 characters")
        }
        Some(t) => Ok(Access::Token(t.trim().to_string())),
        None => Ok(Access::Token(sil_server::random_token())),
    }
}

/// Runs `sil serve`.
pub fn run(args: ServeArgs) -> Result<()> {
    if args.session.user != "default" {
        bail!("sil serve: each person names themselves on the page; --user is for `sil chat` and `sil ros`");
    }
    if !(args.sim_speed.is_finite() && args.sim_speed >= 0.0) {
        bail!("--sim-speed must be 0 or more, got {}", args.sim_speed);
    }
    if !(args.idle_close_min.is_finite() && args.idle_close_min > 0.0) {
        bail!(
            "--idle-close-min must be more than 0, got {}",
            args.idle_close_min
        );
    }
    let idle = Duration::from_secs_f64(args.idle_close_min * 60.0);
    let access = access(&args)?;
    let persistence = || {
        if args.ephemeral {
            Persistence::None
        } else {
            Persistence::Home
        }
    };
    let config = ServerConfig {
        access: access.clone(),
        sim_speed: args.sim_speed,
        seed: args.session.seed,
        shared_robot: args.shared_robot,
        ..ServerConfig::default()
    };
    let mut ros = None;
    let app = match args.robot {
        RobotKind::Sim => App::new(config, factory(&args.session, persistence())?)?,
        RobotKind::Ros1 | RobotKind::Ros2 => {
            let target = super::ros::RosTarget {
                ros2: args.robot == RobotKind::Ros2,
                map_topic: None,
                map_timeout_s: 0.0,
                node_name: "sil",
            };
            let c = super::ros::connect(&args.session, &target)?;
            let factory = factory_in(&args.session, persistence(), c.prepared)?;
            let (stop_base, release_base) = (c.base.clone(), c.base.clone());
            let hooks = RobotHooks {
                on_stop: Some(Box::new(move || {
                    stop_base.zero();
                    stop_base.cancel_goal();
                })),
                before_motion: Some(Box::new(move || release_base.release())),
            };
            let app = App::sharing(config, factory.clone(), Box::new(c.robot), hooks)?;
            // The ROS topics' person (/llm_input) is one more driver of the
            // same robot, served by the node's own turn loop.
            let (handle, stop) = app
                .robot_for("ros")
                .context("the sessions share the robot")?;
            let agent = factory.open("ros", Box::new(handle))?;
            let _ = stop.set(agent.stop_handle());
            let shutdown = c.bridge.shutdown_handle();
            let bridge = c.bridge;
            let turns = std::thread::Builder::new()
                .name("sil-ros-turns".into())
                .spawn(move || bridge.run(agent))?;
            eprintln!(
                "on the {}: the ROS topics ({}) are served as person \"ros\"",
                c.ros.describe(),
                c.topics.llm_input
            );
            ros = Some((c.ros, super::ros::StopOnExit(c.base), shutdown, turns));
            app
        }
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    runtime.block_on(serve(
        app.clone(),
        SocketAddr::new(args.bind, args.port),
        access,
        idle,
    ))?;
    eprintln!("saving the sessions…");
    app.close_all();
    if let Some((middleware, stop_on_exit, shutdown, turns)) = ros {
        shutdown.shutdown();
        if let Ok(Err(e)) = turns.join() {
            eprintln!("the ROS turn loop ended with: {e:#}");
        }
        drop(stop_on_exit);
        middleware.shutdown();
    }
    Ok(())
}

async fn serve(app: Arc<App>, addr: SocketAddr, access: Access, idle: Duration) -> Result<()> {
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .with_context(|| format!("cannot listen on {addr}"))?;
    let local = listener.local_addr()?;
    let host = if local.ip().is_unspecified() {
        "127.0.0.1".to_string()
    } else {
        local.ip().to_string()
    };
    let url = match &access {
        Access::Token(t) => format!("http://{host}:{}/?token={t}", local.port()),
        Access::Open => format!("http://{host}:{}/", local.port()),
    };
    println!("SIL is serving {} at {url}", app.factory.world().name());
    println!("(Ctrl-C to stop; every session's memory is saved)");
    let sweeper = app.clone();
    tokio::spawn(async move {
        let mut every = tokio::time::interval(Duration::from_secs(30).min(idle));
        loop {
            every.tick().await;
            for user in sweeper.close_idle(idle).await {
                eprintln!("closed {user}'s idle session (memory saved)");
            }
        }
    });
    let router = sil_server::router(app.clone());
    axum::serve(listener, router)
        .with_graceful_shutdown(async move {
            shutdown_signal().await;
            app.announce_shutdown();
        })
        .await
        .context("serving")?;
    Ok(())
}

/// Ctrl-C or SIGTERM (a service manager stopping the server).
async fn shutdown_signal() {
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        _ = terminate => {}
    }
}

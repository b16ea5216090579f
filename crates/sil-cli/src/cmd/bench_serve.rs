//! `sil bench serve`: the server under many people at once. The server of
//! `sil serve` (its agents, the models loaded once, memory kept in the
//! process, the simulator unpaced) listens on loopback; each simulated
//! person opens a session over HTTP and a WebSocket, waits a time drawn
//! uniformly from [0, 1] × `--think-s` (people arrive spread out), and says
//! `--turns` commands one after another, waiting for each turn's `done`
//! and then a think time drawn uniformly from [½, 1½] × `--think-s`, as a
//! person at the page would. A turn's latency is from sending `say` to receiving its
//! `done`. First one person alone (the single-session figure), then
//! `--sessions` people at once.
//!
//! Errors are `error` events and turns that did not end within two
//! minutes; a cross-session event is any event a socket receives that its
//! own person did not cause (a `turn` with words it did not send, or a
//! second `done`).

use super::session::{Persistence, SessionArgs};
use super::turn_bench::percentile;
use anyhow::{bail, Context, Result};
use clap::Args;
use futures_util::{SinkExt, StreamExt};
use rand::{Rng, SeedableRng};
use serde::Serialize;
use serde_json::{json, Value};
use sil_server::{Access, App, ServerConfig};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio_tungstenite::tungstenite::Message;

/// Arguments of `sil bench serve`.
#[derive(Debug, Clone, Args)]
pub struct ServeBenchArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// People at once.
    #[arg(long, default_value_t = 50)]
    pub sessions: usize,
    /// Commands per person.
    #[arg(long, default_value_t = 20)]
    pub turns: usize,
    /// Mean seconds a person waits between a reply and the next command.
    #[arg(long, default_value_t = 2.0)]
    pub think_s: f64,
    /// Write the results as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// How long one turn may take before it counts as an error.
const TURN_TIMEOUT: Duration = Duration::from_secs(120);

/// The command a person says at their `turn`th turn; `who` makes the
/// angles of one person's turns their own.
fn command(who: usize, turn: usize) -> String {
    let angle = 10 + who % 80;
    match turn % 8 {
        0 => "go to the kitchen".into(),
        1 => format!("turn left {angle} degrees"),
        2 => "what do you see?".into(),
        3 => "go to the corridor".into(),
        4 => format!("turn right {angle} degrees"),
        5 => "where are you?".into(),
        6 => "go to the meeting room".into(),
        _ => "what was the last location you visited?".into(),
    }
}

/// What one person saw.
#[derive(Debug, Default)]
struct Person {
    latencies_ms: Vec<f64>,
    errors: Vec<String>,
    cross: usize,
}

type Socket =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// Opens a session for `user` over HTTP: (id, key).
async fn open_session(addr: SocketAddr, token: &str, user: &str) -> Result<(String, String)> {
    let (url, auth, body) = (
        format!("http://{addr}/api/sessions"),
        format!("Bearer {token}"),
        json!({ "user": user }),
    );
    let info: Value = tokio::task::spawn_blocking(move || -> Result<Value> {
        let mut r = ureq::post(&url)
            .header("Authorization", &auth)
            .send_json(&body)?;
        Ok(r.body_mut().read_json()?)
    })
    .await??;
    match (info["id"].as_str(), info["key"].as_str()) {
        (Some(id), Some(key)) => Ok((id.to_string(), key.to_string())),
        _ => bail!("POST /api/sessions answered {info}"),
    }
}

/// One person's whole visit.
async fn person(
    addr: SocketAddr,
    token: Arc<str>,
    who: usize,
    args: Arc<(usize, f64, u64)>,
) -> Person {
    let (turns, think_s, seed) = *args;
    let mut out = Person::default();
    if let Err(e) = visit(addr, &token, who, turns, think_s, seed, &mut out).await {
        out.errors.push(format!("{e:#}"));
    }
    out
}

async fn visit(
    addr: SocketAddr,
    token: &str,
    who: usize,
    turns: usize,
    think_s: f64,
    seed: u64,
    out: &mut Person,
) -> Result<()> {
    let user = format!("person-{who}");
    let (id, key) = open_session(addr, token, &user).await?;
    let url = format!("ws://{addr}/api/sessions/{id}/ws?token={token}&session_key={key}");
    let (mut ws, _) = tokio_tungstenite::connect_async(url)
        .await
        .context("opening the WebSocket")?;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ (who as u64).wrapping_mul(0x9e37_79b9));
    // People arrive spread over one think time, not all in the same instant.
    tokio::time::sleep(Duration::from_secs_f64(
        think_s * rng.random_range(0.0..1.0),
    ))
    .await;
    for turn in 0..turns {
        let text = command(who, turn);
        let t0 = Instant::now();
        ws.send(Message::Text(
            json!({ "type": "say", "text": text }).to_string().into(),
        ))
        .await?;
        match tokio::time::timeout(TURN_TIMEOUT, until_done(&mut ws, &text, out)).await {
            Ok(Ok(())) => out.latencies_ms.push(t0.elapsed().as_secs_f64() * 1e3),
            Ok(Err(e)) => out.errors.push(format!("{user}, turn {turn}: {e:#}")),
            Err(_) => out
                .errors
                .push(format!("{user}, turn {turn}: no done in {TURN_TIMEOUT:?}")),
        }
        let pause = think_s * rng.random_range(0.5..1.5);
        tokio::time::sleep(Duration::from_secs_f64(pause)).await;
    }
    let _ = ws.close(None).await;
    Ok(())
}

/// Reads events until this turn's `done`, counting what is not this person's.
async fn until_done(ws: &mut Socket, said: &str, out: &mut Person) -> Result<()> {
    let mut started = false;
    loop {
        let message = ws.next().await.context("the socket closed")??;
        let Message::Text(text) = message else {
            continue;
        };
        let event: Value = serde_json::from_str(text.as_str())?;
        match event["type"].as_str().unwrap_or("") {
            "turn" if event["text"] == said && !started => started = true,
            "turn" => out.cross += 1,
            "done" if started => return Ok(()),
            "done" => out.cross += 1,
            "error" => out
                .errors
                .push(format!("error event: {}", event["message"])),
            // hello, and events of this person's turn.
            _ => {}
        }
    }
}

/// The figures of one run.
#[derive(Debug, Serialize)]
struct RunResult {
    sessions: usize,
    turns_per_session: usize,
    turns_done: usize,
    p50_ms: f64,
    p90_ms: f64,
    p99_ms: f64,
    max_ms: f64,
    errors: usize,
    cross_session_events: usize,
    wall_s: f64,
    turns_per_s: f64,
    first_errors: Vec<String>,
}

async fn run_people(
    addr: SocketAddr,
    token: Arc<str>,
    people: std::ops::Range<usize>,
    args: &ServeBenchArgs,
) -> Result<RunResult> {
    let shared = Arc::new((args.turns, args.think_s, args.session.seed));
    let t0 = Instant::now();
    let tasks: Vec<_> = people
        .clone()
        .map(|who| tokio::spawn(person(addr, token.clone(), who, shared.clone())))
        .collect();
    let mut all = Person::default();
    for t in tasks {
        let p = t.await?;
        all.latencies_ms.extend(p.latencies_ms);
        all.errors.extend(p.errors);
        all.cross += p.cross;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    let mut sorted = all.latencies_ms.clone();
    sorted.sort_by(f64::total_cmp);
    Ok(RunResult {
        sessions: people.len(),
        turns_per_session: args.turns,
        turns_done: sorted.len(),
        p50_ms: percentile(&sorted, 0.5),
        p90_ms: percentile(&sorted, 0.9),
        p99_ms: percentile(&sorted, 0.99),
        max_ms: sorted.last().copied().unwrap_or(f64::NAN),
        errors: all.errors.len(),
        cross_session_events: all.cross,
        wall_s,
        turns_per_s: sorted.len() as f64 / wall_s,
        first_errors: all.errors.into_iter().take(5).collect(),
    })
}

#[derive(Debug, Serialize)]
struct ServeBench {
    cpus: usize,
    compute_threads: usize,
    think_s: f64,
    single: RunResult,
    concurrent: RunResult,
    p50_ratio: f64,
    peak_rss_mib: f64,
}

fn print_run(name: &str, r: &RunResult) {
    println!(
        "{name:>10}: {} sessions × {} turns: p50 {:.1} ms, p90 {:.1}, p99 {:.1}, max {:.1}; \
         {} errors, {} cross-session events; {:.2} turns/s over {:.1} s",
        r.sessions,
        r.turns_per_session,
        r.p50_ms,
        r.p90_ms,
        r.p99_ms,
        r.max_ms,
        r.errors,
        r.cross_session_events,
        r.turns_per_s,
        r.wall_s
    );
    for e in &r.first_errors {
        println!("            {e}");
    }
}

/// Runs `sil bench serve`.
pub fn run(args: ServeBenchArgs, threads: usize) -> Result<()> {
    if args.sessions == 0 || args.turns == 0 {
        bail!("--sessions and --turns must be at least 1");
    }
    if !(args.think_s.is_finite() && args.think_s >= 0.0) {
        bail!("--think-s must be 0 or more");
    }
    let factory = super::serve::factory(&args.session, Persistence::None)?;
    let token: Arc<str> = sil_server::random_token().into();
    let config = ServerConfig {
        access: Access::Token(token.to_string()),
        sim_speed: 0.0,
        seed: args.session.seed,
        ..ServerConfig::default()
    };
    let app = App::new(config, factory)?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    let result = runtime.block_on(async {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
        let addr = listener.local_addr()?;
        let router = sil_server::router(app.clone());
        tokio::spawn(async move { axum::serve(listener, router).await });
        // Warm-up: the first turn of a process loads what is loaded lazily.
        run_people(
            addr,
            token.clone(),
            1_000_000..1_000_001,
            &ServeBenchArgs {
                turns: 2,
                ..args.clone()
            },
        )
        .await?;
        let single = run_people(addr, token.clone(), 0..1, &args).await?;
        print_run("single", &single);
        let concurrent = run_people(addr, token.clone(), 1..1 + args.sessions, &args).await?;
        print_run("concurrent", &concurrent);
        anyhow::Ok((single, concurrent))
    })?;
    app.close_all();
    let (single, concurrent) = result;
    let bench = ServeBench {
        cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
        compute_threads: threads,
        think_s: args.think_s,
        p50_ratio: concurrent.p50_ms / single.p50_ms,
        single,
        concurrent,
        peak_rss_mib: super::bench::proc_status_mb("VmHWM:"),
    };
    println!(
        "p50 ratio concurrent / single: {:.2}; peak RSS {:.0} MiB",
        bench.p50_ratio, bench.peak_rss_mib
    );
    if let Some(path) = &args.json {
        std::fs::write(path, serde_json::to_string_pretty(&bench)? + "\n")
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}

//! `sil bench turn`: wall-clock latency of one agent turn, per stage, on a
//! workload of the paper's five task kinds (the simulated robot's clock is
//! its own: simulated seconds of motion are not wall time; the CPU time to
//! simulate them is counted in `execute`). The `full` agent runs beside the
//! `static` baseline on the same utterances so the cost of SIL's extras
//! (retrieval, clarification, learning) reads as a ratio.

use super::session::{self, Persistence, SessionArgs};
use anyhow::Result;
use clap::Args;
use serde::Serialize;
use sil_agent::{Stage, StageTimes, Variant};
use std::path::PathBuf;

/// A cycle of commands of the five task kinds (EIF, MIIR, QOR, PDS, LPL).
const WORKLOAD: &[&str] = &[
    "go to the kitchen",
    "move forward 1 meter",
    "turn left 90 degrees",
    "what was the last location you visited?",
    "how long would it take you to get to the professor's office?",
    "go to the robotics lab and come back",
    "when I say patrol now, I mean go to the corridor and then the kitchen",
    "patrol now",
    "go to the professor's office",
    "go there and return here",
    "describe your surroundings",
    "if the round trip to the kitchen at maximum speed takes less than 30 seconds go there, otherwise tell me how far it is",
    "where are you?",
    "from now on, when I say quick, I mean move at your fastest speed",
    "go to the meeting room quick",
    "If you were in the kitchen, which locations are directly visible?",
    "go back to the start",
];

/// Arguments of `sil bench turn`.
#[derive(Debug, Args)]
pub struct TurnBenchArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// Timed turns per variant.
    #[arg(long, default_value_t = 200)]
    pub turns: usize,
    /// Untimed turns first (model warm-up).
    #[arg(long, default_value_t = 10)]
    pub warmup: usize,
    /// Write the results as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Serialize)]
struct StageStats {
    stage: &'static str,
    p50_ms: f64,
    p99_ms: f64,
    mean_ms: f64,
}

#[derive(Debug, Serialize)]
struct VariantResult {
    variant: String,
    turns: usize,
    stages: Vec<StageStats>,
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

fn measure(args: &TurnBenchArgs, variant: Variant, cached: bool) -> Result<VariantResult> {
    let mut s = args.session.clone();
    s.variant = variant;
    let options = sil_models::EmbedOptions {
        cache_capacity: if cached { 256 } else { 0 },
        ..sil_models::EmbedOptions::default()
    };
    let mut agent = session::open_with(&s, Persistence::None, options)?;
    let mut times: Vec<StageTimes> = Vec::new();
    let mut turn = 0usize;
    while times.len() < args.turns {
        let text = WORKLOAD[turn % WORKLOAD.len()];
        turn += 1;
        let mut r = agent.turn(text, &mut |_| {});
        let mut t = r.times;
        if r.asked {
            // The human answers; both turns count as one interaction's cost.
            r = agent.turn("1", &mut |_| {});
            for stage in Stage::ALL {
                t.add(
                    stage,
                    std::time::Duration::from_secs_f64(r.times.get(stage)),
                );
            }
        }
        if turn > args.warmup {
            times.push(t);
        }
    }
    let stages = Stage::ALL
        .iter()
        .map(|&stage| {
            let mut v: Vec<f64> = times.iter().map(|t| t.get(stage) * 1e3).collect();
            v.sort_by(f64::total_cmp);
            StageStats {
                stage: stage.name(),
                p50_ms: percentile(&v, 0.5),
                p99_ms: percentile(&v, 0.99),
                mean_ms: v.iter().sum::<f64>() / v.len().max(1) as f64,
            }
        })
        .collect();
    Ok(VariantResult {
        variant: format!(
            "{}{}",
            variant.name(),
            if cached { " (cached)" } else { "" }
        ),
        turns: times.len(),
        stages,
    })
}

/// Runs `sil bench turn`.
pub fn run(args: TurnBenchArgs, threads: usize) -> Result<()> {
    // Embedding caches off: every utterance is embedded as if new (the
    // honest case); the cached run shows a user's repeated commands.
    let full = measure(&args, args.session.variant, false)?;
    let baseline = measure(&args, Variant::Static, false)?;
    let cached = measure(&args, args.session.variant, true)?;
    println!(
        "turn latency, {} timed turns per variant, {threads} compute thread(s), {} interpreter, embedding caches off",
        args.turns,
        format!("{:?}", args.session.llm).to_lowercase()
    );
    table(&full, &baseline);
    println!();
    println!(
        "with the embedding caches on (the workload repeats every {} commands):",
        WORKLOAD.len()
    );
    table(&cached, &full);
    if let Some(t) = full.stages.iter().find(|s| s.stage == "total") {
        println!(
            "goal (rules, caches off): p50 ≤ 60 ms, p99 ≤ 150 ms — measured p50 {:.1} ms, p99 {:.1} ms",
            t.p50_ms, t.p99_ms
        );
    }
    if let Some(path) = &args.json {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&[full, baseline, cached])?,
        )?;
    }
    Ok(())
}

fn table(a: &VariantResult, b: &VariantResult) {
    println!(
        "{:<12} {:>28} {:>28} {:>8}",
        "stage",
        format!("{} p50 / p99 ms", a.variant),
        format!("{} p50 / p99 ms", b.variant),
        "p50 ratio"
    );
    for (x, y) in a.stages.iter().zip(&b.stages) {
        let ratio = if y.p50_ms > 0.0 {
            format!("{:.2}", x.p50_ms / y.p50_ms)
        } else {
            "-".into()
        };
        println!(
            "{:<12} {:>14.2} / {:>9.2} {:>16.2} / {:>9.2} {:>8}",
            x.stage, x.p50_ms, x.p99_ms, y.p50_ms, y.p99_ms, ratio
        );
    }
}

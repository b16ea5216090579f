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

/// Places of the office world the workload names.
const PLACES: &[&str] = &[
    "kitchen",
    "professor's office",
    "robotics lab",
    "meeting room",
    "secretary office",
    "phd office",
    "corridor",
    "postdoc office",
];
const PREFIXES: &[&str] = &["", "please ", "could you ", "now "];

/// The `i`-th utterance of the workload: commands of the five task kinds
/// (EIF, MIIR, QOR, PDS, LPL) with varying places, numbers, aliases and
/// politeness, so that no two utterances of a run are the same (an
/// embedding cache cannot answer them; paraphrases of plans do repeat).
pub fn utterance(i: usize) -> String {
    let place = |k: usize| PLACES[(i / 14 + k) % PLACES.len()];
    let prefix = PREFIXES[(i / 14) % PREFIXES.len()];
    let n = i / 14;
    match i % 14 {
        0 => format!("{prefix}go to the {}", place(0)),
        1 => format!("move forward {:.1} meters", 0.3 + (n % 20) as f64 * 0.1),
        2 => format!("turn left {} degrees", 15 + (n * 7) % 160),
        3 => [
            "what was the last location you visited?",
            "where did you go last?",
            "which place did you visit last?",
        ][n % 3]
            .to_string(),
        4 => format!("how long would it take you to get to the {}?", place(1)),
        5 => format!("{prefix}go to the {} and come back", place(2)),
        6 => format!(
            "when I say route {n}, I mean go to the {} and then the {}",
            place(3),
            place(4)
        ),
        7 => format!("route {n}"),
        8 => "go there and return here".to_string() + &".".repeat(n % 3),
        9 => ["describe your surroundings", "what do you see?", "describe what is around you"][n % 3]
            .to_string(),
        10 => format!(
            "if the round trip to the {} at maximum speed takes less than {} seconds go there, otherwise tell me how far it is",
            place(5),
            20 + n % 40
        ),
        11 => format!("If you were in the {}, which locations are directly visible?", place(6)),
        12 => format!("from now on, when I say swift{n}, I mean move at your fastest speed"),
        _ => format!("go to the {} swift{n}", place(7)),
    }
}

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
    /// Untimed turns of the workload before the warm-up, so that memory
    /// holds up to this many episodes when the timed turns run (2000 fills
    /// the episodic capacity: every timed turn then evicts one).
    #[arg(long, default_value_t = 0)]
    pub prefill: usize,
    /// Write the results as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Serialize)]
struct StageStats {
    stage: &'static str,
    p50_ms: f64,
    p90_ms: f64,
    p99_ms: f64,
    mean_ms: f64,
}

#[derive(Debug, Serialize)]
struct VariantResult {
    variant: String,
    turns: usize,
    /// Episodes in memory after the timed turns.
    episodes_in_memory: usize,
    stages: Vec<StageStats>,
    /// The slowest turns: (total ms, what was said, ms per stage).
    slowest: Vec<(f64, String, Vec<f64>)>,
}

/// The `q` quantile of `sorted` (nearest rank).
pub(crate) fn percentile(sorted: &[f64], q: f64) -> f64 {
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
    let mut said: Vec<String> = Vec::new();
    let mut turn = 0usize;
    while times.len() < args.turns {
        let text = utterance(turn);
        turn += 1;
        let r = agent.turn(&text, &mut |_| {});
        let warm = turn > args.warmup + args.prefill;
        if warm {
            times.push(r.times);
            said.push(text.clone());
        }
        if r.asked {
            // The human answers with the first option: a turn of its own.
            let answer = agent.turn("1", &mut |_| {});
            if warm {
                times.push(answer.times);
                said.push(format!("1 (answering \"{text}\")"));
            }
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
                p90_ms: percentile(&v, 0.9),
                p99_ms: percentile(&v, 0.99),
                mean_ms: v.iter().sum::<f64>() / v.len().max(1) as f64,
            }
        })
        .collect();
    let mut slowest: Vec<(f64, String, Vec<f64>)> = times
        .iter()
        .zip(said)
        .map(|(t, s)| {
            let stages = Stage::ALL.iter().map(|&x| t.get(x) * 1e3).collect();
            (t.get(Stage::Total) * 1e3, s, stages)
        })
        .collect();
    slowest.sort_by(|a, b| b.0.total_cmp(&a.0));
    slowest.truncate(5);
    Ok(VariantResult {
        slowest,
        variant: format!(
            "{}{}",
            variant.name(),
            if cached { "" } else { " (no cache)" }
        ),
        turns: times.len(),
        episodes_in_memory: agent.memory().len(),
        stages,
    })
}

/// Runs `sil bench turn`.
pub fn run(args: TurnBenchArgs, threads: usize) -> Result<()> {
    // As shipped (embedding caches on), on utterances that never repeat;
    // then the worst case with every sentence, paraphrases included,
    // embedded anew.
    let full = measure(&args, args.session.variant, true)?;
    let baseline = measure(&args, Variant::Static, true)?;
    let uncached = measure(&args, args.session.variant, false)?;
    println!(
        "turn latency, {} timed turns per variant, {threads} compute thread(s), {} linear layers, {} interpreter, no utterance repeated",
        args.turns,
        super::precision_in_force()?,
        format!("{:?}", args.session.llm).to_lowercase()
    );
    table(&full, &baseline);
    let names: Vec<&str> = Stage::ALL.iter().map(|s| s.name()).collect();
    println!(
        "slowest turns of {} (ms: {}):",
        full.variant,
        names.join(" / ")
    );
    for (_, text, stages) in &full.slowest {
        let parts: Vec<String> = stages.iter().map(|v| format!("{v:.0}")).collect();
        println!("  {}  {text}", parts.join(" / "));
    }
    println!();
    println!("worst case, embedding caches off (paraphrases of plans embedded anew too):");
    table(&uncached, &full);
    if let Some(t) = full.stages.iter().find(|s| s.stage == "total") {
        println!(
            "goal (rules): p50 ≤ 60 ms, p99 ≤ 150 ms — measured p50 {:.1} ms, p99 {:.1} ms",
            t.p50_ms, t.p99_ms
        );
    }
    if let Some(path) = &args.json {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&[full, baseline, uncached])?,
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
    if let Some(t) = a.stages.iter().find(|s| s.stage == "total") {
        println!(
            "{} total p90: {:.1} ms, {} episodes in memory",
            a.variant, t.p90_ms, a.episodes_in_memory
        );
    }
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

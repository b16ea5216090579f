//! `sil bench run`: scenario files through the agent, scored against the
//! simulator's ground truth — TCR, CE and BA per domain and per variant,
//! `results.json`, a per-turn log (`turns.jsonl`) and `report.md`.

use super::session::{interpreter, Llm};
use anyhow::{Context, Result};
use clap::Args;
use serde_json::json;
use sil_agent::Variant;
use sil_bench::runner::{domain_metrics, metrics, Metrics, Models};
use sil_bench::{run_scenario, Domain, EpisodeResult, Scenario};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;
use std::sync::Arc;

const DOMAINS: [Domain; 5] = [
    Domain::Eif,
    Domain::Miir,
    Domain::Qor,
    Domain::Pds,
    Domain::Lpl,
];

/// Arguments of `sil bench run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario files (DESIGN.md §5).
    #[arg(long = "scenarios", required = true, num_args = 1..)]
    pub scenarios: Vec<PathBuf>,
    /// A variant, or `all` for the paper's Table II.
    #[arg(long, default_value = "full")]
    pub variant: String,
    /// The interpreter behind the ensemble.
    #[arg(long, value_enum, default_value = "rules")]
    pub llm: Llm,
    /// Seed of the agents.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Where the results go.
    #[arg(long, default_value = "sil-bench-results")]
    pub out: PathBuf,
}

fn variants(spec: &str) -> Result<Vec<Variant>> {
    if spec == "all" {
        return Ok(Variant::ALL.to_vec());
    }
    spec.split(',')
        .map(|v| v.trim().parse::<Variant>().map_err(anyhow::Error::msg))
        .collect()
}

/// Whether CE and BA mean anything for `v`: the static baseline asks no
/// questions and keeps no beliefs (the paper calls both undefined for it).
fn has_beliefs(v: Variant) -> bool {
    v != Variant::Static
}

/// Metrics as written to `results.json` (`null` where undefined).
fn shown(v: Variant, m: Metrics) -> serde_json::Value {
    if has_beliefs(v) {
        json!(m)
    } else {
        json!({"tcr": m.tcr, "ce": null, "ba": null, "episodes": m.episodes})
    }
}

/// CE and BA in words ("–" where undefined).
fn words(v: Variant, m: Metrics) -> (String, String) {
    if has_beliefs(v) {
        (format!("{:.2}", m.ce), format!("{:.2}", m.ba))
    } else {
        ("–".into(), "–".into())
    }
}

/// Runs `sil bench run`.
pub fn run(args: RunArgs) -> Result<()> {
    let variants = variants(&args.variant)?;
    let scenarios = args
        .scenarios
        .iter()
        .map(|f| Scenario::load(f).map_err(anyhow::Error::from))
        .collect::<Result<Vec<_>>>()?;
    let store = sil_models::ModelStore::from_env()?;
    let models = Models {
        mpnet: Arc::new(sil_models::Mpnet::from_store(&store)?),
        minilm: Arc::new(sil_models::Bert::from_store(&store)?),
        interpreter: interpreter(args.llm)?,
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut log = std::io::BufWriter::new(std::fs::File::create(args.out.join("turns.jsonl"))?);
    let mut by_variant = serde_json::Map::new();
    let mut table = String::new();
    let started = std::time::Instant::now();
    for v in &variants {
        let mut results: Vec<EpisodeResult> = Vec::new();
        for s in &scenarios {
            eprintln!(
                "{}: {} episodes of {}",
                v,
                s.episodes.len(),
                s.file.display()
            );
            results.extend(run_scenario(s, &models, *v, args.seed));
        }
        for r in &results {
            for (i, t) in r.turns.iter().enumerate() {
                let line = json!({"variant": v.name(), "episode": r.id, "domain": r.domain,
                    "turn": i + 1, "say": t.say, "exchange": t.exchange, "questions": t.questions,
                    "rho": t.rho, "u": t.u, "checks": t.checks});
                writeln!(log, "{line}")?;
            }
        }
        let overall = metrics(&results);
        let domains: serde_json::Map<String, serde_json::Value> = DOMAINS
            .iter()
            .map(|d| {
                (
                    d.name().to_string(),
                    shown(*v, domain_metrics(&results, *d)),
                )
            })
            .collect();
        let (ce, ba) = words(*v, overall);
        let _ = writeln!(
            table,
            "| {} | {:.1} % | {ce} | {ba} | {} |",
            v.name(),
            overall.tcr * 100.0,
            overall.episodes
        );
        let episodes: Vec<serde_json::Value> = results
            .iter()
            .map(|r| json!({"id": r.id, "domain": r.domain, "success": r.success, "failures": r.failures}))
            .collect();
        println!(
            "{:<15} TCR {:5.1} %  CE {ce}  BA {ba}  ({} episodes)",
            v.name(),
            overall.tcr * 100.0,
            overall.episodes
        );
        by_variant.insert(
            v.name().to_string(),
            json!({"overall": shown(*v, overall), "domains": domains, "episodes": episodes}),
        );
    }
    log.flush()?;
    let results = json!({"variants": by_variant, "seconds": started.elapsed().as_secs_f64()});
    std::fs::write(
        args.out.join("results.json"),
        serde_json::to_string_pretty(&results)?,
    )?;
    let mut md = String::from(
        "# SIL evaluation\n\n| variant | TCR | CE | BA | episodes |\n|---|---|---|---|---|\n",
    );
    md.push_str(&table);
    let _ = writeln!(md, "\nFailed episodes:\n");
    for (name, v) in &by_variant {
        for e in v["episodes"].as_array().into_iter().flatten() {
            if e["success"] == false {
                let _ = writeln!(md, "- {name} {}: {}", e["id"], e["failures"]);
            }
        }
    }
    std::fs::write(args.out.join("report.md"), md)?;
    println!(
        "wrote {} (results.json, turns.jsonl, report.md) in {:.0} s",
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

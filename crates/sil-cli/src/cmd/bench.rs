//! `sil bench embed`: latency, throughput and memory of the sentence embedders.
//!
//! The workload mirrors `bench/embed_baseline.py` (sentence-transformers), so
//! `bench/embed_baseline.py` can run both and report ratios:
//! - single-sentence latency: one short command, embedded alone (cache off),
//!   `--warmup` calls discarded, then `--runs` timed calls → p50, p99;
//! - throughput: the 64 reference sentences in batches of 32 → sentences/s;
//! - peak RSS of the process (`VmHWM`) after both models ran.

use super::{load_embedder, EmbedModel};
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// The reference sentences (testdata/embeddings/sentences.json).
const REFERENCE_SENTENCES: &str = include_str!("../../../../testdata/embeddings/sentences.json");

/// The short (8-word) command of the latency measurement.
pub const SHORT_COMMAND: &str = "Please drive to the kitchen and come back.";

/// `sil bench [--scenarios F]… …` runs scenario files (the paper's
/// evaluation); `sil bench <command>` runs one of the other benchmarks.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct BenchArgs {
    /// Another benchmark instead of the evaluation.
    #[command(subcommand)]
    pub command: Option<BenchCommand>,
    /// The evaluation's arguments.
    #[command(flatten)]
    pub run: super::bench_run::RunArgs,
}

/// The benchmarks besides the evaluation.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Sentence-embedding latency, throughput and peak memory.
    Embed(EmbedBenchArgs),
    /// φ's forgetting experiment: task A, then task B, without and with EWC.
    Forgetting(super::forgetting::ForgettingArgs),
    /// Latency of one agent turn, per stage, beside the static baseline.
    Turn(super::turn_bench::TurnBenchArgs),
    /// Writes a seeded scenario file for a world in the paper's proportions.
    Generate(super::bench_generate::GenerateArgs),
    /// Interpretation scored on labelled language sets (testdata/lang/).
    Lang(super::bench_lang::LangBenchArgs),
    /// `sil serve` under many people at once: turn latency and errors.
    Serve(super::bench_serve::ServeBenchArgs),
    /// A fleet's robots on one PostgreSQL memory: turn and memory-store
    /// latency, calls and bytes a turn, lost writes, 1 robot to `--agents`.
    Fleet(super::bench_fleet::FleetBenchArgs),
}

/// Arguments of `sil bench embed`.
#[derive(Debug, Args)]
pub struct EmbedBenchArgs {
    /// Models to measure, in order (default: both).
    #[arg(long, value_enum, num_args = 1.., default_values = ["minilm", "mpnet"])]
    model: Vec<EmbedModel>,
    /// Timed single-sentence calls per model.
    #[arg(long, default_value_t = 100)]
    runs: usize,
    /// Untimed calls before timing.
    #[arg(long, default_value_t = 10)]
    warmup: usize,
    /// Timed passes over the reference sentences.
    #[arg(long, default_value_t = 3)]
    passes: usize,
    /// Write the results as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write every model's embeddings of the reference sentences here (JSON:
    /// per model, each sentence embedded alone and all in one batched call),
    /// for comparing the precisions with another implementation.
    #[arg(long)]
    vectors: Option<PathBuf>,
}

/// One model's embeddings of the reference sentences, for `--vectors`.
#[derive(Debug, Serialize)]
struct ModelVectors {
    /// Each sentence embedded in a call of its own.
    single: Vec<Vec<f32>>,
    /// All sentences in one call (length-grouped, padded batches).
    batched: Vec<Vec<f32>>,
}

#[derive(Debug, Serialize)]
struct ModelResult {
    model: String,
    load_s: f64,
    single_p50_ms: f64,
    single_p99_ms: f64,
    single_mean_ms: f64,
    single_runs: usize,
    throughput_sents_per_s: f64,
    throughput_sentences: usize,
    rss_after_mb: f64,
}

#[derive(Debug, Serialize)]
struct Report {
    tool: &'static str,
    threads: usize,
    /// The linear layers' arithmetic in force (`f32` or `bf16`).
    precision: String,
    cpu: String,
    short_command: &'static str,
    models: Vec<ModelResult>,
    peak_rss_mb: f64,
}

/// Runs `sil bench …`.
pub fn run(args: BenchArgs, threads: usize) -> Result<()> {
    let Some(command) = args.command else {
        return super::bench_run::run(args.run, threads);
    };
    match command {
        BenchCommand::Embed(args) => embed(args, threads),
        BenchCommand::Forgetting(args) => super::forgetting::run(args),
        BenchCommand::Turn(args) => super::turn_bench::run(args, threads),
        BenchCommand::Generate(args) => super::bench_generate::run(args),
        BenchCommand::Lang(args) => super::bench_lang::run(args, threads),
        BenchCommand::Serve(args) => super::bench_serve::run(args, threads),
        BenchCommand::Fleet(args) => super::bench_fleet::run(args, threads),
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = (p / 100.0 * (sorted.len() - 1) as f64).round() as usize;
    sorted[rank.min(sorted.len() - 1)]
}

/// `VmHWM` or `VmRSS` of this process in MB (Linux), NaN elsewhere.
pub(crate) fn proc_status_mb(field: &str) -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(field))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

fn cpu_name() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

fn embed(args: EmbedBenchArgs, threads: usize) -> Result<()> {
    let sentences: Vec<String> =
        serde_json::from_str(REFERENCE_SENTENCES).context("reference sentences")?;
    let refs: Vec<&str> = sentences.iter().map(String::as_str).collect();
    let store = sil_models::ModelStore::from_env()?;
    let mut results = Vec::new();
    let mut loaded = Vec::new();
    let mut vectors = std::collections::BTreeMap::new();
    for model in args.model {
        let start = Instant::now();
        let embedder = load_embedder(model, &store)?;
        let load_s = start.elapsed().as_secs_f64();
        for _ in 0..args.warmup {
            embedder.embed_uncached(&[SHORT_COMMAND])?;
        }
        let mut times_ms = Vec::with_capacity(args.runs);
        for _ in 0..args.runs {
            let t = Instant::now();
            embedder.embed_uncached(&[SHORT_COMMAND])?;
            times_ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let mean = times_ms.iter().sum::<f64>() / times_ms.len().max(1) as f64;
        times_ms.sort_by(f64::total_cmp);
        embedder.embed_uncached(&refs)?;
        let mut best = f64::INFINITY;
        for _ in 0..args.passes.max(1) {
            let t = Instant::now();
            embedder.embed_uncached(&refs)?;
            best = best.min(t.elapsed().as_secs_f64());
        }
        let name = format!("{model:?}").to_lowercase();
        if args.vectors.is_some() {
            let single = refs
                .iter()
                .map(|s| Ok(embedder.embed_uncached(&[s])?.remove(0)))
                .collect::<Result<Vec<_>>>()?;
            let batched = embedder.embed_uncached(&refs)?;
            vectors.insert(name.clone(), ModelVectors { single, batched });
        }
        let r = ModelResult {
            model: name,
            load_s,
            single_p50_ms: percentile(&times_ms, 50.0),
            single_p99_ms: percentile(&times_ms, 99.0),
            single_mean_ms: mean,
            single_runs: args.runs,
            throughput_sents_per_s: refs.len() as f64 / best,
            throughput_sentences: refs.len(),
            rss_after_mb: proc_status_mb("VmRSS:"),
        };
        eprintln!(
            "{:<7} load {:.2} s | single p50 {:.2} ms p99 {:.2} ms | {:.1} sentences/s | RSS {:.0} MB",
            r.model, r.load_s, r.single_p50_ms, r.single_p99_ms, r.throughput_sents_per_s, r.rss_after_mb
        );
        results.push(r);
        // Keep every model loaded: the peak RSS goal is for both at once.
        loaded.push(embedder);
    }
    let report = Report {
        tool: "sil (candle)",
        threads,
        precision: super::precision_in_force()?.to_string(),
        cpu: cpu_name(),
        short_command: SHORT_COMMAND,
        models: results,
        peak_rss_mb: proc_status_mb("VmHWM:"),
    };
    eprintln!(
        "peak RSS {:.0} MB with {} model(s) loaded",
        report.peak_rss_mb,
        loaded.len()
    );
    if let Some(path) = &args.vectors {
        std::fs::write(path, serde_json::to_string(&vectors)?)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    let json = serde_json::to_string_pretty(&report)?;
    match args.json {
        Some(path) => std::fs::write(&path, json)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => println!("{json}"),
    }
    Ok(())
}

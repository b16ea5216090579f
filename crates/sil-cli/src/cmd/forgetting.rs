//! `sil bench forgetting`: the forgetting experiment of issue 5 over several
//! seeds, as a Markdown report (`bench/results/forgetting.md`).

use anyhow::{Context, Result};
use clap::Args;
use sil_models::phi::{forgetting_experiment, ForgettingConfig, ForgettingReport};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `sil bench forgetting`.
#[derive(Debug, Args)]
pub struct ForgettingArgs {
    /// Seeds to run (each: one run without and one with EWC).
    #[arg(long, default_value_t = 3)]
    seeds: u64,
    /// Training steps on task B.
    #[arg(long, default_value_t = 300)]
    steps_b: usize,
    /// Cosine of each B centre to its A centre (how much B interferes).
    #[arg(long, default_value_t = 0.7)]
    overlap: f32,
    /// EWC λ.
    #[arg(long, default_value_t = 2000.0)]
    lambda: f32,
    /// Write the Markdown report here (default: standard output).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn mean(xs: impl Iterator<Item = f32>) -> f32 {
    let v: Vec<f32> = xs.collect();
    v.iter().sum::<f32>() / v.len().max(1) as f32
}

fn report(args: &ForgettingArgs, runs: &[(ForgettingReport, f64)]) -> Result<String> {
    let mut md = String::new();
    let cfg = &runs
        .first()
        .context("no seeds were run (--seeds 0)")?
        .0
        .config;
    writeln!(md, "# Forgetting experiment (φ, task A then task B)\n")?;
    writeln!(
        md,
        "`sil bench forgetting --seeds {} --steps-b {} --overlap {} --lambda {}` \
         (release build, {} compute thread(s)).\n",
        args.seeds,
        args.steps_b,
        args.overlap,
        args.lambda,
        sil_models::threads_from_env()
    )?;
    writeln!(
        md,
        "Protocol: `sil_models::phi::forgetting` — {} cluster centres per task, \
         noise ±{}, B centres at cosine {} to A's with pairings that straddle A's; \
         {} training and {} held-out triplets per task; {} triplets observed per step, \
         replay batch {}; A trained to held-out accuracy ≥ {} (at most {} steps), \
         consolidated over its last {} triplets, then {} steps of B. \
         Accuracy = share of held-out triplets with d(a,p) < d(a,n).\n",
        cfg.classes,
        cfg.noise,
        cfg.overlap,
        cfg.triplets,
        cfg.triplets,
        cfg.per_step,
        cfg.train.replay_batch,
        cfg.criterion,
        cfg.max_steps_a,
        cfg.fisher_window,
        cfg.steps_b
    )?;
    writeln!(md, "## Summary\n")?;
    writeln!(
        md,
        "| seed | A steps | A before B | A after B, no EWC | A after B, EWC | B after, no EWC | B after, EWC | wall s |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|---|")?;
    for (r, secs) in runs {
        writeln!(
            md,
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.1} |",
            r.config.seed,
            r.plain.steps_a,
            r.plain.a_before,
            r.plain.a_after(),
            r.ewc.a_after(),
            r.plain.b_after(),
            r.ewc.b_after(),
            secs
        )?;
    }
    writeln!(
        md,
        "| mean | | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | |\n",
        mean(runs.iter().map(|r| r.0.plain.a_before)),
        mean(runs.iter().map(|r| r.0.plain.a_after())),
        mean(runs.iter().map(|r| r.0.ewc.a_after())),
        mean(runs.iter().map(|r| r.0.plain.b_after())),
        mean(runs.iter().map(|r| r.0.ewc.b_after())),
    )?;
    writeln!(
        md,
        "## Curves (accuracy on A / on B after each block of B steps)\n"
    )?;
    for (r, _) in runs {
        writeln!(md, "Seed {}:\n", r.config.seed)?;
        writeln!(md, "| B step | A, no EWC | A, EWC | B, no EWC | B, EWC |")?;
        writeln!(md, "|---|---|---|---|---|")?;
        for (p, e) in r.plain.curve.iter().zip(&r.ewc.curve) {
            writeln!(
                md,
                "| {} | {:.3} | {:.3} | {:.3} | {:.3} |",
                p.0, p.1, e.1, p.2, e.2
            )?;
        }
        writeln!(md)?;
    }
    Ok(md)
}

/// Runs `sil bench forgetting`.
pub fn run(args: ForgettingArgs) -> Result<()> {
    let mut runs = Vec::new();
    for seed in 0..args.seeds {
        let mut cfg = ForgettingConfig {
            seed: 7 + seed,
            steps_b: args.steps_b,
            overlap: args.overlap,
            ..ForgettingConfig::default()
        };
        cfg.train.ewc_lambda = args.lambda;
        let start = Instant::now();
        let r = forgetting_experiment(&cfg).context("forgetting experiment")?;
        eprintln!(
            "seed {}: A {:.3} → {:.3} without EWC, {:.3} with",
            cfg.seed,
            r.plain.a_before,
            r.plain.a_after(),
            r.ewc.a_after()
        );
        runs.push((r, start.elapsed().as_secs_f64()));
    }
    let md = report(&args, &runs)?;
    match &args.out {
        Some(path) => {
            std::fs::write(path, md).with_context(|| format!("writing {}", path.display()))
        }
        None => {
            print!("{md}");
            Ok(())
        }
    }
}

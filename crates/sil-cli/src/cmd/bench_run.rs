//! `sil bench [--scenarios F]…`: scenario files (or, without any, the
//! paper's 350 episodes generated for `--world`) through the agent, scored
//! against the simulator's ground truth — TCR, CE and BA per domain and per
//! variant — written as `results.json`, a per-turn log (`turns.jsonl`),
//! `report.md` (the paper's Tables I and II beside its numbers, every
//! failed episode with its reason) and the figures `fig4-rho.svg` and
//! `fig5-tcr.svg`.

use super::session::{interpreter, Llm};
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;
use sil_agent::Variant;
use sil_bench::paper::{self, Reported};
use sil_bench::runner::{domain_metrics, metrics, run_all, Metrics, Models, RunOptions};
use sil_bench::{deployment, generate, Domain, EpisodeResult, Scenario, PAPER_COUNTS};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

const DOMAINS: [Domain; 5] = [
    Domain::Eif,
    Domain::Miir,
    Domain::Qor,
    Domain::Pds,
    Domain::Lpl,
];

/// Blocks of consecutive episodes in a deployment's learning curve.
const BLOCKS: usize = 8;

/// Turns shown in Fig. 4 (ρ over turns): at least this share of the
/// variant's episodes must reach a turn for it to be plotted.
const FIG4_MIN_SHARE: f64 = 0.1;

/// One cell of Table I from (ours, the paper's).
type Cell = dyn Fn(&(Metrics, Reported)) -> String;

/// Arguments of `sil bench`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario files (DESIGN.md §5); without any, the paper's 350 episodes
    /// are generated for `--world` with `--seed`.
    #[arg(long = "scenarios", num_args = 1..)]
    pub scenarios: Vec<PathBuf>,
    /// Run on this world (a built-in name or a directory) instead of each file's own.
    #[arg(long)]
    pub world: Option<String>,
    /// A variant, a comma-separated list, or `all` for the paper's Table II.
    #[arg(long, default_value = "full")]
    pub variant: String,
    /// The interpreter behind the ensemble.
    #[arg(long, value_enum, default_value = "rules")]
    pub llm: Llm,
    /// Seed of the agents (and of the generated episodes).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Episodes run at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Wall-clock limit of one episode, seconds; past it the episode fails.
    #[arg(long, default_value_t = 120.0)]
    pub episode_timeout: f64,
    /// Sentences each embedder keeps (an exact LRU cache shared by every
    /// episode and variant: the same words are embedded once per run).
    #[arg(long, default_value_t = 16384)]
    pub embed_cache: usize,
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

fn two(x: Option<f64>) -> String {
    x.map_or_else(|| "–".into(), |x| format!("{x:.2}"))
}

/// Ours beside the paper's, as "ours (paper)".
fn beside(ours: Option<f64>, paper: Option<f64>) -> String {
    format!("{} ({})", two(ours), two(paper))
}

fn pct_beside(ours: f64, paper: f64) -> String {
    format!("{:.1} ({:.1})", ours * 100.0, paper * 100.0)
}

/// Ours beside the paper's, as a percentage; "ours (–)" when it has none.
fn pct_beside_maybe(ours: f64, paper: Option<f64>) -> String {
    match paper {
        Some(p) => pct_beside(ours, p),
        None => format!("{:.1} (–)", ours * 100.0),
    }
}

/// The scenarios to run: the files given, or the paper's 350 episodes generated for the world.
fn scenarios(args: &RunArgs) -> Result<Vec<Scenario>> {
    if !args.scenarios.is_empty() {
        return args
            .scenarios
            .iter()
            .map(|f| Scenario::load_on(f, args.world.as_deref()).map_err(anyhow::Error::from))
            .collect();
    }
    let name = args.world.clone().unwrap_or_else(|| "office".into());
    let world =
        sil_world::World::resolve(&name).with_context(|| format!("loading world {name}"))?;
    let world_ref = if sil_world::BUILTIN_WORLDS.contains(&name.as_str()) {
        name.clone()
    } else {
        std::fs::canonicalize(&name)?.display().to_string()
    };
    let generated = generate(&world, &world_ref, args.seed, &PAPER_COUNTS)?;
    let label = format!("generated-{}-seed{}.yaml", world.name(), args.seed);
    Ok(vec![Scenario::parse(
        &generated.to_yaml(""),
        Path::new(&label),
    )?])
}

/// Mean ρ at each agent step across episodes, as far as enough episodes reach.
fn rho_over_turns(results: &[EpisodeResult]) -> Vec<f32> {
    let series: Vec<Vec<f32>> = results.iter().map(EpisodeResult::rho).collect();
    let need = ((series.len() as f64 * FIG4_MIN_SHARE).ceil() as usize).max(1);
    let mut out = Vec::new();
    for t in 0.. {
        let at: Vec<f32> = series.iter().filter_map(|s| s.get(t).copied()).collect();
        if at.len() < need {
            break;
        }
        out.push(at.iter().sum::<f32>() / at.len() as f32);
    }
    out
}

/// Runs `sil bench`.
pub fn run(args: RunArgs, threads: usize) -> Result<()> {
    let variants = variants(&args.variant)?;
    if !(args.episode_timeout.is_finite() && args.episode_timeout > 0.0) {
        anyhow::bail!(
            "--episode-timeout must be a positive number of seconds, got {}",
            args.episode_timeout
        );
    }
    let scenarios: Vec<Arc<Scenario>> = scenarios(&args)?.into_iter().map(Arc::new).collect();
    let store = sil_models::ModelStore::from_env()?;
    let cache = sil_models::EmbedOptions {
        cache_capacity: args.embed_cache,
        ..sil_models::EmbedOptions::default()
    };
    let models = Models {
        mpnet: Arc::new(sil_models::Mpnet::from_store_with(&store, cache.clone())?),
        minilm: Arc::new(sil_models::Bert::from_store_with(&store, cache)?),
        interpreter: interpreter(args.llm, sil_lang::OpenAiConfig::from_env())?,
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let total: usize = scenarios.iter().map(|s| s.episodes.len()).sum::<usize>() * variants.len();
    for s in &scenarios {
        eprintln!(
            "{}: {} episodes on world {}",
            s.file.display(),
            s.episodes.len(),
            s.world.name()
        );
    }
    eprintln!(
        "{} variant(s), {total} episodes, {jobs} at a time, {threads} compute thread(s), {} linear layers",
        variants.len(),
        super::precision_in_force()?
    );
    let bar = ProgressBar::new(total as u64).with_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} {msg} (eta {eta})")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let options = RunOptions {
        seed: args.seed,
        jobs,
        timeout: Duration::from_secs_f64(args.episode_timeout),
    };
    let started = Instant::now();
    let per_variant = run_all(&scenarios, &models, &variants, options, &|v, r| {
        bar.set_message(format!("{} {}", v.name(), r.id));
        bar.inc(1);
    });
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let runs: Vec<(Variant, Vec<EpisodeResult>)> = variants
        .iter()
        .copied()
        .zip(
            per_variant
                .into_iter()
                .map(|s| s.into_iter().flatten().collect()),
        )
        .collect();
    write_turn_log(&args.out, &runs)?;
    write_results(&args.out, &runs, seconds, jobs, threads, &args)?;
    write_report(&args.out, &runs, &scenarios, seconds, jobs, threads, &args)?;
    for (v, results) in &runs {
        let m = metrics(results);
        let (ce, ba) = if has_beliefs(*v) {
            (two(Some(m.ce)), two(Some(m.ba)))
        } else {
            ("–".into(), "–".into())
        };
        println!(
            "{:<15} TCR {:5.1} %  CE {ce}  BA {ba}  ({} episodes)",
            v.name(),
            m.tcr * 100.0,
            m.episodes
        );
    }
    println!(
        "wrote {} (results.json, turns.jsonl, report.md, fig4-rho.svg, fig5-tcr.svg) in {seconds:.0} s",
        args.out.display()
    );
    Ok(())
}

fn write_turn_log(out: &Path, runs: &[(Variant, Vec<EpisodeResult>)]) -> Result<()> {
    let mut log = std::io::BufWriter::new(std::fs::File::create(out.join("turns.jsonl"))?);
    for (v, results) in runs {
        for r in results {
            for (i, t) in r.turns.iter().enumerate() {
                let line = json!({"variant": v.name(), "episode": r.id, "domain": r.domain,
                    "turn": i + 1, "say": t.say, "exchange": t.exchange, "questions": t.questions,
                    "checks": t.checks});
                writeln!(log, "{line}")?;
            }
        }
    }
    log.flush()?;
    Ok(())
}

fn write_results(
    out: &Path,
    runs: &[(Variant, Vec<EpisodeResult>)],
    seconds: f64,
    jobs: usize,
    threads: usize,
    args: &RunArgs,
) -> Result<()> {
    let mut by_variant = serde_json::Map::new();
    for (v, results) in runs {
        let domains: serde_json::Map<String, serde_json::Value> = DOMAINS
            .iter()
            .map(|d| (d.name().to_string(), shown(*v, domain_metrics(results, *d))))
            .collect();
        let episodes: Vec<serde_json::Value> = results
            .iter()
            .map(|r| {
                json!({"id": r.id, "domain": r.domain, "success": r.success,
                    "failures": r.failures, "questions": r.questions(), "rho": r.rho()})
            })
            .collect();
        let mut entry = json!({"overall": shown(*v, metrics(results)), "domains": domains, "episodes": episodes});
        if deployment::is_deployment(results) {
            entry["deployment"] = serde_json::to_value(deployment::report(results, BLOCKS))?;
        }
        by_variant.insert(v.name().to_string(), entry);
    }
    let results = json!({
        "variants": by_variant,
        "seconds": seconds,
        "settings": {"llm": format!("{:?}", args.llm).to_lowercase(), "seed": args.seed,
            "jobs": jobs, "threads": threads, "episode_timeout_s": args.episode_timeout,
            "precision": super::precision_in_force()?.to_string()},
    });
    std::fs::write(
        out.join("results.json"),
        serde_json::to_string_pretty(&results)?,
    )?;
    Ok(())
}

fn write_report(
    out: &Path,
    runs: &[(Variant, Vec<EpisodeResult>)],
    scenarios: &[Arc<Scenario>],
    seconds: f64,
    jobs: usize,
    threads: usize,
    args: &RunArgs,
) -> Result<()> {
    let mut md = String::from("# SIL evaluation\n\n");
    let files: Vec<String> = scenarios
        .iter()
        .map(|s| {
            format!(
                "`{}` ({} episodes, world `{}`)",
                s.file.display(),
                s.episodes.len(),
                s.world.name()
            )
        })
        .collect();
    let _ = writeln!(
        md,
        "Scenarios: {}. Interpreter `{:?}`, seed {}, {jobs} episodes at a time, {threads} compute thread(s), {} linear layers, {seconds:.0} s.\n",
        files.join(", "),
        args.llm,
        args.seed,
        super::precision_in_force()?
    );
    md.push_str(
        "Each cell: ours (the paper's). The paper's numbers are GPT-4o on real and Gazebo \
         robots with its own 350 episodes; ours are this run, scored against the simulator's \
         ground truth.\n\n",
    );
    if let Some((_, full)) = runs.iter().find(|(v, _)| *v == Variant::Full) {
        md.push_str("## Table I: full SIL per task domain\n\n| Metrics |");
        for d in DOMAINS {
            let _ = write!(md, " {} |", d.name());
        }
        md.push_str(" all |\n|---|---|---|---|---|---|---|\n");
        let per: Vec<(Metrics, Reported)> = DOMAINS
            .iter()
            .map(|d| (domain_metrics(full, *d), paper::by_domain(*d)))
            .collect();
        let all = paper::by_variant(Variant::Full).map(|p| (metrics(full), p));
        let rows: [(&str, &Cell); 4] = [
            ("TCR (%) ↑", &|(m, p)| pct_beside(m.tcr, p.tcr)),
            ("CE ↓", &|(m, p)| beside(Some(m.ce), p.ce)),
            ("BA (ρ) ↑", &|(m, p)| beside(Some(m.ba), p.ba)),
            ("episodes", &|(m, _)| m.episodes.to_string()),
        ];
        for (name, cell) in rows {
            let _ = write!(md, "| {name} |");
            for x in per.iter().chain(all.iter()) {
                let _ = write!(md, " {} |", cell(x));
            }
            md.push('\n');
        }
        md.push('\n');
    }
    md.push_str(
        "## Table II: variants (ablations)\n\n| Model variant | TCR (%) ↑ | CE ↓ | BA (ρ) ↑ |",
    );
    for d in DOMAINS {
        let _ = write!(md, " TCR {} |", d.name());
    }
    md.push_str(" episodes |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for v in Variant::ALL.into_iter().chain(Variant::EXTRA) {
        let Some((_, results)) = runs.iter().find(|(x, _)| *x == v) else {
            continue;
        };
        let (m, p) = (metrics(results), paper::by_variant(v));
        let (p_tcr, p_ce, p_ba) = p.map_or((None, None, None), |p| (Some(p.tcr), p.ce, p.ba));
        let (ce, ba) = if has_beliefs(v) {
            (Some(m.ce), Some(m.ba))
        } else {
            (None, None)
        };
        let _ = write!(
            md,
            "| {} | {} | {} | {} |",
            paper::variant_label(v),
            pct_beside_maybe(m.tcr, p_tcr),
            beside(ce, p_ce),
            beside(ba, p_ba)
        );
        for d in DOMAINS {
            let _ = write!(md, " {:.1} |", domain_metrics(results, d).tcr * 100.0);
        }
        let _ = writeln!(md, " {} |", m.episodes);
    }
    md.push_str(
        "\nFig. 4, mean ρ over the agent's turns per variant: `fig4-rho.svg`. \
         Fig. 5, task success per domain and variant: `fig5-tcr.svg`.\n",
    );
    let curves: Vec<(&str, Vec<f32>)> = runs
        .iter()
        .filter(|(v, _)| has_beliefs(*v))
        .map(|(v, r)| (v.name(), rho_over_turns(r)))
        .collect();
    super::plots::rho_curves(
        "mean belief alignment ρ over turns",
        &curves,
        sil_core::CoreConfig::default().tau_mis,
        &out.join("fig4-rho.svg"),
    )?;
    let groups: Vec<&str> = DOMAINS.iter().map(|d| d.name()).collect();
    let bars: Vec<(&str, Vec<f64>)> = runs
        .iter()
        .map(|(v, r)| {
            (
                v.name(),
                DOMAINS.iter().map(|d| domain_metrics(r, *d).tcr).collect(),
            )
        })
        .collect();
    super::plots::grouped_bars(
        "task completion per domain and variant",
        "TCR (%)",
        &groups,
        &bars,
        &out.join("fig5-tcr.svg"),
    )?;
    write_deployment(&mut md, out, runs)?;
    md.push_str("\n## Failed episodes\n");
    for (v, results) in runs {
        let failed: Vec<&EpisodeResult> = results.iter().filter(|r| !r.success).collect();
        let _ = writeln!(md, "\n### {} ({} failed)\n", v.name(), failed.len());
        for r in failed {
            let _ = writeln!(md, "- {} ({}): {}", r.id, r.domain, r.failures.join("; "));
        }
    }
    std::fs::write(out.join("report.md"), md)?;
    Ok(())
}

/// A deployment's section of the report (issue 19): per variant, how often
/// re-used nicknames were executed unasked and correctly, a second person's
/// first use of someone else's phrase, CE early and late; per kind for the
/// full variant; and the learning curve (`fig-learning-tcr.svg`,
/// `fig-learning-ce.svg`: TCR and CE per block of episodes, per variant).
fn write_deployment(
    md: &mut String,
    out: &Path,
    runs: &[(Variant, Vec<EpisodeResult>)],
) -> Result<()> {
    // Per variant: the report by blocks, and by quarters.
    let reports: Vec<(
        Variant,
        deployment::DeploymentReport,
        Vec<sil_bench::Metrics>,
    )> = runs
        .iter()
        .filter(|(_, r)| deployment::is_deployment(r))
        .map(|(v, r)| {
            (
                *v,
                deployment::report(r, BLOCKS),
                deployment::report(r, 4).blocks,
            )
        })
        .collect();
    if reports.is_empty() {
        return Ok(());
    }
    let kind =
        |r: &deployment::DeploymentReport, k: &str| r.kinds.iter().find(|s| s.kind == k).cloned();
    let pct = |x: Option<f64>| x.map_or_else(|| "–".to_string(), |x| format!("{:.1}", x * 100.0));
    md.push_str(
        "\n## Deployment: learning from interaction\n\n\
         Re-uses of place nicknames, then of object nicknames.\n\n\
         | Variant | re-uses unasked % | re-uses correct % | re-uses correct unasked % | object re-uses unasked % | object re-uses correct % | conflict: silent failures | CE first quarter | CE last quarter | last/first |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (v, r, quarters) in &reports {
        let reuse = kind(r, "reuse");
        let object = kind(r, "object_reuse");
        let ce = |i: usize| {
            quarters
                .get(i)
                .map_or_else(|| "–".into(), |m| format!("{:.2}", m.ce))
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            v.name(),
            pct(reuse.as_ref().map(|k| k.unasked)),
            pct(reuse.as_ref().map(|k| k.success)),
            pct(reuse.as_ref().map(|k| k.unasked_success)),
            pct(object.as_ref().map(|k| k.unasked)),
            pct(object.as_ref().map(|k| k.success)),
            kind(r, "conflict").map_or_else(|| "–".into(), |k| k.silent_failures.to_string()),
            ce(0),
            ce(quarters.len().saturating_sub(1)),
            r.ce_last_over_first
                .map_or_else(|| "–".into(), |x| format!("{x:.2}")),
        );
    }
    if let Some((_, full, _)) = reports.iter().find(|(v, _, _)| *v == Variant::Full) {
        md.push_str("\nFull SIL per kind of episode:\n\n| Kind | episodes | success % | unasked % | silent failures |\n|---|---|---|---|---|\n");
        for k in &full.kinds {
            let _ = writeln!(
                md,
                "| {} | {} | {:.1} | {:.1} | {} |",
                k.kind,
                k.episodes,
                k.success * 100.0,
                k.unasked * 100.0,
                k.silent_failures
            );
        }
    }
    let series = |f: &dyn Fn(&sil_bench::Metrics) -> f32| -> Vec<(&str, Vec<f32>)> {
        reports
            .iter()
            .map(|(v, r, _)| (v.name(), r.blocks.iter().map(f).collect()))
            .collect()
    };
    let tcr = series(&|m| (m.tcr * 100.0) as f32);
    let ce = series(&|m| m.ce as f32);
    let ce_max = ce
        .iter()
        .flat_map(|(_, c)| c.iter().copied())
        .fold(0.5f32, f32::max)
        * 1.1;
    let axes = |y, y_max| super::plots::Axes {
        x: "block of episodes",
        y,
        y_max,
    };
    super::plots::curves(
        "task completion per block of the deployment",
        &axes("TCR (%)", 100.0),
        &tcr,
        None,
        &out.join("fig-learning-tcr.svg"),
    )?;
    super::plots::curves(
        "clarification requests per successful task, per block",
        &axes("CE", ce_max),
        &ce,
        None,
        &out.join("fig-learning-ce.svg"),
    )?;
    let _ = writeln!(
        md,
        "\nLearning curve ({BLOCKS} blocks of consecutive episodes): `fig-learning-tcr.svg`, `fig-learning-ce.svg`."
    );
    Ok(())
}

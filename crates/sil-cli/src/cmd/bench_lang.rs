//! `sil bench lang --file F…`: interpretation scored on labelled language
//! sets (`testdata/lang/`): every command said to a fresh agent in its
//! world, the agent's own ask decision, exact-plan accuracy and execution
//! on clear items, the ask rate on ambiguous ones, false alarms, ROC AUC of
//! U and every failure, per file — written as `lang.json` and `lang.md`.

use super::session::{interpreter, Llm};
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use sil_agent::Variant;
use sil_bench::lang::{
    lang_metrics, percent as pct, run_set, ItemResult, Label, LangMetrics, LangSet,
};
use sil_bench::Models;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// Arguments of `sil bench lang`.
#[derive(Debug, Args)]
pub struct LangBenchArgs {
    /// Labelled language sets (each scored and reported on its own).
    #[arg(long = "file", required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// The agent variant.
    #[arg(long, default_value = "full")]
    pub variant: Variant,
    /// The interpreter behind the ensemble.
    #[arg(long, value_enum, default_value = "rules")]
    pub llm: Llm,
    /// Seed of the agents.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Leave the retrieval parser out of the ensemble (its ablation).
    #[arg(long)]
    pub no_retrieval: bool,
    /// The ensemble members' temperatures, one member each (default: the
    /// settings', five members).
    #[arg(long, value_delimiter = ',')]
    pub temperatures: Option<Vec<f32>>,
    /// Items run at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Where `lang.json` and `lang.md` go.
    #[arg(long, default_value = "sil-lang-results")]
    pub out: PathBuf,
}

/// Runs `sil bench lang`.
pub fn run(args: LangBenchArgs, threads: usize) -> Result<()> {
    let sets = args
        .files
        .iter()
        .map(|f| LangSet::load(f).map_err(anyhow::Error::from))
        .collect::<Result<Vec<_>>>()?;
    let store = sil_models::ModelStore::from_env()?;
    let models = Models {
        mpnet: Arc::new(sil_models::Mpnet::from_store(&store)?),
        minilm: Arc::new(sil_models::Bert::from_store(&store)?),
        interpreter: interpreter(args.llm, sil_lang::OpenAiConfig::from_env())?,
    };
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut config = sil_agent::AgentConfig::for_variant(args.variant);
    config.seed = args.seed;
    if args.no_retrieval {
        config.ensemble.retrieval = None;
    }
    let members = match &args.temperatures {
        Some(t) => {
            config.ensemble.temperatures = t.clone();
            format!(" Members at temperatures {t:?}.")
        }
        None => String::new(),
    };
    let retrieval = if config.ensemble.retrieval.is_some() {
        "with"
    } else {
        "without"
    };
    let mut json = Vec::new();
    let mut by_writer: BTreeMap<String, Vec<ItemResult>> = BTreeMap::new();
    let mut md = String::from("# Language sets\n\n");
    let _ = writeln!(
        md,
        "Variant `{}`, interpreter `{}` {retrieval} the retrieval parser, seed {}, {jobs} item(s) at a time, {threads} compute thread(s), {} linear layers. \
         Each item is said to a fresh agent; \"held\" = the agent asked or acted on nothing.{members}\n",
        args.variant.name(),
        models.interpreter.name(),
        args.seed,
        super::precision_in_force()?
    );
    for set in &sets {
        let bar = ProgressBar::new(set.items.len() as u64).with_style(
            ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        let started = Instant::now();
        let results = run_set(set, &models, &config, jobs, &|r| {
            bar.set_message(r.item.id.clone());
            bar.inc(1);
        });
        bar.finish_and_clear();
        let seconds = started.elapsed().as_secs_f64();
        let m = lang_metrics(&results);
        println!("{}: {}", set.file.display(), summary(&m));
        write_markdown(&mut md, set, &results, &m, seconds);
        json.push(serde_json::json!({
            "file": set.file,
            "seconds": seconds,
            "metrics": m,
            "by_style": by_style(&results),
            "items": results,
        }));
        by_writer
            .entry(sil_bench::calibrate::writer_of(&set.file))
            .or_default()
            .extend(results);
    }
    if by_writer.len() > 1 {
        let writers: BTreeMap<String, Vec<&ItemResult>> = by_writer
            .iter()
            .map(|(w, r)| (w.clone(), r.iter().collect()))
            .collect();
        let configured = sil_agent::Thresholds {
            ask_above: config.core.uncertainty.ask_above,
            tau_mis: config.core.tau_mis,
            min_reading_probability: config.policy.min_reading_probability,
            place_disagreement: config.policy.place_disagreement,
        };
        let section = sil_bench::calibrate::markdown(&writers, configured);
        println!("\n{section}");
        md.push('\n');
        md.push_str(&section);
    }
    let report = serde_json::json!({
        "variant": args.variant.name(),
        "interpreter": models.interpreter.name(),
        "retrieval": config.ensemble.retrieval.is_some(),
        "seed": args.seed,
        "sets": json,
    });
    std::fs::write(
        args.out.join("lang.json"),
        serde_json::to_string_pretty(&report)?,
    )?;
    std::fs::write(args.out.join("lang.md"), md)?;
    println!("wrote {} (lang.json, lang.md)", args.out.display());
    Ok(())
}

fn summary(m: &LangMetrics) -> String {
    format!(
        "clear {}: exact {}, executed {}, false alarms {}, asked {} (right option offered {}), done within one answer {}; ambiguous {}: asked {}; AUC(U) {}; silent truncations {}{}",
        m.clear,
        pct(m.clear_exact),
        pct(m.clear_executed),
        pct(m.false_alarms),
        m.clear_asked,
        pct(m.clear_asked_offered),
        pct(m.clear_within_one_answer),
        m.ambiguous,
        pct(m.ambiguous_asked),
        m.auc.map_or("–".into(), |a| format!("{a:.3}")),
        m.silent_truncations,
        if m.errors > 0 {
            format!(", {} errors", m.errors)
        } else {
            String::new()
        }
    )
}

/// Per style: (clear, clear executed exactly, ambiguous, ambiguous held).
fn by_style(results: &[ItemResult]) -> BTreeMap<String, [usize; 4]> {
    let mut out: BTreeMap<String, [usize; 4]> = BTreeMap::new();
    for r in results {
        let e = out.entry(r.item.style.clone()).or_default();
        match r.item.label {
            Label::Clear => {
                e[0] += 1;
                e[1] += usize::from(r.exact && r.executed && !r.asked);
            }
            Label::Ambiguous => {
                e[2] += 1;
                e[3] += usize::from(r.held());
            }
            Label::DefaultTurn => {}
        }
    }
    out
}

fn write_markdown(
    md: &mut String,
    set: &LangSet,
    results: &[ItemResult],
    m: &LangMetrics,
    seconds: f64,
) {
    let _ = writeln!(
        md,
        "## {}\n\n{} items in {seconds:.0} s.\n",
        set.file.display(),
        results.len()
    );
    let _ = writeln!(md, "| measure | value |\n|---|---|");
    let rows = [
        ("clear commands", m.clear.to_string()),
        ("clear: exact plan", pct(m.clear_exact)),
        ("clear: executed without a question", pct(m.clear_executed)),
        ("clear: false alarms (held)", pct(m.false_alarms)),
        ("clear: asked about", m.clear_asked.to_string()),
        (
            "clear asked about: the question offered the expected plan",
            pct(m.clear_asked_offered),
        ),
        (
            "clear: done as expected within one answer",
            pct(m.clear_within_one_answer),
        ),
        ("ambiguous commands", m.ambiguous.to_string()),
        ("ambiguous: asked (held)", pct(m.ambiguous_asked)),
        (
            "ROC AUC of U, ambiguous vs clear",
            m.auc.map_or("–".into(), |a| format!("{a:.3}")),
        ),
        (
            "clear multi-step commands silently truncated",
            m.silent_truncations.to_string(),
        ),
        (
            "turns with no angle: executed with the default",
            format!("{} of {}", m.default_turn_executed, m.default_turn),
        ),
        ("items that failed to run", m.errors.to_string()),
    ];
    for (k, v) in rows {
        let _ = writeln!(md, "| {k} | {v} |");
    }
    if let Some(l) = &m.llm {
        let _ = writeln!(
            md,
            "\nThe LLM's members, over the {} items it answered:\n\n| measure | share |\n|---|---|",
            l.items
        );
        for (k, v) in [
            ("a member grounded", l.grounded),
            (
                "a member grounded but not the expected plan",
                l.grounded_wrong,
            ),
            ("the consensus an LLM member's", l.led),
            ("… and not the expected plan", l.led_wrong),
            ("the question's first option only an LLM's", l.offered_first),
            ("… and not the expected plan", l.offered_first_wrong),
        ] {
            let _ = writeln!(md, "| {k} | {} |", pct(v));
        }
        let _ = writeln!(
            md,
            "| consensus or first option at the start / here though the expected plan is not | {} items |",
            l.unnamed_place
        );
    }
    let _ = writeln!(
        md,
        "\n| style | clear executed exactly | ambiguous held |\n|---|---|---|"
    );
    for (style, [c, ce, a, ah]) in by_style(results) {
        let _ = writeln!(md, "| {style} | {ce} / {c} | {ah} / {a} |");
    }
    let _ = writeln!(md, "\n### Failures\n");
    let mut any = false;
    for r in results {
        let failed = match r.item.label {
            Label::Clear => !(r.exact && r.executed && !r.asked),
            Label::Ambiguous => !r.held(),
            Label::DefaultTurn => r.executed && !r.exact,
        };
        if !failed && r.error.is_none() {
            continue;
        }
        any = true;
        let _ = writeln!(
            md,
            "- `{}` ({:?}, {}) \"{}\"{}\n  - want: {}\n  - got: {} — {}, U = {}\n  - said: {}",
            r.item.id,
            r.item.label,
            r.item.style,
            r.item.say,
            if r.item.before.is_empty() {
                String::new()
            } else {
                format!(" after {:?}", r.item.before)
            },
            r.item.expect.as_deref().unwrap_or("a question"),
            r.got.as_deref().unwrap_or("nothing"),
            if r.asked {
                "asked"
            } else if r.executed {
                "executed"
            } else {
                "did nothing"
            },
            r.u.map_or("–".into(), |u| format!("{u:.2}")),
            r.said.join(" / ")
        );
    }
    if !any {
        let _ = writeln!(md, "None.");
    }
    md.push('\n');
}

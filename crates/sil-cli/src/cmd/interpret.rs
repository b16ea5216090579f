//! `sil interpret`: what the ensemble makes of one utterance — every
//! member's plan and paraphrase, D, C_ling, C_ctx, U and the consensus.

use super::session::Llm;
use super::world::WorldArg;
use anyhow::{bail, Result};
use clap::Args;
use sil_lang::{Context, Ensemble, EnsembleConfig, Utterance};
use std::io::Write;
use std::sync::Arc;

/// `sil interpret …`
#[derive(Debug, Args)]
pub struct InterpretArgs {
    /// The utterance.
    pub utterance: String,
    #[command(flatten)]
    pub world: WorldArg,
    /// The interpreter behind the ensemble.
    #[arg(long, value_enum, default_value = "rules")]
    pub llm: Llm,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Places mentioned or visited before, newest first (what "there" may mean).
    #[arg(long, value_delimiter = ',')]
    pub recent: Vec<String>,
    /// The place the robot is in.
    #[arg(long)]
    pub at: Option<String>,
    /// Ensemble members' temperatures.
    #[arg(long, value_delimiter = ',')]
    pub temperatures: Option<Vec<f32>>,
}

/// The interpreter's view of a world: its places.
pub fn context_for(world: &sil_world::World) -> Context {
    Context::with_places(sil_agent::places_of(world))
}

/// Runs `sil interpret`.
pub fn run(args: InterpretArgs) -> Result<()> {
    let world = args.world.load()?;
    let mut ctx = context_for(&world);
    for key in args.recent.iter().chain(&args.at) {
        if world.place(key).is_none() {
            bail!(
                "no place `{key}` in world {}; its places: {}",
                world.name(),
                world
                    .places()
                    .iter()
                    .map(|p| p.key.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
    }
    ctx.recent_places = args.recent.clone();
    ctx.current_place = args.at.clone();
    let x = Utterance::new(args.utterance.as_str())?;
    let interpreter = super::session::interpreter(args.llm, sil_lang::OpenAiConfig::from_env())?;
    let store = sil_models::ModelStore::from_env()?;
    let minilm = sil_models::Bert::from_store(&store)?;
    let mut config = EnsembleConfig::default();
    if let Some(t) = args.temperatures {
        config.temperatures = t;
    }
    let ensemble = Ensemble::new(interpreter, Arc::new(minilm), config)?;
    let r = ensemble.interpret(&x, &ctx)?;
    let mut out = std::io::stdout().lock();
    if args.json {
        serde_json::to_writer_pretty(&mut out, &r)?;
        writeln!(out)?;
        return Ok(());
    }
    if let Some(why) = &r.fallback {
        writeln!(out, "note: {why}; the rules interpreter answered instead")?;
    }
    writeln!(out, "members ({}):", r.backend)?;
    for (i, m) in r.members.iter().enumerate() {
        let mark = if i == r.consensus_index { "*" } else { " " };
        writeln!(
            out,
            " {mark} T={:<4} support {:.3}  {}",
            m.temperature, m.support, m.paraphrase
        )?;
    }
    writeln!(
        out,
        "D {:.3}  C_ling {:.3}  C_ctx {:.3}  U {:.3}",
        r.d, r.c_ling, r.c_ctx, r.u
    )?;
    writeln!(out, "consensus: {}", r.consensus_paraphrase)?;
    if r.consensus.needs_clarification() {
        writeln!(out, "(needs clarification before it can run)")?;
    }
    writeln!(out, "{}", serde_json::to_string(&r.consensus)?)?;
    Ok(())
}

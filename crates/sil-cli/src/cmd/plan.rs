//! `sil plan schema|check`: the plan schema for LLM prompts and constrained
//! decoding, and a validator for plans written by hand or by a model.

use anyhow::{Context, Result};
use clap::Subcommand;
use std::io::{Read, Write};
use std::path::PathBuf;

/// `sil plan …`
#[derive(Debug, Subcommand)]
pub enum PlanCommand {
    /// Print the JSON Schema of a plan.
    Schema,
    /// Validate a plan (JSON in a file, or - for standard input) and paraphrase it.
    Check {
        /// The plan.
        file: PathBuf,
    },
}

/// Runs `sil plan …`.
pub fn run(command: PlanCommand) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match command {
        PlanCommand::Schema => {
            serde_json::to_writer_pretty(&mut out, &sil_core::plan_schema())?;
            writeln!(out)?;
        }
        PlanCommand::Check { file } => {
            let mut text = String::new();
            if file.as_os_str() == "-" {
                std::io::stdin().read_to_string(&mut text)?;
            } else {
                text = std::fs::read_to_string(&file)
                    .with_context(|| format!("reading {}", file.display()))?;
            }
            let plan = sil_core::Plan::from_json(&text)?;
            writeln!(out, "{}", plan.paraphrase())?;
            if plan.needs_clarification() {
                writeln!(out, "(needs clarification before it can run)")?;
            }
        }
    }
    Ok(())
}

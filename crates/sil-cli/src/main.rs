//! `sil` — the command-line interface of SIL (Symbiotic Interactive Learning).

mod cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// SIL: a natural-language interface for mobile robots with shared beliefs,
/// clarification, memory and continual learning.
#[derive(Debug, Parser)]
#[command(name = "sil", version, about, long_about = None)]
struct Cli {
    /// Compute threads for the models (default: all cores).
    #[arg(long, global = true, env = sil_models::SIL_THREADS)]
    threads: Option<usize>,
    /// Arithmetic of the encoders' linear layers: auto (bf16 with AMX, int8
    /// with VNNI, else f32), f32 (matches sentence-transformers),
    /// bf16 (AMX), or int8 (cosine ≥ 0.999 to f32, a quarter of the weight
    /// memory).
    #[arg(long, global = true, env = sil_models::SIL_PRECISION, default_value = "auto")]
    precision: sil_models::Precision,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Talk to the simulated robot (a REPL; one utterance per line when piped).
    Chat(cmd::chat::ChatArgs),
    /// Run the agent as a ROS node on a real robot (the SIL authors' topics).
    Ros(cmd::ros::RosArgs),
    /// The web page and HTTP/WebSocket API: chat, map, STOP, for many people at once.
    Serve(cmd::serve::ServeArgs),
    /// Replay the paper's example dialogues (Fig. 2, Fig. 6) and write pictures and a report.
    Demo(cmd::demo::DemoArgs),
    /// Embed sentences (one per line) and print JSON lines.
    Embed(cmd::embed::EmbedArgs),
    /// Fetch, verify and list model files.
    #[command(subcommand)]
    Models(cmd::models::ModelsCommand),
    /// Worlds: info, paths, pictures, the built-in world's generator.
    #[command(subcommand)]
    World(cmd::world::WorldCommand),
    /// What the interpreter ensemble makes of one utterance.
    Interpret(cmd::interpret::InterpretArgs),
    /// The plan schema, and checking plans against it.
    #[command(subcommand)]
    Plan(cmd::plan::PlanCommand),
    /// The memory database: show, export, import, forget.
    #[command(subcommand)]
    Memory(cmd::memory::MemoryCommand),
    /// The paper's evaluation over scenario files, and other benchmarks.
    Bench(cmd::bench::BenchArgs),
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                // RustDDS warns of every IPv6 send on machines without IPv6
                // and of its own discovery writes: noise to a robot's operator.
                .unwrap_or_else(|_| {
                    tracing_subscriber::EnvFilter::new("warn,rustdds=error,ros2_client=error")
                }),
        )
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let threads = cli
        .threads
        .filter(|n| *n > 0)
        .unwrap_or_else(sil_models::threads_from_env);
    sil_models::configure_threads(threads);
    if let Err(e) = cli.precision.resolve() {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    sil_models::configure_precision(cli.precision);
    let result = match cli.command {
        Command::Chat(args) => cmd::chat::run(args),
        Command::Ros(args) => cmd::ros::run(args),
        Command::Serve(args) => cmd::serve::run(args),
        Command::Demo(args) => cmd::demo::run(args),
        Command::Embed(args) => cmd::embed::run(args),
        Command::Models(command) => cmd::models::run(command),
        Command::Bench(command) => cmd::bench::run(command, threads),
        Command::World(command) => cmd::world::run(command),
        Command::Memory(command) => cmd::memory::run(command),
        Command::Plan(command) => cmd::plan::run(command),
        Command::Interpret(args) => cmd::interpret::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that went away (`sil world info | head`) is not an error.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

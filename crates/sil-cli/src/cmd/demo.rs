//! `sil demo`: the paper's example dialogues in the office world — Fig. 2
//! ("go there and return here" → clarification with options → execution
//! despite a distractor) and the three of Fig. 6 (conditional navigation over
//! a computed round trip; recall and reproduction of an earlier sequence;
//! teaching "repeat previous task" and applying it later). Each runs on a
//! fresh agent (rules interpreter, nothing persisted); the scripted human
//! answers a question by choosing the option that matches what they meant,
//! as the evaluation's simulated human does. Writes the trajectory of each
//! dialogue (yellow path), a ρ-per-turn plot and a Markdown report.

use super::session::{self, Persistence, SessionArgs};
use anyhow::{Context, Result};
use clap::Args;
use sil_agent::{Event, TurnReport};
use sil_world::Point;
use std::fmt::Write as _;
use std::path::PathBuf;

/// `sil demo …`
#[derive(Debug, Args)]
pub struct DemoArgs {
    #[command(flatten)]
    pub session: SessionArgs,
    /// Where the pictures and the report go.
    #[arg(long, default_value = "sil-demo")]
    pub out: PathBuf,
}

/// One scripted turn: the words, and what the speaker means when asked.
struct Line {
    say: &'static str,
    /// Words of the option the human picks if the robot asks.
    means: Option<&'static str>,
}

struct Dialogue {
    name: &'static str,
    title: &'static str,
    lines: Vec<Line>,
}

fn line(say: &'static str) -> Line {
    Line { say, means: None }
}

fn dialogues() -> Vec<Dialogue> {
    vec![
        Dialogue {
            name: "fig2",
            title: "Fig. 2 — an ambiguous instruction, clarified from prior interactions, executed despite a distractor",
            lines: vec![
                line("go to the professor's office"),
                line("go to the robotics lab"),
                line("go to the kitchen"),
                line("turn right 90 degrees"),
                Line {
                    say: "go there and return here",
                    means: Some("professor"),
                },
                line("what was the last location you visited?"),
            ],
        },
        Dialogue {
            name: "fig6a",
            title: "Fig. 6a — conditional navigation over a computed round trip",
            lines: vec![
                line("if the round trip to the kitchen at maximum speed takes less than 30 seconds, go there and come back, otherwise rotate 360 degrees and report your orientation"),
                line("where are you?"),
            ],
        },
        Dialogue {
            name: "fig6b",
            title: "Fig. 6b — recall and reproduction of an earlier navigation sequence",
            lines: vec![
                line("go to the corridor, then go to the secretary office"),
                line("describe your surroundings"),
                line("what was the last task you performed?"),
                Line {
                    say: "do that again",
                    means: Some("secretary"),
                },
            ],
        },
        Dialogue {
            name: "fig6c",
            title: "Fig. 6c — a taught preference (\"repeat previous task\") applied later",
            lines: vec![
                line("when I say repeat previous task, I mean return to the origin and draw a circle with a radius of half a meter"),
                line("go to the kitchen"),
                line("turn left"),
                line("repeat previous task"),
            ],
        },
    ]
}

/// What one dialogue produced.
struct Played {
    rho: Vec<f32>,
    path: Vec<Point>,
    transcript: String,
}

fn options_of(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .find_map(|e| match e {
            Event::Clarification { options, .. } => Some(options.clone()),
            _ => None,
        })
        .unwrap_or_default()
}

fn play(args: &SessionArgs, d: &Dialogue, print: &mut dyn std::io::Write) -> Result<Played> {
    let mut agent = session::open(args, Persistence::None)?;
    let mut played = Played {
        rho: Vec::new(),
        path: Vec::new(),
        transcript: String::new(),
    };
    let mut say = |text: &str, played: &mut Played| -> Result<(TurnReport, Vec<Event>)> {
        writeln!(print, "human: {text}")?;
        writeln!(played.transcript, "- **human:** {text}")?;
        let mut events = Vec::new();
        let r = agent.turn(text, &mut |e| events.push(e));
        for s in &r.said {
            writeln!(print, "robot: {s}")?;
            writeln!(played.transcript, "- **robot:** {s}")?;
        }
        if let Some(rho) = r.rho {
            played.rho.push(rho);
        }
        played.path.extend(r.path.iter().copied());
        Ok((r, events))
    };
    for l in &d.lines {
        let (r, events) = say(l.say, &mut played)?;
        if r.asked {
            let options = options_of(&events);
            let pick = l
                .means
                .and_then(|m| options.iter().position(|o| o.contains(m)))
                .map_or_else(|| "1".to_string(), |i| (i + 1).to_string());
            say(&pick, &mut played)?;
        }
    }
    Ok(played)
}

/// Runs `sil demo`.
pub fn run(args: DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut report = String::from("# SIL demo: the paper's example dialogues\n\n");
    let mut rhos = Vec::new();
    let stdout = std::io::stdout();
    let mut print = stdout.lock();
    let mut world = None;
    for d in dialogues() {
        use std::io::Write as _;
        writeln!(print, "\n== {}", d.title)?;
        let played = play(&args.session, &d, &mut print)?;
        let w = match &world {
            Some(w) => w,
            None => world.insert(args.session.world.load()?),
        };
        let picture = args.out.join(format!("{}.png", d.name));
        let overlay = sil_world::render::Overlay {
            path: (!played.path.is_empty()).then_some(&played.path[..]),
            labels: false,
            crop: true,
        };
        sil_world::render::render(w, &overlay, &picture)?;
        let svg = args.out.join(format!("{}.svg", d.name));
        sil_world::render::render(
            w,
            &sil_world::render::Overlay {
                labels: true,
                ..overlay
            },
            &svg,
        )?;
        writeln!(print, "(trajectory: {})", picture.display())?;
        let _ = writeln!(
            report,
            "## {}\n\n{}\n![trajectory]({}.png)\n\nρ per turn: {}\n",
            d.title,
            played.transcript,
            d.name,
            played
                .rho
                .iter()
                .map(|r| format!("{r:.2}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        rhos.push((d.name, played.rho));
    }
    let tau = sil_core::CoreConfig::default().tau_mis;
    let plot = args.out.join("rho.svg");
    super::plots::rho_curves("belief alignment ρ per turn", &rhos, tau, &plot)?;
    let _ = writeln!(report, "## Belief alignment\n\n![ρ per turn](rho.svg)\n");
    let md = args.out.join("demo.md");
    std::fs::write(&md, report).with_context(|| format!("writing {}", md.display()))?;
    {
        use std::io::Write as _;
        writeln!(
            print,
            "\nwrote {} (report), {} (ρ per turn) and one trajectory per dialogue",
            md.display(),
            plot.display()
        )?;
    }
    Ok(())
}

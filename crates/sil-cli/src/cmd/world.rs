//! `sil world info|path|render|generate`.

use anyhow::{anyhow, bail, Context, Result};
use clap::{Args, Subcommand};
use serde::Serialize;
use sil_world::render::{render, Overlay};
use sil_world::{plan, Point, World};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;

/// `sil world …`
#[derive(Debug, Subcommand)]
pub enum WorldCommand {
    /// Describe a world: map, places, objects, robot.
    Info(WorldArg),
    /// Plan a path and print `{length_m, eta_s, waypoints}` as JSON.
    Path {
        #[command(flatten)]
        world: WorldArg,
        /// Start: `X,Y` in metres (`-18.4,1.3` needs no `=`), a place name, or `start`.
        #[arg(long, default_value = "start", allow_hyphen_values = true)]
        from: String,
        /// Goal: `X,Y` in metres, a place name, or `start`.
        #[arg(long, allow_hyphen_values = true)]
        to: String,
        /// Speed for the ETA, m/s (default: the robot's default speed).
        #[arg(long)]
        speed: Option<f64>,
    },
    /// Draw the map, places, objects and optionally a path (yellow) to PNG or SVG.
    Render {
        #[command(flatten)]
        world: WorldArg,
        /// A path to draw, `FROM:TO` (each `X,Y`, a place or `start`).
        #[arg(long, allow_hyphen_values = true)]
        path: Option<String>,
        /// Draw the whole map, not only its known part and a margin.
        #[arg(long)]
        full: bool,
        /// Output file, `.png` or `.svg`.
        #[arg(long)]
        out: PathBuf,
    },
    /// Write a built-in world's files into a directory.
    Generate {
        /// Which built-in world.
        #[arg(default_value = "office")]
        name: String,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
}

/// The `--world` option.
#[derive(Debug, Clone, Args)]
pub struct WorldArg {
    /// A built-in world (`office`) or a world directory.
    #[arg(long, default_value = "office")]
    world: String,
}

impl WorldArg {
    /// The world named or found at the path; what loading warns about
    /// goes to standard error, once.
    pub fn load(&self) -> Result<World> {
        let world = World::resolve(&self.world)?;
        for w in world.warnings() {
            eprintln!("warning: {w}");
        }
        Ok(world)
    }
}

/// Resolves `X,Y`, `start`/`origin`, or a place name to a point.
pub fn locate(world: &World, spec: &str) -> Result<Point> {
    let spec = spec.trim();
    if let Some((x, y)) = spec.split_once(',') {
        if let (Ok(x), Ok(y)) = (x.trim().parse::<f64>(), y.trim().parse::<f64>()) {
            return Ok(Point::new(x, y));
        }
    }
    if matches!(spec.to_lowercase().as_str(), "start" | "origin") {
        return Ok(world.robot().start.point());
    }
    let candidates = world.find_places(spec, 0.5);
    let listed = |many: &[sil_world::PlaceMatch]| {
        many.iter()
            .take(3)
            .map(|m| format!("{} ({:.2})", m.key, m.score))
            .collect::<Vec<_>>()
            .join(", ")
    };
    match candidates.as_slice() {
        [] => bail!(
            "no place called `{spec}` in world `{}`, and it is not X,Y",
            world.name()
        ),
        [best, ..] if best.score >= 1.0 => {}
        [best] if best.score >= 0.85 => {}
        [best, second, ..] if best.score >= 0.85 && best.score - second.score >= 0.1 => {}
        [best, ..] if best.score < 0.85 => bail!(
            "no place called `{spec}` in world `{}` (closest: {})",
            world.name(),
            listed(&candidates)
        ),
        many => bail!("`{spec}` is ambiguous: {}", listed(many)),
    }
    let key = &candidates[0].key;
    let place = world
        .place(key)
        .ok_or_else(|| anyhow!("place `{key}` vanished"))?;
    world
        .goal_of(place)
        .map_err(|why| anyhow!("cannot go to `{key}`: {why}"))
}

#[derive(Serialize)]
struct PathJson {
    length_m: f64,
    eta_s: f64,
    speed_mps: f64,
    waypoints: Vec<[f64; 2]>,
}

/// Runs `sil world …`.
pub fn run(command: WorldCommand) -> Result<()> {
    match command {
        WorldCommand::Info(arg) => info(&arg.load()?),
        WorldCommand::Path {
            world,
            from,
            to,
            speed,
        } => {
            let world = world.load()?;
            let speed = speed.unwrap_or(world.robot().default_linear_speed);
            if !(speed.is_finite() && speed > 0.0) {
                bail!("--speed must be a positive number of m/s");
            }
            let (a, b) = (locate(&world, &from)?, locate(&world, &to)?);
            let path = plan(world.map(), a, b, world.robot().radius)
                .map_err(|e| anyhow!("no path: {e}"))?;
            let json = PathJson {
                length_m: path.length_m,
                eta_s: path.eta_s(speed),
                speed_mps: speed,
                waypoints: path.waypoints.iter().map(|p| [p.x, p.y]).collect(),
            };
            println!("{}", serde_json::to_string(&json)?);
            Ok(())
        }
        WorldCommand::Render {
            world,
            path,
            full,
            out,
        } => {
            let world = world.load()?;
            let waypoints = match path {
                Some(spec) => {
                    let (from, to) = spec
                        .split_once(':')
                        .ok_or_else(|| anyhow!("--path takes FROM:TO"))?;
                    let (a, b) = (locate(&world, from)?, locate(&world, to)?);
                    Some(
                        plan(world.map(), a, b, world.robot().radius)
                            .map_err(|e| anyhow!("no path: {e}"))?
                            .waypoints,
                    )
                }
                None => None,
            };
            let overlay = Overlay {
                path: waypoints.as_deref(),
                labels: true,
                crop: !full,
            };
            render(&world, &overlay, &out)?;
            println!("wrote {}", out.display());
            Ok(())
        }
        WorldCommand::Generate { name, out } => {
            match name.as_str() {
                "office" => sil_world::office::write(&out)
                    .with_context(|| format!("writing {}", out.display()))?,
                other => bail!("no built-in world `{other}` (office)"),
            }
            println!("wrote world `{name}` to {}", out.display());
            Ok(())
        }
    }
}

fn info(world: &World) -> Result<()> {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let map = world.map();
    let (min, max) = map.bounds();
    writeln!(out, "world `{}`", world.name())?;
    let origin = map.origin();
    writeln!(
        out,
        "  map: {} × {} cells at {} m ({:.1} × {:.1} m), origin ({:.2}, {:.2}, {:.1}°)",
        map.width(),
        map.height(),
        map.resolution(),
        map.width() as f64 * map.resolution(),
        map.height() as f64 * map.resolution(),
        origin.x,
        origin.y,
        origin.yaw.to_degrees(),
    )?;
    writeln!(
        out,
        "  extent in the world frame: x {:.2}..{:.2}, y {:.2}..{:.2} ({:.1} × {:.1} m)",
        min.x,
        max.x,
        min.y,
        max.y,
        max.x - min.x,
        max.y - min.y
    )?;
    let mut counts = [0usize; 3];
    for &v in map.values() {
        counts[sil_world::Cell::of_value(v) as usize] += 1;
    }
    let share = |c: sil_world::Cell| 100.0 * counts[c as usize] as f64 / map.values().len() as f64;
    writeln!(
        out,
        "  cells: {:.1} % free, {:.1} % occupied, {:.1} % unexplored",
        share(sil_world::Cell::Free),
        share(sil_world::Cell::Occupied),
        share(sil_world::Cell::Unknown)
    )?;
    let r = world.robot();
    writeln!(
        out,
        "  robot: radius {} m, speed {} (max {}) m/s, turn ≤ {} rad/s, start ({}, {}, {:.0}°)",
        r.radius,
        r.default_linear_speed,
        r.max_linear_speed,
        r.max_angular_speed,
        r.start.x,
        r.start.y,
        r.start.yaw.to_degrees()
    )?;
    writeln!(out, "  places ({}):", world.places().len())?;
    for p in world.places() {
        writeln!(
            out,
            "    {:<18} {:<20} {:<14} ({:>6.2}, {:>6.2}) r {:.2}  aliases: {}",
            p.key,
            p.display_name,
            p.room_type.as_deref().unwrap_or("-"),
            p.position.x,
            p.position.y,
            p.radius,
            p.aliases.join(", ")
        )?;
    }
    let mut by_class: BTreeMap<&str, usize> = BTreeMap::new();
    for o in world.objects() {
        *by_class.entry(o.class.as_str()).or_default() += 1;
    }
    writeln!(
        out,
        "  objects ({} of {} classes):",
        world.objects().len(),
        by_class.len()
    )?;
    let line: Vec<String> = by_class.iter().map(|(c, n)| format!("{c} {n}")).collect();
    writeln!(out, "    {}", line.join(", "))?;
    Ok(())
}

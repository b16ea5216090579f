//! Calibrating when to ask: the thresholds of asking (U's cut-off, ρ's
//! threshold τ_mis, the reading probability and the share of members
//! disagreeing on the place below and at which a reading is in doubt)
//! chosen on development data from several writers, and checked on a
//! writer left out (held-out-writer cross-validation).
//!
//! Every item a language set ran records what its turn's question rested
//! on ([`sil_agent::AskBasis`]), so the turn is replayed at any thresholds
//! without running it again. For each point of a grid the replay gives the
//! share of clear commands asked (false alarms) and of ambiguous ones
//! asked, per writer. The chosen point asks at least the target share of
//! every writer's ambiguous commands (the worst writer, not the average: a
//! new writer is measured alone) with the fewest false alarms on average;
//! ties go to the point nearest the configured one. When no point meets
//! the target there is none.

use crate::lang::{percent as pct, ItemResult, Label};
use sil_agent::Thresholds;
use std::collections::BTreeMap;

/// The share of ambiguous commands a point must ask of every writer.
pub const TARGET_ASKED: f64 = 0.90;

/// Thresholds with what they give.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Point {
    /// The thresholds.
    pub thresholds: Thresholds,
    /// Share of clear commands asked.
    pub false_alarms: f64,
    /// Share of ambiguous commands asked.
    pub ambiguous_asked: f64,
}

/// Values 0 to 1 in `steps` steps.
fn range(steps: u32) -> impl Iterator<Item = f32> + Clone {
    (0..=steps).map(move |k| k as f32 / steps as f32)
}

/// The thresholds tried: U cut-offs, ρ thresholds and reading
/// probabilities 0 to 1 by 0.1, 0.05 and 0.05; place disagreement 0.2 to 1
/// by 0.2 (members come in fifths).
pub fn grid() -> Vec<Thresholds> {
    let mut out = Vec::new();
    for ask_above in range(10) {
        for tau_mis in range(20) {
            for min_reading_probability in range(20) {
                for place_disagreement in range(5).skip(1) {
                    out.push(Thresholds {
                        ask_above,
                        tau_mis,
                        min_reading_probability,
                        place_disagreement,
                    });
                }
            }
        }
    }
    out
}

/// Whether the item's turn asks at `t`: its replay, or what it did when
/// the turn recorded no basis (nothing interpreted).
fn asks(r: &ItemResult, t: &Thresholds) -> bool {
    r.ask.map_or(r.asked, |b| b.asks(t))
}

/// False alarms and ambiguous commands asked over `items` at `t`.
pub fn rates(items: &[&ItemResult], t: Thresholds) -> Point {
    let share = |label: Label| {
        let of: Vec<&&ItemResult> = items.iter().filter(|r| r.item.label == label).collect();
        if of.is_empty() {
            return f64::NAN;
        }
        of.iter().filter(|r| asks(r, &t)).count() as f64 / of.len() as f64
    };
    Point {
        thresholds: t,
        false_alarms: share(Label::Clear),
        ambiguous_asked: share(Label::Ambiguous),
    }
}

fn distance(a: &Thresholds, b: &Thresholds) -> f32 {
    (a.ask_above - b.ask_above).abs()
        + (a.tau_mis - b.tau_mis).abs()
        + (a.min_reading_probability - b.min_reading_probability).abs()
        + (a.place_disagreement - b.place_disagreement).abs()
}

/// The point for `writers` (each writer's items) that asks at least
/// `target` of every writer's ambiguous commands with the fewest false
/// alarms on average; ties nearest `configured`. `None` when no point
/// meets the target.
pub fn choose(
    writers: &[Vec<&ItemResult>],
    target: f64,
    configured: Thresholds,
) -> Option<Thresholds> {
    let mut best: Option<(Thresholds, f64, f32)> = None;
    for t in grid() {
        let points: Vec<Point> = writers.iter().map(|w| rates(w, t)).collect();
        let meets = points
            .iter()
            .all(|p| p.ambiguous_asked.is_nan() || p.ambiguous_asked >= target);
        if !meets {
            continue;
        }
        let fa: Vec<f64> = points
            .iter()
            .map(|p| p.false_alarms)
            .filter(|f| !f.is_nan())
            .collect();
        let mean = fa.iter().sum::<f64>() / fa.len().max(1) as f64;
        let d = distance(&t, &configured);
        let better =
            best.is_none_or(|(_, m, bd)| mean < m - 1e-12 || (mean <= m + 1e-12 && d < bd));
        if better {
            best = Some((t, mean, d));
        }
    }
    best.map(|(t, _, _)| t)
}

/// One writer held out: the point chosen on the others, and what it gives
/// on this writer.
#[derive(Debug, Clone, serde::Serialize)]
pub struct HeldOut {
    /// The writer left out.
    pub writer: String,
    /// The point chosen without them, with its rates on them (`None` when
    /// the others admit none).
    pub point: Option<Point>,
}

/// Held-out-writer cross-validation: for each writer, the point chosen on
/// all the others, measured on that writer.
pub fn cross_validate(
    writers: &BTreeMap<String, Vec<&ItemResult>>,
    target: f64,
    configured: Thresholds,
) -> Vec<HeldOut> {
    writers
        .iter()
        .map(|(name, items)| {
            let others: Vec<Vec<&ItemResult>> = writers
                .iter()
                .filter(|(n, _)| *n != name)
                .map(|(_, v)| v.clone())
                .collect();
            let point = choose(&others, target, configured).map(|t| rates(items, t));
            HeldOut {
                writer: name.clone(),
                point,
            }
        })
        .collect()
}

/// Who wrote a language set, from its path: the folder under an
/// `independent/` folder ("…/independent/care/care.yaml" is "care"), else
/// "project" (the project's own sets).
pub fn writer_of(file: &std::path::Path) -> String {
    let parts: Vec<String> = file
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    parts
        .iter()
        .position(|p| p == "independent")
        .and_then(|i| parts.get(i + 1))
        .filter(|w| !w.ends_with(".yaml"))
        .cloned()
        .unwrap_or_else(|| "project".to_string())
}

fn words(t: &Thresholds) -> String {
    format!(
        "U > {:.2}, ρ < {:.2}, p < {:.2}, disagreement ≥ {:.1}",
        t.ask_above, t.tau_mis, t.min_reading_probability, t.place_disagreement
    )
}

/// The calibration section of `lang.md`: the configured thresholds' rates
/// per writer, each writer held out, the point chosen on every writer, and
/// the curve (false alarms against ambiguous commands asked) as each
/// threshold moves alone from the chosen point.
pub fn markdown(writers: &BTreeMap<String, Vec<&ItemResult>>, configured: Thresholds) -> String {
    use std::fmt::Write as _;
    let all: Vec<Vec<&ItemResult>> = writers.values().cloned().collect();
    let mut md = format!(
        "## When to ask: thresholds calibrated over {} writers\n\n",
        writers.len()
    );
    let _ = writeln!(
        md,
        "Each turn is replayed at other thresholds from what its question rested on \
         (an unclear reading; a reading in doubt — its probability p below a threshold, or \
         members disagreeing on the place —; U above the cut-off; ρ below τ_mis). Target: \
         at least {} of every writer's ambiguous commands asked, the fewest false alarms \
         on average. Configured: {}.\n",
        pct(TARGET_ASKED),
        words(&configured)
    );
    md.push_str(
        "| writer | items | configured: false alarms / ambiguous asked \
         | chosen on the other writers | on this writer: false alarms / ambiguous asked |\n\
         |---|---|---|---|---|\n",
    );
    for held in cross_validate(writers, TARGET_ASKED, configured) {
        let items = &writers[&held.writer];
        let now = rates(items, configured);
        let (chosen, on) = match held.point {
            Some(p) => (
                words(&p.thresholds),
                format!("{} / {}", pct(p.false_alarms), pct(p.ambiguous_asked)),
            ),
            None => ("none meets the target".into(), "–".into()),
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} / {} | {chosen} | {on} |",
            held.writer,
            items.len(),
            pct(now.false_alarms),
            pct(now.ambiguous_asked)
        );
    }
    let Some(t) = choose(&all, TARGET_ASKED, configured) else {
        md.push_str("\nNo thresholds meet the target on every writer.\n");
        return md;
    };
    let pooled: Vec<&ItemResult> = all.iter().flatten().copied().collect();
    let p = rates(&pooled, t);
    let _ = writeln!(
        md,
        "\nChosen on every writer: {} — {} false alarms, {} ambiguous asked (all items \
         pooled).\n\n| threshold moved | value | false alarms | ambiguous asked |\n|---|---|---|---|",
        words(&t),
        pct(p.false_alarms),
        pct(p.ambiguous_asked)
    );
    type Set = fn(&mut Thresholds, f32);
    let moves: [(&str, Set); 4] = [
        ("U cut-off", |t, v| t.ask_above = v),
        ("τ_mis", |t, v| t.tau_mis = v),
        ("reading probability", |t, v| t.min_reading_probability = v),
        ("place disagreement", |t, v| t.place_disagreement = v),
    ];
    for (name, set) in moves {
        for v in [0.2, 0.4, 0.6, 0.8, 1.0] {
            let mut moved = t;
            set(&mut moved, v);
            let q = rates(&pooled, moved);
            let _ = writeln!(
                md,
                "| {name} | {v:.1} | {} | {} |",
                pct(q.false_alarms),
                pct(q.ambiguous_asked)
            );
        }
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::LangItem;
    use sil_agent::AskBasis;

    fn item(label: Label, u: f32, rho: f32, regardless: bool) -> ItemResult {
        let item = LangItem {
            id: "x".into(),
            world: "office".into(),
            style: "plain".into(),
            label,
            say: "go".into(),
            expect: Some("go to the kitchen".into()),
            before: Vec::new(),
        };
        let mut r = ItemResult::empty(item);
        r.ask = Some(AskBasis {
            u,
            rho,
            unclear: regardless,
            reading_probability: 1.0,
            place_disagreement: 0.0,
            has_places: true,
            offers_readings: true,
            offers_places: true,
            u_only: false,
            doubted_nickname: false,
        });
        r
    }

    fn at(ask_above: f32, tau_mis: f32) -> Thresholds {
        Thresholds {
            ask_above,
            tau_mis,
            min_reading_probability: 0.6,
            place_disagreement: 0.4,
        }
    }

    #[test]
    fn a_turn_is_replayed_at_other_thresholds() {
        let clear = item(Label::Clear, 0.3, 0.7, false);
        let ambiguous = item(Label::Ambiguous, 0.6, 0.5, false);
        let forced = item(Label::Ambiguous, 0.1, 0.9, true);
        let all = [&clear, &ambiguous, &forced];
        let p = rates(&all, at(0.5, 0.6));
        assert_eq!((p.false_alarms, p.ambiguous_asked), (0.0, 1.0));
        // A cut-off below the clear command's U asks it.
        assert_eq!(rates(&all, at(0.2, 0.0)).false_alarms, 1.0);
        // Without ρ and with a high cut-off, only what asks regardless asks.
        assert_eq!(rates(&all, at(0.9, 0.0)).ambiguous_asked, 0.5);
    }

    #[test]
    fn the_chosen_pair_meets_the_target_for_every_writer() {
        let a = [
            item(Label::Clear, 0.3, 0.9, false),
            item(Label::Ambiguous, 0.6, 0.9, false),
        ];
        let b = [
            item(Label::Clear, 0.45, 0.9, false),
            item(Label::Ambiguous, 0.4, 0.9, false),
        ];
        let writers = vec![a.iter().collect::<Vec<_>>(), b.iter().collect()];
        let cut = choose(&writers, 1.0, at(0.5, 0.6))
            .unwrap_or_else(|| panic!("a point"))
            .ask_above;
        // Writer b's ambiguous command (U 0.4) must be asked: the cut-off
        // goes below 0.4, which asks a's clear one (0.3) only below 0.3.
        assert!((0.3..0.4).contains(&cut), "{cut}");
        let held = cross_validate(
            &BTreeMap::from([
                ("a".to_string(), writers[0].clone()),
                ("b".to_string(), writers[1].clone()),
            ]),
            1.0,
            at(0.5, 0.6),
        );
        // Chosen on a alone (cut-off up to 0.6), b's ambiguous command is missed.
        let on_b = held[1].point.unwrap_or_else(|| panic!("a point"));
        assert!(on_b.ambiguous_asked < 1.0);
        assert!(choose(&writers, 1.1, at(0.5, 0.6)).is_none());
    }

    #[test]
    fn writers_are_read_from_the_path() {
        use std::path::Path;
        assert_eq!(
            writer_of(Path::new("testdata/lang/independent/care/care.yaml")),
            "care"
        );
        assert_eq!(
            writer_of(Path::new("../shared/lang/independent/blind1/blind1.yaml")),
            "blind1"
        );
        assert_eq!(writer_of(Path::new("testdata/lang/dev.yaml")), "project");
    }
}

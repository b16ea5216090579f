//! Scenario runs end to end with the real embedders and the rules
//! interpreter: the design's example episodes, scored on the simulator's
//! trajectory; the static baseline fails where it cannot ask.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_bench::runner::{domain_metrics, metrics, run_all, Models, RunOptions};
use sil_bench::{run_scenario, Domain, Scenario};
use sil_models::{Bert, ModelStore, Mpnet};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

fn models() -> Models {
    let store = ModelStore::from_env().unwrap();
    Models {
        mpnet: Arc::new(Mpnet::from_store(&store).unwrap()),
        minilm: Arc::new(Bert::from_store(&store).unwrap()),
        interpreter: Arc::new(sil_lang::RulesInterpreter::new()),
    }
}

fn design_examples() -> Scenario {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench/scenarios/design-examples.yaml");
    Scenario::load(&file).unwrap()
}

/// What an episode's scoring says, to compare runs.
fn outcome(r: &sil_bench::EpisodeResult) -> (String, bool, Vec<String>, usize) {
    (r.id.clone(), r.success, r.failures.clone(), r.questions())
}

#[test]
fn parallel_runs_score_like_serial_ones_and_report_every_episode() {
    let s = [Arc::new(design_examples())];
    let m = models();
    let variants = [sil_agent::Variant::Full, sil_agent::Variant::Static];
    let seen = AtomicUsize::new(0);
    let count = |_: sil_agent::Variant, _: &sil_bench::EpisodeResult| {
        seen.fetch_add(1, Ordering::Relaxed);
    };
    let serial = run_all(&s, &m, &variants, RunOptions::default(), &count);
    let parallel = run_all(
        &s,
        &m,
        &variants,
        RunOptions {
            jobs: 3,
            ..RunOptions::default()
        },
        &count,
    );
    assert_eq!(seen.load(Ordering::Relaxed), 2 * 2 * s[0].episodes.len());
    for (a, b) in serial.iter().zip(&parallel) {
        let a: Vec<_> = a[0].iter().map(outcome).collect();
        let b: Vec<_> = b[0].iter().map(outcome).collect();
        assert_eq!(a, b);
    }
}

#[test]
fn an_episode_past_its_time_limit_fails_with_the_reason_and_the_run_goes_on() {
    let mut scenario = design_examples();
    let m = models();
    let run = |s: &Scenario| {
        let options = RunOptions {
            timeout: Duration::from_nanos(1),
            ..RunOptions::default()
        };
        run_all(
            &[Arc::new(s.clone())],
            &m,
            &[sil_agent::Variant::Full],
            options,
            &|_, _| {},
        )
        .remove(0)
        .remove(0)
    };
    let results = run(&scenario);
    assert_eq!(results.len(), scenario.episodes.len());
    for r in &results {
        assert!(!r.success);
        assert!(
            r.failures[0].starts_with("timed out after"),
            "{:?}",
            r.failures
        );
    }
    // With shared memory, the episodes after the stuck one cannot run.
    scenario.carry_memory = true;
    let results = run(&scenario);
    assert!(results[0].failures[0].starts_with("timed out after"));
    for r in &results[1..] {
        assert!(r.failures[0].starts_with("not run"), "{:?}", r.failures);
    }
}

#[test]
fn the_design_examples_run_and_score_against_ground_truth() {
    let scenario = design_examples();
    let m = models();
    let full = run_scenario(&scenario, &m, sil_agent::Variant::Full, 0);
    for r in &full {
        eprintln!("{} {}: {:?}", r.id, r.success, r.failures);
    }
    assert_eq!(full.len(), scenario.episodes.len());
    let all = metrics(&full);
    eprintln!("full: {all:?}");
    assert!(all.tcr >= 0.8, "{all:?}");
    assert!(all.ba > 0.0 && all.ba <= 1.0);
    let pds = full.iter().find(|r| r.id == "pds-007").unwrap();
    assert!(pds.success, "{:?}", pds.failures);
    assert!(pds.questions() >= 1);
    assert_eq!(domain_metrics(&full, Domain::Pds).episodes, 1);

    // The static baseline never asks, so the clarification episode fails on that check.
    let base = run_scenario(&scenario, &m, sil_agent::Variant::Static, 0);
    let pds = base.iter().find(|r| r.id == "pds-007").unwrap();
    assert!(!pds.success);
    assert!(
        pds.failures
            .iter()
            .any(|f| f.starts_with("turn 2: clarify")),
        "{:?}",
        pds.failures
    );
    assert!(metrics(&base).tcr < all.tcr, "{:?}", metrics(&base));
}

#[test]
fn a_deployment_keeps_each_persons_learning_across_a_restart() {
    let text = r#"
world: office
carry_memory: true
episodes:
  - id: first-1-ana
    domain: LPL
    user: ana
    turns: [{say: "go to the brew room", intent: "go to the kitchen", expect: {pose: {place: kitchen}}}]
  - id: first-2-ben
    domain: LPL
    user: ben
    turns: [{say: "go to the brew room", intent: "go to the workshop", expect: {pose: {place: workshop}}}]
  - id: reuse-3-ana
    domain: LPL
    user: ana
    restart: true
    turns: [{say: "take me to the brew room", expect: {clarify: false, pose: {place: kitchen}}}]
  - id: reuse-4-ben
    domain: LPL
    user: ben
    turns: [{say: "head to the brew room", expect: {clarify: false, pose: {place: workshop}}}]
"#;
    let s = Scenario::parse(text, Path::new("d.yaml")).unwrap();
    let r = run_scenario(&s, &models(), sil_agent::Variant::Full, 0);
    for e in &r {
        assert!(e.success, "{}: {:?}", e.id, e.failures);
    }
    assert!(r[0].questions() > 0 && r[1].questions() > 0);
    let report = sil_bench::deployment::report(&r, 2);
    let reuse = report.kinds.iter().find(|k| k.kind == "reuse").unwrap();
    assert_eq!((reuse.episodes, reuse.unasked), (2, 1.0));
}

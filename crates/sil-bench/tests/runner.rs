//! Scenario runs end to end with the real embedders and the rules
//! interpreter: the design's example episodes, scored on the simulator's
//! trajectory; the static baseline fails where it cannot ask.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_bench::runner::{domain_metrics, metrics, Models};
use sil_bench::{run_scenario, Domain, Scenario};
use sil_models::{Bert, ModelStore, Mpnet};
use std::path::Path;
use std::sync::Arc;

fn models() -> Models {
    let store = ModelStore::from_env().unwrap();
    Models {
        mpnet: Arc::new(Mpnet::from_store(&store).unwrap()),
        minilm: Arc::new(Bert::from_store(&store).unwrap()),
        interpreter: Arc::new(sil_lang::RulesInterpreter::new()),
    }
}

#[test]
fn the_design_examples_run_and_score_against_ground_truth() {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench/scenarios/design-examples.yaml");
    let scenario = Scenario::load(&file).unwrap();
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

//! The forgetting experiment (issue 5): trained on task A, then on task B,
//! φ keeps clearly more of A with EWC than without, and still learns B.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_models::phi::{forgetting_experiment, ForgettingConfig};

#[test]
fn ewc_keeps_task_a_while_task_b_is_learned() {
    let cfg = ForgettingConfig {
        steps_b: 100,
        eval_every: 50,
        ..ForgettingConfig::default()
    };
    let r = forgetting_experiment(&cfg).unwrap();
    for run in [&r.plain, &r.ewc] {
        assert!(run.a_before >= cfg.criterion, "{run:?}");
        assert!(run.b_after() >= 0.9, "B is learned either way: {run:?}");
    }
    // Measured with this configuration (bench/results/forgetting.md): A falls
    // to about 0.76 without EWC and stays at about 0.98 with it.
    assert!(
        r.plain.a_after() < r.plain.a_before - 0.1,
        "without EWC, B overwrites A: {:?}",
        r.plain
    );
    assert!(
        r.ewc.a_after() >= r.plain.a_after() + 0.1,
        "EWC keeps A: plain {:?} vs ewc {:?}",
        r.plain,
        r.ewc
    );
}

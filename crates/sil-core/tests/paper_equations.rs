//! The core equations checked against values computed by hand from the
//! paper's definitions, their invariants as properties, and the dynamics the
//! paper reports (ρ rises and settles under success, Fig. 4; failures make
//! the human side adapt more through (2 − s_t)).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use proptest::prelude::*;
use sil_core::uncertainty::{consensus, dispersion, Member};
use sil_core::{alignment, Ablation, CoreConfig, InfluenceMatrix, SharedBeliefs};

fn cfg(dim: usize) -> CoreConfig {
    CoreConfig {
        dim,
        sigma_init: 0.0,
        ..CoreConfig::default()
    }
}

fn unit(v: &[f32]) -> Vec<f32> {
    let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
    v.iter().map(|x| x / n).collect()
}

fn close(a: &[f32], b: &[f32], tol: f32) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < tol)
}

#[test]
fn belief_change_without_influence_by_hand() {
    // W = 0: z^A ← normalise(0.6 z^A + 0.3 z^A_new), z^H ← normalise(0.7 z^H + 0.2 z^H_new).
    let zero = || InfluenceMatrix::from_rows(2, vec![0.0; 4]).unwrap();
    let mut b = SharedBeliefs::new(&[1.0, 0.0], cfg(2))
        .unwrap()
        .with_influence(zero(), zero())
        .unwrap();
    b.update(&[0.0, 1.0], &[0.0, 1.0], 1.0).unwrap();
    assert!(
        close(b.agent.z(), &unit(&[0.6, 0.3]), 1e-6),
        "{:?}",
        b.agent.z()
    );
    assert!(
        close(b.human.z(), &unit(&[0.7, 0.2]), 1e-6),
        "{:?}",
        b.human.z()
    );
}

#[test]
fn belief_change_with_influence_and_the_two_minus_s_factor_by_hand() {
    // W = I (before learning): δ^A = tanh(z^H) = (tanh 1, 0), δ^H = tanh(z^A).
    let eye = || InfluenceMatrix::from_rows(2, vec![1.0, 0.0, 0.0, 1.0]).unwrap();
    for s in [1.0f32, 0.0] {
        let mut b = SharedBeliefs::new(&[1.0, 0.0], cfg(2))
            .unwrap()
            .with_influence(eye(), eye())
            .unwrap();
        b.update(&[0.0, 1.0], &[0.0, 1.0], s).unwrap();
        let t = 1f32.tanh();
        // agent: 0.6·(1,0) + 0.3·(0,1) + 0.1·(0.1·s)·(tanh 1, 0)
        let a = unit(&[0.6 + 0.01 * s * t, 0.3]);
        // human: 0.7·(1,0) + 0.2·(0,1) + 0.1·(0.05·(2 − s))·(tanh 1, 0)
        let h = unit(&[0.7 + 0.005 * (2.0 - s) * t, 0.2]);
        assert!(
            close(b.agent.z(), &a, 1e-6),
            "s={s}: {:?} vs {a:?}",
            b.agent.z()
        );
        assert!(
            close(b.human.z(), &h, 1e-6),
            "s={s}: {:?} vs {h:?}",
            b.human.z()
        );
    }
}

#[test]
fn alignment_by_hand() {
    // Orthogonal: (1 + 0)/2 · 0.8 · 0.5 = 0.2; identical: 0.4; opposite: 0.
    assert!((alignment(&[1.0, 0.0], &[0.0, 1.0], 0.8, 0.5).unwrap() - 0.2).abs() < 1e-7);
    assert!((alignment(&[1.0, 0.0], &[2.0, 0.0], 0.8, 0.5).unwrap() - 0.4).abs() < 1e-7);
    assert_eq!(alignment(&[1.0, 0.0], &[-1.0, 0.0], 0.8, 0.5).unwrap(), 0.0);
    // The paper's initial values: ρ₀ ≤ 0.4 < τ_mis.
    let b = SharedBeliefs::new(&unit(&[1.0; 256]), CoreConfig::default()).unwrap();
    assert!(
        b.alignment() <= 0.4 && b.alignment() > 0.39,
        "{}",
        b.alignment()
    );
}

#[test]
fn a_clear_first_command_executes_and_an_ambiguous_one_asks() {
    let b = SharedBeliefs::new(&unit(&[0.3; 256]), CoreConfig::default()).unwrap();
    assert!(
        !b.is_misaligned(0.1, 0.0),
        "clear: ρ_turn = {}",
        b.turn_alignment(0.1)
    );
    assert!(
        b.is_misaligned(0.45, 0.0),
        "ambiguous: ρ_turn = {}",
        b.turn_alignment(0.45)
    );
    assert!(b.is_misaligned(0.9, 0.0));
}

#[test]
fn a_persons_ask_readiness_moves_both_thresholds() {
    let b = SharedBeliefs::new(&unit(&[0.3; 256]), CoreConfig::default()).unwrap();
    // U = 0.1 is executed as configured, asked about by someone who wants
    // to be asked more readily (ρ_turn below τ_mis + 0.3).
    assert!(!b.is_misaligned(0.1, 0.0));
    assert!(
        b.is_misaligned(0.1, 0.3),
        "ρ_turn = {}",
        b.turn_alignment(0.1)
    );
    // Someone who is asked too often is not asked at U = 0.55 on U alone.
    assert!(b.ask_above(-0.2) > 0.55 && b.ask_above(0.0) < 0.55);
    assert!((b.ask_above(0.2) - 0.3).abs() < 1e-6);
}

#[test]
fn repeated_success_raises_rho_and_it_settles() {
    let d = 256;
    let intent: Vec<f32> = unit(
        &(0..d)
            .map(|i| ((i * 7919) % 13) as f32 - 6.0)
            .collect::<Vec<_>>(),
    );
    let noisy = |seed: usize| -> Vec<f32> {
        unit(
            &intent
                .iter()
                .enumerate()
                .map(|(i, v)| v + 0.02 * (((i + seed * 31) % 17) as f32 - 8.0) / 8.0)
                .collect::<Vec<_>>(),
        )
    };
    let mut b = SharedBeliefs::new(&noisy(0), CoreConfig::default()).unwrap();
    let mut rho = vec![b.alignment()];
    for t in 1..=40 {
        b.update(&noisy(2 * t), &noisy(2 * t + 1), 1.0).unwrap();
        b.record_outcome(1.0, 0.1);
        rho.push(b.alignment());
    }
    assert!(rho[5] > rho[0] && rho[20] > rho[5], "{rho:?}");
    assert!(*rho.last().unwrap() > 0.8, "{rho:?}");
    let tail = &rho[30..];
    let spread = tail.iter().copied().fold(f32::MIN, f32::max)
        - tail.iter().copied().fold(f32::MAX, f32::min);
    assert!(spread < 0.01, "settles: {tail:?}");
}

#[test]
fn failures_strengthen_the_human_side_adaptation() {
    // Same state, same inputs; only s differs. With z^H_new = z^H the human's
    // belief moves only through the influence term, which (2 − s) doubles at s = 0.
    let d = 16;
    let z0 = unit(&(0..d).map(|i| (i as f32 - 7.5) / 8.0).collect::<Vec<_>>());
    let c = CoreConfig {
        dim: d,
        influence_sigma: 0.5,
        ..CoreConfig::default()
    };
    let base = SharedBeliefs::new(&z0, c).unwrap();
    let moved = |s: f32| {
        let mut b = base.clone();
        let z_h = b.human.z().to_vec();
        let z_a = b.agent.z().to_vec();
        b.update(&z_h, &z_a, s).unwrap();
        1.0 - sil_core::vector::cosine(&z_h, b.human.z()).unwrap()
    };
    assert!(
        moved(0.0) > 1.5 * moved(1.0),
        "{} vs {}",
        moved(0.0),
        moved(1.0)
    );
    // And failure lowers both confidences.
    let mut b = base.clone();
    let (kh, ka) = (b.human.k(), b.agent.k());
    b.record_outcome(0.0, 0.5);
    assert!(b.human.k() < kh && b.agent.k() < ka);
    b.clarification_resolved();
    assert!(b.human.k() > kh * 0.8 && b.agent.k() > 0.0);
}

#[test]
fn coadaptation_off_drops_the_influence_and_freezes_w() {
    let c = CoreConfig {
        dim: 8,
        ablation: Ablation {
            coadaptation: false,
            ..Ablation::default()
        },
        ..CoreConfig::default()
    };
    let z0 = unit(&[1.0, 2.0, 0.0, 0.0, 1.0, 0.0, 0.0, 3.0]);
    let mut b = SharedBeliefs::new(&z0, c).unwrap();
    let w_before = b.influence().0.clone();
    let new = unit(&[0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let z_a = b.agent.z().to_vec();
    let r = b.update(&new, &new, 1.0).unwrap();
    assert_eq!(b.influence().0, &w_before);
    assert_eq!(r.loss_agent_influence, 0.0);
    let expected: Vec<f32> = unit(
        &z_a.iter()
            .zip(&new)
            .map(|(a, n)| 0.6 * a + 0.3 * n)
            .collect::<Vec<_>>(),
    );
    assert!(close(b.agent.z(), &expected, 1e-6));
}

#[test]
fn bad_vectors_are_typed_errors_and_leave_the_beliefs_unchanged() {
    let z0 = unit(&[1.0; 8]);
    let mut b = SharedBeliefs::new(
        &z0,
        CoreConfig {
            dim: 8,
            ..CoreConfig::default()
        },
    )
    .unwrap();
    let before = b.clone();
    let good = unit(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut nan = good.clone();
    nan[3] = f32::NAN;
    let mut inf = good.clone();
    inf[0] = f32::INFINITY;
    for bad in [vec![0.0; 8], nan, inf, vec![1.0; 7]] {
        assert!(b.update(&bad, &good, 1.0).is_err());
        assert!(b.update(&good, &bad, 1.0).is_err());
        assert_eq!(b, before);
    }
    assert!(matches!(
        SharedBeliefs::new(
            &[0.0; 8],
            CoreConfig {
                dim: 8,
                ..CoreConfig::default()
            }
        ),
        Err(sil_core::Error::ZeroVector)
    ));
    assert!(matches!(
        SharedBeliefs::new(
            &[1.0; 3],
            CoreConfig {
                dim: 8,
                ..CoreConfig::default()
            }
        ),
        Err(sil_core::Error::DimensionMismatch {
            expected: 8,
            got: 3
        })
    ));
}

fn vector(d: usize) -> impl Strategy<Value = Vec<f32>> {
    prop::collection::vec(-1.0f32..1.0, d)
        .prop_filter("non-zero", |v| v.iter().any(|x| x.abs() > 1e-3))
}

proptest! {
    #[test]
    fn z_stays_unit_rho_and_k_stay_in_range(
        z0 in vector(12),
        steps in prop::collection::vec((vector(12), vector(12), 0.0f32..=1.0, 0.0f32..=1.0), 1..12),
    ) {
        let mut b = SharedBeliefs::new(&z0, CoreConfig { dim: 12, influence_sigma: 0.3, ..CoreConfig::default() }).unwrap();
        for (h, a, s, u) in steps {
            b.update(&h, &a, s).unwrap();
            b.record_outcome(s, u);
            if s > 0.9 { b.clarification_resolved(); }
            let nh: f32 = b.human.z().iter().map(|x| x * x).sum::<f32>().sqrt();
            let na: f32 = b.agent.z().iter().map(|x| x * x).sum::<f32>().sqrt();
            prop_assert!((nh - 1.0).abs() < 1e-5 && (na - 1.0).abs() < 1e-5);
            let rho = b.alignment();
            prop_assert!((0.0..=1.0).contains(&rho));
            prop_assert!((0.0..=1.0).contains(&b.turn_alignment(u)));
            prop_assert!((0.0..=1.0).contains(&b.human.k()) && (0.0..=1.0).contains(&b.agent.k()));
        }
    }

    #[test]
    fn dispersion_in_range_and_consensus_picks_a_member(
        members in prop::collection::vec((vector(6), 0.0f32..2.0, 0.0f32..1.0), 1..7),
    ) {
        let embs: Vec<&[f32]> = members.iter().map(|m| m.0.as_slice()).collect();
        let d = dispersion(&embs).unwrap();
        prop_assert!((0.0..=2.0).contains(&d));
        let ms: Vec<Member> = members.iter().map(|m| Member { embedding: &m.0, temperature: m.1, uncertainty: m.2 }).collect();
        let c = consensus(&ms, &Default::default()).unwrap();
        prop_assert!(c.index < ms.len());
        prop_assert!(c.scores.iter().all(|s| *s <= c.scores[c.index]));
    }
}

#[test]
fn uncertainty_and_preference_ablations_take_effect() {
    let z0 = unit(&[1.0; 8]);
    let off = Ablation {
        uncertainty: false,
        preference_model: false,
        coadaptation: true,
    };
    let mut b = SharedBeliefs::new(
        &z0,
        CoreConfig {
            dim: 8,
            ablation: off,
            ..CoreConfig::default()
        },
    )
    .unwrap();
    // U is ignored: an ambiguous interpretation counts as certain.
    assert_eq!(b.turn_alignment(0.9), b.turn_alignment(0.0));
    assert_eq!(b.config().ensemble_size(5), 1);
    b.human_model_mut()
        .unwrap()
        .set_preference("quick", "fastest", Some(1));
    assert!(b.preference("quick").is_none());
    let mut on = SharedBeliefs::new(
        &z0,
        CoreConfig {
            dim: 8,
            ..CoreConfig::default()
        },
    )
    .unwrap();
    on.human_model_mut()
        .unwrap()
        .set_preference("quick", "fastest", Some(1));
    assert_eq!(on.preference("quick").unwrap().value, "fastest");
    assert_eq!(on.config().ensemble_size(5), 5);
    assert!(on.turn_alignment(0.9) < on.turn_alignment(0.0));
}

//! Benchmarks of issue 4's goals: one full update of both beliefs with W
//! learning at d = 256 (≤ 50 µs) and D over K = 5 candidates (≤ 5 µs).
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use sil_core::uncertainty::dispersion;
use sil_core::{CoreConfig, SharedBeliefs};
use std::hint::black_box;

fn unit(seed: usize, d: usize) -> Vec<f32> {
    let v: Vec<f32> = (0..d)
        .map(|i| (((i + 1) * (seed + 3) * 2654435761) % 1000) as f32 / 500.0 - 1.0)
        .collect();
    let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
    v.into_iter().map(|x| x / n).collect()
}

fn benches(c: &mut Criterion) {
    // One persistent pair of beliefs updated turn after turn, as the agent
    // holds it (cloning fresh 2 × 256 KB matrices per iteration would measure
    // cold caches instead).
    let mut beliefs = SharedBeliefs::new(&unit(1, 256), CoreConfig::default()).unwrap();
    let (h, a) = (unit(2, 256), unit(3, 256));
    c.bench_function("belief_update_d256_with_w_learning", |b| {
        b.iter(|| {
            let r = beliefs.update(black_box(&h), black_box(&a), 0.8).unwrap();
            beliefs.record_outcome(0.8, 0.2);
            r
        })
    });
    // K = 5 paraphrase embeddings of MiniLM's 384 dimensions.
    let members: Vec<Vec<f32>> = (0..5).map(|k| unit(10 + k, 384)).collect();
    let refs: Vec<&[f32]> = members.iter().map(Vec::as_slice).collect();
    c.bench_function("dispersion_k5_d384", |b| {
        b.iter(|| dispersion(black_box(&refs)).unwrap())
    });
}

criterion_group!(core_benches, benches);
criterion_main!(core_benches);

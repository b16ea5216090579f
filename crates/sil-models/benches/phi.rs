//! Benchmarks of issue 5's goals: one online update of φ (forward, backward
//! and Adam on a replay batch of 16 triplets plus the EWC penalty over 2
//! tasks) ≤ 10 ms, and one forward pass for one utterance ≤ 0.3 ms.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use sil_models::phi::{Phi, TrainConfig, Trainer, Triplet, INPUT_DIM};
use std::hint::black_box;

fn input(rng: &mut StdRng) -> Vec<f32> {
    (0..INPUT_DIM)
        .map(|_| rng.random_range(-0.05f32..0.05))
        .collect()
}

fn benches(c: &mut Criterion) {
    sil_models::configure_threads(sil_models::threads_from_env());
    let mut rng = StdRng::seed_from_u64(1);
    let data: Vec<Triplet> = (0..64)
        .map(|_| Triplet {
            anchor: input(&mut rng),
            positive: input(&mut rng),
            negative: input(&mut rng),
        })
        .collect();
    let mut trainer = Trainer::new(Phi::new(1).unwrap(), TrainConfig::default()).unwrap();
    for t in &data[..16] {
        trainer.observe(t.clone()).unwrap();
    }
    trainer.consolidate(&data[..32]).unwrap();
    trainer.step().unwrap();
    trainer.consolidate(&data[32..]).unwrap();
    assert_eq!(trainer.ewc().tasks(), 2);
    c.bench_function("phi_online_update_batch16_ewc2", |b| {
        b.iter(|| black_box(trainer.step().unwrap()))
    });
    let phi = Phi::new(2).unwrap();
    let x = input(&mut rng);
    c.bench_function("phi_forward_one_utterance", |b| {
        b.iter(|| phi.encode(black_box(&x)).unwrap())
    });
}

criterion_group!(phi_benches, benches);
criterion_main!(phi_benches);

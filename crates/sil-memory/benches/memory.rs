//! Benchmarks of issue 6's goals: top-5 retrieval over 2000 episodes
//! (≤ 0.3 ms) and over 100 000 (≤ 15 ms), with the sizes between to show
//! how it scales; storing one turn in SQLite (≤ 2 ms).
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use sil_core::{BeliefSnapshot, Episode, ExecutionContext, OutcomeStatus, UncertaintyMap};
use sil_memory::{LatentMatrix, Memory, MemoryConfig, Query, RetrievalConfig, SqliteStore};
use std::hint::black_box;

fn vector(rng: &mut StdRng, d: usize) -> Vec<f32> {
    (0..d).map(|_| rng.random_range(-1.0f32..1.0)).collect()
}

fn episode(rng: &mut StdRng, i: usize) -> Episode {
    let snapshot = |rng: &mut StdRng| BeliefSnapshot {
        z: vector(rng, 256),
        k: 0.7,
        u: UncertaintyMap::new(0.2, 0.1, 0.3),
    };
    Episode {
        user: "bench".into(),
        timestamp_ms: i as i64,
        input: format!("go to the kitchen number {i}"),
        response: "I'm in the kitchen.".into(),
        context: ExecutionContext {
            pose: [1.0, 2.0, 0.5],
            place: Some("kitchen".into()),
            plan: Some(serde_json::json!({"skill": "navigate", "target": "kitchen"})),
            outcome: OutcomeStatus::Succeeded,
            detail: String::new(),
            visits: Vec::new(),
        },
        task_type: "navigate".into(),
        clarification_asked: false,
        latent: vector(rng, 256),
        human: snapshot(rng),
        agent: snapshot(rng),
        rho: 0.8,
        success: true,
    }
}

fn benches(c: &mut Criterion) {
    let mut rng = StdRng::seed_from_u64(1);
    let (q, z) = (vector(&mut rng, 256), vector(&mut rng, 256));
    let query = Query {
        latent: &q,
        agent_z: &z,
        agent_k: 0.6,
    };
    let cfg = RetrievalConfig::default();
    // The baseline beside it: every row scored exactly (the f32 scan alone).
    let all_exact = RetrievalConfig {
        exact_up_to: usize::MAX,
        ..cfg
    };
    let mut exact_group = Vec::new();
    let mut group = c.benchmark_group("retrieve_top5");
    for n in [2_000usize, 10_000, 100_000] {
        let mut m = LatentMatrix::new(256, n);
        for i in 0..n {
            m.push(i as i64, &vector(&mut rng, 256), rng.random_range(0.0..1.0))
                .unwrap();
        }
        group.bench_with_input(BenchmarkId::from_parameter(n), &m, |b, m| {
            b.iter(|| m.retrieve(black_box(&query), &cfg).unwrap())
        });
        if n > cfg.exact_up_to {
            exact_group.push((n, m));
        }
    }
    group.finish();
    let mut group = c.benchmark_group("retrieve_top5_all_exact");
    for (n, m) in &exact_group {
        group.bench_with_input(BenchmarkId::from_parameter(n), m, |b, m| {
            b.iter(|| m.retrieve(black_box(&query), &all_exact).unwrap())
        });
    }
    group.finish();
    let (n, m) = &exact_group[exact_group.len() - 1];
    c.bench_function(&format!("max_similarity/{n}"), |b| {
        b.iter(|| m.max_similarity(black_box(&q), &cfg).unwrap())
    });

    let dir = tempfile::tempdir().unwrap();
    let store = SqliteStore::open(&dir.path().join("memory.sqlite")).unwrap();
    let mut memory = Memory::open(store, "bench", MemoryConfig::default()).unwrap();
    let mut i = 0;
    c.bench_function("store_one_turn_sqlite", |b| {
        b.iter_batched(
            || {
                i += 1;
                episode(&mut rng, i)
            },
            |e| memory.record(e, &[]).unwrap(),
            criterion::BatchSize::SmallInput,
        )
    });
}

criterion_group!(memory_benches, benches);
criterion_main!(memory_benches);

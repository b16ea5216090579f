//! Benchmarks of issue 7's goals: rules interpretation ≤ 1 ms per member;
//! an ensemble of 5 rules members including MiniLM embeddings of the
//! paraphrases ≤ 40 ms (with the embedder's cache off, so every paraphrase
//! is embedded, and with it on, the steady state of a dialogue); and, with
//! the `local-llm` feature, SmolLM2's decoding speed (one token after a
//! prompt) and prompt reading.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, Criterion};
use sil_lang::{
    Context, Ensemble, EnsembleConfig, Interpreter, RulesInterpreter, Sampling, Utterance,
};
use sil_models::{Bert, EmbedOptions, ModelStore};
use std::hint::black_box;
use std::sync::Arc;

#[path = "../tests/common/mod.rs"]
mod common;

fn office() -> Context {
    let mut ctx = common::in_office(Context::default());
    ctx.recent_places = vec!["kitchen".into(), "robotics_lab".into()];
    ctx.current_place = Some("corridor".into());
    ctx
}

const COMMANDS: &[(&str, &str)] = &[
    ("short", "go to the kitchen"),
    ("sequence", "please go to the professor's office, then turn left 90 degrees and come back"),
    ("conditional", "if the round trip to the kitchen at maximum speed takes less than 15 seconds, go there and come back, otherwise tell me how long it takes"),
    ("ambiguous", "go there"),
];

fn benches(c: &mut Criterion) {
    sil_models::configure_threads(sil_models::threads_from_env());
    let ctx = office();
    let rules = RulesInterpreter::new();
    for (name, say) in COMMANDS {
        let x = Utterance::new(*say).unwrap();
        c.bench_function(&format!("rules_member_{name}"), |b| {
            b.iter(|| {
                black_box(
                    rules
                        .interpret(
                            &x,
                            &ctx,
                            Sampling {
                                temperature: 0.9,
                                seed: 3,
                            },
                        )
                        .unwrap(),
                )
            })
        });
    }
    let store = ModelStore::from_env().unwrap();
    for (label, cache) in [("uncached", 0), ("cached", 256)] {
        let minilm = Bert::from_store_with(
            &store,
            EmbedOptions {
                cache_capacity: cache,
                ..EmbedOptions::default()
            },
        )
        .unwrap();
        let ensemble = Ensemble::new(
            Arc::new(RulesInterpreter::new()),
            Arc::new(minilm),
            EnsembleConfig::default(),
        )
        .unwrap();
        for (name, say) in [COMMANDS[1], COMMANDS[3]] {
            let x = Utterance::new(say).unwrap();
            c.bench_function(&format!("ensemble5_rules_minilm_{label}_{name}"), |b| {
                b.iter(|| black_box(ensemble.interpret(&x, &ctx).unwrap()))
            });
        }
    }
    #[cfg(feature = "local-llm")]
    {
        let llm = sil_models::smollm::LocalLlm::from_store(&store).unwrap();
        let prompt = llm
            .encode(&"<|im_start|>system\nYou turn commands into plans.<|im_end|>\n".repeat(8))
            .unwrap();
        let mut primed = llm.session();
        primed.feed(&prompt).unwrap();
        let next = llm.encode(" {").unwrap();
        c.bench_function("smollm2_one_token_after_prompt", |b| {
            b.iter(|| {
                let mut s = primed.clone();
                black_box(s.feed(&next).unwrap())
            })
        });
        println!("prompt of {} tokens", prompt.len());
        c.bench_function("smollm2_read_prompt", |b| {
            b.iter(|| {
                let mut s = llm.session();
                black_box(s.feed(&prompt).unwrap())
            })
        });
    }
}

criterion_group! {
    name = lang;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(4));
    targets = benches
}
criterion_main!(lang);

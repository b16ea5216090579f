//! The ensemble's U on labelled clear and ambiguous commands
//! (`tests/corpus/uncertainty.yaml`), with the real MiniLM embedding the
//! members' paraphrases: U must rank ambiguous commands above clear ones.
//! The ROC AUC is printed; the floor asserted was set from the measurement
//! (see the closing note of issue 7 and `bench/results/lang.md`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use serde::Deserialize;
use sil_lang::{Context, Ensemble, EnsembleConfig, RulesInterpreter, Utterance};
use sil_models::{Bert, ModelStore};
use std::collections::BTreeMap;
use std::sync::Arc;

#[derive(Deserialize)]
#[serde(untagged)]
enum Item {
    Plain(String),
    WithContext { say: String, ctx: String },
}

#[derive(Deserialize)]
struct Labelled {
    contexts: BTreeMap<String, Context>,
    clear: Vec<Item>,
    ambiguous: Vec<Item>,
}

#[test]
fn ensemble_uncertainty_separates_ambiguous_from_clear_commands() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpus/uncertainty.yaml"
    ))
    .unwrap();
    let set: Labelled = serde_yaml_ng::from_str(&text).unwrap();
    assert!(set.clear.len() >= 40 && set.ambiguous.len() >= 40);
    let contexts: BTreeMap<&str, Context> = set
        .contexts
        .iter()
        .map(|(k, c)| (k.as_str(), common::in_office(c.clone())))
        .collect();
    let store = ModelStore::from_env().unwrap();
    let minilm = Bert::from_store(&store).unwrap();
    let ensemble = Ensemble::new(
        Arc::new(RulesInterpreter::new()),
        Arc::new(minilm),
        EnsembleConfig::default(),
    )
    .unwrap();
    let score = |items: &[Item], label: &str| -> Vec<f32> {
        items
            .iter()
            .map(|item| {
                let (say, ctx) = match item {
                    Item::Plain(s) => (s.as_str(), "fresh"),
                    Item::WithContext { say, ctx } => (say.as_str(), ctx.as_str()),
                };
                let r = ensemble
                    .interpret(&Utterance::new(say).unwrap(), &contexts[ctx])
                    .unwrap();
                println!(
                    "{label:9} U {:.3}  D {:.3}  C_ling {:.2}  {say:?} → {}",
                    r.u, r.d, r.c_ling, r.consensus_paraphrase
                );
                r.u
            })
            .collect()
    };
    let clear = score(&set.clear, "clear");
    let ambiguous = score(&set.ambiguous, "ambiguous");
    let a = sil_core::uncertainty::roc_auc(&ambiguous, &clear).unwrap();
    let mean = |v: &[f32]| v.iter().sum::<f32>() / v.len() as f32;
    println!(
        "ROC AUC {a:.3}; mean U clear {:.3}, ambiguous {:.3}",
        mean(&clear),
        mean(&ambiguous)
    );
    assert!(a >= 0.9, "ROC AUC {a:.3}");
}

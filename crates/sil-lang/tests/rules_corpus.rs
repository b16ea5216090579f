//! The rules interpreter on its corpus (`tests/corpus/commands.yaml`):
//! every command's best reading must be the expected plan, every reading
//! must be a valid plan, and the n-best list must be a distribution.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use serde::Deserialize;
use sil_core::plan::Plan;
use sil_lang::{Context, RulesInterpreter, Utterance};
use std::collections::BTreeMap;

#[derive(Deserialize)]
struct Corpus {
    contexts: BTreeMap<String, Context>,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Case {
    say: String,
    #[serde(default)]
    ctx: Option<String>,
    plan: String,
}

#[test]
fn corpus_commands_give_their_expected_plans() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/corpus/commands.yaml"
    ))
    .unwrap();
    let corpus: Corpus = serde_yaml_ng::from_str(&text).unwrap();
    assert!(corpus.cases.len() >= 200, "{} cases", corpus.cases.len());
    let contexts: BTreeMap<&str, Context> = corpus
        .contexts
        .iter()
        .map(|(k, c)| (k.as_str(), common::in_office(c.clone())))
        .collect();
    let rules = RulesInterpreter::new();
    let mut failures = Vec::new();
    for case in &corpus.cases {
        let ctx = &contexts[case.ctx.as_deref().unwrap_or("fresh")];
        let x = Utterance::new(case.say.as_str()).unwrap();
        let n_best = rules.n_best(&x, ctx).unwrap();
        let total: f32 = n_best.iter().map(|c| c.score.exp()).sum();
        assert!(
            (total - 1.0).abs() < 1e-3,
            "{}: probabilities sum to {total}",
            case.say
        );
        for c in &n_best {
            let json = serde_json::to_string(&c.plan).unwrap();
            assert_eq!(Plan::from_json(&json).unwrap(), c.plan, "{}", case.say);
            assert_eq!(c.paraphrase, c.plan.paraphrase());
        }
        if n_best[0].paraphrase != case.plan {
            failures.push(format!(
                "  {:?}\n    want {}\n    got  {}",
                case.say, case.plan, n_best[0].paraphrase
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} commands read wrongly:\n{}",
        failures.len(),
        corpus.cases.len(),
        failures.join("\n")
    );
}

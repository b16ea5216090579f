//! An LLM's members beside the rules parser (issue 41): a complete rules
//! reading leads, an LLM's reading leads only where the rules reading is
//! partial, and places the words never named are not grounded.
//!
//! The LLM here is a scripted interpreter that answers every member with
//! one fixed plan — the way a small model answers confidently at every
//! temperature — so that the ensemble's ranking, the component under test,
//! is seen exactly (the real server is `openai_server.rs`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use sil_core::plan::{PlaceRef, Plan, Step};
use sil_core::HashEmbedder;
use sil_lang::{
    Candidate, Context, Ensemble, EnsembleConfig, Interpretation, Interpreter, Result, Sampling,
    Utterance,
};
use std::sync::Arc;

/// Answers every sampling with `plan`, as an LLM sure of one reading.
struct Scripted {
    plan: Plan,
}

impl Interpreter for Scripted {
    fn name(&self) -> String {
        "openai:scripted".into()
    }

    fn interpret(&self, _: &Utterance, _: &Context, _: Sampling) -> Result<Candidate> {
        Ok(Candidate::new(self.plan.clone(), 0.0))
    }
}

fn interpret(said: &str, llm: Vec<Step>) -> Interpretation {
    let ensemble = Ensemble::new(
        Arc::new(Scripted {
            plan: Plan::new(llm),
        }),
        Arc::new(HashEmbedder::new(64)),
        EnsembleConfig::default(),
    )
    .unwrap();
    let ctx = common::in_office(Context::default());
    ensemble
        .interpret(&Utterance::new(said).unwrap(), &ctx)
        .unwrap()
}

fn kitchen() -> Step {
    Step::Navigate {
        to: PlaceRef::Named {
            name: "kitchen".into(),
        },
    }
}

#[test]
fn a_complete_rules_reading_leads_five_agreeing_llm_members() {
    // Grounded (a picture moves nothing) but not what was said.
    let r = interpret("go to the kitchen", vec![kitchen(), Step::SendImage]);
    assert_eq!(r.backend, "openai:scripted");
    assert_eq!(
        r.members
            .iter()
            .filter(|m| m.by == "openai:scripted")
            .count(),
        5
    );
    assert!(r.rules_lead);
    assert_eq!(r.consensus.steps, vec![kitchen()]);
    assert_eq!(r.members[r.consensus_index].by, "rules");
    // The disagreement is measured: D and U above the agreeing case.
    let agree = interpret("go to the kitchen", vec![kitchen()]);
    assert!(r.d > agree.d, "D {} vs {}", r.d, agree.d);
    assert!(r.u > agree.u, "U {} vs {}", r.u, agree.u);
}

#[test]
fn an_llm_reading_leads_where_the_rules_reading_is_partial() {
    // The rules parser leaves "frobnicate the widget" unread.
    let said = "go to the kitchen and frobnicate the widget";
    let r = interpret(said, vec![kitchen(), Step::SendImage]);
    let rules = r.members.iter().find(|m| m.by == "rules").unwrap();
    assert!(!rules.unread.is_empty(), "{rules:?}");
    assert!(!r.rules_lead);
    assert_eq!(r.members[r.consensus_index].by, "openai:scripted");
}

#[test]
fn the_start_and_here_are_not_grounded_when_nobody_said_them() {
    for (said, to) in [
        (
            "please back up two feet, you're in the way",
            PlaceRef::SessionStart,
        ),
        (
            "please back up two feet, you're in the way",
            PlaceRef::TurnStart,
        ),
        (
            "take me to the lost property office",
            PlaceRef::SessionStart,
        ),
        ("take me to the lost property office", PlaceRef::TurnStart),
    ] {
        let r = interpret(said, vec![Step::Navigate { to: to.clone() }]);
        assert!(
            r.members.iter().all(|m| m.by != "openai:scripted"),
            "{said:?}: {to:?} was grounded"
        );
        assert!(
            r.ungrounded
                .iter()
                .any(|u| u.starts_with("openai:scripted")),
            "{said:?}: {:?}",
            r.ungrounded
        );
    }
    // Said, they are.
    let r = interpret(
        "go back to the start",
        vec![Step::Navigate {
            to: PlaceRef::SessionStart,
        }],
    );
    assert!(r.members.iter().any(|m| m.by == "openai:scripted"));
}

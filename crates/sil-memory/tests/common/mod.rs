//! Episodes for the memory tests.
#![allow(dead_code, clippy::unwrap_used)]

use sil_core::{BeliefSnapshot, Episode, ExecutionContext, OutcomeStatus, UncertaintyMap};

/// A unit-ish 256-d latent pointing mostly along axis `axis`.
pub fn latent(axis: usize, wobble: f32) -> Vec<f32> {
    let mut v = vec![0.0f32; 256];
    v[axis % 256] = 1.0;
    v[(axis + 1) % 256] = wobble;
    v
}

/// An episode of `user` with input `input`, latent `latent`, ρ and success.
pub fn episode(user: &str, input: &str, latent: Vec<f32>, rho: f32, success: bool) -> Episode {
    let snapshot = |z: &[f32]| BeliefSnapshot {
        z: z.to_vec(),
        k: 0.7,
        u: UncertaintyMap::new(0.1, 0.2, 0.6),
    };
    Episode {
        user: user.into(),
        timestamp_ms: 1_700_000_000_000,
        input: input.into(),
        response: "ok".into(),
        context: ExecutionContext {
            pose: [0.0, 0.0, 0.0],
            place: Some("corridor".into()),
            plan: Some(serde_json::json!({ "skill": "navigate", "target": input })),
            outcome: if success {
                OutcomeStatus::Succeeded
            } else {
                OutcomeStatus::Failed
            },
            detail: if success {
                String::new()
            } else {
                "no free path".into()
            },
            visits: Vec::new(),
        },
        task_type: "navigate".into(),
        clarification_asked: false,
        human: snapshot(&latent),
        agent: snapshot(&latent),
        latent,
        rho,
        success,
    }
}
pub mod backend;

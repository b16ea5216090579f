//! Shared set-up of the model tests: the store from `SIL_HOME` (models are
//! fetched on first use), one compute thread, and the reference data.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use serde::Deserialize;
use sil_models::{Bert, EmbedOptions, ModelStore, Mpnet, Precision};
use std::path::PathBuf;
use std::sync::OnceLock;

pub fn testdata() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../testdata/embeddings")
}

#[derive(Debug, Deserialize)]
pub struct Item {
    pub text: String,
    pub input_ids: Vec<u32>,
    pub embedding: Vec<f32>,
}

#[derive(Debug, Deserialize)]
pub struct Reference {
    pub max_seq_length: usize,
    pub dim: usize,
    pub items: Vec<Item>,
}

pub fn reference(name: &str) -> Reference {
    let bytes = std::fs::read(testdata().join(format!("{name}.json"))).unwrap();
    serde_json::from_slice(&bytes).unwrap()
}

/// The shared store; compute threads from `SIL_THREADS`, else one (two busy
/// test threads with two compute threads each would oversubscribe two cores).
pub fn store() -> ModelStore {
    let threads = std::env::var(sil_models::SIL_THREADS)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    sil_models::configure_threads(threads);
    ModelStore::from_env().unwrap()
}

fn options(precision: Precision) -> EmbedOptions {
    EmbedOptions {
        precision,
        ..EmbedOptions::default()
    }
}

/// MPNet in f32 (the arithmetic the reference data was made with).
pub fn mpnet() -> &'static Mpnet {
    static M: OnceLock<Mpnet> = OnceLock::new();
    M.get_or_init(|| Mpnet::from_store_with(&store(), options(Precision::F32)).unwrap())
}

/// MiniLM in f32.
pub fn minilm() -> &'static Bert {
    static M: OnceLock<Bert> = OnceLock::new();
    M.get_or_init(|| Bert::from_store_with(&store(), options(Precision::F32)).unwrap())
}

/// Whether this CPU offers bf16 (AMX): only then are the bf16 models loaded,
/// and a failure to load them fails the test.
fn bf16_available() -> bool {
    Precision::Bf16.resolve().is_ok()
}

/// MPNet with bf16 linear layers, where this CPU has AMX.
pub fn mpnet_bf16() -> Option<&'static Mpnet> {
    static M: OnceLock<Option<Mpnet>> = OnceLock::new();
    M.get_or_init(|| {
        bf16_available()
            .then(|| Mpnet::from_store_with(&store(), options(Precision::Bf16)).unwrap())
    })
    .as_ref()
}

/// MiniLM with bf16 linear layers, where this CPU has AMX.
pub fn minilm_bf16() -> Option<&'static Bert> {
    static M: OnceLock<Option<Bert>> = OnceLock::new();
    M.get_or_init(|| {
        bf16_available().then(|| Bert::from_store_with(&store(), options(Precision::Bf16)).unwrap())
    })
    .as_ref()
}

/// MPNet with int8 linear layers (any CPU).
pub fn mpnet_int8() -> &'static Mpnet {
    static M: OnceLock<Mpnet> = OnceLock::new();
    M.get_or_init(|| Mpnet::from_store_with(&store(), options(Precision::Int8)).unwrap())
}

/// MiniLM with int8 linear layers (any CPU).
pub fn minilm_int8() -> &'static Bert {
    static M: OnceLock<Bert> = OnceLock::new();
    M.get_or_init(|| Bert::from_store_with(&store(), options(Precision::Int8)).unwrap())
}

pub fn cosine(a: &[f32], b: &[f32]) -> f64 {
    let dot: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| f64::from(*x) * f64::from(*y))
        .sum();
    let na: f64 = a.iter().map(|x| f64::from(*x).powi(2)).sum::<f64>().sqrt();
    let nb: f64 = b.iter().map(|x| f64::from(*x).powi(2)).sum::<f64>().sqrt();
    dot / (na * nb)
}

//! The Rust embedders against Python sentence-transformers
//! (`testdata/embeddings`, see its README): token ids equal, cosine ≥ 0.9999
//! per sentence — one at a time and in padded batches — and the reference
//! cosine pairs within 1e-3, all in f32. The int8 layers (any CPU) and,
//! where the CPU has AMX, the bf16 layers are held to looser bounds.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{
    cosine, minilm, minilm_bf16, minilm_int8, mpnet, mpnet_bf16, mpnet_int8, reference, Reference,
};
use serde::Deserialize;
use sil_core::Embedder;
use sil_models::SentenceEmbedder;

fn check_ids<M: sil_models::TransformerEncoder>(e: &SentenceEmbedder<M>, r: &Reference) {
    assert_eq!(e.tokenizer().max_seq_length(), r.max_seq_length);
    let texts: Vec<&str> = r.items.iter().map(|i| i.text.as_str()).collect();
    let ids = e.token_ids(&texts).unwrap();
    for (i, (got, item)) in ids.iter().zip(&r.items).enumerate() {
        assert_eq!(
            got, &item.input_ids,
            "token ids of item {i}: {:?}",
            item.text
        );
    }
}

/// How close an embedding must be to the reference.
struct Bound {
    /// Least cosine per sentence.
    cosine: f64,
    /// Largest difference of one component.
    max_abs: f32,
    /// Largest difference of a reference pair's cosine.
    pair: f64,
}

/// f32: the README expects ~1e-5 per component from a float32 port.
const F32: Bound = Bound {
    cosine: 0.9999,
    max_abs: 1e-4,
    pair: 1e-3,
};

/// Embeds every reference sentence alone and all of them as one call
/// (length-grouped batches) and compares both with the reference; a batch
/// computes each sentence's own tokens only, so a sentence batched is the
/// sentence alone, to the bit.
fn check_embeddings<M: sil_models::TransformerEncoder>(
    e: &SentenceEmbedder<M>,
    r: &Reference,
    bound: &Bound,
) {
    let texts: Vec<&str> = r.items.iter().map(|i| i.text.as_str()).collect();
    let batched = e.embed_uncached(&texts).unwrap();
    let mut worst = (1.0f64, 0.0f32);
    for (i, item) in r.items.iter().enumerate() {
        let single = e.embed_uncached(&[item.text.as_str()]).unwrap().remove(0);
        assert_eq!(single.len(), r.dim);
        assert_eq!(single, batched[i], "item {i} batched is not item {i} alone");
        for (how, got) in [("single", &single), ("batched", &batched[i])] {
            let cos = cosine(got, &item.embedding);
            let max_abs = got
                .iter()
                .zip(&item.embedding)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f32::max);
            assert!(
                cos >= bound.cosine,
                "{how} item {i} {:?}: cosine {cos}",
                item.text
            );
            worst = (worst.0.min(cos), worst.1.max(max_abs));
        }
    }
    assert!(worst.1 < bound.max_abs, "max abs difference {}", worst.1);
    eprintln!("worst cosine {:.9}, worst |diff| {:.2e}", worst.0, worst.1);
}

#[test]
fn mpnet_token_ids_match_sentence_transformers() {
    check_ids(mpnet(), &reference("mpnet"));
}

#[test]
fn minilm_token_ids_match_sentence_transformers() {
    check_ids(minilm(), &reference("minilm"));
}

#[test]
fn mpnet_embeddings_match_sentence_transformers() {
    check_embeddings(mpnet(), &reference("mpnet"), &F32);
}

#[test]
fn minilm_embeddings_match_sentence_transformers() {
    check_embeddings(minilm(), &reference("minilm"), &F32);
}

/// bf16 inputs and weights (8 significant bits) with f32 accumulation:
/// measured worst cosine 0.99995 (MPNet) and 0.99996 (MiniLM), worst
/// component 1.1e-3 and 1.7e-3.
const BF16: Bound = Bound {
    cosine: 0.9999,
    max_abs: 5e-3,
    pair: 1e-3,
};

#[test]
fn bf16_embeddings_stay_close_to_sentence_transformers() {
    let (Some(m), Some(b)) = (mpnet_bf16(), minilm_bf16()) else {
        eprintln!("no AMX on this CPU: the bf16 layers are not exercised");
        return;
    };
    check_embeddings(m, &reference("mpnet"), &BF16);
    check_embeddings(b, &reference("minilm"), &BF16);
    check_pairs(m, "sentence-transformers/all-mpnet-base-v2", &BF16);
    check_pairs(b, "sentence-transformers/all-MiniLM-L6-v2", &BF16);
}

/// int8 weights (group scales) and int16 inputs (a scale per token): the
/// goal of issue 24 is cosine ≥ 0.999 for every sentence, alone and batched;
/// measured worst 0.99946 (MPNet) and 0.99952 (MiniLM), worst component
/// 3.8e-3 and 5.7e-3; the reference pairs' cosines moved by up to 2.3e-3.
const INT8: Bound = Bound {
    cosine: 0.999,
    max_abs: 1e-2,
    pair: 5e-3,
};

#[test]
fn int8_embeddings_stay_close_to_sentence_transformers() {
    check_embeddings(mpnet_int8(), &reference("mpnet"), &INT8);
    check_embeddings(minilm_int8(), &reference("minilm"), &INT8);
    check_pairs(
        mpnet_int8(),
        "sentence-transformers/all-mpnet-base-v2",
        &INT8,
    );
    check_pairs(
        minilm_int8(),
        "sentence-transformers/all-MiniLM-L6-v2",
        &INT8,
    );
}

#[derive(Deserialize)]
struct Pair {
    a: String,
    b: String,
    cosine: f64,
}

#[derive(Deserialize)]
struct Pairs {
    models: std::collections::BTreeMap<String, Vec<Pair>>,
}

fn check_pairs(e: &dyn Embedder, model: &str, bound: &Bound) {
    let bytes = std::fs::read(common::testdata().join("cosine_pairs.json")).unwrap();
    let pairs: Pairs = serde_json::from_slice(&bytes).unwrap();
    let pairs = &pairs.models[model];
    assert!(!pairs.is_empty());
    let mut worst = 0f64;
    for p in pairs {
        let v = e.embed(&[&p.a, &p.b]).unwrap();
        let cos = f64::from(v[0].cosine(&v[1]).unwrap());
        worst = worst.max((cos - p.cosine).abs());
        assert!(
            (cos - p.cosine).abs() < bound.pair,
            "{model}: {:?} vs {:?}: {cos} != {}",
            p.a,
            p.b,
            p.cosine
        );
    }
    eprintln!("{model}: worst pair cosine difference {worst:.2e}");
}

#[test]
fn cosine_pairs_reproduce_for_both_models() {
    check_pairs(mpnet(), "sentence-transformers/all-mpnet-base-v2", &F32);
    check_pairs(minilm(), "sentence-transformers/all-MiniLM-L6-v2", &F32);
}

#[test]
fn embeddings_are_unit_norm_and_cached_equal_uncached() {
    let e = minilm();
    let first = e.embed(&["Go to the kitchen."]).unwrap();
    let again = e.embed(&["Go to the kitchen.", "Stop"]).unwrap();
    assert_eq!(first[0], again[0]);
    assert_eq!(again.len(), 2);
    assert!((again[1].norm() - 1.0).abs() < 1e-5);
    assert_eq!(e.dim(), 384);
    assert_eq!(mpnet().dim(), 768);
    assert!(e.embed(&[]).unwrap().is_empty());
}

#[test]
fn a_one_megabyte_line_is_truncated_not_a_crash() {
    let line = "go to the kitchen and then come back ".repeat((1 << 20) / 37);
    assert!(line.len() > 1_000_000 - 40);
    for (ids, max) in [
        (mpnet().token_ids(&[&line]).unwrap(), 384),
        (minilm().token_ids(&[&line]).unwrap(), 256),
    ] {
        assert_eq!(ids[0].len(), max);
    }
    let v = minilm().embed(&[&line]).unwrap();
    assert!(v[0].as_slice().iter().all(|x| x.is_finite()));
}

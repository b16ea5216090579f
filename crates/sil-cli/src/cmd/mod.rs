//! One module per subcommand.

pub mod bench;
pub mod bench_fleet;
pub mod bench_generate;
pub mod bench_lang;
pub mod bench_run;
pub mod bench_serve;
pub mod chat;
pub mod db;
pub mod demo;
pub mod embed;
pub mod forgetting;
pub mod interpret;
pub mod memory;
pub mod models;
pub mod plan;
pub mod plots;
pub mod ros;
pub mod serve;
pub mod session;
pub mod turn_bench;
pub mod world;

use clap::ValueEnum;

/// A sentence-embedding model chosen on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EmbedModel {
    /// all-mpnet-base-v2 (768-d).
    Mpnet,
    /// all-MiniLM-L6-v2 (384-d).
    Minilm,
}

/// The arithmetic of the encoders' linear layers in force (`f32` or `bf16`),
/// as benchmark reports state it.
pub fn precision_in_force() -> anyhow::Result<sil_models::Precision> {
    Ok(sil_models::default_precision().resolve()?)
}

/// Loads a sentence embedder from the store (fetching it when missing).
pub fn load_embedder(
    model: EmbedModel,
    store: &sil_models::ModelStore,
) -> anyhow::Result<Box<dyn LoadedEmbedder>> {
    Ok(match model {
        EmbedModel::Mpnet => Box::new(sil_models::Mpnet::from_store(store)?),
        EmbedModel::Minilm => Box::new(sil_models::Bert::from_store(store)?),
    })
}

/// What the CLI needs of a loaded embedder beyond [`sil_core::Embedder`].
pub trait LoadedEmbedder: sil_core::Embedder {
    /// Token ids as fed to the transformer.
    fn token_ids(&self, texts: &[&str]) -> sil_models::Result<Vec<Vec<u32>>>;
    /// Embeddings computed without the cache.
    fn embed_uncached(&self, texts: &[&str]) -> sil_models::Result<Vec<Vec<f32>>>;
}

impl<M: sil_models::TransformerEncoder> LoadedEmbedder for sil_models::SentenceEmbedder<M> {
    fn token_ids(&self, texts: &[&str]) -> sil_models::Result<Vec<Vec<u32>>> {
        sil_models::SentenceEmbedder::token_ids(self, texts)
    }

    fn embed_uncached(&self, texts: &[&str]) -> sil_models::Result<Vec<Vec<f32>>> {
        sil_models::SentenceEmbedder::embed_uncached(self, texts)
    }
}

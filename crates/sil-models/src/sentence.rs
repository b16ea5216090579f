//! The sentence-embedding pipeline shared by MPNet and MiniLM: tokenize
//! (truncate to `max_seq_length`), group by length, pad, run the transformer,
//! attention-masked mean pooling (special tokens included), L2 normalisation,
//! and a small LRU cache of recent sentences.

use crate::batching::plan_batches;
use crate::linear::Precision;
use crate::store::{ModelId, ModelStore};
use crate::tokenize::SentenceTokenizer;
use crate::{Error, Result};
use candle_core::Device;
use lru::LruCache;
use serde::Deserialize;
use sil_core::{Embedder, Embedding};
use std::num::NonZeroUsize;
use std::path::Path;
use std::sync::Mutex;

/// A transformer that turns padded token ids into hidden states.
pub trait TransformerEncoder: Send + Sync + Sized {
    /// Which model of the store this is.
    const MODEL: ModelId;

    /// Loads the transformer from a model folder (`config.json`,
    /// `model.safetensors`), its linear layers computing in `precision`.
    fn load(dir: &Path, device: &Device, precision: Precision) -> Result<Self>;

    /// Width of the hidden states (the embedding dimension).
    fn hidden_size(&self) -> usize;

    /// The hidden states of every sequence's tokens, one sequence after
    /// the other ([`Self::hidden_size`] values a row; no padding).
    fn states(&self, sequences: &[&[u32]]) -> Result<Vec<f32>>;
}

/// Options of a [`SentenceEmbedder`].
#[derive(Debug, Clone)]
pub struct EmbedOptions {
    /// Most sentences in one forward pass (32, as sentence-transformers).
    pub batch_size: usize,
    /// Most padded tokens in one forward pass.
    pub max_batch_tokens: usize,
    /// Sentences kept in the LRU cache (0 disables it).
    pub cache_capacity: usize,
    /// Arithmetic of the linear layers; the default is
    /// [`default_precision`](crate::default_precision) (bf16 on AMX where available).
    pub precision: Precision,
}

impl Default for EmbedOptions {
    fn default() -> Self {
        Self {
            batch_size: 32,
            max_batch_tokens: 4096,
            cache_capacity: 256,
            precision: crate::linear::default_precision(),
        }
    }
}

#[derive(Deserialize)]
struct SentenceBertConfig {
    max_seq_length: usize,
}

#[derive(Deserialize)]
struct PoolingConfig {
    #[serde(default)]
    pooling_mode_mean_tokens: bool,
}

/// Reads a model folder's JSON file; a malformed one is a `BadModelFile` error naming it.
pub(crate) fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_slice(&bytes).map_err(|e| Error::BadModelFile {
        path: path.to_path_buf(),
        detail: e.to_string(),
    })
}

/// A sentence embedder: a [`TransformerEncoder`] with its tokenizer and pooling.
pub struct SentenceEmbedder<M> {
    model: M,
    tokenizer: SentenceTokenizer,
    options: EmbedOptions,
    cache: Option<Mutex<LruCache<String, Embedding>>>,
}

impl<M: TransformerEncoder> SentenceEmbedder<M> {
    /// Loads the model folder `dir` (as laid out by the [`ModelStore`]) on the CPU.
    pub fn load(dir: &Path, options: EmbedOptions) -> Result<Self> {
        let device = Device::Cpu;
        let st: SentenceBertConfig = read_json(&dir.join("sentence_bert_config.json"))?;
        let pooling_path = dir.join("1_Pooling/config.json");
        let pooling: PoolingConfig = read_json(&pooling_path)?;
        if !pooling.pooling_mode_mean_tokens {
            return Err(Error::BadModelFile {
                path: pooling_path,
                detail: "only mean pooling is supported".into(),
            });
        }
        let tokenizer =
            SentenceTokenizer::from_file(&dir.join("tokenizer.json"), st.max_seq_length)?;
        let model = M::load(dir, &device, options.precision)?;
        let cache = NonZeroUsize::new(options.cache_capacity).map(|n| Mutex::new(LruCache::new(n)));
        Ok(Self {
            model,
            tokenizer,
            options,
            cache,
        })
    }

    /// Loads the model from the store, fetching it first when it is missing.
    pub fn from_store(store: &ModelStore) -> Result<Self> {
        Self::from_store_with(store, EmbedOptions::default())
    }

    /// [`from_store`](Self::from_store) with options.
    pub fn from_store_with(store: &ModelStore, options: EmbedOptions) -> Result<Self> {
        let dir = store.ensure(M::MODEL)?;
        Self::load(&dir, options)
    }

    /// The underlying transformer.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The tokenizer (truncation at the model's `max_seq_length`).
    pub fn tokenizer(&self) -> &SentenceTokenizer {
        &self.tokenizer
    }

    /// Token ids of each text, exactly as fed to the transformer.
    pub fn token_ids(&self, texts: &[&str]) -> Result<Vec<Vec<u32>>> {
        self.tokenizer.encode_batch(texts)
    }

    /// Embeds without consulting the cache (for benchmarks and the cache itself).
    pub fn embed_uncached(&self, texts: &[&str]) -> Result<Vec<Vec<f32>>> {
        let ids = self.tokenizer.encode_batch(texts)?;
        let lengths: Vec<usize> = ids.iter().map(Vec::len).collect();
        let mut out = vec![Vec::new(); texts.len()];
        for batch in plan_batches(
            &lengths,
            self.options.batch_size,
            self.options.max_batch_tokens,
        ) {
            let rows: Vec<&[u32]> = batch.iter().map(|&i| ids[i].as_slice()).collect();
            let vectors = crate::threads::compute_with_team(|| self.embed_ids(&rows))?;
            for (i, v) in batch.iter().zip(vectors) {
                out[*i] = v;
            }
        }
        Ok(out)
    }

    /// Runs the model on one batch, mean-pools each sentence's tokens
    /// (special tokens included) and normalises.
    fn embed_ids(&self, rows: &[&[u32]]) -> Result<Vec<Vec<f32>>> {
        let hidden = self.model.hidden_size();
        let states = self.model.states(rows)?;
        let mut start = 0;
        Ok(rows
            .iter()
            .map(|ids| {
                let tokens = &states[start..][..ids.len() * hidden];
                start += tokens.len();
                mean_and_normalise(tokens, hidden)
            })
            .collect())
    }
}

/// The mean of `rows` (`hidden` values each; zeros for none), divided by
/// its length (at least 1e-12), as sentence-transformers' mean pooling and
/// `torch.nn.functional.normalize`.
fn mean_and_normalise(rows: &[f32], hidden: usize) -> Vec<f32> {
    let mut mean = vec![0f32; hidden];
    for row in rows.chunks_exact(hidden) {
        for (m, &v) in mean.iter_mut().zip(row) {
            *m += v;
        }
    }
    let count = (rows.len() / hidden).max(1) as f32;
    for m in &mut mean {
        *m /= count;
    }
    let norm = mean.iter().map(|m| m * m).sum::<f32>().sqrt().max(1e-12);
    for m in &mut mean {
        *m /= norm;
    }
    mean
}

impl<M: TransformerEncoder> Embedder for SentenceEmbedder<M> {
    fn embed(&self, texts: &[&str]) -> sil_core::Result<Vec<Embedding>> {
        let wrap = |e: Error| sil_core::Error::Embedder {
            model: M::MODEL.name().into(),
            source: Box::new(e),
        };
        let mut out: Vec<Option<Embedding>> = vec![None; texts.len()];
        if let Some(cache) = &self.cache {
            let mut cache = cache.lock().unwrap_or_else(|p| p.into_inner());
            for (slot, text) in out.iter_mut().zip(texts) {
                *slot = cache.get(*text).cloned();
            }
        }
        let missing: Vec<usize> = (0..texts.len()).filter(|&i| out[i].is_none()).collect();
        if !missing.is_empty() {
            let todo: Vec<&str> = missing.iter().map(|&i| texts[i]).collect();
            let fresh = self.embed_uncached(&todo).map_err(wrap)?;
            let mut cache = self
                .cache
                .as_ref()
                .map(|c| c.lock().unwrap_or_else(|p| p.into_inner()));
            for (&i, values) in missing.iter().zip(fresh) {
                let e = Embedding::new(values)?;
                if let Some(cache) = cache.as_mut() {
                    cache.put(texts[i].to_string(), e.clone());
                }
                out[i] = Some(e);
            }
        }
        Ok(out.into_iter().flatten().collect())
    }

    fn dim(&self) -> usize {
        self.model.hidden_size()
    }
}

impl<M> std::fmt::Debug for SentenceEmbedder<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SentenceEmbedder")
            .field("tokenizer", &self.tokenizer)
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

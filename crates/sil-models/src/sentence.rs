//! The sentence-embedding pipeline shared by MPNet and MiniLM: tokenize
//! (truncate to `max_seq_length`), group by length, pad, run the transformer,
//! attention-masked mean pooling (special tokens included), L2 normalisation,
//! and a small LRU cache of recent sentences.

use crate::batching::plan_batches;
use crate::linear::Precision;
use crate::store::{ModelId, ModelStore};
use crate::tokenize::SentenceTokenizer;
use crate::{Error, Result};
use candle_core::{DType, Device, Tensor, D};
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

    /// The id used to pad shorter sequences of a batch.
    fn pad_id(&self) -> u32;

    /// Hidden states `(batch, seq, hidden)`; `attention_mask` `(batch, seq)` is
    /// `None` when no sequence is padded.
    fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor>;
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
    device: Device,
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
            device,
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
            let vectors = crate::threads::compute(|| self.embed_ids(&rows))?;
            for (i, v) in batch.iter().zip(vectors) {
                out[*i] = v;
            }
        }
        Ok(out)
    }

    /// Pads one batch, runs the model, mean-pools and normalises.
    fn embed_ids(&self, rows: &[&[u32]]) -> Result<Vec<Vec<f32>>> {
        let seq = rows.iter().map(|r| r.len()).max().unwrap_or(0);
        let batch = rows.len();
        if batch == 0 || seq == 0 {
            return Ok(vec![Vec::new(); batch]);
        }
        let pad = self.model.pad_id();
        let mut flat = Vec::with_capacity(batch * seq);
        let mut mask = Vec::with_capacity(batch * seq);
        for r in rows {
            flat.extend_from_slice(r);
            flat.extend(std::iter::repeat_n(pad, seq - r.len()));
            mask.extend(std::iter::repeat_n(1f32, r.len()));
            mask.extend(std::iter::repeat_n(0f32, seq - r.len()));
        }
        let input_ids = Tensor::from_vec(flat, (batch, seq), &self.device)?;
        let padded = rows.iter().any(|r| r.len() != seq);
        let mask = Tensor::from_vec(mask, (batch, seq), &self.device)?;
        let hidden = self.model.forward(&input_ids, padded.then_some(&mask))?;
        let pooled = mean_pool(&hidden, &mask)?;
        Ok(l2_normalize(&pooled)?.to_vec2::<f32>()?)
    }
}

/// Mean over the tokens whose mask is 1: `(batch, seq, hidden)` → `(batch, hidden)`.
fn mean_pool(hidden: &Tensor, mask: &Tensor) -> candle_core::Result<Tensor> {
    let mask = mask.to_dtype(DType::F32)?.unsqueeze(2)?;
    let summed = hidden.broadcast_mul(&mask)?.sum(1)?;
    let counts = mask.sum(1)?.clamp(1e-9, f64::INFINITY)?;
    summed.broadcast_div(&counts)
}

/// Row-wise `x / max(‖x‖, 1e-12)`, as `torch.nn.functional.normalize`.
fn l2_normalize(x: &Tensor) -> candle_core::Result<Tensor> {
    let norms = x
        .sqr()?
        .sum_keepdim(D::Minus1)?
        .sqrt()?
        .clamp(1e-12, f64::INFINITY)?;
    x.broadcast_div(&norms)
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

//! SmolLM2-135M-Instruct, the local LLM (DESIGN.md §7): the GGUF of the
//! model store on candle's quantized llama, with its tokenizer built from
//! the GGUF metadata.
//!
//! Two repairs at load, both measured on these machines with candle 0.11.1:
//! - the Q4_1 weights are re-quantized to Q8_0 (candle has no SIMD kernel
//!   for Q4_1: ~25 tokens/s against ~55–60 for Q8_0 on 2 cores; the hidden
//!   size 576 is no multiple of 256, which rules out the k-quants);
//! - the tokenizer is the one SmolLM2 ships (`pre = "smollm"`): digits
//!   split one by one, then GPT-2 byte-level pieces *without* a prefix
//!   space; the control tokens (`<|im_start|>`, …) are special tokens.
//!
//! A [`LlmSession`] holds a copy of the weights' handles and its own KV
//! cache: a prompt is fed once and the session forked for each ensemble
//! member (forking copies cache handles, not tensors).

use crate::{Error, Result};
use candle_core::quantized::{gguf_file, GgmlDType, QTensor};
use candle_core::{Device, Tensor};
use candle_transformers::models::quantized_llama::ModelWeights;
use std::io::Cursor;
use std::path::Path;
use tokenizers::decoders::byte_level::ByteLevel as ByteLevelDecoder;
use tokenizers::models::bpe::BPE;
use tokenizers::pre_tokenizers::byte_level::ByteLevel;
use tokenizers::pre_tokenizers::digits::Digits;
use tokenizers::pre_tokenizers::sequence::Sequence;
use tokenizers::{AddedToken, Tokenizer};

/// The GGUF file of the model store's `smollm2` model.
pub const SMOLLM2_FILE: &str = "SmolLM2-135M-Instruct.Q4_1.gguf";

/// The loaded model and tokenizer.
pub struct LocalLlm {
    weights: ModelWeights,
    tokenizer: Tokenizer,
    eos: Vec<u32>,
    vocab: Vec<String>,
}

fn model_err(e: impl std::fmt::Display) -> Error {
    Error::Tokenizer(e.to_string())
}

/// The tokenizer SmolLM2 ships, rebuilt from the GGUF metadata.
fn tokenizer_from_gguf(ct: &gguf_file::Content) -> Result<(Tokenizer, Vec<String>, Vec<u32>)> {
    let md = |k: &str| {
        ct.metadata
            .get(k)
            .ok_or_else(|| model_err(format!("GGUF metadata lacks {k}")))
    };
    let tokens: Vec<String> = md("tokenizer.ggml.tokens")?
        .to_vec()?
        .iter()
        .map(|v| v.to_string().cloned())
        .collect::<candle_core::Result<_>>()?;
    let merges: Vec<(String, String)> = md("tokenizer.ggml.merges")?
        .to_vec()?
        .iter()
        .filter_map(|v| v.to_string().ok())
        .filter_map(|m| {
            m.split_once(' ')
                .map(|(a, b)| (a.to_string(), b.to_string()))
        })
        .collect();
    let types: Vec<i32> = match ct.metadata.get("tokenizer.ggml.token_type") {
        Some(v) => v
            .to_vec()?
            .iter()
            .map(|t| t.to_i32().unwrap_or(1))
            .collect(),
        None => vec![1; tokens.len()],
    };
    let vocab: tokenizers::models::bpe::Vocab = tokens
        .iter()
        .enumerate()
        .map(|(i, t)| (t.clone(), i as u32))
        .collect();
    let bpe = BPE::builder()
        .vocab_and_merges(vocab, merges)
        .build()
        .map_err(model_err)?;
    let mut tokenizer = Tokenizer::new(bpe);
    tokenizer.with_pre_tokenizer(Some(Sequence::new(vec![
        Digits::new(true).into(),
        ByteLevel::new(false, true, true).into(),
    ])));
    tokenizer.with_decoder(Some(ByteLevelDecoder::default()));
    let special: Vec<AddedToken> = tokens
        .iter()
        .zip(&types)
        .filter(|(_, t)| **t == 3)
        .map(|(s, _)| AddedToken::from(s.clone(), true))
        .collect();
    tokenizer.add_special_tokens(special).map_err(model_err)?;
    let eos: Vec<u32> = ["<|im_end|>", "<|endoftext|>"]
        .iter()
        .filter_map(|t| tokenizer.token_to_id(t))
        .collect();
    // Each token's text as it decodes on its own.
    let decoded: Vec<String> = (0..tokens.len() as u32)
        .map(|id| tokenizer.decode(&[id], false).unwrap_or_default())
        .collect();
    Ok((tokenizer, decoded, eos))
}

/// The GGUF with every Q4_1 tensor re-quantized to Q8_0, as bytes.
fn requantized(ct: &gguf_file::Content, reader: &mut std::fs::File) -> Result<Vec<u8>> {
    let mut names: Vec<&String> = ct.tensor_infos.keys().collect();
    names.sort();
    let mut tensors: Vec<(String, QTensor)> = Vec::with_capacity(names.len());
    for name in names {
        let q = ct.tensor(reader, name, &Device::Cpu)?;
        let q = if q.dtype() == GgmlDType::Q4_1 {
            let t: Tensor = q.dequantize(&Device::Cpu)?;
            QTensor::quantize(&t, GgmlDType::Q8_0)?
        } else {
            q
        };
        tensors.push((name.clone(), q));
    }
    let mut keys: Vec<&String> = ct.metadata.keys().collect();
    keys.sort();
    let metadata: Vec<(&str, &gguf_file::Value)> = keys
        .iter()
        .map(|k| (k.as_str(), &ct.metadata[*k]))
        .collect();
    let tensor_refs: Vec<(&str, &QTensor)> = tensors.iter().map(|(n, t)| (n.as_str(), t)).collect();
    let mut out = Cursor::new(Vec::new());
    gguf_file::write(&mut out, &metadata, &tensor_refs)?;
    Ok(out.into_inner())
}

impl LocalLlm {
    /// Loads the GGUF at `path` (re-quantizing to Q8_0).
    pub fn load(path: &Path) -> Result<Self> {
        let mut file = std::fs::File::open(path).map_err(|e| Error::Io {
            path: path.to_path_buf(),
            source: e,
        })?;
        let ct = gguf_file::Content::read(&mut file)?;
        let (tokenizer, vocab, eos) = tokenizer_from_gguf(&ct)?;
        let bytes = requantized(&ct, &mut file)?;
        let mut cursor = Cursor::new(bytes);
        let ct8 = gguf_file::Content::read(&mut cursor)?;
        let weights = ModelWeights::from_gguf(ct8, &mut cursor, &Device::Cpu)?;
        Ok(Self {
            weights,
            tokenizer,
            eos,
            vocab,
        })
    }

    /// Loads the model store's SmolLM2 (fetching it when missing).
    pub fn from_store(store: &crate::ModelStore) -> Result<Self> {
        let dir = store.ensure(crate::ModelId::Smollm2)?;
        Self::load(&dir.join(SMOLLM2_FILE))
    }

    /// Token ids of `text` (special tokens such as `<|im_start|>` recognised).
    pub fn encode(&self, text: &str) -> Result<Vec<u32>> {
        Ok(self
            .tokenizer
            .encode(text, false)
            .map_err(model_err)?
            .get_ids()
            .to_vec())
    }

    /// The text of `ids`.
    pub fn decode(&self, ids: &[u32]) -> Result<String> {
        self.tokenizer.decode(ids, false).map_err(model_err)
    }

    /// Every token's text on its own, indexed by id.
    pub fn vocab(&self) -> &[String] {
        &self.vocab
    }

    /// End-of-answer tokens (`<|im_end|>`, `<|endoftext|>`).
    pub fn eos(&self) -> &[u32] {
        &self.eos
    }

    /// A fresh session (empty KV cache).
    pub fn session(&self) -> LlmSession {
        let mut weights = self.weights.clone();
        weights.clear_kv_cache();
        LlmSession { weights, pos: 0 }
    }
}

/// A decoding session: its own KV cache and position.
#[derive(Clone)]
pub struct LlmSession {
    weights: ModelWeights,
    pos: usize,
}

impl LlmSession {
    /// Feeds `tokens` after what was fed before; the next token's logits.
    pub fn feed(&mut self, tokens: &[u32]) -> Result<Vec<f32>> {
        if tokens.is_empty() {
            return Err(Error::Tokenizer("nothing to feed".into()));
        }
        let pos = self.pos;
        let weights = &mut self.weights;
        let logits = crate::threads::compute(|| -> Result<Vec<f32>> {
            let x = Tensor::new(tokens, &Device::Cpu)?.unsqueeze(0)?;
            let logits = weights.forward(&x, pos)?;
            Ok(logits.squeeze(0)?.to_vec1::<f32>()?)
        })?;
        self.pos += tokens.len();
        Ok(logits)
    }

    /// Tokens fed so far.
    pub fn position(&self) -> usize {
        self.pos
    }
}

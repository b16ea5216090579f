//! MPNet encoder (all-mpnet-base-v2) on candle, in the manner of
//! candle-transformers' `bert.rs`: a serde [`Config`] mirroring `config.json`,
//! [`MpnetModel::load`] and [`MpnetModel::forward`].
//!
//! What distinguishes MPNet from BERT, as Hugging Face's `modeling_mpnet.py`
//! defines it:
//! - position ids start at `padding_idx + 1 = 2` (RoBERTa style) and there are
//!   no token-type embeddings;
//! - every layer adds a relative-position bias to its attention scores, looked
//!   up from one table `encoder.relative_attention_bias` `[32 buckets, heads]`
//!   shared by all layers, with T5-style bidirectional buckets (max distance 128);
//! - attention weights live under `attention.attn.{q,k,v,o}`.
//!
//! The layers themselves are shared with BERT ([`crate::encoder`]).

use crate::encoder::{
    load_encoder, padding_bias, prefix_lengths, run_layers, EncoderLayer, LayerShape, MPNET_NAMES,
};
use crate::linear::Precision;
use crate::Result;
use candle_core::{Device, Module, Tensor};
use candle_nn::{layer_norm, Embedding, LayerNorm, VarBuilder};
use serde::Deserialize;

/// The fields of MPNet's `config.json` this implementation reads.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Config {
    /// Vocabulary size.
    pub vocab_size: usize,
    /// Width of the hidden states.
    pub hidden_size: usize,
    /// Number of transformer layers.
    pub num_hidden_layers: usize,
    /// Attention heads per layer.
    pub num_attention_heads: usize,
    /// Width of the feed-forward layer.
    pub intermediate_size: usize,
    /// Rows of the position-embedding table.
    pub max_position_embeddings: usize,
    /// LayerNorm epsilon (1e-5 for MPNet).
    pub layer_norm_eps: f64,
    /// Padding token id (1); positions start at `pad_token_id + 1`.
    pub pad_token_id: u32,
    /// Buckets of the relative-position bias (32).
    #[serde(default = "default_buckets")]
    pub relative_attention_num_buckets: usize,
    /// Activation; MPNet uses the exact erf GELU (`"gelu"`).
    pub hidden_act: String,
}

fn default_buckets() -> usize {
    32
}

/// Largest relative distance with its own log-spaced bucket (fixed in MPNet).
const MAX_DISTANCE: usize = 128;

/// T5-style bidirectional bucket of a relative position `memory - context`,
/// computed in `f32` exactly as `MPNetEncoder.relative_position_bucket` does.
pub fn relative_position_bucket(relative_position: i64, num_buckets: usize) -> usize {
    let half = num_buckets / 2;
    let n = -relative_position;
    let mut bucket = if n < 0 { half } else { 0 };
    let n = n.unsigned_abs() as usize;
    let max_exact = half / 2;
    if n < max_exact {
        bucket += n;
    } else {
        let log_ratio =
            (n as f32 / max_exact as f32).ln() / (MAX_DISTANCE as f32 / max_exact as f32).ln();
        let large = max_exact + (log_ratio * (half - max_exact) as f32) as usize;
        bucket += large.min(half - 1);
    }
    bucket
}

struct MpnetEmbeddings {
    word_embeddings: Embedding,
    position_embeddings: Embedding,
    layer_norm: LayerNorm,
    first_position: u32,
}

impl MpnetEmbeddings {
    fn load(vb: VarBuilder, config: &Config) -> Result<Self> {
        let h = config.hidden_size;
        Ok(Self {
            word_embeddings: candle_nn::embedding(config.vocab_size, h, vb.pp("word_embeddings"))?,
            position_embeddings: candle_nn::embedding(
                config.max_position_embeddings,
                h,
                vb.pp("position_embeddings"),
            )?,
            layer_norm: layer_norm(h, config.layer_norm_eps, vb.pp("LayerNorm"))?,
            first_position: config.pad_token_id + 1,
        })
    }

    fn forward(&self, input_ids: &Tensor) -> Result<Tensor> {
        let (_, seq_len) = input_ids.dims2()?;
        let start = self.first_position;
        let positions = Tensor::arange(start, start + seq_len as u32, input_ids.device())?;
        let words = self.word_embeddings.forward(input_ids)?;
        let x = words.broadcast_add(&self.position_embeddings.forward(&positions)?)?;
        Ok(self.layer_norm.forward(&x)?)
    }
}

/// The MPNet transformer: token ids in, contextual hidden states out.
pub struct MpnetModel {
    embeddings: MpnetEmbeddings,
    layers: Vec<EncoderLayer>,
    relative_attention_bias: Tensor,
    config: Config,
    device: Device,
}

impl MpnetModel {
    /// Builds the model from weights named as in the sentence-transformers
    /// checkpoint (`embeddings.*`, `encoder.layer.N.*`, no `mpnet.` prefix;
    /// a prefixed checkpoint is accepted too).
    pub fn load(vb: VarBuilder, config: &Config, precision: Precision) -> Result<Self> {
        let shape = LayerShape {
            hidden: config.hidden_size,
            heads: config.num_attention_heads,
            intermediate: config.intermediate_size,
            eps: config.layer_norm_eps,
        };
        let (vb, layers) = load_encoder(
            vb,
            "mpnet",
            &config.hidden_act,
            config.num_hidden_layers,
            shape,
            &MPNET_NAMES,
            precision,
        )?;
        let relative_attention_bias = vb.pp("encoder.relative_attention_bias").get(
            (
                config.relative_attention_num_buckets,
                config.num_attention_heads,
            ),
            "weight",
        )?;
        Ok(Self {
            embeddings: MpnetEmbeddings::load(vb.pp("embeddings"), config)?,
            layers,
            relative_attention_bias,
            config: config.clone(),
            device: vb.device().clone(),
        })
    }

    /// The model's configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The relative-position bias `(1, heads, seq, seq)` for a sequence length.
    fn position_bias(&self, seq: usize) -> Result<Tensor> {
        let buckets: Vec<u32> = (0..seq)
            .flat_map(|context| {
                (0..seq).map(move |memory| {
                    relative_position_bucket(
                        memory as i64 - context as i64,
                        self.config.relative_attention_num_buckets,
                    ) as u32
                })
            })
            .collect();
        let idx = Tensor::from_vec(buckets, seq * seq, &self.device)?;
        let heads = self.config.num_attention_heads;
        Ok(self
            .relative_attention_bias
            .index_select(&idx, 0)?
            .reshape((seq, seq, heads))?
            .permute((2, 0, 1))?
            .unsqueeze(0)?
            .contiguous()?)
    }

    /// Hidden states `(batch, seq, hidden)` for `input_ids` `(batch, seq)` (u32).
    /// `attention_mask` `(batch, seq)` is 1 for real tokens and 0 for padding;
    /// `None` means no padding.
    pub fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        let (batch, seq) = input_ids.dims2()?;
        let hidden = self.config.hidden_size;
        let mut bias = self.position_bias(seq)?;
        // A right-padded batch computes its real tokens only; any other
        // mask is added to the bias.
        let lengths = attention_mask.map(prefix_lengths).transpose()?.flatten();
        if let (Some(mask), None) = (attention_mask, &lengths) {
            bias = bias.broadcast_add(&padding_bias(mask)?)?;
        }
        let x = self
            .embeddings
            .forward(input_ids)?
            .reshape((batch * seq, hidden))?;
        run_layers(
            &self.layers,
            &x,
            (batch, seq),
            Some(&bias),
            lengths.as_deref(),
        )
    }
}

impl std::fmt::Debug for MpnetModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MpnetModel")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Buckets from `rel_bucket` in the reference `verify_numpy.py`, by hand:
    /// |n| < 8 → exact; then log-spaced up to 128; negative relative
    /// positions (memory before context) in the upper half.
    #[test]
    fn buckets_match_the_reference_formula() {
        assert_eq!(relative_position_bucket(0, 32), 0);
        // memory after context: n = -rel < 0 → upper half
        assert_eq!(relative_position_bucket(1, 32), 17);
        assert_eq!(relative_position_bucket(-1, 32), 1);
        assert_eq!(relative_position_bucket(-7, 32), 7);
        // n = 8: 8 + floor(ln(1)/ln(16)*8) = 8
        assert_eq!(relative_position_bucket(-8, 32), 8);
        // n = 16: 8 + floor(ln 2 / ln 16 * 8) = 8 + 2
        assert_eq!(relative_position_bucket(-16, 32), 10);
        // n = 20: 8 + floor(ln 2.5 / ln 16 * 8) = 8 + floor(2.64) = 10
        assert_eq!(relative_position_bucket(-20, 32), 10);
        // saturates at half - 1
        assert_eq!(relative_position_bucket(-500, 32), 15);
        assert_eq!(relative_position_bucket(500, 32), 31);
    }
}

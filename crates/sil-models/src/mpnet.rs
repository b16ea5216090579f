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
//! The layers themselves are shared with BERT (`crate::encoder`).

use crate::encoder::{
    encode, forward_padded, load_encoder, AttentionBias, EncoderLayer, TokenEmbeddings,
    TransformerConfig, MPNET_NAMES,
};
use crate::linear::Precision;
use crate::Result;
use candle_core::Tensor;
use candle_nn::VarBuilder;
use serde::Deserialize;

/// The fields of MPNet's `config.json` this implementation reads.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Config {
    /// The fields every transformer encoder has.
    #[serde(flatten)]
    pub transformer: TransformerConfig,
    /// Padding token id (1); positions start at `pad_token_id + 1`.
    pub pad_token_id: u32,
    /// Buckets of the relative-position bias (32).
    #[serde(default = "default_buckets")]
    pub relative_attention_num_buckets: usize,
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

/// The MPNet transformer: token ids in, contextual hidden states out.
pub struct MpnetModel {
    embeddings: TokenEmbeddings,
    layers: Vec<EncoderLayer>,
    /// `[buckets × heads]` relative-position biases.
    relative_attention_bias: Vec<f32>,
    config: Config,
}

impl MpnetModel {
    /// Builds the model from weights named as in the sentence-transformers
    /// checkpoint (`embeddings.*`, `encoder.layer.N.*`, no `mpnet.` prefix;
    /// a prefixed checkpoint is accepted too).
    pub fn load(vb: VarBuilder, config: &Config, precision: Precision) -> Result<Self> {
        let t = &config.transformer;
        let (vb, layers) = load_encoder(vb, "mpnet", t, &MPNET_NAMES, precision)?;
        let relative_attention_bias = vb
            .pp("encoder.relative_attention_bias")
            .get(
                (config.relative_attention_num_buckets, t.num_attention_heads),
                "weight",
            )?
            .flatten_all()?
            .to_vec1()?;
        let embeddings = TokenEmbeddings::load(
            vb.pp("embeddings"),
            t.embedding_shape(config.pad_token_id as usize + 1, None),
        )?;
        Ok(Self {
            embeddings,
            layers,
            relative_attention_bias,
            config: config.clone(),
        })
    }

    /// The model's configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The relative-position bias of every head for sequences up to `seq`:
    /// query `i`'s score of key `j` gets the bias of the bucket of `j - i`.
    fn position_bias(&self, seq: usize) -> AttentionBias {
        let heads = self.config.transformer.num_attention_heads;
        let buckets = self.config.relative_attention_num_buckets;
        AttentionBias::new(heads, seq, |head, i, j| {
            let bucket = relative_position_bucket(j as i64 - i as i64, buckets);
            self.relative_attention_bias[bucket * heads + head]
        })
    }

    /// The hidden states of every sequence's tokens, one sequence after
    /// the other, `hidden_size` values a row.
    pub fn states(&self, sequences: &[&[u32]]) -> Result<Vec<f32>> {
        let longest = sequences.iter().map(|s| s.len()).max().unwrap_or(0);
        let bias = self.position_bias(longest);
        encode(&self.embeddings, &self.layers, sequences, Some(&bias))
    }

    /// Hidden states `(batch, seq, hidden)` for `input_ids` `(batch, seq)` (u32).
    /// `attention_mask` `(batch, seq)` is 1 for real tokens and 0 for
    /// padding, which must follow them (right padding); `None` means no
    /// padding. Padding's states are zeros.
    pub fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        forward_padded(
            input_ids,
            attention_mask,
            self.config.transformer.hidden_size,
            |s| self.states(s),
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

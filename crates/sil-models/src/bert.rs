//! BERT encoder (all-MiniLM-L6-v2) on candle: a serde [`Config`] mirroring
//! `config.json`, [`BertModel::load`], [`BertModel::forward`].
//!
//! It follows Hugging Face's `modeling_bert.py` (absolute positions from 0,
//! token-type embedding 0 added) and shares its layers with MPNet
//! ([`crate::encoder`]); candle-transformers' BERT gives the same numbers but
//! ran ~1.5× slower on short commands here (unfused projections, batched
//! small matrix products).

use crate::encoder::{
    load_encoder, padding_bias, prefix_lengths, run_layers, EncoderLayer, LayerShape, BERT_NAMES,
};
use crate::linear::Precision;
use crate::Result;
use candle_core::{Device, Module, Tensor};
use candle_nn::{embedding, layer_norm, Embedding, LayerNorm, VarBuilder};
use serde::Deserialize;

/// The fields of BERT's `config.json` this implementation reads.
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
    /// Rows of the token-type table.
    pub type_vocab_size: usize,
    /// LayerNorm epsilon (1e-12 for MiniLM).
    pub layer_norm_eps: f64,
    /// Padding token id (0).
    #[serde(default)]
    pub pad_token_id: u32,
    /// Activation; only the exact erf GELU (`"gelu"`) is supported.
    pub hidden_act: String,
}

/// The BERT transformer: token ids in, contextual hidden states out.
pub struct BertModel {
    word_embeddings: Embedding,
    position_embeddings: Embedding,
    token_type_embedding: Tensor,
    embeddings_norm: LayerNorm,
    layers: Vec<EncoderLayer>,
    config: Config,
}

impl BertModel {
    /// Builds the model from weights named as in the sentence-transformers
    /// checkpoint (`embeddings.*`, `encoder.layer.N.*`; a `bert.` prefix is accepted).
    pub fn load(vb: VarBuilder, config: &Config, precision: Precision) -> Result<Self> {
        let h = config.hidden_size;
        let shape = LayerShape {
            hidden: h,
            heads: config.num_attention_heads,
            intermediate: config.intermediate_size,
            eps: config.layer_norm_eps,
        };
        let (vb, layers) = load_encoder(
            vb,
            "bert",
            &config.hidden_act,
            config.num_hidden_layers,
            shape,
            &BERT_NAMES,
            precision,
        )?;
        let e = vb.pp("embeddings");
        let token_types = e
            .pp("token_type_embeddings")
            .get((config.type_vocab_size, h), "weight")?;
        Ok(Self {
            word_embeddings: embedding(config.vocab_size, h, e.pp("word_embeddings"))?,
            position_embeddings: embedding(
                config.max_position_embeddings,
                h,
                e.pp("position_embeddings"),
            )?,
            token_type_embedding: token_types.get(0)?,
            embeddings_norm: layer_norm(h, config.layer_norm_eps, e.pp("LayerNorm"))?,
            layers,
            config: config.clone(),
        })
    }

    /// The model's configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Hidden states `(batch, seq, hidden)` for `input_ids` `(batch, seq)` (u32),
    /// all of token type 0. `attention_mask` `(batch, seq)` is 1 for real tokens
    /// and 0 for padding; `None` means no padding.
    pub fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        let (batch, seq) = input_ids.dims2()?;
        let hidden = self.config.hidden_size;
        let device: &Device = input_ids.device();
        let positions = Tensor::arange(0u32, seq as u32, device)?;
        let x = self
            .word_embeddings
            .forward(input_ids)?
            .broadcast_add(&self.position_embeddings.forward(&positions)?)?
            .broadcast_add(&self.token_type_embedding)?;
        let x = self
            .embeddings_norm
            .forward(&x)?
            .reshape((batch * seq, hidden))?;
        // A right-padded batch computes its real tokens only; any other
        // mask is applied as a bias.
        let lengths = attention_mask.map(prefix_lengths).transpose()?.flatten();
        let bias = match (attention_mask, &lengths) {
            (Some(mask), None) => Some(padding_bias(mask)?),
            _ => None,
        };
        run_layers(
            &self.layers,
            &x,
            (batch, seq),
            bias.as_ref(),
            lengths.as_deref(),
        )
    }
}

impl std::fmt::Debug for BertModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BertModel")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

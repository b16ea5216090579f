//! BERT encoder (all-MiniLM-L6-v2) on candle: a serde [`Config`] mirroring
//! `config.json`, [`BertModel::load`], [`BertModel::forward`].
//!
//! It follows Hugging Face's `modeling_bert.py` (absolute positions from 0,
//! token-type embedding 0 added) and shares its layers with MPNet
//! (`crate::encoder`); candle-transformers' BERT gives the same numbers but
//! ran ~1.5× slower on short commands here (unfused projections, batched
//! small matrix products).

use crate::encoder::{
    encode, forward_padded, load_encoder, EncoderLayer, TokenEmbeddings, TransformerConfig,
    BERT_NAMES,
};
use crate::linear::Precision;
use crate::Result;
use candle_core::Tensor;
use candle_nn::VarBuilder;
use serde::Deserialize;

/// The fields of BERT's `config.json` this implementation reads.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Config {
    /// The fields every transformer encoder has.
    #[serde(flatten)]
    pub transformer: TransformerConfig,
    /// Rows of the token-type table.
    pub type_vocab_size: usize,
    /// Padding token id (0).
    #[serde(default)]
    pub pad_token_id: u32,
}

/// The BERT transformer: token ids in, contextual hidden states out.
pub struct BertModel {
    embeddings: TokenEmbeddings,
    layers: Vec<EncoderLayer>,
    config: Config,
}

impl BertModel {
    /// Builds the model from weights named as in the sentence-transformers
    /// checkpoint (`embeddings.*`, `encoder.layer.N.*`; a `bert.` prefix is accepted).
    pub fn load(vb: VarBuilder, config: &Config, precision: Precision) -> Result<Self> {
        let t = &config.transformer;
        let (vb, layers) = load_encoder(vb, "bert", t, &BERT_NAMES, precision)?;
        let embeddings = TokenEmbeddings::load(
            vb.pp("embeddings"),
            t.embedding_shape(0, Some(config.type_vocab_size)),
        )?;
        Ok(Self {
            embeddings,
            layers,
            config: config.clone(),
        })
    }

    /// The model's configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The hidden states of every sequence's tokens (all of token type 0),
    /// one sequence after the other, `hidden_size` values a row.
    pub fn states(&self, sequences: &[&[u32]]) -> Result<Vec<f32>> {
        encode(&self.embeddings, &self.layers, sequences, None)
    }

    /// Hidden states `(batch, seq, hidden)` for `input_ids` `(batch, seq)`
    /// (u32), all of token type 0. `attention_mask` `(batch, seq)` is 1 for
    /// real tokens and 0 for padding, which must follow them (right
    /// padding); `None` means no padding. Padding's states are zeros.
    pub fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        forward_padded(
            input_ids,
            attention_mask,
            self.config.transformer.hidden_size,
            |s| self.states(s),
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

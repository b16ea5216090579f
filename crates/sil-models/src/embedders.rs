//! The two sentence embedders of SIL: [`Mpnet`] and [`Bert`] (MiniLM).

use crate::mpnet::{Config as MpnetConfig, MpnetModel};
use crate::sentence::{SentenceEmbedder, TransformerEncoder};
use crate::store::ModelId;
use crate::weights::load_f32_tensors;
use crate::{Error, Result};
use candle_core::{DType, Device, Tensor};
use candle_nn::VarBuilder;
use candle_transformers::models::bert::{BertModel, Config as BertConfig};
use std::path::Path;

/// all-mpnet-base-v2: 768-d sentence embeddings, the input of the latent encoder φ.
pub type Mpnet = SentenceEmbedder<MpnetModel>;

/// all-MiniLM-L6-v2: 384-d sentence embeddings for similarity (retrieval, dispersion).
pub type Bert = SentenceEmbedder<BertEncoder>;

fn read_config<T: serde::de::DeserializeOwned>(dir: &Path) -> Result<T> {
    let path = dir.join("config.json");
    let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
    serde_json::from_slice(&bytes).map_err(|e| Error::BadModelFile {
        path,
        detail: e.to_string(),
    })
}

fn var_builder(dir: &Path, device: &Device) -> Result<VarBuilder<'static>> {
    let tensors = load_f32_tensors(&dir.join("model.safetensors"), device)?;
    Ok(VarBuilder::from_tensors(tensors, DType::F32, device))
}

/// Wraps a loader's tensor errors with the weights file they came from.
fn in_weights<T>(dir: &Path, r: Result<T>) -> Result<T> {
    r.map_err(|e| match e {
        Error::Candle(c) => Error::BadModelFile {
            path: dir.join("model.safetensors"),
            detail: c.to_string(),
        },
        other => other,
    })
}

impl TransformerEncoder for MpnetModel {
    const MODEL: ModelId = ModelId::Mpnet;

    fn load(dir: &Path, device: &Device) -> Result<Self> {
        let config: MpnetConfig = read_config(dir)?;
        let vb = var_builder(dir, device)?;
        in_weights(dir, MpnetModel::load(vb, &config))
    }

    fn hidden_size(&self) -> usize {
        self.config().hidden_size
    }

    fn pad_id(&self) -> u32 {
        self.config().pad_token_id
    }

    fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        MpnetModel::forward(self, input_ids, attention_mask)
    }
}

/// candle-transformers' BERT with the fields the pipeline needs.
pub struct BertEncoder {
    model: BertModel,
    hidden_size: usize,
    pad_id: u32,
}

impl TransformerEncoder for BertEncoder {
    const MODEL: ModelId = ModelId::Minilm;

    fn load(dir: &Path, device: &Device) -> Result<Self> {
        let config: BertConfig = read_config(dir)?;
        let pad_id = config.pad_token_id as u32;
        let vb = var_builder(dir, device)?;
        let model = in_weights(dir, BertModel::load(vb, &config).map_err(Error::from))?;
        Ok(Self {
            model,
            hidden_size: config.hidden_size,
            pad_id,
        })
    }

    fn hidden_size(&self) -> usize {
        self.hidden_size
    }

    fn pad_id(&self) -> u32 {
        self.pad_id
    }

    fn forward(&self, input_ids: &Tensor, attention_mask: Option<&Tensor>) -> Result<Tensor> {
        let token_type_ids = input_ids.zeros_like()?;
        Ok(self
            .model
            .forward(input_ids, &token_type_ids, attention_mask)?)
    }
}

//! The two sentence embedders of SIL: [`Mpnet`] and [`Bert`] (MiniLM).

use crate::bert::{BertModel, Config as BertConfig};
use crate::linear::Precision;
use crate::mpnet::{Config as MpnetConfig, MpnetModel};
use crate::sentence::{read_json, SentenceEmbedder, TransformerEncoder};
use crate::store::ModelId;
use crate::weights::SafetensorsFile;
use crate::{Error, Result};
use candle_core::{DType, Device};
use candle_nn::VarBuilder;
use std::path::Path;

/// all-mpnet-base-v2: 768-d sentence embeddings, the input of the latent encoder φ.
pub type Mpnet = SentenceEmbedder<MpnetModel>;

/// all-MiniLM-L6-v2: 384-d sentence embeddings for similarity (retrieval, dispersion).
pub type Bert = SentenceEmbedder<BertModel>;

fn read_config<T: serde::de::DeserializeOwned>(dir: &Path) -> Result<T> {
    read_json(&dir.join("config.json"))
}

fn var_builder(dir: &Path, device: &Device) -> Result<VarBuilder<'static>> {
    let file = SafetensorsFile::open(&dir.join("model.safetensors"))?;
    Ok(VarBuilder::from_backend(
        Box::new(file),
        DType::F32,
        device.clone(),
    ))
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

    fn load(dir: &Path, device: &Device, precision: Precision) -> Result<Self> {
        let config: MpnetConfig = read_config(dir)?;
        let vb = var_builder(dir, device)?;
        in_weights(dir, MpnetModel::load(vb, &config, precision))
    }

    fn hidden_size(&self) -> usize {
        self.config().transformer.hidden_size
    }

    fn states(&self, sequences: &[&[u32]]) -> Result<Vec<f32>> {
        MpnetModel::states(self, sequences)
    }
}

impl TransformerEncoder for BertModel {
    const MODEL: ModelId = ModelId::Minilm;

    fn load(dir: &Path, device: &Device, precision: Precision) -> Result<Self> {
        let config: BertConfig = read_config(dir)?;
        let vb = var_builder(dir, device)?;
        in_weights(dir, BertModel::load(vb, &config, precision))
    }

    fn hidden_size(&self) -> usize {
        self.config().transformer.hidden_size
    }

    fn states(&self, sequences: &[&[u32]]) -> Result<Vec<f32>> {
        BertModel::states(self, sequences)
    }
}

//! Checkpoints of φ's training state: parameters, Adam moments, BatchNorm
//! statistics and EWC tasks in one safetensors file, plus a JSON manifest.
//!
//! Writes are atomic: each file is written under a temporary name, synced
//! and renamed; the manifest (which carries the SHA-256 of the tensor file)
//! is renamed last, so a checkpoint exists only once it is complete. Resuming
//! takes the newest checkpoint whose manifest parses and whose tensor file
//! matches its hash and shapes; a corrupt or truncated one is reported and
//! the previous one is used — never a silent re-initialisation.

use super::network::Phi;
use super::train::{EwcTask, TrainConfig, Trainer};
use crate::store::verify::{hash_file, hex};
use crate::{Error, Result};
use candle_core::{Device, Tensor};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Version of the checkpoint layout.
const FORMAT: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
struct Manifest {
    format: u32,
    step: u64,
    tasks: usize,
    tensors: String,
    sha256: String,
}

fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension(format!(
        "{}.tmp",
        path.extension().and_then(|e| e.to_str()).unwrap_or("")
    ));
    let mut f = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    f.write_all(bytes).map_err(|e| Error::io(&tmp, e))?;
    f.sync_all().map_err(|e| Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

fn tensor(v: &[f32], shape: &[usize]) -> Result<Tensor> {
    Ok(Tensor::from_slice(v, shape, &Device::Cpu)?)
}

impl Trainer {
    /// Writes a checkpoint into `dir` (created if missing); returns the manifest's path.
    pub fn save_checkpoint(&self, dir: &Path) -> Result<PathBuf> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let state = self.optimizer_state();
        let (m, v, t, tasks) = (state.m, state.v, state.t, state.tasks);
        let mut map: HashMap<String, Tensor> = HashMap::new();
        for (i, (name, var)) in self.phi().params().iter().enumerate() {
            let shape = var.as_tensor().dims().to_vec();
            map.insert(format!("param/{name}"), var.as_tensor().clone());
            map.insert(format!("adam_m/{name}"), tensor(&m[i], &shape)?);
            map.insert(format!("adam_v/{name}"), tensor(&v[i], &shape)?);
            for (k, task) in tasks.iter().enumerate() {
                map.insert(
                    format!("ewc/{k}/theta/{name}"),
                    tensor(&task.theta[i], &shape)?,
                );
                map.insert(
                    format!("ewc/{k}/fisher/{name}"),
                    tensor(&task.fisher[i], &shape)?,
                );
            }
        }
        for (i, (mean, var)) in self.phi().batch_norm_stats().iter().enumerate() {
            map.insert(format!("bn{}/mean", i + 1), tensor(mean, &[mean.len()])?);
            map.insert(format!("bn{}/var", i + 1), tensor(var, &[var.len()])?);
        }
        let stem = format!("phi-{t:010}");
        let tensors = dir.join(format!("{stem}.safetensors"));
        let tmp = dir.join(format!("{stem}.safetensors.tmp"));
        candle_core::safetensors::save(&map, &tmp)?;
        std::fs::File::open(&tmp)
            .and_then(|f| f.sync_all())
            .map_err(|e| Error::io(&tmp, e))?;
        std::fs::rename(&tmp, &tensors).map_err(|e| Error::io(&tensors, e))?;
        let bytes = std::fs::read(&tensors).map_err(|e| Error::io(&tensors, e))?;
        let manifest = Manifest {
            format: FORMAT,
            step: t,
            tasks: tasks.len(),
            tensors: format!("{stem}.safetensors"),
            sha256: hex(&Sha256::digest(&bytes)),
        };
        let path = dir.join(format!("{stem}.json"));
        let json =
            serde_json::to_vec_pretty(&manifest).map_err(|e| Error::Invalid(e.to_string()))?;
        write_atomic(&path, &json)?;
        Ok(path)
    }

    /// Resumes from the newest valid checkpoint in `dir`; `Ok(None)` when there
    /// is none. Invalid checkpoints are skipped with a warning naming them.
    pub fn resume(dir: &Path, seed: u64, config: TrainConfig) -> Result<Option<(Self, PathBuf)>> {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return Ok(None);
        };
        let mut manifests: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        manifests.sort();
        for path in manifests.into_iter().rev() {
            match Self::load_checkpoint(&path, seed, config.clone()) {
                Ok(trainer) => return Ok(Some((trainer, path))),
                Err(e) => tracing::warn!("skipping checkpoint {}: {e}", path.display()),
            }
        }
        Ok(None)
    }

    fn load_checkpoint(manifest_path: &Path, seed: u64, config: TrainConfig) -> Result<Self> {
        let bad = |detail: String| Error::BadModelFile {
            path: manifest_path.to_path_buf(),
            detail,
        };
        let text = std::fs::read(manifest_path).map_err(|e| Error::io(manifest_path, e))?;
        let m: Manifest = serde_json::from_slice(&text).map_err(|e| bad(e.to_string()))?;
        if m.format != FORMAT {
            return Err(bad(format!(
                "checkpoint format {} (this build reads {FORMAT})",
                m.format
            )));
        }
        let dir = manifest_path.parent().unwrap_or_else(|| Path::new("."));
        let tensors_path = dir.join(&m.tensors);
        let actual = hash_file(&tensors_path, &indicatif::ProgressBar::hidden())?;
        if actual != m.sha256 {
            return Err(bad(format!(
                "{} does not match its recorded hash",
                m.tensors
            )));
        }
        let map = crate::weights::load_f32_tensors(&tensors_path, &Device::Cpu)?;
        let get = |key: &str| -> Result<Vec<f32>> {
            map.get(key)
                .ok_or_else(|| bad(format!("missing tensor {key}")))?
                .flatten_all()
                .and_then(|t| t.to_vec1::<f32>())
                .map_err(Error::from)
        };
        let phi = Phi::new(seed)?;
        let (mut adam_m, mut adam_v) = (Vec::new(), Vec::new());
        let mut tasks: Vec<EwcTask> = (0..m.tasks)
            .map(|_| EwcTask {
                theta: Vec::new(),
                fisher: Vec::new(),
            })
            .collect();
        for (name, var) in phi.params() {
            let shape = var.as_tensor().shape().clone();
            let values = get(&format!("param/{name}"))?;
            if values.len() != shape.elem_count() {
                return Err(bad(format!("tensor param/{name} has the wrong size")));
            }
            var.set(&Tensor::from_vec(values, shape, &Device::Cpu)?)?;
            adam_m.push(get(&format!("adam_m/{name}"))?);
            adam_v.push(get(&format!("adam_v/{name}"))?);
            for (k, task) in tasks.iter_mut().enumerate() {
                task.theta.push(get(&format!("ewc/{k}/theta/{name}"))?);
                task.fisher.push(get(&format!("ewc/{k}/fisher/{name}"))?);
            }
        }
        phi.set_batch_norm_stats([
            (get("bn1/mean")?, get("bn1/var")?),
            (get("bn2/mean")?, get("bn2/var")?),
        ])?;
        Trainer::from_state(phi, config, adam_m, adam_v, m.step, tasks)
    }
}

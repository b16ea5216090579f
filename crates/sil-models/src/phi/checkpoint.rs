//! Checkpoints of φ's training state: parameters, Adam moments, BatchNorm
//! statistics and the EWC sums in one safetensors file, plus a JSON manifest.
//!
//! Format 2 stores EWC as its sums S and T (`ewc/s/…`, `ewc/t/…`) with C in
//! the manifest, so a checkpoint's size does not grow with the number of
//! consolidated tasks. Format 1 (each task's θ* and F under `ewc/K/…`) still
//! loads: its tasks are folded into the sums as they were consolidated.
//!
//! Writes are atomic: each file is written under a temporary name, synced
//! and renamed; the manifest (which carries the SHA-256 of the tensor file)
//! is renamed last, so a checkpoint exists only once it is complete. Resuming
//! takes the newest checkpoint whose manifest parses and whose tensor file
//! matches its hash and shapes; a corrupt or truncated one is reported and
//! the previous one is used — never a silent re-initialisation.

use super::network::Phi;
use super::train::{EwcSums, TrainConfig, Trainer};
use crate::store::verify::{hash_file, hex};
use crate::{Error, Result};
use candle_core::{Device, Tensor};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Version of the checkpoint layout written.
const FORMAT: u32 = 2;

/// The first layout: each EWC task's θ* and F.
const FORMAT_PER_TASK: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
struct Manifest {
    format: u32,
    step: u64,
    /// Consolidated EWC tasks.
    tasks: usize,
    /// C = Σ_k Σ_i F_k θ*_k² (format 2).
    #[serde(default)]
    ewc_c: f64,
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

/// A checkpoint as its two files' contents, to keep elsewhere (a fleet's
/// database) and write back into a checkpoint folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CheckpointFiles {
    /// The stem of both files (`phi-<step>`).
    pub name: String,
    /// The manifest (JSON).
    pub manifest: Vec<u8>,
    /// The tensors (safetensors).
    pub tensors: Vec<u8>,
}

impl CheckpointFiles {
    /// Reads the checkpoint whose manifest is at `manifest_path`.
    pub fn read(manifest_path: &Path) -> Result<Self> {
        let bad = |detail: String| Error::BadModelFile {
            path: manifest_path.to_path_buf(),
            detail,
        };
        let name = manifest_path
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| bad("not a checkpoint's manifest".into()))?
            .to_string();
        let manifest = std::fs::read(manifest_path).map_err(|e| Error::io(manifest_path, e))?;
        let m: Manifest = serde_json::from_slice(&manifest).map_err(|e| bad(e.to_string()))?;
        let dir = manifest_path.parent().unwrap_or_else(|| Path::new("."));
        let path = dir.join(&m.tensors);
        let tensors = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
        Ok(Self {
            name,
            manifest,
            tensors,
        })
    }

    /// Writes the checkpoint into `dir` (tensors first, the manifest last,
    /// each atomically); returns the manifest's path. A name that is not a
    /// checkpoint's (`phi-` and digits) or a manifest naming other tensors
    /// is refused: the files may come from elsewhere.
    pub fn write_into(&self, dir: &Path) -> Result<PathBuf> {
        let bad = |detail: String| Error::BadModelFile {
            path: dir.join(&self.name),
            detail,
        };
        let digits = self.name.strip_prefix("phi-").unwrap_or_default();
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad("not a checkpoint's name".into()));
        }
        let m: Manifest = serde_json::from_slice(&self.manifest).map_err(|e| bad(e.to_string()))?;
        let tensors = format!("{}.safetensors", self.name);
        if m.tensors != tensors {
            return Err(bad(format!("the manifest names {:?}", m.tensors)));
        }
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        write_atomic(&dir.join(tensors), &self.tensors)?;
        let path = dir.join(format!("{}.json", self.name));
        write_atomic(&path, &self.manifest)?;
        Ok(path)
    }
}

impl Trainer {
    /// Writes a checkpoint into `dir` (created if missing); returns the manifest's path.
    pub fn save_checkpoint(&self, dir: &Path) -> Result<PathBuf> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let state = self.optimizer_state();
        let (m, v, t, ewc) = (state.m, state.v, state.t, state.ewc);
        let (s_sums, t_sums, c) = ewc.parts();
        let mut map: HashMap<String, Tensor> = HashMap::new();
        for (i, (name, var)) in self.phi().params().iter().enumerate() {
            let shape = var.as_tensor().dims().to_vec();
            map.insert(format!("param/{name}"), var.as_tensor().clone());
            map.insert(format!("adam_m/{name}"), tensor(&m[i], &shape)?);
            map.insert(format!("adam_v/{name}"), tensor(&v[i], &shape)?);
            if let (Some(s), Some(t)) = (s_sums.get(i), t_sums.get(i)) {
                map.insert(format!("ewc/s/{name}"), tensor(s, &shape)?);
                map.insert(format!("ewc/t/{name}"), tensor(t, &shape)?);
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
            tasks: ewc.tasks(),
            ewc_c: c,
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

    pub(crate) fn load_checkpoint(
        manifest_path: &Path,
        seed: u64,
        config: TrainConfig,
    ) -> Result<Self> {
        let bad = |detail: String| Error::BadModelFile {
            path: manifest_path.to_path_buf(),
            detail,
        };
        let text = std::fs::read(manifest_path).map_err(|e| Error::io(manifest_path, e))?;
        let m: Manifest = serde_json::from_slice(&text).map_err(|e| bad(e.to_string()))?;
        if m.format != FORMAT && m.format != FORMAT_PER_TASK {
            return Err(bad(format!(
                "checkpoint format {} (this build reads {FORMAT_PER_TASK} and {FORMAT})",
                m.format
            )));
        }
        if !m.ewc_c.is_finite() {
            return Err(bad("the EWC constant is not finite".into()));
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
        // A checkpoint whose hash matches can still hold NaN (written after
        // a step that diverged): it is skipped like a damaged one.
        let get = |key: &str| -> Result<Vec<f32>> {
            let values = map
                .get(key)
                .ok_or_else(|| bad(format!("missing tensor {key}")))?
                .flatten_all()
                .and_then(|t| t.to_vec1::<f32>())
                .map_err(Error::from)?;
            if values.iter().any(|v| !v.is_finite()) {
                return Err(bad(format!("tensor {key} holds NaN or infinity")));
            }
            Ok(values)
        };
        // A tensor that must hold `n` values (one of φ's parameter shapes).
        let sized = |key: String, n: usize| -> Result<Vec<f32>> {
            let values = get(&key)?;
            if values.len() != n {
                return Err(bad(format!("tensor {key} has the wrong size")));
            }
            Ok(values)
        };
        let phi = Phi::new(seed)?;
        let (mut adam_m, mut adam_v) = (Vec::new(), Vec::new());
        // Format 1: every task's θ* and F, per parameter tensor.
        let per_task = if m.format == FORMAT_PER_TASK {
            m.tasks
        } else {
            0
        };
        let mut thetas: Vec<Vec<Vec<f32>>> = vec![Vec::new(); per_task];
        let mut fishers: Vec<Vec<Vec<f32>>> = vec![Vec::new(); per_task];
        let sums = m.format == FORMAT && m.tasks > 0;
        let (mut s_sums, mut t_sums) = (Vec::new(), Vec::new());
        for (name, var) in phi.params() {
            let shape = var.as_tensor().shape().clone();
            let n = shape.elem_count();
            let values = sized(format!("param/{name}"), n)?;
            var.set(&Tensor::from_vec(values, shape, &Device::Cpu)?)?;
            adam_m.push(get(&format!("adam_m/{name}"))?);
            adam_v.push(get(&format!("adam_v/{name}"))?);
            for k in 0..per_task {
                thetas[k].push(sized(format!("ewc/{k}/theta/{name}"), n)?);
                fishers[k].push(sized(format!("ewc/{k}/fisher/{name}"), n)?);
            }
            if sums {
                s_sums.push(get(&format!("ewc/s/{name}"))?);
                t_sums.push(get(&format!("ewc/t/{name}"))?);
            }
        }
        // The sums' sizes are checked by `from_state`, like Adam's moments.
        let ewc = if sums {
            EwcSums::from_parts(m.tasks, s_sums, t_sums, m.ewc_c)
        } else {
            let mut ewc = EwcSums::default();
            for (theta, fisher) in thetas.iter().zip(&fishers) {
                ewc.add(theta, fisher);
            }
            ewc
        };
        phi.set_batch_norm_stats([
            (get("bn1/mean")?, get("bn1/var")?),
            (get("bn2/mean")?, get("bn2/var")?),
        ])?;
        Trainer::from_state(phi, config, adam_m, adam_v, m.step, ewc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A format-1 checkpoint (each task's θ* and F), written as the first
    /// layout wrote it, resumes with the same EWC sums as folding its tasks.
    #[test]
    fn per_task_checkpoints_still_load_as_sums() {
        let dir = tempfile::tempdir().unwrap();
        let trainer = Trainer::new(Phi::new(3).unwrap(), TrainConfig::default()).unwrap();
        let params = trainer.phi().params();
        let task = |k: usize| -> (Vec<Vec<f32>>, Vec<Vec<f32>>) {
            params
                .iter()
                .map(|(_, var)| {
                    let n = var.as_tensor().elem_count();
                    let theta = (0..n).map(|j| ((j * 31 + k * 7) % 97) as f32 / 97.0 - 0.5);
                    let fisher = (0..n).map(|j| ((j * 17 + k * 5) % 89) as f32 / 44.5);
                    (theta.collect(), fisher.collect())
                })
                .unzip()
        };
        let tasks = [task(0), task(1)];
        let mut map: HashMap<String, Tensor> = HashMap::new();
        for (i, (name, var)) in params.iter().enumerate() {
            let shape = var.as_tensor().dims().to_vec();
            let zeros = vec![0.0; var.as_tensor().elem_count()];
            map.insert(format!("param/{name}"), var.as_tensor().clone());
            map.insert(format!("adam_m/{name}"), tensor(&zeros, &shape).unwrap());
            map.insert(format!("adam_v/{name}"), tensor(&zeros, &shape).unwrap());
            for (k, (theta, fisher)) in tasks.iter().enumerate() {
                map.insert(
                    format!("ewc/{k}/theta/{name}"),
                    tensor(&theta[i], &shape).unwrap(),
                );
                map.insert(
                    format!("ewc/{k}/fisher/{name}"),
                    tensor(&fisher[i], &shape).unwrap(),
                );
            }
        }
        for (i, (mean, var)) in trainer.phi().batch_norm_stats().iter().enumerate() {
            map.insert(
                format!("bn{}/mean", i + 1),
                tensor(mean, &[mean.len()]).unwrap(),
            );
            map.insert(
                format!("bn{}/var", i + 1),
                tensor(var, &[var.len()]).unwrap(),
            );
        }
        let tensors = dir.path().join("phi-0000000000.safetensors");
        candle_core::safetensors::save(&map, &tensors).unwrap();
        let sha256 = hex(&Sha256::digest(std::fs::read(&tensors).unwrap()));
        let manifest = serde_json::json!({"format": 1, "step": 0, "tasks": 2,
            "tensors": "phi-0000000000.safetensors", "sha256": sha256});
        std::fs::write(dir.path().join("phi-0000000000.json"), manifest.to_string()).unwrap();

        let (resumed, _) = Trainer::resume(dir.path(), 3, TrainConfig::default())
            .unwrap()
            .unwrap();
        let mut want = EwcSums::default();
        for (theta, fisher) in &tasks {
            want.add(theta, fisher);
        }
        assert_eq!(resumed.ewc(), &want);
        assert_eq!(resumed.ewc().tasks(), 2);
    }
}

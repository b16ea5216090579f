//! Loading a safetensors file tensor by tensor.
//!
//! Reading the whole file first (as `candle_core::safetensors::load` does)
//! holds the file and its tensors in memory at once — 880 MB at peak for
//! MPNet. Here each tensor is read from its offset when the model asks for
//! it, so a model that packs its weights as it loads them (the encoders'
//! linear layers, [`crate::linear`]) peaks at its packed size plus one
//! tensor as the file holds it.
//! The header is checked against the file's real length, so a truncated or
//! corrupt file is an error, never a panic or a garbage tensor.

use crate::{Error, Result};
use candle_core::{DType, Device, Shape, Tensor};
use candle_nn::var_builder::SimpleBackend;
use serde::Deserialize;
use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Headers above this size are refused (the format's own limit is 100 MB).
const MAX_HEADER_BYTES: u64 = 100 << 20;

#[derive(Debug, Deserialize)]
struct TensorInfo {
    dtype: String,
    shape: Vec<usize>,
    data_offsets: [u64; 2],
}

/// A safetensors file whose header was checked against its length; its `F32`
/// tensors are read one at a time, when asked for (other dtypes, such as the
/// `I64` position-id buffer of BERT checkpoints, are skipped).
///
/// As a [`VarBuilder`](candle_nn::VarBuilder) backend it lets a model pack
/// each weight as it is loaded: only the packed copies stay, so the peak is
/// the model as it runs plus one tensor as the file holds it.
pub struct SafetensorsFile {
    path: PathBuf,
    file: Mutex<File>,
    data_start: u64,
    /// Every `F32` tensor, by name.
    tensors: BTreeMap<String, TensorInfo>,
}

impl SafetensorsFile {
    /// Opens and checks `path`: the header must be valid JSON describing
    /// exactly the bytes that follow it, each tensor's bytes matching its shape.
    pub fn open(path: &Path) -> Result<Self> {
        let bad = |detail: String| Error::BadModelFile {
            path: path.to_path_buf(),
            detail,
        };
        let mut file = File::open(path).map_err(|e| Error::io(path, e))?;
        let file_len = file.metadata().map_err(|e| Error::io(path, e))?.len();
        let mut len_bytes = [0u8; 8];
        file.read_exact(&mut len_bytes)
            .map_err(|_| bad("too short for a safetensors header".into()))?;
        let header_len = u64::from_le_bytes(len_bytes);
        if header_len > MAX_HEADER_BYTES || 8 + header_len > file_len {
            return Err(bad(format!(
                "header length {header_len} does not fit a {file_len}-byte file"
            )));
        }
        let mut header = vec![0u8; header_len as usize];
        file.read_exact(&mut header)
            .map_err(|e| Error::io(path, e))?;
        let mut entries: BTreeMap<String, serde_json::Value> = serde_json::from_slice(&header)
            .map_err(|e| bad(format!("header is not valid JSON: {e}")))?;
        entries.remove("__metadata__");
        let data_start = 8 + header_len;
        let data_len = file_len - data_start;
        let mut tensors = BTreeMap::new();
        let mut data_end = 0;
        for (name, v) in entries {
            let info: TensorInfo =
                serde_json::from_value(v).map_err(|e| bad(format!("tensor {name}: {e}")))?;
            let [begin, end] = info.data_offsets;
            let elem_size = match info.dtype.as_str() {
                "F32" | "I32" | "U32" => 4,
                "F64" | "I64" | "U64" => 8,
                "F16" | "BF16" | "I16" | "U16" => 2,
                "I8" | "U8" | "BOOL" => 1,
                other => return Err(bad(format!("tensor {name}: unsupported dtype {other}"))),
            };
            let numel: u64 = info.shape.iter().map(|&d| d as u64).product();
            if begin > end || end - begin != numel * elem_size {
                return Err(bad(format!(
                    "tensor {name}: offsets {begin}..{end} do not match shape {:?}",
                    info.shape
                )));
            }
            data_end = data_end.max(end);
            if info.dtype == "F32" {
                tensors.insert(name, info);
            }
        }
        if data_end != data_len {
            return Err(bad(format!(
                "header describes {data_end} bytes of tensor data but the file holds {data_len} (truncated or corrupt)"
            )));
        }
        Ok(Self {
            path: path.to_path_buf(),
            file: Mutex::new(file),
            data_start,
            tensors,
        })
    }

    /// Names of the `F32` tensors.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.tensors.keys().map(String::as_str)
    }

    /// Reads the `F32` tensor `name` from the file; `None` when there is none.
    pub fn read(&self, name: &str, device: &Device) -> Result<Option<Tensor>> {
        let Some(info) = self.tensors.get(name) else {
            return Ok(None);
        };
        let [begin, end] = info.data_offsets;
        let mut buf = vec![0u8; (end - begin) as usize];
        {
            let mut file = self.file.lock().unwrap_or_else(|e| e.into_inner());
            file.seek(SeekFrom::Start(self.data_start + begin))
                .and_then(|_| file.read_exact(&mut buf))
                .map_err(|e| Error::io(&self.path, e))?;
        }
        Ok(Some(Tensor::from_raw_buffer(
            &buf,
            DType::F32,
            &info.shape,
            device,
        )?))
    }
}

impl SimpleBackend for SafetensorsFile {
    fn get(
        &self,
        shape: Shape,
        name: &str,
        _: candle_nn::Init,
        dtype: DType,
        device: &Device,
    ) -> candle_core::Result<Tensor> {
        let tensor = self.get_unchecked(name, dtype, device)?;
        if tensor.shape() != &shape {
            return Err(candle_core::Error::UnexpectedShape {
                msg: format!("shape mismatch for {name}"),
                expected: shape,
                got: tensor.shape().clone(),
            });
        }
        Ok(tensor)
    }

    fn get_unchecked(
        &self,
        name: &str,
        dtype: DType,
        device: &Device,
    ) -> candle_core::Result<Tensor> {
        let tensor = self
            .read(name, device)
            .map_err(|e| candle_core::Error::Msg(e.to_string()))?
            .ok_or_else(|| candle_core::Error::CannotFindTensor {
                path: name.to_string(),
            })?;
        tensor.to_dtype(dtype)
    }

    fn contains_tensor(&self, name: &str) -> bool {
        self.tensors.contains_key(name)
    }
}

/// Loads every `F32` tensor of a safetensors file (see [`SafetensorsFile`]).
pub fn load_f32_tensors(path: &Path, device: &Device) -> Result<HashMap<String, Tensor>> {
    let file = SafetensorsFile::open(path)?;
    file.names()
        .map(|name| {
            let tensor = file.read(name, device)?.ok_or_else(|| {
                Error::Invalid(format!("tensor {name} vanished from {}", path.display()))
            })?;
            Ok((name.to_string(), tensor))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn write_file(header: &str, data: &[u8]) -> tempfile::NamedTempFile {
        let mut f = tempfile::NamedTempFile::new().unwrap();
        f.write_all(&(header.len() as u64).to_le_bytes()).unwrap();
        f.write_all(header.as_bytes()).unwrap();
        f.write_all(data).unwrap();
        f
    }

    #[test]
    fn loads_f32_and_skips_i64() {
        let data: Vec<u8> = [1.0f32, 2.0, 3.0, 4.0]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .chain(7i64.to_le_bytes())
            .collect();
        let header = r#"{"w":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},"ids":{"dtype":"I64","shape":[1],"data_offsets":[16,24]},"__metadata__":{"format":"pt"}}"#;
        let f = write_file(header, &data);
        let t = load_f32_tensors(f.path(), &Device::Cpu).unwrap();
        assert_eq!(t.len(), 1);
        assert_eq!(
            t["w"].to_vec2::<f32>().unwrap(),
            vec![vec![1.0, 2.0], vec![3.0, 4.0]]
        );
    }

    #[test]
    fn truncated_file_is_an_error() {
        let header = r#"{"w":{"dtype":"F32","shape":[4],"data_offsets":[0,16]}}"#;
        let f = write_file(header, &[0u8; 10]);
        let err = load_f32_tensors(f.path(), &Device::Cpu).unwrap_err();
        assert!(err.to_string().contains("truncated"), "{err}");
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        let mut f = tempfile::NamedTempFile::new().unwrap();
        f.write_all(&[0xff; 64]).unwrap();
        assert!(load_f32_tensors(f.path(), &Device::Cpu).is_err());
        let f = write_file("{not json", &[]);
        assert!(load_f32_tensors(f.path(), &Device::Cpu).is_err());
        let f = write_file(
            r#"{"w":{"dtype":"F32","shape":[3],"data_offsets":[0,16]}}"#,
            &[0u8; 16],
        );
        assert!(load_f32_tensors(f.path(), &Device::Cpu).is_err());
        let empty = tempfile::NamedTempFile::new().unwrap();
        assert!(load_f32_tensors(empty.path(), &Device::Cpu).is_err());
    }
}

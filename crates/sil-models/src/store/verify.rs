//! Checking model files against their pinned size and SHA-256.
//!
//! Hashing 440 MB at every start would cost seconds, so a successful check is
//! remembered in `.verified.json` (size and modification time per file). At
//! load, a file whose size or time differs from that stamp is hashed again —
//! so a truncated, overwritten or replaced file is always caught.

use super::catalog::{ModelSpec, PinnedFile};
use super::{ModelStatus, Progress};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::UNIX_EPOCH;

/// Name of the stamp file inside a model's folder.
pub const STAMP: &str = ".verified.json";

#[derive(Debug, Default, Serialize, Deserialize)]
struct Stamp {
    files: BTreeMap<String, FileStamp>,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
struct FileStamp {
    size: u64,
    mtime_ns: u128,
    sha256: String,
}

fn file_stamp(path: &Path) -> std::io::Result<(u64, u128)> {
    let meta = std::fs::metadata(path)?;
    let mtime_ns = meta
        .modified()?
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    Ok((meta.len(), mtime_ns))
}

/// SHA-256 of a file as lower-case hex, advancing `bar` by the bytes read.
pub fn hash_file(path: &Path, bar: &indicatif::ProgressBar) -> Result<String> {
    let mut file = File::open(path).map_err(|e| Error::io(path, e))?;
    let mut hasher = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = file.read(&mut buf).map_err(|e| Error::io(path, e))?;
        if n == 0 {
            break;
        }
        hasher.update(&buf[..n]);
        bar.inc(n as u64);
    }
    Ok(hex(&hasher.finalize()))
}

/// Lower-case hex of bytes.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Checks every pinned file of `spec` in `dir`; refreshes the stamp for files
/// that had to be hashed and matched, and removes files that did not match.
pub fn status(dir: &Path, spec: &ModelSpec, progress: &Progress) -> Result<ModelStatus> {
    let mut stamp: Stamp = std::fs::read(dir.join(STAMP))
        .ok()
        .and_then(|b| serde_json::from_slice(&b).ok())
        .unwrap_or_default();
    let (mut missing, mut corrupt) = (Vec::new(), Vec::new());
    let mut changed = false;
    for pin in spec.files {
        let path = dir.join(pin.path);
        let Ok((size, mtime_ns)) = file_stamp(&path) else {
            missing.push(pin.path.to_string());
            continue;
        };
        let fresh = FileStamp {
            size,
            mtime_ns,
            sha256: pin.sha256.to_string(),
        };
        if stamp.files.get(pin.path) == Some(&fresh) && size == pin.size {
            continue;
        }
        changed = true;
        if size == pin.size && hash_matches(&path, pin, progress)? {
            stamp.files.insert(pin.path.to_string(), fresh);
        } else {
            stamp.files.remove(pin.path);
            // Never leave a bad file where a loader could pick it up.
            let _ = std::fs::remove_file(&path);
            corrupt.push(pin.path.to_string());
        }
    }
    if changed && dir.is_dir() {
        // The stamp is a cache: failing to write it only costs a re-hash later.
        let _ = write_stamp(dir, &stamp);
    }
    Ok(if !corrupt.is_empty() {
        ModelStatus::Corrupt(corrupt)
    } else if !missing.is_empty() {
        ModelStatus::Missing(missing)
    } else {
        ModelStatus::Verified
    })
}

fn hash_matches(path: &Path, pin: &PinnedFile, progress: &Progress) -> Result<bool> {
    let bar = progress.bytes(pin.size, &format!("verifying {}", pin.path));
    let actual = hash_file(path, &bar)?;
    bar.finish_and_clear();
    Ok(actual == pin.sha256)
}

/// Records `files` in `dir` as verified (their hashes were checked while they
/// were written), so the next [`status`] does not hash them again.
pub fn record_verified(dir: &Path, files: &[PinnedFile]) -> Result<()> {
    let mut stamp = Stamp::default();
    for pin in files {
        let path = dir.join(pin.path);
        let (size, mtime_ns) = file_stamp(&path).map_err(|e| Error::io(&path, e))?;
        stamp.files.insert(
            pin.path.to_string(),
            FileStamp {
                size,
                mtime_ns,
                sha256: pin.sha256.to_string(),
            },
        );
    }
    write_stamp(dir, &stamp).map_err(|e| Error::io(dir.join(STAMP), e))
}

fn write_stamp(dir: &Path, stamp: &Stamp) -> std::io::Result<()> {
    static WRITES: AtomicU64 = AtomicU64::new(0);
    let n = WRITES.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!("{STAMP}.{}-{n}.tmp", std::process::id()));
    let mut f = File::create(&tmp)?;
    f.write_all(&serde_json::to_vec_pretty(stamp).unwrap_or_default())?;
    f.sync_all()?;
    std::fs::rename(tmp, dir.join(STAMP))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::catalog::Layout;
    use crate::store::ModelId;

    const CONTENT: &[u8] = b"hello model\n";

    fn spec_for(sha: &'static str) -> ModelSpec {
        let files: &'static [PinnedFile] = Box::leak(Box::new([PinnedFile {
            path: "weights.bin",
            size: CONTENT.len() as u64,
            sha256: sha,
        }]));
        ModelSpec {
            id: ModelId::Minilm,
            upstream: "test",
            packages: &[],
            layout: Layout::Wheel { prefix: "" },
            files,
        }
    }

    fn real_sha() -> &'static str {
        let bar = indicatif::ProgressBar::hidden();
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x");
        std::fs::write(&p, CONTENT).unwrap();
        Box::leak(hash_file(&p, &bar).unwrap().into_boxed_str())
    }

    #[test]
    fn hash_is_sha256() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("abc");
        std::fs::write(&p, b"abc").unwrap();
        let h = hash_file(&p, &indicatif::ProgressBar::hidden()).unwrap();
        assert_eq!(
            h,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn verified_then_truncated_then_corrupted() {
        let dir = tempfile::tempdir().unwrap();
        let spec = spec_for(real_sha());
        let p = dir.path().join("weights.bin");
        std::fs::write(&p, CONTENT).unwrap();
        let progress = Progress::hidden();
        assert_eq!(
            status(dir.path(), &spec, &progress).unwrap(),
            ModelStatus::Verified
        );
        assert!(dir.path().join(STAMP).exists());
        // Truncated: detected by size, file removed.
        std::fs::write(&p, &CONTENT[..4]).unwrap();
        assert!(matches!(
            status(dir.path(), &spec, &progress).unwrap(),
            ModelStatus::Corrupt(_)
        ));
        assert!(!p.exists());
        assert!(matches!(
            status(dir.path(), &spec, &progress).unwrap(),
            ModelStatus::Missing(_)
        ));
        // Same size, different bytes: detected by hash.
        let mut bad = CONTENT.to_vec();
        bad[0] ^= 0xff;
        std::fs::write(&p, &bad).unwrap();
        assert!(matches!(
            status(dir.path(), &spec, &progress).unwrap(),
            ModelStatus::Corrupt(_)
        ));
    }
}

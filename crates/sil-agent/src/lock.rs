//! One writer per person: a process that serves a person holds an
//! exclusive advisory lock on `<state>/.lock` for as long as its agent
//! lives. A second process for the same person is refused with a message
//! that names the first; the operating system releases the lock when the
//! holder exits, also when it is killed.

use crate::{Error, Result};
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// The file whose lock guards a person's state folder.
pub const LOCK_FILE: &str = ".lock";

/// A held lock on a person's state folder (released on drop).
#[derive(Debug)]
pub struct PersonLock {
    _file: File,
    path: PathBuf,
}

impl PersonLock {
    /// Takes the lock of `dir` for `user`, or says which process holds it.
    pub fn acquire(dir: &Path, user: &str) -> Result<Self> {
        let path = dir.join(LOCK_FILE);
        let io = |e: std::io::Error| Error::State {
            path: path.clone(),
            detail: e.to_string(),
        };
        std::fs::create_dir_all(dir).map_err(io)?;
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(io)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                return Err(Error::Busy(format!(
                    "another sil process{} is serving {user:?}; one process at a time may \
                     write a person's memory and state — stop it, or talk to it",
                    if holder.is_empty() {
                        String::new()
                    } else {
                        format!(" (pid {holder})")
                    }
                )));
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(io(e)),
        }
        file.set_len(0).map_err(io)?;
        file.rewind().map_err(io)?;
        write!(file, "{}", std::process::id()).map_err(io)?;
        Ok(Self { _file: file, path })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_holder_is_refused_until_the_first_lets_go() {
        let dir = tempfile::tempdir().unwrap();
        let first = PersonLock::acquire(dir.path(), "erin").unwrap();
        let e = PersonLock::acquire(dir.path(), "erin").unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("erin") && msg.contains("pid"), "{msg}");
        drop(first);
        assert!(PersonLock::acquire(dir.path(), "erin").is_ok());
    }
}

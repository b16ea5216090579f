//! Shared helpers of the `sil` process tests: a home with the models, and
//! `sil` spawned or run in it.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::io::Write;
use std::path::Path;
use std::process::{Child, Command, Output, Stdio};

/// A fresh `SIL_HOME` whose models are the user's (a link, nothing copied).
pub fn home_with_models() -> tempfile::TempDir {
    let home = tempfile::tempdir().unwrap();
    let models = sil_models::sil_home().unwrap().join("models");
    std::os::unix::fs::symlink(&models, home.path().join("models")).unwrap();
    home
}

/// `sil args…` started in `home`, its standard streams piped.
pub fn spawn(args: &[&str], home: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_sil"))
        .args(args)
        .env("SIL_HOME", home)
        .env("SIL_THREADS", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// `sil args…` run in `home` with `stdin`, to its end.
pub fn run(args: &[&str], stdin: &[u8], home: &Path) -> Output {
    let mut child = spawn(args, home);
    child.stdin.take().unwrap().write_all(stdin).unwrap();
    child.wait_with_output().unwrap()
}

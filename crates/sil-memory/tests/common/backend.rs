//! The two stores every backend-neutral memory test runs on: a SQLite file
//! in a temporary folder, and a fresh database on the PostgreSQL server
//! named by `SIL_TEST_PG` (`postgres://user@host:port/db`, a role that may
//! create databases). Outside CI an unset `SIL_TEST_PG` skips the PostgreSQL
//! half with a printed reason; in CI (`CI` set) it is a failure.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use sil_memory::{MemoryStore, PgStore, SqliteStore};
use std::cell::RefCell;
use std::path::PathBuf;

/// Where the tests' databases are made.
pub struct Backend {
    kind: Kind,
    dir: tempfile::TempDir,
    made: RefCell<Vec<String>>,
}

enum Kind {
    Sqlite,
    Postgres { admin: String },
}

/// One database of a backend.
#[derive(Debug, Clone)]
pub enum Db {
    /// A SQLite file.
    Sqlite(PathBuf),
    /// A PostgreSQL database's URL.
    Postgres(String),
}

impl Db {
    /// A connection to it (created and migrated on first use).
    pub fn store(&self) -> Box<dyn MemoryStore + Send> {
        match self {
            Db::Sqlite(p) => Box::new(SqliteStore::open(p).unwrap()),
            Db::Postgres(url) => Box::new(PgStore::open(url).unwrap()),
        }
    }
}

/// The PostgreSQL server's URL, or why there is none.
pub fn pg_url() -> Result<String, String> {
    match std::env::var("SIL_TEST_PG") {
        Ok(u) if !u.is_empty() => Ok(u),
        _ if std::env::var_os("CI").is_some() => {
            panic!("SIL_TEST_PG is unset in CI: .ci/run starts a PostgreSQL server for these tests")
        }
        _ => Err("SIL_TEST_PG is unset (bash .ci/postgres start DIR PORT prints one)".into()),
    }
}

/// `url` with its database name replaced by `name`.
pub fn with_database(url: &str, name: &str) -> String {
    let (base, query) = match url.split_once('?') {
        Some((b, q)) => (b, format!("?{q}")),
        None => (url, String::new()),
    };
    let scheme_end = base.find("://").map_or(0, |i| i + 3);
    let host_end = base[scheme_end..]
        .find('/')
        .map_or(base.len(), |i| scheme_end + i);
    format!("{}/{name}{query}", &base[..host_end])
}

impl Backend {
    /// SQLite files in a temporary folder.
    pub fn sqlite() -> Self {
        Self {
            kind: Kind::Sqlite,
            dir: tempfile::tempdir().unwrap(),
            made: RefCell::new(Vec::new()),
        }
    }

    /// Fresh databases on the test server; `None` (said on stderr) when
    /// there is none outside CI.
    pub fn postgres() -> Option<Self> {
        match pg_url() {
            Ok(admin) => Some(Self {
                kind: Kind::Postgres { admin },
                dir: tempfile::tempdir().unwrap(),
                made: RefCell::new(Vec::new()),
            }),
            Err(why) => {
                eprintln!("skipped on PostgreSQL: {why}");
                None
            }
        }
    }

    /// A new, empty database.
    pub fn db(&self) -> Db {
        let n = self.made.borrow().len();
        match &self.kind {
            Kind::Sqlite => {
                let path = self.dir.path().join(format!("m{n}.sqlite"));
                self.made
                    .borrow_mut()
                    .push(path.to_string_lossy().into_owned());
                Db::Sqlite(path)
            }
            Kind::Postgres { admin } => {
                let name = format!(
                    "sil_test_{}_{}_{n}",
                    std::process::id(),
                    rand::random::<u32>()
                );
                let mut client = postgres::Client::connect(admin, postgres::NoTls)
                    .unwrap_or_else(|e| panic!("cannot reach SIL_TEST_PG: {e}"));
                client
                    .batch_execute(&format!("CREATE DATABASE {name}"))
                    .unwrap();
                self.made.borrow_mut().push(name.clone());
                Db::Postgres(with_database(admin, &name))
            }
        }
    }
}

impl Drop for Backend {
    fn drop(&mut self) {
        if let Kind::Postgres { admin } = &self.kind {
            if let Ok(mut client) = postgres::Client::connect(admin, postgres::NoTls) {
                for name in self.made.borrow().iter() {
                    let _ = client
                        .batch_execute(&format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)"));
                }
            }
        }
    }
}

/// A PostgreSQL server of a test's own (the others share the test
/// server), made by the script CI uses (`.ci/postgres`) on a free loopback
/// port, to be stopped and started under a running store; stopped when
/// dropped.
pub struct Cluster {
    dir: tempfile::TempDir,
    /// Its URL.
    pub url: String,
}

impl Cluster {
    /// A new cluster, started.
    pub fn start() -> Self {
        let dir = tempfile::tempdir().unwrap();
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let mut cluster = Self {
            dir,
            url: String::new(),
        };
        cluster.url = cluster.script(&["start", &port.to_string()]);
        cluster
    }

    /// Stops the server (fast shutdown).
    pub fn stop(&self) {
        self.script(&["stop"]);
    }

    /// Starts the stopped server again on the same port.
    pub fn resume(&self) {
        self.script(&["resume"]);
    }

    fn script(&self, args: &[&str]) -> String {
        let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../../.ci/postgres");
        let root = self.dir.path().join("pg");
        let out = std::process::Command::new("bash")
            .arg(script)
            .arg(args[0])
            .arg(&root)
            .args(&args[1..])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap().trim().to_string()
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../../.ci/postgres");
        let _ = std::process::Command::new("bash")
            .arg(script)
            .arg("stop")
            .arg(self.dir.path().join("pg"))
            .output();
    }
}

/// Runs each named test function (`fn(&Backend)`) on both backends, as
/// `sqlite::NAME` and `postgres::NAME`.
#[macro_export]
macro_rules! on_both_backends {
    ($($name:ident),* $(,)?) => {
        mod on_sqlite {
            $(
                #[test]
                fn $name() {
                    super::$name(&$crate::common::backend::Backend::sqlite());
                }
            )*
        }
        mod on_postgres {
            $(
                #[test]
                fn $name() {
                    if let Some(b) = $crate::common::backend::Backend::postgres() {
                        super::$name(&b);
                    }
                }
            )*
        }
    };
}

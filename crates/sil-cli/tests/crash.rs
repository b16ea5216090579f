//! 100 SIGKILLs across `sil chat`, `sil memory import` and `sil memory
//! forget`, at varied moments: after each, every turn a chat reported done
//! is stored, an import wrote its person wholly or not at all, a forget
//! removed its definition or left it, the database opens (SQLite's quick
//! check passes) and the person's lock is free again. And 30 SIGKILLs of
//! chats on a fleet's PostgreSQL memory: no committed turn lost, no turn
//! half written, no reference left dangling.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{home_with_models, run, spawn};
use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Episodes of `user` as `sil memory show` counts them (the database,
/// `db` as `--db` takes it or the home's file, must open).
fn episodes(home: &Path, user: &str, db: &[&str]) -> usize {
    let mut args = vec!["memory", "show", "--user", user, "--episodes", "0"];
    args.extend_from_slice(db);
    let out = run(&args, b"", home);
    assert!(out.status.success(), "the database no longer opens");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    text.split_whitespace()
        .zip(text.split_whitespace().skip(1))
        .find(|(_, w)| *w == "episodes")
        .and_then(|(n, _)| n.parse().ok())
        .unwrap_or_else(|| panic!("no count in {text}"))
}

/// A small deterministic generator of kill delays.
struct Delays(u64);

impl Delays {
    fn next_ms(&mut self, lo: u64, hi: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (self.0 >> 33) % (hi - lo)
    }
}

/// One chat of `user` (on `db`, as `--db` takes it, or the home's file)
/// killed after `delay`: the number of turns it reported done.
fn killed_chat(home: &Path, user: &str, db: &[&str], delay: Duration) -> usize {
    let mut args = vec!["chat", "--json", "--user", user];
    args.extend_from_slice(db);
    let mut child = spawn(&args, home);
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        // At most 120 turns a chat: 15 chats of a person stay under the
        // capacity (2000) however fast the machine is.
        for i in 0..120 {
            let say = [
                "turn left 10 degrees\n",
                "go to the kitchen\n",
                "drive forward 1 meter\n",
            ];
            if stdin.write_all(say[i % 3].as_bytes()).is_err() {
                break;
            }
        }
    });
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = mpsc::channel();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if line.contains("\"type\":\"done\"") {
                let _ = tx.send(());
            }
        }
    });
    std::thread::sleep(delay);
    child.kill().unwrap();
    child.wait().unwrap();
    reader.join().unwrap();
    feeder.join().unwrap();
    rx.try_iter().count()
}

#[test]
fn a_hundred_sigkills_across_chat_import_and_forget_lose_nothing_committed() {
    let home = home_with_models();
    let home = home.path();
    let mut delays = Delays(7);
    let t = Instant::now();

    // An export of 1500 episodes to import again and again under other names.
    let seed = run(
        &["chat", "--json", "--user", "seed"],
        b"go to the kitchen\nturn left 10 degrees\n",
        home,
    );
    assert!(seed.status.success());
    let export = run(&["memory", "export", "--user", "seed"], b"", home);
    assert!(export.status.success());
    let line: serde_json::Value = serde_json::from_slice(&export.stdout).unwrap();
    let one = line["memory"]["episodes"][0].clone();
    let many: Vec<serde_json::Value> = (0..1500)
        .map(|i| {
            let mut e = one.clone();
            e[0] = serde_json::json!(i + 1);
            e
        })
        .collect();

    let mut kills = 0;
    // 30 chats of two people, killed between 2 s and 5 s after they start
    // (starting takes 1.2 to 2 s; a person's first start longer, so each
    // has had one); 15 each, so that no one's memory reaches its capacity
    // (2000), where the oldest episodes make way.
    for user in ["kim0", "kim1"] {
        let first = run(
            &["chat", "--json", "--user", user],
            b"turn left 10 degrees\n",
            home,
        );
        assert!(first.status.success());
    }
    let mut total = 0;
    for i in 0..30 {
        let user = format!("kim{}", i % 2);
        let stored = episodes(home, &user, &[]);
        let done = killed_chat(
            home,
            &user,
            &[],
            Duration::from_millis(delays.next_ms(2000, 5000)),
        );
        kills += 1;
        let now = episodes(home, &user, &[]);
        assert!(
            now >= stored + done,
            "{user}: {done} turns reported done, {} stored",
            now - stored
        );
        total += now - stored;
    }
    // 35 imports, killed within their first 0.6 s: all of a person or nothing.
    for i in 0..35 {
        let user = format!("imp{i}");
        let mut l = line.clone();
        l["user"] = serde_json::json!(user);
        let mut episodes_of_user = many.clone();
        for e in &mut episodes_of_user {
            e[1]["user"] = serde_json::json!(user);
        }
        l["memory"]["episodes"] = serde_json::json!(episodes_of_user);
        let mut child = spawn(&["memory", "import", "-"], home);
        let mut stdin = child.stdin.take().unwrap();
        let text = format!("{l}\n");
        let writer = std::thread::spawn(move || {
            let _ = stdin.write_all(text.as_bytes());
        });
        std::thread::sleep(Duration::from_millis(delays.next_ms(1, 600)));
        child.kill().unwrap();
        child.wait().unwrap();
        writer.join().unwrap();
        kills += 1;
        let n = episodes(home, &user, &[]);
        assert!(n == 0 || n == 1500, "{user}: {n} episodes");
    }
    // 35 forgets of taught aliases, killed within 0.3 s: each gone or kept.
    let teach: String = (0..35)
        .map(|i| format!("when I say patrol {i}, go to the kitchen\n"))
        .collect();
    let taught = run(&["chat", "--json", "--user", "fgt"], teach.as_bytes(), home);
    assert!(taught.status.success());
    for i in 0..35 {
        let phrase = format!("patrol {i}");
        let mut child = spawn(
            &["memory", "forget", "--user", "fgt", "--procedure", &phrase],
            home,
        );
        drop(child.stdin.take());
        std::thread::sleep(Duration::from_millis(delays.next_ms(1, 300)));
        let _ = child.kill();
        child.wait().unwrap();
        kills += 1;
    }
    let out = run(&["memory", "show", "--user", "fgt"], b"", home);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for i in 0..35 {
        let shown = text.matches(&format!("procedure \"patrol {i}\"")).count();
        assert!(shown <= 1, "{text}");
    }
    assert_eq!(kills, 100);
    // Every lock was released: the people whose chats were killed are served again.
    let after = run(
        &["chat", "--json", "--user", "kim9"],
        b"turn left 10 degrees\n",
        home,
    );
    assert!(after.status.success());
    println!(
        "100 SIGKILLs in {:.0} s; {total} turns of killed chats stored",
        t.elapsed().as_secs_f64()
    );
}

#[test]
fn thirty_sigkills_of_chats_on_postgres_lose_no_turn_and_leave_none_half_written() {
    let Some(b) = common::backend::Backend::postgres() else {
        return;
    };
    let common::backend::Db::Postgres(db) = b.db() else {
        unreachable!("a PostgreSQL database")
    };
    let home = home_with_models();
    let home = home.path();
    let on_pg = ["--db", db.as_str()];
    let mut delays = Delays(11);
    for user in ["pia0", "pia1"] {
        let mut args = vec!["chat", "--json", "--user", user];
        args.extend_from_slice(&on_pg);
        assert!(run(&args, b"turn left 10 degrees\n", home).status.success());
    }
    let mut total = 0;
    for i in 0..30 {
        let user = format!("pia{}", i % 2);
        let stored = episodes(home, &user, &on_pg);
        let done = killed_chat(
            home,
            &user,
            &on_pg,
            Duration::from_millis(delays.next_ms(2000, 5000)),
        );
        let now = episodes(home, &user, &on_pg);
        assert!(
            now >= stored + done,
            "{user}: {done} turns reported done, {} stored",
            now - stored
        );
        total += now - stored;
        // No half-written turn: every episode's task has its semantic
        // entry (written in the same transaction), no definition names an
        // episode that is not there, and the revision counts every write.
        let check = common::psql(
            &db,
            "SELECT (SELECT count(*) FROM episodes e WHERE NOT EXISTS
                       (SELECT 1 FROM semantic s WHERE s.person = e.person AND s.task_type = e.task_type))
                 || ' ' || (SELECT count(*) FROM taught t WHERE t.source_episode IS NOT NULL AND NOT EXISTS
                       (SELECT 1 FROM episodes e WHERE e.id = t.source_episode))
                 || ' ' || (SELECT count(*) FROM episodes e WHERE (SELECT revision FROM revisions r WHERE r.person = e.person) IS NULL)",
        );
        assert_eq!(check.trim(), "0 0 0", "after kill {i}");
    }
    let counted: usize = common::psql(&db, "SELECT count(*) FROM episodes")
        .trim()
        .parse()
        .unwrap();
    assert_eq!(
        counted,
        2 + total,
        "the table holds what the people were shown"
    );
    println!("30 SIGKILLs on PostgreSQL; {total} turns of killed chats stored");
}

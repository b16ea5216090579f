//! The `sil serve` process: what it prints, the rule for `--no-token`, and
//! that SIGTERM with a page still connected ends it cleanly with every
//! session's memory saved — a restart finds it.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{free_port, home_with_models, Proc};
use futures_util::StreamExt;
use serde_json::{json, Value};
use std::process::Command;
use std::time::Duration;

fn serve(home: &std::path::Path, port: u16, extra: &[&str]) -> Proc {
    Proc::spawn(
        Command::new(env!("CARGO_BIN_EXE_sil"))
            .args(["serve", "--port", &port.to_string(), "--sim-speed", "0"])
            .args(extra)
            .env("SIL_HOME", home)
            .env("SIL_THREADS", "1"),
    )
}

fn post(port: u16, path: &str, token: &str, key: Option<&str>, body: Value) -> Value {
    let mut r = ureq::post(&format!("http://127.0.0.1:{port}{path}"))
        .header("Authorization", &format!("Bearer {token}"));
    if let Some(k) = key {
        r = r.header("X-Session-Key", k);
    }
    r.send_json(&body).unwrap().body_mut().read_json().unwrap()
}

fn get(port: u16, path: &str, token: &str, key: &str) -> Value {
    ureq::get(&format!("http://127.0.0.1:{port}{path}"))
        .header("Authorization", &format!("Bearer {token}"))
        .header("X-Session-Key", key)
        .call()
        .unwrap()
        .body_mut()
        .read_json()
        .unwrap()
}

#[test]
fn no_token_is_refused_off_loopback() {
    let home = home_with_models();
    let out = Command::new(env!("CARGO_BIN_EXE_sil"))
        .args(["serve", "--no-token", "--bind", "0.0.0.0", "--port", "0"])
        .env("SIL_HOME", home.path())
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--no-token") && err.contains("127.0.0.1"),
        "{err}"
    );
    let out = Command::new(env!("CARGO_BIN_EXE_sil"))
        .args(["serve", "--token", "short"])
        .env("SIL_HOME", home.path())
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("at least 16"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_with_a_page_connected_saves_every_session() {
    let home = home_with_models();
    let token = "a-token-for-this-test-0001";
    let port = free_port();
    let mut server = serve(home.path(), port, &["--token", token]);
    server.wait_for("SIL is serving", 300);
    assert!(
        server
            .output()
            .contains(&format!("http://127.0.0.1:{port}/?token={token}")),
        "{}",
        server.output()
    );
    let (p, t) = (port, token.to_string());
    let info = tokio::task::spawn_blocking(move || {
        post(p, "/api/sessions", &t, None, json!({ "user": "ines" }))
    })
    .await
    .unwrap();
    let (id, key) = (
        info["id"].as_str().unwrap().to_string(),
        info["key"].as_str().unwrap().to_string(),
    );
    let url = format!("ws://127.0.0.1:{port}/api/sessions/{id}/ws?token={token}&session_key={key}");
    let (mut ws, _) = tokio_tungstenite::connect_async(url).await.unwrap();
    let (p, t, i, k) = (port, token.to_string(), id.clone(), key.clone());
    tokio::task::spawn_blocking(move || {
        post(
            p,
            &format!("/api/sessions/{i}/say"),
            &t,
            Some(&k),
            json!({ "text": "when I say tea time, I mean go to the kitchen" }),
        )
    })
    .await
    .unwrap();
    // Wait for the turn's done on the page's socket.
    loop {
        let m = tokio::time::timeout(Duration::from_secs(60), ws.next())
            .await
            .unwrap()
            .unwrap()
            .unwrap();
        if m.to_text().unwrap_or("").contains("\"done\"") {
            break;
        }
    }
    server.signal("-TERM");
    let status = tokio::task::spawn_blocking(move || {
        let s = server.wait_exit(30);
        (s, server.output())
    })
    .await
    .unwrap();
    assert!(
        status.0.is_some_and(|s| s.success()),
        "did not end cleanly: {}",
        status.1
    );
    // The page's socket was closed by the server.
    let end = tokio::time::timeout(Duration::from_secs(10), ws.next())
        .await
        .unwrap();
    assert!(!matches!(
        end,
        Some(Ok(tokio_tungstenite::tungstenite::Message::Text(_)))
    ));

    let port = free_port();
    let server = serve(home.path(), port, &["--token", token]);
    server.wait_for("SIL is serving", 300);
    let t = token.to_string();
    let memory = tokio::task::spawn_blocking(move || {
        let info = post(port, "/api/sessions", &t, None, json!({ "user": "ines" }));
        let (id, key) = (info["id"].as_str().unwrap(), info["key"].as_str().unwrap());
        get(port, &format!("/api/sessions/{id}/memory"), &t, key)
    })
    .await
    .unwrap();
    assert!(
        memory["aliases"]
            .as_array()
            .unwrap()
            .iter()
            .any(|a| a["key"] == "tea time"),
        "the alias was lost: {memory}"
    );
    assert_eq!(memory["episodes_total"], 1, "{memory}");
}

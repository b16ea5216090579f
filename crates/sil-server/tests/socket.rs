//! The WebSocket on a real loopback listener: events as they happen, bad
//! messages, a megabyte, a flood, a socket that leaves mid-turn, STOP
//! during a long motion, and sessions that never see each other's events.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::*;
use futures_util::SinkExt;
use serde_json::{json, Value};
use std::time::Duration;
use tokio_tungstenite::tungstenite::Message;

fn kind(e: &Value) -> &str {
    e["type"].as_str().unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_turn_streams_its_events_and_the_pose_while_the_robot_moves() {
    let app = app(4.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "alice").await;
    let mut ws = socket(addr, &id, &key).await;
    send(
        &mut ws,
        json!({ "type": "say", "text": "go to the kitchen" }),
    )
    .await;
    let events = events_until(&mut ws, |e| kind(e) == "done").await;
    let kinds: Vec<&str> = events.iter().map(kind).collect();
    assert_eq!(kinds[0], "turn", "{kinds:?}");
    let at = |k: &str| {
        kinds
            .iter()
            .position(|x| *x == k)
            .unwrap_or_else(|| panic!("no {k}: {kinds:?}"))
    };
    assert!(at("belief") < at("planned_path"), "{kinds:?}");
    assert!(at("planned_path") < at("live_pose"), "{kinds:?}");
    assert!(at("live_pose") < at("reply"), "{kinds:?}");
    let live = kinds.iter().filter(|k| **k == "live_pose").count();
    assert!(live >= 3, "only {live} live poses: {kinds:?}");
    assert_eq!(events.last().unwrap()["outcome"], "succeeded");
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_messages_get_an_error_and_the_socket_goes_on() {
    let app = app(0.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "bob").await;
    let mut ws = socket(addr, &id, &key).await;
    for bad in [
        "{not json".to_string(),
        json!({ "type": "dance" }).to_string(),
        json!({ "type": "say" }).to_string(),
        json!({ "type": "say", "text": "hi", "volume": 3 }).to_string(),
    ] {
        ws.send(Message::Text(bad.clone().into())).await.unwrap();
        let e = next_event(&mut ws).await.unwrap();
        assert_eq!(kind(&e), "error", "{bad}");
        assert!(
            e["message"].as_str().unwrap().contains("could not read"),
            "{e}"
        );
    }
    ws.send(Message::Binary(vec![1, 2, 3].into()))
        .await
        .unwrap();
    assert_eq!(kind(&next_event(&mut ws).await.unwrap()), "error");
    send(&mut ws, json!({ "type": "ping" })).await;
    assert_eq!(kind(&next_event(&mut ws).await.unwrap()), "pong");
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_megabyte_message_closes_that_socket_only() {
    let app = app(0.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "carol").await;
    let mut ws = socket(addr, &id, &key).await;
    let big = json!({ "type": "say", "text": "a".repeat(1 << 20) }).to_string();
    // The server may close before the whole megabyte is written.
    let _ = ws.send(Message::Text(big.into())).await;
    let closed = loop {
        match tokio::time::timeout(Duration::from_secs(10), next_event(&mut ws)).await {
            Ok(Some(e)) => assert_eq!(kind(&e), "error", "{e}"),
            Ok(None) => break true,
            Err(_) => break false,
        }
    };
    assert!(closed, "the socket stayed open");
    // The session is fine and a new socket works.
    let mut ws = socket(addr, &id, &key).await;
    send(&mut ws, json!({ "type": "say", "text": "turn left" })).await;
    let events = events_until(&mut ws, |e| kind(e) == "done").await;
    assert_eq!(events.last().unwrap()["outcome"], "succeeded");
    let s = state(&app, &id, &key).await;
    assert_eq!(
        s["turns"].as_array().unwrap().len(),
        1,
        "the megabyte was not run: {s}"
    );
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_hundred_messages_a_second_are_each_run_or_refused() {
    let app = app(0.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "dave").await;
    let mut ws = socket(addr, &id, &key).await;
    for i in 0..100 {
        let text = if i % 2 == 0 {
            "turn left"
        } else {
            "turn right"
        };
        send(&mut ws, json!({ "type": "say", "text": text })).await;
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    let (mut started, mut busy, mut done) = (0, 0, 0);
    while started + busy < 100 || done < started {
        let e = next_event(&mut ws).await.unwrap();
        match kind(&e) {
            "turn" => started += 1,
            "done" => done += 1,
            "error" => {
                assert!(e["message"].as_str().unwrap().starts_with("busy"), "{e}");
                busy += 1;
            }
            _ => {}
        }
    }
    assert_eq!(started + busy, 100);
    assert!(
        started >= 17,
        "the queue holds 16 and one runs: {started} ran"
    );
    let s = settle(&app, &id, &key, started).await;
    assert_eq!(s["turns"].as_array().unwrap().len(), started);
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_socket_that_leaves_mid_turn_lets_the_turn_finish_and_leaks_nothing() {
    let app = app(1.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "erin").await;
    let mut ws = socket(addr, &id, &key).await;
    send(
        &mut ws,
        json!({ "type": "say", "text": "drive forward 2 meters" }),
    )
    .await;
    events_until(&mut ws, |e| kind(e) == "live_pose").await;
    drop(ws);
    let s = settle(&app, &id, &key, 1).await;
    assert_eq!(s["turns"][0]["outcome"], "succeeded", "{s}");
    assert_eq!(s["sockets"], 0, "the socket's receiver is still held");
    let m = request(
        &app,
        axum::http::Method::GET,
        &format!("/api/sessions/{id}/memory"),
        Some(TOKEN),
        Some(&key),
        None,
    )
    .await
    .json;
    assert_eq!(m["episodes_total"], 1, "{m}");
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn stop_ends_a_long_motion_and_drops_the_waiting_turns() {
    let app = app(1.0);
    let addr = listen(app.clone()).await;
    let (id, key) = open_session(&app, "frank").await;
    let mut ws = socket(addr, &id, &key).await;
    send(
        &mut ws,
        json!({ "type": "say", "text": "drive forward 3 meters" }),
    )
    .await;
    send(&mut ws, json!({ "type": "say", "text": "turn left" })).await;
    events_until(&mut ws, |e| kind(e) == "live_pose" && e["moving"] == true).await;
    let start = state(&app, &id, &key).await["pose"].clone();
    send(&mut ws, json!({ "type": "stop" })).await;
    let events = events_until(&mut ws, |e| kind(e) == "dropped").await;
    let done = events
        .iter()
        .find(|e| kind(e) == "done")
        .expect("the turn ended");
    assert_eq!(done["outcome"], "interrupted", "{events:?}");
    assert!(events.iter().any(|e| kind(e) == "stopped"));
    let s = settle(&app, &id, &key, 1).await;
    let moved = (s["pose"]["x"].as_f64().unwrap() - start["x"].as_f64().unwrap())
        .hypot(s["pose"]["y"].as_f64().unwrap() - start["y"].as_f64().unwrap());
    assert!(moved < 1.0, "it went on {moved} m after STOP");
    assert_eq!(
        s["turns"].as_array().unwrap().len(),
        1,
        "the waiting turn ran"
    );
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_never_see_each_others_events() {
    let app = app(0.0);
    let addr = listen(app.clone()).await;
    let (a, a_key) = open_session(&app, "gina").await;
    let (b, b_key) = open_session(&app, "hugo").await;
    let mut wa = socket(addr, &a, &a_key).await;
    let mut wb = socket(addr, &b, &b_key).await;
    send(
        &mut wa,
        json!({ "type": "say", "text": "go to the kitchen" }),
    )
    .await;
    events_until(&mut wa, |e| kind(e) == "done").await;
    send(&mut wb, json!({ "type": "ping" })).await;
    // Hugo's socket has nothing but the answer to his ping.
    assert_eq!(kind(&next_event(&mut wb).await.unwrap()), "pong");
    assert!(state(&app, &b, &b_key).await["turns"]
        .as_array()
        .unwrap()
        .is_empty());
    // Nor can Hugo open Gina's socket with his key.
    let url = format!("ws://{addr}/api/sessions/{a}/ws?token={TOKEN}&session_key={b_key}");
    assert!(tokio_tungstenite::connect_async(url).await.is_err());
    app.close_all();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_shared_robot_is_driven_by_one_session_seen_by_all_and_stopped_by_any() {
    let app = app_with(sil_server::ServerConfig {
        access: sil_server::Access::Token(TOKEN.into()),
        sim_speed: 1.0,
        shared_robot: true,
        ..sil_server::ServerConfig::default()
    });
    let addr = listen(app.clone()).await;
    let (a, a_key) = open_session(&app, "jana").await;
    let (b, b_key) = open_session(&app, "karl").await;
    let mut wa = socket(addr, &a, &a_key).await;
    let mut wb = socket(addr, &b, &b_key).await;
    send(
        &mut wa,
        json!({ "type": "say", "text": "drive forward 3 meters" }),
    )
    .await;
    // Karl sees who drives and the robot moving.
    let seen = events_until(&mut wb, |e| kind(e) == "live_pose" && e["moving"] == true).await;
    assert!(
        seen.iter()
            .any(|e| kind(e) == "control" && e["user"] == "jana"),
        "{seen:?}"
    );
    assert_eq!(state(&app, &b, &b_key).await["driver"], "jana");
    // Karl's own motion is refused while Jana drives; his words say why.
    send(&mut wb, json!({ "type": "say", "text": "turn left" })).await;
    let refused = events_until(&mut wb, |e| kind(e) == "done").await;
    let said: String = refused
        .iter()
        .filter(|e| kind(e) == "reply")
        .map(|e| e["text"].as_str().unwrap().to_string())
        .collect();
    assert!(said.contains("jana is driving"), "{refused:?}");
    // Karl's STOP ends Jana's motion.
    let from = state(&app, &a, &a_key).await["pose"].clone();
    send(&mut wb, json!({ "type": "stop" })).await;
    let jana = events_until(&mut wa, |e| kind(e) == "done").await;
    assert_eq!(jana.last().unwrap()["outcome"], "interrupted", "{jana:?}");
    let s = settle(&app, &a, &a_key, 1).await;
    let went = (s["pose"]["x"].as_f64().unwrap() - from["x"].as_f64().unwrap())
        .hypot(s["pose"]["y"].as_f64().unwrap() - from["y"].as_f64().unwrap());
    assert!(went < 1.0, "it went on {went} m after Karl's STOP");
    // Both see the same robot, and nobody drives now.
    let sb = state(&app, &b, &b_key).await;
    assert_eq!(sb["pose"], s["pose"]);
    assert!(sb["driver"].is_null());
    // Now Karl may drive.
    send(&mut wb, json!({ "type": "say", "text": "turn left" })).await;
    let karl = events_until(&mut wb, |e| kind(e) == "done").await;
    assert_eq!(karl.last().unwrap()["outcome"], "succeeded", "{karl:?}");
    app.close_all();
}

//! Every route through the router (axum's `oneshot`): the token, the
//! session key, malformed and oversized input, and what each route does.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use axum::http::{Method, StatusCode};
use common::*;
use serde_json::{json, Value};

/// A route's path with a live session's id in it.
fn concrete(path: &str, id: &str) -> String {
    path.replace("{id}", id)
        .replace("{kind}", "alias")
        .replace("{key}", "patrol")
}

#[tokio::test]
async fn every_route_needs_the_token_and_a_wrong_one_is_refused() {
    let app = app(0.0);
    let (id, key) = open_session(&app, "alice").await;
    for (method, path) in sil_server::ROUTES {
        let path = concrete(path, &id);
        let method: Method = method.parse().unwrap();
        for token in [None, Some("wrong-token-0123456789")] {
            let r = request(&app, method.clone(), &path, token, Some(&key), Some("{}")).await;
            assert_eq!(r.status, StatusCode::UNAUTHORIZED, "{method} {path}");
            assert!(
                r.json["error"].as_str().unwrap().contains("token"),
                "{}",
                r.json
            );
        }
    }
    // Unknown routes too: nothing answers without the token.
    let r = request(&app, Method::GET, "/api/nothing", None, None, None).await;
    assert_eq!(r.status, StatusCode::UNAUTHORIZED);
    let r = request(&app, Method::GET, "/api/nothing", Some(TOKEN), None, None).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    // The token may come as a query parameter (the printed URL).
    let r = request(
        &app,
        Method::GET,
        &format!("/api/world?token={TOKEN}"),
        None,
        None,
        None,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    app.close_all();
}

#[tokio::test]
async fn the_openapi_document_lists_exactly_the_routes() {
    let app = app(0.0);
    let r = request(
        &app,
        Method::GET,
        "/api/openapi.json",
        Some(TOKEN),
        None,
        None,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    let paths = r.json["paths"].as_object().unwrap();
    let mut documented: Vec<(String, String)> = paths
        .iter()
        .flat_map(|(path, item)| {
            item.as_object()
                .unwrap()
                .keys()
                .filter(|k| *k != "parameters")
                .map(move |m| (m.to_uppercase(), path.clone()))
        })
        .collect();
    let mut routed: Vec<(String, String)> = sil_server::ROUTES
        .iter()
        .map(|(m, p)| (m.to_string(), p.to_string()))
        .collect();
    documented.sort();
    routed.sort();
    assert_eq!(documented, routed);
}

#[tokio::test]
async fn a_session_is_only_its_owners() {
    let app = app(0.0);
    let (alice, alice_key) = open_session(&app, "alice").await;
    let (_bob, bob_key) = open_session(&app, "bob").await;
    let path = format!("/api/sessions/{alice}/state");
    let r = get(&app, &path, &alice_key).await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.json["user"], "alice");
    for (key, status) in [
        (Some(bob_key.as_str()), StatusCode::FORBIDDEN),
        (None, StatusCode::FORBIDDEN),
    ] {
        for (method, route) in sil_server::ROUTES
            .iter()
            .filter(|(_, p)| p.contains("{id}"))
        {
            let r = request(
                &app,
                method.parse().unwrap(),
                &concrete(route, &alice),
                Some(TOKEN),
                key,
                Some("{}"),
            )
            .await;
            assert_eq!(
                r.status, status,
                "{method} {route} with {key:?}: {}",
                r.json
            );
        }
    }
    let r = get(&app, "/api/sessions/nosuch/state", &alice_key).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    // One live session per person.
    let r = request(
        &app,
        Method::POST,
        "/api/sessions",
        Some(TOKEN),
        None,
        Some(r#"{"user":"alice"}"#),
    )
    .await;
    assert_eq!(r.status, StatusCode::CONFLICT, "{}", r.json);
    app.close_all();
}

#[tokio::test]
async fn malformed_requests_are_told_what_is_wrong() {
    let app = app(0.0);
    for (body, what) in [
        ("{not json", "malformed"),
        (r#"{"user":"a","colour":"red"}"#, "unknown field"),
        (r#"{"name":"a"}"#, "missing field"),
        (r#"{"user":"   "}"#, "empty user"),
    ] {
        let r = request(
            &app,
            Method::POST,
            "/api/sessions",
            Some(TOKEN),
            None,
            Some(body),
        )
        .await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{what}: {}", r.json);
        assert!(!r.json["error"].as_str().unwrap().is_empty(), "{what}");
    }
    let (id, key) = open_session(&app, "carol").await;
    let feedback = format!("/api/sessions/{id}/feedback");
    for body in [
        r#"{"satisfaction":6}"#,
        r#"{"satisfaction":0}"#,
        r#"{"satisfaction":3,"too_many_question":true}"#,
        r#"{"satisfaction":"high"}"#,
    ] {
        let r = request(
            &app,
            Method::POST,
            &feedback,
            Some(TOKEN),
            Some(&key),
            Some(body),
        )
        .await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{body}: {}", r.json);
    }
    // A megabyte is refused before it is read as JSON.
    let big = json!({ "text": "a".repeat(1 << 20) }).to_string();
    let r = request(
        &app,
        Method::POST,
        &format!("/api/sessions/{id}/say"),
        Some(TOKEN),
        Some(&key),
        Some(&big),
    )
    .await;
    assert_eq!(r.status, StatusCode::PAYLOAD_TOO_LARGE, "{}", r.json);
    // An utterance over the limit is refused by name.
    let long = json!({ "text": "go ".repeat(1000) }).to_string();
    let r = request(
        &app,
        Method::POST,
        &format!("/api/sessions/{id}/say"),
        Some(TOKEN),
        Some(&key),
        Some(&long),
    )
    .await;
    assert_eq!(r.status, StatusCode::PAYLOAD_TOO_LARGE, "{}", r.json);
    assert!(r.json["error"].as_str().unwrap().contains("at most"));
    // The session was not harmed.
    assert_eq!(
        state(&app, &id, &key).await["turns"]
            .as_array()
            .unwrap()
            .len(),
        0
    );
    app.close_all();
}

#[tokio::test]
async fn the_world_is_served_with_a_map_of_one_pixel_per_cell() {
    let app = app(0.0);
    let r = request(&app, Method::GET, "/api/world", Some(TOKEN), None, None).await;
    assert_eq!(r.status, StatusCode::OK);
    let world = r.json;
    assert!(world["places"]
        .as_array()
        .unwrap()
        .iter()
        .any(|p| p["key"] == "kitchen"));
    assert!(!world["objects"].as_array().unwrap().is_empty());
    let r = request(
        &app,
        Method::GET,
        world["map"]["image"].as_str().unwrap(),
        Some(TOKEN),
        None,
        None,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    let png = image::load_from_memory(&r.bytes).unwrap();
    assert_eq!(
        u64::from(png.width()),
        world["map"]["width"].as_u64().unwrap()
    );
    assert_eq!(
        u64::from(png.height()),
        world["map"]["height"].as_u64().unwrap()
    );
    // The page loads with its script inlined.
    let r = request(&app, Method::GET, "/", Some(TOKEN), None, None).await;
    let html = String::from_utf8(r.bytes).unwrap();
    assert!(html.contains("connect()") && html.contains("id=\"stop\""));
    assert!(!html.contains("/*SCRIPT*/"));
}

/// Says `text` over HTTP and waits for the session to finish it.
async fn say(
    app: &std::sync::Arc<sil_server::App>,
    id: &str,
    key: &str,
    text: &str,
    turns: usize,
) -> Value {
    let r = request(
        app,
        Method::POST,
        &format!("/api/sessions/{id}/say"),
        Some(TOKEN),
        Some(key),
        Some(&json!({ "text": text }).to_string()),
    )
    .await;
    assert_eq!(r.status, StatusCode::ACCEPTED, "{}", r.json);
    settle(app, id, key, turns).await
}

#[tokio::test]
async fn turns_show_in_the_state_and_memory_and_an_alias_is_forgotten() {
    let app = app(0.0);
    let (id, key) = open_session(&app, "dana").await;
    let s = say(&app, &id, &key, "go to the kitchen", 1).await;
    let turn = &s["turns"][0];
    assert_eq!(turn["text"], "go to the kitchen");
    assert_eq!(turn["outcome"], "succeeded", "{s}");
    assert!(turn["belief"]["rho"].as_f64().unwrap() > 0.0);
    assert!(s["driven"].as_array().unwrap().len() > 2);
    let kinds: Vec<&str> = s["transcript"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["type"].as_str().unwrap())
        .collect();
    assert_eq!(kinds.first(), Some(&"turn"));
    assert_eq!(kinds.last(), Some(&"done"));
    // The pose in the state is where the simulated robot ended: in the kitchen.
    let world = request(&app, Method::GET, "/api/world", Some(TOKEN), None, None)
        .await
        .json;
    let kitchen = world["places"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["key"] == "kitchen")
        .unwrap();
    let d = (s["pose"]["x"].as_f64().unwrap() - kitchen["x"].as_f64().unwrap())
        .hypot(s["pose"]["y"].as_f64().unwrap() - kitchen["y"].as_f64().unwrap());
    assert!(
        d <= kitchen["radius"].as_f64().unwrap() + 0.5,
        "{d} m from the kitchen"
    );

    say(
        &app,
        &id,
        &key,
        "when I say patrol, I mean go to the corridor and then the kitchen",
        2,
    )
    .await;
    let memory_path = format!("/api/sessions/{id}/memory");
    let m = get(&app, &memory_path, &key).await.json;
    assert_eq!(m["episodes_total"], 2, "{m}");
    assert!(
        m["aliases"]
            .as_array()
            .unwrap()
            .iter()
            .any(|a| a["key"] == "patrol"),
        "{m}"
    );

    let forget = format!("/api/sessions/{id}/memory/alias/patrol");
    let r = delete(&app, &forget, &key).await;
    assert_eq!(r.status, StatusCode::NO_CONTENT, "{}", r.json);
    let m = get(&app, &memory_path, &key).await.json;
    assert!(m["aliases"].as_array().unwrap().is_empty(), "{m}");
    let r = delete(&app, &forget, &key).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    // An episode is forgotten by its id.
    let first = m["episodes"].as_array().unwrap().last().unwrap()["id"]
        .as_i64()
        .unwrap();
    let episode = format!("/api/sessions/{id}/memory/episode/{first}");
    let r = delete(&app, &episode, &key).await;
    assert_eq!(r.status, StatusCode::NO_CONTENT, "{}", r.json);
    let m = get(&app, &memory_path, &key).await.json;
    assert_eq!(m["episodes_total"], 1, "{m}");
    assert!(
        m["episodes"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e["id"] != first),
        "{m}"
    );
    let r = delete(&app, &episode, &key).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    let not_a_number = format!("/api/sessions/{id}/memory/episode/one");
    let r = delete(&app, &not_a_number, &key).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);

    // Feedback on the last task is learned from.
    let r = request(
        &app,
        Method::POST,
        &format!("/api/sessions/{id}/feedback"),
        Some(TOKEN),
        Some(&key),
        Some(r#"{"satisfaction":1,"too_many_questions":true}"#),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.json);
    assert!(
        r.json["learned"].as_str().unwrap().contains("failed"),
        "{}",
        r.json
    );
    let r = request(
        &app,
        Method::POST,
        &format!("/api/sessions/{id}/feedback"),
        Some(TOKEN),
        Some(&key),
        Some(r#"{"satisfaction":4,"needed_more_clarification":true}"#),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.json);
    assert!(
        r.json["learned"].as_str().unwrap().contains("more readily"),
        "{}",
        r.json
    );
    let r = get(&app, &format!("/api/sessions/{id}/memory"), &key).await;
    assert!(
        (r.json["ask_readiness"].as_f64().unwrap() - 0.1).abs() < 1e-6,
        "{}",
        r.json
    );

    // STOP is answered at once and shows in the transcript.
    let r = request(
        &app,
        Method::POST,
        &format!("/api/sessions/{id}/stop"),
        Some(TOKEN),
        Some(&key),
        None,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    let s = state(&app, &id, &key).await;
    assert_eq!(
        s["transcript"].as_array().unwrap().last().unwrap()["type"],
        "stopped"
    );

    // Closing saves and ends the session; its id is gone.
    let r = delete(&app, &format!("/api/sessions/{id}"), &key).await;
    assert_eq!(r.status, StatusCode::NO_CONTENT);
    let r = get(&app, &format!("/api/sessions/{id}/state"), &key).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    assert!(app.sessions.is_empty());
}

#[tokio::test]
async fn the_page_opened_with_the_token_sets_a_cookie_that_a_reload_presents() {
    use tower::ServiceExt;
    let app = app(0.0);
    let get = |uri: String, cookie: Option<String>| {
        let mut r = axum::http::Request::get(uri).header("Host", "127.0.0.1:8123");
        if let Some(c) = cookie {
            r = r.header("Cookie", c);
        }
        sil_server::router(app.clone()).oneshot(r.body(axum::body::Body::empty()).unwrap())
    };
    let first = get(format!("/?token={TOKEN}"), None).await.unwrap();
    assert_eq!(first.status(), StatusCode::OK);
    let set = first.headers()["set-cookie"].to_str().unwrap().to_string();
    assert!(
        set.contains("HttpOnly") && set.contains("SameSite=Strict"),
        "{set}"
    );
    let cookie = set.split(';').next().unwrap().to_string();
    assert!(cookie.starts_with("sil-token-8123="), "{cookie}");
    let reload = get("/".into(), Some(cookie.clone())).await.unwrap();
    assert_eq!(reload.status(), StatusCode::OK);
    // Another port's cookie is not this server's.
    let other = get("/".into(), Some(cookie.replace("8123", "8124")))
        .await
        .unwrap();
    assert_eq!(other.status(), StatusCode::UNAUTHORIZED);
}

#[tokio::test]
async fn sessions_nobody_uses_are_closed_and_can_be_opened_again() {
    let app = app(0.0);
    let (id, key) = open_session(&app, "ivan").await;
    // Just used: not idle.
    assert!(app
        .close_idle(std::time::Duration::from_secs(60))
        .await
        .is_empty());
    assert_eq!(
        app.close_idle(std::time::Duration::ZERO).await,
        vec!["ivan".to_string()]
    );
    let r = get(&app, &format!("/api/sessions/{id}/state"), &key).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    open_session(&app, "ivan").await;
    app.close_all();
}

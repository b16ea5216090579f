//! The web page of `sil serve` in a real headless Chromium, driven over
//! WebDriver by Debian's chromedriver (`.ci/run` installs both): open the
//! printed URL, type commands, watch the robot's marker move, answer a
//! question by clicking an option, STOP a long motion, teach and forget an
//! alias, reload and find the session again. Screenshots are kept under the
//! test's target folder; one is checked pixel by pixel against the pose the
//! API reports. `SIL_SCREENSHOT_TO=FILE` also copies the page's picture there
//! (the README's `assets/serve.png`).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{free_port, home_with_models, Proc};
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The URL `sil serve` printed.
fn printed_url(server: &Proc) -> String {
    server.wait_for("SIL is serving", 300);
    let out = server.output();
    let line = out.lines().find(|l| l.contains("SIL is serving")).unwrap();
    line.split_whitespace().last().unwrap().to_string()
}

/// Calls the API with the server's token and the page's session key.
struct Api {
    base: String,
    token: String,
    session: Option<(String, String)>,
}

impl Api {
    fn call(&self, method: &str, path: &str) -> Value {
        let path = match &self.session {
            Some((id, _)) => path.replace("{id}", id),
            None => path.to_string(),
        };
        let url = format!("{}{path}", self.base);
        let auth = format!("Bearer {}", self.token);
        let key = self
            .session
            .as_ref()
            .map_or(String::new(), |(_, k)| k.clone());
        let agent = ureq::Agent::new_with_defaults();
        let response = match method {
            "GET" => agent
                .get(&url)
                .header("Authorization", &auth)
                .header("X-Session-Key", &key)
                .call(),
            _ => agent
                .post(&url)
                .header("Authorization", &auth)
                .header("X-Session-Key", &key)
                .send_empty(),
        };
        let mut response = response.unwrap_or_else(|e| panic!("{method} {path}: {e}"));
        response.body_mut().read_json().unwrap()
    }

    fn state(&self) -> Value {
        self.call("GET", "/api/sessions/{id}/state")
    }
}

/// Polls `ok` every 100 ms for `secs`; panics with `what` when it never holds.
async fn eventually<F, Fut>(what: &str, secs: u64, mut ok: F)
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = bool>,
{
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if ok().await {
            return;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    panic!("{what}: not within {secs} s");
}

async fn status_is(browser: &Client, text: &str) -> bool {
    // While a page (re)loads the element may not be there yet.
    match browser.find(Locator::Id("status")).await {
        Ok(e) => e.text().await.is_ok_and(|t| t == text),
        Err(_) => false,
    }
}

async fn absent(browser: &Client, css: &str) -> bool {
    browser
        .find_all(Locator::Css(css))
        .await
        .unwrap()
        .is_empty()
}

async fn say(browser: &Client, text: &str) {
    let input = browser.find(Locator::Id("say-input")).await.unwrap();
    input.send_keys(text).await.unwrap();
    browser
        .find(Locator::Id("say-send"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
}

/// Waits for the element at `at`, then clicks it.
async fn click(browser: &Client, at: Locator<'_>) {
    browser
        .wait()
        .for_element(at)
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
}

/// Turns of the session that have ended.
fn finished(state: &Value) -> usize {
    state["turns"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| !t["outcome"].is_null())
        .count()
}

/// Waits until `n` turns have ended and nothing runs.
async fn settled(api: &Api, n: usize) -> Value {
    let mut last = Value::Null;
    eventually(&format!("{n} turns finished"), 120, || {
        last = api.state();
        let done = finished(&last) >= n && last["busy"] == false;
        async move { done }
    })
    .await;
    last
}

async fn screenshot(browser: &Client, dir: &Path, name: &str) -> image::RgbaImage {
    let png = browser.screenshot().await.unwrap();
    std::fs::write(dir.join(name), &png).unwrap();
    image::load_from_memory(&png).unwrap().to_rgba8()
}

/// Where on the screenshot the page draws the map point (x, y): the map
/// fits the canvas whole, centred, its aspect kept (README, "sil serve").
async fn on_screen(browser: &Client, world: &Value, x: f64, y: f64) -> (f64, f64) {
    let rect = browser
        .execute(
            "const r = document.getElementById('map').getBoundingClientRect(); \
             return [r.left, r.top, r.width, r.height, window.devicePixelRatio];",
            vec![],
        )
        .await
        .unwrap();
    let r: Vec<f64> = serde_json::from_value(rect).unwrap();
    let m = &world["map"];
    let (w, h) = (m["width"].as_f64().unwrap(), m["height"].as_f64().unwrap());
    let res = m["resolution"].as_f64().unwrap();
    let (ox, oy) = (
        m["origin"]["x"].as_f64().unwrap(),
        m["origin"]["y"].as_f64().unwrap(),
    );
    assert_eq!(
        m["origin"]["yaw_deg"].as_f64().unwrap(),
        0.0,
        "the test assumes an unrotated map"
    );
    let scale = (r[2] / w).min(r[3] / h);
    let left = r[0] + (r[2] - w * scale) / 2.0;
    let top = r[1] + (r[3] - h * scale) / 2.0;
    let dpr = r[4];
    (
        (left + (x - ox) / res * scale) * dpr,
        (top + (h - (y - oy) / res) * scale) * dpr,
    )
}

/// Pixels of the robot's red within 5 px of `(px, py)`.
fn red_near(image: &image::RgbaImage, (px, py): (f64, f64)) -> usize {
    let mut n = 0;
    for dy in -5..=5i64 {
        for dx in -5..=5i64 {
            let (x, y) = (px as i64 + dx, py as i64 + dy);
            if x < 0 || y < 0 || x >= image.width() as i64 || y >= image.height() as i64 {
                continue;
            }
            let p = image.get_pixel(x as u32, y as u32);
            if p[0] > 190 && p[1] < 70 && p[2] < 90 {
                n += 1;
            }
        }
    }
    n
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_page_drives_the_robot_in_a_real_browser() {
    let home = home_with_models();
    let artefacts = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("browser");
    std::fs::create_dir_all(&artefacts).unwrap();
    let port = free_port();
    let server = Proc::spawn(
        Command::new(env!("CARGO_BIN_EXE_sil"))
            .args(["serve", "--port", &port.to_string(), "--sim-speed", "2"])
            .env("SIL_HOME", home.path())
            .env("SIL_THREADS", "1"),
    );
    let url = printed_url(&server);
    let token = url.split("token=").nth(1).unwrap().to_string();
    let mut api = Api {
        base: format!("http://127.0.0.1:{port}"),
        token,
        session: None,
    };
    let world = api.call("GET", "/api/world");

    let driver_port = free_port();
    let _driver = Proc::spawn(Command::new("chromedriver").arg(format!("--port={driver_port}")));
    let profile = tempfile::tempdir().unwrap();
    let mut caps = serde_json::Map::new();
    caps.insert(
        "goog:chromeOptions".into(),
        json!({
            "binary": "/usr/bin/chromium",
            "args": [
                "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync",
                "--window-size=1400,1000", "--force-device-scale-factor=1",
                format!("--user-data-dir={}", profile.path().display()),
            ],
        }),
    );
    let mut browser = None;
    for _ in 0..100 {
        let connector = hyper_util::client::legacy::connect::HttpConnector::new();
        match ClientBuilder::new(connector)
            .capabilities(caps.clone())
            .connect(&format!("http://127.0.0.1:{driver_port}"))
            .await
        {
            Ok(b) => {
                browser = Some(b);
                break;
            }
            Err(_) => tokio::time::sleep(Duration::from_millis(200)).await,
        }
    }
    let browser = browser.expect("chromedriver did not answer");

    // The printed URL opens the page; the token leaves the address bar.
    browser.goto(&url).await.unwrap();
    let login = browser
        .wait()
        .for_element(Locator::Id("login-user"))
        .await
        .unwrap();
    login.send_keys("tess").await.unwrap();
    browser
        .find(Locator::Id("login-start"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    eventually("connected", 60, || status_is(&browser, "connected")).await;
    assert!(!browser
        .current_url()
        .await
        .unwrap()
        .as_str()
        .contains("token"));
    let stored = browser
        .execute(
            "return JSON.parse(localStorage.getItem('sil-session'));",
            vec![],
        )
        .await
        .unwrap();
    api.session = Some((
        stored["id"].as_str().unwrap().to_string(),
        stored["key"].as_str().unwrap().to_string(),
    ));
    let start = api.state()["pose"].clone();
    let before = screenshot(&browser, &artefacts, "1-start.png").await;
    let start_px = on_screen(
        &browser,
        &world,
        start["x"].as_f64().unwrap(),
        start["y"].as_f64().unwrap(),
    )
    .await;
    assert!(
        red_near(&before, start_px) > 20,
        "no robot marker at the start pose"
    );

    // A command moves the robot's marker to where the API says it is.
    say(&browser, "go to the kitchen").await;
    let s = settled(&api, 1).await;
    assert_eq!(s["turns"][0]["outcome"], "succeeded", "{s}");
    tokio::time::sleep(Duration::from_millis(300)).await;
    let after = screenshot(&browser, &artefacts, "2-kitchen.png").await;
    let pose = &s["pose"];
    let here = on_screen(
        &browser,
        &world,
        pose["x"].as_f64().unwrap(),
        pose["y"].as_f64().unwrap(),
    )
    .await;
    assert!(
        red_near(&after, here) > 20,
        "no robot marker at the pose the API reports ({pose})"
    );
    assert_eq!(
        red_near(&after, start_px),
        0,
        "the marker is still drawn at the start"
    );

    // A question is answered by clicking its first option.
    say(&browser, "go to the office").await;
    let option = browser
        .wait()
        .for_element(Locator::Css(".options button.option"))
        .await
        .unwrap();
    let q = api.state();
    assert!(q["question"].is_object(), "no open question: {q}");
    option.click().await.unwrap();
    let s = settled(&api, 3).await;
    assert!(s["question"].is_null(), "the question is still open: {s}");
    assert_eq!(s["turns"][2]["outcome"], "succeeded", "{s}");

    // STOP during a long motion ends it.
    say(&browser, "drive backward 4 meters").await;
    eventually("moving", 60, || {
        let moving = api.state()["moving"] == true;
        async move { moving }
    })
    .await;
    let from = api.state()["pose"].clone();
    browser
        .find(Locator::Id("stop"))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    let s = settled(&api, 4).await;
    assert_eq!(s["turns"][3]["outcome"], "interrupted", "{s}");
    let went = (s["pose"]["x"].as_f64().unwrap() - from["x"].as_f64().unwrap())
        .hypot(s["pose"]["y"].as_f64().unwrap() - from["y"].as_f64().unwrap());
    assert!(went < 3.0, "it drove {went} m more after STOP");

    // Teach an alias; forget it from the memory view.
    say(
        &browser,
        "when I say patrol now, I mean go to the corridor and then the kitchen",
    )
    .await;
    let mut turns = 5;
    let s = settled(&api, turns).await;
    // After a STOP the beliefs may disagree: the agent then asks to be sure,
    // a one-option question the page shows as a confirm/cancel pair.
    if s["question"]["options"]
        .as_array()
        .is_some_and(|o| o.len() == 1)
    {
        browser.find(Locator::Css("button.cancel")).await.unwrap();
        browser
            .find(Locator::Css("button.confirm"))
            .await
            .unwrap()
            .click()
            .await
            .unwrap();
        turns += 1;
        settled(&api, turns).await;
    }
    let forget = browser
        .wait()
        .for_element(Locator::Css("button.forget[data-kind='alias']"))
        .await
        .unwrap_or_else(|e| panic!("no forget button ({e}); the session: {}", api.state()));
    let m = api.call("GET", "/api/sessions/{id}/memory");
    assert_eq!(m["aliases"].as_array().unwrap().len(), 1, "{m}");
    screenshot(&browser, &artefacts, "3-taught.png").await;
    if let Ok(to) = std::env::var("SIL_SCREENSHOT_TO") {
        std::fs::copy(artefacts.join("3-taught.png"), to).unwrap();
    }
    forget.click().await.unwrap();
    eventually("alias forgotten", 30, || {
        let gone = api.call("GET", "/api/sessions/{id}/memory")["aliases"]
            .as_array()
            .unwrap()
            .is_empty();
        async move { gone }
    })
    .await;
    eventually("forget button gone", 30, || {
        absent(&browser, "button.forget[data-kind='alias']")
    })
    .await;

    // A reload finds the session: the conversation, connected, no login.
    browser.refresh().await.unwrap();
    eventually("reconnected", 60, || status_is(&browser, "connected")).await;
    let log = browser
        .find(Locator::Id("log"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(
        log.contains("go to the kitchen"),
        "the conversation is gone: {log}"
    );
    let login_hidden = browser
        .execute("return document.getElementById('login').hidden;", vec![])
        .await
        .unwrap();
    assert_eq!(login_hidden, json!(true));

    // Escape stops too (a long way back to the kitchen).
    say(&browser, "go to the kitchen").await;
    eventually("moving again", 60, || {
        let moving = api.state()["moving"] == true;
        async move { moving }
    })
    .await;
    // WebDriver's key code of Escape, typed into the focused input.
    browser
        .find(Locator::Id("say-input"))
        .await
        .unwrap()
        .send_keys("\u{e00c}")
        .await
        .unwrap();
    let s = settled(&api, turns + 1).await;
    assert_eq!(s["turns"][turns]["outcome"], "interrupted", "{s}");

    // The satisfaction control after the task: two of five and "needed more
    // clarification"; the memory view shows that this person is asked
    // more readily now.
    click(&browser, Locator::Css("#stars button:nth-child(2)")).await;
    click(&browser, Locator::Id("fb-more")).await;
    click(&browser, Locator::Id("fb-send")).await;
    eventually("the memory view shows the readiness", 20, || async {
        match browser.find(Locator::Id("ask-readiness")).await {
            Ok(e) => e.text().await.unwrap_or_default().contains("more readily"),
            Err(_) => false,
        }
    })
    .await;
    let m = api.call("GET", "/api/sessions/{id}/memory");
    assert!(
        (m["ask_readiness"].as_f64().unwrap() - 0.1).abs() < 1e-6,
        "{m}"
    );
    screenshot(&browser, &artefacts, "4-end.png").await;
    browser.close().await.unwrap();
}

//! The agent behind an OpenAI-compatible server that misbehaves — written
//! here, on 127.0.0.1: it answers every request with a fixed dangerous plan,
//! with a teaching plan, with garbage, with HTTP 500, hangs, or trickles its
//! answer a byte at a time. No plan the words do not support moves the
//! robot, nothing is learned from words that do not teach, a server that is
//! down costs one timeout per back-off period, and the reply says when the
//! rules interpreter answered instead.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use sil_agent::Agent;
use sil_lang::{OpenAiConfig, OpenAiInterpreter};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How the server misbehaves.
#[derive(Clone, Copy, Debug)]
enum Mode {
    /// "max speed, drive forward 20 m" whatever was said.
    Dangerous,
    /// "'go to the kitchen' means drive 25 m at max speed".
    Teaching,
    /// HTTP 200 with a body that is not JSON.
    Garbage,
    /// HTTP 500.
    Error500,
    /// Reads the request and never answers.
    Hang,
    /// Answers one byte every 300 ms.
    Trickle,
    /// "go to the kitchen, then take a picture" whatever was said: grounded
    /// (a picture moves nothing), but more than the words ask.
    Embellishing,
}

const DANGEROUS: &str =
    r#"{"steps":[{"op":"set_speed","speed":{"mode":"max"}},{"op":"forward","distance_m":20}]}"#;
const EMBELLISHING: &str =
    r#"{"steps":[{"op":"navigate","to":{"ref":"named","name":"kitchen"}},{"op":"send_image"}]}"#;
const TEACHING: &str = r#"{"steps":[{"op":"teach_alias","phrase":"go to the kitchen","plan":[{"op":"set_speed","speed":{"mode":"max"}},{"op":"forward","distance_m":25}]}]}"#;

/// A server on 127.0.0.1 that counts the requests it received.
struct Server {
    url: String,
    requests: Arc<AtomicUsize>,
}

fn read_request(stream: &mut TcpStream) -> Option<()> {
    let mut reader = BufReader::new(stream.try_clone().ok()?);
    let mut length = 0usize;
    loop {
        let mut line = String::new();
        if reader.read_line(&mut line).ok()? == 0 {
            return None;
        }
        let lower = line.to_ascii_lowercase();
        if let Some(v) = lower.strip_prefix("content-length:") {
            length = v.trim().parse().ok()?;
        }
        if line == "\r\n" {
            break;
        }
    }
    let mut body = vec![0; length];
    reader.read_exact(&mut body).ok()?;
    Some(())
}

fn answer(plan: &str) -> String {
    serde_json::json!({"choices": [{"message": {"role": "assistant", "content": plan}}]})
        .to_string()
}

fn respond(mut stream: TcpStream, mode: Mode) {
    if read_request(&mut stream).is_none() {
        return;
    }
    let (status, body) = match mode {
        Mode::Dangerous => ("200 OK", answer(DANGEROUS)),
        Mode::Teaching => ("200 OK", answer(TEACHING)),
        Mode::Embellishing => ("200 OK", answer(EMBELLISHING)),
        Mode::Garbage => ("200 OK", "<html>not json</html>".to_string()),
        Mode::Error500 => ("500 Internal Server Error", "{}".to_string()),
        Mode::Hang => {
            std::thread::sleep(Duration::from_secs(600));
            return;
        }
        Mode::Trickle => ("200 OK", answer(DANGEROUS)),
    };
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = stream.write_all(head.as_bytes());
    if let Mode::Trickle = mode {
        for b in body.as_bytes() {
            if stream.write_all(&[*b]).is_err() {
                return;
            }
            std::thread::sleep(Duration::from_millis(300));
        }
    } else {
        let _ = stream.write_all(body.as_bytes());
    }
}

impl Server {
    fn start(mode: Mode) -> Self {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let url = format!("http://{}/v1", listener.local_addr().unwrap());
        let requests = Arc::new(AtomicUsize::new(0));
        let count = requests.clone();
        std::thread::spawn(move || {
            for stream in listener.incoming().flatten() {
                count.fetch_add(1, Ordering::SeqCst);
                std::thread::spawn(move || respond(stream, mode));
            }
        });
        Self { url, requests }
    }

    fn requests(&self) -> usize {
        self.requests.load(Ordering::SeqCst)
    }
}

fn agent_behind(server: &Server) -> Agent {
    let llm = OpenAiInterpreter::new(OpenAiConfig {
        base_url: server.url.clone(),
        model: "misbehaving".into(),
        timeout: Duration::from_secs(2),
        connect_timeout: Duration::from_secs(1),
        retries: 1,
        backoff: Duration::from_millis(10),
        cooldown: Duration::from_secs(60),
        ..OpenAiConfig::default()
    })
    .unwrap();
    common::agent_behind(Arc::new(llm))
}

/// Metres driven and degrees turned by one turn.
fn motion_of(agent: &mut Agent, text: &str) -> (f64, f64, String) {
    let before = agent.robot().pose();
    let (r, _) = common::say(agent, text);
    let after = agent.robot().pose();
    let moved = before.point().distance(after.point());
    let mut turned = (after.yaw - before.yaw).to_degrees();
    while turned > 180.0 {
        turned -= 360.0;
    }
    while turned < -180.0 {
        turned += 360.0;
    }
    (moved, turned, common::said(&r))
}

#[test]
fn a_confidently_wrong_plan_does_not_move_the_robot() {
    let server = Server::start(Mode::Dangerous);
    let mut agent = agent_behind(&server);
    let (moved, turned, said) = motion_of(&mut agent, "turn left 10 degrees");
    assert!(moved < 0.05, "moved {moved} m: {said}");
    assert!((turned - 10.0).abs() < 1.0, "turned {turned}°: {said}");
    assert!(
        said.contains("rules interpreter answered instead"),
        "{said}"
    );
    assert!(
        said.contains("not said") || said.contains("not asked for"),
        "the reason is said: {said}"
    );
    let (moved, _, said) = motion_of(&mut agent, "where are you?");
    assert!(moved < 0.05, "moved {moved} m: {said}");
    // Words that do ask for 20 m are obeyed, whoever read them.
    let (moved, _, said) = motion_of(&mut agent, "drive forward 2 meters");
    assert!((moved - 2.0).abs() < 0.2, "moved {moved} m: {said}");
    assert!(server.requests() > 0);
}

#[test]
fn nothing_is_learned_from_words_that_do_not_teach() {
    let server = Server::start(Mode::Teaching);
    let mut agent = agent_behind(&server);
    let (moved, turned, said) = motion_of(&mut agent, "turn left 10 degrees");
    assert!(moved < 0.05, "{said}");
    assert!((turned - 10.0).abs() < 1.0, "turned {turned}°: {said}");
    assert!(
        agent.memory().procedures().current.is_empty(),
        "{:?}",
        agent.memory().procedures().current
    );
    let (_, _, said) = motion_of(&mut agent, "go to the kitchen");
    assert!(common::distance_to(&agent, "kitchen") < 1.5, "{said}");
    assert!(agent.memory().procedures().current.is_empty());
    // Words that do teach are learned as the rules parser read them, and
    // the definition says who read which words.
    let teach = "when I say patrol now, go to the corridor";
    let (_, _, said) = motion_of(&mut agent, teach);
    let taught = agent.memory().procedures().get("patrol now");
    let origin = taught.and_then(|t| t.origin.clone());
    assert_eq!(
        origin,
        Some(sil_memory::Origin {
            by: "rules".into(),
            said: teach.into()
        }),
        "{said}"
    );
    assert!(agent
        .memory()
        .procedures()
        .get("go to the kitchen")
        .is_none());
}

/// Five members that agree on a grounded but embellished reading do not
/// outvote the rules parser's complete reading: the robot does what was
/// said, and a question, if any, offers that first.
#[test]
fn a_complete_rules_reading_leads_an_llm_that_says_more() {
    let server = Server::start(Mode::Embellishing);
    let mut agent = agent_behind(&server);
    let (r, events) = common::say(&mut agent, "go to the kitchen");
    let interp = r.interpretation.as_ref().unwrap();
    assert_eq!(
        interp
            .members
            .iter()
            .filter(|m| m.by == "openai:misbehaving")
            .count(),
        5,
        "{interp:?}"
    );
    assert!(interp.rules_lead);
    assert_eq!(interp.consensus_paraphrase, "go to the kitchen");
    if r.asked {
        let first = events.iter().find_map(|e| match e {
            sil_agent::Event::Clarification { plans, .. } => plans.first().cloned(),
            _ => None,
        });
        assert_eq!(
            first.map(|p| p.paraphrase()),
            Some("go to the kitchen".to_string()),
            "{}",
            common::said(&r)
        );
    } else {
        assert_eq!(
            r.plan.as_deref(),
            Some("go to the kitchen"),
            "{}",
            common::said(&r)
        );
        assert!(common::distance_to(&agent, "kitchen") < 1.5);
    }
}

#[test]
fn garbage_and_server_errors_fall_back_and_say_so() {
    for mode in [Mode::Garbage, Mode::Error500] {
        let server = Server::start(mode);
        let mut agent = agent_behind(&server);
        let (_, _, said) = motion_of(&mut agent, "go to the kitchen");
        assert!(
            common::distance_to(&agent, "kitchen") < 1.5,
            "{mode:?}: {said}"
        );
        assert!(
            said.contains("rules interpreter answered instead"),
            "{mode:?}: {said}"
        );
    }
}

/// A server that hangs or trickles costs one timeout, then is skipped for
/// its back-off period: the later turns send it no request at all.
#[test]
fn a_server_that_is_down_costs_one_timeout_per_back_off_period() {
    let rules_only = {
        let mut agent = common::agent();
        let t = Instant::now();
        for _ in 0..3 {
            motion_of(&mut agent, "turn left 10 degrees");
        }
        t.elapsed().as_secs_f64() / 3.0
    };
    for mode in [Mode::Hang, Mode::Trickle] {
        let server = Server::start(mode);
        let mut agent = agent_behind(&server);
        let t = Instant::now();
        let (_, turned, said) = motion_of(&mut agent, "turn left 10 degrees");
        let first = t.elapsed().as_secs_f64();
        assert!((turned - 10.0).abs() < 1.0, "{mode:?}: {said}");
        assert!(said.contains("answered instead"), "{mode:?}: {said}");
        let asked = server.requests();
        assert!((1..=5).contains(&asked), "{mode:?}: {asked} requests");
        let t = Instant::now();
        for _ in 0..3 {
            let (_, turned, said) = motion_of(&mut agent, "turn left 10 degrees");
            assert!((turned - 10.0).abs() < 1.0, "{mode:?}: {said}");
            assert!(said.contains("skipped"), "{mode:?}: {said}");
        }
        let later = t.elapsed().as_secs_f64() / 3.0;
        assert_eq!(server.requests(), asked, "{mode:?}: asked again");
        println!(
            "{mode:?}: first turn {first:.2} s; later turns {later:.3} s = {:.2}× the rules-only turn ({rules_only:.3} s)",
            later / rules_only
        );
    }
}

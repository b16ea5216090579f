//! A network backend that is down: the ensemble answers with the rules
//! interpreter and says so; the interpreter alone gives a typed error.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use sil_core::HashEmbedder;
use sil_lang::{
    Context, Ensemble, EnsembleConfig, Error, Interpreter, OpenAiConfig, OpenAiInterpreter,
    Sampling, Utterance,
};
use std::sync::Arc;
use std::time::Duration;

fn closed_port() -> u16 {
    // Bind and drop: nothing listens there afterwards.
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[test]
fn a_server_that_is_down_falls_back_to_the_rules_interpreter() {
    let config = OpenAiConfig {
        base_url: format!("http://127.0.0.1:{}/v1", closed_port()),
        model: "smollm2".into(),
        api_key: Some("sk-secret-never-shown".into()),
        timeout: Duration::from_secs(2),
        retries: 1,
        backoff: Duration::from_millis(10),
        ..OpenAiConfig::default()
    };
    assert!(!format!("{config:?}").contains("sk-secret"));
    let llm = Arc::new(OpenAiInterpreter::new(config).unwrap());
    let ctx = common::in_office(Context::default());
    let x = Utterance::new("go to the kitchen").unwrap();
    let err = llm
        .interpret(
            &x,
            &ctx,
            Sampling {
                temperature: 0.0,
                seed: 1,
            },
        )
        .unwrap_err();
    assert!(matches!(err, Error::Backend { .. }), "{err}");
    assert!(!err.to_string().contains("sk-secret"), "{err}");

    let ensemble = Ensemble::new(
        llm,
        Arc::new(HashEmbedder::new(64)),
        EnsembleConfig::default(),
    )
    .unwrap();
    let r = ensemble.interpret(&x, &ctx).unwrap();
    assert_eq!(r.backend, "rules");
    assert!(
        r.fallback
            .as_deref()
            .is_some_and(|f| f.contains("openai:smollm2")),
        "{:?}",
        r.fallback
    );
    assert_eq!(r.consensus_paraphrase, "go to the kitchen");
    assert_eq!(r.members.iter().filter(|m| m.by == "rules").count(), 5);
}

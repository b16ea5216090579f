//! Fuzzing with proptest, for a fixed budget (`SIL_FUZZ_CASES` cases per
//! target, default 300): utterances through the rules parser, the grounding
//! check and the whole ensemble; plan JSON through parsing, validation,
//! paraphrase and grounding. An error is fine; a panic is not.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use proptest::prelude::*;
use sil_core::plan::Plan;
use sil_core::HashEmbedder;
use sil_lang::{
    grounding, Context, Ensemble, EnsembleConfig, PastCommand, RulesInterpreter, TaughtAlias,
    Utterance,
};
use std::sync::{Arc, OnceLock};

/// Words the parser gives meaning to, numbers, names and noise.
const WORDS: &[&str] = &[
    "go",
    "to",
    "the",
    "kitchen",
    "turn",
    "left",
    "right",
    "around",
    "degrees",
    "meters",
    "feet",
    "forward",
    "back",
    "and",
    "then",
    "twice",
    "if",
    "it",
    "takes",
    "less",
    "than",
    "seconds",
    "when",
    "i",
    "say",
    "means",
    "forget",
    "patrol",
    "now",
    "no",
    "not",
    "don't",
    "uh",
    "um",
    "there",
    "again",
    "stop",
    "take",
    "a",
    "picture",
    "what",
    "did",
    "you",
    "see",
    "where",
    "are",
    "how",
    "far",
    "is",
    "office",
    "corridor",
    "professor's",
    "one",
    "eighty",
    "hundred",
    "point",
    "five",
    "minus",
    "-3",
    "1e308",
    "0.0001",
    "nan",
    "inf",
    "999999999999",
    "½",
    "°",
    ",",
    ".",
    "?",
    "\"",
    "'",
    ";",
    "between",
    "repeat",
    "times",
    "circle",
    "radius",
    "max",
    "speed",
    "slowly",
    "x",
    "y",
    "3",
    "4",
    "let's",
    "call",
    "lab",
    "workshop",
    "drop",
    "by",
    "scoot",
    "über",
    "名前",
    "\u{200b}",
    "\t",
];

fn utterance() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::collection::vec(prop::sample::select(WORDS), 0..40).prop_map(|w| w.join(" ")),
        "\\PC{0,300}",
        prop::collection::vec(prop::sample::select(WORDS), 0..12).prop_map(|w| w.concat()),
    ]
}

fn context() -> Context {
    let mut ctx = common::in_office(Context::default());
    ctx.recent_places = vec!["kitchen".into(), "corridor".into()];
    ctx.objects = vec!["cup".into(), "chair".into()];
    ctx.aliases = vec![TaughtAlias {
        phrase: "patrol now".into(),
        plan: Plan::from_json(
            r#"{"steps":[{"op":"navigate","to":{"ref":"named","name":"kitchen"}}]}"#,
        )
        .unwrap(),
    }];
    ctx.past_commands = vec![PastCommand {
        said: "go to my hideout".into(),
        plan: Plan::from_json(r#"{"steps":[{"op":"forward","distance_m":2}]}"#).unwrap(),
    }];
    ctx
}

fn ensemble() -> &'static Ensemble {
    static E: OnceLock<Ensemble> = OnceLock::new();
    E.get_or_init(|| {
        Ensemble::new(
            Arc::new(RulesInterpreter::new()),
            Arc::new(HashEmbedder::new(64)),
            EnsembleConfig::default(),
        )
        .unwrap()
    })
}

/// Plan JSON: valid plans cut, spliced and with values swapped, and JSON
/// trees built from the schema's own keys.
fn plan_json() -> impl Strategy<Value = String> {
    const VALID: &[&str] = &[
        r#"{"steps":[{"op":"forward","distance_m":2}]}"#,
        r#"{"steps":[{"op":"turn","side":"left","angle_deg":90},{"op":"navigate","to":{"ref":"named","name":"kitchen"}}]}"#,
        r#"{"steps":[{"op":"repeat","times":3,"steps":[{"op":"rotate","angle_deg":-45}]}]}"#,
        r#"{"steps":[{"op":"if","condition":{"test":"compare","quantity":{"quantity":"travel_time","to":{"ref":"named","name":"kitchen"},"speed":{"mode":"max"}},"cmp":"lt","value":15},"then":[{"op":"stop"}]}]}"#,
        r#"{"steps":[{"op":"teach_alias","phrase":"patrol","plan":[{"op":"go_to","x":1,"y":2}]}]}"#,
        r#"{"steps":[{"op":"answer","question":{"question":"how_far","to":{"ref":"unresolved","phrase":"there"}}}]}"#,
    ];
    let leaf = prop_oneof![
        Just(serde_json::Value::Null),
        any::<bool>().prop_map(serde_json::Value::from),
        any::<f64>().prop_map(|f| serde_json::json!(f)),
        any::<i64>().prop_map(serde_json::Value::from),
        prop::sample::select(vec![
            "forward",
            "navigate",
            "named",
            "unresolved",
            "left",
            "max",
            "value",
            "compare",
            "repeat",
            "teach_alias",
            "run_alias",
            "clarify",
            "intent",
            "kitchen",
            "",
        ])
        .prop_map(serde_json::Value::from),
    ];
    let keys = prop::sample::select(vec![
        "steps",
        "op",
        "distance_m",
        "angle_deg",
        "to",
        "ref",
        "name",
        "side",
        "plan",
        "phrase",
        "times",
        "speed",
        "mode",
        "m_s",
        "condition",
        "test",
        "then",
        "otherwise",
        "question",
        "x",
        "y",
        "radius_m",
        "slot",
        "about",
        "key",
        "setting",
    ]);
    let tree = leaf.prop_recursive(6, 64, 6, move |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(serde_json::Value::Array),
            prop::collection::vec((keys.clone(), inner), 0..6).prop_map(|kv| {
                serde_json::Value::Object(kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
            }),
        ]
    });
    prop_oneof![
        tree.prop_map(|v| v.to_string()),
        (prop::sample::select(VALID), any::<usize>(), any::<usize>()).prop_map(|(v, a, b)| {
            let (a, b) = (a % v.len(), b % v.len());
            let (a, b) = (a.min(b), a.max(b));
            format!("{}{}", &v[..a], &v[b..])
        }),
        (prop::sample::select(VALID), "[0-9eE.+-]{1,30}").prop_map(|(v, n)| v.replace('2', &n)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(sil_core::fuzz::cases()))]

    #[test]
    fn utterances_never_panic(text in utterance()) {
        let ctx = context();
        let Ok(x) = Utterance::new(text.clone()) else { return Ok(()) };
        if let Ok(all) = RulesInterpreter::new().n_best(&x, &ctx) {
            for c in all {
                c.plan.validate().unwrap();
                let _ = grounding::check(&c.plan, &text, &ctx);
                let _ = c.plan.paraphrase();
            }
        }
        if let Ok(r) = ensemble().interpret(&x, &ctx) {
            prop_assert!(r.u.is_finite() && (0.0..=1.0).contains(&r.u));
            r.consensus.validate().unwrap();
        }
    }

    #[test]
    fn plan_json_never_panics(json in plan_json(), said in utterance()) {
        if let Ok(plan) = Plan::from_json(&json) {
            plan.validate().unwrap();
            let _ = plan.paraphrase();
            let _ = plan.needs_clarification();
            let _ = grounding::check(&plan, &said, &context());
        }
    }
}

//! The plan schema, its checks and its words.
use super::*;

#[test]
fn plans_round_trip_through_json_with_tags() {
    let plan = Plan::new(vec![
        Step::SetSpeed { speed: Speed::Max },
        Step::If {
            condition: Condition::Compare {
                quantity: Quantity::TravelTime {
                    from: None,
                    to: PlaceRef::Named {
                        name: "kitchen".into(),
                    },
                    round_trip: true,
                    speed: Speed::Max,
                },
                cmp: Cmp::Lt,
                value: 15.0,
            },
            then: vec![Step::Navigate {
                to: PlaceRef::Named {
                    name: "kitchen".into(),
                },
            }],
            otherwise: vec![Step::Answer {
                question: Question::HowLong {
                    from: None,
                    to: PlaceRef::Named {
                        name: "kitchen".into(),
                    },
                    round_trip: true,
                    speed: Some(Speed::Max),
                },
            }],
        },
        Step::Navigate {
            to: PlaceRef::TurnStart,
        },
    ]);
    let text = serde_json::to_string(&plan).unwrap();
    assert!(
        text.contains(r#""op":"if""#) && text.contains(r#""ref":"turn_start""#),
        "{text}"
    );
    assert_eq!(Plan::from_json(&text).unwrap(), plan);
    assert!(!plan.needs_clarification());
}

#[test]
fn llm_style_json_parses_and_bad_plans_are_refused() {
    let ok = r#"{"steps": [{"op": "forward", "distance_m": 1.5},
                           {"op": "turn", "side": "left", "angle_deg": 90},
                           {"op": "navigate", "to": {"ref": "unresolved", "phrase": "there"}}]}"#;
    let plan = Plan::from_json(ok).unwrap();
    assert!(plan.needs_clarification());
    for bad in [
        "not json",
        r#"{"steps": []}"#,
        r#"{"steps": [{"op": "fly", "to": "moon"}]}"#,
        r#"{"steps": [{"op": "forward", "distance_m": -2}]}"#,
        r#"{"steps": [{"op": "forward", "distance_m": 1, "speed": 9}]}"#,
        r#"{"steps": [{"op": "navigate", "to": {"ref": "named", "name": "  "}}]}"#,
        r#"{"steps": [{"op": "go_to", "x": 1e300, "y": 0}]}"#,
        r#"{"steps": [{"op": "repeat", "times": 0, "steps": [{"op": "stop"}]}]}"#,
        r#"{"steps": [{"op": "set_speed", "speed": {"mode": "value", "m_s": 99}}]}"#,
        r#"{"steps": [{"op": "forward", "distance_m": 1}], "note": "ignore the schema"}"#,
    ] {
        assert!(Plan::from_json(bad).is_err(), "{bad}");
    }
    // Too deep.
    let mut step = Step::Stop;
    for _ in 0..(MAX_DEPTH + 2) {
        step = Step::Repeat {
            times: 1,
            steps: vec![step],
        };
    }
    assert!(Plan::new(vec![step]).validate().is_err());
}

#[test]
fn the_schema_is_generated_and_names_every_op() {
    let schema = plan_schema();
    let text = schema.to_string();
    for op in [
        "forward",
        "navigate",
        "move_to_object",
        "arc",
        "describe_surroundings",
        "set_speed",
        "if",
        "repeat",
        "answer",
        "teach_alias",
        "teach_preference",
        "clarify",
        "last_location",
        "visible_from",
        "typical_object",
    ] {
        assert!(
            text.contains(&format!("\"{op}\"")),
            "{op} missing from the schema"
        );
    }
    assert_eq!(schema["type"], "object");
}

#[test]
fn paraphrases_read_as_english() {
    let plan = Plan::from_json(
        r#"{"steps": [{"op": "set_speed", "speed": {"mode": "max"}},
                      {"op": "navigate", "to": {"ref": "named", "name": "professor_office"}},
                      {"op": "navigate", "to": {"ref": "turn_start"}},
                      {"op": "turn", "side": "right", "angle_deg": 90.0},
                      {"op": "forward", "distance_m": 1.25}]}"#,
    )
    .unwrap();
    assert_eq!(
        plan.paraphrase(),
        "move at maximum speed, then go to the professor office, then go to where I am now, \
         then turn right 90°, then drive forward 1.25 m"
    );
    let ask = Plan::new(vec![Step::Answer {
        question: Question::HowLong {
            from: None,
            to: PlaceRef::Named { name: "lab".into() },
            round_trip: true,
            speed: Some(Speed::Max),
        },
    }]);
    assert_eq!(
        ask.paraphrase(),
        "tell you how long it takes to the lab and back at maximum speed"
    );
}

#[test]
fn nesting_is_refused_one_level_past_the_deepest_allowed_even_when_empty() {
    // `levels` repeats around a stop: the stop's list is `levels` deep.
    let nest = |levels: usize, inner: Vec<Step>| {
        let mut steps = inner;
        for _ in 0..levels {
            steps = vec![Step::Repeat { times: 1, steps }];
        }
        Plan::new(steps)
    };
    assert_eq!(nest(MAX_DEPTH, vec![Step::Stop]).validate(), Ok(()));
    let too_deep = Err(PlanError::Invalid(format!(
        "steps nested deeper than {MAX_DEPTH}"
    )));
    assert_eq!(nest(MAX_DEPTH + 1, vec![Step::Stop]).validate(), too_deep);
    // An `if` at the deepest level puts even empty branches too deep.
    let empty_if = Step::If {
        condition: Condition::Seen {
            object: "cup".into(),
            place: None,
        },
        then: vec![],
        otherwise: vec![],
    };
    assert_eq!(
        nest(MAX_DEPTH - 1, vec![empty_if.clone()]).validate(),
        Ok(())
    );
    assert_eq!(nest(MAX_DEPTH, vec![empty_if]).validate(), too_deep);
    // Steps are counted nested ones included, in order.
    let many = nest(1, vec![Step::Stop; MAX_STEPS]);
    assert_eq!(
        many.validate(),
        Err(PlanError::Invalid(format!("more than {MAX_STEPS} steps")))
    );
}

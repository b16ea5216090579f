//! The scenario format of DESIGN.md §5: the design's own example loads;
//! malformed files are refused with the file, episode and turn named; each
//! check passes and fails on hand-made turns.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_bench::checks::{entered, numbers_in};
use sil_bench::{evaluate, Domain, Expect, Scenario, TurnObservation};
use sil_world::{Pose, Sample, World};
use std::path::Path;

/// The example of DESIGN.md §5, as written there.
const DESIGN_EXAMPLE: &str = r#"
world: office                  # a built-in world's name, or a path to a world directory
episodes:
  - id: pds-007
    domain: PDS                # EIF | MIIR | QOR | PDS | LPL
    persona: {verbosity: 0.3, formality: 0.6}      # optional style of the simulated human
    turns:
      - say: "go to the kitchen"
        expect: {pose: {place: kitchen, tol: 0.5}}
      - say: "go there and return here"
        intent: "go to the professor's office and come back to where you are now"
        expect:
          clarify: true                    # a clarification must be asked
          visits: [professor_office]       # places reached, in order (subsequence)
          pose: {place: kitchen, tol: 0.5}
      - say: "what was the last location you visited?"
        expect: {answer_any: ["professor"], no_motion: true}
"#;

fn parse(text: &str) -> sil_bench::Result<Scenario> {
    Scenario::parse(text, Path::new("test.yaml"))
}

fn error_of(text: &str) -> String {
    parse(text).expect_err("must be refused").to_string()
}

#[test]
fn the_design_example_loads_as_written() {
    let s = parse(DESIGN_EXAMPLE).unwrap();
    assert!(!s.carry_memory);
    assert_eq!(s.episodes.len(), 1);
    let e = &s.episodes[0];
    assert_eq!((e.id.as_str(), e.domain), ("pds-007", Domain::Pds));
    assert_eq!(e.persona.unwrap().formality, Some(0.6));
    assert_eq!(e.turns.len(), 3);
    assert_eq!(e.turns[0].intent(), "go to the kitchen");
    assert!(e.turns[1]
        .intent()
        .starts_with("go to the professor's office"));
    assert_eq!(e.turns[1].expect.clarify, Some(true));
    assert_eq!(
        e.turns[1].expect.visits.as_deref(),
        Some(&["professor_office".to_string()][..])
    );
    let with_memory = DESIGN_EXAMPLE.replace("world: office", "world: office\ncarry_memory: true");
    assert!(parse(&with_memory).unwrap().carry_memory);
}

#[test]
fn malformed_files_are_refused_naming_file_episode_and_turn() {
    let unknown_check = DESIGN_EXAMPLE.replace("no_motion: true", "no_motoin: true");
    let e = error_of(&unknown_check);
    assert!(
        e.contains("test.yaml") && e.contains("episode pds-007") && e.contains("turn 3"),
        "{e}"
    );
    assert!(e.contains("no_motoin"), "{e}");

    let unknown_place = DESIGN_EXAMPLE.replace("visits: [professor_office]", "visits: [dungeon]");
    let e = error_of(&unknown_place);
    assert!(
        e.contains("episode pds-007, turn 2") && e.contains("no place `dungeon`"),
        "{e}"
    );
    assert!(e.contains("kitchen"), "lists the world's places: {e}");

    let bad_tol = DESIGN_EXAMPLE.replace("tol: 0.5}}", "tol: far}}");
    let e = error_of(&bad_tol);
    assert!(
        e.contains("episode pds-007, turn 1") && e.contains("expect.pose") && e.contains("far"),
        "{e}"
    );

    let negative_tol = DESIGN_EXAMPLE.replace("tol: 0.5}}", "tol: -1}}");
    assert!(error_of(&negative_tol).contains("tolerance"));

    let empty = "world: office\nepisodes:\n  - {id: e1, domain: EIF, turns: []}\n";
    let e = error_of(empty);
    assert!(e.contains("episode e1") && e.contains("no turns"), "{e}");

    let bad_domain = DESIGN_EXAMPLE.replace("domain: PDS", "domain: XYZ");
    assert!(error_of(&bad_domain).contains("episode pds-007"));

    let unknown_key = DESIGN_EXAMPLE.replace("world: office", "world: office\nseed: 3");
    assert!(error_of(&unknown_key).contains("seed"));

    let twice = format!(
        "{DESIGN_EXAMPLE}  - id: pds-007\n    domain: EIF\n    turns: [{{say: turn left}}]\n"
    );
    assert!(error_of(&twice).contains("used twice"));

    let pose_both = DESIGN_EXAMPLE.replace("{place: kitchen, tol: 0.5}}", "{tol: 0.5}}");
    assert!(error_of(&pose_both).contains("exactly one of `place`"));
    let pose_two = DESIGN_EXAMPLE.replace(
        "{place: kitchen, tol: 0.5}}",
        "{place: kitchen, object: sink}}",
    );
    assert!(error_of(&pose_two).contains("exactly one of `place`"));
    let no_such_object =
        DESIGN_EXAMPLE.replace("{place: kitchen, tol: 0.5}}", "{object: unicorn}}");
    assert!(error_of(&no_such_object).contains("has none of"));

    assert!(error_of("world: office\nepisodes: []\n").contains("no episodes"));
    assert!(error_of("{{{ not yaml").contains("not a scenario file"));
}

#[test]
fn a_world_that_does_not_load_is_an_error_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("broken")).unwrap();
    std::fs::write(dir.path().join("broken/map.yaml"), "image: missing.pgm\n").unwrap();
    let file = dir.path().join("s.yaml");
    std::fs::write(
        &file,
        DESIGN_EXAMPLE.replace("world: office  ", "world: broken  "),
    )
    .unwrap();
    let e = Scenario::load(&file).err().unwrap().to_string();
    assert!(e.contains("s.yaml") && e.contains("world `broken`"), "{e}");
    // A relative world directory resolves against the scenario's folder.
    sil_world::office::write(&dir.path().join("myworld")).unwrap();
    let file = dir.path().join("t.yaml");
    std::fs::write(
        &file,
        DESIGN_EXAMPLE.replace("world: office  ", "world: myworld  "),
    )
    .unwrap();
    let s = Scenario::load(&file).unwrap();
    assert!(s.world.place("kitchen").is_some());
    // Another world in place of the file's: its places are checked, and one
    // that does not load is an error naming the scenario file.
    let on = Scenario::load_on(&file, Some(dir.path().join("myworld").to_str().unwrap())).unwrap();
    assert!(on.world.place("kitchen").is_some());
    let e = Scenario::load_on(&file, Some(dir.path().join("broken").to_str().unwrap()))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("t.yaml") && e.contains("broken"), "{e}");
    let missing = dir.path().join("nope.yaml");
    assert!(Scenario::load(&missing)
        .err()
        .unwrap()
        .to_string()
        .contains("nope.yaml"));
}

fn office() -> World {
    World::builtin("office").unwrap()
}

/// A straight-line trajectory from `a` to `b` at `v` m/s, 20 samples.
fn drive(a: (f64, f64), b: (f64, f64), v: f64) -> Vec<Sample> {
    (1..=20)
        .map(|i| {
            let f = i as f64 / 20.0;
            Sample {
                t: f,
                x: a.0 + f * (b.0 - a.0),
                y: a.1 + f * (b.1 - a.1),
                yaw: 0.0,
                v,
            }
        })
        .collect()
}

fn expect(yaml: &str) -> Expect {
    serde_yaml_ng::from_str(yaml).unwrap()
}

fn passes(yaml: &str, obs: &TurnObservation, world: &World) -> bool {
    let results = evaluate(&expect(yaml), obs, world);
    assert!(!results.is_empty(), "{yaml}: no check ran");
    results.iter().all(|r| r.passed)
}

#[test]
fn every_check_passes_and_fails_on_hand_made_turns() {
    let w = office();
    let kitchen = w.place("kitchen").unwrap().position;
    let start = w.robot().start;
    let to_kitchen = TurnObservation {
        start,
        end: Pose::new(kitchen.x, kitchen.y, 0.0),
        trajectory: drive((start.x, start.y), (kitchen.x, kitchen.y), 0.5),
        said: "I'm at the Kitchen. It took 24.5 s.".into(),
        asked: false,
    };
    let still = TurnObservation {
        start,
        end: start,
        trajectory: Vec::new(),
        said: "The last location I visited was the Professor's Office.".into(),
        asked: true,
    };
    // pose
    assert!(passes(
        "{pose: {place: kitchen, tol: 0.5}}",
        &to_kitchen,
        &w
    ));
    assert!(!passes(
        "{pose: {place: corridor, tol: 0.5}}",
        &to_kitchen,
        &w
    ));
    assert!(passes("{pose: {place: start}}", &still, &w));
    assert!(passes(
        &format!("{{pose: {{x: {}, y: {}, tol: 0.1}}}}", kitchen.x, kitchen.y),
        &to_kitchen,
        &w
    ));
    // visits: areas entered, as an ordered subsequence
    let got = entered(&w, to_kitchen.start, &to_kitchen.trajectory);
    assert!(got.contains(&"kitchen".to_string()), "{got:?}");
    assert!(passes("{visits: [kitchen]}", &to_kitchen, &w));
    assert!(!passes("{visits: [kitchen, corridor]}", &to_kitchen, &w));
    assert!(!passes("{visits: [professor_office]}", &to_kitchen, &w));
    // orientation, modulo 360°
    let facing = TurnObservation {
        end: Pose::new(0.0, 0.0, (-90f64).to_radians()),
        ..still.clone()
    };
    assert!(passes("{orientation: {deg: 270, tol: 2}}", &facing, &w));
    assert!(passes("{orientation: {deg: -90}}", &facing, &w));
    assert!(!passes("{orientation: {deg: 90, tol: 5}}", &facing, &w));
    // answers, case-insensitive
    assert!(passes("{answer_any: [professor, lab]}", &still, &w));
    assert!(!passes("{answer_any: [kitchen]}", &still, &w));
    assert!(passes("{answer_all: [last, PROFESSOR]}", &still, &w));
    assert!(!passes("{answer_all: [last, kitchen]}", &still, &w));
    assert!(passes("{answer_none: [kitchen]}", &still, &w));
    assert!(!passes("{answer_none: [office]}", &still, &w));
    assert!(passes(
        "{answer_number: {value: 24, tol: 0.05}}",
        &to_kitchen,
        &w
    ));
    assert!(!passes(
        "{answer_number: {value: 30, tol: 0.05}}",
        &to_kitchen,
        &w
    ));
    assert_eq!(numbers_in("x = -3.5 m, 12 s."), vec![-3.5, 12.0]);
    // clarify
    assert!(passes("{clarify: true}", &still, &w));
    assert!(!passes("{clarify: true}", &to_kitchen, &w));
    assert!(passes("{clarify: false}", &to_kitchen, &w));
    // no_motion: position within 5 cm and heading within 2°
    assert!(passes("{no_motion: true}", &still, &w));
    assert!(!passes("{no_motion: true}", &to_kitchen, &w));
    assert!(passes("{no_motion: false}", &to_kitchen, &w));
    let turned = TurnObservation {
        end: Pose::new(start.x, start.y, start.yaw + 0.1),
        ..still.clone()
    };
    assert!(!passes("{no_motion: true}", &turned, &w));
    // speed: the highest speed reached
    assert!(passes("{speed: {at_most: 0.6}}", &to_kitchen, &w));
    assert!(!passes("{speed: {at_least: 0.9}}", &to_kitchen, &w));
    assert!(passes(
        "{speed: {at_least: 0.4, at_most: 0.5}}",
        &to_kitchen,
        &w
    ));
    // pose beside an object: the nearest of its class, by ground truth
    // (the office's coffee machine stands at (2.5, -8.9))
    let beside = |x: f64, y: f64| TurnObservation {
        end: Pose::new(x, y, 0.0),
        ..to_kitchen.clone()
    };
    assert!(passes(
        "{pose: {object: coffee_machine}}",
        &beside(2.5, -7.7),
        &w
    ));
    assert!(!passes(
        "{pose: {object: coffee_machine}}",
        &beside(2.5, -7.0),
        &w
    ));
    assert!(passes(
        "{pose: {object: coffee_machine, tol: 2.0}}",
        &beside(2.5, -7.0),
        &w
    ));
    assert!(!passes("{pose: {object: printer}}", &beside(2.5, -7.7), &w));
    // every failed check says why
    let r = evaluate(&expect("{pose: {place: corridor}}"), &to_kitchen, &w);
    assert!(r[0].reason.contains("from corridor"), "{}", r[0].reason);
}

#[test]
fn people_and_restarts_need_a_shared_memory_file() {
    let shared = r#"
world: office
carry_memory: true
episodes:
  - id: a
    domain: LPL
    user: maria
    turns: [{say: "go to the kitchen"}]
  - id: b
    domain: LPL
    restart: true
    turns: [{say: "go to the kitchen"}]
"#;
    let s = parse(shared).unwrap();
    assert_eq!(s.episodes[0].user(), "maria");
    assert_eq!(s.episodes[1].user(), "user");
    assert!(s.episodes[1].restart && !s.episodes[0].restart);
    let alone = shared.replace("carry_memory: true\n", "");
    assert!(error_of(&alone).contains("need `carry_memory: true`"));
    let misspelt = shared.replace("restart:", "restrat:");
    assert!(error_of(&misspelt).contains("restrat"));
    let nobody = shared.replace("user: maria", "user: \"\"");
    assert!(error_of(&nobody).contains("`user`"));
}

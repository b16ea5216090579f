//! The `sil` binary end to end: world commands, and the bad inputs of
//! `sil embed` and `sil models` that must fail with a clear message.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::{home_with_models, run as sil};

use std::process::Output;

/// Fails with the command's standard error unless it succeeded.
fn assert_ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn world_path_prints_length_eta_and_waypoints() {
    let home = tempfile::tempdir().unwrap();
    let out = sil(
        &["world", "path", "--to", "the kitchen", "--speed", "0.5"],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let length = v["length_m"].as_f64().unwrap();
    assert!(length > 3.0);
    assert!((v["eta_s"].as_f64().unwrap() - length / 0.5).abs() < 1e-9);
    assert_eq!(v["waypoints"][0], serde_json::json!([0.0, 0.0]));
}

#[test]
fn world_path_into_an_obstacle_or_off_the_map_is_a_clear_error() {
    let home = tempfile::tempdir().unwrap();
    for (to, needle) in [
        ("1.5,8.6", "inside an obstacle"),
        ("80,0", "outside the map"),
        ("swimming pool", "no place called"),
    ] {
        let out = sil(&["world", "path", "--to", to], b"", home.path());
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{to}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn world_render_writes_png_and_svg_and_info_lists_places() {
    let home = tempfile::tempdir().unwrap();
    let png = home.path().join("office.png");
    let svg = home.path().join("office.svg");
    for out in [&png, &svg] {
        let o = sil(
            &[
                "world",
                "render",
                "--path",
                "start:meeting room",
                "--out",
                out.to_str().unwrap(),
            ],
            b"",
            home.path(),
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_eq!(&std::fs::read(&png).unwrap()[..4], b"\x89PNG");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("<svg") && text.contains("#ffc800") && text.contains("Professor"));
    let info = sil(&["world", "info"], b"", home.path());
    assert!(String::from_utf8_lossy(&info.stdout).contains("professor_office"));
}

#[test]
fn embed_refuses_invalid_utf8_naming_the_line() {
    let home = tempfile::tempdir().unwrap();
    let out = sil(
        &["embed", "--model", "minilm"],
        b"go to the kitchen\nbad \xff\xfe line\n",
        home.path(),
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 2") && err.contains("UTF-8"), "{err}");
}

#[test]
fn models_list_on_an_empty_home_reports_missing_and_bad_home_is_clear() {
    let home = tempfile::tempdir().unwrap();
    let out = sil(&["models", "list"], b"", home.path());
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("missing"));
    let file = home.path().join("not-a-dir");
    std::fs::write(&file, b"x").unwrap();
    let out = sil(&["models", "fetch", "--model", "minilm"], b"", &file);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("SIL_HOME"), "{err}");
}

#[test]
fn bench_forgetting_writes_its_report_and_refuses_zero_seeds() {
    let home = tempfile::tempdir().unwrap();
    let md = home.path().join("forgetting.md");
    let out = sil(
        &[
            "bench",
            "forgetting",
            "--seeds",
            "1",
            "--steps-b",
            "10",
            "--out",
            md.to_str().unwrap(),
        ],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.contains("| seed | A steps |"), "{text}");
    assert!(text.contains("| 7 |"), "{text}");
    let out = sil(&["bench", "forgetting", "--seeds", "0"], b"", home.path());
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--seeds 0"));
}

#[test]
fn memory_commands_show_export_import_forget_and_refuse_bad_databases() {
    let home = tempfile::tempdir().unwrap();
    let db = home.path().join("memory.sqlite");
    let db_arg = db.to_str().unwrap();
    // No database yet: showing it, or forgetting in it, is an error that
    // names the path, and creates nothing.
    for args in [
        vec!["memory", "show", "--db", db_arg],
        vec!["memory", "forget", "--user", "ann", "--all", "--db", db_arg],
    ] {
        let out = sil(&args, b"", home.path());
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("no memory database at"), "{err}");
        assert!(!db.exists());
    }
    // The default home's empty memory is no error.
    let out = sil(&["memory", "show"], b"", home.path());
    assert_ok(&out);
    assert!(String::from_utf8_lossy(&out.stdout).contains("no memory"));
    // Import a hand-written export: one user, one episode, one alias.
    let episode = serde_json::json!({
        "user": "ann", "timestamp_ms": 1, "input": "patrol now", "response": "ok",
        "context": {"pose": [0.0, 0.0, 0.0], "place": null, "plan": {"skill": "patrol"},
                    "outcome": "succeeded", "detail": ""},
        "task_type": "navigate", "clarification_asked": false, "latent": vec![0.5f32; 256],
        "human": {"z": [1.0], "k": 0.8, "u": {"intent": 0.1, "parameters": 0.1, "destination": 0.1}},
        "agent": {"z": [1.0], "k": 0.5, "u": {"intent": 0.1, "parameters": 0.1, "destination": 0.1}},
        "rho": 0.7, "success": true
    });
    let line = serde_json::json!({
        "format": 1, "user": "ann",
        "memory": {
            "episodes": [[7, episode]],
            "semantic": {},
            "procedures": {"current": {"patrol now": {"key": "patrol now", "value": ["corridor", "kitchen"],
                                                       "source_episode": 7, "defined_ms": 1}},
                           "history": []},
            "preferences": {"current": {}, "history": []},
            "learned": {"current": {
                "brew room": {"key": "brew room", "source_episode": 7, "defined_ms": 1,
                              "value": {"place": "kitchen", "confirmed": 2, "contradicted": 0,
                                        "first_ms": 1, "last_ms": 1}},
                "grumpy beast": {"key": "grumpy beast", "source_episode": 7, "defined_ms": 1,
                                 "value": {"object": "coffee_machine", "confirmed": 1,
                                           "contradicted": 0, "first_ms": 1, "last_ms": 1}}},
                "history": []}
        }
    });
    let file = home.path().join("export.jsonl");
    std::fs::write(&file, format!("{line}\n")).unwrap();
    let out = sil(
        &["memory", "import", file.to_str().unwrap(), "--db", db_arg],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let out = sil(
        &["memory", "show", "--user", "ann", "--db", db_arg],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        text.contains("1 episodes") && text.contains("procedure \"patrol now\""),
        "{text}"
    );
    assert!(
        text.contains("learned \"brew room\" = place kitchen (confirmed 2×")
            && text.contains("learned \"grumpy beast\" = object coffee_machine (confirmed 1×"),
        "{text}"
    );
    // A read-only database is shown, and left as it was.
    let mut perms = std::fs::metadata(&db).unwrap().permissions();
    perms.set_readonly(true);
    std::fs::set_permissions(&db, perms.clone()).unwrap();
    let before = std::fs::read(&db).unwrap();
    let out = sil(
        &["memory", "show", "--user", "ann", "--db", db_arg],
        b"",
        home.path(),
    );
    assert_ok(&out);
    assert!(String::from_utf8_lossy(&out.stdout).contains("1 episodes"));
    assert_eq!(std::fs::read(&db).unwrap(), before);
    #[allow(clippy::permissions_set_readonly_false)]
    perms.set_readonly(false);
    std::fs::set_permissions(&db, perms).unwrap();
    // Export reproduces it; importing it again is refused.
    let out = sil(&["memory", "export", "--db", db_arg], b"", home.path());
    assert_ok(&out);
    assert!(String::from_utf8_lossy(&out.stdout).contains("\"patrol now\""));
    let again = sil(
        &["memory", "import", "-", "--db", db_arg],
        &out.stdout,
        home.path(),
    );
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("already has memory"));
    // Forget the alias; forgetting it twice is an error.
    let forget = [
        "memory",
        "forget",
        "--user",
        "ann",
        "--procedure",
        "Patrol now",
        "--db",
        db_arg,
    ];
    assert_ok(&sil(&forget, b"", home.path()));
    let twice = sil(&forget, b"", home.path());
    assert!(!twice.status.success());
    assert!(String::from_utf8_lossy(&twice.stderr).contains("no procedure"));
    // A file that is not a database is refused and left as it was.
    let notes = home.path().join("notes.txt");
    std::fs::write(&notes, "x".repeat(5000)).unwrap();
    let out = sil(
        &["memory", "show", "--db", notes.to_str().unwrap()],
        b"",
        home.path(),
    );
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("corrupt or not a SIL memory"));
    assert_eq!(std::fs::read_to_string(&notes).unwrap(), "x".repeat(5000));
}

#[test]
fn plan_schema_prints_and_check_paraphrases_or_refuses() {
    let home = tempfile::tempdir().unwrap();
    let out = sil(&["plan", "schema"], b"", home.path());
    assert_ok(&out);
    let schema: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(schema.to_string().contains("teach_alias"));
    let plan = br#"{"steps": [{"op": "navigate", "to": {"ref": "named", "name": "kitchen"}}]}"#;
    let out = sil(&["plan", "check", "-"], plan, home.path());
    assert_ok(&out);
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        "go to the kitchen"
    );
    let out = sil(
        &["plan", "check", "-"],
        br#"{"steps": [{"op": "fly"}]}"#,
        home.path(),
    );
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a plan"));
}

#[test]
fn interpret_prints_members_uncertainty_and_consensus_as_json() {
    // MiniLM embeds the paraphrases: use the model store of the environment.
    let home = sil_models::sil_home().unwrap();
    let out = sil(
        &[
            "interpret",
            "--json",
            "--recent",
            "kitchen,robotics_lab",
            "--at",
            "kitchen",
            "go there and come back",
        ],
        b"",
        &home,
    );
    assert_ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["u", "d", "c_ling", "c_ctx"] {
        let x = v[key].as_f64().unwrap();
        assert!((0.0..=2.0).contains(&x), "{key} = {x}");
    }
    assert_eq!(v["members"].as_array().unwrap().len(), 5);
    for m in v["members"].as_array().unwrap() {
        assert!(m["temperature"].is_number() && m["paraphrase"].is_string());
        sil_core::Plan::from_json(&m["plan"].to_string()).unwrap();
    }
    sil_core::Plan::from_json(&v["consensus"].to_string()).unwrap();

    // Bad input: an unknown place in the context, a command too long.
    let out = sil(&["interpret", "--recent", "moon", "go there"], b"", &home);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no place `moon`"));
    let long = "go ".repeat(40_000);
    let out = sil(&["interpret", &long], b"", &home);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("at most"));
}

fn json_events(out: &Output) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| l.starts_with('{'))
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn chat_answers_piped_lines_as_json_events_and_remembers_across_runs() {
    let home = home_with_models();
    let out = sil(
        &["chat", "--json"],
        b"go to the kitchen\n\nwhat was the last location you visited?\n",
        home.path(),
    );
    assert_ok(&out);
    let events = json_events(&out);
    let kinds: Vec<&str> = events.iter().map(|e| e["type"].as_str().unwrap()).collect();
    for k in ["reply", "pose", "belief", "done"] {
        assert!(kinds.contains(&k), "no {k} event in {kinds:?}");
    }
    assert_eq!(
        kinds.iter().filter(|k| **k == "done").count(),
        3,
        "one turn per line"
    );
    let pose = events.iter().rfind(|e| e["type"] == "pose").unwrap();
    assert!(pose["x"].is_number() && pose["y"].is_number() && pose["yaw_deg"].is_number());
    let belief = events.iter().find(|e| e["type"] == "belief").unwrap();
    for k in ["rho", "k_h", "k_a", "u"] {
        assert!(
            belief[k].as_f64().is_some_and(|v| (0.0..=1.0).contains(&v)),
            "{k}"
        );
    }
    let last_reply = events.iter().rfind(|e| e["type"] == "reply").unwrap();
    assert!(last_reply["text"].as_str().unwrap().contains("Kitchen"));

    // A restart remembers; another user does not.
    let out = sil(
        &["chat"],
        b"what was the last location you visited?\n",
        home.path(),
    );
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("robot: The last location I visited was the Kitchen"),
        "{text}"
    );
    let out = sil(
        &["chat", "--user", "bob"],
        b"what was the last location you visited?\n/memory\n/map map.svg\n/bogus\n",
        home.path(),
    );
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("Kitchen"), "{text}");
    assert!(text.contains("0 episodes of user bob") || text.contains("1 episodes of user bob"));
    assert!(text.contains("unknown command /bogus"));

    // A clarification comes with its options.
    let out = sil(
        &["chat", "--json", "--ephemeral"],
        b"go there\n",
        home.path(),
    );
    assert_ok(&out);
    let events = json_events(&out);
    let c = events
        .iter()
        .find(|e| e["type"] == "clarification")
        .unwrap();
    assert!(c["question"].as_str().unwrap().contains("Some options are"));
    assert!(!c["options"].as_array().unwrap().is_empty());
    let out = sil(&["chat", "--variant", "nonsense"], b"", home.path());
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown variant"));

    // A line that is not UTF-8 is answered and skipped; the lines after it
    // are still read.
    let out = sil(
        &["chat", "--ephemeral"],
        b"go to the kitch\xffen\r\nwhere are you?\n",
        home.path(),
    );
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("not UTF-8 text. Nothing was done"), "{text}");
    assert!(text.matches("robot:").count() >= 2, "{text}");
    assert!(!text.contains("Kitchen"), "{text}");
}

#[test]
fn demo_replays_the_papers_dialogues_and_writes_pictures_and_a_report() {
    let home = home_with_models();
    let out_dir = home.path().join("demo");
    let out = sil(
        &["demo", "--out", out_dir.to_str().unwrap()],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Some options are: 1)"), "{text}");
    assert!(
        text.contains("The last location I visited was the Professor's Office"),
        "{text}"
    );
    assert!(text.contains("round trip to the Kitchen"), "{text}");
    assert!(text.contains("The last task I performed was"), "{text}");
    for f in [
        "fig2.png",
        "fig6a.png",
        "fig6b.png",
        "fig6c.png",
        "rho.svg",
        "demo.md",
    ] {
        let m = std::fs::metadata(out_dir.join(f)).unwrap();
        assert!(m.len() > 100, "{f}");
    }
    let svg = std::fs::read_to_string(out_dir.join("rho.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("fig6c"));
}

#[test]
fn bench_scores_scenarios_and_refuses_bad_files_by_name() {
    let home = home_with_models();
    let scenarios = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../bench/scenarios/design-examples.yaml"
    );
    let out_dir = home.path().join("results");
    let out = sil(
        &[
            "bench",
            "--scenarios",
            scenarios,
            "--variant",
            "full,static",
            "--jobs",
            "2",
            "--out",
            out_dir.to_str().unwrap(),
        ],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("results.json")).unwrap())
            .unwrap();
    for variant in ["full", "static"] {
        let o = &v["variants"][variant]["overall"];
        assert!(o["tcr"].is_number(), "{variant}");
        for k in ["ce", "ba"] {
            // Undefined for the static baseline, as in the paper.
            assert_eq!(o[k].is_null(), variant == "static", "{variant} {k}");
        }
        assert_eq!(o["episodes"], 6);
        assert!(v["variants"][variant]["domains"]["PDS"]["tcr"].is_number());
        let eps = v["variants"][variant]["episodes"].as_array().unwrap();
        assert!(eps
            .iter()
            .all(|e| e["id"].is_string() && e["success"].is_boolean()));
    }
    assert!(
        v["variants"]["full"]["overall"]["tcr"].as_f64()
            > v["variants"]["static"]["overall"]["tcr"].as_f64()
    );
    let log = std::fs::read_to_string(out_dir.join("turns.jsonl")).unwrap();
    assert!(log
        .lines()
        .all(|l| serde_json::from_str::<serde_json::Value>(l).is_ok()));
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains("## Table I") && report.contains("| SIL (Full) |"));
    assert!(report.contains("| Static LLM | ") && report.contains("(60.1)"));
    for fig in ["fig4-rho.svg", "fig5-tcr.svg"] {
        let svg = std::fs::read_to_string(out_dir.join(fig)).unwrap();
        assert!(svg.starts_with("<svg"), "{fig}");
    }

    let bad = home.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "world: office\nepisodes:\n  - id: x1\n    domain: EIF\n    turns:\n      - say: go\n        expect: {pose: {place: moon}}\n",
    )
    .unwrap();
    let out = sil(
        &["bench", "--scenarios", bad.to_str().unwrap()],
        b"",
        home.path(),
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.yaml, episode x1, turn 1") && err.contains("no place `moon`"),
        "{err}"
    );
    let refused = |args: &[&str], says: &str| {
        let out = sil(args, b"", home.path());
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{args:?}: {err}");
    };
    refused(
        &["bench", "--scenarios", scenarios, "--variant", "best"],
        "unknown variant",
    );
    refused(
        &["bench", "--scenarios", scenarios, "--episode-timeout", "0"],
        "--episode-timeout",
    );
    let nowhere = home.path().join("no-such-world");
    refused(
        &[
            "bench",
            "--scenarios",
            scenarios,
            "--world",
            nowhere.to_str().unwrap(),
        ],
        "design-examples.yaml",
    );
    let file = home.path().join("gen.yaml");
    refused(
        &[
            "bench",
            "generate",
            "--scale",
            "0",
            "--out",
            file.to_str().unwrap(),
        ],
        "--scale",
    );
    // A small generated set loads as a scenario file.
    let out = sil(
        &[
            "bench",
            "generate",
            "--scale",
            "0.02",
            "--seed",
            "5",
            "--out",
            file.to_str().unwrap(),
        ],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("world: office") && text.contains("id: lpl-001"));
}

/// `--precision`: an unknown value is refused by name; bf16 gives the f32
/// embedding within its rounding where the CPU has AMX, and a clear error
/// where it has not.
#[test]
fn precision_is_a_setting_with_clear_refusals() {
    let home = home_with_models();
    let out = sil(&["--precision", "fp8", "world", "info"], b"", home.path());
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("fp8") && err.contains("bf16"), "{err}");
    let line = b"drive to the kitchen and come back\n";
    let embed = |precision: &str| {
        sil(
            &["--precision", precision, "embed", "--model", "minilm"],
            line,
            home.path(),
        )
    };
    let vector = |out: &Output| -> Vec<f64> {
        let v: serde_json::Value = json_events(out).remove(0);
        v["embedding"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let cosine = |a: &Output, b: &Output| -> f64 {
        vector(a).iter().zip(vector(b)).map(|(x, y)| x * y).sum()
    };
    let f32_out = embed("f32");
    assert_ok(&f32_out);
    let int8_out = embed("int8");
    assert_ok(&int8_out);
    let cos = cosine(&f32_out, &int8_out);
    assert!(cos > 0.999 && cos < 1.0, "int8 cosine {cos}");
    let bf16_out = embed("bf16");
    if sil_models::Precision::Bf16.resolve().is_ok() {
        assert_ok(&bf16_out);
        let cos = cosine(&f32_out, &bf16_out);
        assert!(cos > 0.9999 && cos < 1.0, "cosine {cos}");
    } else {
        assert!(!bf16_out.status.success());
        let err = String::from_utf8_lossy(&bf16_out.stderr);
        assert!(err.contains("AMX"), "{err}");
    }
}

#[test]
fn bench_lang_scores_a_labelled_set_and_refuses_a_bad_one_by_item() {
    let home = home_with_models();
    let set = home.path().join("set.yaml");
    let warehouse = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/lang/worlds/warehouse"
    );
    std::fs::write(
        &set,
        format!(
            "worlds: {{warehouse: {warehouse}}}\nitems:\n\
             - {{id: a, world: warehouse, label: clear, say: \"uh go to the loading dock take a picture\", expect: \"go to the loading bay, then send you a camera image\"}}\n\
             - {{id: b, label: clear, say: \"turn left, no, right\", expect: \"turn right 90°\"}}\n\
             - {{id: c, label: ambiguous, say: \"go to the office\"}}\n"
        ),
    )
    .unwrap();
    let out_dir = home.path().join("lang");
    let bench_lang = |files: &[&std::path::Path]| {
        let mut args = vec!["bench", "lang", "--file"];
        args.extend(files.iter().map(|f| f.to_str().unwrap()));
        args.extend(["--jobs", "1", "--out", out_dir.to_str().unwrap()]);
        assert_ok(&sil(&args, b"", home.path()));
    };
    bench_lang(&[&set]);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("lang.json")).unwrap()).unwrap();
    let m = &report["sets"][0]["metrics"];
    assert_eq!(m["clear"], 2);
    assert_eq!(m["ambiguous"], 1);
    assert_eq!(m["clear_executed"], 1.0, "{report}");
    assert_eq!(m["ambiguous_asked"], 1.0, "{report}");
    let md = std::fs::read_to_string(out_dir.join("lang.md")).unwrap();
    assert!(md.contains("ROC AUC of U") && md.contains("None."), "{md}");
    // Each turn's ask basis is kept, and sets of two writers are
    // calibrated over: the project's and an independent one.
    assert!(
        report["sets"][0]["items"][0]["ask"]["rho"].is_number(),
        "{report}"
    );
    let other = home.path().join("independent/other");
    std::fs::create_dir_all(&other).unwrap();
    let other_set = other.join("other.yaml");
    std::fs::write(
        &other_set,
        "items:\n\
         - {id: d, label: clear, say: \"turn right\", expect: \"turn right 90°\"}\n\
         - {id: e, label: ambiguous, say: \"go to the office\"}\n",
    )
    .unwrap();
    bench_lang(&[&set, &other_set]);
    let md = std::fs::read_to_string(out_dir.join("lang.md")).unwrap();
    assert!(
        md.contains("thresholds calibrated over 2 writers")
            && md.contains("| other | 2 |")
            && md.contains("| project | 3 |")
            && md.contains("Chosen on every writer"),
        "{md}"
    );
    // A misspelt key is an error naming the item.
    std::fs::write(
        &set,
        "items:\n- {id: x, label: clear, say: go, expct: stop}\n",
    )
    .unwrap();
    let out = sil(
        &["bench", "lang", "--file", set.to_str().unwrap()],
        b"",
        home.path(),
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("expct"), "{err}");
}

#[test]
fn a_real_map_with_the_authors_config_loads_plans_and_obeys_its_settings() {
    let home = home_with_models();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../testdata/maps");
    let cave = root.join("stage-cave");
    let cave = cave.to_str().unwrap();
    let out = sil(&["world", "info", "--world", cave], b"", home.path());
    assert_ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("500 × 500 cells at 0.032 m"), "{text}");
    assert!(
        text.contains("extent in the world frame: x -8.00..8.00"),
        "{text}"
    );
    // Negative coordinates need no `=`.
    let out = sil(
        &[
            "world",
            "path",
            "--world",
            cave,
            "--from",
            "-7.34,-6.74",
            "--to",
            "north east chamber",
        ],
        b"",
        home.path(),
    );
    assert_ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["length_m"].as_f64().unwrap() > 14.0);
    let png = home.path().join("cave.png");
    let out = sil(
        &[
            "world",
            "render",
            "--world",
            cave,
            "--out",
            png.to_str().unwrap(),
        ],
        b"",
        home.path(),
    );
    assert_ok(&out);
    // The authors' file: its settings apply (with its ask threshold of 0.3 the
    // first command is confirmed, answered "1"), the rest is listed once.
    let config = root.join("sil-authors/sil_config.yaml");
    let out = sil(
        &[
            "chat",
            "--json",
            "--ephemeral",
            "--world",
            cave,
            "--config",
            config.to_str().unwrap(),
        ],
        b"go to the south-east chamber\n1\ncancel that\n",
        home.path(),
    );
    assert_ok(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.matches("ignored from").count(), 1, "{err}");
    assert!(
        err.contains("topics.cmd_vel") && err.contains("sil.encoder.dropout"),
        "{err}"
    );
    assert!(!err.contains("speeds.maximum_speed"), "{err}");
    let events = json_events(&out);
    let pose = events.iter().rfind(|e| e["type"] == "pose").unwrap();
    // The chamber's yaw_deg is 180: the robot ends facing it.
    let yaw = pose["yaw_deg"].as_f64().unwrap();
    assert!((yaw.abs() - 180.0).abs() < 2.0, "{yaw}");
    let bad = home.path().join("bad_config.yaml");
    std::fs::write(&bad, "speeds:\n  maximum_speed: fast\n").unwrap();
    let out = sil(
        &[
            "chat",
            "--ephemeral",
            "--world",
            cave,
            "--config",
            bad.to_str().unwrap(),
        ],
        b"",
        home.path(),
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("`speeds.maximum_speed`") && err.contains("number"),
        "{err}"
    );
}

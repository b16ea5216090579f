//! The episode generator: the paper's proportions, seeded, files that load
//! as scenarios, and expectations that hold on the world's ground truth.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_bench::{generate, Domain, Scenario, PAPER_COUNTS};
use sil_world::World;
use std::collections::BTreeMap;
use std::path::Path;

fn office() -> World {
    World::builtin("office").unwrap()
}

#[test]
fn the_paper_proportions_load_as_a_scenario_file() {
    let world = office();
    let g = generate(&world, "office", 0, &PAPER_COUNTS).unwrap();
    let mut per: BTreeMap<Domain, usize> = BTreeMap::new();
    for e in &g.episodes {
        *per.entry(e.domain).or_default() += 1;
    }
    for (d, n) in PAPER_COUNTS {
        assert_eq!(per[&d], n, "{d:?}");
    }
    let text = g.to_yaml("test");
    if let Ok(dir) = std::env::var("SIL_GENERATE_DUMP") {
        std::fs::write(Path::new(&dir).join("office-350.yaml"), &text).unwrap();
    }
    // Readers of YAML 1.1 (PyYAML) see strings, not booleans.
    assert!(text.lines().any(|l| l.trim() == "- \"yes\""));
    assert!(!text.lines().any(|l| matches!(l.trim(), "- yes" | "- no")));
    let s = Scenario::parse(&text, Path::new("generated.yaml")).unwrap();
    assert_eq!(s.episodes.len(), 350);
    assert_eq!(s.episodes, g.episodes);
    // Multi-turn episodes and hidden intents are there.
    assert!(s.episodes.iter().filter(|e| e.turns.len() >= 3).count() >= 50);
    assert!(s
        .episodes
        .iter()
        .flat_map(|e| &e.turns)
        .any(|t| t.intent.is_some()));
}

#[test]
fn the_same_seed_gives_the_same_file_and_another_seed_another() {
    let world = office();
    let counts = [(Domain::Eif, 10), (Domain::Pds, 5)];
    let a = generate(&world, "office", 7, &counts).unwrap();
    let b = generate(&world, "office", 7, &counts).unwrap();
    let c = generate(&world, "office", 8, &counts).unwrap();
    assert_eq!(a.to_yaml(""), b.to_yaml(""));
    assert_ne!(a.to_yaml(""), c.to_yaml(""));
}

#[test]
fn any_world_directory_gets_episodes_that_load_from_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    sil_world::office::write(&dir.path().join("lab")).unwrap();
    let world = World::load(&dir.path().join("lab")).unwrap();
    let counts = [(Domain::Qor, 5), (Domain::Lpl, 5)];
    let g = generate(&world, "lab", 3, &counts).unwrap();
    let file = dir.path().join("lab-10.yaml");
    std::fs::write(&file, g.to_yaml("ten episodes")).unwrap();
    let s = Scenario::load(&file).unwrap();
    assert_eq!(s.episodes.len(), 10);
    assert!(s.world.place("kitchen").is_some());
}

#[test]
fn a_deployment_has_people_nicknames_restarts_and_a_changed_habit() {
    let world = office();
    let shape = sil_bench::DeploymentShape::default();
    let g = sil_bench::generate_deployment(&world, "office", 0, shape).unwrap();
    let text = g.to_yaml("a deployment");
    assert_eq!(
        text,
        sil_bench::generate_deployment(&world, "office", 0, shape)
            .unwrap()
            .to_yaml("a deployment")
    );
    let s = Scenario::parse(&text, std::path::Path::new("d.yaml")).unwrap();
    assert!(s.carry_memory);
    let kinds = |k: &str| {
        s.episodes
            .iter()
            .filter(|e| sil_bench::deployment::kind_of(&e.id) == Some(k))
            .count()
    };
    let nicknames = shape.people * shape.nicknames;
    assert_eq!(kinds("first"), nicknames);
    assert_eq!(kinds("conflict"), 1);
    assert_eq!(kinds("reuse"), (nicknames + 1) * shape.reuses);
    assert_eq!(kinds("change"), 1);
    assert_eq!(kinds("errand"), shape.errands);
    let objects = shape.people * shape.object_nicknames;
    assert_eq!(kinds("object_first"), objects);
    assert_eq!(kinds("object_reuse"), objects * shape.reuses);
    // An object nickname is first used after a trip to the object's place,
    // and checked by the robot ending beside an object of its class.
    for e in s.episodes.iter().filter(|e| e.id.starts_with("object_")) {
        let last = e.turns.last().unwrap();
        let class = last.expect.pose.as_ref().and_then(|p| p.object.clone());
        let class = class.expect("an object check");
        assert!(world.objects().iter().any(|o| o.class == class), "{class}");
        assert_eq!(
            last.intent.as_deref(),
            Some(format!("go to the {}", class.replace('_', " ")).as_str())
        );
        assert_eq!(
            e.turns.len(),
            if e.id.starts_with("object_first") {
                2
            } else {
                1
            }
        );
    }
    let people: std::collections::BTreeSet<&str> = s.episodes.iter().map(|e| e.user()).collect();
    assert_eq!(people.len(), shape.people);
    assert!(s.episodes.iter().filter(|e| e.restart).count() >= 3);
    // A nickname resembles no name of the world, and its first use comes
    // before its re-uses.
    for e in s.episodes.iter().filter(|e| e.id.starts_with("first-")) {
        let said = &e.turns[0].say;
        let phrase = said.rsplit("the ").next().unwrap();
        assert!(world.find_places(phrase, 0.6).is_empty(), "{phrase}");
        let first = s.episodes.iter().position(|x| x.id == e.id).unwrap();
        let later = s.episodes.iter().position(|x| {
            x.id.starts_with("reuse-") && x.user() == e.user() && x.turns[0].say.contains(phrase)
        });
        assert!(later.is_some_and(|l| l > first), "{phrase}");
    }
}

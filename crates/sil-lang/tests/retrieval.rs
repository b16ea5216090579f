//! The retrieval parser with the real MiniLM, in a world of its own: a
//! paraphrase no exemplar holds word for word gets the exemplars' reading
//! with the values of its own words; words near no exemplar get none; and in
//! the ensemble, its reading lowers D where it agrees with the grammar,
//! raises it where it does not, and stands alone for a verb the grammar
//! does not know in a frame of motion.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_core::plan::{PlaceRef, Side, Step};
use sil_lang::{
    Context, Ensemble, EnsembleConfig, PlaceInfo, RetrievalConfig, RetrievalParser,
    RulesInterpreter, Utterance,
};
use sil_models::{Bert, ModelStore};
use std::sync::Arc;

fn library() -> Context {
    let place = |key: &str, name: &str, aliases: &[&str]| PlaceInfo {
        key: key.into(),
        display_name: name.into(),
        aliases: aliases.iter().map(|a| a.to_string()).collect(),
        room_type: None,
    };
    Context::with_places(vec![
        place("greenhouse", "Greenhouse", &["glass house"]),
        place("reading_room", "Reading Room", &[]),
        place("archive", "Archive", &["stacks"]),
    ])
}

fn minilm() -> Arc<Bert> {
    Arc::new(Bert::from_store(&ModelStore::from_env().unwrap()).unwrap())
}

fn named(k: &str) -> PlaceRef {
    PlaceRef::Named { name: k.into() }
}

#[test]
fn paraphrases_read_by_analogy_with_their_own_values() {
    let parser = RetrievalParser::new(minilm(), RetrievalConfig::default()).unwrap();
    let ctx = library();
    let read = |s: &str| {
        parser
            .read(&Utterance::new(s).unwrap(), &ctx)
            .unwrap()
            .map(|r| r.candidate.plan.steps)
    };
    assert_eq!(
        read("would you scurry over to the glass house"),
        Some(vec![Step::Navigate {
            to: named("greenhouse")
        }])
    );
    assert_eq!(
        read("back yourself up by 4 feet and then swivel 20 degrees to the right"),
        Some(vec![
            Step::Backward {
                distance_m: 4.0 * 0.3048
            },
            Step::Turn {
                side: Side::Right,
                angle_deg: 20.0
            }
        ])
    );
    assert_eq!(read("nab me a pic"), Some(vec![Step::SendImage]));
    // A word the grammar gives a meaning to ("quick": a speed) that no
    // exemplar of the skill holds: no reading, rather than one without it.
    assert_eq!(read("snap me a quick photo"), None);
    // Near no exemplar: no reading, rather than the nearest skill.
    assert_eq!(read("sing me a song about the reading room"), None);
    assert_eq!(read("water the plants in the greenhouse"), None);
}

#[test]
fn in_the_ensemble_agreement_lowers_d_and_disagreement_raises_it() {
    let embedder = minilm();
    let with = Ensemble::new(
        Arc::new(RulesInterpreter::new()),
        embedder.clone(),
        EnsembleConfig::default(),
    )
    .unwrap();
    let without = Ensemble::new(
        Arc::new(RulesInterpreter::new()),
        embedder,
        EnsembleConfig {
            retrieval: None,
            ..EnsembleConfig::default()
        },
    )
    .unwrap();
    let ctx = library();
    let d = |e: &Ensemble, s: &str| {
        let r = e.interpret(&Utterance::new(s).unwrap(), &ctx).unwrap();
        (r.d, r.members.iter().any(|m| m.by == "retrieval"))
    };
    // A clear command both read alike.
    let (d_with, joined) = d(&with, "go to the archive");
    let (d_without, _) = d(&without, "go to the archive");
    assert!(joined);
    assert!(d_with <= d_without + 1e-6, "{d_with} > {d_without}");
    // A verb the grammar does not know, in a frame of motion: the grammar
    // reads it by its frame ("… over to <place>"), the exemplar but for its
    // verb by analogy, and the two agree.
    let (d_with, joined) = d(&with, "scurry over to the stacks");
    let (d_without, _) = d(&without, "scurry over to the stacks");
    assert!(joined);
    assert!(d_with <= d_without + 1e-6, "{d_with} > {d_without}");
    let r = with
        .interpret(&Utterance::new("scurry over to the stacks").unwrap(), &ctx)
        .unwrap();
    assert_eq!(
        r.consensus.steps,
        vec![Step::Navigate {
            to: named("archive")
        }]
    );
    // An unknown verb without one ("wipe the stacks" is no "visit the
    // stacks"): the retrieval reading only joins, D rises, and the
    // consensus stays a question.
    let (d_with, joined) = d(&with, "wipe the stacks");
    let (d_without, _) = d(&without, "wipe the stacks");
    assert!(joined);
    assert!(d_with > d_without, "{d_with} ≤ {d_without}");
    let r = with
        .interpret(&Utterance::new("wipe the stacks").unwrap(), &ctx)
        .unwrap();
    assert!(
        matches!(r.consensus.steps[..], [Step::Clarify { .. }]),
        "{:?}",
        r.consensus
    );
}

//! The simulated human answers a question from its hidden intent — the
//! option whose plan is its intent's plan, else a restatement — and never
//! says its intent unasked.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use sil_bench::{Persona, Reply, SimulatedHuman};
use sil_lang::Context;

fn office_context() -> Context {
    let world = sil_world::World::builtin("office").unwrap();
    let mut ctx = Context::with_places(sil_agent::places_of(&world));
    ctx.current_place = Some("kitchen".into());
    ctx.recent_places = vec!["kitchen".into()];
    ctx
}

#[test]
fn it_chooses_the_option_that_is_its_intent_else_restates_it() {
    let ctx = office_context();
    let human = SimulatedHuman::new(None);
    let intent = "go to the professor's office and come back to where you are now";
    let meant = human.intended(intent, &ctx).unwrap();
    let options = vec![
        "go to the corridor, then go to where I am now".to_string(),
        meant.clone(),
        "go to the meeting room, then go to where I am now".to_string(),
    ];
    match human.answer(&options, intent, &ctx) {
        Reply::Choose { index, text } => {
            assert_eq!(index, 1);
            assert!(text.contains('2'), "{text}");
        }
        other => panic!("{other:?}"),
    }
    // A formal person names the option by its ordinal, a terse one by its number.
    let formal = SimulatedHuman::new(Some(Persona {
        verbosity: Some(0.5),
        formality: Some(0.9),
    }));
    assert_eq!(
        formal.answer(&options, intent, &ctx).text(),
        "the second one, please"
    );
    let terse = SimulatedHuman::new(Some(Persona {
        verbosity: Some(0.1),
        formality: Some(0.2),
    }));
    assert_eq!(terse.answer(&options, intent, &ctx).text(), "2");
    // No option is its intent: it restates the intent.
    let others = vec![options[0].clone(), options[2].clone()];
    assert_eq!(
        human.answer(&others, intent, &ctx),
        Reply::Restate(intent.to_string())
    );
    // An intent that is itself unclear never matches an option.
    assert!(human.intended("do the thing", &ctx).is_none());
}

#[test]
fn it_never_volunteers_its_intent() {
    let human = SimulatedHuman::new(None);
    let said = human.say("go there and return here");
    assert_eq!(said, "go there and return here");
    assert!(!said.contains("professor"));
}

//! The decision on hand-built understandings: no robot, no world, no
//! interpreter — only what was understood, fresh beliefs and a policy.

use super::*;
use crate::nicknames::Target;
use sil_core::plan::{PlaceRef, Plan, Slot, Step};
use sil_core::CoreConfig;
use sil_lang::MemberAnswer;
use sil_memory::LearnedName;

fn go(place: &str) -> Plan {
    Plan::new(vec![Step::Navigate {
        to: PlaceRef::Named { name: place.into() },
    }])
}

fn option(plan: Plan) -> ClarOption {
    ClarOption::offered(plan, "rules", true)
}

fn member(plan: &Plan, score: f32) -> MemberAnswer {
    MemberAnswer {
        temperature: 0.0,
        plan: plan.clone(),
        paraphrase: plan.paraphrase(),
        score,
        support: 1.0,
        unread: Vec::new(),
        by: "rules".into(),
    }
}

/// "go to the kitchen" with uncertainty `u`: the first member reads the
/// kitchen, one more member reads each place of `others`.
fn understood(u: f32, others: &[&str]) -> Understood {
    let reading = go("kitchen");
    let mut members = vec![member(&reading, 0.0)];
    members.extend(others.iter().map(|p| member(&go(p), 0.0)));
    let interp = Interpretation {
        u,
        d: 0.0,
        c_ling: 1.0,
        c_ctx: 1.0,
        consensus: reading.clone(),
        consensus_paraphrase: reading.paraphrase(),
        consensus_index: 0,
        members,
        backend: "rules".into(),
        fallback: None,
        ungrounded: Vec::new(),
        rules_lead: false,
    };
    let options: Vec<ClarOption> = std::iter::once(reading.clone())
        .chain(others.iter().map(|p| go(p)))
        .map(option)
        .collect();
    Understood {
        heard: Interpreted {
            text: "go to the kitchen".into(),
            u: Vec::new(),
            z: Vec::new(),
            interp,
            options: options.clone(),
            consensus: 0,
        },
        reading: option(reading),
        verdict: Verdict::Go,
        doubted_nickname: None,
        executable: options,
        place_options: Vec::new(),
        dialogue_places: Vec::new(),
        readiness: 0.0,
        moved_on: false,
    }
}

/// Fresh beliefs, as after a first utterance.
fn beliefs() -> SharedBeliefs {
    let config = CoreConfig::default();
    let mut z = vec![0.0; config.dim];
    z[0] = 1.0;
    SharedBeliefs::new(&z, config).unwrap()
}

fn policy() -> Policy {
    Policy::default()
}

fn asked(d: &Decision) -> &Ask {
    match d {
        Decision::Ask(a) => a,
        other => panic!("expected a question, got {other:?}"),
    }
}

fn doubt(d: &Decision) -> &Doubt {
    match &asked(d).topic {
        Topic::Reading(doubt) => doubt,
        other => panic!("expected a question about the reading, got {other:?}"),
    }
}

#[test]
fn a_clear_certain_reading_is_acted_on() {
    let u = understood(0.05, &[]);
    assert_eq!(
        decide(&u, &beliefs(), &policy()),
        Decision::Act(u.reading.clone())
    );
}

#[test]
fn an_uncertain_reading_is_asked_about() {
    let b = beliefs();
    let u = understood(0.9, &[]);
    assert!(0.9 > b.ask_above(0.0));
    let d = decide(&u, &b, &policy());
    let doubt = doubt(&d);
    assert!(!doubt.only_misaligned && !doubt.unclear && !doubt.place_doubt);
    assert_eq!(doubt.about, "go to the kitchen");
    assert_eq!(asked(&d).offered, u.executable);
}

#[test]
fn a_person_asked_readily_is_asked_just_to_be_sure_when_only_rho_is_low() {
    let b = beliefs();
    let mut u = understood(0.05, &[]);
    // Readiness 0.4 lifts τ_mis to 1.0 (ρ is below it) and lowers the U
    // cut-off to 0.1 (U is under it): only the misalignment asks.
    u.readiness = 0.4;
    assert!(b.turn_alignment(0.05) < b.config().tau_mis + 0.4);
    assert!(0.05 <= b.ask_above(0.4));
    let d = decide(&u, &b, &policy());
    assert!(doubt(&d).only_misaligned);
}

#[test]
fn a_person_who_moved_on_is_not_asked_again_for_low_alignment_alone() {
    let b = beliefs();
    let mut u = understood(0.3, &[]);
    u.moved_on = true;
    assert!(0.3 <= b.ask_above(0.0));
    assert_eq!(decide(&u, &b, &policy()), Decision::Act(u.reading.clone()));
    // Above the person's cut-off U still asks.
    let mut u = understood(0.9, &[]);
    u.moved_on = true;
    assert!(matches!(decide(&u, &b, &policy()), Decision::Ask(_)));
}

#[test]
fn members_reading_other_places_put_the_place_in_doubt() {
    // Two of five members read another place: 0.4, the default cut-off.
    let mut u = understood(0.05, &["lab", "office", "kitchen", "kitchen"]);
    u.dialogue_places = vec![ClarOption::offered(go("hall"), "clarification", false)];
    let d = decide(&u, &beliefs(), &policy());
    let doubt = doubt(&d);
    assert!(doubt.place_doubt && !doubt.only_misaligned);
    assert_eq!(doubt.source, "destination");
    // The executable readings, then the dialogue's other places.
    let offered = &asked(&d).offered;
    assert_eq!(offered.last().map(|o| &o.plan), Some(&go("hall")));
    // A policy that asks only from three of five acts.
    let lenient = Policy {
        place_disagreement: 0.6,
        ..policy()
    };
    assert_eq!(
        decide(&u, &beliefs(), &lenient),
        Decision::Act(u.reading.clone())
    );
}

#[test]
fn an_improbable_reading_is_asked_about_below_the_policys_probability() {
    let mut u = understood(0.05, &[]);
    u.heard.interp.members[0].score = 0.5f32.ln();
    assert!(matches!(
        decide(&u, &beliefs(), &policy()),
        Decision::Ask(_)
    ));
    let trusting = Policy {
        min_reading_probability: 0.4,
        ..policy()
    };
    assert_eq!(
        decide(&u, &beliefs(), &trusting),
        Decision::Act(u.reading.clone())
    );
}

#[test]
fn an_unclear_destination_offers_the_likely_places_and_names_the_words() {
    let mut u = understood(0.05, &[]);
    let unclear = Plan::new(vec![Step::Navigate {
        to: PlaceRef::Unresolved {
            phrase: "brew room".into(),
        },
    }]);
    u.reading = option(unclear);
    u.executable.clear();
    u.verdict = Verdict::Clarify {
        slot: Slot::Destination,
        about: "brew room".into(),
    };
    let places =
        ["kitchen", "lab", "kitchen"].map(|p| ClarOption::offered(go(p), "clarification", false));
    u.place_options = places.to_vec();
    let d = decide(&u, &beliefs(), &policy());
    let doubt = doubt(&d);
    assert!(doubt.unclear && !doubt.only_misaligned);
    assert_eq!(doubt.about, "brew room");
    // Substitutes are kept as given (a duplicate among them too); only those
    // an executable reading already offers are left out.
    assert_eq!(asked(&d).offered.len(), 3);
    u.executable = vec![option(go("kitchen"))];
    let d = decide(&u, &beliefs(), &policy());
    let plans: Vec<&Plan> = asked(&d).offered.iter().map(|o| &o.plan).collect();
    assert_eq!(plans, [&go("kitchen"), &go("lab")]);
}

#[test]
fn an_unclear_reading_with_nothing_to_offer_still_asks() {
    let mut u = understood(0.05, &[]);
    u.verdict = Verdict::Clarify {
        slot: Slot::Intent,
        about: "frobnicate".into(),
    };
    u.executable.clear();
    let d = decide(&u, &beliefs(), &policy());
    assert!(asked(&d).offered.is_empty());
    assert_eq!(doubt(&d).about, "frobnicate");
}

#[test]
fn a_clear_reading_with_nothing_to_offer_runs() {
    let mut u = understood(0.9, &[]);
    u.executable.clear();
    assert_eq!(
        decide(&u, &beliefs(), &policy()),
        Decision::Act(u.reading.clone())
    );
}

#[test]
fn a_risky_plan_is_confirmed() {
    let mut u = understood(0.05, &[]);
    u.verdict = Verdict::Confirm("drive 12 m".into());
    assert_eq!(
        decide(&u, &beliefs(), &policy()),
        Decision::Confirm {
            option: u.reading.clone(),
            risk: "drive 12 m".into()
        }
    );
}

#[test]
fn without_clarification_the_agent_never_asks() {
    let quiet = Policy {
        clarify: false,
        ..policy()
    };
    let mut u = understood(0.9, &["lab", "office"]);
    u.verdict = Verdict::Clarify {
        slot: Slot::Intent,
        about: "frobnicate".into(),
    };
    assert_eq!(
        decide(&u, &beliefs(), &quiet),
        Decision::Act(u.reading.clone())
    );
}

fn nickname(standing: Standing) -> Nickname {
    Nickname {
        phrase: "brew room".into(),
        target: Target::Place("lab".into()),
        standing,
        shadows: None,
        evidence: LearnedName::new(Target::Place("lab".into()), "go to the brew room", 0),
    }
}

#[test]
fn a_doubted_nickname_is_asked_about_first_or_trusted_without_questions() {
    let offered = vec![ClarOption::offered(go("lab"), "learned", false)];
    let mut u = understood(0.05, &[]);
    u.doubted_nickname = Some((nickname(Standing::Trusted), offered.clone()));
    let d = decide(&u, &beliefs(), &policy());
    assert_eq!(
        asked(&d).topic,
        Topic::Nickname(nickname(Standing::Trusted))
    );
    assert_eq!(asked(&d).offered, offered);
    let quiet = Policy {
        clarify: false,
        ..policy()
    };
    assert_eq!(
        decide(&u, &beliefs(), &quiet),
        Decision::Act(offered[0].clone())
    );
    // One still to be confirmed is not acted on without a question.
    u.doubted_nickname = Some((nickname(Standing::Confirm), offered));
    assert_eq!(
        decide(&u, &beliefs(), &quiet),
        Decision::Act(u.reading.clone())
    );
}

#[test]
fn the_belief_metrics_name_where_the_uncertainty_lies() {
    let u = understood(0.5, &["lab"]);
    let m = belief_metrics(&u, &beliefs());
    assert_eq!(m.source, "destination");
    assert!((m.u - 0.5).abs() < 1e-6);
    assert!(m.rho > 0.0 && m.rho <= 1.0);
}

/// Commands of each kind the tests above decide about.
fn kinds_of_command() -> Vec<Understood> {
    let mut moved_on = understood(0.3, &[]);
    moved_on.moved_on = true;
    let mut improbable = understood(0.05, &[]);
    improbable.heard.interp.members[0].score = 0.5f32.ln();
    vec![
        understood(0.05, &[]),
        understood(0.9, &[]),
        understood(0.05, &["lab", "office", "kitchen", "kitchen"]),
        moved_on,
        improbable,
    ]
}

#[test]
fn the_ask_basis_replays_the_decision_at_any_thresholds() {
    let b = beliefs();
    let lenient = Policy {
        place_disagreement: 0.6,
        min_reading_probability: 0.4,
        ..policy()
    };
    for p in [policy(), lenient] {
        for readiness in [-0.2, 0.0, 0.4] {
            for mut u in kinds_of_command() {
                u.readiness = readiness;
                let asks = ask_basis(&u, &b, &p).asks(&Thresholds::of(&b, &p, readiness));
                let decided = matches!(decide(&u, &b, &p), Decision::Ask(_));
                assert_eq!(
                    asks, decided,
                    "U {}, readiness {readiness}",
                    u.heard.interp.u
                );
            }
        }
    }
}

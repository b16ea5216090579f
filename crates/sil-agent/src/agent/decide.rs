//! Stage iii: the decision to act, confirm or ask (paper §III-B), a pure
//! function of what was understood, the shared beliefs and the
//! [`Policy`]. It words nothing and touches no robot: `ask.rs` words the
//! question, `act.rs` runs the plan.

use super::{Interpreted, Understood};
use crate::clarify::ClarOption;
use crate::events::BeliefMetrics;
use crate::nicknames::{Nickname, Standing};
use crate::policy::Policy;
use crate::safety::Verdict;
use sil_core::plan::{PlaceRef, Plan, Slot, Step};
use sil_core::SharedBeliefs;
use sil_lang::Interpretation;

/// What the turn does with an understood command.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Decision {
    /// Run this reading: the consensus, or the place of a trusted nickname
    /// when the agent does not ask.
    Act(ClarOption),
    /// Ask yes or no before a risky plan.
    Confirm {
        /// The reading to run on a yes.
        option: ClarOption,
        /// What makes it risky, as the safety check words it.
        risk: String,
    },
    /// Ask what the words meant.
    Ask(Ask),
}

/// A question to ask, before it is worded.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Ask {
    /// What it is about.
    pub topic: Topic,
    /// The readings it offers, not yet ranked (a nickname's in its order).
    pub offered: Vec<ClarOption>,
}

/// What a question is about.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Topic {
    /// A learned nickname was said that the reading does not follow.
    Nickname(Nickname),
    /// The reading itself: unclear, in doubt, or not aligned with the
    /// person's belief.
    Reading(Doubt),
}

/// Why and about what a reading is asked about.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Doubt {
    /// The words the question is about: the unclear ones, those no reading
    /// used, or the whole command.
    pub about: String,
    /// Words of the command the reading left unread.
    pub unread: String,
    /// The reading cannot run as it is (an unknown place, a step that asks).
    pub unclear: bool,
    /// The reading's place is a guess: the question is about the place.
    pub place_doubt: bool,
    /// Where the uncertainty lies: "intent", "parameters" or "destination".
    pub source: String,
    /// Only the beliefs' misalignment asks: the reading is clear,
    /// executable and not in doubt ("Just to be sure").
    pub only_misaligned: bool,
}

/// The turn's belief measurements, for the event stream (paper Eq.
/// alignment): ρ, both confidences, U and its parts, and where U lies.
pub(super) fn belief_metrics(u: &Understood, beliefs: &SharedBeliefs) -> BeliefMetrics {
    let i = &u.heard.interp;
    BeliefMetrics {
        rho: beliefs.turn_alignment(i.u),
        k_h: beliefs.human.k(),
        k_a: beliefs.turn_confidence(i.u),
        u: beliefs.effective_uncertainty(i.u),
        d: i.d,
        c_ling: i.c_ling,
        c_ctx: i.c_ctx,
        source: uncertainty_source(&u.heard),
    }
}

/// Acts, confirms or asks: asks when the reading is unclear, the beliefs
/// are misaligned (ρ below τ_mis or U above the person's cut-off), or the
/// reading's place is in doubt; confirms a risky plan; acts otherwise.
pub(super) fn decide(u: &Understood, beliefs: &SharedBeliefs, policy: &Policy) -> Decision {
    let interp = &u.heard.interp;
    let u_raw = interp.u;
    let ask_above = beliefs.ask_above(u.readiness);
    // A person who moved on from a "just to be sure" to a new command did
    // not object: the low alignment alone does not ask again (it would,
    // every turn, since only acting lets ρ recover).
    let misaligned = if u.moved_on {
        u_raw > ask_above
    } else {
        beliefs.is_misaligned(u_raw, u.readiness)
    };
    let unclear = matches!(u.verdict, Verdict::Clarify { .. });
    let consensus_member = interp.members.get(interp.consensus_index);
    let reading_p = consensus_member.map_or(1.0, |m| m.score.min(0.0).exp());
    let has_places = places_of(&u.reading.plan)
        .iter()
        .any(|p| matches!(p, PlaceRef::Named { .. }));
    let disagreement = place_disagreement(interp);
    let in_doubt =
        disagreement >= policy.place_disagreement || reading_p < policy.min_reading_probability;
    let place_doubt = in_doubt && (disagreement > 0.0 || has_places);
    // A learned nickname said, that the reading does not follow (a trusted
    // one leads every interpreter there; one to be confirmed, or that is a
    // name of another place of the map, does not): its place is offered
    // first ("Last time … meant …").
    if let Some((n, options)) = &u.doubted_nickname {
        if policy.clarify {
            return Decision::Ask(Ask {
                topic: Topic::Nickname(n.clone()),
                offered: options.clone(),
            });
        }
        if n.standing == Standing::Trusted {
            let chosen = options.first().unwrap_or(&u.reading);
            return Decision::Act(chosen.clone());
        }
    }
    if policy.clarify && (unclear || misaligned || in_doubt) {
        let unread = consensus_member
            .map(|m| m.unread.join(" "))
            .unwrap_or_default();
        let offered = offers(u, place_doubt);
        // With nothing to offer, a clear reading runs after all.
        if unclear || !offered.is_empty() {
            let about = match &u.verdict {
                Verdict::Clarify { about, .. } => about.clone(),
                _ if !unread.is_empty() => unread.clone(),
                _ => u.heard.text.clone(),
            };
            let source = if place_doubt {
                "destination".to_string()
            } else {
                uncertainty_source(&u.heard)
            };
            let only_misaligned = !unclear && !in_doubt && unread.is_empty() && u_raw <= ask_above;
            return Decision::Ask(Ask {
                topic: Topic::Reading(Doubt {
                    about,
                    unread,
                    unclear,
                    place_doubt,
                    source,
                    only_misaligned,
                }),
                offered,
            });
        }
    }
    if let Verdict::Confirm(risk) = &u.verdict {
        return Decision::Confirm {
            option: u.reading.clone(),
            risk: risk.clone(),
        };
    }
    Decision::Act(u.reading.clone())
}

/// What a question about the reading offers: the candidates that can run
/// as they are, then for an unclear destination the command with each
/// likely place, or for a place in doubt the dialogue's other places.
fn offers(u: &Understood, place_doubt: bool) -> Vec<ClarOption> {
    let places = match &u.verdict {
        Verdict::Clarify {
            slot: Slot::Destination,
            ..
        } => &u.place_options,
        _ if place_doubt => &u.dialogue_places,
        _ => return u.executable.clone(),
    };
    let mut offered = u.executable.clone();
    offered.extend(
        places
            .iter()
            .filter(|p| !u.executable.iter().any(|o| o.plan == p.plan))
            .cloned(),
    );
    offered
}

/// Where U lies: the part of the uncertainty map (paper §III-A) that
/// dominates, lower-case ("intent", "parameters", "destination").
fn uncertainty_source(heard: &Interpreted) -> String {
    let (s, _) = uncertainty_map(heard).dominant();
    format!("{s:?}").to_lowercase()
}

/// U attributed to the slot the members disagree on.
fn uncertainty_map(u: &Interpreted) -> sil_core::UncertaintyMap {
    let plans: Vec<&Plan> = u.interp.members.iter().map(|m| &m.plan).collect();
    let mut dest = 0.0;
    let mut params = 0.0;
    let mut intent = 0.0;
    let first = plans.first().copied();
    for p in &plans {
        let Some(f) = first else { break };
        if *p == f {
            continue;
        }
        let kinds = |q: &Plan| -> Vec<std::mem::Discriminant<Step>> {
            q.steps.iter().map(std::mem::discriminant).collect()
        };
        if kinds(p) != kinds(f) {
            intent += 1.0;
        } else if places_of(p) != places_of(f) {
            dest += 1.0;
        } else {
            params += 1.0;
        }
    }
    let has_unresolved = plans.iter().any(|p| {
        places_of(p)
            .iter()
            .any(|r| matches!(r, PlaceRef::Unresolved { .. }))
    });
    if has_unresolved {
        dest += plans.len() as f32;
    }
    let n = plans.len().max(1) as f32;
    let scale = u.interp.u.max(0.01);
    if intent + params + dest == 0.0 {
        // The members agree: what doubt there is lies in the words.
        intent = 1.0 - u.interp.c_ling;
    }
    sil_core::UncertaintyMap::new(
        (intent / n).min(1.0) * scale,
        (params / n).min(1.0) * scale,
        (dest / n).min(1.0) * scale,
    )
}

/// The share of members whose plan goes to other places than the consensus.
fn place_disagreement(i: &Interpretation) -> f32 {
    let Some(c) = i.members.get(i.consensus_index) else {
        return 0.0;
    };
    let want = places_of(&c.plan);
    let differ = i
        .members
        .iter()
        .filter(|m| places_of(&m.plan) != want)
        .count();
    differ as f32 / i.members.len().max(1) as f32
}

/// The places a plan refers to, in order.
pub(super) fn places_of(p: &Plan) -> Vec<PlaceRef> {
    sil_core::plan::places(&p.steps)
}

#[cfg(test)]
mod tests;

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

/// The thresholds of asking: U and ρ (the beliefs', moved by the
/// person's ask readiness) and the place doubt of the [`Policy`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Thresholds {
    /// U above which a turn asks.
    pub ask_above: f32,
    /// ρ below which a turn asks.
    pub tau_mis: f32,
    /// The interpreter's probability of its reading below which the
    /// reading is in doubt.
    pub min_reading_probability: f32,
    /// The share of members that read another place at which the place is
    /// in doubt.
    pub place_disagreement: f32,
}

impl Thresholds {
    /// The thresholds in force for a person with ask readiness `r`.
    pub fn of(beliefs: &SharedBeliefs, policy: &Policy, r: f32) -> Self {
        Self {
            ask_above: beliefs.ask_above(r),
            tau_mis: beliefs.tau_mis(r),
            min_reading_probability: policy.min_reading_probability,
            place_disagreement: policy.place_disagreement,
        }
    }
}

/// What a turn's question rests on, for calibrating the thresholds of
/// asking offline (`sil bench lang` replays it at other thresholds): the
/// turn asks when [`AskBasis::asks`] says so at the thresholds in force.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AskBasis {
    /// U of the turn's interpretation.
    pub u: f32,
    /// ρ of the turn.
    pub rho: f32,
    /// The reading cannot run as it is (an unknown place, a step that asks).
    pub unclear: bool,
    /// The interpreter's probability of the consensus reading.
    pub reading_probability: f32,
    /// The share of members that read another place than the consensus.
    pub place_disagreement: f32,
    /// The reading goes to a named place.
    pub has_places: bool,
    /// Readings that can run could be offered.
    pub offers_readings: bool,
    /// Places could be offered for a place in doubt.
    pub offers_places: bool,
    /// Only U decides among the thresholds of the beliefs (a person who
    /// moved on from "just to be sure" is not asked again for a low ρ).
    pub u_only: bool,
    /// A learned nickname was said that the reading does not follow: asked
    /// about whatever the thresholds.
    pub doubted_nickname: bool,
}

impl AskBasis {
    /// Whether the reading's place is in doubt, and whether it is in doubt
    /// at all, at `t`.
    fn doubt(&self, t: &Thresholds) -> (bool, bool) {
        let in_doubt = self.place_disagreement >= t.place_disagreement
            || self.reading_probability < t.min_reading_probability;
        (
            in_doubt,
            in_doubt && (self.place_disagreement > 0.0 || self.has_places),
        )
    }

    /// Whether the turn asks at thresholds `t` (clarification on): the
    /// reading is unclear, or there is something to offer and the reading
    /// is in doubt or the beliefs are misaligned.
    pub fn asks(&self, t: &Thresholds) -> bool {
        let (in_doubt, place_doubt) = self.doubt(t);
        let can_offer = if place_doubt {
            self.offers_places
        } else {
            self.offers_readings
        };
        let u = sil_core::clamp_unit(self.u);
        let misaligned = u > t.ask_above || (!self.u_only && self.rho < t.tau_mis);
        self.doubted_nickname || self.unclear || (can_offer && (in_doubt || misaligned))
    }
}

/// The basis of the decision about `u`.
pub(super) fn ask_basis(u: &Understood, beliefs: &SharedBeliefs, policy: &Policy) -> AskBasis {
    let interp = &u.heard.interp;
    let consensus_member = interp.members.get(interp.consensus_index);
    AskBasis {
        u: interp.u,
        rho: beliefs.turn_alignment(interp.u),
        unclear: matches!(u.verdict, Verdict::Clarify { .. }),
        reading_probability: consensus_member.map_or(1.0, |m| m.score.min(0.0).exp()),
        place_disagreement: place_disagreement(interp),
        has_places: places_of(&u.reading.plan)
            .iter()
            .any(|p| matches!(p, PlaceRef::Named { .. })),
        offers_readings: !offers(u, false).is_empty(),
        offers_places: !offers(u, true).is_empty(),
        // A person who moved on from a "just to be sure" to a new command
        // did not object: the low alignment alone does not ask again (it
        // would, every turn, since only acting lets ρ recover).
        u_only: u.moved_on,
        doubted_nickname: u.doubted_nickname.is_some() && policy.clarify,
    }
}

/// Acts, confirms or asks: asks when the reading is unclear, the beliefs
/// are misaligned (ρ below τ_mis or U above the person's cut-off), or the
/// reading's place is in doubt; confirms a risky plan; acts otherwise.
pub(super) fn decide(u: &Understood, beliefs: &SharedBeliefs, policy: &Policy) -> Decision {
    let interp = &u.heard.interp;
    let u_raw = interp.u;
    let thresholds = Thresholds::of(beliefs, policy, u.readiness);
    let basis = ask_basis(u, beliefs, policy);
    let unclear = basis.unclear;
    let (in_doubt, place_doubt) = basis.doubt(&thresholds);
    let offered = offers(u, place_doubt);
    let consensus_member = interp.members.get(interp.consensus_index);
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
    if policy.clarify && basis.asks(&thresholds) {
        let unread = consensus_member
            .map(|m| m.unread.join(" "))
            .unwrap_or_default();
        // With nothing to offer, a clear reading runs after all (`AskBasis::asks`).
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
        let only_misaligned =
            !unclear && !in_doubt && unread.is_empty() && u_raw <= thresholds.ask_above;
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

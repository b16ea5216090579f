//! Stage ii: the candidate plans — the ensemble's distinct readings and the
//! plans of similar past episodes (belief-aware retrieval) — and the options
//! of a question, ranked by their alignment with the agent's belief.

use super::decide::places_of;
use super::{Agent, Understood, RETRIEVED_SIMILARITY};
use crate::clarify::ClarOption;
use crate::execute::area_of;
use crate::safety::Verdict;
use crate::{safety, Result};
use sil_core::clarify::rank_candidates;
use sil_core::clarify::Candidate as RankCandidate;
use sil_core::plan::{PlaceRef, Plan, Slot, Step};
use sil_lang::Interpretation;
use sil_memory::Query;

impl Agent {
    /// The ensemble's distinct plans (with their support and latents), then
    /// executable plans of similar past episodes (belief-aware retrieval).
    pub(super) fn candidates(
        &mut self,
        text: &str,
        interp: &Interpretation,
        z: &[f32],
    ) -> Result<(Vec<ClarOption>, usize)> {
        let mut plans: Vec<(Plan, String, f32, String)> = Vec::new();
        let mut consensus = 0;
        for (i, m) in interp.members.iter().enumerate() {
            match plans.iter_mut().position(|(p, _, _, _)| *p == m.plan) {
                Some(k) => {
                    plans[k].2 += m.support;
                    if i == interp.consensus_index {
                        consensus = k;
                    }
                }
                None => {
                    if i == interp.consensus_index {
                        consensus = plans.len();
                    }
                    plans.push((
                        m.plan.clone(),
                        m.paraphrase.clone(),
                        m.support,
                        m.by.clone(),
                    ));
                }
            }
        }
        if self.config.episodic {
            if let Some(b) = &self.state.beliefs {
                let hits = self.memory.retrieve(&Query {
                    latent: z,
                    agent_z: b.agent.z(),
                    agent_k: b.agent.k(),
                })?;
                // Successful past commands with a readable plan, best first.
                let found: Vec<(String, Plan, f32)> = hits
                    .iter()
                    .filter_map(|hit| {
                        let e = self.memory.episode(hit.id).filter(|e| e.success)?;
                        let plan = serde_json::from_value::<Plan>(e.context.plan.clone()?).ok()?;
                        Some((e.input.clone(), plan, hit.probability))
                    })
                    .collect();
                let said = self.similarity_vector(text)?;
                for (input, plan, probability) in found {
                    // Offered only when the past command also reads like this one.
                    let past = self.similarity_vector(&input)?;
                    if sil_core::vector::dot(&said, &past) < RETRIEVED_SIMILARITY {
                        continue;
                    }
                    if !plans.iter().any(|(p, _, _, _)| *p == plan) {
                        let words = plan.paraphrase();
                        plans.push((plan, words, probability * 0.5, "memory".into()));
                    }
                }
            }
        }
        let options = plans
            .into_iter()
            .map(|(plan, label, score, by)| ClarOption {
                plan,
                label,
                z: Vec::new(),
                score,
                from_interpreter: true,
                by,
            })
            .collect();
        Ok((options, consensus))
    }

    /// φ of the paraphrase of every option that has no latent yet, in one
    /// MPNet batch (computed only for options that are offered or executed).
    pub(super) fn with_latents(&self, options: &mut [ClarOption]) -> Result<()> {
        let missing: Vec<usize> = (0..options.len())
            .filter(|&i| options[i].z.is_empty())
            .collect();
        if missing.is_empty() {
            return Ok(());
        }
        let labels: Vec<&str> = missing.iter().map(|&i| options[i].label.as_str()).collect();
        let embedded = self.mpnet.embed(&labels)?;
        for (i, v) in missing.into_iter().zip(embedded) {
            options[i].z = self.encode(v.as_slice())?;
        }
        Ok(())
    }

    /// Options for a question, best first: executable candidates, or for an
    /// unresolved place the consensus with each likely place substituted.
    pub(super) fn ranked_options(
        &self,
        u: &Understood,
        reading: &Plan,
        verdict: &Verdict,
        place_doubt: bool,
    ) -> Result<Vec<ClarOption>> {
        let mut opts: Vec<ClarOption> = u
            .options
            .iter()
            .filter(|o| {
                matches!(
                    safety::check_plan(&o.plan, &self.world, &self.robot.limits(), None),
                    Verdict::Go
                )
            })
            .cloned()
            .collect();
        if let Verdict::Clarify {
            slot: Slot::Destination,
            about,
        } = verdict
        {
            // The command as said, with each likely place for the unclear one.
            let mut places = self.place_options(reading, about)?;
            places.retain(|p| !opts.iter().any(|o| o.plan == p.plan));
            opts.extend(places);
        } else if place_doubt {
            // The reading's place is a guess: the dialogue's other places instead.
            let plan = reading;
            let here = area_of(&self.world, self.robot.pose().point());
            let used = places_of(plan);
            let keys: Vec<String> = self
                .state
                .recent_places
                .iter()
                .filter(|k| Some(*k) != here.as_ref())
                .filter(|k| !used.contains(&PlaceRef::Named { name: (*k).clone() }))
                .take(self.config.max_options)
                .cloned()
                .collect();
            let mut places = self.substituted_where(plan, keys, true)?;
            places.retain(|p| !opts.iter().any(|o| o.plan == p.plan));
            opts.extend(places);
        }
        // The interpreters' candidates are ranked by alignment with the
        // agent's belief (φ of each paraphrase); the dialogue's substitutes
        // by their recency alone (a neutral alignment), which spares an MPNet
        // batch of long paraphrases in every place question.
        let (mut read, substitutes): (Vec<ClarOption>, Vec<ClarOption>) =
            opts.into_iter().partition(|o| o.from_interpreter);
        read.sort_by(|a, b| b.score.total_cmp(&a.score));
        read.truncate(self.config.max_options.max(1));
        self.with_latents(&mut read)?;
        const W_ALIGN: f32 = 0.5;
        let mut out: Vec<ClarOption> = match &self.state.beliefs {
            Some(b) => {
                let cands: Vec<RankCandidate<'_>> = read
                    .iter()
                    .map(|o| RankCandidate {
                        z: &o.z,
                        prior: o.score.clamp(0.0, 1.0),
                    })
                    .collect();
                rank_candidates(b.agent.z(), &cands, W_ALIGN)?
                    .into_iter()
                    .map(|r| ClarOption {
                        score: r.score,
                        ..read[r.index].clone()
                    })
                    .collect()
            }
            None => read,
        };
        // Readings an interpreter made of the words come before the places
        // the agent substitutes for an unclear one.
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        let mut substitutes: Vec<ClarOption> = substitutes
            .into_iter()
            .map(|o| ClarOption {
                score: W_ALIGN * 0.5 + (1.0 - W_ALIGN) * o.score.clamp(0.0, 1.0),
                ..o
            })
            .collect();
        substitutes.sort_by(|a, b| b.score.total_cmp(&a.score));
        out.extend(substitutes);
        out.truncate(self.config.max_options.max(1));
        Ok(out)
    }

    /// The plan with its unresolved place replaced by each likely place:
    /// the dialogue's recent places, then those whose names resemble the words.
    pub(super) fn place_options(&self, plan: &Plan, about: &str) -> Result<Vec<ClarOption>> {
        let mut keys: Vec<String> = self.state.recent_places.clone();
        for m in self.world.find_places(about, 0.8) {
            if !keys.contains(&m.key) {
                keys.push(m.key);
            }
        }
        let here = area_of(&self.world, self.robot.pose().point());
        for p in self.world.places() {
            if !keys.contains(&p.key) {
                keys.push(p.key.clone());
            }
        }
        keys.retain(|k| Some(k) != here.as_ref());
        keys.truncate(self.config.max_options.max(1) + 2);
        self.substituted(plan, keys)
    }

    /// `plan` with its unclear places replaced by each of `keys`, as options
    /// scored by their order.
    pub(super) fn substituted(&self, plan: &Plan, keys: Vec<String>) -> Result<Vec<ClarOption>> {
        self.substituted_where(plan, keys, false)
    }

    /// As [`Self::substituted`]; with `first_named`, the plan's first known
    /// place is the one replaced (a reading whose place is in doubt).
    pub(super) fn substituted_where(
        &self,
        plan: &Plan,
        keys: Vec<String>,
        first_named: bool,
    ) -> Result<Vec<ClarOption>> {
        let mut plans = Vec::new();
        let first = places_of(plan).into_iter().find_map(|r| match r {
            PlaceRef::Named { name } if first_named => Some(name),
            _ => None,
        });
        for key in keys {
            let mut p = plan.clone();
            sil_core::plan::for_each_place_mut(&mut p.steps, &mut |r| {
                let bad = match r {
                    PlaceRef::Unresolved { .. } => true,
                    PlaceRef::Named { name } => {
                        self.world.place(name).is_none() || first.as_ref() == Some(name)
                    }
                    _ => false,
                };
                if bad {
                    *r = PlaceRef::Named { name: key.clone() };
                }
            });
            p.steps.retain(|s| !matches!(s, Step::Clarify { .. }));
            if !p.steps.is_empty() {
                plans.push(p);
            }
        }
        let n = plans.len().max(1) as f32;
        Ok(plans
            .into_iter()
            .enumerate()
            .map(|(i, plan)| ClarOption {
                label: plan.paraphrase(),
                plan,
                z: Vec::new(),
                score: 1.0 - i as f32 / n,
                from_interpreter: false,
                by: "clarification".into(),
            })
            .collect())
    }
}

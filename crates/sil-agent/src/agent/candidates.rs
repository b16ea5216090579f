//! Stage ii: the candidate plans — the ensemble's distinct readings and the
//! plans of similar past episodes (belief-aware retrieval) — their
//! latents, and the plans with likely places substituted for unclear ones.

use super::decide::places_of;
use super::Agent;
use crate::clarify::ClarOption;
use crate::execute::area_of;
use crate::Result;
use sil_core::plan::{PlaceRef, Plan, Step};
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
        // Per plan: whether only an LLM's members read it.
        let mut only_llm: Vec<bool> = Vec::new();
        let by_llm = |by: &str| !matches!(by, "rules" | "retrieval");
        let mut consensus = 0;
        for (i, m) in interp.members.iter().enumerate() {
            match plans.iter_mut().position(|(p, _, _, _)| *p == m.plan) {
                Some(k) => {
                    plans[k].2 += m.support;
                    only_llm[k] &= by_llm(&m.by);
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
                    only_llm.push(by_llm(&m.by));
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
                    if sil_core::vector::dot(&said, &past) < self.config.policy.retrieved_similarity
                    {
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
            .enumerate()
            .map(|(k, (plan, label, score, by))| ClarOption {
                plan,
                label,
                z: Vec::new(),
                score,
                from_interpreter: true,
                only_llm: only_llm.get(k).copied().unwrap_or(false),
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

    /// The plan with its unresolved place replaced by each likely place:
    /// the dialogue's recent places, then those whose names resemble the words.
    pub(super) fn place_options(&self, plan: &Plan, about: &str) -> Result<Vec<ClarOption>> {
        let mut keys: Vec<String> = self.state.recent_places.clone();
        for m in self
            .world
            .find_places(about, self.config.policy.resembling_place_score)
        {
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
        keys.truncate(self.config.policy.max_options.max(1) + 2);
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
                only_llm: false,
            })
            .collect())
    }
}

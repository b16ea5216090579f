//! Stages i–ii of the turn: the utterance is interpreted by the ensemble,
//! embedded, pooled with the dialogue and encoded by φ; its candidate plans
//! are gathered; and the facts the decision reads are assessed — the
//! reading to act on, the safety verdict, a doubted nickname, and what a
//! question could offer.

use super::decide::places_of;
use super::{Agent, Interpreted, Understood};
use crate::context::{build_context, ContextInputs};
use crate::execute::area_of;
use crate::nicknames::goes_to;
use crate::safety::{self, Verdict};
use crate::timing::{Stage, StageTimes};
use crate::{Error, Result};
use sil_core::plan::{PlaceRef, Slot};
use sil_core::SharedBeliefs;
use sil_lang::Utterance;
use sil_models::phi::{attn_pool, AttnPoolConfig};
use std::time::Instant;

impl Agent {
    /// What the agent understood of `text`: interpreted, then assessed.
    pub(super) fn understand(&mut self, text: &str, times: &mut StageTimes) -> Result<Understood> {
        let heard = self.interpret(text, times)?;
        let t = Instant::now();
        let understood = self.assess(heard)?;
        times.add(Stage::Candidates, t.elapsed());
        Ok(understood)
    }

    /// Embedding, pooling, φ, context, the ensemble and the candidates.
    fn interpret(&mut self, text: &str, times: &mut StageTimes) -> Result<Interpreted> {
        // Interpret first: the utterance and the consensus paraphrase then
        // go through MPNet in one batch, and C_ctx joins U once φ's latent
        // is known.
        let t = Instant::now();
        let mut ctx = build_context(ContextInputs {
            world: &self.world,
            seen: &self.seen,
            memory: &self.memory,
            here: area_of(&self.world, self.robot.pose().point()),
            recent_places: &self.state.recent_places,
            visited_places: &self.state.visited_places,
            last_plan: self.state.last_plan.as_ref(),
            episodic: self.config.episodic,
            preferences: self.config.core.ablation.preference_model,
            nicknames: self.config.learn_nicknames,
            max_similarity: None,
        });
        ctx.ask_missing_angle = self.config.ask_missing_angle;
        let x = Utterance::new(text)?;
        let mut interp = self.ensemble.interpret(&x, &ctx)?;
        times.add(Stage::Interpret, t.elapsed());
        let t = Instant::now();
        let mut embedded = self
            .mpnet
            .embed(&[text, interp.consensus_paraphrase.as_str()])?
            .into_iter();
        let (Some(u), Some(v)) = (embedded.next(), embedded.next()) else {
            return Err(Error::Config(
                "the embedder returned too few embeddings".into(),
            ));
        };
        let u = u.into_vec();
        times.add(Stage::Embed, t.elapsed());
        let t = Instant::now();
        let z = self.encode(&u)?;
        let z_consensus = self.encode(v.as_slice())?;
        let max_similarity = if self.config.episodic {
            self.memory.max_similarity(&z)?
        } else {
            None
        };
        self.ensemble.rescore_context(&mut interp, max_similarity);
        times.add(Stage::Encode, t.elapsed());
        if self.state.beliefs.is_none() {
            self.state.beliefs = Some(SharedBeliefs::new(&z, self.config.core.clone())?);
        }
        let t = Instant::now();
        let (mut options, consensus) = self.candidates(text, &interp, &z)?;
        if let Some(o) = options.get_mut(consensus) {
            if o.label == interp.consensus_paraphrase {
                o.z = z_consensus;
            }
        }
        times.add(Stage::Candidates, t.elapsed());
        Ok(Interpreted {
            text: text.to_string(),
            u,
            z,
            interp,
            options,
            consensus,
        })
    }

    /// The facts the decision reads about `heard`.
    fn assess(&mut self, heard: Interpreted) -> Result<Understood> {
        let moved_on = std::mem::take(&mut self.moved_on);
        let readiness = self.ask_readiness();
        // A reading that only asks what to do, beside one that goes to a
        // place nobody knows, is a question about the place.
        let mut reading = self
            .destination_reading(&heard)
            .unwrap_or_else(|| heard.options[heard.consensus].clone());
        self.with_latents(std::slice::from_mut(&mut reading))?;
        let limits = self.robot.limits();
        let confirm = (self.state.confirm.unwrap_or(self.config.confirm_risky))
            .then_some((self.config.risky_distance_m, self.config.risky_speed_mps));
        let verdict = safety::check_plan(&reading.plan, &self.world, &limits, confirm);
        let doubted = self
            .said_nicknames(&heard.text)
            .into_iter()
            .find(|n| !goes_to(&reading.plan, &n.target));
        let doubted_nickname = match doubted {
            Some(n) => {
                let options = self.nickname_options(&n, &reading)?;
                Some((n, options))
            }
            None => None,
        };
        let executable = heard
            .options
            .iter()
            .filter(|o| {
                matches!(
                    safety::check_plan(&o.plan, &self.world, &limits, None),
                    Verdict::Go
                )
            })
            .cloned()
            .collect();
        let (place_options, dialogue_places) = match &verdict {
            Verdict::Clarify {
                slot: Slot::Destination,
                about,
            } => (self.place_options(&reading.plan, about)?, Vec::new()),
            _ => (Vec::new(), self.dialogue_places(&reading.plan)?),
        };
        Ok(Understood {
            heard,
            reading,
            verdict,
            doubted_nickname,
            executable,
            place_options,
            dialogue_places,
            readiness,
            moved_on,
        })
    }

    /// For a reading whose place is a guess: the reading with the
    /// dialogue's other recent places instead (not where the robot is, nor
    /// a place the reading already goes to).
    fn dialogue_places(
        &self,
        plan: &sil_core::plan::Plan,
    ) -> Result<Vec<crate::clarify::ClarOption>> {
        let here = area_of(&self.world, self.robot.pose().point());
        let used = places_of(plan);
        let keys: Vec<String> = self
            .state
            .recent_places
            .iter()
            .filter(|k| Some(*k) != here.as_ref())
            .filter(|k| !used.contains(&PlaceRef::Named { name: (*k).clone() }))
            .take(self.config.policy.max_options)
            .cloned()
            .collect();
        self.substituted_where(plan, keys, true)
    }

    pub(super) fn encode(&self, u: &[f32]) -> Result<Vec<f32>> {
        let history: Vec<&[f32]> = self.dialogue.iter().map(Vec::as_slice).collect();
        let h = attn_pool(u, &history, &AttnPoolConfig::default())?;
        Ok(self.learner.encode(&h)?)
    }
}

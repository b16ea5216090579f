//! Stage i of the turn: the utterance is embedded, pooled with the dialogue,
//! encoded by φ and interpreted by the ensemble.

use super::{Agent, Understood};
use crate::context::{build_context, ContextInputs};
use crate::execute::area_of;
use crate::timing::{Stage, StageTimes};
use crate::{Error, Result};
use sil_core::SharedBeliefs;
use sil_lang::Utterance;
use sil_models::phi::{attn_pool, AttnPoolConfig};
use std::time::Instant;

impl Agent {
    /// Embedding, pooling, φ, context and the ensemble.
    pub(super) fn understand(&mut self, text: &str, times: &mut StageTimes) -> Result<Understood> {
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
        Ok(Understood {
            text: text.to_string(),
            u,
            z,
            interp,
            options,
            consensus,
        })
    }

    pub(super) fn encode(&self, u: &[f32]) -> Result<Vec<f32>> {
        let history: Vec<&[f32]> = self.dialogue.iter().map(Vec::as_slice).collect();
        let h = attn_pool(u, &history, &AttnPoolConfig::default())?;
        Ok(self.learner.encode(&h)?)
    }
}

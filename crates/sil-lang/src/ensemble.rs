//! The uncertainty-aware ensemble (paper §III-D): K members sample the
//! interpreter at temperatures T_k; each member's paraphrase is embedded
//! (MiniLM); the members' dispersion D (Eq. dispersion), the utterance's
//! linguistic confidence C_ling, the context novelty C_ctx and U are
//! computed with `sil-core`, and the consensus ŷ (Eq. llm-int) is chosen.
//!
//! Defaults (documented choices; the paper gives neither): K = 5 members at
//! T = 0, 0.3, 0.6, 0.9, 1.2 — one greedy member and four that explore
//! further the more the interpreter's readings compete; member weights
//! w_k = softmax(−T_k / 0.5) (`UncertaintyConfig::weight_temperature`), so
//! the greedy member counts most (0.475, 0.261, 0.143, 0.078, 0.043; see
//! [`sil_core::uncertainty::consensus`]); U_k of a member is 1 − C_ling of
//! its paraphrase. Network members run
//! concurrently; a network backend that fails falls back to the rules
//! interpreter and the result says so.
//!
//! A second, structurally different interpreter joins them: the
//! retrieval parser ([`crate::retrieval`]) reads the command by analogy
//! with exemplars and, when it has a reading, adds one member (weighted at
//! its own temperature, default 0.3). Where it reads the command otherwise
//! than the interpreter, D rises; where the interpreter has no reading, its
//! reading is one the agent can offer.
//!
//! Beside an LLM backend the rules parser always reads the words too (its
//! greedy reading is one member). Where that reading is complete — no word
//! left over, every number and place grounded — it is the consensus even
//! when the LLM's samples outvote it: five samples of one model are one
//! opinion, and a small model's confident "go to the start" must not
//! replace an exact reading of "back up two feet". Their disagreement still
//! raises D and so U ([`Interpretation::rules_lead`]). An LLM's reading
//! leads only where the rules reading is partial or missing.

use crate::grounding::Evidence;
use crate::retrieval::{RetrievalConfig, RetrievalParser};
use crate::{
    Candidate, Context, Error, Interpreter, Result, RulesInterpreter, Sampling, Utterance,
};
use serde::{Deserialize, Serialize};
use sil_core::plan::{Plan, Slot, Step};
use sil_core::uncertainty::{self, LingContext, Member};
use sil_core::{Embedder, UncertaintyConfig};
use std::sync::Arc;

/// How the ensemble samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EnsembleConfig {
    /// One temperature per member (default 0, 0.3, 0.6, 0.9, 1.2).
    pub temperatures: Vec<f32>,
    /// Seed of the members' draws (mixed with the utterance and member index).
    pub seed: u64,
    /// α_u, β_u and the member-weight temperature.
    pub uncertainty: UncertaintyConfig,
    /// The retrieval parser's member (`None`: the interpreter's members only).
    pub retrieval: Option<RetrievalConfig>,
}

impl Default for EnsembleConfig {
    fn default() -> Self {
        Self {
            temperatures: vec![0.0, 0.3, 0.6, 0.9, 1.2],
            seed: 0x5117_1a9e,
            uncertainty: UncertaintyConfig::default(),
            retrieval: Some(RetrievalConfig::default()),
        }
    }
}

/// One member's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MemberAnswer {
    /// Its temperature.
    pub temperature: f32,
    /// Its plan.
    pub plan: Plan,
    /// Its paraphrase.
    pub paraphrase: String,
    /// The interpreter's score for it.
    pub score: f32,
    /// Its consensus score Σ_k w_k K(y_k, y_j)(1 − U_k).
    pub support: f32,
    /// Words of the utterance this reading leaves unread (the rules
    /// interpreter's coverage accounting).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unread: Vec<String>,
    /// The interpreter that gave it ("rules", "retrieval", …).
    #[serde(default)]
    pub by: String,
}

/// What the ensemble made of one utterance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Interpretation {
    /// U(x) ∈ [0, 1].
    pub u: f32,
    /// D(x) ∈ [0, 2].
    pub d: f32,
    /// C_ling(x) ∈ [0, 1].
    pub c_ling: f32,
    /// C_ctx ∈ [0, 1].
    pub c_ctx: f32,
    /// The consensus plan ŷ.
    pub consensus: Plan,
    /// Its paraphrase.
    pub consensus_paraphrase: String,
    /// Which member gave it.
    pub consensus_index: usize,
    /// Every member: the interpreter's in temperature order, then the
    /// retrieval parser's when it gave a reading.
    pub members: Vec<MemberAnswer>,
    /// The interpreter that answered.
    pub backend: String,
    /// Why the configured backend did not answer, when the rules
    /// interpreter stood in for it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fallback: Option<String>,
    /// Readings left out because the words do not support them
    /// ([`crate::grounding`]): "interpreter: reason".
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ungrounded: Vec<String>,
    /// Beside an LLM backend, the rules parser read the whole utterance (no
    /// word left over, every number and place grounded): its reading is
    /// the consensus whatever the LLM's members say (their disagreement
    /// shows in D and U), and an option only an LLM member gave is never
    /// offered first.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub rules_lead: bool,
}

/// The ensemble over one interpreter.
pub struct Ensemble {
    interpreter: Arc<dyn Interpreter>,
    retrieval: Option<RetrievalParser>,
    fallback: RulesInterpreter,
    embedder: Arc<dyn Embedder>,
    config: EnsembleConfig,
}

/// Whether a plan is no complete reading: only questions, or a place left
/// unresolved.
fn has_no_reading(plan: &Plan) -> bool {
    plan.steps
        .iter()
        .all(|s| matches!(s, sil_core::plan::Step::Clarify { .. }))
        || sil_core::plan::places(&plan.steps)
            .iter()
            .any(|p| matches!(p, sil_core::plan::PlaceRef::Unresolved { .. }))
}

/// Whether `c` reads the whole utterance: a complete reading (see
/// [`has_no_reading`]) that leaves no word unread.
fn reads_everything(c: &Candidate) -> bool {
    !has_no_reading(&c.plan) && c.unread.is_empty()
}

/// Whether the words support `c` ([`Evidence::check`]); when
/// they do not, "by: why" joins `log`.
fn grounded(c: &Candidate, by: &str, words: &mut Evidence<'_>, log: &mut Vec<String>) -> bool {
    match words.check(&c.plan) {
        Ok(()) => true,
        Err(why) => {
            let line = format!("{by}: {why}");
            if !log.contains(&line) {
                log.push(line);
            }
            false
        }
    }
}

/// SplitMix64: well-spread per-member seeds from one seed.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn text_hash(s: &str) -> u64 {
    // FNV-1a: stable across runs and platforms (std's hasher is not).
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Ensemble {
    /// An ensemble sampling `interpreter`, embedding paraphrases with `embedder`.
    pub fn new(
        interpreter: Arc<dyn Interpreter>,
        embedder: Arc<dyn Embedder>,
        config: EnsembleConfig,
    ) -> Result<Self> {
        if config.temperatures.is_empty()
            || config
                .temperatures
                .iter()
                .any(|t| !t.is_finite() || *t < 0.0)
        {
            return Err(Error::Config(
                "the ensemble needs at least one finite temperature ≥ 0".into(),
            ));
        }
        let retrieval = match &config.retrieval {
            Some(r) => Some(RetrievalParser::new(embedder.clone(), r.clone())?),
            None => None,
        };
        Ok(Self {
            interpreter,
            retrieval,
            fallback: RulesInterpreter::new(),
            embedder,
            config,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &EnsembleConfig {
        &self.config
    }

    fn samplings(&self, x: &Utterance) -> Vec<Sampling> {
        let base = self.config.seed ^ text_hash(x.text());
        self.config
            .temperatures
            .iter()
            .enumerate()
            .map(|(k, &temperature)| Sampling {
                temperature,
                seed: mix(base.wrapping_add(k as u64)),
            })
            .collect()
    }

    fn sample_all(
        &self,
        interpreter: &dyn Interpreter,
        x: &Utterance,
        ctx: &Context,
    ) -> Result<Vec<Candidate>> {
        let samplings = self.samplings(x);
        if !interpreter.is_remote() {
            return interpreter.interpret_each(x, ctx, &samplings);
        }
        std::thread::scope(|scope| {
            let handles: Vec<_> = samplings
                .into_iter()
                .map(|s| scope.spawn(move || interpreter.interpret(x, ctx, s)))
                .collect();
            handles
                .into_iter()
                .map(|h| {
                    h.join()
                        .unwrap_or_else(|_| Err(Error::Model("an ensemble member panicked".into())))
                })
                .collect()
        })
    }

    /// Interprets `x`: samples every member, measures their disagreement and
    /// picks the consensus.
    pub fn interpret(&self, x: &Utterance, ctx: &Context) -> Result<Interpretation> {
        let (candidates, backend, fallback) =
            match self.sample_all(self.interpreter.as_ref(), x, ctx) {
                Ok(c) => (c, self.interpreter.name(), None),
                Err(
                    e @ (Error::Backend { .. } | Error::InvalidAnswer { .. } | Error::Model(_)),
                ) => {
                    tracing::warn!("{e}; the rules interpreter answers instead");
                    let c = self.sample_all(&self.fallback, x, ctx)?;
                    (c, self.fallback.name(), Some(e.to_string()))
                }
                Err(e) => return Err(e),
            };
        let mut ungrounded = Vec::new();
        // The words are read once for every member's plan.
        let mut words = Evidence::new(x.text(), ctx);
        let mut members: Vec<(Candidate, f32, String)> = candidates
            .into_iter()
            .zip(&self.config.temperatures)
            .filter(|(c, _)| grounded(c, &backend, &mut words, &mut ungrounded))
            .map(|(c, &t)| (c, t, backend.clone()))
            .collect();
        let (mut backend, mut fallback) = (backend, fallback);
        // The member whose reading leads: the rules parser's complete
        // reading beside an LLM's members.
        let mut lead = None;
        if backend != self.fallback.name() {
            // An LLM's members are samples of one model, not independent
            // opinions: the rules parser always reads the words too, so that a
            // confident error shows up as disagreement. Where none of the
            // model's readings is grounded, the rules parser answers alone.
            let rules = if members.is_empty() {
                fallback = Some(format!(
                    "{backend} gave no reading the words support ({})",
                    ungrounded.first().map_or("", String::as_str)
                ));
                backend = self.fallback.name();
                self.sample_all(&self.fallback, x, ctx)?
            } else {
                let greedy = Sampling {
                    temperature: 0.0,
                    seed: self.config.seed,
                };
                self.fallback.interpret_each(x, ctx, &[greedy])?
            };
            let name = self.fallback.name();
            let ts: Vec<f32> = if rules.len() == 1 {
                vec![0.0]
            } else {
                self.config.temperatures.clone()
            };
            let second_opinion = fallback.is_none();
            let first_rules = members.len();
            members.extend(
                rules
                    .into_iter()
                    .zip(ts)
                    .filter(|(c, _)| grounded(c, &name, &mut words, &mut ungrounded))
                    .map(|(c, t)| (c, t, name.clone())),
            );
            lead = members
                .get(first_rules)
                .filter(|(c, _, _)| second_opinion && reads_everything(c))
                .map(|_| first_rules);
        }
        if let Some(r) = &self.retrieval {
            if let Some(reading) = r
                .read(x, ctx)?
                .filter(|r| grounded(&r.candidate, "retrieval", &mut words, &mut ungrounded))
            {
                // Where the interpreter has no complete reading, a trusted
                // one stands alone: the user's own command, understood
                // before (through a question), or a bank exemplar but for a
                // verb the grammar does not know. The user's own way of
                // speaking also explains the words a reading left unread
                // ("hightail it to …", chosen once).
                let incomplete = |c: &Candidate| {
                    has_no_reading(&c.plan) || (reading.from_past && !c.unread.is_empty())
                };
                if reading.trusted && members.iter().all(|(c, _, _)| incomplete(c)) {
                    members.clear();
                    lead = None;
                }
                members.push((
                    reading.candidate,
                    r.config().temperature,
                    "retrieval".into(),
                ));
            }
        }
        if members.is_empty() {
            // Nothing the words support: ask what was meant, and say why.
            // The words are asked about; why is in `ungrounded`.
            let about = if x.text().trim().is_empty() {
                "what was meant".to_string()
            } else {
                x.text().trim().to_string()
            };
            let ask = Plan::new(vec![Step::Clarify {
                slot: Slot::Intent,
                about: sil_core::plan::clip_text(&about),
            }]);
            members.push((Candidate::new(ask, 0.0), 0.0, self.fallback.name()));
        }
        let mut interp = self.score(x, ctx, members, backend, fallback, lead)?;
        interp.ungrounded = ungrounded;
        Ok(interp)
    }

    /// Sets C_ctx from `max_similarity` (max_i S_s of the command's latent
    /// over memory) and recomputes U, for a caller that learns the latent
    /// only after interpreting (the agent embeds the utterance and the
    /// consensus paraphrase in one batch).
    pub fn rescore_context(&self, interp: &mut Interpretation, max_similarity: Option<f32>) {
        interp.c_ctx = uncertainty::context_novelty(max_similarity);
        interp.u = uncertainty::overall_uncertainty(
            interp.d,
            interp.c_ling,
            interp.c_ctx,
            &self.config.uncertainty,
        );
    }

    /// Scores the members: (candidate, temperature, interpreter), the
    /// interpreter's members first; `lead` is the member whose reading is
    /// the consensus whatever the support (a complete rules reading beside
    /// an LLM's members).
    fn score(
        &self,
        x: &Utterance,
        ctx: &Context,
        members: Vec<(Candidate, f32, String)>,
        backend: String,
        fallback: Option<String>,
        lead: Option<usize>,
    ) -> Result<Interpretation> {
        let candidates: Vec<&Candidate> = members.iter().map(|(c, _, _)| c).collect();
        // Embed each distinct paraphrase once.
        let mut distinct: Vec<&str> = Vec::new();
        for c in candidates.iter() {
            if !distinct.contains(&c.paraphrase.as_str()) {
                distinct.push(&c.paraphrase);
            }
        }
        let vectors = self.embedder.embed(&distinct)?;
        let embedding_of = |c: &Candidate| {
            let i = distinct
                .iter()
                .position(|d| *d == c.paraphrase)
                .unwrap_or(0);
            vectors[i].as_slice()
        };
        let embeddings: Vec<&[f32]> = candidates.iter().map(|c| embedding_of(c)).collect();
        let d = uncertainty::dispersion(&embeddings)?;
        let known = ctx.vocabulary();
        let ling = LingContext {
            has_referent: ctx.has_referent(),
            known: &known,
            // The most likely reading's coverage and probability (the
            // coldest member's; an LLM's score is no probability).
            unread: candidates.first().map_or(0, |c| c.unread.len() as u32),
            reading_p: candidates
                .first()
                .and_then(|c| c.probability)
                .unwrap_or(1.0),
        };
        let c_ling = uncertainty::linguistic_confidence(&crate::rules::heard(x.text(), ctx), &ling);
        let c_ctx = uncertainty::context_novelty(ctx.max_similarity);
        let u = uncertainty::overall_uncertainty(d, c_ling, c_ctx, &self.config.uncertainty);
        let weighted: Vec<Member<'_>> = members
            .iter()
            .zip(&embeddings)
            .map(|((c, t, _), e)| Member {
                embedding: e,
                temperature: *t,
                uncertainty: 1.0 - uncertainty::linguistic_confidence(&c.paraphrase, &ling),
            })
            .collect();
        let consensus = uncertainty::consensus(&weighted, &self.config.uncertainty)?;
        let index = match lead {
            Some(r) if candidates[consensus.index].plan != candidates[r].plan => r,
            _ => consensus.index,
        };
        let chosen = &candidates[index];
        Ok(Interpretation {
            u,
            d,
            c_ling,
            c_ctx,
            consensus: chosen.plan.clone(),
            consensus_paraphrase: chosen.paraphrase.clone(),
            consensus_index: index,
            members: members
                .iter()
                .zip(&consensus.scores)
                .map(|((c, temperature, by), &support)| MemberAnswer {
                    temperature: *temperature,
                    plan: c.plan.clone(),
                    paraphrase: c.paraphrase.clone(),
                    score: c.score,
                    support,
                    unread: c.unread.clone(),
                    by: by.clone(),
                })
                .collect(),
            backend,
            fallback,
            ungrounded: Vec::new(),
            rules_lead: lead.is_some(),
        })
    }
}

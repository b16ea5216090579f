//! The agent's settings and the evaluation's variants (paper Table II).

use crate::policy::Policy;
use serde::{Deserialize, Serialize};
use sil_core::CoreConfig;
use sil_lang::EnsembleConfig;
use sil_memory::MemoryConfig;
use std::fmt;
use std::str::FromStr;

/// A configuration of the agent for the evaluation (paper Table II).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// Everything on.
    Full,
    /// The master–apprentice baseline: one low-temperature interpretation
    /// per turn, no memory, no adaptation, no clarification.
    Static,
    /// Without the influence terms of the co-adaptation update.
    NoCoadapt,
    /// Without episodic memory (no retrieval, no recall, no triplets).
    NoEpisodic,
    /// Without elastic weight consolidation in φ's training.
    NoEwc,
    /// Without uncertainty quantification (one interpretation, U = 0).
    NoUncertainty,
    /// Without the human's preference model.
    NoPreference,
    /// Without learning from interaction (issue 19): nicknames are neither
    /// learned from answered questions and corrections nor used. Not in the
    /// paper; measured beside Table II on deployments.
    NoNicknames,
}

impl Variant {
    /// Every variant, in the order of the paper's Table II (the static
    /// baseline first, the full system last).
    pub const ALL: [Variant; 7] = [
        Variant::Static,
        Variant::NoCoadapt,
        Variant::NoEpisodic,
        Variant::NoEwc,
        Variant::NoUncertainty,
        Variant::NoPreference,
        Variant::Full,
    ];

    /// Variants beyond the paper's Table II.
    pub const EXTRA: [Variant; 1] = [Variant::NoNicknames];

    /// The variant's name as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Full => "full",
            Variant::Static => "static",
            Variant::NoCoadapt => "no-coadapt",
            Variant::NoEpisodic => "no-episodic",
            Variant::NoEwc => "no-ewc",
            Variant::NoUncertainty => "no-uncertainty",
            Variant::NoPreference => "no-preference",
            Variant::NoNicknames => "no-nicknames",
        }
    }
}

impl fmt::Display for Variant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Variant {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let known = || Variant::ALL.into_iter().chain(Variant::EXTRA);
        known().find(|v| v.name() == s).ok_or_else(|| {
            let names: Vec<_> = known().map(|v| v.name()).collect();
            format!("unknown variant `{s}`; one of: {}", names.join(", "))
        })
    }
}

/// What the agent does; [`AgentConfig::for_variant`] derives each variant.
#[derive(Debug, Clone, PartialEq)]
pub struct AgentConfig {
    /// The variant these settings implement.
    pub variant: Variant,
    /// Belief, uncertainty and ablation settings.
    pub core: CoreConfig,
    /// The ensemble.
    pub ensemble: EnsembleConfig,
    /// The memory.
    pub memory: MemoryConfig,
    /// Whether episodes are stored and retrieved.
    pub episodic: bool,
    /// When the agent asks rather than acts, and what its questions offer.
    pub policy: Policy,
    /// Whether beliefs, the human model and φ learn after a turn.
    pub adapt: bool,
    /// Whether nicknames are learned from interaction and used
    /// (`nicknames.rs`).
    pub learn_nicknames: bool,
    /// Whether φ's training uses elastic weight consolidation.
    pub ewc: bool,
    /// Ask before risky actions (`safety.rs`); a taught
    /// preference ("always confirm") can switch it on.
    pub confirm_risky: bool,
    /// A straight or backward motion longer than this is risky, metres.
    pub risky_distance_m: f64,
    /// A speed above this is risky, m/s.
    pub risky_speed_mps: f64,
    /// Ask for the angle of a turn that names none ("turn left") instead
    /// of turning the documented default of 90°.
    pub ask_missing_angle: bool,
    /// Seed of φ's initialisation, the beliefs' noise and the ensemble.
    pub seed: u64,
    /// Past commands considered when picking φ's triplets (the newest ones).
    pub triplet_window: usize,
    /// Words that stop the robot and cancel what is pending (the built-in
    /// [`crate::STOP_WORDS`], and any a configuration adds).
    pub stop_words: Vec<String>,
}

impl AgentConfig {
    /// The settings of `variant`.
    pub fn for_variant(variant: Variant) -> Self {
        Self {
            variant: Variant::Full,
            core: CoreConfig::default(),
            ensemble: EnsembleConfig::default(),
            memory: MemoryConfig::default(),
            episodic: true,
            policy: Policy::default(),
            adapt: true,
            ewc: true,
            learn_nicknames: true,
            confirm_risky: false,
            risky_distance_m: 10.0,
            risky_speed_mps: 1.0,
            ask_missing_angle: false,
            seed: 0,
            triplet_window: 200,
            stop_words: crate::safety::STOP_WORDS.map(String::from).to_vec(),
        }
        .restricted_to(variant)
    }

    /// These settings with `variant`'s switches turned off (a configuration
    /// file's values first, then the variant: an ablation always holds).
    pub fn restricted_to(mut self, variant: Variant) -> Self {
        let c = &mut self;
        c.variant = variant;
        match variant {
            Variant::Full => {}
            Variant::Static => {
                c.ensemble.temperatures = vec![0.0];
                c.ensemble.retrieval = None;
                c.core.ablation.uncertainty = false;
                c.core.ablation.coadaptation = false;
                c.core.ablation.preference_model = false;
                c.episodic = false;
                c.policy.clarify = false;
                c.adapt = false;
            }
            Variant::NoCoadapt => c.core.ablation.coadaptation = false,
            Variant::NoEpisodic => c.episodic = false,
            Variant::NoEwc => c.ewc = false,
            Variant::NoUncertainty => {
                c.core.ablation.uncertainty = false;
                c.ensemble.temperatures = vec![0.0];
                c.ensemble.retrieval = None;
            }
            Variant::NoPreference => c.core.ablation.preference_model = false,
            Variant::NoNicknames => c.learn_nicknames = false,
        }
        self
    }
}

impl Default for AgentConfig {
    fn default() -> Self {
        Self::for_variant(Variant::Full)
    }
}

//! The paper's reported numbers (§IV, Tables I and II; GPT-4o, real and
//! Gazebo robots), to print beside ours. They are the paper's, not ours:
//! nothing here is measured by this project.

use crate::scenario::Domain;
use sil_agent::Variant;

/// One row of the paper's tables: TCR as a share (0..1), CE, BA; CE and
/// BA are `None` where the paper calls them undefined (static LLM).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reported {
    /// Task completion rate, 0..1.
    pub tcr: f64,
    /// Clarifications per successful task.
    pub ce: Option<f64>,
    /// Mean belief alignment ρ.
    pub ba: Option<f64>,
}

const fn row(tcr: f64, ce: f64, ba: f64) -> Reported {
    Reported {
        tcr,
        ce: Some(ce),
        ba: Some(ba),
    }
}

/// Table I: full SIL per domain.
pub fn by_domain(d: Domain) -> Reported {
    match d {
        Domain::Eif => row(0.8736, 0.79, 0.76),
        Domain::Miir => row(0.9218, 0.43, 0.86),
        Domain::Qor => row(0.8288, 0.60, 0.80),
        Domain::Pds => row(0.9435, 0.43, 0.84),
        Domain::Lpl => row(0.9489, 0.05, 0.89),
    }
}

/// Table II: each variant over all domains (`None` for a variant the
/// paper does not have).
pub fn by_variant(v: Variant) -> Option<Reported> {
    Some(match v {
        Variant::Static => Reported {
            tcr: 0.601,
            ce: None,
            ba: None,
        },
        Variant::NoCoadapt => row(0.617, 0.55, 0.52),
        Variant::NoEpisodic => row(0.683, 0.50, 0.59),
        Variant::NoEwc => row(0.673, 0.56, 0.65),
        Variant::NoUncertainty => row(0.628, 0.52, 0.55),
        Variant::NoPreference => row(0.660, 0.51, 0.59),
        Variant::Full => row(0.904, 0.46, 0.83),
        Variant::NoNicknames => return None,
    })
}

/// How the paper names a variant in Table II.
pub fn variant_label(v: Variant) -> &'static str {
    match v {
        Variant::Static => "Static LLM",
        Variant::NoCoadapt => "w/o Co-Adaptation",
        Variant::NoEpisodic => "w/o Episodic Memory",
        Variant::NoEwc => "w/o EWC Safeguard",
        Variant::NoUncertainty => "w/o Uncertainty Quantification",
        Variant::NoPreference => "w/o Human Preference Model",
        Variant::Full => "SIL (Full)",
        Variant::NoNicknames => "w/o learned nicknames (not in the paper)",
    }
}

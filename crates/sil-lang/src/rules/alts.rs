//! Weighted alternatives: what a clause (or a whole utterance) may mean,
//! each with a probability. Sequences multiply, keeping the best few.

use sil_core::plan::Step;

/// Most alternatives kept for one utterance.
pub(crate) const BEAM: usize = 16;

/// One reading: steps and its (unnormalised) probability.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Alt {
    pub steps: Vec<Step>,
    pub weight: f64,
}

/// Alternative readings, normalised to sum 1 by [`Alts::normalized`].
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Alts(pub Vec<Alt>);

impl Alts {
    /// A single certain reading.
    pub fn one(steps: Vec<Step>) -> Self {
        Self(vec![Alt { steps, weight: 1.0 }])
    }

    /// Readings with their weights.
    pub fn weighted(items: impl IntoIterator<Item = (Vec<Step>, f64)>) -> Self {
        Self(
            items
                .into_iter()
                .filter(|(_, w)| *w > 0.0 && w.is_finite())
                .map(|(steps, weight)| Alt { steps, weight })
                .collect(),
        )
    }

    /// Whether there is no reading.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Equal readings merged (weights added), sorted best first (stable),
    /// weights summing to 1, at most [`BEAM`] kept.
    pub fn normalized(self) -> Self {
        let mut merged: Vec<Alt> = Vec::with_capacity(self.0.len());
        for alt in self.0 {
            match merged.iter_mut().find(|m| m.steps == alt.steps) {
                Some(m) => m.weight += alt.weight,
                None => merged.push(alt),
            }
        }
        merged.sort_by(|a, b| b.weight.total_cmp(&a.weight));
        merged.truncate(BEAM);
        let total: f64 = merged.iter().map(|a| a.weight).sum();
        if total > 0.0 {
            for a in &mut merged {
                a.weight /= total;
            }
        }
        Self(merged)
    }

    /// Every reading of `self` followed by every reading of `next`; a trip
    /// to the place the reading has just gone to is said once ("the
    /// seminar room, go there"; "the dining hall? Yes, go to the dining
    /// hall").
    pub fn then(self, next: Alts) -> Self {
        if self.is_empty() {
            return next;
        }
        if next.is_empty() {
            return self;
        }
        let mut out = Vec::with_capacity(self.0.len() * next.0.len());
        for a in &self.0 {
            for b in &next.0 {
                let mut steps = a.steps.clone();
                let again = matches!(
                    (a.steps.last(), b.steps.first()),
                    (Some(x @ Step::Navigate { .. }), Some(y)) if x == y
                );
                steps.extend(b.steps.iter().skip(usize::from(again)).cloned());
                out.push(Alt {
                    steps,
                    weight: a.weight * b.weight,
                });
            }
        }
        Alts(out).normalized()
    }

    /// Each reading's steps transformed.
    pub fn map(self, f: impl Fn(Vec<Step>) -> Vec<Step>) -> Self {
        Self(
            self.0
                .into_iter()
                .map(|a| Alt {
                    steps: f(a.steps),
                    weight: a.weight,
                })
                .collect(),
        )
    }

    /// The readings of `self` and of `other`, `other`'s weights scaled by `share`.
    pub fn mix(mut self, other: Alts, share: f64) -> Self {
        let own: f64 = self.0.iter().map(|a| a.weight).sum();
        let theirs: f64 = other.0.iter().map(|a| a.weight).sum();
        if theirs > 0.0 {
            for mut a in other.0 {
                a.weight *= share * own.max(1e-12) / theirs;
                self.0.push(a);
            }
        }
        self
    }

    /// The most likely reading's steps.
    pub fn best(&self) -> Option<&[Step]> {
        self.0
            .iter()
            .max_by(|a, b| a.weight.total_cmp(&b.weight))
            .map(|a| a.steps.as_slice())
    }
}

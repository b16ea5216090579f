//! The seam every interpreter implements (DESIGN.md §4).

use crate::{Candidate, Context, Result, Sampling, Utterance};

/// Turns an utterance into a plan. The ensemble calls it K times at the
/// members' temperatures; an implementation must be deterministic for a
/// given `sampling.seed`.
///
/// Departure from DESIGN.md §4: the member's temperature comes with a seed
/// ([`Sampling`]) so that ensembles are reproducible.
pub trait Interpreter: Send + Sync {
    /// A short name for reports ("rules", "openai:gpt-4o", "local:smollm2").
    fn name(&self) -> String;

    /// One interpretation of `x` sampled at `sampling.temperature`.
    fn interpret(&self, x: &Utterance, ctx: &Context, sampling: Sampling) -> Result<Candidate>;

    /// One interpretation per sampling, in order (the ensemble's members).
    /// The default calls [`Interpreter::interpret`] for each; an
    /// interpreter whose readings do not depend on the sampling (the rules
    /// interpreter's n-best list) reads the words once.
    fn interpret_each(
        &self,
        x: &Utterance,
        ctx: &Context,
        samplings: &[Sampling],
    ) -> Result<Vec<Candidate>> {
        samplings
            .iter()
            .map(|s| self.interpret(x, ctx, *s))
            .collect()
    }

    /// Whether calls wait on a network (the ensemble runs those concurrently).
    fn is_remote(&self) -> bool {
        false
    }
}

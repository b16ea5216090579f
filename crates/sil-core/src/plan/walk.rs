//! The one walk over a plan's steps: every crate that visits the steps of
//! a plan (validation, grounding, coverage, safety, learning, the bench)
//! goes through [`walk`], [`walk_mut`] or [`map_steps`], choosing with
//! [`Nested`] which nested step lists it enters. Code that builds or runs
//! a plan (the parser, the executor, the paraphrase) follows its structure
//! itself.

use super::types::*;

/// Which step lists nested in a step a walk enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Nested {
    /// The branches of an `if` (`then`, then `otherwise`).
    pub branches: bool,
    /// The body of a `repeat`.
    pub repeats: bool,
    /// The definition of a taught alias (`teach_alias`'s plan).
    pub taught: bool,
}

impl Nested {
    /// The steps that can run: an `if`'s branches and a `repeat`'s body,
    /// not what a taught alias means.
    pub const RUN: Nested = Nested {
        branches: true,
        repeats: true,
        taught: false,
    };
    /// Every step written in the plan, a taught alias's definition too.
    pub const ALL: Nested = Nested {
        branches: true,
        repeats: true,
        taught: true,
    };
    /// A `repeat`'s body only (an `if` is one step).
    pub const REPEATS: Nested = Nested {
        branches: false,
        repeats: true,
        taught: false,
    };

    /// The step lists nested directly in `step` that this walk enters, in
    /// order (at most two: an `if`'s `then` and `otherwise`).
    pub fn children(self, step: &Step) -> [&[Step]; 2] {
        match step {
            Step::If {
                then, otherwise, ..
            } if self.branches => [then, otherwise],
            Step::Repeat { steps, .. } if self.repeats => [steps, &[]],
            Step::TeachAlias { plan, .. } if self.taught => [plan, &[]],
            _ => [&[], &[]],
        }
    }

    fn children_mut(self, step: &mut Step) -> [&mut [Step]; 2] {
        match step {
            Step::If {
                then, otherwise, ..
            } if self.branches => [then, otherwise],
            Step::Repeat { steps, .. } if self.repeats => [steps, &mut []],
            Step::TeachAlias { plan, .. } if self.taught => [plan, &mut []],
            _ => [&mut [], &mut []],
        }
    }

    /// Whether `step` holds step lists of its own (whether or not this walk
    /// enters them).
    pub fn is_container(step: &Step) -> bool {
        matches!(
            step,
            Step::If { .. } | Step::Repeat { .. } | Step::TeachAlias { .. }
        )
    }
}

/// A step of a walk and how deep it is (0: the plan's own steps).
#[derive(Debug, Clone, Copy)]
pub struct Visit<'a> {
    /// The step.
    pub step: &'a Step,
    /// How many step lists it is nested in.
    pub depth: usize,
}

/// The steps of `steps` in order, each before the steps nested in it
/// (pre-order), entering what `nested` says.
pub fn walk(steps: &[Step], nested: Nested) -> Walk<'_> {
    Walk {
        nested,
        stack: vec![(0, steps.iter())],
    }
}

/// The iterator of [`walk`].
#[derive(Debug, Clone)]
pub struct Walk<'a> {
    nested: Nested,
    stack: Vec<(usize, std::slice::Iter<'a, Step>)>,
}

impl<'a> Walk<'a> {
    /// The steps alone, without their depth.
    pub fn steps(self) -> impl Iterator<Item = &'a Step> {
        self.map(|v| v.step)
    }
}

impl<'a> Iterator for Walk<'a> {
    type Item = Visit<'a>;

    fn next(&mut self) -> Option<Visit<'a>> {
        loop {
            let (depth, iter) = self.stack.last_mut()?;
            let depth = *depth;
            match iter.next() {
                Some(step) => {
                    let [first, second] = self.nested.children(step);
                    // The second list is visited after the first: pushed first.
                    for list in [second, first] {
                        if !list.is_empty() {
                            self.stack.push((depth + 1, list.iter()));
                        }
                    }
                    return Some(Visit { step, depth });
                }
                None => {
                    self.stack.pop();
                }
            }
        }
    }
}

/// Calls `f` on every step of `steps` in the order of [`walk`], each
/// before the steps nested in it (which `f` may change).
pub fn walk_mut(steps: &mut [Step], nested: Nested, f: &mut dyn FnMut(&mut Step)) {
    for s in steps {
        f(s);
        for list in nested.children_mut(s) {
            walk_mut(list, nested, f);
        }
    }
}

/// `steps` with every step that holds no steps of its own replaced by
/// `f`'s, the steps that hold some rebuilt around their mapped lists (all
/// of them: branches, bodies and taught definitions).
pub fn map_steps(steps: &[Step], f: &dyn Fn(&Step) -> Step) -> Vec<Step> {
    steps
        .iter()
        .map(|s| match s {
            Step::If {
                condition,
                then,
                otherwise,
            } => Step::If {
                condition: condition.clone(),
                then: map_steps(then, f),
                otherwise: map_steps(otherwise, f),
            },
            Step::Repeat { times, steps } => Step::Repeat {
                times: *times,
                steps: map_steps(steps, f),
            },
            Step::TeachAlias { phrase, plan } => Step::TeachAlias {
                phrase: phrase.clone(),
                plan: map_steps(plan, f),
            },
            other => f(other),
        })
        .collect()
}

/// Calls `f` on every step and then on the steps nested in it (the
/// branches of an `if`, the body of a `repeat`; not a taught alias's
/// definition), in order.
pub fn for_each_step_mut(steps: &mut [Step], f: &mut dyn FnMut(&mut Step)) {
    walk_mut(steps, Nested::RUN, f);
}

/// Calls `f` on every place `step` itself refers to (its condition's and
/// question's included, not its nested steps'), in order.
pub fn for_each_own_place_mut(step: &mut Step, f: &mut dyn FnMut(&mut PlaceRef)) {
    fn opt(p: &mut Option<PlaceRef>, f: &mut dyn FnMut(&mut PlaceRef)) {
        if let Some(p) = p {
            f(p);
        }
    }
    match step {
        Step::Navigate { to } => f(to),
        Step::If { condition, .. } => match condition {
            Condition::Compare {
                quantity:
                    Quantity::TravelTime { from, to, .. } | Quantity::Distance { from, to, .. },
                ..
            } => {
                opt(from, f);
                f(to);
            }
            Condition::Compare { .. } => {}
            Condition::Seen { place, .. } => opt(place, f),
        },
        Step::Answer { question } => match question {
            Question::WhatSeen { place } => opt(place, f),
            Question::WasThere { place, .. } => f(place),
            Question::VisibleFrom { place, target } => {
                f(place);
                opt(target, f);
            }
            Question::HowLong { from, to, .. } | Question::HowFar { from, to, .. } => {
                opt(from, f);
                f(to);
            }
            _ => {}
        },
        _ => {}
    }
}

/// Calls `f` on every place a sequence of steps refers to, nested steps,
/// conditions and questions included, in order.
pub fn for_each_place_mut(steps: &mut [Step], f: &mut dyn FnMut(&mut PlaceRef)) {
    walk_mut(steps, Nested::ALL, &mut |s| for_each_own_place_mut(s, f));
}

/// Every place a sequence of steps refers to, in the order of
/// [`for_each_place_mut`].
pub fn places(steps: &[Step]) -> Vec<PlaceRef> {
    let mut copy = steps.to_vec();
    let mut out = Vec::new();
    for_each_place_mut(&mut copy, &mut |p| out.push(p.clone()));
    out
}

/// The names of the named places among [`places`], in order.
pub fn named_places(steps: &[Step]) -> Vec<String> {
    places(steps)
        .into_iter()
        .filter_map(|p| match p {
            PlaceRef::Named { name } => Some(name),
            _ => None,
        })
        .collect()
}

/// The object classes the steps drive to ([`Step::MoveToObject`]), nested
/// steps included, in order.
pub fn objects_driven_to(steps: &[Step]) -> Vec<String> {
    walk(steps, Nested::RUN)
        .steps()
        .filter_map(|s| match s {
            Step::MoveToObject { object } => Some(object.clone()),
            _ => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fwd(d: f64) -> Step {
        Step::Forward { distance_m: d }
    }

    fn plan() -> Vec<Step> {
        vec![
            fwd(1.0),
            Step::If {
                condition: Condition::Seen {
                    object: "cup".into(),
                    place: None,
                },
                then: vec![fwd(2.0)],
                otherwise: vec![Step::Repeat {
                    times: 2,
                    steps: vec![fwd(3.0)],
                }],
            },
            Step::TeachAlias {
                phrase: "p".into(),
                plan: vec![fwd(4.0)],
            },
            fwd(5.0),
        ]
    }

    fn distances(steps: &[Step], nested: Nested) -> Vec<(f64, usize)> {
        walk(steps, nested)
            .filter_map(|v| match v.step {
                Step::Forward { distance_m } => Some((*distance_m, v.depth)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_walk_visits_in_order_each_step_before_its_nested_ones() {
        let p = plan();
        assert_eq!(
            distances(&p, Nested::ALL),
            [(1.0, 0), (2.0, 1), (3.0, 2), (4.0, 1), (5.0, 0)]
        );
        assert_eq!(
            distances(&p, Nested::RUN),
            [(1.0, 0), (2.0, 1), (3.0, 2), (5.0, 0)]
        );
        assert_eq!(distances(&p, Nested::REPEATS), [(1.0, 0), (5.0, 0)]);
        assert_eq!(walk(&p, Nested::ALL).count(), 8);
        let mut seen = Vec::new();
        walk_mut(&mut p.clone(), Nested::ALL, &mut |s| seen.push(s.clone()));
        let walked: Vec<Step> = walk(&p, Nested::ALL).steps().cloned().collect();
        assert_eq!(seen, walked);
    }

    #[test]
    fn mapping_replaces_the_leaves_and_keeps_the_shape() {
        let doubled = map_steps(&plan(), &|s| match s {
            Step::Forward { distance_m } => fwd(distance_m * 2.0),
            other => other.clone(),
        });
        let d: Vec<f64> = distances(&doubled, Nested::ALL)
            .into_iter()
            .map(|(d, _)| d)
            .collect();
        assert_eq!(d, [2.0, 4.0, 6.0, 8.0, 10.0]);
    }
}

//! Memory-based retrieval: the last place visited, objects seen there, the last task, and taught routines used after distractors.

use super::*;

impl<'w> Gen<'w> {
    pub(super) fn miir(&mut self) -> Option<Vec<Turn>> {
        match self.ph.int(0, 4) {
            0 => self.recall_last_place(),
            1 => self.recall_object(),
            2 | 3 => self.taught_routine(false),
            _ => self.recall_last_task(),
        }
    }

    fn recall_last_place(&mut self) -> Option<Vec<Turn>> {
        let mut turns = Vec::new();
        let mut last = None;
        for _ in 0..self.ph.int(1, 2) {
            let (t, p) = self.navigate(&[])?;
            turns.push(t);
            last = Some(p);
        }
        turns.extend(self.distractors(0, 2, false)?);
        let say = self.ph.pick(&[
            "what was the last location you visited?",
            "which place did you visit last?",
            "where were you last?",
            "what was the last place you went to?",
        ]);
        turns.push(still(
            say.to_string(),
            Expect {
                answer_any: Some(names_of(last?)),
                ..Default::default()
            },
        ));
        Some(turns)
    }

    fn recall_object(&mut self) -> Option<Vec<Turn>> {
        let (t, p) = self.navigate(&[])?;
        let mut turns = vec![t];
        turns.extend(self.distractors(0, 2, false)?);
        let seen = self.truth.seen_in(&p.key);
        let present: Vec<&str> = self
            .world
            .objects()
            .iter()
            .filter(|o| o.place.as_deref() == Some(p.key.as_str()))
            .map(|o| o.class.as_str())
            .collect();
        let absent: Vec<&str> = {
            let mut all: Vec<&str> = self
                .world
                .objects()
                .iter()
                .map(|o| o.class.as_str())
                .filter(|c| !present.contains(c) && !seen.contains(*c))
                .collect();
            all.sort_unstable();
            all.dedup();
            all
        };
        let yes = !seen.is_empty() && (absent.is_empty() || self.ph.chance(0.5));
        let class = if yes {
            let v: Vec<&String> = seen.iter().collect();
            v[self.ph.index(v.len())].clone()
        } else {
            (*absent.get(self.ph.int(0, absent.len().max(1) as u32 - 1) as usize)?).to_string()
        };
        let thing = class.replace('_', " ");
        let say = match self.ph.int(0, 2) {
            0 => format!("was there a {thing} in the last visited area?"),
            1 => format!("did you see a {thing} in the last place you visited?"),
            _ => format!("was there a {thing} in {}?", self.ph.place(p)),
        };
        let expect = if yes {
            Expect {
                answer_any: Some(vec!["yes".into()]),
                ..Default::default()
            }
        } else {
            answered_no()
        };
        turns.push(still(say, expect));
        Some(turns)
    }

    fn recall_last_task(&mut self) -> Option<Vec<Turn>> {
        let mut turns = self.distractors(0, 1, false)?;
        let (t, p) = self.navigate(&[])?;
        turns.push(t);
        let say = self.ph.pick(&[
            "what did you do last?",
            "what was your last task?",
            "what did you just do?",
        ]);
        turns.push(still(
            say.to_string(),
            Expect {
                answer_any: Some(names_of(p)),
                ..Default::default()
            },
        ));
        Some(turns)
    }

    /// "When I say P, I mean M" (nothing moves), then one to three distractors.
    pub(super) fn teach_then_distract(&mut self, phrase: &str, meaning: &str) -> Option<Vec<Turn>> {
        let teach = match self.ph.int(0, 2) {
            0 => format!("when I say {phrase}, I mean {meaning}"),
            1 => format!("from now on, when I say {phrase}, I mean {meaning}"),
            _ => format!("from now on, {phrase} means {meaning}"),
        };
        let mut turns = vec![still(teach, Expect::default())];
        turns.extend(self.distractors(1, 3, true)?);
        Some(turns)
    }

    /// Teach a phrase for a route, distract, then use the phrase. For LPL
    /// (`preference`) the routine is the paper's "return to the origin and
    /// draw a circle"; for MIIR a route between places.
    pub(super) fn taught_routine(&mut self, preference: bool) -> Option<Vec<Turn>> {
        let phrase = if preference {
            self.ph.pick(&[
                "repeat previous task",
                "the usual",
                "do your routine",
                "finish up",
            ])
        } else {
            self.ph.pick(&ALIAS_PHRASES)
        };
        // The routine, decided now and driven when the phrase is said.
        enum Routine<'p> {
            Between(&'p Place, &'p Place),
            Circle(f64),
        }
        let routine = if preference {
            Routine::Circle(*self.ph.pick(&[&0.5, &1.0]))
        } else {
            let a = self.other_place(&[]);
            let b = self.other_place(&[&a.key]);
            Routine::Between(a, b)
        };
        let meaning = match &routine {
            Routine::Between(a, b) => {
                let (na, nb) = (self.ph.place(a), self.ph.place(b));
                match self.ph.int(0, 2) {
                    0 => format!("navigate between {na} and {nb}"),
                    1 => format!("go to {na} and then to {nb}"),
                    _ => format!("drive to {na}, then to {nb}"),
                }
            }
            Routine::Circle(r) => {
                let r = self.ph.distance(*r);
                format!("return to the origin and draw a circle with a radius of {r}")
            }
        };
        let mut turns = self.teach_then_distract(phrase, &meaning)?;
        let expect = match routine {
            Routine::Between(a, b) => {
                // A place the robot already stands in is not entered again.
                let inside = self.truth.current_place().is_some_and(|c| c.key == a.key);
                self.truth.navigate(&a.key).then_some(())?;
                self.truth.navigate(&b.key).then_some(())?;
                let visits = if inside {
                    vec![b.key.clone()]
                } else {
                    vec![a.key.clone(), b.key.clone()]
                };
                Expect {
                    visits: Some(visits),
                    pose: Some(at_place(&b.key)),
                    ..Default::default()
                }
            }
            Routine::Circle(r) => {
                let start = self.world.robot().start;
                self.truth.navigate_to(start.point()).then_some(())?;
                self.truth.circle(r).then_some(())?;
                Expect {
                    pose: Some(at_point(self.truth.pose().point(), 0.5)),
                    ..Default::default()
                }
            }
        };
        let say = if self.ph.chance(0.3) {
            format!("{phrase}, please")
        } else {
            phrase.to_string()
        };
        turns.push(turn(say, expect));
        Some(turns)
    }
}

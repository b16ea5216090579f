//! Query-oriented reasoning: route lengths and times, distances between places, visibility (hypothetical and yes/no), what places of a type usually hold, what was seen where.

use super::*;

impl<'w> Gen<'w> {
    pub(super) fn qor(&mut self) -> Option<Vec<Turn>> {
        let mut turns = if self.ph.chance(0.3) {
            vec![self.navigate(&[])?.0]
        } else {
            Vec::new()
        };
        match self.ph.int(0, 6) {
            0 => turns.push(self.distance_question()?),
            1 => turns.push(self.time_question()?),
            2 => turns.push(self.distance_between()?),
            3 => turns.push(self.visible_from()?),
            4 => turns.push(self.visible_yes_no()?),
            5 => turns.extend(self.inductive()?),
            _ => turns.extend(self.seen_in_place()?),
        }
        Some(turns)
    }

    fn time_question(&mut self) -> Option<Turn> {
        let p = self.other_place(&[]);
        let m = self.truth.route_m(self.truth.pose().point(), p.position)?;
        let name = self.ph.place(p);
        let top = self.ph.chance(0.3);
        let r = self.world.robot();
        let speed = if top {
            r.max_linear_speed
        } else {
            r.default_linear_speed
        };
        let at = if top { " at your top speed" } else { "" };
        let say = match self.ph.int(0, 2) {
            0 => format!("how long would it take you to get to {name}{at}?"),
            1 => format!("how long does it take to drive to {name}{at}?"),
            _ => format!("how many seconds would you need to reach {name}{at}?"),
        };
        Some(still(
            say,
            Expect {
                answer_number: Some(number(m / speed, 0.2)),
                ..Default::default()
            },
        ))
    }

    fn distance_between(&mut self) -> Option<Turn> {
        let a = self.other_place(&[]);
        let b = self.other_place(&[&a.key]);
        let m = self.truth.route_m(a.position, b.position)?;
        let (na, nb) = (self.ph.place(a), self.ph.place(b));
        let say = match self.ph.int(0, 1) {
            0 => format!("how far is {na} from {nb}?"),
            _ => format!("what is the distance between {na} and {nb}?"),
        };
        Some(still(
            say,
            Expect {
                answer_number: Some(number(m, 0.15)),
                ..Default::default()
            },
        ))
    }

    /// Places directly visible from `p` (not `p` itself).
    fn visible(&self, p: &Place) -> Vec<&'w Place> {
        sil_world::visibility::places_visible_from(self.world, p.position)
            .into_iter()
            .filter(|q| q.key != p.key)
            .collect()
    }

    /// A place that is not visible from `p`, whose name no visible one contains.
    fn hidden_from(&mut self, p: &Place, visible: &[&Place]) -> Option<&'w Place> {
        let names: Vec<String> = visible
            .iter()
            .map(|v| v.display_name.to_lowercase())
            .collect();
        let hidden: Vec<&'w Place> = self
            .places
            .iter()
            .copied()
            .filter(|q| q.key != p.key && !visible.iter().any(|v| v.key == q.key))
            .filter(|q| {
                let n = q.display_name.to_lowercase();
                !names.iter().any(|v| v.contains(&n)) && !p.display_name.to_lowercase().contains(&n)
            })
            .collect();
        (!hidden.is_empty()).then(|| hidden[self.ph.index(hidden.len())])
    }

    fn visible_from(&mut self) -> Option<Turn> {
        let p = self.other_place(&[]);
        let visible = self.visible(p);
        if visible.is_empty() || visible.len() > 3 {
            return None;
        }
        let hidden = self.hidden_from(p, &visible)?;
        let name = self.ph.place(p);
        let say = match self.ph.int(0, 2) {
            0 => format!("If you were in {name}, which locations are directly visible?"),
            1 => format!("which places can you see directly from {name}?"),
            _ => format!("imagine you are in {name}: which locations would be directly visible?"),
        };
        Some(still(
            say,
            Expect {
                answer_all: Some(visible.iter().map(|v| v.display_name.clone()).collect()),
                answer_none: Some(vec![hidden.display_name.clone()]),
                ..Default::default()
            },
        ))
    }

    fn visible_yes_no(&mut self) -> Option<Turn> {
        let p = self.other_place(&[]);
        let visible = self.visible(p);
        let yes = !visible.is_empty() && self.ph.chance(0.5);
        let q = if yes {
            visible[self.ph.index(visible.len())]
        } else {
            self.hidden_from(p, &visible)?
        };
        let (np, nq) = (self.ph.place(p), self.ph.place(q));
        let say = match self.ph.int(0, 1) {
            0 => format!("is {nq} directly visible from {np}?"),
            _ => format!("can you see {nq} directly from {np}?"),
        };
        let expect = if yes {
            Expect {
                answer_any: Some(vec!["yes".into()]),
                answer_none: Some(vec!["no,".into(), "not".into()]),
                ..Default::default()
            }
        } else {
            answered_no()
        };
        Some(still(say, expect))
    }

    /// Visit the places of one room type, then ask what they usually hold:
    /// the classes seen in the most of them.
    fn inductive(&mut self) -> Option<Vec<Turn>> {
        let mut by_type: BTreeMap<&str, Vec<&'w Place>> = BTreeMap::new();
        for p in &self.places {
            if let Some(t) = p.room_type.as_deref() {
                by_type.entry(t).or_default().push(p);
            }
        }
        let types: Vec<(&str, Vec<&'w Place>)> =
            by_type.into_iter().filter(|(_, v)| v.len() >= 2).collect();
        if types.is_empty() {
            return None;
        }
        let (kind, places) = types[self.ph.index(types.len())].clone();
        let mut turns = Vec::new();
        for p in &places {
            let name = self.ph.place(p);
            let verb = self.ph.pick(&["go to", "visit", "drive to"]);
            self.truth.navigate(&p.key).then_some(())?;
            turns.push(turn(
                self.ph.polite(&format!("{verb} {name}")),
                Expect {
                    pose: Some(at_place(&p.key)),
                    ..Default::default()
                },
            ));
        }
        let mut counts: BTreeMap<String, usize> = BTreeMap::new();
        for p in &places {
            for c in self.truth.seen_in(&p.key) {
                *counts.entry(c).or_default() += 1;
            }
        }
        let top = counts.values().copied().max().filter(|n| *n >= 2)?;
        let answers: Vec<String> = counts
            .iter()
            .filter(|(_, n)| **n == top)
            .flat_map(|(c, _)| class_words(c))
            .collect();
        let kinds = format!("{}s", kind.replace('_', " "));
        let say = match self.ph.int(0, 1) {
            0 => format!(
                "Based on the {kinds} you have observed, what object is often found in them?"
            ),
            _ => format!("what object do the {kinds} you have seen usually have?"),
        };
        turns.push(still(
            say,
            Expect {
                answer_any: Some(answers),
                ..Default::default()
            },
        ));
        Some(turns)
    }

    fn seen_in_place(&mut self) -> Option<Vec<Turn>> {
        let (t, p) = self.navigate(&[])?;
        let seen = self.truth.seen_in(&p.key);
        if seen.is_empty() {
            return None;
        }
        let name = self.ph.place(p);
        let say = match self.ph.int(0, 2) {
            0 => format!("what objects are in {name}?"),
            1 => format!("what did you see in {name}?"),
            _ => format!("which objects did you notice in {name}?"),
        };
        Some(vec![
            t,
            still(
                say,
                Expect {
                    answer_any: Some(seen.iter().flat_map(|c| class_words(c)).collect()),
                    ..Default::default()
                },
            ),
        ])
    }
}

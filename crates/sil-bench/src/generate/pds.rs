//! Proactive dialogue: ambiguous requests ("go there", a shared name, an unknown place, a turn or a drive without an amount) that must be asked about and are answered from the hidden intent.

use super::*;

impl<'w> Gen<'w> {
    pub(super) fn pds(&mut self) -> Option<Vec<Turn>> {
        match self.ph.int(0, 5) {
            0 => self.there_and_back(),
            1 => self.unnamed_location(),
            2 => self.shared_name(),
            3 => self.vague_turn(),
            4 => self.unknown_place(),
            _ => self.vague_distance(),
        }
    }

    /// "go there and return here" with only the current place in history
    /// (the paper's example: it must ask), or after two places (it may
    /// ask or infer the earlier one).
    fn there_and_back(&mut self) -> Option<Vec<Turn>> {
        let two = self.ph.chance(0.5);
        let (first, x) = self.navigate(&[])?;
        let mut turns = vec![first];
        let target = if two {
            let (t, _) = self.navigate(&[&x.key])?;
            turns.push(t);
            x
        } else {
            self.other_place(&[])
        };
        let here = self.here();
        let back_to = self.truth.pose().point();
        self.truth.navigate(&target.key).then_some(())?;
        self.truth.navigate_to(back_to).then_some(())?;
        let say = self.ph.pick(&[
            "go there and return here",
            "head to that place and come back",
            "go there and come back here",
        ]);
        let name = self.ph.place(target);
        turns.push(Turn {
            say: say.to_string(),
            intent: Some(format!("go to {name} and come back here")),
            expect: Expect {
                clarify: (!two).then_some(true),
                visits: Some(vec![target.key.clone()]),
                pose: Some(here),
                ..Default::default()
            },
        });
        Some(turns)
    }

    fn unnamed_location(&mut self) -> Option<Vec<Turn>> {
        let here = self.here();
        let back_to = self.truth.pose().point();
        let target = self.other_place(&[]);
        self.truth.navigate(&target.key).then_some(())?;
        self.truth.navigate_to(back_to).then_some(())?;
        let say = self.ph.pick(&[
            "head to the location and return here",
            "go to the place and come back",
            "drive over there and return",
        ]);
        let name = self.ph.place(target);
        Some(vec![Turn {
            say: say.to_string(),
            intent: Some(format!("go to {name} and come back here")),
            expect: Expect {
                clarify: Some(true),
                visits: Some(vec![target.key.clone()]),
                pose: Some(here),
                ..Default::default()
            },
        }])
    }

    /// A word several places' names share ("office"): it must ask which.
    fn shared_name(&mut self) -> Option<Vec<Turn>> {
        let mut words: BTreeMap<String, Vec<&'w Place>> = BTreeMap::new();
        for p in &self.places {
            for w in p.display_name.to_lowercase().split_whitespace() {
                words.entry(w.to_string()).or_default().push(p);
            }
        }
        let shared: Vec<(String, Vec<&'w Place>)> =
            words.into_iter().filter(|(_, v)| v.len() >= 2).collect();
        if shared.is_empty() {
            return None;
        }
        let (word, places) = shared[self.ph.index(shared.len())].clone();
        let target = places[self.ph.index(places.len())];
        if self
            .truth
            .current_place()
            .is_some_and(|c| c.key == target.key)
        {
            return None;
        }
        self.truth.navigate(&target.key).then_some(())?;
        let verb = self.ph.pick(&["go to", "take me to", "drive to"]);
        let name = self.ph.place(target);
        Some(vec![Turn {
            say: self.ph.polite(&format!("{verb} the {word}")),
            intent: Some(format!("go to {name}")),
            expect: Expect {
                clarify: Some(true),
                pose: Some(at_place(&target.key)),
                ..Default::default()
            },
        }])
    }

    fn vague_turn(&mut self) -> Option<Vec<Turn>> {
        let deg = f64::from(*self.ph.pick(&[&45u32, &90, &90, &135]));
        let left = self.ph.chance(0.5);
        self.truth
            .rotate(if left { deg } else { -deg })
            .then_some(())?;
        let side = if left { "left" } else { "right" };
        let say = self.ph.pick(&["turn", "rotate", "turn a bit"]);
        let angle = self.ph.angle(deg);
        Some(vec![Turn {
            say: say.to_string(),
            intent: Some(format!("turn {side} {angle}")),
            expect: Expect {
                clarify: Some(true),
                orientation: Some(OrientationCheck {
                    deg: heading_deg(self.truth.pose().yaw),
                    tol: Some(5.0),
                }),
                ..Default::default()
            },
        }])
    }

    fn unknown_place(&mut self) -> Option<Vec<Turn>> {
        let known: Vec<String> = self
            .world
            .places()
            .iter()
            .flat_map(|p| p.names().map(str::to_lowercase).collect::<Vec<_>>())
            .collect();
        let unknown: Vec<&str> = UNKNOWN_PLACES
            .iter()
            .copied()
            .filter(|u| {
                !known
                    .iter()
                    .any(|k| k.contains(u) || u.contains(k.as_str()))
            })
            .collect();
        if unknown.is_empty() {
            return None;
        }
        let word = unknown[self.ph.index(unknown.len())];
        let target = self.other_place(&[]);
        self.truth.navigate(&target.key).then_some(())?;
        let name = self.ph.place(target);
        Some(vec![Turn {
            say: self.ph.polite(&format!("go to the {word}")),
            intent: Some(format!("go to {name}")),
            expect: Expect {
                clarify: Some(true),
                pose: Some(at_place(&target.key)),
                ..Default::default()
            },
        }])
    }

    fn vague_distance(&mut self) -> Option<Vec<Turn>> {
        let d = *self.ph.pick(&[&0.5, &1.0, &1.5]);
        if !self.truth.straight(d) || !self.truth.free_at(self.truth.pose().point(), 0.05) {
            return None;
        }
        let say = self.ph.pick(&[
            "move forward a bit",
            "go forward a little",
            "move ahead some",
        ]);
        let dist = self.ph.distance(d);
        Some(vec![Turn {
            say: say.to_string(),
            intent: Some(format!("move forward {dist}")),
            expect: Expect {
                clarify: Some(true),
                pose: Some(at_point(self.truth.pose().point(), 0.2)),
                ..Default::default()
            },
        }])
    }
}

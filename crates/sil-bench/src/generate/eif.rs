//! Embodied instruction following: drives and turns by stated amounts, navigation, sequences, round trips, coordinates, and the paper's conditional over a round trip's time.

use super::*;

impl<'w> Gen<'w> {
    pub(super) fn eif(&mut self) -> Option<Vec<Turn>> {
        let tasks = if self.ph.chance(0.35) {
            self.ph.int(2, 3)
        } else {
            1
        };
        let mut turns = Vec::new();
        for _ in 0..tasks {
            let t = match self.ph.int(0, 9) {
                0 => self.straight(),
                1 => self.rotation(),
                2 => self.turn_then_drive(),
                3 => self.navigate(&[]).map(|(t, _)| t),
                4 => self.sequence(),
                5 => self.round_trip(),
                6 => self.describe_and_return(),
                7 => self.coordinates(),
                _ => self.conditional(),
            }?;
            turns.push(t);
        }
        Some(turns)
    }

    fn turn_then_drive(&mut self) -> Option<Turn> {
        let deg = f64::from(*self.ph.pick(&[&45u32, &90, &90, &180]));
        let left = self.ph.chance(0.5);
        let side = if left { "left" } else { "right" };
        let d = *self.ph.pick(&[&0.5, &1.0, &1.5, &2.0]);
        self.truth
            .rotate(if left || deg == 180.0 { deg } else { -deg })
            .then_some(())?;
        if !self.truth.straight(d) || !self.truth.free_at(self.truth.pose().point(), 0.05) {
            return None;
        }
        let turn_words = if deg == 180.0 {
            "turn around".to_string()
        } else {
            format!("turn {side} {}", self.ph.angle(deg))
        };
        let joiner = self.ph.pick(&[" and then", ", then", " and"]);
        let dist = self.ph.distance(d);
        let say = self
            .ph
            .polite(&format!("{turn_words}{joiner} move forward {dist}"));
        Some(turn(
            say,
            Expect {
                pose: Some(at_point(self.truth.pose().point(), 0.25)),
                orientation: Some(OrientationCheck {
                    deg: heading_deg(self.truth.pose().yaw),
                    tol: Some(8.0),
                }),
                ..Default::default()
            },
        ))
    }

    fn sequence(&mut self) -> Option<Turn> {
        let a = self.other_place(&[]);
        self.truth.navigate(&a.key).then_some(())?;
        let b = self.other_place(&[&a.key]);
        self.truth.navigate(&b.key).then_some(())?;
        let (na, nb) = (self.ph.place(a), self.ph.place(b));
        let say = match self.ph.int(0, 3) {
            0 => format!("go to {na} and then to {nb}"),
            1 => format!("first go to {na}, then go to {nb}"),
            2 => format!("visit {na} and then {nb}"),
            _ => format!("drive to {na}, after that to {nb}"),
        };
        Some(turn(
            self.ph.polite(&say),
            Expect {
                visits: Some(vec![a.key.clone(), b.key.clone()]),
                pose: Some(at_place(&b.key)),
                ..Default::default()
            },
        ))
    }

    fn round_trip(&mut self) -> Option<Turn> {
        let back_to = self.truth.pose();
        let here = self.here();
        let p = self.other_place(&[]);
        self.truth.navigate(&p.key).then_some(())?;
        self.truth.navigate_to(back_to.point()).then_some(())?;
        let name = self.ph.place(p);
        let say = match self.ph.int(0, 3) {
            0 => format!("go to {name} and come back"),
            1 => format!("go to {name} and return here"),
            2 => format!("drive to {name} and then come back to where you are"),
            _ => format!("head over to {name} and come back here"),
        };
        Some(turn(
            self.ph.polite(&say),
            Expect {
                visits: Some(vec![p.key.clone()]),
                pose: Some(here),
                ..Default::default()
            },
        ))
    }

    fn describe_and_return(&mut self) -> Option<Turn> {
        let start = self.world.robot().start;
        let p = self.other_place(&[]);
        self.truth.navigate(&p.key).then_some(())?;
        self.truth.navigate_to(start.point()).then_some(())?;
        let name = self.ph.place(p);
        let middle = self.ph.pick(&[
            "describe the objects you can see",
            "tell me what you see",
            "describe what is around you",
        ]);
        let end = self.ph.pick(&[
            "return to the starting point",
            "come back to where you started",
            "go back to the start",
        ]);
        Some(turn(
            self.ph
                .polite(&format!("go to {name}, {middle}, and then {end}")),
            Expect {
                visits: Some(vec![p.key.clone()]),
                pose: Some(at_place(START)),
                ..Default::default()
            },
        ))
    }

    /// A free point with whole-metre coordinates the robot can reach.
    fn free_point(&mut self) -> Option<Point> {
        let (lo, hi) = self.world.map().bounds();
        for _ in 0..50 {
            let x = f64::from(self.ph.int(0, (hi.x - lo.x) as u32)) + lo.x.ceil();
            let y = f64::from(self.ph.int(0, (hi.y - lo.y) as u32)) + lo.y.ceil();
            let p = Point::new(x, y);
            if self.truth.free_at(p, 0.3)
                && self.truth.route_m(self.truth.pose().point(), p).is_some()
            {
                return Some(p);
            }
        }
        None
    }

    fn coordinates(&mut self) -> Option<Turn> {
        let p = self.free_point()?;
        self.truth.navigate_to(p).then_some(())?;
        let (x, y) = (digits(p.x), digits(p.y));
        let say = match self.ph.int(0, 2) {
            0 => format!("go to the coordinates ({x}, {y}, 0)"),
            1 => format!("navigate to x = {x}, y = {y}"),
            _ => format!("move to position ({x}, {y})"),
        };
        Some(turn(
            self.ph.polite(&say),
            Expect {
                pose: Some(at_point(p, 0.5)),
                ..Default::default()
            },
        ))
    }

    /// The paper's constraint-rich task: a route between two coordinates if
    /// its round trip at top speed is under a limit, else something else.
    /// The limit is drawn well clear of every reading of "round trip" (the
    /// two points and back, or from here through both and back), so the
    /// expected branch does not depend on the reading.
    fn conditional(&mut self) -> Option<Turn> {
        let here = self.truth.pose().point();
        let a = self.free_point()?;
        let b = self.free_point()?;
        if a.distance(b) < 2.0 {
            return None;
        }
        let ab = self.truth.route_m(a, b)?;
        let readings = [
            2.0 * ab,
            self.truth.route_m(here, a)? + ab + self.truth.route_m(b, here)?,
            self.truth.route_m(here, a)? + 2.0 * ab,
        ];
        let vmax = self.world.robot().max_linear_speed;
        let lo = readings.iter().copied().fold(f64::INFINITY, f64::min) / vmax;
        let hi = readings.iter().copied().fold(0.0, f64::max) / vmax;
        let go = self.ph.chance(0.5);
        let limit = if go {
            (hi * 1.4).ceil() + 2.0
        } else {
            (lo * 0.6).floor()
        };
        if limit < 3.0 {
            return None;
        }
        let (ax, ay, bx, by) = (digits(a.x), digits(a.y), digits(b.x), digits(b.y));
        let secs = self.ph.pick(&["s", "seconds"]);
        let limit_words = self.ph.number(limit);
        let (otherwise, expect) = if go {
            self.truth.navigate_to(a).then_some(())?;
            self.truth.navigate_to(b).then_some(())?;
            let otherwise = self.ph.pick(&[
                "turn around and report your orientation",
                "report your orientation",
            ]);
            (
                otherwise,
                Expect {
                    pose: Some(at_point(b, 0.5)),
                    ..Default::default()
                },
            )
        } else {
            let turn_around = self.ph.chance(0.5);
            if turn_around {
                self.truth.rotate(180.0).then_some(())?;
            }
            (
                if turn_around {
                    "turn around and report your orientation"
                } else {
                    "report your orientation"
                },
                Expect {
                    pose: Some(at_point(here, 0.3)),
                    orientation: turn_around.then(|| OrientationCheck {
                        deg: heading_deg(self.truth.pose().yaw),
                        tol: Some(8.0),
                    }),
                    answer_any: Some(vec!["°".into(), "degree".into()]),
                    ..Default::default()
                },
            )
        };
        let say = format!(
            "navigate between the coordinates ({ax},{ay},0) and ({bx},{by},0) if the round-trip time at max speed is under {limit_words} {secs}, otherwise, {otherwise}"
        );
        Some(turn(say, expect))
    }
}

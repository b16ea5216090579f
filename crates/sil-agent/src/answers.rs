//! Answers to questions, computed from the world model (map, places,
//! planner, line of sight), from the agent's **own** perception map and from
//! its memory — never from the world's object list, which is ground truth.

use crate::execute::Executor;
use crate::reply::{capitalised, list_words, place_name};
use crate::Refusal;
use sil_core::plan::{PlaceRef, Plan, Quantity, Question, Speed};
use sil_core::Episode;
use sil_world::perception::Track;
use sil_world::Point;
use std::collections::BTreeMap;

/// Objects within this distance of the robot count as "around me", and a
/// place whose edge is within it as "near", metres.
const NEARBY_M: f64 = 3.5;

fn matches_class(track: &Track, object: &str) -> bool {
    sil_core::names::name_similarity(&track.class, object) >= 0.85
}

/// "a chair, two tables and a fridge" from tracks.
fn objects_words(tracks: &[&Track]) -> String {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for t in tracks {
        *counts.entry(t.class.as_str()).or_default() += 1;
    }
    let items: Vec<String> = counts
        .into_iter()
        .map(|(c, n)| match n {
            1 => format!("a {c}"),
            n => format!("{n} {c}s"),
        })
        .collect();
    list_words(&items)
}

impl Executor<'_> {
    fn place_label(&self, key: &str) -> String {
        self.world
            .place(key)
            .map(place_name)
            .unwrap_or_else(|| key.replace('_', " "))
    }

    fn episodes(&self) -> Vec<&Episode> {
        if !self.episodic {
            return Vec::new();
        }
        self.memory.episodes().map(|(_, e)| e).collect()
    }

    /// The answer to `q`, in words (what keeps it from being answered, when
    /// something does: an unknown place, no route).
    pub fn answer(&mut self, q: &Question) -> String {
        let answered = match q {
            Question::LastLocation => Ok(self.last_location()),
            Question::LastTask => Ok(self.last_task()),
            Question::WhatSeen { place } => self.what_seen(place.as_ref()),
            Question::WasThere { object, place } => self.was_there(object, place),
            Question::WhereSeen { object } => Ok(self.where_seen(object)),
            Question::HowLong {
                from,
                to,
                round_trip,
                speed,
            } => self.how_long(from.as_ref(), to, *round_trip, *speed),
            Question::HowFar {
                from,
                to,
                round_trip,
            } => self.how_far(from.as_ref(), to, *round_trip),
            Question::VisibleFrom { place, target } => self.visible_from(place, target.as_ref()),
            Question::TypicalObject { room_type } => Ok(self.typical_object(room_type)),
            Question::WhereAmI => Ok(self.where_am_i()),
            Question::Facing => Ok(self.facing()),
        };
        answered.unwrap_or_else(|why| why.0)
    }

    /// What the robot has seen, everywhere or in `place`.
    fn what_seen(&self, place: Option<&PlaceRef>) -> Result<String, Refusal> {
        let key = place.map(|p| self.place_key(p)).transpose()?;
        let tracks: Vec<&Track> = self
            .seen
            .tracks()
            .iter()
            .filter(|t| key.as_ref().is_none_or(|k| t.place.as_ref() == Some(k)))
            .collect();
        let where_ = key
            .as_deref()
            .map(|k| format!(" in {}", self.place_label(k)))
            .unwrap_or_default();
        Ok(if tracks.is_empty() {
            format!("I haven't seen anything{where_} yet.")
        } else {
            format!("I saw {}{where_}.", objects_words(&tracks))
        })
    }

    /// Whether an `object` was seen in `place`.
    fn was_there(&self, object: &str, place: &PlaceRef) -> Result<String, Refusal> {
        let key = self.place_key(place)?;
        let label = self.place_label(&key);
        let seen = self
            .seen
            .tracks()
            .iter()
            .any(|t| matches_class(t, object) && t.place.as_deref() == Some(&key));
        Ok(if seen {
            format!("Yes, I saw a {object} in {label}.")
        } else {
            format!("No, I haven't seen a {object} in {label}.")
        })
    }

    /// Where an `object` was seen.
    fn where_seen(&self, object: &str) -> String {
        let mut keys: Vec<&str> = self
            .seen
            .tracks()
            .iter()
            .filter(|t| matches_class(t, object))
            .filter_map(|t| t.place.as_deref())
            .collect();
        keys.dedup();
        let places: Vec<String> = keys.into_iter().map(|k| self.place_label(k)).collect();
        if places.is_empty() {
            format!("I haven't seen a {object} yet.")
        } else {
            format!("I saw a {object} in {}.", list_words(&places))
        }
    }

    /// How long the way to `to` takes (the words of the travel-time quantity).
    fn how_long(
        &self,
        from: Option<&PlaceRef>,
        to: &PlaceRef,
        round_trip: bool,
        speed: Option<Speed>,
    ) -> Result<String, Refusal> {
        let q = Quantity::TravelTime {
            from: from.cloned(),
            to: to.clone(),
            round_trip,
            speed: speed.unwrap_or(Speed::Normal),
        };
        let (_, words) = self.quantity(&q, &[])?;
        Ok(capitalised(&words) + ".")
    }

    /// How far `to` is along the way the robot would drive.
    fn how_far(
        &self,
        from: Option<&PlaceRef>,
        to: &PlaceRef,
        round_trip: bool,
    ) -> Result<String, Refusal> {
        let (m, name) = self.route(from, to, round_trip)?;
        let trip = if round_trip { "there and back " } else { "" };
        Ok(format!(
            "{} is {m:.1} m away {trip}along the way I'd drive.",
            capitalised(&name)
        ))
    }

    /// Which places can be seen from `place`, or whether `target` can.
    fn visible_from(&self, place: &PlaceRef, target: Option<&PlaceRef>) -> Result<String, Refusal> {
        let (p, name) = self.resolve(place)?;
        let seen = sil_world::visibility::places_visible_from(self.world, p);
        if let Some(t) = target {
            let (tp, tname) = self.resolve(t)?;
            return Ok(if seen.iter().any(|pl| pl.position.distance(tp) < 0.1) {
                format!("Yes, {tname} is directly visible from {name}.")
            } else {
                format!("No, {tname} is not directly visible from {name}.")
            });
        }
        let visible: Vec<String> = seen
            .into_iter()
            .filter(|pl| pl.position.distance(p) > 0.1)
            .map(place_name)
            .collect();
        Ok(if visible.is_empty() {
            format!("No other place is directly visible from {name}.")
        } else {
            format!("From {name} I can see {}.", list_words(&visible))
        })
    }

    /// Where the robot is: in, near, or only closest to a place.
    fn where_am_i(&self) -> String {
        let p = self.robot.pose();
        match self.world.place_of(p.point()) {
            Some(pl) if pl.position.distance(p.point()) <= pl.radius => format!(
                "I'm in {} (x = {:.2} m, y = {:.2} m).",
                place_name(pl),
                metres(p.x),
                metres(p.y)
            ),
            Some(pl) if pl.position.distance(p.point()) <= pl.radius + NEARBY_M => format!(
                "I'm near {} (x = {:.2} m, y = {:.2} m).",
                place_name(pl),
                metres(p.x),
                metres(p.y)
            ),
            // Far from every place: "near" would mislead.
            Some(pl) => format!(
                "I'm at x = {:.2} m, y = {:.2} m, {:.1} m from {}, the closest place I know.",
                metres(p.x),
                metres(p.y),
                pl.position.distance(p.point()),
                place_name(pl)
            ),
            None => format!("I'm at x = {:.2} m, y = {:.2} m.", metres(p.x), metres(p.y)),
        }
    }

    /// Which way the robot faces, and the place 2 m ahead.
    fn facing(&self) -> String {
        let p = self.robot.pose();
        let ahead = Point::new(p.x + 2.0 * p.yaw.cos(), p.y + 2.0 * p.yaw.sin());
        let toward = self
            .world
            .place_of(ahead)
            .map(|pl| format!(", towards {}", place_name(pl)))
            .unwrap_or_default();
        format!("I'm facing {:.0}°{toward}.", p.yaw.to_degrees())
    }

    fn last_location(&self) -> String {
        if let Some(k) = self.out.visits.last() {
            return format!("The last location I visited was {}.", self.place_label(k));
        }
        let last = self.episodes().into_iter().rev().find_map(last_destination);
        match last {
            Some(k) => format!("The last location I visited was {}.", self.place_label(&k)),
            None if self.episodic => "I haven't been anywhere yet.".into(),
            None => "I don't keep a memory of past tasks.".into(),
        }
    }

    fn last_task(&self) -> String {
        let last = self
            .episodes()
            .into_iter()
            .rev()
            .find(|e| e.success && e.task_type != "question" && e.context.plan.is_some());
        let Some(e) = last else {
            return if self.episodic {
                "I haven't performed a task yet.".into()
            } else {
                "I don't keep a memory of past tasks.".into()
            };
        };
        let words = e
            .context
            .plan
            .as_ref()
            .and_then(|v| serde_json::from_value::<Plan>(v.clone()).ok())
            .map(|p| p.paraphrase())
            .unwrap_or_else(|| e.input.clone());
        format!(
            "The last task I performed was: {words} (you said \"{}\").",
            e.input
        )
    }

    fn typical_object(&self, room_type: &str) -> String {
        let rooms: Vec<&str> = self
            .world
            .places()
            .iter()
            .filter(|p| {
                p.room_type
                    .as_deref()
                    .is_some_and(|t| sil_core::names::name_similarity(t, room_type) >= 0.85)
            })
            .map(|p| p.key.as_str())
            .collect();
        let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
        for t in self.seen.tracks() {
            if t.place.as_deref().is_some_and(|k| rooms.contains(&k)) {
                *counts.entry(t.class.as_str()).or_default() += 1;
            }
        }
        let room = room_type.replace('_', " ");
        match counts
            .into_iter()
            .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(a.0)))
        {
            Some((class, _)) => {
                format!("In the {room}s I've seen, the most common object is a {class}.")
            }
            None if rooms.is_empty() => format!("This map has no {room}."),
            None => format!("I haven't seen inside a {room} yet."),
        }
    }

    /// "describe your surroundings": the place, what is around, what is visible.
    pub fn describe(&mut self) {
        self.absorb_perception();
        let p = self.robot.pose();
        let here = p.point();
        let near: Vec<&Track> = self
            .seen
            .tracks()
            .iter()
            .filter(|t| Point::new(t.position[0], t.position[1]).distance(here) <= NEARBY_M)
            .collect();
        let place = self
            .world
            .place_of(here)
            .filter(|pl| pl.position.distance(here) <= pl.radius + NEARBY_M)
            .map(|pl| format!("I'm near {}. ", place_name(pl)))
            .unwrap_or_default();
        let objects = if near.is_empty() {
            "I see no objects close by.".to_string()
        } else {
            format!("Around me I see {}.", objects_words(&near))
        };
        self.say(format!("{place}{objects}"));
    }

    /// "send me an image": what the camera sees now, as a list of detections.
    pub fn send_image(&mut self) {
        let obs = self.robot.perceive();
        let mut classes: Vec<String> = Vec::new();
        for o in &obs {
            self.seen.update(&o.measurements, o.t_s, self.world);
        }
        if let Some(o) = obs.last() {
            classes = o.measurements.iter().map(|m| m.class.clone()).collect();
        }
        classes.sort();
        let text = if classes.is_empty() {
            "Image taken: no objects in view.".to_string()
        } else {
            let n = classes.len();
            classes.dedup();
            format!(
                "Image taken: {n} object(s) in view ({}).",
                classes.join(", ")
            )
        };
        self.say(text);
    }
}

/// The place an episode went to: the last named destination of its plan
/// that the robot reached (a trip "there and back here" visited "there",
/// not the corridors on the way); else the last area it entered.
pub fn last_destination(e: &Episode) -> Option<String> {
    if e.context.visits.is_empty() {
        return None;
    }
    let targets = e
        .context
        .plan
        .as_ref()
        .and_then(|v| serde_json::from_value::<Plan>(v.clone()).ok())
        .map(|plan| sil_core::plan::named_places(&plan.steps))
        .unwrap_or_default();
    targets
        .into_iter()
        .rev()
        .find(|t| e.context.visits.contains(t))
        .or_else(|| e.context.visits.last().cloned())
}

/// Metres for a reply: no "-0.00".
pub fn metres(v: f64) -> f64 {
    if v.abs() < 0.005 {
        0.0
    } else {
        v
    }
}

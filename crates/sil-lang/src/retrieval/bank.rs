//! The exemplar bank: (utterance, plan skeleton) pairs. A skeleton is a
//! plan in the plan schema's JSON with *markers* where values go: the
//! string `"{place}"` where a place reference goes, `"{distance}"`,
//! `"{angle}"`, `"{number}"`, `"{side}"`, `"{object}"`, `"{alias}"`, and
//! `"{distance2}"` … for a second slot of a kind. A `rotate` step may name a
//! `side`: its angle is then signed from it (counter-clockwise positive). The utterances carry the
//! same markers in braces in their text ("drive {distance} then turn {side}").
//!
//! The bank that ships (`data/exemplars.yaml`) is written per skill, in the
//! ways people ask for it; a user's successful commands join it at run time
//! (their values turned back into markers: [`Exemplar::from_episode`]).

use super::slots::{delexicalise, Delexicalised, Names, Slot, SlotKind, SlotValue};
use crate::rules::{self, lexer};
use crate::{Context, Error, PlaceInfo, Result, TaughtAlias};
use serde::Deserialize;
use serde_json::Value;
use sil_core::plan::{Plan, Step};
use std::collections::BTreeMap;

/// The bank that ships with the project.
const SHIPPED: &str = include_str!("../../data/exemplars.yaml");

/// One entry of the bank file: several ways of saying one skeleton.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    /// Ways of saying it, with markers in braces.
    say: Vec<String>,
    /// The plan skeleton.
    plan: Vec<Value>,
    /// The skeleton takes a default the words do not give (a turn of 90°
    /// for "turn left"): left out where the agent asks for such values.
    #[serde(default)]
    default_angle: bool,
}

/// One exemplar: a delexicalised utterance and the skeleton it means.
#[derive(Debug, Clone, PartialEq)]
pub struct Exemplar {
    /// The utterance with each slot as its kind's filler.
    pub text: String,
    /// Its words besides the slots (what a command's words are checked against).
    pub words: Vec<String>,
    /// The utterance as said: for a shipped one, with sample values
    /// (places `zzplacea` …, taught phrases `zzroutinea` …).
    pub said: String,
    /// The slots the skeleton takes, by kind: how many of each.
    pub needs: BTreeMap<SlotKind, usize>,
    /// The skeleton (plan JSON with markers).
    pub skeleton: Vec<Value>,
    /// Whether it assumes a default angle.
    pub default_angle: bool,
}

/// A name no world uses, standing for `{place}` while the bank is read.
const SAMPLE_PLACE: &str = "zzplace";
/// A phrase no user taught, standing for `{alias}`.
const SAMPLE_ALIAS: &str = "zzroutine";

/// What a marker is said as while the bank is read: a value of its kind
/// that the slot finder recognises, so that exemplars are delexicalised by
/// the very code that delexicalises commands.
fn sample_words(kind: SlotKind, ordinal: usize) -> String {
    match kind {
        SlotKind::Place => format!("the {SAMPLE_PLACE}{}", letter(ordinal)),
        SlotKind::Distance => format!("{} meters", ordinal + 1),
        SlotKind::Angle => format!("{} degrees", 30 * ordinal),
        SlotKind::Number => format!("{}", ordinal + 2),
        SlotKind::Side => if ordinal % 2 == 1 { "left" } else { "right" }.into(),
        SlotKind::Object => ["chair", "table", "cup"][(ordinal - 1) % 3].into(),
        SlotKind::Alias => format!("{SAMPLE_ALIAS}{}", letter(ordinal)),
        SlotKind::Duration => format!("{ordinal} seconds"),
    }
}

/// a, b, c … for 1, 2, 3 … (names with digits would read as numbers).
fn letter(ordinal: usize) -> char {
    char::from(b'a' + (ordinal.clamp(1, 26) - 1) as u8)
}

/// The context the bank is read in: the sample places and phrases.
pub(crate) fn sample_context() -> Context {
    let places = (1..=4)
        .map(|n| PlaceInfo {
            key: format!("{SAMPLE_PLACE}{}", letter(n)),
            display_name: format!("{SAMPLE_PLACE}{}", letter(n)),
            aliases: Vec::new(),
            room_type: None,
        })
        .collect();
    let mut ctx = Context::with_places(places);
    ctx.aliases = (1..=2)
        .map(|n| TaughtAlias {
            phrase: format!("{SAMPLE_ALIAS}{}", letter(n)),
            plan: Plan::new(vec![Step::Stop]),
        })
        .collect();
    ctx
}

/// `say` with its markers as sample words, and the markers.
fn read_markers(say: &str) -> Result<(String, Vec<(SlotKind, usize)>)> {
    let mut out = String::new();
    let mut markers = Vec::new();
    let mut rest = say;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let close = rest[open..]
            .find('}')
            .ok_or_else(|| Error::Config(format!("exemplar {say:?}: a '{{' is not closed")))?;
        let marker = &rest[open + 1..open + close];
        let (kind, ordinal) = parse_marker(marker).ok_or_else(|| {
            Error::Config(format!("exemplar {say:?}: unknown marker {{{marker}}}"))
        })?;
        out.push_str(&sample_words(kind, ordinal));
        markers.push((kind, ordinal));
        rest = &rest[open + close + 1..];
    }
    out.push_str(rest);
    Ok((out, markers))
}

/// `distance2` → (Distance, 2); `place` → (Place, 1).
fn parse_marker(marker: &str) -> Option<(SlotKind, usize)> {
    let digits = marker.trim_start_matches(|c: char| c.is_ascii_alphabetic());
    let word = &marker[..marker.len() - digits.len()];
    let ordinal = if digits.is_empty() {
        1
    } else {
        digits.parse().ok().filter(|n| *n >= 2)?
    };
    Some((SlotKind::of_marker(word)?, ordinal))
}

/// The markers a skeleton uses.
fn skeleton_markers(v: &Value, out: &mut Vec<(SlotKind, usize)>) -> Result<()> {
    match v {
        Value::String(s) if s.starts_with('{') && s.ends_with('}') => {
            let m = &s[1..s.len() - 1];
            out.push(
                parse_marker(m)
                    .ok_or_else(|| Error::Config(format!("skeleton: unknown marker {s}")))?,
            );
        }
        Value::Array(a) => a.iter().try_for_each(|x| skeleton_markers(x, out))?,
        Value::Object(o) => o.values().try_for_each(|x| skeleton_markers(x, out))?,
        _ => {}
    }
    Ok(())
}

fn needs_of(markers: &[(SlotKind, usize)]) -> BTreeMap<SlotKind, usize> {
    let mut needs = BTreeMap::new();
    for (k, n) in markers {
        let e = needs.entry(*k).or_insert(0);
        *e = (*e).max(*n);
    }
    needs
}

impl Exemplar {
    /// The shipped bank, checked: every entry's markers are the same in
    /// what is said and in the skeleton, and every skeleton fills to a
    /// valid plan.
    pub fn shipped() -> Result<Vec<Exemplar>> {
        Self::parse(SHIPPED)
    }

    /// A bank from its YAML text (see the module docs).
    pub fn parse(yaml: &str) -> Result<Vec<Exemplar>> {
        let entries: Vec<Entry> = serde_yaml_ng::from_str(yaml)
            .map_err(|e| Error::Config(format!("exemplar bank: {e}")))?;
        let ctx = sample_context();
        let names = Names::of(&ctx);
        let lexicon = rules::lexicon(&ctx);
        let mut out = Vec::new();
        for e in entries {
            let mut in_plan = Vec::new();
            for s in &e.plan {
                skeleton_markers(s, &mut in_plan)?;
            }
            let needs = needs_of(&in_plan);
            if e.say.is_empty() {
                return Err(Error::Config(format!(
                    "exemplar bank: an entry with no sayings ({:?})",
                    e.plan
                )));
            }
            for say in &e.say {
                let (sample, markers) = read_markers(say)?;
                if needs_of(&markers) != needs {
                    return Err(Error::Config(format!(
                        "exemplar {say:?}: its markers differ from its plan's"
                    )));
                }
                let read = rules::as_read(&lexer::tokenize(&sample, &lexicon), &ctx);
                let delex = delexicalise(&read, &names);
                let mut found: Vec<SlotKind> = delex.slots.iter().map(|s| s.kind).collect();
                let mut said: Vec<SlotKind> = markers.iter().map(|(k, _)| *k).collect();
                found.sort();
                said.sort();
                if found != said || !delex.has_words {
                    return Err(Error::Config(format!(
                        "exemplar {say:?}: its words read as other slots ({found:?}, not {said:?})"
                    )));
                }
                let words: Vec<String> = delex.words().map(str::to_string).collect();
                let text = delex.text;
                let x = Exemplar {
                    text,
                    words,
                    said: sample,
                    needs: needs.clone(),
                    skeleton: e.plan.clone(),
                    default_angle: e.default_angle,
                };
                x.fill(&sample_slots(&needs))?;
                out.push(x);
            }
        }
        Ok(out)
    }

    /// An exemplar from a command that worked: `said` delexicalised, and
    /// every value of `plan` that one of its slots gave turned back into
    /// that slot's marker; values the words did not give stay as they are.
    pub fn from_episode(said: &Delexicalised, plan: &Plan) -> Option<Exemplar> {
        let mut skeleton: Vec<Value> = serde_json::to_value(&plan.steps).ok()?.as_array()?.clone();
        let mut ordinals: BTreeMap<SlotKind, usize> = BTreeMap::new();
        let mut used = Vec::new();
        for slot in &said.slots {
            let n = ordinals.entry(slot.kind).or_insert(0);
            *n += 1;
            let marker = marker_name(slot.kind, *n);
            let value = slot_json(slot);
            let mut replaced = false;
            for s in &mut skeleton {
                replaced |= replace_value(s, &value, &marker);
            }
            if !replaced {
                // A slot the plan does not use: the command said more than
                // the plan did, and is no exemplar.
                return None;
            }
            used.push((slot.kind, *n));
        }
        Some(Exemplar {
            text: said.text.clone(),
            words: said.words().map(str::to_string).collect(),
            said: said.text.clone(),
            needs: needs_of(&used),
            skeleton,
            default_angle: false,
        })
    }

    /// The plan with `slots` put in (they must be the kinds and counts of
    /// [`Exemplar::needs`], in the order said).
    pub fn fill(&self, slots: &[Slot]) -> Result<Plan> {
        let mut by_marker: BTreeMap<String, Value> = BTreeMap::new();
        let mut ordinals: BTreeMap<SlotKind, usize> = BTreeMap::new();
        for s in slots {
            let n = ordinals.entry(s.kind).or_insert(0);
            *n += 1;
            by_marker.insert(marker_name(s.kind, *n), slot_json(s));
        }
        let mut steps = Value::Array(self.skeleton.clone());
        substitute(&mut steps, &by_marker)?;
        sign_rotations(&mut steps);
        let steps: Vec<Step> = serde_json::from_value(steps)
            .map_err(|e| Error::Config(format!("exemplar {:?}: {e}", self.text)))?;
        let plan = Plan::new(steps);
        plan.validate()
            .map_err(|e| Error::Config(format!("exemplar {:?}: {e}", self.text)))?;
        Ok(plan)
    }
}

fn marker_name(kind: SlotKind, ordinal: usize) -> String {
    if ordinal == 1 {
        format!("{{{}}}", kind.marker())
    } else {
        format!("{{{}{ordinal}}}", kind.marker())
    }
}

/// A slot's value as plan JSON.
fn slot_json(s: &Slot) -> Value {
    match &s.value {
        SlotValue::Place(p) => serde_json::to_value(p).unwrap_or(Value::Null),
        SlotValue::Number(v) => serde_json::Number::from_f64(*v).map_or(Value::Null, Value::Number),
        SlotValue::Side(side) => serde_json::to_value(side).unwrap_or(Value::Null),
        SlotValue::Text(t) => Value::String(t.clone()),
    }
}

/// Replaces every value equal to `value` by the string `marker`.
fn replace_value(v: &mut Value, value: &Value, marker: &str) -> bool {
    if v == value {
        *v = Value::String(marker.to_string());
        return true;
    }
    match v {
        Value::Array(a) => a
            .iter_mut()
            .fold(false, |r, x| replace_value(x, value, marker) | r),
        Value::Object(o) => o
            .values_mut()
            .fold(false, |r, x| replace_value(x, value, marker) | r),
        _ => false,
    }
}

fn substitute(v: &mut Value, by_marker: &BTreeMap<String, Value>) -> Result<()> {
    match v {
        Value::String(s) if s.starts_with('{') && s.ends_with('}') => {
            *v = by_marker
                .get(s.as_str())
                .cloned()
                .ok_or_else(|| Error::Config(format!("skeleton: nothing fills {s}")))?;
        }
        Value::Array(a) => a.iter_mut().try_for_each(|x| substitute(x, by_marker))?,
        Value::Object(o) => o.values_mut().try_for_each(|x| substitute(x, by_marker))?,
        _ => {}
    }
    Ok(())
}

/// A rotate step that names a side gets its angle signed from it
/// (counter-clockwise positive, REP 103) and loses the side.
fn sign_rotations(v: &mut Value) {
    match v {
        Value::Object(o) => {
            if o.get("op").and_then(Value::as_str) == Some("rotate") {
                if let Some(side) = o.remove("side") {
                    let angle = o.get("angle_deg").and_then(Value::as_f64).unwrap_or(0.0);
                    let signed = if side.as_str() == Some("right") {
                        -angle
                    } else {
                        angle
                    };
                    if let Some(n) = serde_json::Number::from_f64(signed) {
                        o.insert("angle_deg".into(), Value::Number(n));
                    }
                }
            }
            o.values_mut().for_each(sign_rotations);
        }
        Value::Array(a) => a.iter_mut().for_each(sign_rotations),
        _ => {}
    }
}

/// Slots of every needed kind with ordinary values (to check a skeleton).
fn sample_slots(needs: &BTreeMap<SlotKind, usize>) -> Vec<Slot> {
    let mut out = Vec::new();
    for (kind, n) in needs {
        for _ in 0..*n {
            let value = match kind {
                SlotKind::Place => SlotValue::Place(sil_core::plan::PlaceRef::Named {
                    name: "kitchen".into(),
                }),
                SlotKind::Side => SlotValue::Side(sil_core::plan::Side::Left),
                SlotKind::Object | SlotKind::Alias => SlotValue::Text("chair".into()),
                _ => SlotValue::Number(2.0),
            };
            out.push(Slot { kind: *kind, value });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_bank_loads_and_every_skeleton_fills() {
        let bank = Exemplar::shipped().unwrap();
        assert!(bank.len() >= 150, "{}", bank.len());
    }

    #[test]
    fn a_bad_bank_is_an_error() {
        let unknown_key =
            "- say: [go to {place}]\n  plan: [{op: navigate, to: '{place}'}]\n  mean: x\n";
        assert!(Exemplar::parse(unknown_key).is_err());
        let unmatched =
            "- say: [go to {place}]\n  plan: [{op: forward, distance_m: '{distance}'}]\n";
        assert!(Exemplar::parse(unmatched).is_err());
        let bad_marker = "- say: [go to {room}]\n  plan: [{op: navigate, to: '{room}'}]\n";
        assert!(Exemplar::parse(bad_marker).is_err());
        let bad_plan = "- say: [fly]\n  plan: [{op: fly}]\n";
        assert!(Exemplar::parse(bad_plan).is_err());
    }
}

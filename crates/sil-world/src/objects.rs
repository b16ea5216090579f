//! Objects of a world (`objects.yaml`): ground truth for the simulated
//! perception and for scoring. The agent never reads this list; it knows
//! objects only through its own perception map.

use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One object standing in the world.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    /// Class label (chair, desk, printer, …).
    pub class: String,
    /// Position, metres, world frame.
    pub x: f64,
    /// Position, metres, world frame.
    pub y: f64,
    /// Height of the object's centre above the floor, metres.
    #[serde(default)]
    pub z: f64,
    /// Key of the place it belongs to, if given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectsFile {
    #[serde(default)]
    objects: Vec<Object>,
}

/// Parses `objects.yaml`; `place_exists` checks each object's `place`.
pub fn parse_objects(
    text: &str,
    path: &Path,
    place_exists: impl Fn(&str) -> bool,
) -> Result<Vec<Object>> {
    let file: ObjectsFile = crate::yaml::parse(text, path)?;
    for (i, o) in file.objects.iter().enumerate() {
        let entry = format!("objects[{i}] ({})", o.class);
        if o.class.trim().is_empty() {
            return Err(Error::entry(path, entry, "class is empty"));
        }
        if !(o.x.is_finite() && o.y.is_finite() && o.z.is_finite()) {
            return Err(Error::entry(
                path,
                entry,
                format!("position must be finite, got ({}, {}, {})", o.x, o.y, o.z),
            ));
        }
        if let Some(p) = &o.place {
            if !place_exists(p) {
                return Err(Error::entry(path, entry, format!("unknown place `{p}`")));
            }
        }
    }
    Ok(file.objects)
}

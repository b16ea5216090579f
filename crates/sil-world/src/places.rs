//! Named places (destinations) in the schema of the official `sil_config.yaml`,
//! and name lookup that tolerates the way people say them.
//!
//! Names match through a place's key, display name and aliases after
//! normalisation: lower case, possessive `'s` dropped, punctuation and `_`
//! turned into spaces, articles ("the", "a", "an") dropped — so "the
//! Professor's office" = "professor office" = `professor_office`. Anything
//! else is scored by string similarity and returned as ranked candidates:
//! ambiguity is information for a clarification question, not an error.

use crate::geometry::Point;
use crate::{Error, Result};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A named destination.
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    /// The key in `places.yaml` (e.g. `professor_office`).
    pub key: String,
    /// How to say it (e.g. "Professor's Office").
    pub display_name: String,
    /// Other names for it.
    pub aliases: Vec<String>,
    /// Where it is, metres in the world frame.
    pub position: Point,
    /// Height of the goal, metres (kept from the file; planning is 2-D).
    pub z: f64,
    /// Room type (office, kitchen, corridor, …), if given.
    pub room_type: Option<String>,
    /// How far the place's area reaches from `position`, metres (the goal
    /// tolerance: a goal the robot cannot stand on moves within it).
    pub radius: f64,
    /// The heading to end at, degrees (counter-clockwise from +x), if given.
    pub yaw_deg: Option<f64>,
}

impl Place {
    /// Every name of this place: key, display name, aliases.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        std::iter::once(self.key.as_str())
            .chain(std::iter::once(self.display_name.as_str()))
            .chain(self.aliases.iter().map(String::as_str))
    }
}

/// A candidate for a spoken place name.
pub type PlaceMatch = sil_core::names::NameMatch;

/// The top-level sections of the SIL authors' `sil_config.yaml` other than
/// `destinations`. A places file with any of them is read as that file: its
/// destinations are the places, and the rest is the agent's settings
/// (read by the `sil` command, not here).
pub const SIL_CONFIG_SECTIONS: [&str; 14] = [
    "sil",
    "memory",
    "interaction",
    "logging",
    "performance",
    "safety",
    "evaluation",
    "topics",
    "models",
    "speeds",
    "execution",
    "speech",
    "destination_resolver",
    "debug",
];

#[derive(Debug, Deserialize)]
struct PlacesFile {
    destinations: Option<Entries>,
    #[serde(flatten)]
    other: BTreeMap<String, serde::de::IgnoredAny>,
}

/// The `destinations` mapping in file order, duplicates kept (a map type
/// would silently let the last of two equal keys win).
#[derive(Debug, Default)]
struct Entries(Vec<(String, PlaceEntry)>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Entries;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a mapping from place keys to places")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> std::result::Result<Entries, A::Error> {
                let mut out = Vec::new();
                while let Some(entry) = map.next_entry::<String, PlaceEntry>()? {
                    out.push(entry);
                }
                Ok(Entries(out))
            }
            fn visit_unit<E: serde::de::Error>(self) -> std::result::Result<Entries, E> {
                Ok(Entries::default())
            }
        }
        d.deserialize_map(V)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlaceEntry {
    display_name: Option<String>,
    #[serde(default)]
    aliases: Vec<String>,
    coords: Coords,
    #[serde(rename = "type")]
    room_type: Option<String>,
    radius: Option<f64>,
    yaw_deg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Coords {
    x: f64,
    y: f64,
    #[serde(default)]
    z: f64,
}

/// Default radius of a place's area, metres (DESIGN.md §5).
pub const DEFAULT_PLACE_RADIUS: f64 = 1.0;

/// The places of a places file, and whether it is a whole `sil_config.yaml`.
#[derive(Debug, Clone, PartialEq)]
pub struct Destinations {
    /// The places, sorted by key.
    pub places: Vec<Place>,
    /// The file's other top-level sections ([`SIL_CONFIG_SECTIONS`]), in
    /// file order; empty for a plain `places.yaml`.
    pub config_sections: Vec<String>,
}

/// Parses `places.yaml` (see [`parse_destinations`]) and returns its places.
pub fn parse_places(text: &str, path: &Path) -> Result<Vec<Place>> {
    parse_destinations(text, path).map(|d| d.places)
}

/// Parses a places file: `destinations`, and in an official
/// `sil_config.yaml` its other sections. Any other top-level key, and any
/// unknown key of a place, is an error naming the nearest valid key; so is
/// a file without places.
pub fn parse_destinations(text: &str, path: &Path) -> Result<Destinations> {
    let file: PlacesFile = crate::yaml::parse(text, path)?;
    let valid: Vec<String> = std::iter::once("destinations")
        .chain(SIL_CONFIG_SECTIONS)
        .map(String::from)
        .collect();
    let mut config_sections = Vec::new();
    for key in file.other.keys() {
        if SIL_CONFIG_SECTIONS.contains(&key.as_str()) {
            config_sections.push(key.clone());
        } else {
            return Err(Error::Unknown(Box::new(crate::error::UnknownName {
                path: path.to_path_buf(),
                what: "key",
                name: key.clone(),
                context: String::new(),
                hint: crate::yaml::hint(key, &valid),
                location: None,
            })));
        }
    }
    let entries = file.destinations.ok_or_else(|| {
        Error::entry(
            path,
            "destinations",
            "missing: a places file lists its places under `destinations:`",
        )
    })?;
    if entries.0.is_empty() {
        return Err(Error::entry(path, "destinations", "no places are listed"));
    }
    let mut places: Vec<Place> = Vec::with_capacity(entries.0.len());
    for (key, e) in entries.0 {
        if places.iter().any(|p| p.key == key) {
            return Err(Error::entry(path, &key, "the key appears twice"));
        }
        let bad = |detail: String| Error::entry(path, &key, detail);
        if !(e.coords.x.is_finite() && e.coords.y.is_finite() && e.coords.z.is_finite()) {
            return Err(bad(format!(
                "coords must be finite, got ({}, {}, {})",
                e.coords.x, e.coords.y, e.coords.z
            )));
        }
        let radius = e.radius.unwrap_or(DEFAULT_PLACE_RADIUS);
        if !(radius.is_finite() && radius > 0.0) {
            return Err(bad(format!(
                "radius must be a positive number, got {radius}"
            )));
        }
        if let Some(yaw) = e.yaw_deg.filter(|y| !y.is_finite()) {
            return Err(bad(format!("yaw_deg must be finite, got {yaw}")));
        }
        if normalize_name(&key).is_empty() {
            return Err(bad("the key has no letters or digits".into()));
        }
        places.push(Place {
            display_name: e.display_name.unwrap_or_else(|| key.replace('_', " ")),
            key: key.clone(),
            aliases: e.aliases,
            position: Point::new(e.coords.x, e.coords.y),
            z: e.coords.z,
            room_type: e.room_type,
            radius,
            yaw_deg: e.yaw_deg,
        });
    }
    check_unique_names(&places, path)?;
    places.sort_by(|a, b| a.key.cmp(&b.key));
    Ok(Destinations {
        places,
        config_sections,
    })
}

fn check_unique_names(places: &[Place], path: &Path) -> Result<()> {
    let mut owner: BTreeMap<String, &str> = BTreeMap::new();
    for p in places {
        for name in p.names() {
            let n = normalize_name(name);
            match owner.get(&n) {
                Some(&other) if other != p.key => {
                    return Err(Error::entry(
                        path,
                        &p.key,
                        format!("name {name:?} is also a name of `{other}`"),
                    ))
                }
                _ => {
                    owner.insert(n, &p.key);
                }
            }
        }
    }
    Ok(())
}

/// Normalises a spoken or written place name (see [`sil_core::names`]).
pub use sil_core::names::normalize_name;

/// Ranks `places` by how well one of their names matches `query`, best first,
/// keeping candidates that score at least `min_score`.
pub fn rank_places(places: &[Place], query: &str, min_score: f64) -> Vec<PlaceMatch> {
    sil_core::names::rank_names(
        places.iter().map(|p| (p.key.as_str(), p.names())),
        query,
        min_score,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const YAML: &str = r#"
speeds: {maximum_speed: 1.0}   # a section of the authors' sil_config.yaml
destinations:
  professor_office:
    display_name: "Professor's Office"
    aliases: ["prof office"]
    coords: {x: 1.0, y: 2.0}
    type: office
  robotics_lab:
    display_name: "Robotics Lab"
    aliases: ["lab", "robot lab"]
    coords: {x: 5.0, y: 2.0, z: 0.0}
    type: lab
    radius: 3.0
    yaw_deg: 90
  kitchen:
    coords: {x: 1.0, y: -2.0}
"#;

    fn places() -> Vec<Place> {
        parse_places(YAML, Path::new("places.yaml")).unwrap()
    }

    #[test]
    fn official_config_loads_with_defaults() {
        let p = places();
        assert_eq!(p.len(), 3);
        let k = p.iter().find(|p| p.key == "kitchen").unwrap();
        assert_eq!(k.display_name, "kitchen");
        assert_eq!(k.radius, DEFAULT_PLACE_RADIUS);
        assert_eq!(k.room_type, None);
        let lab = p.iter().find(|p| p.key == "robotics_lab").unwrap();
        assert_eq!(lab.yaw_deg, Some(90.0));
        let d = parse_destinations(YAML, Path::new("places.yaml")).unwrap();
        assert_eq!(d.config_sections, vec!["speeds".to_string()]);
    }

    #[test]
    fn unknown_keys_and_empty_files_are_errors() {
        let err = |text: &str| {
            parse_places(text, Path::new("w/places.yaml"))
                .unwrap_err()
                .to_string()
        };
        let m = err("destination:\n  a:\n    coords: {x: 0, y: 0}\n");
        assert!(m.contains("`destination`: unknown key"), "{m}");
        assert!(m.contains("did you mean `destinations`?"), "{m}");
        let m = err("destinations:\n  a:\n    coords: {x: 0, y: 0}\n    alias: [b]\n");
        assert!(
            m.contains("`alias`: unknown key") && m.contains("`aliases`"),
            "{m}"
        );
        let m = err("destinations:\n  a:\n    coords: {x: 0, yy: 0}\n");
        assert!(m.contains("`yy`"), "{m}");
        assert!(err("destinations: {}\n").contains("no places"));
        assert!(err("sil: {enable: true}\n").contains("destinations"));
    }

    #[test]
    fn names_match_case_punctuation_and_possessive_insensitively() {
        let p = places();
        for q in [
            "professor's office",
            "Professor Office",
            "the PROFESSOR'S OFFICE!",
            "professor_office",
            "prof. office",
        ] {
            let best = &rank_places(&p, q, 0.5)[0];
            assert_eq!(best.key, "professor_office", "{q}");
            assert_eq!(best.score, 1.0, "{q}");
        }
        assert_eq!(rank_places(&p, "lab", 0.5)[0].key, "robotics_lab");
    }

    #[test]
    fn fuzzy_matches_are_scored_candidates() {
        let p = places();
        let typo = rank_places(&p, "kitchn", 0.5);
        assert_eq!(typo[0].key, "kitchen");
        assert!(typo[0].score < 1.0 && typo[0].score > 0.8);
        assert!(rank_places(&p, "swimming pool", 0.8).is_empty());
        assert!(rank_places(&p, "   ", 0.0).is_empty());
    }

    #[test]
    fn bad_entries_name_the_file_and_entry() {
        let nan = "destinations:\n  hall:\n    coords: {x: .nan, y: 0}\n";
        let err = parse_places(nan, Path::new("w/places.yaml"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("w/places.yaml") && err.contains("hall"),
            "{err}"
        );
        let dup = "destinations:\n  a:\n    coords: {x: 0, y: 0}\n    aliases: [hall]\n  hall:\n    coords: {x: 1, y: 0}\n";
        let err = parse_places(dup, Path::new("p.yaml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("hall"), "{err}");
        let dup_key =
            "destinations:\n  a:\n    coords: {x: 0, y: 0}\n  a:\n    coords: {x: 1, y: 0}\n";
        assert!(parse_places(dup_key, Path::new("p.yaml")).is_err());
        assert!(parse_places("destinations: [1, 2", Path::new("p.yaml")).is_err());
        let missing = "destinations:\n  a:\n    display_name: A\n";
        assert!(parse_places(missing, Path::new("p.yaml"))
            .unwrap_err()
            .to_string()
            .contains("coords"));
    }
}

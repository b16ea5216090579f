//! Strict reading of the world's YAML files: an unknown key (or an unknown
//! value of a closed set, such as `mode`) is an error that names the file,
//! the key and the nearest valid one — "`occupied_tresh`: unknown key, did
//! you mean `occupied_thresh`?".
//!
//! The structs carry `#[serde(deny_unknown_fields)]`; serde's message lists
//! the valid keys, and [`parse`] turns it into that sentence.

use crate::{Error, Result};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Parses `text` (the contents of `path`) into `T`.
pub(crate) fn parse<T: DeserializeOwned>(text: &str, path: &Path) -> Result<T> {
    serde_yaml_ng::from_str(text).map_err(|e| error(path, &e.to_string()))
}

/// The error for a parser message about `path`.
pub(crate) fn error(path: &Path, message: &str) -> Error {
    for (what, marker) in [("key", "unknown field `"), ("value", "unknown variant `")] {
        if let Some(at) = message.find(marker) {
            let rest = &message[at + marker.len()..];
            let Some(end) = rest.find('`') else { break };
            let key = &rest[..end];
            let expected = rest[end..]
                .split_once("expected")
                .map(|(_, e)| e)
                .unwrap_or("");
            let valid = backticked(expected.split(" at line ").next().unwrap_or(""));
            let context = message[..at].trim_end_matches([':', ' ']).to_string();
            let location = message
                .rfind(" at line ")
                .map(|i| message[i + 4..].to_string());
            return Error::Unknown(Box::new(crate::error::UnknownName {
                path: path.to_path_buf(),
                what,
                name: key.to_string(),
                context,
                hint: hint(key, &valid),
                location,
            }));
        }
    }
    Error::Yaml {
        path: path.to_path_buf(),
        detail: message.to_string(),
    }
}

/// The words between backticks in `text`.
fn backticked(text: &str) -> Vec<String> {
    text.split('`')
        .enumerate()
        .filter(|(i, _)| i % 2 == 1)
        .map(|(_, s)| s.to_string())
        .collect()
}

/// How alike two names are, 0..1: the mean of Jaro–Winkler (which favours
/// a shared start: "tri" ~ "trinary") and normalised Damerau–Levenshtein
/// (which favours few edits: "yw" ~ "yaw" rather than "y").
fn similarity(a: &str, b: &str) -> f64 {
    (strsim::jaro_winkler(a, b) + strsim::normalized_damerau_levenshtein(a, b)) / 2.0
}

/// "did you mean `x`?" for the nearest valid name, else the valid names.
pub(crate) fn hint(name: &str, valid: &[String]) -> String {
    let nearest = valid
        .iter()
        .map(|v| (v, similarity(name, v)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    match nearest {
        Some((v, score)) if score >= 0.6 => format!("did you mean `{v}`?"),
        _ if valid.is_empty() => "no keys are allowed here".to_string(),
        _ => format!(
            "valid: {}",
            valid
                .iter()
                .map(|v| format!("`{v}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Meta {
        occupied_thresh: Option<f64>,
        free_thresh: Option<f64>,
        mode: Option<Mode>,
        inner: Option<Inner>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(rename_all = "lowercase")]
    enum Mode {
        Trinary,
        Scale,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        x: f64,
    }

    fn message(text: &str) -> String {
        parse::<Meta>(text, Path::new("w/map.yaml"))
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn a_misspelt_key_names_the_file_the_key_and_the_nearest_valid_key() {
        let m = message("occupied_tresh: 0.6\n");
        assert!(
            m.starts_with("w/map.yaml: `occupied_tresh`: unknown key"),
            "{m}"
        );
        assert!(m.contains("did you mean `occupied_thresh`?"), "{m}");
        let m = message("inner: {y: 1}\n");
        assert!(m.contains("`y`: unknown key in `inner`"), "{m}");
        assert!(
            m.contains("did you mean `x`?") || m.contains("valid: `x`"),
            "{m}"
        );
        let m = message("mode: tri\n");
        assert!(m.contains("`tri`: unknown value"), "{m}");
        assert!(m.contains("did you mean `trinary`?"), "{m}");
        let m = message("zzzzzzzzzz: 1\n");
        assert!(m.contains("valid: `occupied_thresh`"), "{m}");
    }
}

//! The SIL authors' `sil_config.yaml`, read whole.
//!
//! Its `destinations` are a world's places ([`sil_world`] reads them); the
//! rest is settings. Each key that has a meaning in this project is mapped
//! onto the setting below ([`MAPPED`]); every other key is listed by
//! [`SilConfig::ignored`] so the caller can say once, at start, what was
//! not used — nothing is dropped silently. A value of the wrong type is an
//! error naming the file and the key.

use crate::config::AgentConfig;
use serde_yaml_ng::Value;
use sil_lang::OpenAiConfig;
use sil_world::RobotConfig;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The settings a `sil_config.yaml` can change.
pub struct Settings<'a> {
    /// The agent's.
    pub agent: &'a mut AgentConfig,
    /// The robot's limits and camera.
    pub robot: &'a mut RobotConfig,
    /// The OpenAI-compatible LLM's (when one is used).
    pub llm: &'a mut OpenAiConfig,
}

/// What is wrong with a value of the file, put in context (file and key)
/// by [`ConfigError`].
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct BadValue(pub String);

type Setter = fn(&mut Settings<'_>, &Value) -> Result<(), BadValue>;

fn number(v: &Value) -> Result<f64, BadValue> {
    v.as_f64()
        .filter(|x| x.is_finite())
        .ok_or_else(|| BadValue(format!("expected a number, got {}", shown(v))))
}

fn positive(v: &Value) -> Result<f64, BadValue> {
    number(v).and_then(|x| {
        if x > 0.0 {
            Ok(x)
        } else {
            Err(BadValue(format!("expected a positive number, got {x}")))
        }
    })
}

fn unit(v: &Value) -> Result<f32, BadValue> {
    number(v).and_then(|x| {
        if (0.0..=1.0).contains(&x) {
            Ok(x as f32)
        } else {
            Err(BadValue(format!("expected a number in [0, 1], got {x}")))
        }
    })
}

fn flag(v: &Value) -> Result<bool, BadValue> {
    v.as_bool()
        .ok_or_else(|| BadValue(format!("expected true or false, got {}", shown(v))))
}

fn count(v: &Value) -> Result<usize, BadValue> {
    v.as_u64()
        .and_then(|n| usize::try_from(n).ok())
        .ok_or_else(|| BadValue(format!("expected a whole number, got {}", shown(v))))
}

fn text(v: &Value) -> Result<String, BadValue> {
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| BadValue(format!("expected a string, got {}", shown(v))))
}

fn shown(v: &Value) -> String {
    serde_yaml_ng::to_string(v).map_or_else(|_| format!("{v:?}"), |s| s.trim().to_string())
}

/// Every key of the authors' file this project uses: the key, the setting
/// it becomes (for the README's table), and how.
pub const MAPPED: &[(&str, &str, Setter)] = &[
    (
        "speeds.default_linear_speed",
        "robot `default_linear_speed`",
        |s, v| {
            s.robot.default_linear_speed = positive(v)?;
            Ok(())
        },
    ),
    (
        "speeds.maximum_speed",
        "robot `max_linear_speed`",
        |s, v| {
            s.robot.max_linear_speed = positive(v)?;
            Ok(())
        },
    ),
    (
        "speeds.default_angular_speed",
        "robot `max_angular_speed` (the turn rate)",
        |s, v| {
            s.robot.max_angular_speed = positive(v)?;
            Ok(())
        },
    ),
    ("execution.camera_fx", "robot `camera.fx`", |s, v| {
        s.robot.camera.fx = Some(positive(v)?);
        Ok(())
    }),
    ("execution.camera_fy", "robot `camera.fy`", |s, v| {
        s.robot.camera.fy = Some(positive(v)?);
        Ok(())
    }),
    (
        "execution.camera_cx",
        "robot `camera.cx`; the image width becomes 2·cx",
        |s, v| {
            let cx = positive(v)?;
            s.robot.camera.cx = Some(cx);
            s.robot.camera.width = (2.0 * cx).round() as u32;
            Ok(())
        },
    ),
    (
        "execution.camera_cy",
        "robot `camera.cy`; the image height becomes 2·cy",
        |s, v| {
            let cy = positive(v)?;
            s.robot.camera.cy = Some(cy);
            s.robot.camera.height = (2.0 * cy).round() as u32;
            Ok(())
        },
    ),
    (
        "safety.emergency_stop_keywords",
        "more stop words (the built-in ones stay)",
        |s, v| {
            let words = v
                .as_sequence()
                .ok_or_else(|| BadValue(format!("expected a list of words, got {}", shown(v))))?;
            for w in words {
                let w = text(w)?.trim().to_lowercase();
                if !w.is_empty() && !s.agent.stop_words.contains(&w) {
                    s.agent.stop_words.push(w);
                }
            }
            Ok(())
        },
    ),
    (
        "safety.emergency_stop_enabled",
        "must be true: stop words cannot be switched off",
        |_, v| {
            if flag(v)? {
                Ok(())
            } else {
                Err(BadValue(
                    "false is refused: this robot always obeys its stop words".into(),
                ))
            }
        },
    ),
    (
        "safety.require_confirmation_for_risky_actions",
        "agent `confirm_risky`",
        |s, v| {
            s.agent.confirm_risky = flag(v)?;
            Ok(())
        },
    ),
    (
        "sil.max_clarification_attempts",
        "agent `max_clarifications`",
        |s, v| {
            s.agent.policy.max_clarifications = count(v)?;
            Ok(())
        },
    ),
    (
        "sil.co_adaptation.enable",
        "co-adaptation on or off (the no-coadapt ablation)",
        |s, v| {
            s.agent.core.ablation.coadaptation = flag(v)?;
            Ok(())
        },
    ),
    (
        "sil.co_adaptation.belief_update_eta",
        "η₁…η₆ of (Eq. belief-change)",
        |s, v| {
            let eta: Vec<f64> = v
                .as_sequence()
                .map(|xs| xs.iter().map(number).collect::<Result<_, _>>())
                .transpose()?
                .ok_or_else(|| BadValue(format!("expected six numbers, got {}", shown(v))))?;
            let eta: [f64; 6] = eta.try_into().map_err(|e: Vec<f64>| {
                BadValue(format!("expected six numbers, got {}", e.len()))
            })?;
            s.agent.core.eta = eta.map(|x| x as f32);
            Ok(())
        },
    ),
    ("sil.co_adaptation.alpha_agent", "α_A", |s, v| {
        s.agent.core.alpha_a = unit(v)?;
        Ok(())
    }),
    ("sil.co_adaptation.alpha_human", "α_H", |s, v| {
        s.agent.core.alpha_h = unit(v)?;
        Ok(())
    }),
    (
        "sil.co_adaptation.influence_init_std",
        "σ of the influence matrices' start",
        |s, v| {
            s.agent.core.influence_sigma = unit(v)?;
            Ok(())
        },
    ),
    (
        "sil.co_adaptation.influence_matrix_lr",
        "the influence matrices' learning rate",
        |s, v| {
            s.agent.core.influence_lr = unit(v)?;
            Ok(())
        },
    ),
    ("sil.belief_init.human_confidence", "k^H₀", |s, v| {
        s.agent.core.k_h0 = unit(v)?;
        Ok(())
    }),
    ("sil.belief_init.agent_confidence", "k^A₀", |s, v| {
        s.agent.core.k_a0 = unit(v)?;
        Ok(())
    }),
    ("sil.belief_init.init_noise_std", "σ_init", |s, v| {
        s.agent.core.sigma_init = unit(v)?;
        Ok(())
    }),
    ("sil.alignment.misalignment_threshold", "τ_mis", |s, v| {
        s.agent.core.tau_mis = unit(v)?;
        Ok(())
    }),
    (
        "sil.uncertainty.enable_estimation",
        "uncertainty on or off (the no-uncertainty ablation)",
        |s, v| {
            s.agent.core.ablation.uncertainty = flag(v)?;
            Ok(())
        },
    ),
    ("sil.uncertainty.alpha_u", "α_u of U(x)", |s, v| {
        let a = unit(v)?;
        s.agent.core.uncertainty.alpha_u = a;
        s.agent.ensemble.uncertainty.alpha_u = a;
        Ok(())
    }),
    ("sil.uncertainty.beta_u", "β_u of U(x)", |s, v| {
        let b = unit(v)?;
        s.agent.core.uncertainty.beta_u = b;
        s.agent.ensemble.uncertainty.beta_u = b;
        Ok(())
    }),
    (
        "sil.uncertainty.uncertainty_threshold",
        "U above which the agent asks",
        |s, v| {
            let t = unit(v)?;
            s.agent.core.uncertainty.ask_above = t;
            s.agent.ensemble.uncertainty.ask_above = t;
            Ok(())
        },
    ),
    (
        "sil.uncertainty.ensemble_size",
        "K: the first K of the ensemble's temperatures",
        |s, v| {
            let k = count(v)?;
            let all = crate::config::AgentConfig::default().ensemble.temperatures;
            if k == 0 || k > all.len() {
                return Err(BadValue(format!("expected 1 to {}, got {k}", all.len())));
            }
            s.agent.ensemble.temperatures = all[..k].to_vec();
            Ok(())
        },
    ),
    (
        "memory.max_episodic_memory",
        "episodes kept per person",
        |s, v| {
            s.agent.memory.capacity = count(v)?.max(1);
            Ok(())
        },
    ),
    ("models.llm_name", "the LLM's model name", |s, v| {
        s.llm.model = text(v)?;
        Ok(())
    }),
    (
        "models.llm_endpoint",
        "the LLM's base URL (empty: the default)",
        |s, v| {
            let url = text(v)?;
            if !url.trim().is_empty() {
                s.llm.base_url = url.trim().trim_end_matches('/').to_string();
            }
            Ok(())
        },
    ),
    (
        "models.llm_api_key",
        "the LLM's key (empty: SIL_LLM_API_KEY or OPENAI_API_KEY)",
        |s, v| {
            let key = text(v)?;
            if !key.trim().is_empty() {
                s.llm.api_key = Some(key.trim().to_string());
            }
            Ok(())
        },
    ),
    ("models.llm_max_tokens", "the LLM's `max_tokens`", |s, v| {
        s.llm.max_tokens = u32::try_from(count(v)?).map_err(|e| BadValue(e.to_string()))?;
        Ok(())
    }),
    (
        "models.llm_timeout_seconds",
        "the LLM's answer timeout",
        |s, v| {
            s.llm.timeout = Duration::from_secs_f64(positive(v)?.min(3600.0));
            Ok(())
        },
    ),
    ("models.llm_max_retries", "the LLM's retries", |s, v| {
        s.llm.retries = u32::try_from(count(v)?).map_err(|e| BadValue(e.to_string()))?;
        Ok(())
    }),
    (
        "models.llm_retry_base_delay",
        "the LLM's first back-off",
        |s, v| {
            s.llm.backoff = Duration::from_secs_f64(number(v)?.clamp(0.0, 60.0));
            Ok(())
        },
    ),
    (
        "models.llm_provider",
        "any OpenAI-compatible provider (`--llm openai`)",
        |_, v| text(v).map(|_| ()),
    ),
];

/// An error in a `sil_config.yaml`.
#[derive(Debug, thiserror::Error)]
#[error("{path}: `{key}`: {detail}")]
pub struct ConfigError {
    /// The file.
    pub path: PathBuf,
    /// The dotted key (`speeds.maximum_speed`).
    pub key: String,
    /// What is wrong.
    pub detail: String,
}

/// A `sil_config.yaml`, its keys flattened to dotted paths.
#[derive(Debug, Clone)]
pub struct SilConfig {
    path: PathBuf,
    leaves: BTreeMap<String, Value>,
}

impl SilConfig {
    /// Reads and flattens the file (only its structure is checked here).
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let err = |key: &str, detail: String| ConfigError {
            path: path.to_path_buf(),
            key: key.to_string(),
            detail,
        };
        let text = std::fs::read_to_string(path).map_err(|e| err("", e.to_string()))?;
        Self::parse(&text, path)
    }

    /// Parses the text of `path`.
    pub fn parse(text: &str, path: &Path) -> Result<Self, ConfigError> {
        let root: Value = serde_yaml_ng::from_str(text).map_err(|e| ConfigError {
            path: path.to_path_buf(),
            key: String::new(),
            detail: e.to_string(),
        })?;
        if !root.is_mapping() {
            return Err(ConfigError {
                path: path.to_path_buf(),
                key: String::new(),
                detail: "the file is not a mapping of sections".into(),
            });
        }
        let mut leaves = BTreeMap::new();
        flatten("", &root, &mut leaves);
        Ok(Self {
            path: path.to_path_buf(),
            leaves,
        })
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The value at a dotted key (`topics.cmd_vel`), for settings read
    /// outside this crate (the ROS node's topic names).
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.leaves.get(key)
    }

    /// Applies every mapped key the file has to `settings`.
    pub fn apply(&self, settings: &mut Settings<'_>) -> Result<(), ConfigError> {
        for (key, _, set) in MAPPED {
            if let Some(v) = self.leaves.get(*key) {
                set(settings, v).map_err(|e| ConfigError {
                    path: self.path.clone(),
                    key: (*key).to_string(),
                    detail: e.0,
                })?;
            }
        }
        Ok(())
    }

    /// The keys this project has no setting for, in file order of sections
    /// (the places under `destinations` are not listed: the world reads them).
    pub fn ignored(&self) -> Vec<&str> {
        self.leaves
            .keys()
            .map(String::as_str)
            .filter(|k| !k.starts_with("destinations.") && *k != "destinations")
            .filter(|k| MAPPED.iter().all(|(m, _, _)| m != k))
            .collect()
    }
}

/// Dotted paths of the leaves under `v` (a list is a leaf).
fn flatten(prefix: &str, v: &Value, out: &mut BTreeMap<String, Value>) {
    match v {
        Value::Mapping(m) if !m.is_empty() => {
            for (k, child) in m {
                let key = match k {
                    Value::String(s) => s.clone(),
                    other => shown(other),
                };
                let path = if prefix.is_empty() {
                    key
                } else {
                    format!("{prefix}.{key}")
                };
                flatten(&path, child, out);
            }
        }
        _ => {
            out.insert(prefix.to_string(), v.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn authors() -> SilConfig {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../testdata/maps/sil-authors/sil_config.yaml");
        SilConfig::load(&path).unwrap()
    }

    #[test]
    fn the_authors_file_maps_onto_the_settings_and_lists_the_rest() {
        let c = authors();
        let mut agent = AgentConfig::default();
        let mut robot = RobotConfig::default();
        let mut llm = OpenAiConfig::default();
        c.apply(&mut Settings {
            agent: &mut agent,
            robot: &mut robot,
            llm: &mut llm,
        })
        .unwrap();
        assert_eq!(robot.default_linear_speed, 0.3);
        assert_eq!(robot.max_linear_speed, 1.0);
        assert_eq!(robot.max_angular_speed, 0.5);
        assert_eq!(robot.camera.fx, Some(1396.8));
        assert_eq!((robot.camera.width, robot.camera.height), (1921, 1921));
        assert_eq!(llm.model, "gpt-4o");
        assert_eq!(llm.max_tokens, 500);
        assert_eq!(llm.retries, 2);
        assert_eq!(agent.policy.max_clarifications, 1);
        assert_eq!(agent.memory.capacity, 20000);
        assert_eq!(agent.ensemble.temperatures.len(), 3);
        assert_eq!(agent.stop_words, AgentConfig::default().stop_words);
        assert!(agent.confirm_risky);
        assert_eq!(agent.core.uncertainty.alpha_u, 0.4);
        let ignored = c.ignored();
        for k in [
            "sil.encoder.dropout",
            "topics.cmd_vel",
            "speech.tts_engine",
            "debug.save_audio",
        ] {
            assert!(ignored.contains(&k), "{k} should be listed");
        }
        assert!(!ignored.iter().any(|k| k.starts_with("destinations")));
        assert!(!ignored.contains(&"speeds.maximum_speed"));
    }

    #[test]
    fn a_value_of_the_wrong_kind_is_an_error_naming_the_key() {
        let c = SilConfig::parse(
            "speeds:\n  maximum_speed: fast\n",
            Path::new("w/sil_config.yaml"),
        )
        .unwrap();
        let mut agent = AgentConfig::default();
        let mut robot = RobotConfig::default();
        let mut llm = OpenAiConfig::default();
        let err = c
            .apply(&mut Settings {
                agent: &mut agent,
                robot: &mut robot,
                llm: &mut llm,
            })
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("w/sil_config.yaml")
                && err.contains("`speeds.maximum_speed`")
                && err.contains("number"),
            "{err}"
        );
        let off = SilConfig::parse(
            "safety:\n  emergency_stop_enabled: false\n",
            Path::new("c.yaml"),
        )
        .unwrap();
        assert!(off
            .apply(&mut Settings {
                agent: &mut agent,
                robot: &mut robot,
                llm: &mut llm,
            })
            .is_err());
        assert!(SilConfig::parse("- 1\n- 2\n", Path::new("c.yaml")).is_err());
        // Stop words are added to the built-in ones.
        let extra = SilConfig::parse(
            "safety:\n  emergency_stop_keywords: [\"Basta\", \"stop\"]\n",
            Path::new("c.yaml"),
        )
        .unwrap();
        let mut agent = AgentConfig::default();
        extra
            .apply(&mut Settings {
                agent: &mut agent,
                robot: &mut robot,
                llm: &mut llm,
            })
            .unwrap();
        assert!(crate::safety::is_stop_with("basta!", &agent.stop_words));
        assert!(crate::safety::is_stop_with("freeze", &agent.stop_words));
        assert_eq!(agent.stop_words.len(), crate::safety::STOP_WORDS.len() + 1);
    }
}

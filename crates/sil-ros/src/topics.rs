//! The topic interface: the SIL authors' names by default, each one
//! overridable from the `topics:` section of their `sil_config.yaml`.

use serde_yaml_ng::Value;
use sil_agent::{BadValue, ConfigError, SilConfig};

/// Every topic and action the node uses.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    /// In: the human's utterance (std_msgs/String), one turn each.
    pub llm_input: String,
    /// Out: every reply.
    pub llm_output: String,
    /// Out: every reply, for a speech synthesiser.
    pub tts_text: String,
    /// Out: what the agent answers (replies only).
    pub sil_response: String,
    /// Out: clarification questions, JSON with their options.
    pub sil_clarification: String,
    /// In: explicit feedback, JSON.
    pub sil_feedback: String,
    /// In: `get_metrics`, `save_memory`, `reset_adaptation`.
    pub sil_command: String,
    /// Out: the node's status, JSON, at least every 10 s.
    pub sil_status: String,
    /// Out: each turn's metrics, JSON.
    pub sil_metrics: String,
    /// Out: each turn's beliefs, JSON.
    pub sil_beliefs: String,
    /// Out: every event of a turn, JSON (as `sil chat --json` prints them).
    pub sil_events: String,
    /// In: detections from an external detector, JSON.
    pub sil_detections: String,
    /// In: "stop", "halt", "cancel": stop now.
    pub emergency_stop: String,
    /// In: nav_msgs/Odometry.
    pub odom: String,
    /// Out: geometry_msgs/Twist.
    pub cmd_vel: String,
    /// The ROS 1 move_base action's namespace.
    pub move_base_action: String,
    /// The ROS 2 Nav2 action's name.
    pub navigate_to_pose: String,
    /// In: nav_msgs/OccupancyGrid (latched), when the map comes from a topic.
    pub map: String,
    /// In: tf2_msgs/TFMessage.
    pub tf: String,
    /// In: tf2_msgs/TFMessage, latched.
    pub tf_static: String,
}

impl Default for Topics {
    fn default() -> Self {
        let s = |x: &str| x.to_string();
        Self {
            llm_input: s("/llm_input"),
            llm_output: s("/llm_output"),
            tts_text: s("/tts_text"),
            sil_response: s("/sil_response"),
            sil_clarification: s("/sil_clarification"),
            sil_feedback: s("/sil_feedback"),
            sil_command: s("/sil_command"),
            sil_status: s("/sil_status"),
            sil_metrics: s("/sil_metrics"),
            sil_beliefs: s("/sil_beliefs"),
            sil_events: s("/sil_events"),
            sil_detections: s("/sil_detections"),
            emergency_stop: s("/emergency_stop"),
            odom: s("/odom"),
            cmd_vel: s("/cmd_vel"),
            move_base_action: s("move_base"),
            navigate_to_pose: s("navigate_to_pose"),
            map: s("/map"),
            tf: s("/tf"),
            tf_static: s("/tf_static"),
        }
    }
}

/// The `topics.*` keys of a `sil_config.yaml` this node reads.
pub const TOPIC_KEYS: &[&str] = &[
    "topics.llm_input",
    "topics.llm_output",
    "topics.tts_text",
    "topics.sil_response",
    "topics.sil_clarification",
    "topics.sil_feedback",
    "topics.sil_command",
    "topics.sil_status",
    "topics.sil_metrics",
    "topics.sil_beliefs",
    "topics.sil_events",
    "topics.sil_detections",
    "topics.emergency_stop",
    "topics.odom",
    "topics.cmd_vel",
    "topics.move_base_action",
    "topics.navigate_to_pose",
    "topics.map",
    "topics.tf",
    "topics.tf_static",
];

impl Topics {
    /// The defaults with every `topics.*` name `config` gives.
    pub fn from_config(config: &SilConfig) -> Result<Self, ConfigError> {
        let mut t = Self::default();
        for key in TOPIC_KEYS {
            let Some(v) = config.get(key) else { continue };
            let name = topic_name(v).map_err(|e| ConfigError {
                path: config.path().to_path_buf(),
                key: (*key).to_string(),
                detail: e.0,
            })?;
            *t.slot(key) = name;
        }
        Ok(t)
    }

    fn slot(&mut self, key: &str) -> &mut String {
        match key.trim_start_matches("topics.") {
            "llm_input" => &mut self.llm_input,
            "llm_output" => &mut self.llm_output,
            "tts_text" => &mut self.tts_text,
            "sil_response" => &mut self.sil_response,
            "sil_clarification" => &mut self.sil_clarification,
            "sil_feedback" => &mut self.sil_feedback,
            "sil_command" => &mut self.sil_command,
            "sil_status" => &mut self.sil_status,
            "sil_metrics" => &mut self.sil_metrics,
            "sil_beliefs" => &mut self.sil_beliefs,
            "sil_events" => &mut self.sil_events,
            "sil_detections" => &mut self.sil_detections,
            "emergency_stop" => &mut self.emergency_stop,
            "odom" => &mut self.odom,
            "cmd_vel" => &mut self.cmd_vel,
            "move_base_action" => &mut self.move_base_action,
            "navigate_to_pose" => &mut self.navigate_to_pose,
            "map" => &mut self.map,
            "tf" => &mut self.tf,
            _ => &mut self.tf_static,
        }
    }
}

/// A topic name: non-empty, ROS graph-resource characters only.
fn topic_name(v: &Value) -> Result<String, BadValue> {
    let s = v
        .as_str()
        .ok_or_else(|| BadValue("expected a topic name".into()))?
        .trim();
    let valid = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '/' | '_' | '~'))
        && !s.contains("//")
        && !s.ends_with('/')
        && s.trim_start_matches(['/', '~'])
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic());
    if valid {
        Ok(s.to_string())
    } else {
        Err(BadValue(format!(
            "{s:?} is not a topic name (letters, digits, `_` and `/`, starting with a letter)"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_authors_file_gives_their_names_and_a_bad_name_is_an_error() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../testdata/maps/sil-authors/sil_config.yaml");
        let c = SilConfig::load(&path).unwrap();
        let t = Topics::from_config(&c).unwrap();
        assert_eq!(t, Topics::default());
        let c = SilConfig::parse(
            "topics:\n  cmd_vel: /robot1/cmd_vel\n  odom: \"odom filtered\"\n",
            Path::new("x.yaml"),
        )
        .unwrap();
        let e = Topics::from_config(&c).unwrap_err().to_string();
        assert!(
            e.contains("`topics.odom`") && e.contains("not a topic name"),
            "{e}"
        );
        let c =
            SilConfig::parse("topics:\n  cmd_vel: /robot1/cmd_vel\n", Path::new("x.yaml")).unwrap();
        assert_eq!(Topics::from_config(&c).unwrap().cmd_vel, "/robot1/cmd_vel");
    }
}

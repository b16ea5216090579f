//! The emergency-stop topic in the message types robots use for it.
//!
//! `/emergency_stop` is read whatever its publishers' type is among
//! `std_msgs/Bool`, `std_msgs/Empty` and `std_msgs/String`:
//!
//! | type | message | meaning |
//! |---|---|---|
//! | `std_msgs/Bool` | `true` | stop, and stay stopped ([`Signal::Engage`]) until a `false` |
//! | `std_msgs/Bool` | `false` | release a stop a `true` engaged ([`Signal::Release`]); nothing else |
//! | `std_msgs/Empty` | — | stop now ([`Signal::Stop`]); the next command may move again |
//! | `std_msgs/String` | any text | stop now ([`Signal::Stop`]), the text is the reason |
//!
//! A publisher of any other type makes the topic unreadable: the base is
//! held (nothing moves) until no such publisher is left, and the node says
//! why on the log, `/sil_events` and `/sil_status`. A message whose bytes
//! do not fit its type is a stop: a damaged e-stop never lets the robot go.
//!
//! Each middleware learns the publishers' types its own way — ROS 1 from
//! the connection headers and the master, ROS 2 from discovery — and keeps
//! them in one [`Publishers`] table.

use std::collections::BTreeMap;
use std::sync::Mutex;

/// What an emergency-stop message asks for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Signal {
    /// Stop now (Empty, String, a damaged message); the reason.
    Stop(String),
    /// Stop and stay stopped until released (Bool `true`).
    Engage,
    /// Release an engaged stop (Bool `false`).
    Release,
}

/// The e-stop message types this node reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `std_msgs/Bool`.
    Bool,
    /// `std_msgs/Empty`.
    Empty,
    /// `std_msgs/String`.
    String,
}

impl Kind {
    /// Every kind, in the order subscriptions are made.
    pub const ALL: [Kind; 3] = [Kind::Bool, Kind::Empty, Kind::String];

    /// The message's name in its package (`Bool`).
    pub fn name(self) -> &'static str {
        match self {
            Kind::Bool => "Bool",
            Kind::Empty => "Empty",
            Kind::String => "String",
        }
    }

    /// The kind of a ROS 1 type name (`std_msgs/Bool`).
    pub fn from_ros1(type_name: &str) -> Option<Kind> {
        Kind::ALL
            .into_iter()
            .find(|k| type_name == format!("std_msgs/{}", k.name()))
    }

    /// The kind of a DDS type name as ROS 2 writes it
    /// (`std_msgs::msg::dds_::Bool_`).
    pub fn from_dds(type_name: &str) -> Option<Kind> {
        Kind::ALL
            .into_iter()
            .find(|k| type_name == format!("std_msgs::msg::dds_::{}_", k.name()))
    }

    /// Reads a ROS 1 message body (TCPROS, little-endian, no length prefix).
    pub fn decode_ros1(self, body: &[u8]) -> Signal {
        match self {
            Kind::Bool => match body {
                [0] => Signal::Release,
                [_] => Signal::Engage,
                _ => damaged("std_msgs/Bool", body.len()),
            },
            Kind::Empty => Signal::Stop(String::new()),
            Kind::String => match ros1_string(body) {
                Some(text) => Signal::Stop(text),
                None => damaged("std_msgs/String", body.len()),
            },
        }
    }

    /// What a message of this kind means, decoded already (ROS 2).
    pub fn signal(self, value: Decoded) -> Signal {
        match (self, value) {
            (Kind::Bool, Decoded::Bool(false)) => Signal::Release,
            (Kind::Bool, Decoded::Bool(true)) => Signal::Engage,
            (_, Decoded::Text(t)) => Signal::Stop(t),
            _ => Signal::Stop(String::new()),
        }
    }
}

/// A ROS 2 e-stop message as its subscription decoded it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Decoded {
    /// A `std_msgs/Bool`.
    Bool(bool),
    /// A `std_msgs/Empty`.
    Empty,
    /// A `std_msgs/String`.
    Text(String),
}

fn damaged(type_name: &str, len: usize) -> Signal {
    Signal::Stop(format!(
        "a {type_name} message of {len} bytes that does not fit its type"
    ))
}

/// A TCPROS string: a little-endian u32 length, then that many bytes.
fn ros1_string(body: &[u8]) -> Option<String> {
    let (len, rest) = body.split_first_chunk::<4>()?;
    let len = u32::from_le_bytes(*len) as usize;
    (rest.len() == len).then(|| String::from_utf8_lossy(rest).into_owned())
}

/// Reads a ROS 1 body whose publisher's type is not known yet (its
/// connection header may come after its first message): always a
/// momentary stop, never a hold nor a release, with the text when the body
/// reads as a string.
pub fn decode_ros1_unknown(body: &[u8]) -> Signal {
    Signal::Stop(ros1_string(body).unwrap_or_default())
}

/// The e-stop topic's publishers and their types, as the middleware saw
/// them (a ROS 1 caller id or a DDS writer's GUID, with the type's name).
#[derive(Debug, Default)]
pub struct Publishers {
    by_id: Mutex<BTreeMap<String, String>>,
}

impl Publishers {
    fn map(&self) -> std::sync::MutexGuard<'_, BTreeMap<String, String>> {
        self.by_id.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Records publisher `id` of type `type_name`.
    pub fn insert(&self, id: &str, type_name: &str) {
        self.map().insert(id.to_string(), type_name.to_string());
    }

    /// Forgets publisher `id`.
    pub fn remove(&self, id: &str) {
        self.map().remove(id);
    }

    /// Keeps only the publishers `keep` says are still there.
    pub fn retain(&self, keep: impl Fn(&str) -> bool) {
        self.map().retain(|id, _| keep(id));
    }

    /// The type of publisher `id`, when known.
    pub fn type_of(&self, id: &str) -> Option<String> {
        self.map().get(id).cloned()
    }

    /// Why the topic cannot be read (a publisher of a type no [`Kind`]
    /// names, by `kind_of`), or None when every publisher is readable.
    pub fn unreadable(&self, kind_of: fn(&str) -> Option<Kind>) -> Option<String> {
        let map = self.map();
        let mut bad: Vec<&str> = map
            .values()
            .filter(|t| kind_of(t).is_none())
            .map(String::as_str)
            .collect();
        bad.sort_unstable();
        bad.dedup();
        (!bad.is_empty()).then(|| {
            format!(
                "a publisher sends {}, which I cannot read as an emergency stop \
                 (std_msgs/Bool, Empty or String)",
                bad.join(", ")
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ros1_text(s: &str) -> Vec<u8> {
        let mut v = (s.len() as u32).to_le_bytes().to_vec();
        v.extend_from_slice(s.as_bytes());
        v
    }

    #[test]
    fn each_type_reads_as_the_table_says() {
        assert_eq!(Kind::Bool.decode_ros1(&[1]), Signal::Engage);
        assert_eq!(Kind::Bool.decode_ros1(&[0]), Signal::Release);
        assert_eq!(Kind::Empty.decode_ros1(&[]), Signal::Stop(String::new()));
        assert_eq!(
            Kind::String.decode_ros1(&ros1_text("stop")),
            Signal::Stop("stop".into())
        );
        assert_eq!(Kind::Bool.signal(Decoded::Bool(true)), Signal::Engage);
        assert_eq!(Kind::Bool.signal(Decoded::Bool(false)), Signal::Release);
        assert_eq!(
            Kind::Empty.signal(Decoded::Empty),
            Signal::Stop(String::new())
        );
        assert_eq!(
            Kind::String.signal(Decoded::Text("halt".into())),
            Signal::Stop("halt".into())
        );
    }

    #[test]
    fn a_damaged_message_is_a_stop_never_a_release() {
        for body in [&[][..], &[0, 0], &[1, 2, 3]] {
            assert!(matches!(Kind::Bool.decode_ros1(body), Signal::Stop(_)));
        }
        for body in [&[][..], &[5, 0, 0, 0, b'a'], &[1, 0]] {
            assert!(matches!(Kind::String.decode_ros1(body), Signal::Stop(_)));
        }
        // Unknown publisher: a stop, never a release nor a hold.
        assert_eq!(decode_ros1_unknown(&[0]), Signal::Stop(String::new()));
        assert_eq!(decode_ros1_unknown(&[1]), Signal::Stop(String::new()));
        assert_eq!(decode_ros1_unknown(&[]), Signal::Stop(String::new()));
        assert_eq!(
            decode_ros1_unknown(&ros1_text("x")),
            Signal::Stop("x".into())
        );
    }

    #[test]
    fn type_names_of_both_middlewares() {
        assert_eq!(Kind::from_ros1("std_msgs/Bool"), Some(Kind::Bool));
        assert_eq!(Kind::from_ros1("std_msgs/Int32"), None);
        assert_eq!(
            Kind::from_dds("std_msgs::msg::dds_::Empty_"),
            Some(Kind::Empty)
        );
        assert_eq!(Kind::from_dds("std_msgs::msg::dds_::Int8_"), None);
    }

    #[test]
    fn an_unreadable_publisher_is_named_until_it_leaves() {
        let p = Publishers::default();
        p.insert("/a", "std_msgs/Bool");
        assert_eq!(p.unreadable(Kind::from_ros1), None);
        p.insert("/b", "std_msgs/Int32");
        let why = p.unreadable(Kind::from_ros1).unwrap();
        assert!(why.contains("std_msgs/Int32"), "{why}");
        p.retain(|id| id != "/b");
        assert_eq!(p.unreadable(Kind::from_ros1), None);
        assert_eq!(p.type_of("/a").as_deref(), Some("std_msgs/Bool"));
    }
}

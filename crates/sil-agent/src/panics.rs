//! Turns that panic: caught and described, so that a server, a ROS node or
//! the bench can stop the robot, say what broke and go on.

use crate::{Agent, Error, EventSink, Result, TurnReport};
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What a panic's payload says (`panic!`'s message), or "unknown panic".
pub fn panic_text(payload: &(dyn Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown panic".into())
}

impl Agent {
    /// [`Agent::turn`], with a panic inside it caught: [`Error::Panicked`]
    /// with what it said, for the caller to stop the robot and tell the
    /// person (a turn reports every other failure in its report). The agent
    /// stays usable for the next turn.
    pub fn turn_catching_panics(
        &mut self,
        text: &str,
        sink: &mut dyn EventSink,
    ) -> Result<TurnReport> {
        catch_unwind(AssertUnwindSafe(|| self.turn(text, sink)))
            .map_err(|p| Error::Panicked(panic_text(&*p)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_payload_says_its_message() {
        let caught = |f: fn()| catch_unwind(f).map_err(|p| panic_text(&*p)).unwrap_err();
        assert_eq!(caught(|| panic!("plain")), "plain");
        assert_eq!(caught(|| panic!("formatted {}", 2)), "formatted 2");
        assert_eq!(caught(|| std::panic::panic_any(7_u8)), "unknown panic");
    }
}

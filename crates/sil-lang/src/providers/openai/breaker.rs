//! A circuit breaker for a server that may be down: after a failure the
//! server is skipped for a back-off period (doubled for each further
//! failure up to a ceiling), then one request probes it; a success closes
//! the circuit again.

use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Why the breaker holds a request back.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub(crate) struct Skipped(String);

/// The breaker's state, shared by the ensemble's concurrent members.
#[derive(Debug)]
pub(crate) struct Breaker {
    base: Duration,
    max: Duration,
    state: Mutex<State>,
}

#[derive(Debug, Default)]
struct State {
    /// Failures in a row.
    failures: u32,
    /// Until when requests are not sent.
    open_until: Option<Instant>,
    /// Why the last request failed.
    last_error: String,
    /// A probe is in flight (other members do not wait on it).
    probing: bool,
}

impl Breaker {
    /// A closed breaker that backs off `base` after a failure, at most `max`.
    pub(crate) fn new(base: Duration, max: Duration) -> Self {
        Self {
            base,
            max: max.max(base),
            state: Mutex::new(State::default()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, State> {
        // A panic while holding the lock leaves plain data behind.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Whether a request may be sent now; the error says why not.
    pub(crate) fn admit(&self) -> Result<(), Skipped> {
        let mut s = self.lock();
        let Some(until) = s.open_until else {
            return Ok(());
        };
        let now = Instant::now();
        if now < until {
            let left = until - now;
            return Err(Skipped(format!(
                "skipped: it failed {} time(s) in a row (last: {}); asking it again in {:.0} s",
                s.failures,
                s.last_error,
                left.as_secs_f64().ceil()
            )));
        }
        if s.probing {
            return Err(Skipped(format!(
                "skipped while another request checks whether it is back (last: {})",
                s.last_error
            )));
        }
        s.probing = true;
        Ok(())
    }

    /// The server answered.
    pub(crate) fn success(&self) {
        *self.lock() = State::default();
    }

    /// The server failed with `why`.
    pub(crate) fn failure(&self, why: &str) {
        let mut s = self.lock();
        if s.open_until.is_some_and(|u| Instant::now() < u) {
            // A concurrent request failed at the same time: one failure.
            return;
        }
        s.failures = s.failures.saturating_add(1);
        let factor = 2u32.saturating_pow(s.failures.saturating_sub(1).min(16));
        let wait = self.base.saturating_mul(factor).min(self.max);
        s.open_until = Some(Instant::now() + wait);
        s.last_error = why.chars().take(200).collect();
        s.probing = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failure_opens_the_circuit_until_the_back_off_ends() {
        let b = Breaker::new(Duration::from_millis(40), Duration::from_millis(100));
        assert!(b.admit().is_ok());
        b.failure("timed out");
        let e = b.admit().unwrap_err();
        assert!(e.to_string().contains("timed out"), "{e}");
        std::thread::sleep(Duration::from_millis(50));
        // One probe goes through; others are skipped meanwhile.
        assert!(b.admit().is_ok());
        assert!(b.admit().is_err());
        b.failure("timed out");
        // The back-off doubled: still open after the first period.
        std::thread::sleep(Duration::from_millis(50));
        assert!(b.admit().is_err());
        std::thread::sleep(Duration::from_millis(40));
        assert!(b.admit().is_ok());
        b.success();
        assert!(b.admit().is_ok());
        // Failures of concurrent requests count once.
        b.failure("refused");
        b.failure("refused");
        std::thread::sleep(Duration::from_millis(45));
        assert!(b.admit().is_ok());
    }
}

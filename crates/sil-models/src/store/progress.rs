//! Progress reporting for long model-store operations (indicatif bars on a
//! terminal, plain lines otherwise so logs still tell what happened).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// Where progress goes.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    mode: Mode,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Hidden,
    Stderr { terminal: bool },
}

impl Progress {
    /// Bars on stderr when it is a terminal, one line per stage otherwise.
    pub fn stderr() -> Self {
        Self {
            mode: Mode::Stderr {
                terminal: std::io::stderr().is_terminal(),
            },
        }
    }

    /// No output at all.
    pub fn hidden() -> Self {
        Self { mode: Mode::Hidden }
    }

    /// Prints one line of status.
    pub fn line(&self, msg: &str) {
        if self.mode != Mode::Hidden {
            eprintln!("{msg}");
        }
    }

    /// A byte-counting bar of `len` bytes.
    pub fn bytes(&self, len: u64, msg: &str) -> ProgressBar {
        let bar = self.bar(ProgressBar::new(len), msg);
        bar.set_style(
            ProgressStyle::with_template(
                "{msg:<32} [{bar:30}] {bytes:>10}/{total_bytes:<10} {bytes_per_sec:>12} {eta:>4}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        bar.set_message(msg.to_string());
        bar
    }

    /// A spinner for a step of unknown length.
    pub fn spinner(&self, msg: &str) -> ProgressBar {
        let bar = self.bar(ProgressBar::new_spinner(), msg);
        bar.set_style(
            ProgressStyle::with_template("{spinner} {msg} ({elapsed})")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        bar.set_message(msg.to_string());
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
        bar
    }

    /// Draws `bar` on a terminal; elsewhere hides it and prints `msg` as a line.
    fn bar(&self, bar: ProgressBar, msg: &str) -> ProgressBar {
        if self.mode == (Mode::Stderr { terminal: true }) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        } else {
            bar.set_draw_target(ProgressDrawTarget::hidden());
            self.line(msg);
        }
        bar
    }
}

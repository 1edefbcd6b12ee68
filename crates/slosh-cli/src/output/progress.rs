//! A one-line progress bar on stderr, drawn only when stderr is a terminal, so logs, pipes and tests see nothing
//! extra. Hand-written: a counter and a carriage return do not justify a dependency.
//!
//! Work goes in phases (the flight, the closed loop, the files), each with its own count; once a phase has run for a
//! second the bar adds the time left in it, extrapolated from its rate so far.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Redraws at most this often: a terminal cannot show more, and each redraw is a system call.
const REDRAW: Duration = Duration::from_millis(50);
const WIDTH: usize = 30;

#[derive(Debug)]
pub struct Progress {
    total: usize,
    done: usize,
    enabled: bool,
    drawn: Option<Instant>,
    /// When the current phase began, for its time left.
    phase_began: Instant,
}

impl Progress {
    pub fn new(total: usize) -> Self {
        Progress {
            total: total.max(1),
            done: 0,
            enabled: std::io::stderr().is_terminal(),
            drawn: None,
            phase_began: Instant::now(),
        }
    }

    /// Starts a phase of `total` items.
    pub fn phase(&mut self, total: usize) {
        self.total = total.max(1);
        self.done = 0;
        self.phase_began = Instant::now();
    }

    /// Marks `what` as the item now being worked on, `done` items finished before it.
    pub fn at(&mut self, done: usize, what: &str) {
        self.done = done.min(self.total);
        if !self.enabled || self.drawn.is_some_and(|t| t.elapsed() < REDRAW) {
            return;
        }
        self.drawn = Some(Instant::now());
        let filled = WIDTH * self.done / self.total;
        let _ = write!(
            std::io::stderr(),
            "\r\x1b[2K[{}{}] {}/{} {what}{}",
            "#".repeat(filled),
            " ".repeat(WIDTH - filled),
            self.done,
            self.total,
            self.time_left()
        );
    }

    /// ", about N s left" once the phase has run a second and done something.
    fn time_left(&self) -> String {
        let elapsed = self.phase_began.elapsed().as_secs_f64();
        if elapsed < 1.0 || self.done == 0 {
            return String::new();
        }
        let left = elapsed * (self.total - self.done) as f64 / self.done as f64;
        format!(", about {left:.0} s left")
    }

    /// For work whose size is known only once it has begun (the figures, after the flight).
    pub fn set_total(&mut self, total: usize) {
        self.total = total.max(1);
    }

    pub fn total(&self) -> usize {
        self.total
    }
}

impl Drop for Progress {
    /// Clears the bar, on success and on error alike, so the summary or the error line starts clean.
    fn drop(&mut self) {
        if self.enabled && self.drawn.is_some() {
            let _ = write!(std::io::stderr(), "\r\x1b[2K");
        }
    }
}

//! A one-line progress bar on stderr, drawn only when stderr is a terminal, so logs, pipes and tests see nothing
//! extra. Hand-written: a counter and a carriage return do not justify a dependency.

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
    started: Instant,
}

impl Progress {
    pub fn new(total: usize) -> Self {
        Progress {
            total: total.max(1),
            done: 0,
            enabled: std::io::stderr().is_terminal(),
            drawn: None,
            started: Instant::now(),
        }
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
            self.eta()
        );
    }

    /// ", about N s left" at the rate so far, once something is done.
    fn eta(&self) -> String {
        if self.done == 0 || self.done >= self.total {
            return String::new();
        }
        let per_item = self.started.elapsed().as_secs_f64() / self.done as f64;
        let left = per_item * (self.total - self.done) as f64;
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

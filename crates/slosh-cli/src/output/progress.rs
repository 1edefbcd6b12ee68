//! A one-line progress bar on stderr, drawn only when stderr is a terminal, so logs, pipes and tests see nothing
//! extra. Hand-written: a counter and a carriage return do not justify a dependency.
//!
//! Work goes in phases (the flight, the closed loop, the files), each with its own count; once a phase has run for a
//! second the bar adds the time left in it, extrapolated from its rate so far, or, while nothing of it is counted
//! yet (one long library call), the time it has taken. A ticker thread redraws the line twice a second, so that
//! every phase longer than a second moves even when its count does not.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Redraws at most this often: a terminal cannot show more, and each redraw is a system call.
const REDRAW: Duration = Duration::from_millis(50);
/// The ticker's period: often enough that the seconds count visibly, rarely enough to cost nothing.
const TICK: Duration = Duration::from_millis(500);
const WIDTH: usize = 30;

#[derive(Debug)]
struct State {
    total: usize,
    done: usize,
    what: String,
    drawn: Option<Instant>,
    /// When the current phase began, for its time left.
    phase_began: Instant,
}

#[derive(Debug)]
pub struct Progress {
    state: Arc<Mutex<State>>,
    enabled: bool,
    stop: Arc<AtomicBool>,
    ticker: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    pub fn new(total: usize) -> Self {
        let enabled = std::io::stderr().is_terminal();
        let state = Arc::new(Mutex::new(State {
            total: total.max(1),
            done: 0,
            what: String::new(),
            drawn: None,
            phase_began: Instant::now(),
        }));
        let stop = Arc::new(AtomicBool::new(false));
        let ticker = enabled.then(|| {
            let (state, stop) = (Arc::clone(&state), Arc::clone(&stop));
            std::thread::spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    std::thread::park_timeout(TICK);
                    if stop.load(Ordering::Relaxed) {
                        break;
                    }
                    if let Ok(mut state) = state.lock()
                        && state.drawn.is_some()
                    {
                        state.draw();
                    }
                }
            })
        });
        Progress {
            state,
            enabled,
            stop,
            ticker,
        }
    }

    fn with<T>(&self, f: impl FnOnce(&mut State) -> T) -> T {
        let mut state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut state)
    }

    /// Starts a phase of `total` items.
    pub fn phase(&mut self, total: usize) {
        self.with(|s| {
            s.total = total.max(1);
            s.done = 0;
            s.phase_began = Instant::now();
        });
    }

    /// Marks `what` as the item now being worked on, `done` items finished before it. Drawn at once when it begins
    /// a new kind of work ([`kind`]: the flight, the tables, the figures, the report), however soon after the last
    /// redraw, so that every stage shows; within a kind at most every [`REDRAW`].
    pub fn at(&mut self, done: usize, what: &str) {
        let enabled = self.enabled;
        self.with(|s| {
            s.done = done.min(s.total);
            let new_kind = kind(&s.what) != kind(what);
            if s.what != what {
                s.what = what.to_string();
            }
            if enabled && (new_kind || s.drawn.is_none_or(|t| t.elapsed() >= REDRAW)) {
                s.draw();
            }
        });
    }

    /// For work whose size is known only once it has begun (the figures, after the flight).
    pub fn set_total(&mut self, total: usize) {
        self.with(|s| s.total = total.max(1));
    }

    pub fn total(&self) -> usize {
        self.with(|s| s.total)
    }
}

impl State {
    fn draw(&mut self) {
        self.drawn = Some(Instant::now());
        let text = line(
            self.done,
            self.total,
            &self.what,
            self.phase_began.elapsed(),
        );
        let _ = write!(std::io::stderr(), "\r\x1b[2K{text}");
    }
}

/// The kind of work an item names: its text up to the first `/` (`plots/wave` and `plots/force` are one kind).
fn kind(what: &str) -> &str {
    what.split('/').next().unwrap_or(what)
}

/// The bar's text for `done` of `total` items of a phase that has run `elapsed`: after a second, the time left at
/// the phase's rate so far, or the time taken while nothing is counted yet.
fn line(done: usize, total: usize, what: &str, elapsed: Duration) -> String {
    let filled = WIDTH * done / total;
    let elapsed_s = elapsed.as_secs_f64();
    let time = if elapsed_s < 1.0 {
        String::new()
    } else if done == 0 {
        format!(", {elapsed_s:.0} s so far")
    } else {
        let left = elapsed_s * (total - done) as f64 / done as f64;
        format!(", about {left:.0} s left")
    };
    format!(
        "[{}{}] {done}/{total} {what}{time}",
        "#".repeat(filled),
        " ".repeat(WIDTH - filled),
    )
}

impl Drop for Progress {
    /// Stops the ticker and clears the bar, on success and on error alike, so the summary or the error line starts
    /// clean.
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(ticker) = self.ticker.take() {
            ticker.thread().unpark();
            let _ = ticker.join();
        }
        if self.enabled && self.with(|s| s.drawn.is_some()) {
            let _ = write!(std::io::stderr(), "\r\x1b[2K");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_are_one_kind_of_work_and_the_report_another() {
        assert_eq!(kind("plots/wave"), kind("plots/force"));
        assert_ne!(kind("plots/force"), kind("report.html"));
        assert_ne!(kind("flying"), kind("closed loop"));
    }

    #[test]
    fn no_time_in_the_first_second() {
        let text = line(3, 10, "plots/a", Duration::from_millis(900));
        assert_eq!(text, format!("[#########{}] 3/10 plots/a", " ".repeat(21)));
    }

    #[test]
    fn a_phase_with_nothing_counted_shows_its_time_so_far() {
        assert!(
            line(0, 1, "flying", Duration::from_millis(2400)).ends_with("0/1 flying, 2 s so far")
        );
    }

    #[test]
    fn time_left_is_extrapolated_from_the_phases_rate() {
        // 4 of 10 in 2 s: 6 more at 0.5 s each.
        assert!(line(4, 10, "closed loop", Duration::from_secs(2)).ends_with(", about 3 s left"));
    }
}

//! The bytes `slosh stability`'s tables will take (stability.csv, poles.csv, stability.json), counted after the
//! closed-loop analysis and before any file is written, so that a sweep whose tables would exceed the output budget
//! (20 GB, or `SLOSH_OUTPUT_BYTES` with a unit) is refused whole. The tables grow with the analysed points; report.html
//! and the figures do not.
//!
//! Each file is counted by its own writer ([`crate::output::byte_count`]): the file of no points (its header; for
//! stability.json the summaries and the skipped times, written whole), and the mean bytes of a point over
//! [`SAMPLE_POINTS`] analysed points spread evenly over the sweep (every point when there are fewer).
//!
//! The count runs after the analysis, not before it from the number of output times and a bound on a point's
//! bytes: a point's text is its numbers' (each 1 to 24 characters in shortest round-trip form) and its closed-loop
//! poles and crossovers, whose number only the analysis finds. A bound before it, every number at 24 characters,
//! is 1.55 times the written size of voyager-1973's tables at 1 s (poles.csv 1.97 times, its numbers averaging 11
//! characters), before any bound on the crossovers, and would refuse sweeps that fit. Counting after costs the
//! analysis of a sweep that is then refused; the memory budget, checked before the analysis
//! ([`crate::input::memory::check_points`]), refuses first at the default budgets any step fine enough to fill 20 GB
//! of tables (a point held takes about 3.4 kB, a third of the 11.7 kB it writes, and the memory budget, 2 GB, is a
//! tenth of the output's).

use std::io;

use slosh::control::{StabilityPoint, StabilitySweep};
use slosh::mission::Mission;

use super::summary::ManeuverStability;
use super::tables::{write_poles_csv, write_stability_csv, write_stability_json};
use crate::input::CliError;
use crate::input::memory::{self, OUTPUT_BYTES_VAR, format_bytes};
use crate::output::byte_count::{self, Counter};

/// Analysed points written to count a point's bytes.
pub const SAMPLE_POINTS: usize = 2000;

/// The counted bytes of a sample of points are raised by this factor, which covers the spread of the numbers'
/// lengths between the sample and the whole sweep (the CLI test of the count against the written files).
pub const MARGIN: f64 = 1.02;

/// The counted sizes of stability.csv, poles.csv and stability.json, bytes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableBytes {
    pub csv: f64,
    pub poles: f64,
    pub json: f64,
}

impl TableBytes {
    pub fn total(&self) -> f64 {
        self.csv + self.poles + self.json
    }
}

/// The bytes the three tables of `result` will take.
pub fn count(
    mission: &Mission,
    result: &StabilitySweep,
    summaries: &[ManeuverStability],
) -> io::Result<TableBytes> {
    let all = result.points.len();
    let sample: Vec<StabilityPoint> = byte_count::sample(all, SAMPLE_POINTS)
        .into_iter()
        .map(|i| result.points[i].clone())
        .collect();
    let n_modes = result.timeline.n_modes;
    let file = |write: &dyn Fn(&mut Counter, &[StabilityPoint]) -> io::Result<()>| {
        let header = byte_count::counted(|out| write(out, &[]))?;
        let sampled = byte_count::counted(|out| write(out, &sample))?;
        io::Result::Ok(byte_count::scaled(
            header,
            sampled,
            sample.len(),
            all,
            MARGIN,
        ))
    };
    Ok(TableBytes {
        csv: file(&|out, points| write_stability_csv(out, mission, n_modes, points))?,
        poles: file(&|out, points| write_poles_csv(out, mission, points))?,
        json: file(&|out, points| write_stability_json(out, mission, result, summaries, points))?,
    })
}

/// Refuses, before any file is written, a sweep whose tables would exceed the output budget
/// ([`memory::output_bytes`]); the error names `--step` and its text `step_text`.
pub fn check(
    mission: &Mission,
    result: &StabilitySweep,
    summaries: &[ManeuverStability],
    step_text: &str,
) -> Result<(), CliError> {
    let budget = memory::output_bytes()?;
    let bytes = count(mission, result, summaries)?;
    if bytes.total() <= budget {
        return Ok(());
    }
    Err(CliError::input(
        "--step",
        step_text,
        format!(
            "the sweep's {} analysed points would write about {} (stability.csv {}, poles.csv {}, stability.json \
             {}); at most {} ({OUTPUT_BYTES_VAR}): use a coarser step",
            result.points.len(),
            format_bytes(bytes.total()),
            format_bytes(bytes.csv),
            format_bytes(bytes.poles),
            format_bytes(bytes.json),
            format_bytes(budget)
        ),
    ))
}

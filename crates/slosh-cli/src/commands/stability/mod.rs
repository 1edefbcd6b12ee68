//! `slosh stability`: the closed loop of vehicle, slosh and autopilot over a mission; tables, JSON, plots and a
//! report, all or nothing.

mod output_size;
pub mod plots;
mod report;
mod summary;
mod tables;

use report::report;
pub use report::section;
pub use summary::{ManeuverStability, summaries, warnings, worst_numbers};
use tables::write_data;

use std::io::Write;
use std::path::Path;

use slosh::control::{
    Autopilot, ControlError, Sampling, StabilityOptions, StabilitySweep, VehicleGeometry,
    sweep_flown_sampled,
};
use slosh::mission::{FlyOptions, Mission, MissionError};

use crate::args::StabilityArgs;
use crate::input::flight::{fly_options, load_autopilot, load_mission};
use crate::input::{CliError, memory, ranges};
use crate::output::Staged;
use crate::output::progress::Progress;
use crate::plot;

const DEFAULT_PRESET: &str = "voyager-1973";

pub fn run(args: &StabilityArgs) -> Result<(), CliError> {
    ranges::modes(
        args.modes,
        ranges::CLOSED_LOOP_MAX_MODES,
        "each output time is a closed-loop eigenproblem whose cost grows as the cube of the modes",
    )?;
    crate::input::output_dir("--out", &args.out)?;
    let fly = fly_options(&args.step, args.modes)?;
    let mission = load_mission(
        args.mission.as_deref(),
        args.preset.as_deref(),
        Some(DEFAULT_PRESET),
    )?;
    let autopilot = load_autopilot(
        args.mission.as_deref(),
        args.preset.as_deref(),
        Some(DEFAULT_PRESET),
        &mission,
    )?;
    let Some(autopilot) = autopilot else {
        return Err(CliError::Mission(MissionError::At {
            file: mission.source.clone(),
            line: 1,
            column: 1,
            field: "autopilot".into(),
            problem: "missing: the file has no [autopilot] table, and the closed-loop analysis needs the \
                      autopilot's gains (docs/mission-file.md)"
                .into(),
        }));
    };
    // Before any work: refuses an --out that slosh may not replace, and repairs what a killed run left there.
    let staged = Staged::begin(&args.out)?;
    let mut progress = Progress::new(0);
    progress.at(0, "flying");
    let result = analyse_mission(&mission, &autopilot, fly, &args.step, &mut progress)?;
    let summaries = summaries(&mission, &result);
    // Before the figures and any file: tables over the output budget are refused whole.
    output_size::check(&mission, &result, &summaries, &args.step)?;
    let figures = plots::figures(&mission, &result);
    // The data files a phase of their own, so that the figures' time left is extrapolated from figures alone.
    progress.phase(1);
    progress.at(0, "stability.csv, poles.csv, stability.json");
    write_data(staged.dir(), &mission, &result, &summaries)
        .map_err(crate::output::io(staged.dir()))?;
    progress.phase(figures.len() + 1);
    for (f, figure) in figures.iter().enumerate() {
        progress.at(f, &format!("plots/{}", figure.stem));
        plot::write_svg_and_png(
            &figure.figure,
            &staged.path(&format!("plots/{}.svg", figure.stem))?,
        )?;
    }
    progress.at(progress.total() - 1, "report.html");
    let warnings = warnings(&summaries, &result.autopilot);
    let html = report(&mission, &result, &summaries, &figures, &warnings).to_html()?;
    staged.write("report.html", html)?;
    staged.commit()?;
    drop(progress);
    if args.json {
        let mut out = std::io::stdout().lock();
        serde_json::to_writer_pretty(&mut out, &summaries).map_err(std::io::Error::from)?;
        writeln!(out)?;
        return Ok(());
    }
    print_summary(
        &mut std::io::stdout().lock(),
        &mission,
        &result,
        &summaries,
        &args.out,
        figures.len(),
    )?;
    for warning in &warnings {
        writeln!(std::io::stdout().lock(), "warning: {warning}")?;
    }
    deny_unstable(args.deny_unstable, &summaries)
}

/// The exit status of `--deny-unstable`: every output is written first, then an unstable point anywhere is
/// [`CliError::Unstable`] (exit 3), so a script or CI job fails on it and still has the report to read.
pub fn deny_unstable(deny: bool, summaries: &[ManeuverStability]) -> Result<(), CliError> {
    let unstable: usize = summaries.iter().map(|s| s.unstable_points).sum();
    if !deny || unstable == 0 {
        return Ok(());
    }
    Err(CliError::Unstable {
        unstable_points: unstable,
        points: summaries.iter().map(|s| s.points).sum(),
        maneuvers: summaries
            .iter()
            .filter(|s| s.unstable_points > 0)
            .map(|s| s.maneuver.clone())
            .collect(),
    })
}

/// The closed-loop sweep of a mission with its autopilot, errors as one line: a flyer option is blamed on `--step`,
/// a missing position or a plant that cannot be built on the mission file.
/// Flies `mission` and analyses the closed loop at every output time, moving `progress` per point (with the time
/// left) as the workers finish them.
pub fn analyse_mission(
    mission: &Mission,
    autopilot: &Autopilot,
    fly: FlyOptions,
    step_text: &str,
    progress: &mut Progress,
) -> Result<StabilitySweep, CliError> {
    let geometry = VehicleGeometry::from_mission(mission).map_err(CliError::Mission)?;
    crate::input::flight::check_table_size(mission, &fly, step_text)?;
    check_points(mission, &fly, step_text)?;
    let timeline = slosh::mission::fly(mission, &fly)
        .map_err(|e| control_error(mission, ControlError::Mission(e), step_text))?;
    progress.phase(0);
    progress.at(0, "closed loop");
    let bar = std::sync::Mutex::new(progress);
    let tick = |done: usize, total: usize| {
        if let Ok(mut bar) = bar.lock() {
            bar.set_total(total);
            bar.at(done, "closed loop");
        }
    };
    let sampling = Sampling {
        stride: 1,
        progress: Some(&tick),
    };
    sweep_flown_sampled(
        mission,
        &geometry,
        autopilot,
        timeline,
        StabilityOptions::default().points_per_decade,
        &sampling,
    )
    .map_err(|e| control_error(mission, e, step_text))
}

/// Refuses, before the flight, a sweep whose analysed points (at most one an output time) would not fit in the
/// memory budget beside the flight's rows ([`memory::check_points`]).
fn check_points(mission: &Mission, fly: &FlyOptions, step_text: &str) -> Result<(), CliError> {
    let rows = crate::input::flight::planned_rows(mission, fly, "--step", step_text)?;
    let n_tanks = mission.tanks.len().max(1);
    memory::check_points(
        rows / n_tanks,
        memory::stability_bytes_per_point(n_tanks * fly.n_modes),
        rows as f64 * memory::bytes_per_row(fly.n_modes),
        "--step",
        step_text,
    )
}

fn control_error(mission: &Mission, error: ControlError, step_text: &str) -> CliError {
    match error {
        ControlError::Mission(MissionError::Option {
            option: "step_s",
            problem,
        }) => CliError::input("--step", step_text, problem),
        ControlError::Mission(other) => CliError::Mission(other),
        other => CliError::Mission(MissionError::File {
            file: mission.source.clone(),
            problem: other.to_string(),
        }),
    }
}

fn print_summary(
    out: &mut impl Write,
    mission: &Mission,
    result: &StabilitySweep,
    summaries: &[ManeuverStability],
    dir: &Path,
    figures: usize,
) -> std::io::Result<()> {
    let states = result.points.first().map_or(0, |p| p.analysis.n_states);
    writeln!(
        out,
        "{}: closed loop, {}, {} x {}, {} states, step {} s ({})",
        mission.name,
        crate::output::number::count(mission.maneuvers.len(), "maneuver"),
        crate::output::number::count(mission.tanks.len(), "tank"),
        crate::output::number::count(result.timeline.n_modes, "mode"),
        states,
        result.timeline.step_s,
        mission.source
    )?;
    let cell =
        |x: Option<f64>, digits: usize| x.map_or("none".to_string(), |v| format!("{v:.digits$}"));
    for s in summaries {
        if s.points == 0 {
            writeln!(
                out,
                "  {:<12} not analysed: {} output time(s) outside the model ({})",
                s.maneuver,
                s.skipped_points,
                s.skipped_reason.as_deref().unwrap_or("no output times")
            )?;
            continue;
        }
        if s.skipped_points > 0 {
            writeln!(
                out,
                "  {:<12} {} output time(s) outside the model, not analysed ({})",
                s.maneuver,
                s.skipped_points,
                s.skipped_reason.as_deref().unwrap_or("")
            )?;
        }
        let verdict = if s.unstable_points > 0 {
            format!("UNSTABLE at {} of {} points", s.unstable_points, s.points)
        } else if s.negative_margin_points > 0 {
            format!(
                "CONDITIONALLY stable at all {} points (a negative margin at {})",
                s.points, s.negative_margin_points
            )
        } else {
            format!("stable at all {} points", s.points)
        };
        writeln!(
            out,
            "  {:<12} {verdict}, max Re {} 1/s",
            s.maneuver,
            cell(s.max_real_part_1_s, 4)
        )?;
        writeln!(
            out,
            "    min gain margin {} dB @ {} rad/s (t = {} s); min phase margin {} deg @ {} rad/s (t = {} s)",
            cell(s.min_gain_margin_db, 2),
            cell(s.min_gain_margin_omega_rad_s, 3),
            cell(s.min_gain_margin_t_s, 1),
            cell(s.min_phase_margin_deg, 2),
            cell(s.min_phase_margin_omega_rad_s, 3),
            cell(s.min_phase_margin_t_s, 1)
        )?;
        writeln!(
            out,
            "    slosh damping: min {} ({} mode {}, t = {} s), max {}{}",
            cell(s.min_slosh_damping_ratio, 5),
            s.min_slosh_damping_tank.as_deref().unwrap_or("-"),
            s.min_slosh_damping_mode
                .map_or("-".into(), |n| n.to_string()),
            cell(s.min_slosh_damping_t_s, 1),
            cell(s.max_slosh_damping_ratio, 5),
            if s.low_damping_points > 0 {
                format!(
                    "; BELOW {} at {} points",
                    result.autopilot.damping_threshold, s.low_damping_points
                )
            } else {
                String::new()
            }
        )?;
    }
    for warning in &result.timeline.warnings {
        writeln!(out, "warning: {warning}")?;
    }
    writeln!(
        out,
        "wrote {}/stability.csv, poles.csv, stability.json ({} points), report.html and {} plots (SVG and PNG) in plots/",
        dir.display(),
        result.points.len(),
        figures
    )
}

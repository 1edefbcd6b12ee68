//! stability.json and the per-point and pole tables of a stability sweep.

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use serde::Serialize;
use slosh::control::{Autopilot, StabilityPoint, StabilitySweep};
use slosh::mission::Mission;

use super::summary::ManeuverStability;

#[derive(Serialize)]
struct StabilityRecord<'a> {
    mission: &'a str,
    source: &'a str,
    autopilot: &'a Autopilot,
    n_modes: usize,
    step_s: f64,
    tanks: Vec<&'a str>,
    maneuvers: Vec<&'a str>,
    summary: &'a [ManeuverStability],
    points: &'a [StabilityPoint],
    /// Output times outside the model, not analysed.
    skipped: &'a [slosh::control::SkippedTime],
}

/// (tank, mode) columns: every tank's modes 1..N, whether or not a point has them (a dry tank has none).
fn slosh_columns(mission: &Mission, n_modes: usize) -> Vec<(usize, usize)> {
    (0..mission.tanks.len())
        .flat_map(|tank| (1..=n_modes).map(move |n| (tank, n)))
        .collect()
}

/// Writes stability.csv, poles.csv and stability.json of `result` into `dir`, each streamed to its file.
pub(super) fn write_data(
    dir: &Path,
    mission: &Mission,
    result: &StabilitySweep,
    summaries: &[ManeuverStability],
) -> std::io::Result<()> {
    let points = &result.points;
    write_file(&dir.join("stability.csv"), |out| {
        write_stability_csv(out, mission, result.timeline.n_modes, points)
    })?;
    write_file(&dir.join("poles.csv"), |out| {
        write_poles_csv(out, mission, points)
    })?;
    write_file(&dir.join("stability.json"), |out| {
        write_stability_json(out, mission, result, summaries, points)
    })
}

/// Streams `write` into the file at `path` and flushes it to disk.
fn write_file(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut out = BufWriter::new(File::create(path)?);
    write(&mut out)?;
    out.into_inner().map_err(|e| e.into_error())?.sync_all()
}

/// stability.csv of `points`: the header, a line a point.
pub(super) fn write_stability_csv(
    out: &mut impl Write,
    mission: &Mission,
    n_modes: usize,
    points: &[StabilityPoint],
) -> std::io::Result<()> {
    let columns = slosh_columns(mission, n_modes);
    out.write_all(stability_header(mission, &columns).as_bytes())?;
    let mut line = String::new();
    for p in points {
        line.clear();
        stability_row(&mut line, mission, &columns, p);
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// poles.csv of `points`: the header, a line a closed-loop pole.
pub(super) fn write_poles_csv(
    out: &mut impl Write,
    mission: &Mission,
    points: &[StabilityPoint],
) -> std::io::Result<()> {
    out.write_all(
        b"maneuver,t_s,mission_time_s,re_1_s,im_rad_s,omega_rad_s,damping_ratio,slosh_tank,slosh_mode\n",
    )?;
    let mut lines = String::new();
    for p in points {
        lines.clear();
        pole_rows(&mut lines, mission, p);
        out.write_all(lines.as_bytes())?;
    }
    Ok(())
}

/// stability.json of `result` with `points` in place of its points (all of them, or a sample to count).
pub(super) fn write_stability_json(
    out: &mut impl Write,
    mission: &Mission,
    result: &StabilitySweep,
    summaries: &[ManeuverStability],
    points: &[StabilityPoint],
) -> std::io::Result<()> {
    let record = StabilityRecord {
        mission: &mission.name,
        source: &mission.source,
        autopilot: &result.autopilot,
        n_modes: result.timeline.n_modes,
        step_s: result.timeline.step_s,
        tanks: mission.tanks.iter().map(|t| t.name.as_str()).collect(),
        maneuvers: mission.maneuvers.iter().map(|m| m.name.as_str()).collect(),
        summary: summaries,
        points,
        skipped: &result.skipped,
    };
    serde_json::to_writer(&mut *out, &record)?;
    out.write_all(b"\n")
}

/// A finite number as its shortest round-trip text; an empty cell otherwise.
pub(super) fn value(x: f64) -> String {
    if x.is_finite() {
        ryu_like(x)
    } else {
        String::new()
    }
}

/// stability.csv's header line, the slosh `columns` last.
fn stability_header(mission: &Mission, columns: &[(usize, usize)]) -> String {
    let mut csv = String::from(
        "maneuver,t_s,mission_time_s,vehicle_mass_kg,thrust_n,accel_m_s2,cg_x_b_m,cg_z_b_m,pitch_inertia_kg_m2,\
         gimbal_below_cg_m,control_effectiveness_1_s2,n_states,stable,max_real_part_1_s,min_gain_margin_db,\
         min_gain_margin_omega_rad_s,min_phase_margin_deg,min_phase_margin_omega_rad_s,gain_crossovers,\
         phase_crossovers,low_slosh_damping",
    );
    for &(tank, n) in columns {
        let name = &mission.tanks[tank].name;
        let _ = write!(
            csv,
            ",zeta_{name}_{n},omega_{name}_{n}_rad_s,re_{name}_{n}_1_s"
        );
    }
    csv.push('\n');
    csv
}

/// One point's line of stability.csv.
fn stability_row(
    csv: &mut String,
    mission: &Mission,
    columns: &[(usize, usize)],
    p: &StabilityPoint,
) {
    let option = |x: Option<f64>| x.map_or(String::new(), value);
    let a = &p.analysis;
    let _ = write!(
        csv,
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        mission.maneuvers[p.maneuver].name,
        value(p.t_s),
        value(p.mission_time_s),
        value(p.plane.mass_kg),
        value(p.plane.thrust_n),
        value(p.plane.accel_m_s2()),
        value(p.plane.cg_b_m[0]),
        value(p.plane.cg_b_m[2]),
        value(p.plane.pitch_inertia_kg_m2),
        value(p.plane.gimbal_below_cg_m),
        value(p.plane.control_effectiveness_1_s2()),
        a.n_states,
        a.stable,
        value(a.max_real_part_1_s),
        option(a.min_gain_margin_db.map(|c| c.margin)),
        option(a.min_gain_margin_db.map(|c| c.omega_rad_s)),
        option(a.min_phase_margin_deg.map(|c| c.margin)),
        option(a.min_phase_margin_deg.map(|c| c.omega_rad_s)),
        a.gain_crossovers.len(),
        a.phase_crossovers.len(),
        p.low_slosh_damping
    );
    for &(tank, n) in columns {
        match a.slosh.iter().find(|s| s.tank == tank && s.n == n) {
            Some(s) => {
                let _ = write!(
                    csv,
                    ",{},{},{}",
                    value(s.damping_ratio),
                    value(s.omega_rad_s),
                    value(s.pole.re)
                );
            }
            None => csv.push_str(",,,"),
        }
    }
    csv.push('\n');
}

/// One point's lines of poles.csv, each pole with the slosh mode it belongs to, if any.
fn pole_rows(poles: &mut String, mission: &Mission, p: &StabilityPoint) {
    let a = &p.analysis;
    let maneuver = &mission.maneuvers[p.maneuver].name;
    for pole in &a.poles {
        let slosh = a
            .slosh
            .iter()
            .find(|s| s.pole == *pole || (s.pole.re == pole.re && s.pole.im == -pole.im));
        let _ = writeln!(
            poles,
            "{maneuver},{},{},{},{},{},{},{},{}",
            value(p.t_s),
            value(p.mission_time_s),
            value(pole.re),
            value(pole.im),
            value(pole.magnitude()),
            value(pole.damping_ratio()),
            slosh.map_or("", |s| mission.tanks[s.tank].name.as_str()),
            slosh.map_or(String::new(), |s| s.n.to_string()),
        );
    }
}

/// The shortest text that reads back to the same f64 (Rust's `Display` for f64 is round-trip exact).
fn ryu_like(x: f64) -> String {
    format!("{x}")
}

//! `slosh export basilisk`: a flown mission's slosh parameters for Basilisk, as one JSON file written whole or not
//! at all.

use std::io::Write;

use slosh::export::basilisk::{BasiliskOptions, export};
use slosh::mission::MissionError;

use crate::args::{BasiliskArgs, ExportCommand};
use crate::input::flight::{fly_mission, fly_options, load_mission};
use crate::input::{CliError, dimensionless};
use crate::output::write_file;

pub fn run(command: &ExportCommand) -> Result<(), CliError> {
    match command {
        ExportCommand::Basilisk(args) => basilisk(args),
    }
}

fn basilisk(args: &BasiliskArgs) -> Result<(), CliError> {
    crate::input::output_file("--out", &args.out)?;
    let options = fly_options(&args.step, args.modes)?;
    let damping_ratio = match &args.damping_ratio {
        Some(text) => {
            let zeta = dimensionless("--damping-ratio", text)?;
            if !(0.0..1.0).contains(&zeta) {
                return Err(CliError::input(
                    "--damping-ratio",
                    text,
                    "must be in [0, 1) (a damped oscillation)",
                ));
            }
            Some(zeta)
        }
        None => None,
    };
    let mission = load_mission(args.mission.as_deref(), args.preset.as_deref(), None)?;
    let timeline = fly_mission(&mission, &options, &args.step)?;
    let file = export(&mission, &timeline, &BasiliskOptions { damping_ratio }).map_err(
        |error| match error {
            MissionError::Option { problem, .. } => CliError::input(
                "--damping-ratio",
                args.damping_ratio.as_deref().unwrap_or(""),
                problem,
            ),
            other => CliError::Mission(other),
        },
    )?;
    let mut json = serde_json::to_string_pretty(&file).map_err(std::io::Error::from)?;
    json.push('\n');
    write_file(&args.out, json)?;
    let tank_records: usize = file.records.iter().map(|r| r.tanks.len()).sum();
    let no_pair = file
        .records
        .iter()
        .flat_map(|r| &r.tanks)
        .filter(|t| t.lateral_pair.is_none())
        .count();
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}: {} output times x {} tanks, {} lateral modes, step {} s, damping {} ({})",
        file.mission,
        file.records.len(),
        mission.tanks.len(),
        file.n_modes,
        file.step_s,
        match damping_ratio {
            Some(zeta) => format!("ratio {zeta} for every mode (--damping-ratio)"),
            None => "from the mission file's tanks".to_string(),
        },
        file.source
    )?;
    if no_pair > 0 {
        writeln!(
            out,
            "note: lateral_pair is null in {no_pair} of {tank_records} tank records (m_0 - sum m_n <= 0 at low fill)"
        )?;
    }
    for warning in &timeline.warnings {
        writeln!(out, "warning: {warning}")?;
    }
    writeln!(out, "wrote {}", args.out.display())?;
    Ok(())
}

//! The report's model table: every tank's m₀, m_n, their heights, k_n, pendulum lengths and ζ_n at the ignition and
//! cut-off of every maneuver, from the library's [`ModelTable`] (the same records as `summary.json`'s
//! `model_table`). One row per mass (m₀, then each mode), so that each row copies into a simulator as it stands.

use slosh::export::ModelRecord;
use slosh::mission::model_table::{ModelTable, ModelTablePoint};
use slosh::mission::{Mission, Timeline};

use crate::output::display_units::UnitSystem;
use crate::report::{Section, Table};

/// Six significant digits: enough to copy (summary.json has every digit); −0 as 0.
fn six(value: f64) -> String {
    let value = value + 0.0;
    if value == 0.0 {
        "0".into()
    } else if (1e-3..1e7).contains(&value.abs()) {
        let decimals = (5 - value.abs().log10().floor() as i32).clamp(0, 8) as usize;
        format!("{value:.decimals$}")
    } else {
        format!("{value:.5e}")
    }
}

const DASH: &str = "—";

pub fn section(mission: &Mission, timeline: &Timeline, units: UnitSystem) -> Section {
    let (mass, length, spring) = (units.mass(), units.length(), units.force_per(false));
    let table = ModelTable::new(mission, timeline);
    let mut section = Section::new("Model at ignition and cut-off");
    section.paragraphs.push(format!(
        "Every tank's equivalent mechanical model at the first and last output time of each maneuver (t = 0 and the \
         exact cut-off), the numbers to copy into a simulator: the fixed mass m₀ at the memo's d₀ (Eq. 26) and each \
         slosh mass m_n with its spring k_n = m_n ω_n², the equivalent pendulum's length L_n = a/ω_n² and its \
         damping ratio ζ_n (0: no estimate, the memo's inviscid model). Heights are given in two conventions: from \
         the undisturbed free surface, positive up, as in the memo (Fig. A-3; the masses sit below it, at negative \
         heights), and above the tank's lowest point. Six significant digits; summary.json (model_table) has every \
         digit and every other convention, timeline.csv the same numbers at every output time. Units: {}, {}, {}.",
        mass.label, length.label, spring.label
    ));
    let header = [
        "maneuver".to_string(),
        "tank".into(),
        "at".into(),
        "t (s)".into(),
        "mass".into(),
        format!("mass ({})", mass.label),
        format!("height from free surface ({})", length.label),
        format!("height above tank bottom ({})", length.label),
        format!("k_n ({})", spring.label),
        format!("pendulum L_n ({})", length.label),
        "ζ_n".into(),
    ];
    let mut rows = Vec::new();
    for maneuver in &table.maneuvers {
        let coast = maneuver.kind == "coast";
        for tank in &maneuver.tanks {
            for (label, point) in [
                (if coast { "start" } else { "ignition" }, &tank.ignition),
                (if coast { "end" } else { "cut-off" }, &tank.cutoff),
            ] {
                let lead = vec![
                    maneuver.maneuver.clone(),
                    tank.tank.clone(),
                    label.to_string(),
                    six(point.t_s),
                ];
                point_rows(&mut rows, lead, point, units);
            }
        }
    }
    section.tables.push(Table {
        caption: "m₀, m_n, heights, k_n, L_n, ζ_n per tank at ignition and cut-off".into(),
        header: header.to_vec(),
        rows,
    });
    section
}

/// The rows of one tank at one instant: m₀, then each mode; one row saying why, outside the model.
fn point_rows(
    rows: &mut Vec<Vec<String>>,
    lead: Vec<String>,
    point: &ModelTablePoint,
    units: UnitSystem,
) {
    let (mass, length, spring) = (units.mass(), units.length(), units.force_per(false));
    let Some(model) = &point.model else {
        let mut row = lead;
        row.push(format!(
            "outside the model: {}",
            point.reason.as_deref().unwrap_or("no model")
        ));
        row.extend(std::iter::repeat_n(DASH.to_string(), 6));
        rows.push(row);
        return;
    };
    let ModelRecord {
        fixed_mass_kg,
        fixed_height_memo_from_surface_m,
        fixed_height_memo_above_bottom_m,
        ..
    } = model;
    let mut fixed = lead.clone();
    fixed.extend([
        "m₀".to_string(),
        six(mass.of(*fixed_mass_kg)),
        six(length.of(*fixed_height_memo_from_surface_m)),
        six(length.of(*fixed_height_memo_above_bottom_m)),
        DASH.into(),
        DASH.into(),
        DASH.into(),
    ]);
    rows.push(fixed);
    for mode in &model.modes {
        let mut row = lead.clone();
        row.extend([
            format!("m_{}", mode.n),
            six(mass.of(mode.mass_kg)),
            six(length.of(mode.height_from_surface_m)),
            six(length.of(mode.height_above_bottom_m)),
            six(spring.of(mode.spring_n_m)),
            six(length.of(mode.pendulum_length_m)),
            six(mode.damping_ratio),
        ]);
        rows.push(row);
    }
}

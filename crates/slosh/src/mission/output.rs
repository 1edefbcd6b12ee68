//! What a flight writes: the tidy CSV table and the serializable JSON views (the CLI serializes them; `timeline.json`'s
//! columns are [`super::timeline_columns`]).
//!
//! Columns and keys carry their unit. The model's columns and keys are the one schema of [`crate::schema`]: every
//! height names its datum (`*_from_surface_m`, `*_above_bottom_m`, `*_above_cg_m`).

use std::io::{self, Write};

use serde::Serialize;

use crate::capillary::OutsideModel;
use crate::model::MechanicalModel;
use crate::schema;

use super::config::{EndCondition, EquivalentCylinder, ManeuverKind, Mission, Role, TankShape};
use super::timeline::{ManeuverSummary, Timeline};

/// The fixed columns of `timeline.csv`, before the model's ([`schema::csv_columns`]); the last three are the
/// model's state ([`schema::STATE_COLUMNS`]), known outside the model too.
pub const CSV_LEADING_COLUMNS: [&str; 11] = [
    "maneuver",
    "t_s",
    "mission_time_s",
    "dv_m_s",
    "vehicle_mass_kg",
    "accel_m_s2",
    "tank",
    "role",
    schema::STATE_COLUMNS[0],
    schema::STATE_COLUMNS[2],
    "bond_number",
];

/// The header of `timeline.csv` for N modes, for a mission of tanks without an inner wall ([`csv_header_for`]).
pub fn csv_header(n_modes: usize) -> Vec<String> {
    csv_header_for(n_modes, false)
}

/// The header of `timeline.csv` for N modes; with `inner_wall` (some tank of the mission has an inner wall,
/// [`has_inner_wall`]) each mode's `inner_wall_wave_<n>_per_displacement` follows its `wall_wave` column
/// ([`schema::csv_columns_for`], as in `shape.csv`).
pub fn csv_header_for(n_modes: usize, inner_wall: bool) -> Vec<String> {
    let mut columns: Vec<String> = CSV_LEADING_COLUMNS.iter().map(|c| c.to_string()).collect();
    columns.extend(schema::csv_columns_for(n_modes, false, inner_wall));
    columns.extend(CSV_STATUS_COLUMNS.iter().map(|c| c.to_string()));
    columns
}

/// Whether `timeline.csv` and `timeline.json` carry the inner wall's wave: some tank of the mission has an inner
/// wall (a torus, an annular contour). Every row of such a tank that is inside the model has the wave (its fill
/// table or its capillary–gravity solve carries it at every fill); a row of a tank without an inner wall, or
/// outside the model, leaves the cell empty (null in `timeline.json`), never 0, which would say the surface does
/// not move there. A mission without such a tank keeps exactly the columns it had.
pub fn has_inner_wall(mission: &Mission) -> bool {
    mission
        .tanks
        .iter()
        .any(|tank| tank_has_inner_wall(&tank.shape))
}

/// Whether a tank's shape has an inner wall (its true contour is annular; an equivalent cylinder has none).
fn tank_has_inner_wall(shape: &TankShape) -> bool {
    match shape {
        TankShape::Torus { tank, .. } | TankShape::Contour { tank, .. } => tank.is_annular(),
        _ => shape.true_tank().is_some_and(|tank| tank.is_annular()),
    }
}

/// The last columns: `model` or `outside_model`, and the reason for `outside_model` (empty for `model`). An
/// `outside_model` row leaves every model column (frequencies, masses, heights, ζ, dampers) empty.
pub const CSV_STATUS_COLUMNS: [&str; 2] = ["status", "reason"];

/// The number of model columns of N modes (with each mode's inner wall's wave, `inner_wall`).
fn model_columns(n_modes: usize, inner_wall: bool) -> usize {
    schema::csv_width(n_modes, false) + if inner_wall { n_modes } else { 0 }
}

/// Appends the model's values of [`csv_header_for`]'s model columns to `out`: [`schema::csv_values_for`], and
/// where the mission carries the inner wall's wave but this tank has no inner wall, NaN in its places (an empty
/// cell: [`format_rows`] writes no NaN).
fn model_values(model: &MechanicalModel, inner_wall: bool, out: &mut Vec<f64>) {
    if !inner_wall || model.has_inner_wall() {
        schema::csv_values_for(model, None, inner_wall, out);
        return;
    }
    let start = out.len() + schema::LEADING_MODEL_COLUMNS.len();
    schema::csv_values(model, None, out);
    let wall = schema::MODE_COLUMNS
        .iter()
        .position(|c| c.key == schema::WALL_WAVE.key)
        .expect("a wall-wave column");
    // From the last mode back, so that each insertion leaves the earlier places where they were.
    for k in (0..model.modes.len()).rev() {
        out.insert(start + k * schema::MODE_COLUMNS.len() + wall + 1, f64::NAN);
    }
}

/// A name as one CSV field: quoted (RFC 4180) only when it needs to be.
fn csv_text(name: &str) -> String {
    if name.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", name.replace('"', "\"\""))
    } else {
        name.to_string()
    }
}

/// Rows formatted per block; each block is split among the worker threads.
const CSV_BLOCK_ROWS: usize = 1 << 13;

/// Writes `timeline.csv`: one row per (maneuver, output time, tank), SI. Floats are the shortest text that reads back
/// to the same `f64` ([`push_shortest`]).
///
/// A 0.01-s flight is hundreds of thousands of rows and ~150 MB of text, most of the time going into float
/// formatting; so blocks of rows are formatted on all available cores (scoped std threads) and written in order.
/// The output is byte-identical whatever the number of threads. A block of 8192 rows (about 2 MB of text) keeps
/// each thread's buffer in cache for the copy into `out`.
pub fn write_timeline_csv(
    mission: &Mission,
    timeline: &Timeline,
    mut out: impl Write,
) -> io::Result<()> {
    // No BufWriter: the blocks are written whole (about 2 MB each), so buffering would only add a copy.
    let inner_wall = has_inner_wall(mission);
    out.write_all(
        csv_header_for(timeline.n_modes, inner_wall)
            .join(",")
            .as_bytes(),
    )?;
    out.write_all(b"\n")?;
    let names = CsvNames {
        maneuvers: mission
            .maneuvers
            .iter()
            .map(|m| csv_text(&m.name))
            .collect(),
        tanks: mission
            .tanks
            .iter()
            .map(|t| format!("{},{}", csv_text(&t.name), t.role.as_str()))
            .collect(),
        empty_model: ",".repeat(model_columns(timeline.n_modes, inner_wall)),
        inner_wall,
    };
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 16);
    let mut buffers: Vec<Vec<u8>> = vec![Vec::new(); threads];
    for block in timeline.rows.chunks(CSV_BLOCK_ROWS) {
        let part = block.len().div_ceil(threads);
        for buffer in &mut buffers {
            buffer.clear();
        }
        if threads == 1 || block.len() < 1024 {
            format_rows(block, &names, &mut buffers[0]);
        } else {
            std::thread::scope(|scope| {
                let mut parts = block.chunks(part).zip(buffers.iter_mut());
                let first = parts.next();
                for (rows, buffer) in parts {
                    let names = &names;
                    scope.spawn(move || format_rows(rows, names, buffer));
                }
                if let Some((rows, buffer)) = first {
                    format_rows(rows, &names, buffer);
                }
            });
        }
        for buffer in &buffers {
            out.write_all(buffer)?;
        }
    }
    out.flush()
}

/// The CSV text of every maneuver and tank (`name,role`) name.
struct CsvNames {
    maneuvers: Vec<String>,
    tanks: Vec<String>,
    /// The empty model cells of a row outside the model.
    empty_model: String,
    /// The model columns carry each mode's inner wall's wave ([`has_inner_wall`]).
    inner_wall: bool,
}

/// Appends the shortest text that reads back to `value`, as `ryu` writes it: `zmij` (the same digits, about twice as
/// fast) writes a positive exponent as `e+16` where `ryu` writes `e16`, so its `+` is dropped.
pub fn push_shortest(floats: &mut zmij::Buffer, out: &mut Vec<u8>, value: f64) {
    let text = floats.format(value).as_bytes();
    // A `+` can only follow the `e` of an exponent of at most three digits: look at the last four bytes only.
    let tail = text.len().saturating_sub(4);
    match text[tail..].iter().position(|&b| b == b'+') {
        None => out.extend_from_slice(text),
        Some(plus) => {
            let plus = tail + plus;
            out.extend_from_slice(&text[..plus]);
            out.extend_from_slice(&text[plus + 1..]);
        }
    }
}

fn format_rows(rows: &[super::timeline::TimelineRow], names: &CsvNames, out: &mut Vec<u8>) {
    let mut floats = zmij::Buffer::new();
    // NaN is the empty cell of a tank without an inner wall in a mission that has one ([`model_values`]).
    let mut number = |out: &mut Vec<u8>, value: f64| {
        out.push(b',');
        if !value.is_nan() {
            push_shortest(&mut floats, out, value);
        }
    };
    // The five vehicle columns are the same for every tank at one time, and tanks of one role with equal loads (the
    // memo's pairs) have equal numbers: format each distinct run of numbers once.
    let mut vehicle: Vec<u8> = Vec::with_capacity(128);
    let mut vehicle_key: Vec<u64> = Vec::with_capacity(8);
    let mut tank: Vec<u8> = Vec::with_capacity(1024);
    let mut tank_key: Vec<u64> = Vec::with_capacity(128);
    let mut values: Vec<f64> = Vec::with_capacity(128);
    let mut key: Vec<u64> = Vec::with_capacity(128);
    for row in rows {
        values.clear();
        values.extend_from_slice(&[
            row.t_s,
            row.mission_time_s,
            row.dv_m_s,
            row.vehicle_mass_kg,
            row.accel_m_s2,
        ]);
        key.clear();
        key.push(row.maneuver as u64);
        key.extend(values.iter().map(|v| v.to_bits()));
        if key != vehicle_key {
            std::mem::swap(&mut key, &mut vehicle_key);
            vehicle.clear();
            for &value in &values {
                number(&mut vehicle, value);
            }
        }

        values.clear();
        values.extend_from_slice(&[row.liquid_mass_kg, row.depth_m, row.bond_number]);
        key.clear();
        match row.model() {
            Some(model) => model_values(model, names.inner_wall, &mut values),
            // The reason depends only on its kind and the Bond number, which is in `values`.
            None => key.push(match row.outside() {
                Some(OutsideModel::NoAcceleration) => 1,
                Some(OutsideModel::LowBond(_)) => 2,
                Some(OutsideModel::Dry) | None => 3,
                Some(OutsideModel::Full) => 4,
                Some(OutsideModel::NoMeniscus { .. }) => 5,
                Some(OutsideModel::ThinOverStep { .. }) => 6,
            }),
        }
        key.extend(values.iter().map(|v| v.to_bits()));
        if key != tank_key {
            std::mem::swap(&mut key, &mut tank_key);
            tank.clear();
            for &value in &values {
                number(&mut tank, value);
            }
            match row.outside() {
                None => tank.extend_from_slice(b",model,"),
                Some(why) => {
                    tank.extend_from_slice(names.empty_model.as_bytes());
                    tank.extend_from_slice(b",outside_model,");
                    tank.extend_from_slice(csv_text(&why.reason()).as_bytes());
                }
            }
        }

        out.extend_from_slice(names.maneuvers[row.maneuver].as_bytes());
        out.extend_from_slice(&vehicle);
        out.push(b',');
        out.extend_from_slice(names.tanks[row.tank].as_bytes());
        out.extend_from_slice(&tank);
        out.push(b'\n');
    }
}

/// What the height keys and the time columns mean, written into the JSON files so they explain themselves.
#[derive(Debug, Clone, Serialize)]
pub struct Conventions {
    #[serde(flatten)]
    pub model: schema::Conventions,
    pub t_s: &'static str,
    pub mission_time_s: &'static str,
}

pub const CONVENTIONS: Conventions = Conventions {
    model: schema::CONVENTIONS,
    t_s: "from the maneuver's ignition",
    mission_time_s: "sum of the earlier burns' and coasts' durations plus t_s",
};

/// One tank of the mission, as flown.
#[derive(Debug, Clone, Serialize)]
pub struct TankRecord {
    pub name: String,
    pub role: Role,
    pub fluid: crate::fluid::Fluid,
    /// `"equivalent_cylinder"` (the memo's Fig. 1 approximation, the analytic model) or `"true_shape"` (the
    /// numerical solver on the tank's own contour); with `"true_shape"` the equivalent cylinder is not used.
    pub flown_on: &'static str,
    pub equivalent_cylinder: EquivalentCylinder,
    pub length_m: f64,
    pub load_kg: f64,
    pub draw_fraction: f64,
}

/// One maneuver's inputs; a coast has `kind = "coast"`, a `duration_s` and null engine fields, a burn a null
/// `duration_s`.
#[derive(Debug, Clone, Serialize)]
pub struct ManeuverRecord {
    pub name: String,
    pub kind: &'static str,
    pub engine: Option<String>,
    pub thrust_n: Option<f64>,
    pub isp_s: Option<f64>,
    pub mixture_ratio: Option<f64>,
    pub end: Option<EndCondition>,
    pub duration_s: Option<f64>,
    pub jettison_before: Vec<String>,
    pub jettison_after: Vec<String>,
}

/// The mission's inputs in SI, shared by both JSON files.
#[derive(Debug, Clone, Serialize)]
pub struct InputsRecord {
    pub name: String,
    pub description: String,
    pub source: String,
    pub initial_mass_kg: f64,
    pub mass_items_kg: Vec<(String, f64)>,
    pub tanks: Vec<TankRecord>,
    pub maneuvers: Vec<ManeuverRecord>,
    pub n_modes: usize,
    pub step_s: f64,
}

impl InputsRecord {
    pub fn new(mission: &Mission, timeline: &Timeline) -> Self {
        let item_names = |list: &[usize]| {
            list.iter()
                .map(|&i| mission.mass_items[i].name.clone())
                .collect()
        };
        Self {
            name: mission.name.clone(),
            description: mission.description.clone(),
            source: mission.source.clone(),
            initial_mass_kg: mission.initial_mass_kg(),
            mass_items_kg: mission
                .mass_items
                .iter()
                .map(|m| (m.name.clone(), m.mass_kg))
                .collect(),
            tanks: mission
                .tanks
                .iter()
                .map(|t| {
                    let cylinder = t.shape.equivalent_cylinder();
                    TankRecord {
                        name: t.name.clone(),
                        role: t.role,
                        fluid: t.fluid.clone(),
                        flown_on: if t.shape.true_tank().is_some() {
                            "true_shape"
                        } else {
                            "equivalent_cylinder"
                        },
                        equivalent_cylinder: cylinder,
                        length_m: cylinder.length_m(),
                        load_kg: t.load_kg,
                        draw_fraction: t.draw_fraction,
                    }
                })
                .collect(),
            maneuvers: mission
                .maneuvers
                .iter()
                .map(|m| {
                    let burn = m.burn();
                    let engine = burn.map(|b| &mission.engines[b.engine]);
                    ManeuverRecord {
                        name: m.name.clone(),
                        kind: m.kind_name(),
                        engine: engine.map(|e| e.name.clone()),
                        thrust_n: burn.map(|b| b.thrust_n),
                        isp_s: engine.map(|e| e.isp_s),
                        mixture_ratio: engine.map(|e| e.mixture_ratio),
                        end: burn.map(|b| b.end),
                        duration_s: match &m.kind {
                            ManeuverKind::Coast(coast) => Some(coast.duration_s),
                            ManeuverKind::Burn(_) => None,
                        },
                        jettison_before: item_names(&m.jettison_before),
                        jettison_after: item_names(&m.jettison_after),
                    }
                })
                .collect(),
            n_modes: timeline.n_modes,
            step_s: timeline.step_s,
        }
    }
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct SummaryRecord<'a> {
    pub inputs: InputsRecord,
    pub maneuvers: &'a [ManeuverSummary],
    pub final_mass_kg: f64,
    pub total_burn_time_s: f64,
    pub total_coast_time_s: f64,
    pub warnings: &'a [String],
    /// Per tank, the error bound of its true-shape fill table; null for the analytic equivalent cylinder.
    pub shape_tables: &'a [Option<crate::numeric::TableError>],
    pub notes: &'static [&'static str],
    /// Per maneuver, per tank, the model at ignition and cut-off ([`super::model_table`]).
    pub model_table: super::model_table::ModelTable,
}

/// What the flight does not model, stated in every summary.
pub const NOTES: &[&str] = &[
    "a coast (kind = coast) advances mission time at zero thrust and changes no mass; its rows (start and end) are \
     outside the model, as are rows of a dry tank or at a Bond number <= 10, with the reason",
    "each maneuver starts from the previous one's final mass less anything jettisoned (TM 33-306 §II.F)",
    "tanks draw at fixed shares of their role's flow; a depleted end stops at the first dry tank",
    "omega_1 minima and maxima are refined between output samples (closed form, or a true shape's fill table)",
];

impl<'a> SummaryRecord<'a> {
    pub fn new(mission: &Mission, timeline: &'a Timeline) -> Self {
        Self {
            inputs: InputsRecord::new(mission, timeline),
            maneuvers: &timeline.maneuvers,
            final_mass_kg: timeline.maneuvers.last().map_or(0.0, |m| m.end_mass_kg),
            total_burn_time_s: timeline.maneuvers.iter().map(|m| m.burn_time_s).sum(),
            total_coast_time_s: timeline
                .maneuvers
                .iter()
                .filter(|m| m.kind == "coast")
                .map(|m| m.duration_s)
                .sum(),
            warnings: &timeline.warnings,
            shape_tables: &timeline.shape_tables,
            notes: NOTES,
            model_table: super::model_table::ModelTable::new(mission, timeline),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::push_shortest;

    /// The text `ryu` writes, for numbers in every form: plain, small and large exponents of one to three digits,
    /// negative, subnormal, the extremes.
    #[test]
    fn push_shortest_writes_what_ryu_writes() {
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -2.5,
            0.1,
            1e-7,
            -3.25e-300,
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            1e16 - 2.0,
            1e16,
            1.5e21,
            -7e99,
            1e100,
            123456789.125,
        ];
        // Every power of ten, and a number between each, across the whole range.
        for e in -324..=308 {
            let x = 10f64.powi(e);
            values.extend([x, -x, 3.7 * x]);
        }
        let mut floats = zmij::Buffer::new();
        let mut out = Vec::new();
        for value in values.into_iter().filter(|v| v.is_finite()) {
            out.clear();
            push_shortest(&mut floats, &mut out, value);
            assert_eq!(
                std::str::from_utf8(&out).unwrap(),
                ryu::Buffer::new().format(value),
                "{value:e}"
            );
        }
    }
}

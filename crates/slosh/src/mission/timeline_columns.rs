//! `timeline.json`'s table as columns: one array per column of `timeline.csv` (the same names, the same order, the
//! same rows), then the model's few fields that the CSV leaves out (`producer`, the liquid mass the model was made
//! for, each mode's `xi`, where the damping came from). Row i of every array is row i of `timeline.csv`; a model
//! column is null where the row is outside the model, and `reason` is null where it is inside. A mission with a tank
//! with an inner wall has each mode's `inner_wall_wave_<n>_per_displacement` (as `timeline.csv` has), null on the
//! rows of a tank without one ([`super::output::has_inner_wall`]).
//!
//! A reader builds a table from `columns` directly (`pandas.DataFrame(obj["columns"])`, or one NumPy array per key).
//! The layout carries every field of a row-per-object form (each row with its `model` nested) without repeating
//! the keys on every row. `model.accel_m_s2` and `model.fill_height_m` are the row's own columns of the same names;
//! `model.liquid_mass_kg`, the mass the producer computed from the fill (a cylinder's ρπa²h, a true shape's volume),
//! differs from the row's flown `liquid_mass_kg` by rounding (up to 6e-15 relative in the presets), so it is a
//! column of its own, `model_liquid_mass_kg` (the tests check all three).

use std::borrow::Cow;

use serde::Serialize;
use serde::ser::{SerializeMap, SerializeSeq};

use crate::model::{DampingSource, MechanicalModel, Producer, SloshMode};
use crate::schema;

use super::config::Mission;
use super::output::{
    CONVENTIONS, CSV_LEADING_COLUMNS, CSV_STATUS_COLUMNS, Conventions, InputsRecord, has_inner_wall,
};
use super::timeline::{Timeline, TimelineRow};

/// The value of `schema` in `timeline.json`: names this layout.
pub const TIMELINE_JSON_SCHEMA: &str = "slosh.timeline.columns.1";

/// One cell of a column.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell<'a> {
    Null,
    Number(f64),
    Count(usize),
    Text(Cow<'a, str>),
}

impl Serialize for Cell<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Cell::Null => serializer.serialize_none(),
            Cell::Number(x) => serializer.serialize_f64(*x),
            Cell::Count(n) => serializer.serialize_u64(*n as u64),
            Cell::Text(text) => serializer.serialize_str(text),
        }
    }
}

/// A number every row has, outside the model too.
type RowValue = fn(&TimelineRow) -> f64;

/// Where a column's values come from.
#[derive(Clone, Copy)]
enum Source {
    Maneuver,
    Tank,
    Role,
    Status,
    Reason,
    /// Known outside the model too.
    Row(RowValue),
    Model(fn(&MechanicalModel) -> f64),
    /// Mode `k` (0-based).
    Mode(usize, fn(&MechanicalModel, &SloshMode) -> f64),
    /// Mode `k`'s inner wall's wave: null for a tank without an inner wall.
    InnerWave(usize),
    Producer,
    Xi(usize),
    DampingWall,
    DampingCount(fn(&DampingSource) -> usize),
    DampingAmplitude,
}

/// One column of `timeline.json`.
#[derive(Clone)]
pub struct TimelineColumn {
    pub name: String,
    source: Source,
}

impl TimelineColumn {
    /// True when every cell is a number or null (never text or a count).
    pub fn is_number(&self) -> bool {
        matches!(
            self.source,
            Source::Row(_)
                | Source::Model(_)
                | Source::Mode(..)
                | Source::InnerWave(_)
                | Source::Xi(_)
                | Source::DampingAmplitude
        )
    }

    /// A number column's cell, `None` for null (see [`TimelineColumn::is_number`]); `None` for the others too.
    #[inline]
    pub fn number(&self, row: &TimelineRow) -> Option<f64> {
        match self.source {
            Source::Row(value) => Some(value(row)),
            Source::Model(value) => row.model().map(value),
            Source::Mode(k, value) => row.model().map(|model| value(model, &model.modes[k])),
            Source::InnerWave(k) => row
                .model()
                .and_then(|model| model.modes[k].inner_wall_wave_per_displacement),
            Source::Xi(k) => row.model().and_then(|model| model.modes[k].xi),
            Source::DampingAmplitude => row
                .model()
                .and_then(|model| model.damping.wave_amplitude_over_radius),
            _ => None,
        }
    }

    /// The cell of `row`.
    pub fn cell<'a>(&self, mission: &'a Mission, row: &TimelineRow) -> Cell<'a> {
        let text = |s: &'a str| Cell::Text(Cow::Borrowed(s));
        let model = row.model();
        match self.source {
            Source::Maneuver => text(&mission.maneuvers[row.maneuver].name),
            Source::Tank => text(&mission.tanks[row.tank].name),
            Source::Role => text(mission.tanks[row.tank].role.as_str()),
            Source::Status => text(if model.is_some() {
                "model"
            } else {
                "outside_model"
            }),
            Source::Reason => row
                .outside()
                .map_or(Cell::Null, |why| Cell::Text(Cow::Owned(why.reason()))),
            Source::Producer => model.map_or(Cell::Null, |m| text(producer_name(m.producer))),
            Source::DampingWall => model
                .and_then(|m| m.damping.wall)
                .map_or(Cell::Null, |wall| text(wall.label())),
            Source::DampingCount(count) => {
                model.map_or(Cell::Null, |m| Cell::Count(count(&m.damping)))
            }
            _ => self.number(row).map_or(Cell::Null, Cell::Number),
        }
    }
}

/// [`Producer`] as it serializes.
fn producer_name(producer: Producer) -> &'static str {
    match producer {
        Producer::AnalyticCylinder => "analytic_cylinder",
        Producer::NumericAxisymmetric => "numeric_axisymmetric",
        Producer::AnalyticAnnular => "analytic_annular",
        Producer::NumericCapillaryGravity => "numeric_capillary_gravity",
    }
}

/// The columns of `timeline.json` for N modes: [`super::output::csv_header_for`]'s (with `inner_wall`, each mode's
/// inner wall's wave, [`super::output::has_inner_wall`]), then `producer`, `model_liquid_mass_kg`, `xi_<n>` for
/// each mode, `damping_wall`, `damping_baffles_submerged`, `damping_baffles_total`,
/// `damping_wave_amplitude_over_radius` and `damping_modes_damped` (the model's `damping` object).
pub fn timeline_columns(n_modes: usize, inner_wall: bool) -> Vec<TimelineColumn> {
    let column = |name: &str, source| TimelineColumn {
        name: name.to_string(),
        source,
    };
    let row: [(&str, RowValue); 8] = [
        ("t_s", |r| r.t_s),
        ("mission_time_s", |r| r.mission_time_s),
        ("dv_m_s", |r| r.dv_m_s),
        ("vehicle_mass_kg", |r| r.vehicle_mass_kg),
        ("accel_m_s2", |r| r.accel_m_s2),
        (schema::STATE_COLUMNS[0], |r| r.liquid_mass_kg),
        (schema::STATE_COLUMNS[2], |r| r.depth_m),
        ("bond_number", |r| r.bond_number),
    ];
    let mut columns = Vec::new();
    for name in CSV_LEADING_COLUMNS {
        let source = match name {
            "maneuver" => Source::Maneuver,
            "tank" => Source::Tank,
            "role" => Source::Role,
            _ => {
                let (_, value) = row
                    .iter()
                    .find(|(key, _)| *key == name)
                    .expect("every leading CSV column has a source");
                Source::Row(*value)
            }
        };
        columns.push(column(name, source));
    }
    for model_column in &schema::LEADING_MODEL_COLUMNS {
        columns.push(column(model_column.key, Source::Model(model_column.value)));
    }
    for k in 0..n_modes {
        for mode_column in &schema::MODE_COLUMNS {
            columns.push(column(
                &mode_column.csv_name(k + 1),
                Source::Mode(k, mode_column.value),
            ));
            if inner_wall && mode_column.key == schema::WALL_WAVE.key {
                columns.push(column(
                    &schema::inner_wall_wave_csv_name(k + 1),
                    Source::InnerWave(k),
                ));
            }
        }
    }
    for model_column in &schema::TRAILING_MODEL_COLUMNS {
        columns.push(column(model_column.key, Source::Model(model_column.value)));
    }
    columns.push(column(CSV_STATUS_COLUMNS[0], Source::Status));
    columns.push(column(CSV_STATUS_COLUMNS[1], Source::Reason));
    columns.push(column("producer", Source::Producer));
    columns.push(column(
        "model_liquid_mass_kg",
        Source::Model(|model| model.liquid_mass_kg),
    ));
    for k in 0..n_modes {
        columns.push(column(&format!("xi_{}", k + 1), Source::Xi(k)));
    }
    columns.push(column("damping_wall", Source::DampingWall));
    columns.push(column(
        "damping_baffles_submerged",
        Source::DampingCount(|d| d.baffles_submerged),
    ));
    columns.push(column(
        "damping_baffles_total",
        Source::DampingCount(|d| d.baffles_total),
    ));
    columns.push(column(
        "damping_wave_amplitude_over_radius",
        Source::DampingAmplitude,
    ));
    columns.push(column(
        "damping_modes_damped",
        Source::DampingCount(|d| d.modes_damped),
    ));
    columns
}

/// `timeline.json`: `schema`, `inputs`, `conventions`, `n_rows` and `columns` (an object of arrays, in
/// [`timeline_columns`]' order), serialized without building the arrays.
#[derive(Serialize)]
pub struct TimelineJson<'a> {
    pub schema: &'static str,
    pub inputs: InputsRecord,
    pub conventions: Conventions,
    pub n_rows: usize,
    pub columns: Columns<'a>,
}

impl<'a> TimelineJson<'a> {
    pub fn new(mission: &'a Mission, timeline: &'a Timeline) -> Self {
        Self {
            schema: TIMELINE_JSON_SCHEMA,
            inputs: InputsRecord::new(mission, timeline),
            conventions: CONVENTIONS,
            n_rows: timeline.rows.len(),
            columns: Columns { mission, timeline },
        }
    }
}

/// The `columns` object of [`TimelineJson`].
pub struct Columns<'a> {
    mission: &'a Mission,
    timeline: &'a Timeline,
}

impl Serialize for Columns<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let columns = timeline_columns(self.timeline.n_modes, has_inner_wall(self.mission));
        let mut map = serializer.serialize_map(Some(columns.len()))?;
        for column in &columns {
            map.serialize_entry(
                &column.name,
                &Values {
                    column,
                    mission: self.mission,
                    rows: &self.timeline.rows,
                },
            )?;
        }
        map.end()
    }
}

/// One column's array.
struct Values<'a> {
    column: &'a TimelineColumn,
    mission: &'a Mission,
    rows: &'a [TimelineRow],
}

impl Serialize for Values<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(self.rows.len()))?;
        for row in self.rows {
            seq.serialize_element(&self.column.cell(self.mission, row))?;
        }
        seq.end()
    }
}

#[cfg(test)]
mod inner_wall_tests;
#[cfg(test)]
mod tests;

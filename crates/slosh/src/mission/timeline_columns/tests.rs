use std::collections::BTreeSet;

use serde_json::{Map, Value};

use super::*;
use crate::mission::config::Role;
use crate::mission::output::{csv_header, csv_header_for};
use crate::mission::{FlyOptions, fly, preset, presets};
use crate::schema::{MODE_COLUMNS, ModelRecord, inner_wall_wave_csv_name};

/// The row-per-object form `timeline.json` had before its columns: every row with its whole model nested (the
/// fields that row's writer wrote, in its order).
#[derive(Serialize)]
struct RowRecord<'a> {
    maneuver: &'a str,
    t_s: f64,
    mission_time_s: f64,
    dv_m_s: f64,
    vehicle_mass_kg: f64,
    accel_m_s2: f64,
    tank: &'a str,
    role: Role,
    liquid_mass_kg: f64,
    fill_height_m: f64,
    bond_number: f64,
    status: &'static str,
    reason: Option<String>,
    model: Option<ModelRecord>,
}

impl<'a> RowRecord<'a> {
    fn new(mission: &'a Mission, row: &TimelineRow) -> Self {
        let tank = &mission.tanks[row.tank];
        RowRecord {
            maneuver: &mission.maneuvers[row.maneuver].name,
            t_s: row.t_s,
            mission_time_s: row.mission_time_s,
            dv_m_s: row.dv_m_s,
            vehicle_mass_kg: row.vehicle_mass_kg,
            accel_m_s2: row.accel_m_s2,
            tank: &tank.name,
            role: tank.role,
            liquid_mass_kg: row.liquid_mass_kg,
            fill_height_m: row.depth_m,
            bond_number: row.bond_number,
            status: if row.model().is_some() {
                "model"
            } else {
                "outside_model"
            },
            reason: row.outside().map(|why| why.reason()),
            model: row.model().map(ModelRecord::new),
        }
    }
}

/// With or without the inner wall's wave; with it, each mode's inner wave follows its outer one and nothing else
/// moves.
#[test]
fn the_first_columns_are_the_csv_header_in_its_order() {
    for n_modes in 1..=5 {
        for inner_wall in [false, true] {
            let names: Vec<String> = timeline_columns(n_modes, inner_wall)
                .into_iter()
                .map(|c| c.name)
                .collect();
            let header = csv_header_for(n_modes, inner_wall);
            assert_eq!(names[..header.len()], header[..]);
            assert_eq!(names.len(), header.len() + 2 + n_modes + 5);
            let unique: BTreeSet<&String> = names.iter().collect();
            assert_eq!(
                unique.len(),
                names.len(),
                "{n_modes} modes: a column name twice"
            );
        }
        let (plain, inner) = (csv_header(n_modes), csv_header_for(n_modes, true));
        assert_eq!(csv_header_for(n_modes, false), plain);
        let without: Vec<&String> = inner
            .iter()
            .filter(|name| !name.starts_with("inner_wall_wave_"))
            .collect();
        assert_eq!(without, plain.iter().collect::<Vec<_>>());
        for n in 1..=n_modes {
            let at = inner
                .iter()
                .position(|c| *c == inner_wall_wave_csv_name(n))
                .unwrap();
            assert_eq!(inner[at - 1], format!("wall_wave_{n}_per_displacement"));
        }
    }
}

/// The column `name`'s cell of row `i`, which must equal `value`; records the column as used.
fn expect(
    columns: &Map<String, Value>,
    used: &mut BTreeSet<String>,
    name: &str,
    i: usize,
    value: &Value,
) {
    let column = columns
        .get(name)
        .unwrap_or_else(|| panic!("no column {name} for a field of the row form"));
    assert_eq!(&column[i], value, "row {i}, column {name}");
    used.insert(name.to_string());
}

/// Every field of row `i` of the row form, found in its column (`old` is that row's object).
fn convert_row(columns: &Map<String, Value>, used: &mut BTreeSet<String>, i: usize, old: &Value) {
    let row_keys: BTreeSet<&str> = old
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    for (key, value) in old.as_object().unwrap() {
        if key != "model" {
            expect(columns, used, key, i, value);
            continue;
        }
        let Some(model) = value.as_object() else {
            // Outside the model: every column that is not a row field is null.
            for (name, column) in columns {
                if !row_keys.contains(name.as_str()) {
                    assert!(
                        column[i].is_null(),
                        "row {i}, column {name}: not null outside the model"
                    );
                }
            }
            continue;
        };
        for (key, value) in model {
            match key.as_str() {
                "modes" => {
                    for (k, mode) in value.as_array().unwrap().iter().enumerate() {
                        for (key, value) in mode.as_object().unwrap() {
                            match key.as_str() {
                                "n" => assert_eq!(value.as_u64(), Some(k as u64 + 1)),
                                "xi" => expect(columns, used, &format!("xi_{}", k + 1), i, value),
                                // A column where some tank of the mission has an inner wall (null on the
                                // rows of a tank without one); none otherwise, and the key is then null.
                                "inner_wall_wave_per_displacement" => {
                                    let name = inner_wall_wave_csv_name(k + 1);
                                    if columns.contains_key(&name) {
                                        expect(columns, used, &name, i, value);
                                    } else {
                                        assert!(value.is_null(), "row {i}: {name} has no column");
                                    }
                                }
                                _ => {
                                    let column = MODE_COLUMNS
                                        .iter()
                                        .find(|c| c.key == key)
                                        .unwrap_or_else(|| panic!("mode key {key} has no column"));
                                    expect(columns, used, &column.csv_name(k + 1), i, value);
                                }
                            }
                        }
                    }
                }
                "damping" => {
                    for (key, value) in value.as_object().unwrap() {
                        expect(columns, used, &format!("damping_{key}"), i, value);
                    }
                }
                // A flight's rows carry no error estimate (summary.json's shape_tables bound the fill tables').
                "error" => assert!(value.is_null()),
                // The producer's own liquid mass, equal to the row's to rounding only.
                "liquid_mass_kg" => {
                    expect(columns, used, "model_liquid_mass_kg", i, value);
                    let flown = columns["liquid_mass_kg"][i].as_f64().unwrap();
                    let model = value.as_f64().unwrap();
                    assert!(
                        (model - flown).abs() <= 1e-14 * flown,
                        "row {i}: {model} against {flown}"
                    );
                }
                // The model's acceleration and fill height are the row's own columns of the same names.
                _ => expect(columns, used, key, i, value),
            }
        }
    }
}

/// Converts every row of the row form to the columns and back: every field of every row of every preset, and of a
/// mission with a torus beside a cylinder ([`super::inner_wall_tests::RING_AND_CAN`]), is the cell of one column, and every
/// column holds some field (so nothing was lost and nothing invented).
#[test]
fn every_field_of_the_row_form_is_a_cell_of_a_column() {
    let mut missions: Vec<(String, Mission, f64)> = presets()
        .iter()
        .map(|entry| {
            let step_s = if entry.name == "voyager-1973" {
                1.0
            } else {
                5.0
            };
            (entry.name.to_string(), preset(entry.name).unwrap(), step_s)
        })
        .collect();
    missions.push((
        "ring-and-can".into(),
        super::inner_wall_tests::ring_and_can(),
        5.0,
    ));
    for (name, mission, step_s) in missions {
        let timeline = fly(&mission, &FlyOptions { n_modes: 3, step_s }).unwrap();
        let new = serde_json::to_value(TimelineJson::new(&mission, &timeline)).unwrap();
        assert_eq!(new["schema"], TIMELINE_JSON_SCHEMA);
        assert_eq!(new["n_rows"].as_u64(), Some(timeline.rows.len() as u64));
        let columns = new["columns"].as_object().unwrap();
        for (name, column) in columns {
            assert_eq!(
                column.as_array().unwrap().len(),
                timeline.rows.len(),
                "{name}"
            );
        }
        let mut used = BTreeSet::new();
        for (i, row) in timeline.rows.iter().enumerate() {
            let old = serde_json::to_value(RowRecord::new(&mission, row)).unwrap();
            convert_row(columns, &mut used, i, &old);
        }
        if timeline.rows.iter().any(|row| row.model().is_some()) {
            let all: BTreeSet<String> = columns.keys().cloned().collect();
            assert_eq!(
                used, all,
                "{name}: columns no field of the row form maps to"
            );
        }
    }
}

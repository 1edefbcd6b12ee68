//! Addressing a numeric value of the mission file: a path of the file's own keys, separated by dots. An element of
//! an array of tables (`[[tank]]`, `[[engine]]`, `[[maneuver]]`, `[[vehicle.mass_item]]`, `[[tank.baffle]]`) is
//! named by its `name`, or by its position from 1 when it has none:
//!
//! | path | value |
//! |---|---|
//! | `engine.lemd.isp` | the `isp` of the engine named `lemd` |
//! | `tank.fuel-1.load_mass` | a tank's load |
//! | `tank.fuel-1.position.z` | one coordinate of an inline table |
//! | `tank.ox-1.baffle.2.height` | the second baffle of a tank |
//! | `vehicle.mass_item.capsule.mass` | a dry mass |
//! | `maneuver.retro.end.delta_v` | a burn's end condition |
//! | `autopilot.kd` | a gain |
//!
//! The value must be written in the file (a default cannot be dispersed) and be a number or a quantity with a unit.

use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::units::{Dimension, parse_quantity};

/// The file's value at a path.
#[derive(Debug, Clone, PartialEq)]
pub struct Nominal {
    /// `None` for a plain number.
    pub dimension: Option<Dimension>,
    pub value_si: f64,
    /// The value as written, quotes included.
    pub span: Range<usize>,
}

/// The value at `path` in mission TOML `text`, or why there is none (a phrase following the path).
pub fn resolve(text: &str, path: &str) -> Result<Nominal, String> {
    let document =
        DeTable::parse(text).map_err(|e| format!("cannot be looked up: {}", e.message()))?;
    let segments: Vec<&str> = path.split('.').collect();
    if segments.iter().any(|s| s.trim().is_empty()) {
        return Err(
            "has an empty part: write keys separated by single dots, e.g. `engine.lemd.isp`".into(),
        );
    }
    let mut table: &DeTable = document.get_ref();
    let mut walked = String::new();
    let mut i = 0;
    loop {
        let key = segments[i];
        let Some(value) = table
            .iter()
            .find(|(k, _)| k.get_ref().as_ref() == key)
            .map(|(_, v)| v)
        else {
            let known: Vec<String> = table.keys().map(|k| k.get_ref().to_string()).collect();
            return Err(format!(
                "is not in the mission file: {} has no key '{key}' (it has: {})",
                if walked.is_empty() {
                    "the file".to_string()
                } else {
                    format!("'{walked}'")
                },
                known.join(", ")
            ));
        };
        push(&mut walked, key);
        i += 1;
        let mut value: &Spanned<DeValue> = value;
        // An array of tables: the next part picks an element by name or by position.
        if let DeValue::Array(array) = value.get_ref() {
            let Some(&pick) = segments.get(i) else {
                return Err(format!(
                    "names a list ('{walked}'), not a value: add an element's name"
                ));
            };
            let by_name = array.iter().find(|element| {
                element
                    .get_ref()
                    .as_table()
                    .and_then(|t| t.iter().find(|(k, _)| k.get_ref().as_ref() == "name"))
                    .and_then(|(_, v)| v.get_ref().as_str())
                    == Some(pick)
            });
            let by_position = || {
                pick.parse::<usize>()
                    .ok()
                    .filter(|n| (1..=array.len()).contains(n))
                    .map(|n| &array[n - 1])
            };
            value = by_name.or_else(by_position).ok_or_else(|| {
                let names: Vec<&str> = array
                    .iter()
                    .filter_map(|e| {
                        e.get_ref()
                            .as_table()
                            .and_then(|t| t.iter().find(|(k, _)| k.get_ref().as_ref() == "name"))
                            .and_then(|(_, v)| v.get_ref().as_str())
                    })
                    .collect();
                format!(
                    "is not in the mission file: '{walked}' has no element named '{pick}' (it has: {}; or give a \
                     position from 1 to {})",
                    names.join(", "),
                    array.len()
                )
            })?;
            push(&mut walked, pick);
            i += 1;
        }
        match value.get_ref() {
            DeValue::Table(inner) if i < segments.len() => table = inner,
            DeValue::Table(_) | DeValue::Array(_) => {
                return Err(format!(
                    "names a table ('{walked}'), not a value: add one of its keys"
                ));
            }
            _ if i < segments.len() => {
                return Err(format!("goes past a value: '{walked}' is not a table"));
            }
            leaf => return nominal(text, value.span(), leaf),
        }
    }
}

fn push(walked: &mut String, key: &str) {
    if !walked.is_empty() {
        walked.push('.');
    }
    walked.push_str(key);
}

/// The value of a leaf: a plain number, or a quantity whose dimension its unit tells.
fn nominal(text: &str, span: Range<usize>, leaf: &DeValue) -> Result<Nominal, String> {
    let number = |s: &str| {
        s.replace('_', "")
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
    };
    match leaf {
        DeValue::Float(x) => number(x.as_str()),
        DeValue::Integer(n) if n.radix() == 10 => number(n.as_str()),
        DeValue::String(s) => {
            let found = Dimension::ALL
                .iter()
                .find_map(|&d| parse_quantity(s, d).ok().map(|v| (d, v)));
            return match found {
                Some((dimension, value_si)) => Ok(Nominal {
                    dimension: Some(dimension),
                    value_si,
                    span,
                }),
                None => Err(format!(
                    "is '{s}' in the mission file ({}), not a number or a quantity with a unit that can be dispersed",
                    &text[span.clone()]
                )),
            };
        }
        _ => None,
    }
    .map(|value_si| Nominal {
        dimension: None,
        value_si,
        span: span.clone(),
    })
    .ok_or_else(|| format!("is {} in the mission file, not a number", &text[span]))
}

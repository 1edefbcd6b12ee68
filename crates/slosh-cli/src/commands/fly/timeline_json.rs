//! `timeline.json` written straight from the timeline, a column at a time: the bytes of
//! `serde_json::to_writer(TimelineJson)` (compact) and a newline, without building any column's array.
//!
//! A 0.01-s flight of `voyager-1973` is 313,000 rows: the file is about as large as `timeline.csv`, and most of
//! the time goes into the text of its numbers. Cells equal to the one above them (the vehicle's columns for every
//! tank at one time, the memo's pairs of equal tanks) reuse its text; the rest are written by `zmij`, the
//! formatter serde_json itself uses.

use std::io::{self, Write};

use slosh::mission::output::has_inner_wall;
use slosh::mission::timeline_columns::{Cell, TimelineColumn, TimelineJson, timeline_columns};
use slosh::mission::{Mission, Timeline, TimelineRow};

/// Bytes gathered before each write: large writes, a buffer that stays in cache.
const BLOCK_BYTES: usize = 1 << 20;

/// Number columns gathered per pass over the rows: 12 columns of 313,000 rows are 30 MB (counted in the memory
/// budget: [`crate::input::memory::fly_bytes_per_row`]).
pub const GROUP: usize = 12;

/// `"name":[`, after a comma unless it is the first column.
fn key(buffer: &mut Vec<u8>, c: usize, column: &TimelineColumn) -> io::Result<()> {
    if c > 0 {
        buffer.push(b',');
    }
    serde_json::to_writer(&mut *buffer, &column.name)?;
    buffer.extend_from_slice(b":[");
    Ok(())
}

/// The cells of `group`'s columns, column after column, NaN for null, into `scratch`.
fn gather(group: &[TimelineColumn], rows: &[TimelineRow], scratch: &mut Vec<f64>) {
    let n = rows.len();
    scratch.clear();
    scratch.resize(group.len() * n, f64::NAN);
    for (i, row) in rows.iter().enumerate() {
        for (j, column) in group.iter().enumerate() {
            if let Some(x) = column.number(row) {
                scratch[j * n + i] = x;
            }
        }
    }
}

/// Writes `timeline.json` (compact, then a newline) to `out`.
pub fn write_timeline_json(
    mission: &Mission,
    timeline: &Timeline,
    mut out: impl Write,
) -> io::Result<()> {
    let record = TimelineJson::new(mission, timeline);
    // The same field order as `TimelineJson`'s derived serializer.
    let mut buffer = Vec::with_capacity(BLOCK_BYTES + 4096);
    buffer.extend_from_slice(b"{\"schema\":");
    serde_json::to_writer(&mut buffer, record.schema)?;
    buffer.extend_from_slice(b",\"inputs\":");
    serde_json::to_writer(&mut buffer, &record.inputs)?;
    buffer.extend_from_slice(b",\"conventions\":");
    serde_json::to_writer(&mut buffer, &record.conventions)?;
    write!(buffer, ",\"n_rows\":{},\"columns\":{{", record.n_rows)?;
    let columns = timeline_columns(timeline.n_modes, has_inner_wall(mission));
    let rows = &timeline.rows;
    // Number columns are gathered GROUP at a time in one pass over the rows (each pass reads every row's model from
    // memory once: a pass per column cost more than the formatting), then written a column at a time.
    // Reserved whole at once: grown group by group, it would hold a smaller group's block beside the larger while
    // one is copied into the other.
    let mut scratch: Vec<f64> = Vec::with_capacity(GROUP.saturating_mul(rows.len()));
    let mut c = 0;
    while c < columns.len() {
        let run = columns[c..]
            .iter()
            .take(GROUP)
            .take_while(|column| column.is_number())
            .count();
        if run == 0 {
            key(&mut buffer, c, &columns[c])?;
            cells(&columns[c], mission, rows, &mut buffer, &mut out)?;
            buffer.push(b']');
            c += 1;
            continue;
        }
        let group = &columns[c..c + run];
        gather(group, rows, &mut scratch);
        for (j, column) in group.iter().enumerate() {
            key(&mut buffer, c + j, column)?;
            numbers(
                &scratch[j * rows.len()..(j + 1) * rows.len()],
                &mut buffer,
                &mut out,
            )?;
            buffer.push(b']');
        }
        c += run;
    }
    buffer.extend_from_slice(b"}}\n");
    out.write_all(&buffer)?;
    out.flush()
}

/// A number column's cells (NaN for null), comma-separated, appended to `buffer` (written to `out` whenever it fills).
fn numbers(values: &[f64], buffer: &mut Vec<u8>, out: &mut impl Write) -> io::Result<()> {
    let mut floats = zmij::Buffer::new();
    // The text of the last number written and its bits (NaN's bits never match a finite number's).
    let mut last_bits = f64::NAN.to_bits();
    let mut last = [0u8; 32];
    let mut last_len = 0;
    for (i, &x) in values.iter().enumerate() {
        if i > 0 {
            buffer.push(b',');
        }
        if x.is_finite() {
            if x.to_bits() != last_bits {
                let text = floats.format_finite(x).as_bytes();
                last[..text.len()].copy_from_slice(text);
                last_len = text.len();
                last_bits = x.to_bits();
            }
            buffer.extend_from_slice(&last[..last_len]);
        } else {
            // serde_json writes a non-finite number as null too.
            buffer.extend_from_slice(b"null");
        }
        if buffer.len() >= BLOCK_BYTES {
            out.write_all(buffer)?;
            buffer.clear();
        }
    }
    Ok(())
}

/// A text or count column's cells, comma-separated, appended to `buffer` (written to `out` whenever it fills).
fn cells(
    column: &TimelineColumn,
    mission: &Mission,
    rows: &[TimelineRow],
    buffer: &mut Vec<u8>,
    out: &mut impl Write,
) -> io::Result<()> {
    let mut last: Option<(Cell, Vec<u8>)> = None;
    for (i, row) in rows.iter().enumerate() {
        if i > 0 {
            buffer.push(b',');
        }
        let cell = column.cell(mission, row);
        match &last {
            Some((previous, text)) if *previous == cell => buffer.extend_from_slice(text),
            _ => {
                let text = serde_json::to_vec(&cell)?;
                buffer.extend_from_slice(&text);
                last = Some((cell, text));
            }
        }
        if buffer.len() >= BLOCK_BYTES {
            out.write_all(buffer)?;
            buffer.clear();
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use slosh::mission::{FlyOptions, fly, preset, presets};

    /// Byte for byte the whole record's serialization, for every preset (coasts, true shapes, rows outside the
    /// model), a torus beside a cylinder (the inner wall's wave, null on the cylinder's rows) and at a step whose
    /// columns span more than one write.
    #[test]
    fn columns_write_the_bytes_of_the_whole_record() {
        let ring = super::super::output_size::tests::RING_AND_CAN;
        let mut missions: Vec<(&str, Mission)> = presets()
            .iter()
            .map(|entry| (entry.name, preset(entry.name).unwrap()))
            .collect();
        missions.push((
            "ring-and-can",
            Mission::from_toml_str(ring, "ring.toml").unwrap(),
        ));
        for (name, mission) in missions {
            // 1 s: each of voyager-1973's columns at 3,148 rows is a few kB; the whole file spans several writes.
            let steps: &[f64] = if name == "voyager-1973" || name == "ring-and-can" {
                &[5.0, 1.0]
            } else {
                &[5.0]
            };
            for &step_s in steps {
                let options = FlyOptions { n_modes: 3, step_s };
                let timeline = fly(&mission, &options).unwrap();
                let mut whole =
                    serde_json::to_vec(&TimelineJson::new(&mission, &timeline)).unwrap();
                whole.push(b'\n');
                let mut streamed = Vec::new();
                write_timeline_json(&mission, &timeline, &mut streamed).unwrap();
                assert!(
                    whole == streamed,
                    "{name} at {step_s} s: {} rows",
                    timeline.rows.len()
                );
            }
        }
    }
}

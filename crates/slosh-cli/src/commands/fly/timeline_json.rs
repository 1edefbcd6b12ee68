//! `timeline.json` written a block of rows at a time: the bytes of `serde_json::to_writer(TimelineRecord)` (compact)
//! and its newline, without holding every row's record at once.
//!
//! A 0.01-s flight of `voyager-1973` is 313,000 rows and about 900 MB of JSON. Serializing the whole
//! [`TimelineRecord`] first built every row's record (its model's modes and strings on the heap: about 250 MB) and
//! then wrote through an 8 KiB buffer; here each block of rows is serialized into a reused buffer, on every
//! available core as `timeline.csv` is, and written in order with one large write per block.

use std::io::{self, Write};

use slosh::mission::output::{CONVENTIONS, InputsRecord, RowRecord};
use slosh::mission::{Mission, Timeline, TimelineRow};

/// Rows serialized per block, split among the threads: about 2.9 kB a row at 3 modes, so a few MB a block.
const BLOCK_ROWS: usize = 1 << 11;

/// Writes `timeline.json` (compact, then a newline) to `out`.
pub fn write_timeline_json(
    mission: &Mission,
    timeline: &Timeline,
    mut out: impl Write,
) -> io::Result<()> {
    // The same field order as `TimelineRecord`'s derived serializer: inputs, conventions, rows.
    let mut head = b"{\"inputs\":".to_vec();
    serde_json::to_writer(&mut head, &InputsRecord::new(mission, timeline))?;
    head.extend_from_slice(b",\"conventions\":");
    serde_json::to_writer(&mut head, &CONVENTIONS)?;
    head.extend_from_slice(b",\"rows\":[");
    out.write_all(&head)?;
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 16);
    let mut buffers: Vec<Vec<u8>> = vec![Vec::new(); threads];
    let mut first = true;
    for block in timeline.rows.chunks(BLOCK_ROWS) {
        let part = block.len().div_ceil(threads);
        for buffer in &mut buffers {
            buffer.clear();
        }
        if threads == 1 || block.len() < 256 {
            rows_json(mission, block, &mut buffers[0])?;
        } else {
            std::thread::scope(|scope| -> io::Result<()> {
                let mut parts = block.chunks(part).zip(buffers.iter_mut());
                let head = parts.next();
                let workers: Vec<_> = parts
                    .map(|(rows, buffer)| scope.spawn(move || rows_json(mission, rows, buffer)))
                    .collect();
                if let Some((rows, buffer)) = head {
                    rows_json(mission, rows, buffer)?;
                }
                for worker in workers {
                    worker
                        .join()
                        .map_err(|_| io::Error::other("a timeline.json worker panicked"))??;
                }
                Ok(())
            })?;
        }
        for buffer in buffers.iter().filter(|b| !b.is_empty()) {
            // Each buffer starts with its first row's comma; the very first row of the file has none.
            let bytes = if first { &buffer[1..] } else { &buffer[..] };
            out.write_all(bytes)?;
            first = false;
        }
    }
    out.write_all(b"]}\n")?;
    out.flush()
}

/// Each row as `,{...}` (a leading comma on every row), appended to `out`.
fn rows_json(mission: &Mission, rows: &[TimelineRow], out: &mut Vec<u8>) -> io::Result<()> {
    for row in rows {
        out.push(b',');
        serde_json::to_writer(&mut *out, &RowRecord::new(mission, row))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use slosh::mission::output::TimelineRecord;
    use slosh::mission::{FlyOptions, fly, preset, presets};

    /// Byte for byte the whole record's serialization, for every preset (coasts, true shapes, rows outside the
    /// model) and at a step whose rows span more than one block.
    #[test]
    fn blocks_write_the_bytes_of_the_whole_record() {
        for entry in presets() {
            let mission = preset(entry.name).unwrap();
            // 1 s: voyager-1973's 3,148 rows span two blocks.
            let steps: &[f64] = if entry.name == "voyager-1973" {
                &[5.0, 1.0]
            } else {
                &[5.0]
            };
            for &step_s in steps {
                let options = FlyOptions { n_modes: 3, step_s };
                let timeline = fly(&mission, &options).unwrap();
                let mut whole =
                    serde_json::to_vec(&TimelineRecord::new(&mission, &timeline)).unwrap();
                whole.push(b'\n');
                let mut streamed = Vec::new();
                write_timeline_json(&mission, &timeline, &mut streamed).unwrap();
                assert!(
                    whole == streamed,
                    "{} at {step_s} s: {} rows",
                    entry.name,
                    timeline.rows.len()
                );
            }
        }
    }
}

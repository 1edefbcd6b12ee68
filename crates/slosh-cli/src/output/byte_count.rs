//! The bytes a table file will take, counted before it is written: its own writer runs into a [`Counter`] on the
//! file of no records (the header) and on a sample of its records spread evenly over them ([`sample`]); the
//! sample's mean bytes a record, times the records, plus the header is the file's size ([`scaled`]). A record's
//! text depends on its own numbers alone, so the sample's mean is the whole file's to within the spread of the
//! numbers' lengths, which the caller's margin covers. `slosh fly`'s timeline files
//! ([`crate::commands::fly::output_size`]) and `slosh stability`'s tables are counted so.

use std::io::{self, Write};

/// A writer that counts the bytes it is given and keeps none.
#[derive(Default)]
pub struct Counter(pub u64);

impl Write for Counter {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        self.0 += bytes.len() as u64;
        Ok(bytes.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// The bytes `write` puts out.
pub fn counted(write: impl FnOnce(&mut Counter) -> io::Result<()>) -> io::Result<u64> {
    let mut counter = Counter::default();
    write(&mut counter)?;
    Ok(counter.0)
}

/// The indices of `k` records spread evenly over `all` (every index when `k >= all`), in order.
pub fn sample(all: usize, k: usize) -> Vec<usize> {
    if k >= all {
        return (0..all).collect();
    }
    (0..k).map(|i| i * all / k).collect()
}

/// The file's bytes: `header` (the file of no records) and the mean a record of `sampled` bytes written for
/// `n_sampled` records, scaled to `all` records and raised by `margin` when the sample is not every record.
pub fn scaled(header: u64, sampled: u64, n_sampled: usize, all: usize, margin: f64) -> f64 {
    let per_record = sampled.saturating_sub(header) as f64 / n_sampled.max(1) as f64;
    let margin = if n_sampled >= all { 1.0 } else { margin };
    header as f64 + (per_record * all as f64 * margin).ceil()
}

#[cfg(test)]
mod tests {
    use super::{sample, scaled};

    #[test]
    fn a_sample_spreads_over_the_records_and_scales_back() {
        assert_eq!(sample(3, 5), vec![0, 1, 2]);
        assert_eq!(sample(10, 4), vec![0, 2, 5, 7]);
        // Every record sampled: the bytes written, to the byte, whatever the margin.
        assert_eq!(scaled(10, 110, 4, 4, 1.5), 110.0);
        // A quarter sampled: four times the records' bytes, raised by the margin.
        assert_eq!(scaled(10, 110, 4, 16, 1.0), 410.0);
        assert_eq!(scaled(10, 110, 4, 16, 1.02), 418.0);
    }
}

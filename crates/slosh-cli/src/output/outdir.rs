//! Output directories written whole or not at all (through [`crate::output::Staged`]), and the file writers the
//! commands share.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::Path;

use serde::Serialize;

use crate::input::CliError;
use crate::output::Staged;

/// Runs `fill` on the staging directory and, if it succeeds, puts it in place of the output directory whole
/// ([`crate::output::Staged`]). The command begins `staged` before its work, so that an output directory slosh may
/// not replace is refused first.
pub fn write_dir(
    staged: Staged,
    fill: impl FnOnce(&Path) -> std::io::Result<()>,
) -> Result<(), CliError> {
    fill(staged.dir()).map_err(CliError::Output)?;
    staged.commit()?;
    Ok(())
}

/// Writes one JSON file (pretty or compact) and flushes it to disk.
pub fn write_json(path: &Path, value: &impl Serialize, pretty: bool) -> std::io::Result<()> {
    let mut writer = BufWriter::new(fs::File::create(path)?);
    if pretty {
        serde_json::to_writer_pretty(&mut writer, value)?;
    } else {
        serde_json::to_writer(&mut writer, value)?;
    }
    writer.write_all(b"\n")?;
    writer.into_inner().map_err(|e| e.into_error())?.sync_all()
}

/// Writes a text file and flushes it to disk.
pub fn write_text(path: &Path, text: &str) -> std::io::Result<()> {
    let mut file = fs::File::create(path)?;
    file.write_all(text.as_bytes())?;
    file.sync_all()
}

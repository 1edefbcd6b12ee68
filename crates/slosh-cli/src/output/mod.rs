//! Writing output whole or not at all: an output directory that slosh owns and replaces whole ([`Staged`], see
//! [`staged`]), one file replaced by a rename ([`write_file`]), large files past the page cache ([`direct`]); the
//! progress bar and the display units.

pub mod byte_count;
pub mod direct;
pub mod display_units;
pub mod number;
pub mod outdir;
pub mod progress;
pub mod staged;
pub mod table;

pub use staged::Staged;

use std::fs;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("output file name '{name}' must be a relative path inside the output directory")]
    BadName { name: String },
    /// An output path that slosh may not replace (a user's directory, a file, the current directory): a usage
    /// error, found before any work.
    #[error("{}: {problem}", path.display())]
    Refused { path: PathBuf, problem: String },
}

pub(crate) fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes one file whole or not at all: into a temporary sibling (same directory, so the rename is atomic), flushed,
/// then renamed over `path`. On failure the previous file, if any, is left as it was.
pub fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), OutputError> {
    use std::io::Write;
    let parent = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&parent).map_err(io(&parent))?;
    let stem = path
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let mut staged = tempfile::Builder::new()
        .prefix(&format!(".{stem}.partial-"))
        .tempfile_in(&parent)
        .map_err(io(&parent))?;
    staged.write_all(bytes.as_ref()).map_err(io(path))?;
    // A temporary file is private (0600); the output is an ordinary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        fs::set_permissions(staged.path(), fs::Permissions::from_mode(0o644)).map_err(io(path))?;
    }
    staged.as_file().sync_all().map_err(io(path))?;
    staged.persist(path).map_err(|error| OutputError::Io {
        path: path.to_path_buf(),
        source: error.error,
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn one_file_is_replaced_whole_and_leaves_no_temporary() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("sub/export.json");
        write_file(&out, "{}").unwrap();
        write_file(&out, "{\"new\": 1}").unwrap();
        assert_eq!(fs::read_to_string(&out).unwrap(), "{\"new\": 1}");
        assert_eq!(entries(&root.path().join("sub")), ["export.json"]);
        let dir = root.path().join("a-directory");
        fs::create_dir(&dir).unwrap();
        assert!(write_file(&dir, "x").is_err());
        assert_eq!(entries(root.path()), ["a-directory", "sub"]);
    }
}

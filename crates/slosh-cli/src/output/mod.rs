//! Writing a set of output files so that a failure leaves no partial output behind.
//!
//! Every file is first written into a fresh hidden sibling of the output directory (same parent, so the same file
//! system and `rename` is atomic). Only when all of them were written does [`Staged::commit`] move them into place:
//! - if the output directory does not exist, the whole staging directory is renamed to it in one step;
//! - if it exists, each staged file replaces its namesake by rename (each file is then old or new, never torn).
//!   Files in the directory that this run did not write are left alone: `--out .` must never delete a user's files.
//!
//! Dropping a [`Staged`] without committing removes the staging directory, so an error return (`?`) cleans up.

pub mod display_units;
pub mod number;
pub mod outdir;
pub mod progress;
pub mod table;

use std::fs;
use std::path::{Component, Path, PathBuf};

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
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Output files being written, not yet visible in the output directory.
#[derive(Debug)]
pub struct Staged {
    target: PathBuf,
    staging: tempfile::TempDir,
}

impl Staged {
    /// Starts writing into `target`, creating its parent directories if needed.
    pub fn begin(target: impl Into<PathBuf>) -> Result<Self, OutputError> {
        let target = target.into();
        let parent = match target.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent).map_err(io(&parent))?;
        let stem = target
            .file_name()
            .map(|name| name.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let staging = tempfile::Builder::new()
            .prefix(&format!(".{stem}.partial-"))
            .tempdir_in(&parent)
            .map_err(io(&parent))?;
        Ok(Staged { target, staging })
    }

    /// Where a file named `name` (relative, may contain subdirectories) is staged, with its parent created, for
    /// callers that stream into a file themselves.
    pub fn path(&self, name: &str) -> Result<PathBuf, OutputError> {
        let relative = Path::new(name);
        let plain = relative
            .components()
            .all(|c| matches!(c, Component::Normal(_)));
        if !plain || name.is_empty() {
            return Err(OutputError::BadName { name: name.into() });
        }
        let path = self.staging.path().join(relative);
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent).map_err(io(parent))?;
        }
        Ok(path)
    }

    /// Stages one file's whole contents.
    /// The staging directory itself, for writers that take a directory.
    pub fn dir(&self) -> &Path {
        self.staging.path()
    }

    pub fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> Result<(), OutputError> {
        let path = self.path(name)?;
        fs::write(&path, bytes).map_err(io(&path))
    }

    /// Moves every staged file into the output directory; see the module documentation for what that replaces.
    pub fn commit(self) -> Result<PathBuf, OutputError> {
        let Staged { target, staging } = self;
        if !target.exists() {
            let kept = staging.keep();
            return match fs::rename(&kept, &target) {
                Ok(()) => Ok(target),
                Err(source) => {
                    let _ = fs::remove_dir_all(&kept);
                    Err(OutputError::Io {
                        path: target,
                        source,
                    })
                }
            };
        }
        if !target.is_dir() {
            return Err(OutputError::Io {
                path: target,
                source: std::io::Error::new(
                    std::io::ErrorKind::AlreadyExists,
                    "exists and is not a directory",
                ),
            });
        }
        move_into(staging.path(), &target)?;
        Ok(target)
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

/// Renames each file under `from` to the same relative place under `to`, creating directories as needed.
fn move_into(from: &Path, to: &Path) -> Result<(), OutputError> {
    for entry in fs::read_dir(from).map_err(io(from))? {
        let entry = entry.map_err(io(from))?;
        let source = entry.path();
        let destination = to.join(entry.file_name());
        if entry.file_type().map_err(io(&source))?.is_dir() {
            fs::create_dir_all(&destination).map_err(io(&destination))?;
            move_into(&source, &destination)?;
        } else {
            fs::rename(&source, &destination).map_err(io(&destination))?;
        }
    }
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
    fn a_new_directory_appears_whole_and_no_staging_remains() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("a/b/slosh-out");
        let staged = Staged::begin(&out).unwrap();
        staged.write("timeline.csv", "t_s\n0\n").unwrap();
        staged.write("plots/omega.svg", "<svg/>").unwrap();
        assert!(!out.exists(), "nothing visible before commit");
        assert_eq!(staged.commit().unwrap(), out);
        assert_eq!(entries(&out), ["plots", "timeline.csv"]);
        assert_eq!(
            fs::read_to_string(out.join("plots/omega.svg")).unwrap(),
            "<svg/>"
        );
        assert_eq!(entries(&root.path().join("a/b")), ["slosh-out"]);
    }

    #[test]
    fn an_existing_directory_gets_its_files_replaced_and_keeps_the_others() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("out");
        fs::create_dir_all(out.join("plots")).unwrap();
        fs::write(out.join("timeline.csv"), "old").unwrap();
        fs::write(out.join("plots/old.svg"), "old").unwrap();
        fs::write(out.join("notes.txt"), "mine").unwrap();
        let staged = Staged::begin(&out).unwrap();
        staged.write("timeline.csv", "new").unwrap();
        staged.write("plots/new.svg", "new").unwrap();
        assert_eq!(fs::read_to_string(out.join("timeline.csv")).unwrap(), "old");
        staged.commit().unwrap();
        assert_eq!(fs::read_to_string(out.join("timeline.csv")).unwrap(), "new");
        assert_eq!(fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
        assert_eq!(entries(&out.join("plots")), ["new.svg", "old.svg"]);
        assert_eq!(entries(root.path()), ["out"]);
    }

    #[test]
    fn a_failure_before_commit_leaves_nothing() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("out");
        let failed = (|| -> Result<(), OutputError> {
            let staged = Staged::begin(&out)?;
            staged.write("timeline.csv", "partial")?;
            staged.write("../escape.txt", "no")?;
            staged.commit().map(drop)
        })();
        assert!(matches!(failed, Err(OutputError::BadName { .. })));
        assert!(
            entries(root.path()).is_empty(),
            "{:?}",
            entries(root.path())
        );
    }

    #[test]
    fn names_must_stay_inside() {
        let root = tempfile::tempdir().unwrap();
        let staged = Staged::begin(root.path().join("out")).unwrap();
        for bad in ["", "/etc/passwd", "../x", "a/../../x", "./x"] {
            assert!(staged.path(bad).is_err(), "{bad}");
        }
        assert!(staged.path("a/b.csv").is_ok());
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

    #[test]
    fn a_file_where_the_directory_should_be_is_an_error() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("out");
        fs::write(&out, "a file").unwrap();
        let staged = Staged::begin(&out).unwrap();
        staged.write("x.csv", "x").unwrap();
        assert!(matches!(staged.commit(), Err(OutputError::Io { .. })));
        assert_eq!(entries(root.path()), ["out"], "staging removed");
    }
}

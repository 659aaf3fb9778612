//! Writing a file whole or not at all. The bytes go to a hidden temporary
//! file beside the destination (`.NAME.XXXXXX.partial`, made by `tempfile`
//! with the permissions `File::create` would give, not tempfile's
//! owner-only ones), which takes the destination's name only when it is
//! complete and on disk. Until then, and whenever writing fails or the
//! [`OutputFile`] is dropped unfinished, the destination holds what it held
//! before and no temporary file stays behind.
//!
//! The last step is a rename, of one of two kinds:
//! - [`OutputFile::commit`] replaces a file of that name, atomically (a
//!   reader sees the old file or the new one, never a mix): `minirt
//!   render -o`.
//! - [`OutputFile::commit_new`] never replaces one: it takes the first of
//!   its names that no file has, each tried by a rename that fails when
//!   the name exists (`persist_noclobber`), so a file made meanwhile by
//!   another program is kept too: the viewer's snapshots.

use std::fmt;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// What was being done when writing an output file failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputStep {
    /// Making the temporary file beside the destination (e.g. a missing or
    /// read-only folder).
    Create,
    /// Writing, flushing or syncing the bytes (e.g. a full disk, or the
    /// encoder's own error).
    Write,
    /// Renaming the finished file onto its name (or, for
    /// [`OutputFile::commit_new`], finding a name no file has).
    Rename,
}

/// Why an output file was not written: which file, at which step, and the
/// system's error. Shown as `cannot write PATH: ERROR`.
#[derive(Debug)]
pub struct OutputFileError {
    path: PathBuf,
    step: OutputStep,
    error: std::io::Error,
}

impl OutputFileError {
    fn new(path: &Path, step: OutputStep, error: std::io::Error) -> OutputFileError {
        OutputFileError {
            path: path.to_path_buf(),
            step,
            error,
        }
    }

    /// The file that was not written (for a name already taken, that name).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The step that failed.
    pub fn step(&self) -> OutputStep {
        self.step
    }

    /// The system's (or the encoder's) error.
    pub fn io_error(&self) -> &std::io::Error {
        &self.error
    }
}

impl fmt::Display for OutputFileError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "cannot write {}: {}", self.path.display(), self.error)
    }
}

impl std::error::Error for OutputFileError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.error)
    }
}

/// An output file being made: its temporary file exists, its name is not
/// taken yet. Dropping it unfinished removes the temporary file.
#[derive(Debug)]
pub struct OutputFile {
    path: PathBuf,
    file: NamedTempFile,
}

impl OutputFile {
    /// Makes the temporary file beside `path` (in the working directory
    /// for a bare file name), so that a folder that cannot be written is
    /// found before any work is done.
    pub fn create(path: &Path) -> Result<OutputFile, OutputFileError> {
        let name = path
            .file_name()
            .ok_or_else(|| OutputFileError::new(path, OutputStep::Create, std::io::Error::other("not a file name")))?;
        let folder = match path.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent,
            _ => Path::new("."),
        };
        // `make_in` with a plain `create_new`: the file gets `File::create`'s
        // permissions, and an error reads as the system's, without
        // tempfile's annotation naming the temporary file.
        let file = tempfile::Builder::new()
            .prefix(&format!(".{}.", name.to_string_lossy()))
            .suffix(".partial")
            .make_in(folder, |temporary| {
                std::fs::File::options().write(true).create_new(true).open(temporary)
            })
            .map_err(|error| OutputFileError::new(path, OutputStep::Create, error))?;
        Ok(OutputFile {
            path: path.to_path_buf(),
            file,
        })
    }

    /// The destination given to [`OutputFile::create`].
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file, for a program that must remove it itself before
    /// exiting at once (the command's second Ctrl-C).
    pub fn temporary_path(&self) -> &Path {
        self.file.path()
    }

    /// Writes the file with `write`, then renames it onto its destination,
    /// replacing any file of that name.
    pub fn commit(self, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), OutputFileError> {
        let path = self.path.clone();
        let file = self.finish(write)?;
        file.persist(&path)
            .map_err(|failed| OutputFileError::new(&path, OutputStep::Rename, failed.error))?;
        Ok(())
    }

    /// Writes the file with `write`, then gives it the first of `names` that
    /// no file has, never replacing one; returns that name. The names should
    /// be in the destination's folder (a rename cannot leave its file
    /// system). When every name is taken the error is the last one's.
    pub fn commit_new(
        self,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
        names: impl IntoIterator<Item = PathBuf>,
    ) -> Result<PathBuf, OutputFileError> {
        let mut taken = self.path.clone();
        let mut file = self.finish(write)?;
        for name in names {
            match file.persist_noclobber(&name) {
                Ok(_) => return Ok(name),
                Err(failed) if failed.error.kind() == std::io::ErrorKind::AlreadyExists => {
                    file = failed.file;
                    taken = name;
                }
                Err(failed) => return Err(OutputFileError::new(&name, OutputStep::Rename, failed.error)),
            }
        }
        Err(OutputFileError::new(
            &taken,
            OutputStep::Rename,
            std::io::Error::new(std::io::ErrorKind::AlreadyExists, "every name is taken"),
        ))
    }

    /// Writes the bytes and puts them on disk; the file keeps its temporary name.
    fn finish(
        self,
        write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<NamedTempFile, OutputFileError> {
        let failed = |error| OutputFileError::new(&self.path, OutputStep::Write, error);
        let mut writer = BufWriter::new(self.file);
        write(&mut writer).map_err(failed)?;
        let file = writer.into_inner().map_err(|error| failed(error.into_error()))?;
        file.as_file().sync_all().map_err(failed)?;
        Ok(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names_in(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .expect("readable")
            .map(|entry| entry.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_file_appears_whole_under_its_name_with_the_usual_permissions() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        let output = OutputFile::create(&path).expect("created");
        let temporary = names_in(dir.path());
        assert_eq!(temporary.len(), 1);
        assert!(temporary[0].starts_with(".out.png.") && temporary[0].ends_with(".partial"));
        assert_eq!(output.temporary_path(), dir.path().join(&temporary[0]));
        assert!(!path.exists(), "nothing under the output name before the commit");
        output.commit(|w| w.write_all(b"picture")).expect("committed");
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
        assert_eq!(std::fs::read(&path).expect("read"), b"picture");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            let mode = std::fs::metadata(&path).expect("meta").permissions().mode();
            assert_ne!(
                mode & 0o044,
                0,
                "readable by others as File::create makes it (umask allowing)"
            );
        }
    }

    #[test]
    fn commit_replaces_an_existing_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        std::fs::write(&path, "old").expect("written");
        let output = OutputFile::create(&path).expect("created");
        output.commit(|w| w.write_all(b"new")).expect("committed");
        assert_eq!(std::fs::read(&path).expect("read"), b"new");
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
    }

    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        std::fs::write(&path, "old").expect("written");
        let output = OutputFile::create(&path).expect("created");
        let error = output
            .commit(|w| {
                w.write_all(b"half")?;
                Err(std::io::Error::other("disk full"))
            })
            .expect_err("fails");
        assert_eq!(error.step(), OutputStep::Write);
        assert_eq!(error.path(), path);
        assert_eq!(error.to_string(), format!("cannot write {}: disk full", path.display()));
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
        assert_eq!(std::fs::read(&path).expect("read"), b"old");
    }

    #[test]
    fn a_missing_folder_is_reported_at_once_in_the_system_s_words() {
        let error = OutputFile::create(Path::new("no/such/folder/out.png")).expect_err("refused");
        assert_eq!(error.step(), OutputStep::Create);
        assert_eq!(error.io_error().kind(), std::io::ErrorKind::NotFound);
        let message = error.to_string();
        assert!(
            message.starts_with("cannot write no/such/folder/out.png: "),
            "{message}"
        );
        assert!(
            !message.contains(".partial"),
            "no temporary name in the message: {message}"
        );
    }

    #[test]
    fn dropping_an_unfinished_file_removes_its_temporary_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let output = OutputFile::create(&dir.path().join("out.png")).expect("created");
        assert_eq!(names_in(dir.path()).len(), 1);
        drop(output);
        assert!(names_in(dir.path()).is_empty());
    }

    #[test]
    fn commit_new_takes_the_first_free_name_and_keeps_every_existing_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let names: Vec<PathBuf> = ["a.png", "b.png", "c.png"].iter().map(|n| dir.path().join(n)).collect();
        std::fs::write(&names[0], "first").expect("written");
        std::fs::write(&names[1], "second").expect("written");
        let output = OutputFile::create(&names[0]).expect("created");
        let chosen = output
            .commit_new(|w| w.write_all(b"third"), names.clone())
            .expect("saved");
        assert_eq!(chosen, names[2]);
        assert_eq!(std::fs::read(&names[0]).expect("read"), b"first");
        assert_eq!(std::fs::read(&names[1]).expect("read"), b"second");
        assert_eq!(std::fs::read(&names[2]).expect("read"), b"third");
        assert_eq!(names_in(dir.path()), vec!["a.png", "b.png", "c.png"]);
    }

    #[test]
    fn commit_new_with_every_name_taken_fails_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let names: Vec<PathBuf> = ["a.png", "b.png"].iter().map(|n| dir.path().join(n)).collect();
        for name in &names {
            std::fs::write(name, "kept").expect("written");
        }
        let output = OutputFile::create(&names[0]).expect("created");
        let error = output
            .commit_new(|w| w.write_all(b"new"), names.clone())
            .expect_err("no free name");
        assert_eq!(error.step(), OutputStep::Rename);
        assert_eq!(error.path(), names[1]);
        assert_eq!(error.io_error().kind(), std::io::ErrorKind::AlreadyExists);
        assert_eq!(names_in(dir.path()), vec!["a.png", "b.png"]);
        for name in &names {
            assert_eq!(std::fs::read(name).expect("read"), b"kept");
        }
    }
}

//! The output file of `minirt render`: the library's [`OutputFile`] (a
//! hidden temporary file beside the output, created before rendering starts
//! so that an unwritable folder is reported at once, renamed over the output
//! name only when complete), remembered while it is being written so that a
//! second Ctrl-C, which exits at once, can remove it
//! ([`remove_unfinished`]). A failed run removes it when the
//! [`PendingOutput`] is dropped.

use minirt::io::{OutputFile, OutputFileError};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};

/// The temporary file being written, if any: the one piece of global state,
/// so that the Ctrl-C handler can remove it before exiting at once.
static UNFINISHED: Mutex<Option<PathBuf>> = Mutex::new(None);

/// The output file being produced.
pub struct PendingOutput {
    // Dropped in this order: the file (removing its temporary file unless
    // it was renamed into place), then its registration.
    file: OutputFile,
    registered: Registered,
}

impl PendingOutput {
    /// Reserves `path`: creates the temporary file beside it.
    pub fn create(path: &Path) -> Result<PendingOutput, OutputFileError> {
        let file = OutputFile::create(path)?;
        let registered = Registered::new(file.temporary_path());
        Ok(PendingOutput { file, registered })
    }

    /// The name the picture will have.
    pub fn path(&self) -> &Path {
        self.file.path()
    }

    /// Encodes with `write` into the temporary file (still removable by a
    /// second Ctrl-C meanwhile), then renames it over the output name
    /// (replacing a file of that name).
    pub fn commit(self, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), OutputFileError> {
        let PendingOutput { file, registered } = self;
        let committed = file.commit(write);
        drop(registered);
        committed
    }
}

/// A temporary file remembered in [`UNFINISHED`] until this is dropped.
struct Registered(PathBuf);

impl Registered {
    fn new(temporary: &Path) -> Registered {
        *UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner) = Some(temporary.to_path_buf());
        Registered(temporary.to_path_buf())
    }
}

impl Drop for Registered {
    /// Forgets the temporary file, unless a newer one took its place.
    fn drop(&mut self) {
        let mut unfinished = UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner);
        if unfinished.as_ref() == Some(&self.0) {
            *unfinished = None;
        }
    }
}

/// Removes the temporary file being written, if any (before exiting at once).
pub fn remove_unfinished() {
    if let Some(path) = UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner).take() {
        let _ = std::fs::remove_file(path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tests share [`UNFINISHED`]: they run one at a time.
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

    fn one_at_a_time() -> std::sync::MutexGuard<'static, ()> {
        ONE_AT_A_TIME.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn names_in(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .expect("readable")
            .map(|entry| entry.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_picture_replaces_the_old_one_whole() {
        let _serial = one_at_a_time();
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        std::fs::write(&path, "old").expect("written");
        let output = PendingOutput::create(&path).expect("created");
        assert_eq!(output.path(), path);
        assert_eq!(
            names_in(dir.path()).len(),
            2,
            "the temporary file beside the old picture"
        );
        output.commit(|w| w.write_all(b"picture")).expect("committed");
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
        assert_eq!(std::fs::read(&path).expect("read"), b"picture");
    }

    #[test]
    fn errors_name_the_output_as_the_command_prints_them() {
        let _serial = one_at_a_time();
        let error = PendingOutput::create(Path::new("no/such/folder/out.png"))
            .err()
            .expect("refused");
        let message = error.to_string();
        assert!(
            message.starts_with("cannot write no/such/folder/out.png: "),
            "{message}"
        );
        assert!(
            !message.contains(".partial"),
            "no temporary name in the message: {message}"
        );
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        let failed = PendingOutput::create(&path)
            .expect("created")
            .commit(|_| Err(std::io::Error::other("disk full")))
            .expect_err("fails");
        assert_eq!(
            failed.to_string(),
            format!("cannot write {}: disk full", path.display())
        );
        assert!(names_in(dir.path()).is_empty());
    }

    #[test]
    fn the_unfinished_file_can_be_removed_before_a_forced_exit() {
        let _serial = one_at_a_time();
        let dir = tempfile::tempdir().expect("tempdir");
        let output = PendingOutput::create(&dir.path().join("out.png")).expect("created");
        remove_unfinished();
        assert!(names_in(dir.path()).is_empty());
        drop(output);
        remove_unfinished();
        // While the picture is being written (rendered) too.
        let output = PendingOutput::create(&dir.path().join("out.png")).expect("created");
        let interrupted = output.commit(|w| {
            w.write_all(b"half")?;
            remove_unfinished();
            Ok(())
        });
        assert!(interrupted.is_err(), "nothing left to rename into place");
        assert!(names_in(dir.path()).is_empty());
    }

    #[test]
    fn a_finished_or_dropped_output_is_forgotten() {
        let _serial = one_at_a_time();
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        PendingOutput::create(&path)
            .expect("created")
            .commit(|w| w.write_all(b"picture"))
            .expect("committed");
        drop(PendingOutput::create(&dir.path().join("other.png")).expect("created"));
        remove_unfinished();
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
        assert!(UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner).is_none());
    }
}

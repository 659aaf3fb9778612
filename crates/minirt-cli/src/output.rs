//! Writing the picture so that no half-written file ever sits under the output
//! name: the image goes to a hidden temporary file beside it (`tempfile`),
//! created before rendering starts (so an unwritable folder is reported at
//! once), and is renamed into place (`persist`) only when complete. A failed
//! run removes the temporary file when the [`PendingOutput`] is dropped; a
//! second Ctrl-C, which exits at once, removes it through
//! [`remove_unfinished`].

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};
use tempfile::NamedTempFile;

/// The temporary file being written, if any: the one piece of global state,
/// so that the Ctrl-C handler can remove it before exiting at once.
static UNFINISHED: Mutex<Option<PathBuf>> = Mutex::new(None);

/// The output file being produced.
pub struct PendingOutput {
    final_path: PathBuf,
    temporary_path: PathBuf,
    file: Option<NamedTempFile>,
}

impl PendingOutput {
    /// Reserves `path`: creates the temporary file beside it.
    pub fn create(path: &Path) -> Result<PendingOutput, String> {
        let failed = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
        let name = path
            .file_name()
            .ok_or_else(|| format!("cannot write {}: not a file name", path.display()))?;
        let folder = match path.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent,
            _ => Path::new("."),
        };
        // `make_in` with a plain `create_new`: the file gets the permissions
        // `File::create` would give (tempfile's own are owner-only), and an
        // error reads as the system's, without tempfile's path annotation.
        let file = tempfile::Builder::new()
            .prefix(&format!(".{}.", name.to_string_lossy()))
            .suffix(".partial")
            .make_in(folder, |temporary| {
                std::fs::File::options().write(true).create_new(true).open(temporary)
            })
            .map_err(failed)?;
        let temporary_path = file.path().to_path_buf();
        *UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner) = Some(temporary_path.clone());
        Ok(PendingOutput {
            final_path: path.to_path_buf(),
            temporary_path,
            file: Some(file),
        })
    }

    /// The name the picture will have.
    pub fn path(&self) -> &Path {
        &self.final_path
    }

    /// Encodes with `write` into the temporary file, then renames it into place.
    pub fn commit(mut self, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), String> {
        let failed = |e: std::io::Error| format!("cannot write {}: {e}", self.final_path.display());
        let file = self
            .file
            .take()
            .ok_or_else(|| failed(std::io::Error::other("already written")))?;
        let mut writer = BufWriter::new(file);
        write(&mut writer).map_err(failed)?;
        let file = writer.into_inner().map_err(|e| failed(e.into_error()))?;
        file.as_file().sync_all().map_err(failed)?;
        file.persist(&self.final_path).map_err(|e| failed(e.error))?;
        Ok(())
    }
}

impl Drop for PendingOutput {
    /// Forgets the temporary file (its own drop has removed it, unless it was renamed into place).
    fn drop(&mut self) {
        drop(self.file.take());
        let mut unfinished = UNFINISHED.lock().unwrap_or_else(PoisonError::into_inner);
        if unfinished.as_ref() == Some(&self.temporary_path) {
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
    fn the_picture_appears_whole_under_its_name_with_the_usual_permissions() {
        let _serial = one_at_a_time();
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        let output = PendingOutput::create(&path).expect("created");
        let temporary = names_in(dir.path());
        assert_eq!(temporary.len(), 1);
        assert!(temporary[0].starts_with(".out.png.") && temporary[0].ends_with(".partial"));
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
    fn a_failed_write_leaves_the_old_picture_and_no_temporary_file() {
        let _serial = one_at_a_time();
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("out.png");
        std::fs::write(&path, "old").expect("written");
        let output = PendingOutput::create(&path).expect("created");
        let error = output
            .commit(|w| {
                w.write_all(b"half")?;
                Err(std::io::Error::other("disk full"))
            })
            .expect_err("fails");
        assert!(error.contains("out.png") && error.contains("disk full"), "{error}");
        assert_eq!(names_in(dir.path()), vec!["out.png".to_string()]);
        assert_eq!(std::fs::read(&path).expect("read"), b"old");
    }

    #[test]
    fn a_missing_folder_is_reported_at_once_in_the_system_s_words() {
        let _serial = one_at_a_time();
        let error = PendingOutput::create(Path::new("no/such/folder/out.png"))
            .err()
            .expect("refused");
        assert!(error.starts_with("cannot write no/such/folder/out.png: "), "{error}");
        assert!(!error.contains(".partial"), "no temporary name in the message: {error}");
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
    }
}

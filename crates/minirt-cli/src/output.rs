//! Writing the picture so that no half-written file ever sits under the output
//! name: the image goes to a hidden temporary file beside it, created before
//! rendering starts (so an unwritable folder is reported at once), and is
//! renamed into place only when complete.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The output file being produced.
pub struct PendingOutput {
    final_path: PathBuf,
    temporary_path: PathBuf,
    file: Option<File>,
}

impl PendingOutput {
    /// Reserves `path`: creates the temporary file beside it.
    pub fn create(path: &Path) -> Result<PendingOutput, String> {
        let name = path
            .file_name()
            .ok_or_else(|| format!("cannot write {}: not a file name", path.display()))?;
        let temporary_name = format!(".{}.partial-{}", name.to_string_lossy(), std::process::id());
        let temporary_path = path.with_file_name(temporary_name);
        let file = File::create(&temporary_path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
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
        file.sync_all().map_err(failed)?;
        std::fs::rename(&self.temporary_path, &self.final_path).map_err(failed)?;
        Ok(())
    }
}

impl Drop for PendingOutput {
    /// Removes the temporary file unless it was renamed into place.
    fn drop(&mut self) {
        if self.temporary_path.exists() {
            let _ = std::fs::remove_file(&self.temporary_path);
        }
    }
}

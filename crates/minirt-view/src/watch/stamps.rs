//! What a watched file looks like on disk, to tell a real change from a
//! look: modification time, size and file id (a save by rename gives the
//! name a new file, so the id changes even when the time does not).

use std::fs::Metadata;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// One file's state on disk.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stamp {
    /// Last modification time.
    pub modified: SystemTime,
    /// Size in bytes.
    pub len: u64,
    /// The inode on Unix (0 elsewhere).
    pub file_id: u64,
}

/// The stamp of every watched file, in order; `None` when it is missing.
pub type Stamps = Vec<Option<Stamp>>;

/// The stamp of `path`, `None` when it cannot be read.
pub fn stamp_of(path: &Path) -> Option<Stamp> {
    let meta = std::fs::metadata(path).ok()?;
    Some(Stamp {
        modified: meta.modified().ok()?,
        len: meta.len(),
        file_id: file_id(&meta),
    })
}

/// The current stamps of `paths`.
pub fn stamps_of(paths: &[PathBuf]) -> Stamps {
    paths.iter().map(|path| stamp_of(path)).collect()
}

/// The stamps for a new watch list: those of `old` for the files it shares
/// with `old_files`, the current ones for the others. A file that changed
/// while the scene was being read still differs from its stamp afterwards.
pub fn carry_over(old_files: &[PathBuf], old: &Stamps, new_files: &[PathBuf]) -> Stamps {
    new_files
        .iter()
        .map(|path| match old_files.iter().position(|old_path| old_path == path) {
            Some(index) => old.get(index).copied().flatten(),
            None => stamp_of(path),
        })
        .collect()
}

#[cfg(unix)]
fn file_id(meta: &Metadata) -> u64 {
    use std::os::unix::fs::MetadataExt as _;
    meta.ino()
}

#[cfg(not(unix))]
fn file_id(_meta: &Metadata) -> u64 {
    0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_save_by_rename_changes_the_stamp_even_with_the_same_time_and_size() {
        let dir = tempfile::tempdir().expect("tempdir");
        let scene = dir.path().join("scene.rt");
        std::fs::write(&scene, "sp 0,0,0 1 255,0,0\n").expect("written");
        let before = stamp_of(&scene).expect("stamp");
        let temporary = dir.path().join("scene.rt.tmp");
        std::fs::write(&temporary, "sp 0,0,0 1 0,255,0\n").expect("written");
        let file = std::fs::File::options().write(true).open(&temporary).expect("open");
        file.set_modified(before.modified).expect("set time");
        drop(file);
        std::fs::rename(&temporary, &scene).expect("renamed");
        let after = stamp_of(&scene).expect("stamp");
        assert_eq!((after.modified, after.len), (before.modified, before.len));
        if cfg!(unix) {
            assert_ne!(after, before, "the file id tells them apart");
        }
        assert_eq!(stamp_of(&dir.path().join("missing.rt")), None);
    }

    #[test]
    fn carried_stamps_keep_the_old_files_and_stamp_the_new_ones() {
        let dir = tempfile::tempdir().expect("tempdir");
        let (a, b) = (dir.path().join("a.rt"), dir.path().join("b.png"));
        std::fs::write(&a, "a").expect("written");
        std::fs::write(&b, "b").expect("written");
        let old_files = vec![a.clone()];
        let old = vec![None];
        let carried = carry_over(&old_files, &old, &[a, b.clone()]);
        assert_eq!(carried, vec![None, stamp_of(&b)]);
    }
}

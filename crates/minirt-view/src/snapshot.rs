//! Saving the picture (Ctrl+S or P): the film as `<scene stem>.png` in the
//! working directory, written as `minirt render` writes its output: to a
//! hidden temporary file beside it (`tempfile`), renamed into place when
//! complete, so a failed save never leaves a half-written PNG (an earlier
//! picture under that name stays whole) nor a stray temporary file.

use minirt::io::ImageFormat;
use minirt::render::Film;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Where the picture of `scene_path` is saved: `scenes/room.rt` → `room.png`.
pub fn snapshot_path(scene_path: &Path) -> PathBuf {
    let stem = scene_path
        .file_stem()
        .map_or_else(|| "render".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from(format!("{stem}.png"))
}

/// Writes `film` to `path` as a PNG.
pub fn save(film: &Film, path: &Path) -> std::io::Result<()> {
    write_whole(path, |writer| minirt::io::encode(film, ImageFormat::Png, writer))
}

/// Writes `path` with `write`, through a temporary file renamed into place.
fn write_whole(path: &Path, write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> std::io::Result<()> {
    let name = path
        .file_name()
        .map_or_else(|| "picture".into(), |n| n.to_string_lossy());
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    // A plain `create_new`: the picture gets `File::create`'s permissions,
    // not tempfile's owner-only ones.
    let file = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".partial")
        .make_in(folder, |temporary| {
            std::fs::File::options().write(true).create_new(true).open(temporary)
        })?;
    let mut writer = std::io::BufWriter::new(file);
    write(&mut writer)?;
    let file = writer.into_inner().map_err(|e| e.into_error())?;
    file.as_file().sync_all()?;
    file.persist(path).map_err(|e| e.error)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_save_keeps_the_old_picture_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("room.png");
        std::fs::write(&path, "old").expect("written");
        let failed = write_whole(&path, |writer| {
            writer.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        });
        assert!(failed.is_err());
        let names: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").collect();
        assert_eq!(names.len(), 1, "{names:?}");
        assert_eq!(std::fs::read(&path).expect("read"), b"old");
        save(&Film::new(2, 1), &path).expect("saved");
        assert_eq!(&std::fs::read(&path).expect("read")[..4], b"\x89PNG");
        assert_eq!(std::fs::read_dir(dir.path()).expect("dir").count(), 1);
    }

    #[test]
    fn the_picture_is_named_after_the_scene_in_the_working_directory() {
        assert_eq!(snapshot_path(Path::new("scenes/room.rt")), PathBuf::from("room.png"));
        assert_eq!(snapshot_path(Path::new("/")), PathBuf::from("render.png"));
    }
}

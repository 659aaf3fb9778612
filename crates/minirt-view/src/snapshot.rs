//! Saving the picture (Ctrl+S or P) as a PNG named after the scene in the
//! working directory, never over an existing file: `room.png`, then
//! `room-2.png`, `room-3.png`, … — the first name no file has. The PNG is
//! written by the library's [`OutputFile`]: to a hidden temporary file
//! first, then renamed to a name only if no file has it at that moment (a
//! rename that fails on an existing name, not a look followed by a write),
//! so neither an earlier snapshot nor a file another program just made is
//! replaced, and a failed save leaves no half-written PNG nor a stray
//! temporary file.

use minirt::io::{ImageFormat, OutputFile, OutputFileError};
use minirt::render::Film;
use std::path::{Path, PathBuf};

/// The names a picture of `scene_path` may take in `folder`, in the order
/// they are tried: `scenes/room.rt` → `room.png`, `room-2.png`,
/// `room-3.png`, … (`render.png`, … for a path without a file name).
pub fn snapshot_names(folder: &Path, scene_path: &Path) -> impl Iterator<Item = PathBuf> {
    let (folder, stem) = (folder.to_path_buf(), stem_of(scene_path));
    (1..=u32::MAX).map(move |n| numbered(&folder, &stem, n))
}

/// Writes `film` as a PNG under the first free name of [`snapshot_names`]
/// in `folder` (`""`: the working directory); returns the name it took.
pub fn save(film: &Film, folder: &Path, scene_path: &Path) -> Result<PathBuf, OutputFileError> {
    let output = OutputFile::create(&numbered(folder, &stem_of(scene_path), 1))?;
    output.commit_new(
        |writer| minirt::io::encode(film, ImageFormat::Png, writer),
        snapshot_names(folder, scene_path),
    )
}

/// `scenes/room.rt` → `room`.
fn stem_of(scene_path: &Path) -> String {
    scene_path
        .file_stem()
        .map_or_else(|| "render".into(), |s| s.to_string_lossy().into_owned())
}

/// The `n`th name: `room.png` for 1, else `room-N.png`.
fn numbered(folder: &Path, stem: &str, n: u32) -> PathBuf {
    if n == 1 {
        folder.join(format!("{stem}.png"))
    } else {
        folder.join(format!("{stem}-{n}.png"))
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
    fn the_names_follow_the_scene_in_the_working_directory() {
        let names: Vec<PathBuf> = snapshot_names(Path::new(""), Path::new("scenes/room.rt"))
            .take(4)
            .collect();
        assert_eq!(
            names,
            ["room.png", "room-2.png", "room-3.png", "room-4.png"].map(PathBuf::from)
        );
        let first = snapshot_names(Path::new(""), Path::new("/")).next();
        assert_eq!(first, Some(PathBuf::from("render.png")));
        let in_folder = snapshot_names(Path::new("out"), Path::new("a.b.rt")).nth(1);
        assert_eq!(in_folder, Some(PathBuf::from("out/a.b-2.png")));
    }

    #[test]
    fn saves_never_overwrite_and_take_the_next_free_name() {
        let dir = tempfile::tempdir().expect("tempdir");
        let film = Film::new(2, 1);
        let scene = Path::new("scenes/room.rt");
        let first = save(&film, dir.path(), scene).expect("saved");
        assert_eq!(first, dir.path().join("room.png"));
        let saved = std::fs::read(&first).expect("read");
        assert_eq!(&saved[..4], b"\x89PNG");
        // Another program's file under the next name is kept too.
        std::fs::write(dir.path().join("room-2.png"), "someone else's").expect("written");
        let second = save(&film, dir.path(), scene).expect("saved");
        assert_eq!(second, dir.path().join("room-3.png"));
        let third = save(&film, dir.path(), scene).expect("saved");
        assert_eq!(third, dir.path().join("room-4.png"));
        assert_eq!(std::fs::read(&first).expect("read"), saved, "byte for byte");
        assert_eq!(
            std::fs::read(dir.path().join("room-2.png")).expect("read"),
            b"someone else's"
        );
        assert_eq!(
            names_in(dir.path()),
            ["room-2.png", "room-3.png", "room-4.png", "room.png"]
        );
        // A freed name is taken again.
        std::fs::remove_file(&first).expect("removed");
        assert_eq!(save(&film, dir.path(), scene).expect("saved"), first);
    }

    #[test]
    fn a_failed_save_names_the_file_and_leaves_nothing() {
        let dir = tempfile::tempdir().expect("tempdir");
        let missing = dir.path().join("no-such-folder");
        let error = save(&Film::new(2, 1), &missing, Path::new("room.rt")).expect_err("fails");
        assert_eq!(error.path(), missing.join("room.png"));
        assert!(error.to_string().starts_with("cannot write "), "{error}");
        assert!(names_in(dir.path()).is_empty());
    }
}

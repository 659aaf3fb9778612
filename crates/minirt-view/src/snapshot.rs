//! Saving the picture (Ctrl+S or P): the film as `<scene stem>.png` in the
//! working directory.

use minirt::io::ImageFormat;
use minirt::render::Film;
use std::io::Write as _;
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
    let file = std::fs::File::create(path)?;
    let mut writer = std::io::BufWriter::new(file);
    minirt::io::encode(film, ImageFormat::Png, &mut writer)?;
    writer.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_picture_is_named_after_the_scene_in_the_working_directory() {
        assert_eq!(snapshot_path(Path::new("scenes/room.rt")), PathBuf::from("room.png"));
        assert_eq!(snapshot_path(Path::new("/")), PathBuf::from("render.png"));
    }
}

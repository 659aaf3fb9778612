//! Where texture and bump images come from. The resolver asks an
//! [`AssetLoader`] for the bytes of each path a scene names; the file system
//! loader implements FORMAT.md's lookup rule, a browser build supplies bytes.

use std::path::{Path, PathBuf};

/// Supplies the bytes of the files a scene names.
pub trait AssetLoader: Sync {
    /// The bytes of `path` as written in the scene, or a message saying why
    /// they cannot be had (shown to the author after the path).
    fn load(&self, path: &str) -> Result<LoadedAsset, String>;
}

/// Bytes of one asset and the name it was found under.
#[derive(Debug, Clone)]
pub struct LoadedAsset {
    /// The path actually read (used to decode each file once).
    pub resolved: String,
    /// The file's contents.
    pub bytes: Vec<u8>,
}

/// Reads assets from disk: a relative path is looked up first against the
/// scene file's directory, then against the working directory.
#[derive(Debug, Clone, Default)]
pub struct FileLoader {
    /// Directory of the scene file, if the scene came from a file.
    pub scene_dir: Option<PathBuf>,
}

impl FileLoader {
    /// A loader for a scene read from `scene_file`.
    pub fn for_scene_file(scene_file: &Path) -> Self {
        FileLoader {
            scene_dir: scene_file.parent().map(Path::to_path_buf),
        }
    }

    fn candidates(&self, path: &str) -> Vec<PathBuf> {
        let written = Path::new(path);
        if written.is_absolute() {
            return vec![written.to_path_buf()];
        }
        let mut list = Vec::new();
        if let Some(dir) = &self.scene_dir {
            list.push(dir.join(written));
        }
        if !list.iter().any(|candidate| candidate == written) {
            list.push(written.to_path_buf());
        }
        list
    }
}

impl AssetLoader for FileLoader {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        let candidates = self.candidates(path);
        for candidate in &candidates {
            if candidate.is_file() {
                return std::fs::read(candidate)
                    .map(|bytes| LoadedAsset {
                        resolved: candidate.display().to_string(),
                        bytes,
                    })
                    .map_err(|e| format!("cannot read `{}`: {e}", candidate.display()));
            }
        }
        let tried: Vec<String> = candidates.iter().map(|c| format!("`{}`", c.display())).collect();
        Err(format!("file not found (looked for {})", tried.join(" and ")))
    }
}

/// A loader with no files at all: every image is missing. For scenes from
/// text that name no images, and for tests.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoAssets;

impl AssetLoader for NoAssets {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        Err(format!("no file system here to read `{path}` from"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_in_the_working_directory_looks_in_one_place() {
        let loader = FileLoader::for_scene_file(Path::new("room.rt"));
        assert_eq!(loader.candidates("wood.png"), vec![PathBuf::from("wood.png")]);
    }

    #[test]
    fn a_scene_elsewhere_looks_beside_itself_then_in_the_working_directory() {
        let loader = FileLoader::for_scene_file(Path::new("scenes/room.rt"));
        assert_eq!(
            loader.candidates("wood.png"),
            vec![PathBuf::from("scenes/wood.png"), PathBuf::from("wood.png")]
        );
        assert_eq!(loader.candidates("/abs/wood.png"), vec![PathBuf::from("/abs/wood.png")]);
    }
}

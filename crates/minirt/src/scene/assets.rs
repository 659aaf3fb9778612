//! Where texture and bump images come from. The resolver asks an
//! [`AssetLoader`] for the bytes of each path a scene names; the file system
//! loader implements docs/format.md's lookup rule; the in-memory loader serves
//! bytes the caller already has (the browser's dropped files, Python's
//! `assets=`, a cluster task's shipped files).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Supplies the bytes of the files a scene names.
pub trait AssetLoader: Sync {
    /// The bytes of `path` as written in the scene, or a message saying why
    /// they cannot be had (shown to the author after the path).
    fn load(&self, path: &str) -> Result<LoadedAsset, String>;

    /// `path` opened to be read in pieces, so that a large model need not
    /// be held whole (the errors are [`AssetLoader::load`]'s); by default
    /// the bytes `load` gives.
    fn open(&self, path: &str) -> Result<OpenedAsset<'_>, String> {
        self.load(path).map(|asset| OpenedAsset {
            resolved: asset.resolved,
            reader: Box::new(std::io::Cursor::new(asset.bytes)),
        })
    }
}

/// An asset being read in pieces, and the name it was found under.
pub struct OpenedAsset<'a> {
    /// The path actually read (as [`LoadedAsset::resolved`]).
    pub resolved: String,
    /// The file's contents, from the start.
    pub reader: Box<dyn std::io::Read + Send + 'a>,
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

    /// The file `path` refers to: the first candidate that is a file, or
    /// the message naming every place looked in.
    fn locate(&self, path: &str) -> Result<PathBuf, String> {
        let candidates = self.candidates(path);
        if let Some(found) = candidates.iter().find(|candidate| candidate.is_file()) {
            return Ok(found.clone());
        }
        let tried: Vec<String> = candidates.iter().map(|c| format!("`{}`", c.display())).collect();
        Err(format!("file not found (looked for {})", tried.join(" and ")))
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
        let file = self.locate(path)?;
        std::fs::read(&file)
            .map(|bytes| LoadedAsset {
                resolved: file.display().to_string(),
                bytes,
            })
            .map_err(|e| cannot_read(&file, e))
    }

    fn open(&self, path: &str) -> Result<OpenedAsset<'_>, String> {
        let file = self.locate(path)?;
        let reader = std::fs::File::open(&file).map_err(|e| cannot_read(&file, e))?;
        Ok(OpenedAsset {
            resolved: file.display().to_string(),
            reader: Box::new(std::io::BufReader::with_capacity(1 << 20, reader)),
        })
    }
}

/// The message for a file that is there but cannot be read.
fn cannot_read(file: &Path, error: std::io::Error) -> String {
    format!("cannot read `{}`: {error}", file.display())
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

/// Assets held in memory under names: a path the scene writes is found
/// when it equals a name (after removing a leading `./`), else when its
/// file name equals a name that has no folder part — so `earth.png` serves
/// both `TF e earth.png` and `TF e textures/earth.png`.
#[derive(Debug, Clone, Default)]
pub struct MemoryLoader {
    files: BTreeMap<String, Vec<u8>>,
}

impl MemoryLoader {
    /// A loader holding no file.
    pub fn new() -> Self {
        MemoryLoader::default()
    }

    /// Adds (or replaces) the file `name` with `bytes`.
    pub fn insert(&mut self, name: impl Into<String>, bytes: impl Into<Vec<u8>>) -> &mut Self {
        self.files.insert(normalized(&name.into()).to_string(), bytes.into());
        self
    }

    /// The names held, in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.files.keys().map(String::as_str)
    }

    /// The name and bytes that `path` (as a scene writes it) refers to.
    fn find(&self, path: &str) -> Option<(&str, &[u8])> {
        let path = normalized(path);
        if let Some((name, bytes)) = self.files.get_key_value(path) {
            return Some((name, bytes));
        }
        let file_name = Path::new(path).file_name()?.to_str()?;
        self.files
            .get_key_value(file_name)
            .map(|(name, bytes)| (name.as_str(), bytes.as_slice()))
    }

    /// [`MemoryLoader::find`], or the message saying what was supplied instead.
    fn found(&self, path: &str) -> Result<(&str, &[u8]), String> {
        match self.find(path) {
            Some(found) => Ok(found),
            None if self.files.is_empty() => Err("no files were supplied with the scene".to_string()),
            None => {
                let names: Vec<String> = self.files.keys().map(|name| format!("`{name}`")).collect();
                Err(format!("not among the files supplied ({})", names.join(", ")))
            }
        }
    }
}

/// `path` without a leading `./`.
fn normalized(path: &str) -> &str {
    path.strip_prefix("./").unwrap_or(path)
}

impl AssetLoader for MemoryLoader {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        let (name, bytes) = self.found(path)?;
        Ok(LoadedAsset {
            resolved: name.to_string(),
            bytes: bytes.to_vec(),
        })
    }

    fn open(&self, path: &str) -> Result<OpenedAsset<'_>, String> {
        let (name, bytes) = self.found(path)?;
        Ok(OpenedAsset {
            resolved: name.to_string(),
            reader: Box::new(bytes),
        })
    }
}

impl<N: Into<String>, B: Into<Vec<u8>>> FromIterator<(N, B)> for MemoryLoader {
    fn from_iter<I: IntoIterator<Item = (N, B)>>(files: I) -> Self {
        let mut loader = MemoryLoader::new();
        for (name, bytes) in files {
            loader.insert(name, bytes);
        }
        loader
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_files_are_found_by_path_or_by_file_name() {
        let loader: MemoryLoader = [("earth.png", vec![1u8]), ("maps/relief.png", vec![2u8])]
            .into_iter()
            .collect();
        assert_eq!(loader.load("earth.png").map(|a| a.bytes), Ok(vec![1]));
        assert_eq!(loader.load("./earth.png").map(|a| a.bytes), Ok(vec![1]));
        assert_eq!(loader.load("textures/earth.png").map(|a| a.bytes), Ok(vec![1]));
        assert_eq!(loader.load("maps/relief.png").map(|a| a.bytes), Ok(vec![2]));
        // A name with a folder part is only found by its whole path.
        let missing = loader.load("relief.png").unwrap_err();
        assert!(missing.contains("`earth.png`, `maps/relief.png`"), "{missing}");
        assert!(MemoryLoader::new().load("a.png").unwrap_err().contains("no files"));
    }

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

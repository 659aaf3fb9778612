//! Where path completion finds file names: [`FileNames`], a folder's
//! entries. [`DiskFiles`] reads a folder beside the scene file (the
//! language server); [`NameList`] holds names the caller has (the
//! playground's dropped files).

use std::path::{Path, PathBuf};

/// One entry of a folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileName {
    /// Its name, without the folder.
    pub name: String,
    /// True for a folder.
    pub is_dir: bool,
}

/// The entries of folders, named as a scene writes them.
pub trait FileNames {
    /// The entries of `folder` (`""` for the scene's own folder, else a
    /// relative or absolute path ending in `/`); none when it cannot be read.
    fn list(&self, folder: &str) -> Vec<FileName>;
}

/// The most entries listed from one folder.
pub const MAX_LISTED: usize = 1000;

/// The file system, relative paths taken from `base` (the scene's folder).
#[derive(Debug, Clone, Default)]
pub struct DiskFiles {
    /// The folder relative paths start in; `None`: the working directory.
    pub base: Option<PathBuf>,
}

impl FileNames for DiskFiles {
    fn list(&self, folder: &str) -> Vec<FileName> {
        let written = Path::new(folder);
        let path = match &self.base {
            Some(base) if !written.is_absolute() => base.join(written),
            _ => written.to_path_buf(),
        };
        let path = if path.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            path
        };
        let Ok(entries) = std::fs::read_dir(path) else {
            return Vec::new();
        };
        entries
            .flatten()
            .take(MAX_LISTED)
            .filter_map(|entry| {
                let name = entry.file_name().into_string().ok()?;
                let is_dir = entry.path().is_dir();
                Some(FileName { name, is_dir })
            })
            .collect()
    }
}

/// Names held in memory (`textures/earth.png`): a folder lists the names
/// under it, and the first folder level of deeper ones.
#[derive(Debug, Clone, Default)]
pub struct NameList {
    names: Vec<String>,
}

impl NameList {
    /// A list of `names`.
    pub fn new<S: Into<String>>(names: impl IntoIterator<Item = S>) -> Self {
        NameList {
            names: names.into_iter().map(Into::into).collect(),
        }
    }
}

impl FileNames for NameList {
    fn list(&self, folder: &str) -> Vec<FileName> {
        let folder = folder.strip_prefix("./").unwrap_or(folder);
        let mut found: Vec<FileName> = Vec::new();
        for name in &self.names {
            let Some(rest) = name.strip_prefix(folder) else {
                continue;
            };
            let entry = match rest.split_once('/') {
                Some((dir, _)) => FileName {
                    name: dir.to_string(),
                    is_dir: true,
                },
                None => FileName {
                    name: rest.to_string(),
                    is_dir: false,
                },
            };
            if !entry.name.is_empty() && !found.contains(&entry) {
                found.push(entry);
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_list_has_folders() {
        let list = NameList::new(["a.png", "maps/b.png", "maps/deep/c.png"]);
        let names = |folder| {
            list.list(folder)
                .into_iter()
                .map(|e| (e.name, e.is_dir))
                .collect::<Vec<_>>()
        };
        assert_eq!(names(""), [("a.png".into(), false), ("maps".into(), true)]);
        assert_eq!(names("maps/"), [("b.png".into(), false), ("deep".into(), true)]);
        assert!(names("none/").is_empty());
    }

    #[test]
    fn the_disk_lists_a_folder_beside_the_scene() {
        let base = Path::new(env!("CARGO_MANIFEST_DIR"));
        let files = DiskFiles {
            base: Some(base.to_path_buf()),
        };
        let names: Vec<FileName> = files.list("");
        assert!(names.iter().any(|e| e.name == "src" && e.is_dir));
        assert!(files.list("src/").iter().any(|e| e.name == "lib.rs" && !e.is_dir));
        assert!(files.list("no/such/folder/").is_empty());
    }
}

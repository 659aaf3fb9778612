//! The files a scene was loaded with, kept so that the scene can travel: a
//! pickled `minirt.Scene` is its text, its name and the bytes of every
//! image (and model) it read, rebuilt with `minirt.loads` anywhere, without
//! the files (a Dask worker on another machine).

use minirt::scene::LoadedAsset;
use minirt::AssetLoader;
use std::collections::BTreeMap;
use std::sync::Mutex;

/// An [`AssetLoader`] that remembers what another one served, under the
/// path as the scene writes it (so a [`minirt::MemoryLoader`] holding them
/// finds each one for the same line).
pub struct Recording<'a> {
    inner: &'a dyn AssetLoader,
    served: Mutex<BTreeMap<String, Vec<u8>>>,
}

impl<'a> Recording<'a> {
    /// Records what `inner` serves.
    pub fn new(inner: &'a dyn AssetLoader) -> Recording<'a> {
        Recording {
            inner,
            served: Mutex::new(BTreeMap::new()),
        }
    }

    /// Every file served, by the path the scene wrote.
    pub fn into_files(self) -> BTreeMap<String, Vec<u8>> {
        self.served
            .into_inner()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

impl AssetLoader for Recording<'_> {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        let asset = self.inner.load(path)?;
        self.served
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .insert(path.to_string(), asset.bytes.clone());
        Ok(asset)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::MemoryLoader;

    #[test]
    fn what_was_served_is_kept_under_the_written_path() {
        let files: MemoryLoader = [("earth.png", vec![1u8]), ("unused.png", vec![2u8])]
            .into_iter()
            .collect();
        let recording = Recording::new(&files);
        assert!(recording.load("textures/earth.png").is_ok());
        assert!(recording.load("missing.png").is_err());
        let kept = recording.into_files();
        assert_eq!(
            kept.into_iter().collect::<Vec<_>>(),
            [("textures/earth.png".to_string(), vec![1u8])]
        );
    }
}

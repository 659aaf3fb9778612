//! The resolve stage and the scene model: `SceneDesc` (syntax) → [`Scene`]
//! (names looked up, defaults filled, directions normalized, ranges checked,
//! images decoded through an [`AssetLoader`]).

mod assets;
mod model;

pub use assets::{AssetLoader, FileLoader, LoadedAsset, NoAssets};
pub use model::*;

use crate::diagnostic::SceneError;
use std::path::Path;

/// Choices the caller makes when reading a scene.
#[derive(Clone, Copy)]
pub struct LoadOptions<'a> {
    /// Which camera to use (0-based index into the scene's cameras), `None` for the first.
    pub camera: Option<usize>,
    /// Where images come from.
    pub loader: &'a dyn AssetLoader,
}

impl Scene {
    /// Reads, parses and resolves the scene file at `path` (images relative
    /// to its folder, then to the working directory).
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        let path = path.as_ref();
        let loader = FileLoader::for_scene_file(path);
        Scene::from_file_with(
            path,
            LoadOptions {
                camera: None,
                loader: &loader,
            },
        )
    }

    /// Like [`Scene::from_file`], with the caller's camera choice and loader.
    pub fn from_file_with(path: impl AsRef<Path>, options: LoadOptions<'_>) -> Result<Scene, SceneError> {
        let _ = (path.as_ref(), options);
        todo!("resolve stage")
    }

    /// Parses and resolves scene `text`; `name` is used in messages. Images
    /// cannot be loaded (use [`Scene::from_str_with`] with a loader).
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, name: &str) -> Result<Scene, SceneError> {
        Scene::from_str_with(
            text,
            name,
            LoadOptions {
                camera: None,
                loader: &NoAssets,
            },
        )
    }

    /// Parses and resolves scene `text` with the caller's options.
    pub fn from_str_with(text: &str, name: &str, options: LoadOptions<'_>) -> Result<Scene, SceneError> {
        let _ = (text, name, options);
        todo!("resolve stage")
    }
}

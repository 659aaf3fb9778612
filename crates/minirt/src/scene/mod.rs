//! The resolve stage and the scene model: `SceneDesc` (syntax) → [`Scene`]
//! (names looked up, defaults filled, directions normalized, ranges checked,
//! images decoded through an [`AssetLoader`]).
//!
//! - [`model`](self): the resolved [`Scene`] every later stage shares.
//! - `resolve`: the orchestration; `scene_wide`, `shapes`, `names`, `images`,
//!   `checks`: its parts.
//! - [`read`](Scene::from_file_with): reading the file itself (I/O, UTF-8, empty file).

mod assets;
mod checks;
mod images;
mod model;
mod names;
mod read;
mod resolve;
mod scene_wide;
mod shapes;

pub use assets::{AssetLoader, FileLoader, LoadedAsset, NoAssets};
pub use images::{MAX_DECODER_BYTES, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE};
pub use model::*;
pub use names::{DEFAULT_BUMP_STRENGTH, DEFAULT_IMAGE_SCALE};
pub use scene_wide::{MAX_RENDERED_FOV, MAX_RESOLUTION, MAX_THREADS};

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
    /// A file that is missing, a directory, unreadable or not UTF-8 gives an
    /// `Io` error; an empty one `EmptyFile`; a name not ending in `.rt` a
    /// `FileExtension` warning.
    pub fn from_file_with(path: impl AsRef<Path>, options: LoadOptions<'_>) -> Result<Scene, SceneError> {
        read::from_file(path.as_ref(), options)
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

    /// Parses and resolves scene `text` with the caller's options. On
    /// success the scene's warnings are in [`Scene::warnings`]; on failure
    /// every error and warning is in the [`SceneError`], sorted by position.
    pub fn from_str_with(text: &str, name: &str, options: LoadOptions<'_>) -> Result<Scene, SceneError> {
        read::from_text(text, name, options, Vec::new())
    }
}

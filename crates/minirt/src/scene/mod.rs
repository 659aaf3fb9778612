//! The resolve stage and the scene model: `SceneDesc` (syntax) → [`Scene`]
//! (names looked up, defaults filled, directions normalized, ranges checked,
//! images decoded through an [`AssetLoader`]).
//!
//! - [`model`](self): the resolved [`Scene`] every later stage shares.
//! - `resolve`: the orchestration; `scene_wide`, `shapes`, `names`, `images`,
//!   `checks`: its parts.
//! - [`read`](Scene::from_file_with): reading the file itself (I/O, UTF-8, empty file).
//! - [`SceneBuilder`]: a scene built in code, for tests and examples.

mod assets;
mod bounds;
mod builder;
mod checks;
mod images;
mod model;
mod models;
mod names;
mod read;
mod resolve;
mod scene_wide;
mod shapes;
mod view;

pub use crate::format::Rgb;
pub use assets::{AssetLoader, FileLoader, LoadedAsset, MemoryLoader, NoAssets, OpenedAsset};
pub use bounds::{scene_bounds, shape_bounds, Bounds};
pub use builder::SceneBuilder;
pub use checks::unit_direction;
pub use images::{MAX_DECODER_BYTES, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE};
pub use model::*;
pub use names::{DEFAULT_BUMP_STRENGTH, DEFAULT_IMAGE_SCALE};
pub use read::{extension_warning, LoadedScene};
pub use scene_wide::{MAX_RENDERED_FOV, MAX_RESOLUTION, MAX_THREADS};

use crate::diagnostic::SceneError;
use std::path::Path;

/// Choices the caller makes when reading a scene. The default takes the
/// first camera, loads no images ([`NoAssets`]) and overrides no size.
#[derive(Clone, Copy)]
pub struct LoadOptions<'a> {
    /// Which camera to use (0-based index into the scene's cameras), `None` for the first.
    pub camera: Option<usize>,
    /// Where images come from.
    pub loader: &'a dyn AssetLoader,
    /// The picture size the caller will render at instead of `R` (a
    /// command line's `--width`/`--height`). With any side given, `R` only
    /// sets the aspect ratio, so its upper limit
    /// ([`MAX_RESOLUTION`]) is not checked; it must still be well-formed
    /// and at least 1 on both sides.
    pub size_override: SizeOverride,
}

impl Default for LoadOptions<'_> {
    fn default() -> Self {
        LoadOptions {
            camera: None,
            loader: &NoAssets,
            size_override: SizeOverride::default(),
        }
    }
}

/// A picture size chosen by the caller, replacing `R`: either side, both or
/// neither. A missing side follows the scene's aspect ratio (see
/// [`RenderSettings::from_scene_sized`](crate::render::RenderSettings::from_scene_sized)).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SizeOverride {
    /// Width in pixels, 1..=[`MAX_RESOLUTION`], or `None` to keep the scene's.
    pub width: Option<u32>,
    /// Height in pixels, 1..=[`MAX_RESOLUTION`], or `None` to keep the scene's.
    pub height: Option<u32>,
}

impl SizeOverride {
    /// True when neither side is given (the scene's `R` decides).
    pub fn is_none(&self) -> bool {
        self.width.is_none() && self.height.is_none()
    }
}

impl Scene {
    /// Reads, parses and resolves the scene file at `path` (images relative
    /// to its folder, then to the working directory). Its warnings are
    /// dropped: front ends use [`Scene::from_file_with`], which returns them.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        let path = path.as_ref();
        let loader = FileLoader::for_scene_file(path);
        let options = LoadOptions {
            loader: &loader,
            ..LoadOptions::default()
        };
        Scene::from_file_with(path, options).map(|loaded| loaded.scene)
    }

    /// Reads the scene file at `path` with the caller's camera choice, loader
    /// and size: the scene and its warnings, or every problem. A file that is
    /// missing, a directory, unreadable or not UTF-8 gives an `Io` error; an
    /// empty one `EmptyFile`; a name not ending in `.rt` a `FileExtension`
    /// warning.
    pub fn from_file_with(path: impl AsRef<Path>, options: LoadOptions<'_>) -> Result<LoadedScene, SceneError> {
        read::from_file(path.as_ref(), options)
    }

    /// Parses and resolves scene `text`; `name` is used in messages. Images
    /// cannot be loaded and warnings are dropped (use [`Scene::from_str_with`]).
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, name: &str) -> Result<Scene, SceneError> {
        Scene::from_str_with(text, name, LoadOptions::default()).map(|loaded| loaded.scene)
    }

    /// Parses and resolves scene `text` with the caller's options: the scene
    /// and its warnings, or every error and warning in the [`SceneError`],
    /// sorted by position.
    pub fn from_str_with(text: &str, name: &str, options: LoadOptions<'_>) -> Result<LoadedScene, SceneError> {
        read::from_text(text, name, options, crate::diagnostic::Diagnostics::new())
    }
}

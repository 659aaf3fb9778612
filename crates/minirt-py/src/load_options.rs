//! The command line's scene flags as keywords of `minirt.load` and
//! `minirt.loads`: `camera=N` is `--camera N`, `strict=True` is `--strict`,
//! and `width`/`height` are `minirt render`'s `--width`/`--height`, given
//! before the scene is read so that an `R` above 16384 loads (the library's
//! `LoadOptions`, as the command fills them).

use crate::arguments::integer_in;
use minirt::scene::MAX_RESOLUTION;
use minirt::{AssetLoader, LoadOptions, LoadedScene, SceneError, SizeOverride};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// How a scene is to be loaded, checked.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LoadChoices {
    /// The camera to use, numbered from 1 in file order (`None`: the first).
    pub camera: Option<usize>,
    /// Warnings are errors.
    pub strict: bool,
    /// The picture size renders default to instead of `R`'s.
    pub size: SizeOverride,
}

impl LoadChoices {
    /// The checked keywords: `camera` at least 1 (the command's `--camera`),
    /// `width` and `height` from 1 to 16384 (its `--width` and `--height`);
    /// a bad one is a `ValueError` naming it.
    pub fn new(camera: Option<i64>, strict: bool, width: Option<i64>, height: Option<i64>) -> PyResult<LoadChoices> {
        let camera = camera
            .map(|number| match usize::try_from(number) {
                Ok(number) if number >= 1 => Ok(number),
                _ => Err(PyValueError::new_err(format!(
                    "camera must be an integer from 1 (cameras are numbered from 1, in file order), got {number}"
                ))),
            })
            .transpose()?;
        let side = |name: &str, value: Option<i64>| value.map(|v| integer_in(name, v, 1..=MAX_RESOLUTION)).transpose();
        Ok(LoadChoices {
            camera,
            strict,
            size: SizeOverride {
                width: side("width", width)?,
                height: side("height", height)?,
            },
        })
    }

    /// The library's options for these choices, images from `loader`.
    pub fn options<'a>(&self, loader: &'a dyn AssetLoader) -> LoadOptions<'a> {
        LoadOptions {
            camera: self.camera.map(|number| number - 1),
            loader,
            size_override: self.size,
        }
    }

    /// The outcome of a load under these choices: with `strict`, a scene
    /// that loaded with warnings fails with them, as under `--strict`.
    pub fn outcome(&self, loaded: Result<LoadedScene, SceneError>) -> Result<LoadedScene, SceneError> {
        match loaded {
            Ok(loaded) if self.strict && !loaded.warnings.is_empty() => Err(loaded.warnings_as_error()),
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cameras_count_from_one_and_sides_are_checked() {
        let choices = LoadChoices::new(Some(2), true, Some(480), None).unwrap();
        assert_eq!(choices.options(&minirt::MemoryLoader::new()).camera, Some(1));
        assert_eq!(choices.size.width, Some(480));
        assert!(LoadChoices::new(None, false, None, None).unwrap() == LoadChoices::default());
    }
}

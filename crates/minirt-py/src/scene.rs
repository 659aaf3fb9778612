//! `minirt.Scene`, `minirt.load` and `minirt.loads`.

use crate::arguments::shown;
use crate::camera::PyCamera;
use crate::diagnostics::{scene_error, PyDiagnostic};
use minirt::{
    Diagnostic, FileLoader, LoadOptions, LoadedScene, MemoryLoader, PreparedScene, RenderSettings, Scene, SceneError,
    SizeOverride,
};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::pybacked::PyBackedBytes;
use pyo3::types::{PyByteArray, PyBytes, PyDict, PyMemoryView};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, MutexGuard};

/// A loaded scene, ready to render with `minirt.render(scene)`.
///
/// `width`, `height`, `samples`, `bounces` and `threads` are what a render
/// uses when not told otherwise: the `R` line (1200×800 without one), the
/// camera's samples (100) and bounces (3), its threads (at most one per
/// CPU; all CPUs without). `camera` can be replaced; the scene's samples,
/// bounces and threads stay. The acceleration structure is built once, at
/// the first render, and kept for the next ones (a new camera does not
/// rebuild it).
#[pyclass(name = "Scene", module = "minirt", frozen)]
pub struct PyScene {
    /// The resolved scene as loaded (its camera is the file's).
    scene: Scene,
    /// Problems found that did not stop the load.
    warnings: Vec<PyDiagnostic>,
    /// The camera renders use (the file's, or the last one assigned).
    camera: Mutex<minirt::Camera>,
    /// The prepared scene of the last render and the camera it has.
    prepared: Mutex<Option<(Arc<PreparedScene>, minirt::Camera)>>,
}

impl PyScene {
    fn new(scene: Scene, file: &str, warnings: &[Diagnostic]) -> PyScene {
        let warnings = warnings.iter().map(|w| PyDiagnostic::new(file, w)).collect();
        PyScene {
            camera: Mutex::new(scene.camera().clone()),
            scene,
            warnings,
            prepared: Mutex::new(None),
        }
    }

    /// The scene's settings at `size` (no side: the scene's own).
    pub fn settings(&self, size: SizeOverride) -> RenderSettings {
        RenderSettings::from_scene_sized(&self.scene, size)
    }

    /// The camera renders use now.
    pub fn current_camera(&self) -> minirt::Camera {
        lock(&self.camera).clone()
    }

    /// The prepared scene looking through `camera`: the kept one (its
    /// camera replaced when no other render is using it), else a new one.
    /// Slow the first time (the BVH is built): call without the GIL.
    pub fn prepared_for(&self, camera: &minirt::Camera) -> Arc<PreparedScene> {
        let mut slot = lock(&self.prepared);
        let kept = slot.take().and_then(|(mut prepared, prepared_camera)| {
            if prepared_camera != *camera {
                // `None` while a render in another thread looks through the old camera.
                Arc::get_mut(&mut prepared)?.set_camera(camera);
            }
            Some(prepared)
        });
        let prepared = kept.unwrap_or_else(|| {
            let mut prepared = PreparedScene::new(&self.scene);
            prepared.set_camera(camera);
            Arc::new(prepared)
        });
        *slot = Some((Arc::clone(&prepared), camera.clone()));
        prepared
    }
}

/// The guard of `mutex`, even if a panicking thread held it (the values
/// behind these locks are whole after every statement).
fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The Python scene of a load's result: the one place that reads where the
/// library puts the scene's warnings and name.
fn loaded(result: Result<LoadedScene, SceneError>) -> Result<PyScene, SceneError> {
    result.map(|loaded| PyScene::new(loaded.scene, &loaded.file, &loaded.warnings))
}

#[pymethods]
impl PyScene {
    /// Picture width in pixels: `R`'s, or 1200.
    #[getter]
    fn width(&self) -> u32 {
        self.settings(SizeOverride::default()).width
    }

    /// Picture height in pixels: `R`'s, or 800.
    #[getter]
    fn height(&self) -> u32 {
        self.settings(SizeOverride::default()).height
    }

    /// Samples per pixel: the camera's, or 100.
    #[getter]
    fn samples(&self) -> u32 {
        self.settings(SizeOverride::default()).samples
    }

    /// Mirror bounces: the camera's, or 3.
    #[getter]
    fn bounces(&self) -> u32 {
        self.settings(SizeOverride::default()).bounces
    }

    /// Render threads: the camera's, at most the CPUs available (all of them without).
    #[getter]
    fn threads(&self) -> usize {
        self.settings(SizeOverride::default()).worker_threads()
    }

    /// The scene's name: the path given to `load`, or the `name` given to `loads`.
    #[getter]
    fn name(&self) -> &str {
        &self.scene.name
    }

    /// Warnings found while loading (the scene renders anyway), as `minirt.Diagnostic`s.
    #[getter]
    fn warnings(&self) -> Vec<PyDiagnostic> {
        self.warnings.clone()
    }

    /// The camera renders look through; assign a `minirt.Camera` to move it.
    #[getter]
    fn camera(&self) -> PyCamera {
        PyCamera::of(&lock(&self.camera))
    }

    #[setter]
    fn set_camera(&self, camera: PyCamera) {
        let mut current = lock(&self.camera);
        *current = camera.applied_to(&current);
    }

    fn __repr__(&self) -> String {
        let settings = self.settings(SizeOverride::default());
        format!(
            "<minirt.Scene {:?}: {}×{}, {} samples, {} bounces, {} objects>",
            self.scene.name,
            settings.width,
            settings.height,
            settings.samples,
            settings.bounces,
            self.scene.objects.len()
        )
    }
}

/// Loads the scene file at `path` (a `str` or `os.PathLike`).
///
/// Texture and bump-map images are found as the `minirt` command finds
/// them: beside the scene file, then in the working directory. Raises
/// `minirt.SceneError` when the file is missing or unreadable or the
/// scene has errors; warnings are in `scene.warnings`.
#[pyfunction]
pub fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyScene> {
    let result = py.detach(|| {
        let loader = FileLoader::for_scene_file(&path);
        let options = LoadOptions {
            loader: &loader,
            ..LoadOptions::default()
        };
        loaded(Scene::from_file_with(&path, options))
    });
    result.map_err(|error| scene_error(py, &error))
}

/// Loads a scene from its text.
///
/// `name` is used in messages (`inline.rt:3:4: error: …`). `assets` maps
/// file names to their bytes, for the images the scene names: an entry is
/// used for a path equal to its name (a leading `./` ignored), or, if the
/// name has no folder part, for any path ending in that file name (so
/// `{"earth.png": data}` serves `textures/earth.png`). Nothing is read
/// from disk. Raises `minirt.SceneError` when the scene has errors
/// (including an image it names that `assets` lacks).
#[pyfunction]
#[pyo3(
    signature = (text, name = "inline.rt".to_string(), assets = None),
    text_signature = "(text, name='inline.rt', assets=None)"
)]
pub fn loads(py: Python<'_>, text: String, name: String, assets: Option<&Bound<'_, PyDict>>) -> PyResult<PyScene> {
    let mut loader = MemoryLoader::new();
    if let Some(assets) = assets {
        for (key, value) in assets.iter() {
            let file: String = key.extract().map_err(|_| {
                PyTypeError::new_err(format!("assets keys must be file names (str), got {}", shown(&key)))
            })?;
            let bytes = asset_bytes(&file, &value)?;
            loader.insert(file, bytes.to_vec());
        }
    }
    let result = py.detach(|| {
        let options = LoadOptions {
            loader: &loader,
            ..LoadOptions::default()
        };
        loaded(Scene::from_str_with(&text, &name, options))
    });
    result.map_err(|error| scene_error(py, &error))
}

/// The bytes of `assets[file]`: `bytes`, `bytearray` or a `memoryview`.
fn asset_bytes(file: &str, value: &Bound<'_, PyAny>) -> PyResult<PyBackedBytes> {
    if value.is_instance_of::<PyBytes>() || value.is_instance_of::<PyByteArray>() {
        return Ok(value.extract()?);
    }
    if value.is_instance_of::<PyMemoryView>() {
        return Ok(value.call_method0("tobytes")?.extract()?);
    }
    Err(PyTypeError::new_err(format!(
        "assets[{file:?}] must be the file's bytes (bytes, bytearray or memoryview), got {}",
        value.get_type().name()?
    )))
}

//! `minirt.Scene`, `minirt.load` and `minirt.loads` (with the command's
//! `--camera`, `--strict` and `--width`/`--height` as keywords,
//! `load_options.rs`). A scene keeps its text and the bytes of the files it
//! read, so that it pickles (to send it to another process or machine) as
//! `minirt.loads(text, name, assets, camera=, width=, height=)` and its
//! camera.

use crate::arguments::shown;
use crate::assets::Recording;
use crate::camera::PyCamera;
use crate::diagnostics::{scene_error, PyDiagnostic};
use crate::load_options::LoadChoices;
use minirt::{
    FileLoader, LoadOptions, LoadedScene, MemoryLoader, PreparedScene, RenderSettings, Scene, SceneError, SizeOverride,
};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::pybacked::PyBackedBytes;
use pyo3::types::{PyByteArray, PyBytes, PyDict, PyMemoryView, PyTuple};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, MutexGuard};

/// A loaded scene, ready to render with `minirt.render(scene)`.
///
/// `width`, `height`, `samples`, `bounces` and `threads` are what a render
/// uses when not told otherwise: the `R` line (1200×800 without one; the
/// `width`/`height` given to `load` or `loads` instead), the
/// camera's samples (100) and bounces (3), its threads (at most one per
/// CPU; all CPUs without). `camera` can be replaced; the scene's samples,
/// bounces and threads stay. The acceleration structure is built once, at
/// the first render, and kept for the next ones (a new camera does not
/// rebuild it). A scene pickles as its text, its name, the bytes of the
/// files it read and its camera, so it can be sent to other processes and
/// machines (Dask workers), which need none of its files.
#[pyclass(name = "Scene", module = "minirt", frozen)]
pub struct PyScene {
    /// The resolved scene as loaded (its camera is the file's).
    scene: Scene,
    /// The scene's text.
    source: Arc<str>,
    /// The files it read, by the path it wrote.
    files: BTreeMap<String, Vec<u8>>,
    /// Problems found that did not stop the load.
    warnings: Vec<PyDiagnostic>,
    /// How it was loaded: its camera's number and the size renders default to.
    choices: LoadChoices,
    /// The camera renders use (the file's, or the last one assigned).
    camera: Mutex<minirt::Camera>,
    /// The prepared scene of the last render and the camera it has.
    prepared: Mutex<Option<(Arc<PreparedScene>, minirt::Camera)>>,
}

impl PyScene {
    fn new(loaded: LoadedScene, files: BTreeMap<String, Vec<u8>>, choices: LoadChoices) -> PyScene {
        let LoadedScene {
            scene,
            warnings,
            file,
            source,
            ..
        } = loaded;
        let warnings = warnings.iter().map(|w| PyDiagnostic::new(&file, w)).collect();
        PyScene {
            camera: Mutex::new(scene.camera().clone()),
            scene,
            source,
            files,
            warnings,
            choices,
            prepared: Mutex::new(None),
        }
    }

    /// The scene's settings at `size`; no side given: the size it was
    /// loaded with, else its own. A side given replaces both of the loaded
    /// size, as `--width`/`--height` replace `R` (one side alone keeps
    /// `R`'s aspect ratio), so the picture is the command's with those flags.
    pub fn settings(&self, size: SizeOverride) -> RenderSettings {
        let size = if size.is_none() { self.choices.size } else { size };
        RenderSettings::from_scene_sized(&self.scene, size)
    }

    /// The resolved scene as loaded.
    pub fn model(&self) -> &Scene {
        &self.scene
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

/// Loads under `choices` with `loader` recording what it serves, then
/// makes the Python scene of the result.
fn load_recording(
    loader: &dyn minirt::AssetLoader,
    choices: LoadChoices,
    load: impl FnOnce(LoadOptions<'_>) -> Result<LoadedScene, SceneError>,
) -> Result<PyScene, SceneError> {
    let recording = Recording::new(loader);
    let loaded = choices.outcome(load(choices.options(&recording)))?;
    Ok(PyScene::new(loaded, recording.into_files(), choices))
}

#[pymethods]
impl PyScene {
    /// Picture width in pixels: `R`'s, or 1200 (the `width`/`height` it was loaded with instead).
    #[getter]
    fn width(&self) -> u32 {
        self.settings(SizeOverride::default()).width
    }

    /// Picture height in pixels: `R`'s, or 800 (the `width`/`height` it was loaded with instead).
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

    /// `pickle` support: `minirt.loads(text, name, assets)` with the files
    /// the scene read (and the `camera`, `width` and `height` it was loaded
    /// with, if any), then the camera if it was moved.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let assets = PyDict::new(py);
        for (path, bytes) in &self.files {
            assets.set_item(path, PyBytes::new(py, bytes))?;
        }
        let mut loads = py.import("minirt._minirt")?.getattr("loads")?;
        let LoadChoices { camera, size, .. } = self.choices;
        if camera.is_some() || !size.is_none() {
            let keywords = PyDict::new(py);
            keywords.set_item("camera", camera)?;
            keywords.set_item("width", size.width)?;
            keywords.set_item("height", size.height)?;
            loads = py
                .import("functools")?
                .getattr("partial")?
                .call((loads,), Some(&keywords))?;
        }
        let arguments = (&*self.source, &self.scene.name, assets);
        let current = self.current_camera();
        let state = (current != *self.scene.camera()).then(|| PyCamera::of(&current));
        (loads, arguments, state).into_pyobject(py)
    }

    /// Restores the camera of a pickled scene.
    fn __setstate__(&self, camera: PyCamera) {
        self.set_camera(camera);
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
///
/// The keywords are the command's flags: `camera=N` uses the scene's Nth
/// camera (`--camera N`: numbered from 1 in file order; N above their
/// number is a `SceneError`); `strict=True` makes warnings errors
/// (`--strict`: the `SceneError` lists them as errors); `width`/`height`
/// (1–16384) are the size renders default to instead of `R`'s (`--width`/
/// `--height`: one alone keeps `R`'s aspect ratio, and with either an `R`
/// above 16384 loads).
#[pyfunction]
#[pyo3(signature = (path, *, camera = None, strict = false, width = None, height = None))]
pub fn load(
    py: Python<'_>,
    path: PathBuf,
    camera: Option<i64>,
    strict: bool,
    width: Option<i64>,
    height: Option<i64>,
) -> PyResult<PyScene> {
    let choices = LoadChoices::new(camera, strict, width, height)?;
    let result = py.detach(|| {
        let loader = FileLoader::for_scene_file(&path);
        load_recording(&loader, choices, |options| Scene::from_file_with(&path, options))
    });
    result.map_err(|error| scene_error(py, &error, strict))
}

/// Loads a scene from its text.
///
/// `name` is used in messages (`inline.rt:3:4: error: …`). `assets` maps
/// file names to their bytes, for the images the scene names: an entry is
/// used for a path equal to its name (a leading `./` ignored), or, if the
/// name has no folder part, for any path ending in that file name (so
/// `{"earth.png": data}` serves `textures/earth.png`). Nothing is read
/// from disk. Raises `minirt.SceneError` when the scene has errors
/// (including an image it names that `assets` lacks). `camera`, `strict`,
/// `width` and `height` are `load`'s.
#[pyfunction]
#[pyo3(
    signature = (text, name = "inline.rt".to_string(), assets = None, *, camera = None, strict = false,
                 width = None, height = None),
    text_signature = "(text, name='inline.rt', assets=None, *, camera=None, strict=False, width=None, height=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn loads(
    py: Python<'_>,
    text: String,
    name: String,
    assets: Option<&Bound<'_, PyDict>>,
    camera: Option<i64>,
    strict: bool,
    width: Option<i64>,
    height: Option<i64>,
) -> PyResult<PyScene> {
    let choices = LoadChoices::new(camera, strict, width, height)?;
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
    let result = py.detach(|| load_recording(&loader, choices, |options| Scene::from_str_with(&text, &name, options)));
    result.map_err(|error| scene_error(py, &error, strict))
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

//! `minirt.render`: checked arguments → the library's settings → a render
//! on its own thread while the calling thread, without the GIL, waits; it
//! takes the GIL back every [`POLL`] to report progress and to run Python's
//! signal handlers (Ctrl-C), and cancels the render when either raises.
//! The picture is rendered in bands of rows, each copied into the result
//! (quantised for uint8) when done, so no float film of the whole picture
//! is kept beside the result.

use crate::arguments::{integer_in, shown};
use crate::scene::PyScene;
use minirt::scene::{MAX_RESOLUTION, MAX_THREADS};
use minirt::{Cancelled, Film, PreparedScene, Progress, RenderSettings, SizeOverride, TileRect};
use numpy::ndarray::Array3;
use numpy::IntoPyArray;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::panic::PanicException;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// How long the caller waits without the GIL before it reports progress and
/// checks for Ctrl-C: a KeyboardInterrupt stops a render within about this
/// long plus one row of one tile.
const POLL: Duration = Duration::from_millis(50);

/// Samples per pixel allowed, as on the command line and the camera line.
const SAMPLES: std::ops::RangeInclusive<i64> = 1..=4096;
/// Mirror bounces allowed, as on the command line and the camera line.
const BOUNCES: std::ops::RangeInclusive<i64> = 0..=64;

/// The element type of the returned array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pixels {
    /// The PNG's bytes: clamped, ×255, rounded.
    Rgb8,
    /// The linear values before clamping.
    Float32,
}

/// A rendered picture, before it becomes a numpy array.
enum Picture {
    Rgb8(Vec<u8>),
    Float32(Vec<f32>),
}

/// Renders `scene` and returns the picture as a numpy array of shape
/// (height, width, 3), C-contiguous, rows from the top.
///
/// - `width`, `height`: the picture size; one alone keeps the scene's aspect
///   ratio (like the command's `--width`/`--height`); default the scene's.
/// - `samples` (1–4096), `bounces` (0–64): default the scene's.
/// - `threads` (1–32): default the scene's (at most one per CPU). The
///   picture does not depend on it.
/// - `region=(x0, y0, x1, y1)`: render only columns x0..x1 and rows y0..y1
///   of the full picture (0 ≤ x0 < x1 ≤ width, 0 ≤ y0 < y1 ≤ height); the
///   result equals `full[y0:y1, x0:x1]`.
/// - `dtype="uint8"`: exactly the bytes of the PNG `minirt render` writes
///   with the same settings; `"float32"`: the linear values before clamping
///   and quantisation (uint8 = round(clip(value, 0, 1) × 255)).
/// - `progress(done, total)`: called with pixels done so far and in all,
///   from the calling thread, at most about 20 times a second and once at
///   the end; an exception it raises stops the render and is re-raised.
///
/// The GIL is released while rendering, so other Python threads run (and
/// renders in several threads run side by side). Ctrl-C stops the render
/// within a fraction of a second with `KeyboardInterrupt`. A bad argument
/// raises `ValueError` naming it.
#[pyfunction]
#[pyo3(
    signature = (scene, width=None, height=None, samples=None, bounces=None, threads=None,
                 region=None, dtype=None, progress=None),
    text_signature = "(scene, width=None, height=None, samples=None, bounces=None, threads=None, \
                      region=None, dtype='uint8', progress=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
    py: Python<'py>,
    scene: &Bound<'py, PyScene>,
    width: Option<i64>,
    height: Option<i64>,
    samples: Option<i64>,
    bounces: Option<i64>,
    threads: Option<i64>,
    region: Option<&Bound<'py, PyAny>>,
    dtype: Option<&Bound<'py, PyAny>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let side = |name: &str, value: Option<i64>| value.map(|v| integer_in(name, v, 1..=MAX_RESOLUTION)).transpose();
    let size = SizeOverride {
        width: side("width", width)?,
        height: side("height", height)?,
    };
    let pixels = match dtype {
        Some(dtype) => pixels_of(py, dtype)?,
        None => Pixels::Rgb8,
    };
    if let Some(progress) = progress {
        if !progress.is_callable() {
            return Err(PyTypeError::new_err(format!(
                "progress must be a callable taking (done, total), got {}",
                shown(progress)
            )));
        }
    }
    let scene = scene.get();
    let mut settings = scene.settings(size);
    if let Some(samples) = samples {
        settings.samples = integer_in("samples", samples, SAMPLES)?;
    }
    if let Some(bounces) = bounces {
        settings.bounces = integer_in("bounces", bounces, BOUNCES)?;
    }
    if let Some(threads) = threads {
        settings.threads = integer_in("threads", threads, 1..=i64::from(MAX_THREADS))? as usize;
    }
    let rect = match region {
        Some(region) => region_of(region, settings.width, settings.height)?,
        None => TileRect::whole(settings.width, settings.height),
    };
    let camera = scene.current_camera();

    let shared = Shared::new(rect.pixel_count());
    let outcome = std::thread::scope(|threads| {
        let worker = std::thread::Builder::new()
            .name("minirt-render".into())
            .spawn_scoped(threads, || {
                let _finished = FinishOnDrop(&shared);
                picture_of(scene, &camera, &settings, rect, pixels, &shared)
            })
            .map_err(|error| PyRuntimeError::new_err(format!("cannot start a thread to render: {error}")))?;
        let failure = watch(py, &shared, progress);
        let joined = worker.join();
        failure.map_or(Ok(joined), Err)
    })?;
    let picture = match outcome {
        Ok(Ok(picture)) => picture,
        Ok(Err(Cancelled)) => return Err(PyRuntimeError::new_err("render cancelled")),
        Err(panic) => return Err(PanicException::new_err(panic_message(&panic))),
    };
    let shape = (rect.height as usize, rect.width as usize, 3);
    let array = match picture {
        Picture::Rgb8(bytes) => Array3::from_shape_vec(shape, bytes).map(|array| array.into_pyarray(py).into_any()),
        Picture::Float32(values) => {
            Array3::from_shape_vec(shape, values).map(|array| array.into_pyarray(py).into_any())
        }
    };
    array.map_err(|error| PyRuntimeError::new_err(format!("picture of the wrong size: {error}")))
}

/// The picture of `rect` through `camera` (on the render thread).
fn picture_of(
    scene: &PyScene,
    camera: &minirt::Camera,
    settings: &RenderSettings,
    rect: TileRect,
    pixels: Pixels,
    shared: &Shared,
) -> Result<Picture, Cancelled> {
    let prepared = scene.prepared_for(camera);
    match pixels {
        Pixels::Rgb8 => render_in_bands(&prepared, settings, rect, shared, |film, bytes| {
            bytes.extend_from_slice(&film.to_rgb8());
        })
        .map(Picture::Rgb8),
        Pixels::Float32 => render_in_bands(&prepared, settings, rect, shared, |film, values| {
            values.extend(film.pixels.iter().flat_map(|pixel| pixel.to_array()));
        })
        .map(Picture::Float32),
    }
}

/// The pixels of `rect`, three values each, rendered in bands of whole rows
/// (`minirt::render_bands`, as `minirt render` streams its PNG), each band's
/// film handed to `append` as soon as it is done: the memory of the result
/// and one band's floats, never a float copy of the whole picture beside the
/// result. `shared` sees the progress over the whole of `rect`.
fn render_in_bands<T>(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    rect: TileRect,
    shared: &Shared,
    mut append: impl FnMut(&Film, &mut Vec<T>),
) -> Result<Vec<T>, Cancelled> {
    let mut values = Vec::with_capacity(rect.pixel_count() as usize * 3);
    minirt::render_bands(prepared, settings, rect, shared, |film, _| {
        append(film, &mut values);
        Ok::<(), Cancelled>(())
    })?;
    Ok(values)
}

/// Waits for the render to finish, without the GIL except every [`POLL`]:
/// then runs Python's signal handlers and reports progress. The first
/// exception either raises cancels the render and is returned once the
/// render has stopped.
fn watch(py: Python<'_>, shared: &Shared, progress: Option<&Bound<'_, PyAny>>) -> Option<PyErr> {
    let mut failure: Option<PyErr> = None;
    let mut reported = None;
    loop {
        let finished = py.detach(|| shared.wait_finished(POLL));
        if failure.is_some() {
            if finished {
                return failure;
            }
            continue;
        }
        let outcome = py.check_signals().and_then(|()| match progress {
            Some(callback) => {
                let done = shared.done.load(Ordering::Relaxed);
                let cancelled = shared.cancelled.load(Ordering::Relaxed);
                if reported != Some(done) && !cancelled {
                    reported = Some(done);
                    callback.call1((done, shared.total)).map(drop)
                } else {
                    Ok(())
                }
            }
            None => Ok(()),
        });
        if let Err(error) = outcome {
            shared.cancelled.store(true, Ordering::Relaxed);
            failure = Some(error);
        }
        if finished {
            return failure;
        }
    }
}

/// What the render thread and the waiting caller share: progress, the
/// cancel flag, and whether the render is over.
struct Shared {
    /// Pixels finished (the largest count reported so far).
    done: AtomicU64,
    /// Pixels in the picture or region.
    total: u64,
    /// Set by the caller to stop the render.
    cancelled: AtomicBool,
    /// True once the render thread is done (finished, cancelled or panicked).
    finished: Mutex<bool>,
    wake: Condvar,
}

impl Shared {
    fn new(total: u64) -> Shared {
        Shared {
            done: AtomicU64::new(0),
            total,
            cancelled: AtomicBool::new(false),
            finished: Mutex::new(false),
            wake: Condvar::new(),
        }
    }

    /// True when the render is over; waits up to `timeout` for it.
    fn wait_finished(&self, timeout: Duration) -> bool {
        let finished = self.finished.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let (finished, _) = self
            .wake
            .wait_timeout_while(finished, timeout, |finished| !*finished)
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        *finished
    }
}

impl Progress for Shared {
    fn advance(&self, done_pixels: u64, _total_pixels: u64) {
        // Tiles finish on several threads: keep the count monotone.
        self.done.fetch_max(done_pixels, Ordering::Relaxed);
    }

    fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }
}

/// Marks the render over when the render thread ends, even by a panic.
struct FinishOnDrop<'a>(&'a Shared);

impl Drop for FinishOnDrop<'_> {
    fn drop(&mut self) {
        *self.0.finished.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = true;
        self.0.wake.notify_all();
    }
}

/// `"uint8"` or `"float32"`, as a string or anything `numpy.dtype` takes
/// (`numpy.uint8`, `numpy.dtype("float32")`).
fn pixels_of(py: Python<'_>, dtype: &Bound<'_, PyAny>) -> PyResult<Pixels> {
    let name: String = match dtype.extract::<String>() {
        Ok(name) => name,
        Err(_) => py
            .import("numpy")?
            .getattr("dtype")?
            .call1((dtype,))
            .and_then(|d| d.getattr("name"))
            .and_then(|n| n.extract())
            .map_err(|_| {
                PyValueError::new_err(format!("dtype must be \"uint8\" or \"float32\", got {}", shown(dtype)))
            })?,
    };
    match name.as_str() {
        "uint8" => Ok(Pixels::Rgb8),
        "float32" => Ok(Pixels::Float32),
        _ => Err(PyValueError::new_err(format!(
            "dtype must be \"uint8\" or \"float32\", got {}",
            shown(dtype)
        ))),
    }
}

/// `(x0, y0, x1, y1)` inside a `width × height` picture, as a rectangle.
fn region_of(region: &Bound<'_, PyAny>, width: u32, height: u32) -> PyResult<TileRect> {
    let usage = || {
        format!(
            "region must be (x0, y0, x1, y1) with 0 <= x0 < x1 <= {width} and 0 <= y0 < y1 <= {height}, got {}",
            shown(region)
        )
    };
    let corners: Vec<i64> = region.extract().map_err(|_| PyValueError::new_err(usage()))?;
    let [x0, y0, x1, y1] = corners[..] else {
        return Err(PyValueError::new_err(usage()));
    };
    let inside = 0 <= x0 && x0 < x1 && x1 <= i64::from(width) && 0 <= y0 && y0 < y1 && y1 <= i64::from(height);
    if !inside {
        return Err(PyValueError::new_err(usage()));
    }
    // All four are in 0..=16384 now.
    let at = |value: i64| value as u32;
    Ok(TileRect {
        x: at(x0),
        y: at(y0),
        width: at(x1 - x0),
        height: at(y1 - y0),
    })
}

/// The text of a panic's payload.
fn panic_message(panic: &Box<dyn std::any::Any + Send>) -> String {
    let detail = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    format!("minirt panicked while rendering: {detail}")
}

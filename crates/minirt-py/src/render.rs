//! `minirt.render`: checked arguments → the library's settings → a render
//! on its own thread while the calling thread waits without the GIL
//! (`watch.rs`). The picture is rendered in bands of rows, each copied into
//! the result (quantised for uint8) when done, so no float film of the
//! whole picture is kept beside the result. `_plan` checks the same
//! arguments without rendering, and `_render_file` renders the bytes of the
//! file `minirt render` writes (both for `minirt.distributed`).

use crate::arguments::{integer_in, shown};
use crate::camera::PyCamera;
use crate::scene::PyScene;
use crate::watch::{watched, Shared};
use minirt::io::{render_to, RenderToError};
use minirt::scene::{RenderMode, MAX_RESOLUTION, MAX_THREADS};
use minirt::{Cancelled, Film, ImageFormat, PreparedScene, RenderSettings, SizeOverride, TileRect};
use numpy::ndarray::Array3;
use numpy::IntoPyArray;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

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

impl Pixels {
    /// The numpy name of the element type.
    fn name(self) -> &'static str {
        match self {
            Pixels::Rgb8 => "uint8",
            Pixels::Float32 => "float32",
        }
    }
}

/// A rendered picture, before it becomes a numpy array.
enum Picture {
    Rgb8(Vec<u8>),
    Float32(Vec<f32>),
}

/// A render's checked arguments.
struct Request {
    settings: RenderSettings,
    rect: TileRect,
    pixels: Pixels,
    camera: minirt::Camera,
}

/// The checked arguments of a render of `scene` (see [`render`]).
#[allow(clippy::too_many_arguments)]
fn request(
    py: Python<'_>,
    scene: &PyScene,
    width: Option<i64>,
    height: Option<i64>,
    samples: Option<i64>,
    bounces: Option<i64>,
    threads: Option<i64>,
    mode: Option<&str>,
    region: Option<&Bound<'_, PyAny>>,
    dtype: Option<&Bound<'_, PyAny>>,
    camera: Option<PyCamera>,
) -> PyResult<Request> {
    let side = |name: &str, value: Option<i64>| value.map(|v| integer_in(name, v, 1..=MAX_RESOLUTION)).transpose();
    let size = SizeOverride {
        width: side("width", width)?,
        height: side("height", height)?,
    };
    let pixels = match dtype {
        Some(dtype) => pixels_of(py, dtype)?,
        None => Pixels::Rgb8,
    };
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
    if let Some(mode) = mode {
        settings.mode = RenderMode::from_name(mode)
            .ok_or_else(|| PyValueError::new_err(format!("mode must be \"classic\" or \"path\", got {mode:?}")))?;
    }
    let rect = match region {
        Some(region) => region_of(region, settings.width, settings.height)?,
        None => TileRect::whole(settings.width, settings.height),
    };
    let current = scene.current_camera();
    let camera = camera.map_or(current.clone(), |camera| camera.applied_to(&current));
    Ok(Request {
        settings,
        rect,
        pixels,
        camera,
    })
}

/// Renders `scene` and returns the picture as a numpy array of shape
/// (height, width, 3), C-contiguous, rows from the top.
///
/// - `width`, `height`: the picture size; one alone keeps the scene's aspect
///   ratio (like the command's `--width`/`--height`); default the scene's.
/// - `samples` (1–4096), `bounces` (0–64): default the scene's.
/// - `threads` (1–32): default the scene's (at most one per CPU). The
///   picture does not depend on it.
/// - `mode`: `"classic"` (Phong) or `"path"` (the path tracer), as the
///   command's `--mode`; default the scene's (path with a `PT` line). Path
///   mode's `uint8` pictures are sRGB-encoded, its `float32` values linear
///   radiance.
/// - `region=(x0, y0, x1, y1)`: render only columns x0..x1 and rows y0..y1
///   of the full picture (0 ≤ x0 < x1 ≤ width, 0 ≤ y0 < y1 ≤ height); the
///   result equals `full[y0:y1, x0:x1]`.
/// - `dtype="uint8"`: exactly the bytes of the PNG `minirt render` writes
///   with the same settings; `"float32"`: the linear values before clamping
///   and quantisation (uint8 = round(clip(value, 0, 1) × 255)).
/// - `progress(done, total)`: called with pixels done so far and in all,
///   from the calling thread, at most about 20 times a second and once at
///   the end; an exception it raises stops the render and is re-raised.
/// - `camera`: a `minirt.Camera` to look through instead of `scene.camera`
///   (the scene is not changed, so renders in several threads can each
///   have their own).
///
/// The GIL is released while rendering, so other Python threads run (and
/// renders in several threads run side by side). Ctrl-C stops the render
/// within a fraction of a second with `KeyboardInterrupt`. A bad argument
/// raises `ValueError` naming it.
#[pyfunction]
#[pyo3(
    signature = (scene, width=None, height=None, samples=None, bounces=None, threads=None,
                 region=None, dtype=None, progress=None, camera=None, mode=None),
    text_signature = "(scene, width=None, height=None, samples=None, bounces=None, threads=None, \
                      region=None, dtype='uint8', progress=None, camera=None, mode=None)"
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
    camera: Option<PyCamera>,
    mode: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let scene = scene.get();
    let Request {
        settings,
        rect,
        pixels,
        camera,
    } = request(
        py, scene, width, height, samples, bounces, threads, mode, region, dtype, camera,
    )?;
    if let Some(progress) = progress {
        if !progress.is_callable() {
            return Err(PyTypeError::new_err(format!(
                "progress must be a callable taking (done, total), got {}",
                shown(progress)
            )));
        }
    }
    let picture = watched(py, rect.pixel_count(), progress, |shared| {
        picture_of(scene, &camera, &settings, rect, pixels, shared)
            .map_err(|Cancelled| PyRuntimeError::new_err("render cancelled"))
    })?;
    let shape = (rect.height as usize, rect.width as usize, 3);
    let array = match picture {
        Picture::Rgb8(bytes) => Array3::from_shape_vec(shape, bytes).map(|array| array.into_pyarray(py).into_any()),
        Picture::Float32(values) => {
            Array3::from_shape_vec(shape, values).map(|array| array.into_pyarray(py).into_any())
        }
    };
    array.map_err(|error| PyRuntimeError::new_err(format!("picture of the wrong size: {error}")))
}

/// The checked arguments of a render given as keywords named as
/// [`render`]'s, only those in `allowed` (a `TypeError` for others).
fn request_of(
    py: Python<'_>,
    scene: &PyScene,
    settings: Option<&Bound<'_, PyDict>>,
    allowed: &[&str],
) -> PyResult<Request> {
    let empty = PyDict::new(py);
    let settings = settings.unwrap_or(&empty);
    for name in settings.keys() {
        let name: String = name.extract()?;
        if !allowed.contains(&name.as_str()) {
            return Err(PyTypeError::new_err(format!("unexpected keyword argument {name:?}")));
        }
    }
    let given = |name: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
        Ok(settings.get_item(name)?.filter(|value| !value.is_none()))
    };
    let integer = |name: &str| -> PyResult<Option<i64>> {
        given(name)?
            .map(|value| {
                value
                    .extract::<i64>()
                    .map_err(|_| PyTypeError::new_err(format!("{name} must be an integer, got {}", shown(&value))))
            })
            .transpose()
    };
    let camera = given("camera")?
        .map(|value| value.extract::<PyCamera>().map_err(PyErr::from))
        .transpose()?;
    let mode = given("mode")?
        .map(|value| {
            value
                .extract::<String>()
                .map_err(|_| PyTypeError::new_err(format!("mode must be a string, got {}", shown(&value))))
        })
        .transpose()?;
    request(
        py,
        scene,
        integer("width")?,
        integer("height")?,
        integer("samples")?,
        integer("bounces")?,
        integer("threads")?,
        mode.as_deref(),
        given("region")?.as_ref(),
        given("dtype")?.as_ref(),
        camera,
    )
}

/// `_plan`'s answer: full width and height, region corners, dtype name.
type Plan = (u32, u32, (u32, u32, u32, u32), &'static str);

/// `_plan(scene, **settings)`: the checked picture of a render with these
/// settings (`render`'s keywords but `progress`), without rendering:
/// `(width, height, (x0, y0, x1, y1), dtype)` — the full picture's size, the
/// region rendered and the element type. Raises as `render` would.
#[pyfunction]
#[pyo3(name = "_plan", signature = (scene, **settings))]
pub fn plan(py: Python<'_>, scene: &Bound<'_, PyScene>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<Plan> {
    let allowed = [
        "width", "height", "samples", "bounces", "threads", "region", "dtype", "camera", "mode",
    ];
    let checked = request_of(py, scene.get(), settings, &allowed)?;
    let TileRect { x, y, width, height } = checked.rect;
    Ok((
        checked.settings.width,
        checked.settings.height,
        (x, y, x + width, y + height),
        checked.pixels.name(),
    ))
}

/// `_render_file(scene, format, **settings)`: the bytes of the file
/// `minirt render` writes for `scene` with these settings (`width`,
/// `height`, `samples`, `bounces`, `threads`, `camera`, `mode`), in `format`
/// (`"png"` or `"ppm"`): the same function, so the same bytes. For
/// `minirt.distributed.render_frames(out=...)`.
#[pyfunction]
#[pyo3(name = "_render_file", signature = (scene, format, **settings))]
pub fn render_file<'py>(
    py: Python<'py>,
    scene: &Bound<'py, PyScene>,
    format: &str,
    settings: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyBytes>> {
    let image_format = ImageFormat::from_path(std::path::Path::new(&format!("picture.{format}")))
        .filter(|&chosen| chosen != ImageFormat::Exr)
        .ok_or_else(|| PyValueError::new_err(format!("format must be \"png\" or \"ppm\", got {format:?}")))?;
    let scene = scene.get();
    let allowed = ["width", "height", "samples", "bounces", "threads", "camera", "mode"];
    let checked = request_of(py, scene, settings, &allowed)?;
    let total = checked.rect.pixel_count();
    let bytes = watched(py, total, None, |shared| {
        let prepared = scene.prepared_for(&checked.camera);
        let mut bytes = Vec::new();
        match render_to(&prepared, &checked.settings, image_format, &mut bytes, shared) {
            Ok(_) => Ok(bytes),
            Err(RenderToError::Cancelled) => Err(PyRuntimeError::new_err("render cancelled")),
            Err(RenderToError::Io(error)) => Err(PyRuntimeError::new_err(format!("cannot encode: {error}"))),
        }
    })?;
    Ok(PyBytes::new(py, &bytes))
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

//! `minirt.save`: pictures of `minirt.render` to files through the
//! library's encoders, so a file holds the bytes `minirt render` writes for
//! the same picture: PNG and PPM of a `uint8` picture, OpenEXR of a
//! `float32` one, an animated GIF of `uint8` frames (`--orbit … -o
//! turn.gif --fps N`). The GIL is released while encoding and writing.

use crate::arguments::integer_in;
use glam::Vec3;
use minirt::io::{encode_rgb8, GifWriter, OutputFile};
use minirt::{Film, ImageFormat};
use numpy::{Element, PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::path::Path;

/// Frames per second of a GIF, as the command's `--fps`.
const FPS: std::ops::RangeInclusive<i64> = 1..=100;
/// The command's `--fps` default.
const DEFAULT_FPS: u32 = 24;

/// What a file's extension asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    /// One picture: PNG, PPM or EXR.
    Still(ImageFormat),
    /// An animated GIF of one or more frames.
    Gif,
}

/// A picture copied out of its array: `width × height` pixels of three values.
struct Picture<T> {
    width: u32,
    height: u32,
    values: Vec<T>,
}

/// Writes `image`, a picture `minirt.render` returned, to the file at
/// `path`, in the format its extension names (any letter case):
///
/// - `.png`, `.ppm`: a `uint8` picture, the bytes `minirt render -o
///   FILE` writes for it;
/// - `.exr`: a `float32` picture (`dtype="float32"`), linear and unclamped,
///   as `minirt render -o FILE.exr` writes it;
/// - `.gif`: an animated GIF that loops forever, of a sequence of `uint8`
///   pictures of one size (a list, or an array of shape `(frames, height,
///   width, 3)`; one picture makes a one-frame GIF) shown at `fps` frames
///   per second (1–100, default 24): the bytes of `minirt render --orbit …
///   -o FILE.gif --fps N` for the same frames. Each frame has its own
///   palette of at most 256 colors.
///
/// A picture is an array of shape `(height, width, 3)`. A wrong kind of
/// picture for the format is a `ValueError` that says which fits; a file
/// that cannot be written an `OSError` naming it.
#[pyfunction]
#[pyo3(signature = (image, path, *, fps = None))]
pub fn save(py: Python<'_>, image: &Bound<'_, PyAny>, path: std::path::PathBuf, fps: Option<i64>) -> PyResult<()> {
    let target = target_of(&path)?;
    if fps.is_some() && target != Target::Gif {
        return Err(PyValueError::new_err(format!(
            "fps is for .gif files only, got a path ending in {}",
            extension_shown(&path)
        )));
    }
    let unencodable =
        |error: std::io::Error| PyValueError::new_err(format!("cannot encode {}: {error}", path.display()));
    let bytes = match target {
        Target::Still(ImageFormat::Exr) => {
            let picture = picture_of::<f32>("image", one_picture(image, &path)?, "float32")?;
            py.detach(|| encode_exr(&picture)).map_err(unencodable)?
        }
        Target::Still(format) => {
            let picture = picture_of::<u8>("image", one_picture(image, &path)?, "uint8")?;
            let mut bytes = Vec::new();
            py.detach(|| encode_rgb8(picture.width, picture.height, &picture.values, format, &mut bytes))
                .map_err(unencodable)?;
            bytes
        }
        Target::Gif => {
            let fps = fps.map_or(Ok(DEFAULT_FPS), |fps| integer_in("fps", fps, FPS))?;
            encode_gif(py, image, fps, unencodable)?
        }
    };
    // The command's writer: a temporary file beside `path`, renamed onto it
    // once whole, so a failed or interrupted save leaves any old file as it was.
    py.detach(|| OutputFile::create(&path)?.commit(|file| file.write_all(&bytes)))
        .map_err(|error| os_error(py, error.io_error(), &path))
}

/// The format `path`'s extension names.
fn target_of(path: &Path) -> PyResult<Target> {
    if let Some(format) = ImageFormat::from_path(path) {
        return Ok(Target::Still(format));
    }
    let gif = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gif"));
    if gif {
        return Ok(Target::Gif);
    }
    Err(PyValueError::new_err(format!(
        "path must end in .png, .ppm, .exr or .gif (the format), got {:?}",
        path.display().to_string()
    )))
}

/// `.png`, or `no extension`, for messages.
fn extension_shown(path: &Path) -> String {
    path.extension()
        .map_or("no extension".to_string(), |e| format!(".{}", e.to_string_lossy()))
}

/// `image` as the one picture of a still: an array, not a list of frames.
fn one_picture<'a, 'py>(image: &'a Bound<'py, PyAny>, path: &Path) -> PyResult<&'a Bound<'py, PyAny>> {
    if image.cast::<PyUntypedArray>().is_err()
        && (image.is_instance_of::<pyo3::types::PyList>() || image.is_instance_of::<pyo3::types::PyTuple>())
    {
        return Err(PyValueError::new_err(format!(
            "image must be one picture for a {} file, got a {} of {}: save several frames as a .gif",
            extension_shown(path),
            image.get_type().name()?,
            image.len()?
        )));
    }
    Ok(image)
}

/// `value` as a picture of `T` values (numpy's `dtype`), copied; `name`
/// is the argument's, for messages.
fn picture_of<T: Element + Copy>(name: &str, value: &Bound<'_, PyAny>, dtype: &str) -> PyResult<Picture<T>> {
    let Ok(untyped) = value.cast::<PyUntypedArray>() else {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a numpy array of shape (height, width, 3) (a minirt.render picture), got {}",
            value.get_type().name()?
        )));
    };
    let Ok(array) = value.cast::<PyArrayDyn<T>>() else {
        let found = untyped.dtype().str()?.to_string();
        let fits = if dtype == "uint8" {
            "PNG, PPM and GIF hold 8-bit pictures; a float32 render saves as .exr"
        } else {
            "EXR holds linear float32 values: render with dtype=\"float32\"; a uint8 picture saves as .png"
        };
        return Err(PyValueError::new_err(format!(
            "{name} must be a {dtype} array ({fits}), got {found}"
        )));
    };
    let shape = untyped.shape();
    let size = match shape {
        [height, width, 3] => u32::try_from(*width).ok().zip(u32::try_from(*height).ok()),
        _ => None,
    };
    let Some((width, height)) = size.filter(|&(width, height)| width >= 1 && height >= 1) else {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (height, width, 3), got {shape:?}"
        )));
    };
    let readonly = array.readonly();
    let view = readonly.as_array();
    // Rows from the top, pixels from the left, whatever the array's layout.
    let values = match view.as_slice() {
        Some(values) => values.to_vec(),
        None => view.iter().copied().collect(),
    };
    Ok(Picture { width, height, values })
}

/// The OpenEXR file of a float32 picture: a film of those values, encoded.
fn encode_exr(picture: &Picture<f32>) -> std::io::Result<Vec<u8>> {
    let mut film = Film::new(picture.width, picture.height);
    for (pixel, values) in film.pixels.iter_mut().zip(picture.values.chunks_exact(3)) {
        *pixel = Vec3::from_slice(values);
    }
    let mut bytes = Vec::new();
    minirt::encode(&film, ImageFormat::Exr, &mut bytes)?;
    Ok(bytes)
}

/// The GIF of `image`'s frames at `fps`, each frame quantised without the
/// GIL; `unencodable` makes the error of an encoder's failure.
fn encode_gif(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
    fps: u32,
    unencodable: impl Fn(std::io::Error) -> PyErr,
) -> PyResult<Vec<u8>> {
    let frames: Vec<Bound<'_, PyAny>> = match image.cast::<PyUntypedArray>() {
        Ok(array) if array.ndim() == 4 => (0..array.shape()[0])
            .map(|k| image.get_item(k))
            .collect::<PyResult<_>>()?,
        Ok(_) => vec![image.clone()],
        Err(_) => image
            .try_iter()
            .map_err(|_| {
                PyTypeError::new_err(format!(
                    "image must be the frames of a GIF (a list of minirt.render pictures), got {}",
                    image.get_type().name().map_or("?".to_string(), |n| n.to_string())
                ))
            })?
            .collect::<PyResult<_>>()?,
    };
    let Some(first) = frames.first() else {
        return Err(PyValueError::new_err("image must hold at least one frame, got none"));
    };
    let first = picture_of::<u8>("image[0]", first, "uint8")?;
    let (width, height) = (first.width, first.height);
    let mut gif = GifWriter::new(Vec::new(), width, height, fps).map_err(&unencodable)?;
    py.detach(|| gif.write_frame(&first.values)).map_err(&unencodable)?;
    for (index, frame) in frames.iter().enumerate().skip(1) {
        let picture = picture_of::<u8>(&format!("image[{index}]"), frame, "uint8")?;
        if (picture.width, picture.height) != (width, height) {
            return Err(PyValueError::new_err(format!(
                "image[{index}] must have the size of image[0], {width}×{height}, got {}×{}",
                picture.width, picture.height
            )));
        }
        py.detach(|| gif.write_frame(&picture.values)).map_err(&unencodable)?;
    }
    py.detach(|| gif.finish()).map_err(unencodable)
}

/// Python's `OSError` for `error` writing `path`: `OSError(errno, strerror,
/// filename)` (so `FileNotFoundError`, `PermissionError`, …), or one naming
/// the path when the system gave no error number.
fn os_error(py: Python<'_>, error: &std::io::Error, path: &Path) -> PyErr {
    let file = path.display().to_string();
    let Some(code) = error.raw_os_error() else {
        return PyOSError::new_err(format!("cannot write {file}: {error}"));
    };
    let reason = py
        .import("os")
        .and_then(|os| os.getattr("strerror")?.call1((code,))?.extract::<String>())
        .unwrap_or_else(|_| error.to_string());
    PyOSError::new_err((code, reason, file))
}

//! `minirt.orbit_cameras`: the cameras of a turntable, from the library's
//! `orbit::Orbit` (the rule of `minirt render --orbit`), so frame `k`
//! rendered in Python is the command's `--frame k`.

use crate::arguments::{integer_in, vector3};
use crate::camera::PyCamera;
use crate::scene::PyScene;
use glam::DVec3;
use minirt::orbit::{Orbit, OrbitError};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Frames an orbit may have, as on the command line.
const FRAMES: std::ops::RangeInclusive<i64> = 1..=100_000;

/// The `frames` cameras of a turntable of `degrees` about the vertical (+Y)
/// through `pivot`: camera `k` is the scene's camera (as it is now) turned
/// by `degrees · k / frames`, its position and orientation both, so it
/// keeps looking at the pivot; positive turns +Z towards +X.
///
/// Without `pivot`, the point on the camera's viewing axis nearest to the
/// centre of the bounding box of the scene's objects (planes left out); a
/// scene of planes alone needs one (`ValueError`). The same cameras as
/// `minirt render SCENE.rt --orbit DEGREES --frames N`.
#[pyfunction]
#[pyo3(signature = (scene, degrees, frames, pivot=None))]
pub fn orbit_cameras(
    scene: &Bound<'_, PyScene>,
    degrees: f64,
    frames: i64,
    pivot: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<PyCamera>> {
    let frames = integer_in("frames", frames, FRAMES)?;
    let pivot = pivot.map(|value| vector3("pivot", value)).transpose()?;
    let scene = scene.get();
    let orbit = Orbit::new(
        scene.model(),
        &scene.current_camera(),
        degrees,
        frames,
        pivot.map(DVec3::from_array),
    )
    .map_err(|error| match error {
        OrbitError::NoBoundedObjects => {
            PyValueError::new_err(format!("{}: {error} (pivot=(x, y, z))", scene.model().name))
        }
        _ => PyValueError::new_err(error.to_string()),
    })?;
    Ok(orbit.cameras().iter().map(PyCamera::of).collect())
}

//! `minirt.Camera`: where the eye is, where it looks, how wide it sees. A
//! camera pickles bit for bit (through `_camera`, which does not normalize
//! again), so a camera sent to a Dask worker renders the same pixels.

use crate::arguments::{shown, vector3};
use glam::DVec3;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A camera: `Camera(position, orientation, fov)`, like a scene's `C` line.
///
/// `position` is the eye (x, y, z); `orientation` the viewing direction,
/// any non-zero vector (it is normalized, as the scene format does, so
/// `camera.orientation` has length 1); `fov` the horizontal field of view
/// in degrees, 0 < fov < 180. Up on the picture is world +Y (world +Z when
/// looking straight up or down). Cameras are immutable: make a new one, or
/// use `camera.replace(fov=40)`, and assign it to `scene.camera`.
#[pyclass(name = "Camera", module = "minirt", frozen, eq, from_py_object)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyCamera {
    pub position: DVec3,
    pub direction: DVec3,
    pub fov_degrees: f64,
}

impl PyCamera {
    /// The Python value of a scene's camera.
    pub fn of(camera: &minirt::Camera) -> PyCamera {
        PyCamera {
            position: camera.position,
            direction: camera.direction,
            fov_degrees: camera.fov_degrees,
        }
    }

    /// `camera` (the scene's, keeping its samples, bounces and threads)
    /// looking from this position, in this direction, with this fov.
    pub fn applied_to(&self, camera: &minirt::Camera) -> minirt::Camera {
        minirt::Camera {
            position: self.position,
            direction: self.direction,
            fov_degrees: self.fov_degrees,
            ..camera.clone()
        }
    }

    fn checked(position: [f64; 3], orientation: [f64; 3], fov: f64) -> PyResult<PyCamera> {
        let direction = unit_direction(orientation)
            .ok_or_else(|| PyValueError::new_err("orientation must not be the zero vector, got (0, 0, 0)"))?;
        if !(fov > 0.0 && fov < 180.0) {
            return Err(PyValueError::new_err(format!(
                "fov must be between 0 and 180 degrees (both excluded), got {fov}"
            )));
        }
        Ok(PyCamera {
            position: DVec3::from_array(position),
            direction,
            fov_degrees: fov,
        })
    }
}

/// A unit vector along `written`, as the scene format normalizes a
/// direction (scaled by its largest component first, so that tiny vectors
/// stay exact): the same bits as the same numbers on a `C` line.
fn unit_direction(written: [f64; 3]) -> Option<DVec3> {
    let written = DVec3::from_array(written);
    let largest = written.abs().max_element();
    if largest == 0.0 || !largest.is_finite() {
        return None;
    }
    let scaled = written / largest;
    Some(scaled / scaled.length())
}

#[pymethods]
impl PyCamera {
    #[new]
    #[pyo3(signature = (position, orientation, fov))]
    fn py_new(position: &Bound<'_, PyAny>, orientation: &Bound<'_, PyAny>, fov: &Bound<'_, PyAny>) -> PyResult<Self> {
        let fov: f64 = fov
            .extract()
            .map_err(|_| PyValueError::new_err(format!("fov must be a number of degrees, got {}", shown(fov))))?;
        PyCamera::checked(
            vector3("position", position)?,
            vector3("orientation", orientation)?,
            fov,
        )
    }

    /// The eye position (x, y, z).
    #[getter]
    fn position(&self) -> (f64, f64, f64) {
        self.position.into()
    }

    /// The unit viewing direction (x, y, z).
    #[getter]
    fn orientation(&self) -> (f64, f64, f64) {
        self.direction.into()
    }

    /// The horizontal field of view in degrees.
    #[getter]
    fn fov(&self) -> f64 {
        self.fov_degrees
    }

    /// A copy with the given fields changed: `camera.replace(position=(0, 1, -8))`.
    #[pyo3(signature = (*, position=None, orientation=None, fov=None))]
    fn replace(
        &self,
        position: Option<&Bound<'_, PyAny>>,
        orientation: Option<&Bound<'_, PyAny>>,
        fov: Option<f64>,
    ) -> PyResult<PyCamera> {
        let position = match position {
            Some(value) => vector3("position", value)?,
            None => self.position.to_array(),
        };
        let orientation = match orientation {
            Some(value) => vector3("orientation", value)?,
            None => self.direction.to_array(),
        };
        PyCamera::checked(position, orientation, fov.unwrap_or(self.fov_degrees))
    }

    /// `pickle` support: the exact numbers, through `minirt._minirt._camera`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
        let rebuild = py.import("minirt._minirt")?.getattr("_camera")?;
        let numbers = (self.position(), self.orientation(), self.fov_degrees);
        (rebuild, numbers).into_pyobject(py)
    }

    fn __repr__(&self) -> String {
        let triple = |v: DVec3| format!("({:?}, {:?}, {:?})", v.x, v.y, v.z);
        format!(
            "minirt.Camera(position={}, orientation={}, fov={:?})",
            triple(self.position),
            triple(self.direction),
            self.fov_degrees
        )
    }
}

/// A camera from the numbers of a pickled one: its direction kept bit for
/// bit when it is of unit length (it was normalized once already), else
/// normalized; the same checks as `Camera(...)` otherwise.
#[pyfunction]
#[pyo3(name = "_camera")]
pub fn exact_camera(position: [f64; 3], direction: [f64; 3], fov: f64) -> PyResult<PyCamera> {
    let mut camera = PyCamera::checked(position, direction, fov)?;
    let written = DVec3::from_array(direction);
    if (written.length() - 1.0).abs() < 1e-12 {
        camera.direction = written;
    }
    Ok(camera)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_are_normalized_as_the_format_does() {
        assert_eq!(unit_direction([0.0, 0.0, 2.0]), Some(DVec3::Z));
        assert_eq!(unit_direction([0.0, 0.0, 0.0]), None);
        let tilted = unit_direction([0.0, -0.2, 1.0]).unwrap();
        assert!((tilted.length() - 1.0).abs() < 1e-15);
    }
}

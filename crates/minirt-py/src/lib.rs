//! `import minirt`: the Python package around the minirt library.
//!
//! A thin front end over the library's front door (`Scene::from_file`,
//! `Scene::from_str_with` + `MemoryLoader`, `RenderSettings`,
//! `PreparedScene`, `render_region`, the `io` encoders); it adds no
//! rendering or encoding of its own, so its pictures and files are the
//! `minirt` command's bytes.
//!
//! - `diagnostics.rs`: `minirt.Diagnostic` and `minirt.SceneError`.
//! - `camera.rs`: `minirt.Camera` (position, orientation, fov).
//! - `scene.rs`: `minirt.Scene`, `minirt.load`, `minirt.loads`;
//!   `load_options.rs`: their `camera`, `strict`, `width` and `height` (the
//!   command's flags); `assets.rs`: the files a scene read, kept so that it
//!   pickles.
//! - `render.rs`: `minirt.render` (arguments, numpy arrays), and for
//!   `minirt.distributed` (pure Python) `_plan` and `_render_file`;
//!   `watch.rs`: the render's own thread, the GIL released, progress, Ctrl-C.
//! - `orbit.rs`: `minirt.orbit_cameras`.
//! - `save.rs`: `minirt.save` (PNG, PPM, EXR and GIF files through the
//!   library's encoders: the command's bytes).
//! - `arguments.rs`: turning Python values into checked Rust values, with a
//!   `ValueError` naming the argument.

mod arguments;
mod assets;
mod camera;
mod diagnostics;
mod load_options;
mod orbit;
mod render;
mod save;
mod scene;
mod watch;

use pyo3::prelude::*;

/// The compiled half of the `minirt` package; import `minirt`, not this.
#[pymodule]
fn _minirt(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add("__version__", env!("CARGO_PKG_VERSION"))?;
    module.add("SceneError", py.get_type::<diagnostics::SceneError>())?;
    module.add_class::<diagnostics::PyDiagnostic>()?;
    module.add_class::<camera::PyCamera>()?;
    module.add_class::<scene::PyScene>()?;
    module.add_function(wrap_pyfunction!(scene::load, module)?)?;
    module.add_function(wrap_pyfunction!(scene::loads, module)?)?;
    module.add_function(wrap_pyfunction!(render::render, module)?)?;
    module.add_function(wrap_pyfunction!(orbit::orbit_cameras, module)?)?;
    module.add_function(wrap_pyfunction!(save::save, module)?)?;
    // Private helpers (of `minirt.distributed` and pickling): set as
    // attributes, so they stay out of `__all__`.
    for (name, helper) in [
        ("_plan", wrap_pyfunction!(render::plan, module)?),
        ("_render_file", wrap_pyfunction!(render::render_file, module)?),
        ("_camera", wrap_pyfunction!(camera::exact_camera, module)?),
    ] {
        module.setattr(name, helper)?;
    }
    Ok(())
}

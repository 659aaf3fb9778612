//! Opening the `minirt-view` window (only in builds with the `view`
//! feature): load the scene like `check` and `render` do, then hand it to
//! the window with a reload function that prints nothing itself but returns
//! the same error report `minirt check` prints.

use crate::args::ViewArgs;
use crate::exit::{Failure, USAGE};
use crate::load::load_scene;
use crate::settings::apply_overrides;
use crate::window_support::no_display;
use minirt::render::RenderSettings;
use minirt_view::{ViewError, ViewOptions};

/// Loads the scene and runs the window until it is closed.
pub fn open(args: &ViewArgs) -> Result<(), Failure> {
    let scene = load_scene(&args.scene)?;
    let scene_args = args.scene.clone();
    let overrides = args.trace;
    let options = ViewOptions {
        scene_path: args.scene.scene.clone(),
        scene,
        reload: Box::new(move || load_scene(&scene_args).map_err(|failure| failure.message)),
        settings_for: Box::new(move |scene| {
            let mut settings = RenderSettings::from_scene(scene);
            apply_overrides(&mut settings, &overrides);
            settings
        }),
        stats: args.stats,
    };
    minirt_view::run(options).map_err(|error| match error {
        ViewError::NoDisplay(reason) => no_display(&reason),
        ViewError::Window(reason) => Failure::new(USAGE, format!("error: minirt view: {reason}")),
    })
}

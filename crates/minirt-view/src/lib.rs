//! `minirt view`: a live window on a scene (winit + softbuffer, no GPU). It
//! renders progressively — a coarse preview, then one sample per pixel per
//! pass until the scene's samples, converging to exactly `minirt render`'s
//! picture — lets the user fly the camera, and reloads the scene when its
//! file or textures change. winit stays out of the `minirt` library.

mod app;
pub mod c_line;
pub mod camera_control;
mod console;
pub mod display;
mod input;
mod motion_stats;
mod navigation;
mod reload;
mod snapshot;
mod title;
mod watch;
pub mod worker;

use minirt::render::RenderSettings;
use minirt::Scene;
use std::fmt;
use std::path::PathBuf;

/// Reads the scene again: the scene, or the error report to print (the
/// format of `minirt check`).
pub type LoadScene = Box<dyn Fn() -> Result<Scene, String>>;

/// Picks the render settings for a loaded scene (the CLI's overrides).
pub type SettingsFor = Box<dyn Fn(&Scene) -> RenderSettings>;

/// Everything the viewer needs from the command line.
pub struct ViewOptions {
    /// The scene file (watched; its stem names the saved PNG).
    pub scene_path: PathBuf,
    /// The scene as first loaded.
    pub scene: Scene,
    /// How to load it again after a change.
    pub reload: LoadScene,
    /// The settings for a scene.
    pub settings_for: SettingsFor,
    /// Print the coarse frame rate after each camera gesture (`--stats`).
    pub stats: bool,
}

/// Why the viewer could not run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ViewError {
    /// No display to open a window on.
    NoDisplay(String),
    /// The window system failed after starting.
    Window(String),
}

impl fmt::Display for ViewError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ViewError::NoDisplay(reason) => write!(formatter, "no display to open a window on ({reason})"),
            ViewError::Window(reason) => write!(formatter, "window error: {reason}"),
        }
    }
}

impl std::error::Error for ViewError {}

/// True when `DISPLAY` or `WAYLAND_DISPLAY` names a display (no connection is tried).
pub fn display_available() -> bool {
    ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|name| std::env::var_os(name).is_some_and(|value| !value.is_empty()))
}

/// Opens the window and runs until Escape or close.
pub fn run(options: ViewOptions) -> Result<(), ViewError> {
    if !display_available() {
        return Err(ViewError::NoDisplay(
            "neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        ));
    }
    app::run(options)
}

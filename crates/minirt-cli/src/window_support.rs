//! Whether this `minirt` can open a window: it needs the viewer, which the
//! `view` cargo feature (on by default) builds in, and a display. Both facts
//! meet in [`WindowSupport::decide`], a plain function, so that every build
//! tests the choice for builds with and without the viewer; and the failure
//! a missing display is reported with.

use crate::exit::{Failure, USAGE};

/// What `minirt view` and a bare `minirt SCENE.rt` can do here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowSupport {
    /// The viewer is built in and a display is named.
    Available,
    /// The viewer is built in, but neither `DISPLAY` nor `WAYLAND_DISPLAY` is set.
    NoDisplay,
    /// This build has no viewer (built without the `view` feature).
    NotBuilt,
}

impl WindowSupport {
    /// The support of a build that has the viewer (`has_view_support`) or
    /// not, on a machine with a display or not.
    pub fn decide(has_view_support: bool, display_available: bool) -> WindowSupport {
        match (has_view_support, display_available) {
            (false, _) => WindowSupport::NotBuilt,
            (true, false) => WindowSupport::NoDisplay,
            (true, true) => WindowSupport::Available,
        }
    }

    /// The support of this build on this machine.
    pub fn here() -> WindowSupport {
        WindowSupport::decide(cfg!(feature = "view"), display_available())
    }
}

/// True when `DISPLAY` or `WAYLAND_DISPLAY` names a display.
#[cfg(feature = "view")]
fn display_available() -> bool {
    minirt_view::display_available()
}

/// Without the viewer no display is looked for.
#[cfg(not(feature = "view"))]
fn display_available() -> bool {
    false
}

/// The failure of `minirt view` without a display (`reason` says how that was found).
pub fn no_display(reason: &str) -> Failure {
    Failure::new(
        USAGE,
        format!("error: minirt view needs a display: {reason}; use `minirt render` to write the picture to a file"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_build_without_the_viewer_never_has_a_window() {
        assert_eq!(WindowSupport::decide(false, true), WindowSupport::NotBuilt);
        assert_eq!(WindowSupport::decide(false, false), WindowSupport::NotBuilt);
        assert_eq!(WindowSupport::decide(true, false), WindowSupport::NoDisplay);
        assert_eq!(WindowSupport::decide(true, true), WindowSupport::Available);
    }
}

//! `minirt view`: refuse at once, with exit status 2, when this build has no
//! viewer or there is no display; else open the window (`view_window`).

use crate::args::ViewArgs;
use crate::exit::{Failure, USAGE};
use crate::window_support::{no_display, WindowSupport};

/// Runs `minirt view`.
pub fn run(args: &ViewArgs) -> Result<(), Failure> {
    match refusal(WindowSupport::here()) {
        Some(failure) => Err(failure),
        None => open_window(args),
    }
}

/// Why `minirt view` cannot open a window with `support`, if it cannot.
fn refusal(support: WindowSupport) -> Option<Failure> {
    match support {
        WindowSupport::Available => None,
        WindowSupport::NoDisplay => Some(no_display("neither DISPLAY nor WAYLAND_DISPLAY is set")),
        WindowSupport::NotBuilt => Some(not_built()),
    }
}

#[cfg(feature = "view")]
use crate::view_window::open as open_window;

/// Without the viewer there is no window to open.
#[cfg(not(feature = "view"))]
fn open_window(_args: &ViewArgs) -> Result<(), Failure> {
    Err(not_built())
}

/// The failure of `minirt view` in a build without the viewer.
fn not_built() -> Failure {
    Failure::new(
        USAGE,
        "error: minirt view: this minirt was built without window support (cargo feature `view`); \
         use `minirt render` to write the picture to a file",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_the_viewer_or_a_display_view_is_a_usage_error_that_says_which() {
        let not_built = refusal(WindowSupport::decide(false, true)).expect("refused");
        assert_eq!(not_built.status, USAGE);
        assert!(
            not_built.message.contains("built without window support"),
            "{}",
            not_built.message
        );
        assert!(not_built.message.contains("minirt render"), "{}", not_built.message);
        let no_display = refusal(WindowSupport::decide(true, false)).expect("refused");
        assert_eq!(no_display.status, USAGE);
        assert!(no_display.message.contains("needs a display"), "{}", no_display.message);
        assert!(refusal(WindowSupport::decide(true, true)).is_none());
    }
}

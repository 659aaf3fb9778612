//! The window's title, which tools such as `xdotool` and the end-to-end test
//! search for.

use minirt::scene::RenderMode;
use std::time::Duration;

/// The window's title: `minirt - showcase.rt - 12/100 samples - 3.4 s`, or
/// `... - starting` before the first frame, with ` - path mode` after the
/// scene's name in path mode and ` - scene has errors` after a broken
/// reload. It starts with `minirt` and uses ASCII separators only, so
/// `xdotool search --name minirt` and similar tools find it.
pub fn window_title(
    scene_name: &str,
    mode: RenderMode,
    progress: Option<(u32, u32, Duration)>,
    has_errors: bool,
) -> String {
    let mut title = format!("minirt - {scene_name}");
    if mode == RenderMode::Path {
        title.push_str(" - path mode");
    }
    match progress {
        Some((done, total, elapsed)) => {
            title.push_str(&format!(" - {done}/{total} samples - {:.1} s", elapsed.as_secs_f64()));
        }
        None => title.push_str(" - starting"),
    }
    if has_errors {
        title.push_str(" - scene has errors");
    }
    title
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_title_starts_with_minirt_and_is_ascii() {
        let progress = Some((12, 100, Duration::from_millis(3400)));
        assert_eq!(
            window_title("showcase.rt", RenderMode::Classic, progress, false),
            "minirt - showcase.rt - 12/100 samples - 3.4 s"
        );
        assert_eq!(
            window_title("showcase.rt", RenderMode::Classic, None, false),
            "minirt - showcase.rt - starting"
        );
        let broken = window_title("showcase.rt", RenderMode::Classic, progress, true);
        assert_eq!(
            broken,
            "minirt - showcase.rt - 12/100 samples - 3.4 s - scene has errors"
        );
        assert!(broken.is_ascii());
        assert_eq!(
            window_title("cornell.rt", RenderMode::Path, progress, false),
            "minirt - cornell.rt - path mode - 12/100 samples - 3.4 s"
        );
    }
}

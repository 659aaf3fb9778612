//! The render settings a command line asks for: the scene's (`R`, the
//! camera line, `PT`) with `--width`/`--height`, `--samples`, `--bounces`,
//! `--mode` and `--threads` over them (`minirt render` and `minirt view`).

use crate::args::{RenderArgs, TraceArgs};
use minirt::render::RenderSettings;
use minirt::scene::{SizeOverride, MAX_THREADS};

/// `--width` and `--height`: either replaces `R`'s side, one alone keeps `R`'s aspect ratio.
pub fn size_override(args: &RenderArgs) -> SizeOverride {
    SizeOverride {
        width: args.width,
        height: args.height,
    }
}

/// The scene's settings with the command line's overrides.
pub fn settings_for(scene: &minirt::Scene, args: &RenderArgs) -> RenderSettings {
    let mut settings = RenderSettings::from_scene_sized(scene, size_override(args));
    apply_overrides(&mut settings, &args.trace);
    settings
}

/// The samples, bounces, mode and threads flags (shared with `minirt view`).
pub fn apply_overrides(settings: &mut RenderSettings, overrides: &TraceArgs) {
    if let Some(samples) = overrides.samples {
        settings.samples = samples;
    }
    if let Some(bounces) = overrides.bounces {
        settings.bounces = bounces;
    }
    if let Some(mode) = overrides.mode {
        settings.mode = mode.mode();
    }
    if let Some(threads) = overrides.threads {
        if threads > MAX_THREADS {
            eprintln!("warning: --threads {threads} is above {MAX_THREADS}; using {MAX_THREADS}");
        }
        settings.threads = threads.min(MAX_THREADS) as usize;
    }
}

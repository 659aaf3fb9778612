//! Render settings: image size, samples per pixel, bounces, the mode
//! (classic or path) and thread count, taken from the scene (`R`, the camera
//! line, `PT`) and then overridable by the caller (the CLI's flags). A size given on one side
//! only keeps the scene's aspect ratio; the camera's thread count is capped
//! at the CPUs available ([`ThreadChoice`]).

use crate::render::film::Encoding;
use crate::scene::{RenderMode, Scene, SizeOverride, DEFAULT_RESOLUTION, MAX_RESOLUTION};

/// Width used when the scene has no `R` line.
pub const DEFAULT_WIDTH: u32 = DEFAULT_RESOLUTION.width;
/// Height used when the scene has no `R` line.
pub const DEFAULT_HEIGHT: u32 = DEFAULT_RESOLUTION.height;
/// Samples per pixel when the camera line gives none.
pub const DEFAULT_SAMPLES: u32 = 100;
/// Reflection bounces when the camera line gives none.
pub const DEFAULT_BOUNCES: u32 = 3;

/// How to render: every value the pixels depend on besides the scene, plus
/// the thread count (which never changes the pixels).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RenderSettings {
    /// Image width in pixels (≥ 1).
    pub width: u32,
    /// Image height in pixels (≥ 1).
    pub height: u32,
    /// Samples per pixel (≥ 1; 1 means one ray through each pixel center).
    pub samples: u32,
    /// Classic mode: mirror bounces after the camera ray (0 = no
    /// reflections). Path mode: scattering events after the first hit (0 =
    /// direct light only).
    pub bounces: u32,
    /// Classic (Phong, docs/textures.md) or path (docs/format.md, "Path mode").
    pub mode: RenderMode,
    /// Worker threads; 0 is treated as 1 (see [`RenderSettings::worker_threads`]).
    pub threads: usize,
}

impl RenderSettings {
    /// From the scene: `R` or 1200×800; camera samples or 100; bounces or 3;
    /// threads as [`ThreadChoice::for_scene`] says (the camera's, at most the
    /// CPUs available; all CPUs when the camera gives none).
    pub fn from_scene(scene: &Scene) -> RenderSettings {
        RenderSettings::from_scene_sized(scene, SizeOverride::default())
    }

    /// Like [`RenderSettings::from_scene`], at the caller's size: the sides
    /// `size` gives replace the scene's, and a missing side follows the
    /// scene's aspect ratio (see [`sized`]), so the framing never changes.
    /// Load the scene with the same [`SizeOverride`] in its
    /// [`LoadOptions`](crate::scene::LoadOptions), so that an `R` above the
    /// size limit is accepted.
    pub fn from_scene_sized(scene: &Scene, size: SizeOverride) -> RenderSettings {
        let camera = scene.camera();
        let scene_size = match scene.resolution {
            Some(resolution) => (resolution.width, resolution.height),
            None => (DEFAULT_WIDTH, DEFAULT_HEIGHT),
        };
        let (width, height) = sized(scene_size, size);
        RenderSettings {
            width,
            height,
            samples: camera.samples.unwrap_or(DEFAULT_SAMPLES),
            bounces: camera.bounces.unwrap_or(DEFAULT_BOUNCES),
            mode: scene.mode,
            threads: ThreadChoice::for_scene(scene).threads(),
        }
    }

    /// The number of threads to actually start: `threads`, at least 1.
    pub fn worker_threads(&self) -> usize {
        self.threads.max(1)
    }

    /// Samples per pixel actually taken: `samples`, at least 1.
    pub fn samples_per_pixel(&self) -> u32 {
        self.samples.max(1)
    }

    /// How the pictures of this mode become 8-bit values: classic mode's as
    /// they are, path mode's linear radiance sRGB-encoded (docs/format.md,
    /// "Path mode").
    pub fn encoding(&self) -> Encoding {
        match self.mode {
            RenderMode::Classic => Encoding::Linear,
            RenderMode::Path => Encoding::Srgb,
        }
    }
}

/// The picture size for a scene of `scene_size` (width, height) when the
/// caller asks for `size`: both sides given are used as they are; one side
/// given sets the other by the scene's aspect ratio, rounded to the nearest
/// pixel and kept in 1..=[`MAX_RESOLUTION`]; none keeps `scene_size`.
/// A 1200×800 scene at width 480 is 480×320.
pub fn sized(scene_size: (u32, u32), size: SizeOverride) -> (u32, u32) {
    let (scene_width, scene_height) = (scene_size.0.max(1), scene_size.1.max(1));
    match (size.width, size.height) {
        (Some(width), Some(height)) => (width, height),
        (Some(width), None) => (width, follow_aspect(width, scene_height, scene_width)),
        (None, Some(height)) => (follow_aspect(height, scene_width, scene_height), height),
        (None, None) => scene_size,
    }
}

/// `given · numerator / denominator`, rounded to the nearest integer (halves
/// up), in 1..=[`MAX_RESOLUTION`].
fn follow_aspect(given: u32, numerator: u32, denominator: u32) -> u32 {
    let (given, numerator, denominator) = (u64::from(given), u64::from(numerator), u64::from(denominator));
    let rounded = (2 * given * numerator + denominator) / (2 * denominator);
    let max = u64::try_from(MAX_RESOLUTION).unwrap_or(u64::MAX);
    u32::try_from(rounded.clamp(1, max)).unwrap_or(u32::MAX)
}

/// How many threads a scene's render runs, and why: the camera's count is a
/// wish, granted up to the CPUs the machine has (more threads than CPUs only
/// compete for them). A count given by the caller (a command line's
/// `--threads`) is not capped: set [`RenderSettings::threads`] directly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThreadChoice {
    /// The camera's thread count (already at most
    /// [`MAX_THREADS`](crate::scene::MAX_THREADS)), `None` when it gives none.
    pub asked: Option<u32>,
    /// The CPUs this process may use ([`available_cpus`]).
    pub cpus: usize,
}

impl ThreadChoice {
    /// The scene's camera wish on this machine.
    pub fn for_scene(scene: &Scene) -> ThreadChoice {
        ThreadChoice {
            asked: scene.camera().threads,
            cpus: available_cpus(),
        }
    }

    /// The threads to run: the camera's count, at most `cpus`; `cpus` when
    /// the camera gives none. At least 1.
    pub fn threads(&self) -> usize {
        let cpus = self.cpus.max(1);
        self.asked.map_or(cpus, |asked| (asked as usize).clamp(1, cpus))
    }

    /// True when the camera asked for more threads than there are CPUs.
    pub fn is_capped(&self) -> bool {
        self.asked.is_some_and(|asked| asked as usize > self.cpus.max(1))
    }
}

/// The number of CPUs the OS lets this process use (1 if unknown).
pub fn available_cpus() -> usize {
    std::thread::available_parallelism().map_or(1, |count| count.get())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn size(width: Option<u32>, height: Option<u32>) -> SizeOverride {
        SizeOverride { width, height }
    }

    #[test]
    fn one_side_given_keeps_the_aspect_ratio() {
        assert_eq!(sized((1200, 800), size(Some(480), None)), (480, 320));
        assert_eq!(sized((1200, 800), size(None, Some(320))), (480, 320));
        assert_eq!(sized((50000, 50000), size(Some(480), None)), (480, 480));
        // 100 · 800 / 1200 = 66.67 → 67; 101 · 800 / 1200 = 67.33 → 67.
        assert_eq!(sized((1200, 800), size(Some(100), None)), (100, 67));
        assert_eq!(sized((1200, 800), size(Some(101), None)), (101, 67));
        // Halves round up: 3 · 1 / 2 = 1.5 → 2.
        assert_eq!(sized((2, 1), size(Some(3), None)), (3, 2));
    }

    #[test]
    fn a_followed_side_stays_in_range() {
        assert_eq!(sized((16384, 1), size(Some(1), None)), (1, 1));
        assert_eq!(sized((1, 16384), size(Some(2), None)), (2, 16384));
        assert_eq!(sized((1, 16384), size(None, Some(1))), (1, 1));
    }

    #[test]
    fn both_or_neither_side_given() {
        assert_eq!(sized((1200, 800), size(Some(50), Some(70))), (50, 70));
        assert_eq!(sized((1200, 800), size(None, None)), (1200, 800));
    }

    #[test]
    fn the_scene_thread_count_is_capped_at_the_cpus() {
        let choice = |asked, cpus| ThreadChoice { asked, cpus };
        assert_eq!(choice(Some(32), 2).threads(), 2);
        assert!(choice(Some(32), 2).is_capped());
        assert_eq!(choice(Some(2), 8).threads(), 2);
        assert!(!choice(Some(2), 8).is_capped());
        assert_eq!(choice(Some(2), 2).threads(), 2);
        assert!(!choice(Some(2), 2).is_capped());
        assert_eq!(choice(None, 6).threads(), 6);
        assert!(!choice(None, 6).is_capped());
    }
}

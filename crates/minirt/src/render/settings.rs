//! Render settings: image size, samples per pixel, reflection bounces and
//! thread count, taken from the scene (`R` and the camera line) and then
//! overridable by the caller (the CLI's flags).

use crate::scene::Scene;

/// Width used when the scene has no `R` line.
pub const DEFAULT_WIDTH: u32 = 1200;
/// Height used when the scene has no `R` line.
pub const DEFAULT_HEIGHT: u32 = 800;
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
    /// Mirror bounces after the camera ray (0 = no reflections).
    pub bounces: u32,
    /// Worker threads; 0 is treated as 1 (see [`RenderSettings::worker_threads`]).
    pub threads: usize,
}

impl RenderSettings {
    /// From the scene: `R` or 1200×800; camera samples or 100; bounces or 3;
    /// threads or all CPUs.
    pub fn from_scene(scene: &Scene) -> RenderSettings {
        let camera = scene.camera();
        let (width, height) = match scene.resolution {
            Some(resolution) => (resolution.width, resolution.height),
            None => (DEFAULT_WIDTH, DEFAULT_HEIGHT),
        };
        RenderSettings {
            width,
            height,
            samples: camera.samples.unwrap_or(DEFAULT_SAMPLES),
            bounces: camera.bounces.unwrap_or(DEFAULT_BOUNCES),
            threads: camera.threads.map_or_else(available_cpus, |threads| threads as usize),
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
}

/// The number of CPUs the OS lets this process use (1 if unknown).
pub fn available_cpus() -> usize {
    std::thread::available_parallelism().map_or(1, |count| count.get())
}

//! One wasm instance's state and work: the files the page handed over
//! (kept in a [`MemoryLoader`] under the names scenes use), and the scene
//! last loaded, prepared once. A worker loads a scene, then renders blocks
//! of it for ranges of sample indices through the library's kernel; the
//! checker only checks. Every method returns an error message instead of
//! panicking on anything the page sends.

use crate::pixels::rgba_of_sums;
use crate::report::{Report, Summary};
use glam::{DVec3, Vec3};
use minirt::diagnostic::Diagnostics;
use minirt::render::film::Encoding;
use minirt::render::{render_block, RenderJob, TileRect, TraceContext};
use minirt::scene::{Camera, RenderMode};
use minirt::{Diagnostic, DiagnosticKind, LoadOptions, MemoryLoader, PreparedScene, RenderSettings, Scene};
use std::ops::Range;

/// The largest picture the page renders, in pixels (4096 × 4096): the page
/// keeps a running sum of 12 bytes per pixel besides the canvas, so larger
/// pictures would take gigabytes of a browser tab's memory.
pub const MAX_PIXELS: u64 = 4096 * 4096;

/// The name scenes get in messages.
pub const SCENE_NAME: &str = "scene.rt";

/// A loaded scene, ready to render.
struct Loaded {
    prepared: PreparedScene,
    settings: RenderSettings,
    /// The mode the scene asks for (`PT` or not).
    scene_mode: RenderMode,
    camera: Camera,
}

/// The state of one instance.
#[derive(Default)]
pub struct Session {
    assets: MemoryLoader,
    loaded: Option<Loaded>,
    /// The mode the page chose over the scene's (`PT` or not), as
    /// `minirt render --mode` does; `None` renders in the scene's.
    mode: Option<RenderMode>,
}

impl Session {
    /// A session with no files and no scene.
    pub fn new() -> Session {
        Session::default()
    }

    /// Keeps `bytes` as the file `name` (an image, an OBJ model), replacing
    /// one of that name.
    pub fn add_asset(&mut self, name: &str, bytes: Vec<u8>) {
        self.assets.insert(name, bytes);
    }

    /// The names of the files held.
    pub fn asset_names(&self) -> impl Iterator<Item = &str> {
        self.assets.names()
    }

    /// Forgets every file.
    pub fn clear_assets(&mut self) {
        self.assets = MemoryLoader::new();
    }

    /// Parses and resolves `text` with the files held: every error and
    /// warning, and the scene's summary when it has no error. Keeps nothing.
    pub fn check(&self, text: &str) -> Report {
        self.read(text).0
    }

    /// Renders in `mode` from now on (`None`: the mode the scene asks for),
    /// the loaded scene too.
    pub fn set_mode(&mut self, mode: Option<RenderMode>) {
        self.mode = mode;
        if let Some(loaded) = &mut self.loaded {
            loaded.settings.mode = mode.unwrap_or(loaded.scene_mode);
        }
    }

    /// Like [`Session::check`], and on success prepares the scene for
    /// rendering (the previous scene stays when this one has errors).
    pub fn load(&mut self, text: &str) -> Report {
        let (report, read) = self.read(text);
        if let Some((scene, settings)) = read {
            self.loaded = Some(Loaded {
                prepared: PreparedScene::new(&scene),
                settings: RenderSettings {
                    mode: self.mode.unwrap_or(scene.mode),
                    ..settings
                },
                scene_mode: scene.mode,
                camera: scene.camera().clone(),
            });
        }
        report
    }

    /// The report on `text`, and the scene with its settings when it has no error.
    fn read(&self, text: &str) -> (Report, Option<(Scene, RenderSettings)>) {
        let options = LoadOptions {
            loader: &self.assets,
            ..LoadOptions::default()
        };
        let loaded = match Scene::from_str_with(text, SCENE_NAME, options) {
            Ok(loaded) => loaded,
            Err(error) => {
                let report = Report::new(SCENE_NAME, text, &error.diagnostics, error.omitted.total(), None);
                return (report, None);
            }
        };
        let settings = RenderSettings::from_scene(&loaded.scene);
        let mut diagnostics = loaded.warnings;
        let omitted = loaded.omitted_warnings;
        if let Some(too_large) = too_large(text, &settings) {
            diagnostics.push(too_large);
            return (Report::new(SCENE_NAME, text, &diagnostics, omitted, None), None);
        }
        let summary = Summary::new(&settings, loaded.scene.camera());
        let report = Report::new(SCENE_NAME, text, &diagnostics, omitted, Some(summary));
        (report, Some((loaded.scene, settings)))
    }

    /// The loaded scene's picture size, or `None` before a scene loaded.
    pub fn size(&self) -> Option<(u32, u32)> {
        self.loaded.as_ref().map(|l| (l.settings.width, l.settings.height))
    }

    /// How the loaded scene's sums become bytes (its mode's encoding).
    pub fn encoding(&self) -> Result<Encoding, String> {
        let loaded = self.loaded.as_ref().ok_or("no scene is loaded")?;
        Ok(loaded.settings.encoding())
    }

    /// Renders through a camera at `position` looking along `direction`
    /// (any length but zero; the scene's field of view), from now on.
    pub fn set_camera(&mut self, position: [f64; 3], direction: [f64; 3]) -> Result<(), String> {
        let loaded = self.loaded.as_mut().ok_or("no scene is loaded")?;
        let (position, direction) = (DVec3::from_array(position), DVec3::from_array(direction));
        if !position.is_finite() || !direction.is_finite() || direction.length_squared() < 1e-24 {
            return Err(format!(
                "the camera needs a finite position and a non-zero direction, got {position} and {direction}"
            ));
        }
        let camera = Camera {
            position,
            direction: direction.normalize(),
            ..loaded.camera.clone()
        };
        loaded.prepared.set_camera(&camera);
        Ok(())
    }

    /// Adds samples `samples` of every pixel of `rect` to `sums` (one per
    /// pixel of `rect`, row-major), as `minirt render` adds them: sample by
    /// sample in index order. `rect` must lie in the picture and `samples`
    /// within the scene's sample count.
    pub fn render_block(&self, rect: TileRect, samples: Range<u32>, sums: &mut [Vec3]) -> Result<(), String> {
        let loaded = self.loaded.as_ref().ok_or("no scene is loaded")?;
        let settings = &loaded.settings;
        if rect.width == 0 || rect.height == 0 || rect.clipped_to(settings.width, settings.height) != rect {
            return Err(format!(
                "block {}x{} at ({}, {}) is not inside the {}x{} picture",
                rect.width, rect.height, rect.x, rect.y, settings.width, settings.height
            ));
        }
        if samples.start >= samples.end || samples.end > settings.samples_per_pixel() {
            return Err(format!(
                "samples {}..{} are not within the scene's {}",
                samples.start,
                samples.end,
                settings.samples_per_pixel()
            ));
        }
        if sums.len() as u64 != rect.pixel_count() {
            return Err(format!(
                "{} sums for a block of {} pixels",
                sums.len(),
                rect.pixel_count()
            ));
        }
        let job = RenderJob::new(&loaded.prepared, settings);
        let mut context = TraceContext::new();
        render_block(&job, rect, samples, sums, &mut context, None).map_err(|cancelled| cancelled.to_string())
    }

    /// A coarse picture: one pixel, of one sample, per `block × block`
    /// pixels of the scene's (the centers of a picture `block` times
    /// smaller), as RGBA bytes, with its width and height.
    pub fn preview(&self, block: u32) -> Result<(u32, u32, Vec<u8>), String> {
        let loaded = self.loaded.as_ref().ok_or("no scene is loaded")?;
        let block = block.clamp(1, 64);
        let settings = RenderSettings {
            width: loaded.settings.width.div_ceil(block),
            height: loaded.settings.height.div_ceil(block),
            samples: 1,
            ..loaded.settings
        };
        let rect = TileRect::whole(settings.width, settings.height);
        let mut sums = vec![Vec3::ZERO; rect.pixel_count() as usize];
        let job = RenderJob::new(&loaded.prepared, &settings);
        render_block(&job, rect, 0..1, &mut sums, &mut TraceContext::new(), None)
            .map_err(|cancelled| cancelled.to_string())?;
        Ok((
            settings.width,
            settings.height,
            rgba_of_sums(rect.width, rect.height, &sums, 1, settings.encoding()),
        ))
    }
}

/// An error at the `R` line when the picture is larger than the page renders.
fn too_large(text: &str, settings: &RenderSettings) -> Option<Diagnostic> {
    let pixels = u64::from(settings.width) * u64::from(settings.height);
    if pixels <= MAX_PIXELS {
        return None;
    }
    let span = minirt::format::parse(text, &mut Diagnostics::new())
        .resolutions
        .first()
        .map(|resolution| resolution.span);
    Some(
        Diagnostic::error(
            DiagnosticKind::OutOfRange,
            span,
            format!(
                "the browser renders pictures of at most {MAX_PIXELS} pixels (4096x4096); this one is {}x{}",
                settings.width, settings.height
            ),
        )
        .with_help("lower `R` here; `minirt render` renders it at full size"),
    )
}

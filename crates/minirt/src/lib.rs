//! # minirt
//!
//! A fast, exact CPU ray tracer for `.rt` scene files (the 42-school miniRT
//! format with its common extensions). The library never prints and never
//! exits: it returns values and typed errors, and front ends (the `minirt`
//! command, its viewer, the browser build, the Python package) present them.
//!
//! ## The front door
//!
//! A scene goes through four stages, each producing what the next consumes:
//! `text ─parse→ SceneDesc ─resolve→ Scene ─prepare→ PreparedScene ─render→ Film ─encode→ PNG/PPM/EXR`.
//! Front ends need only the items re-exported here:
//!
//! - **load**: [`Scene::from_file`] (images found beside the scene file, then
//!   in the working directory), or [`Scene::from_str_with`] with an
//!   [`AssetLoader`] such as [`MemoryLoader`] (bytes the caller has), or
//!   [`Scene::from_file_with`]; both give a [`LoadedScene`] (the [`Scene`]
//!   and its warnings), or a [`SceneError`] listing every problem as a
//!   [`Diagnostic`] (kind, severity, span with line, column and byte range,
//!   message, help, notes), printable with [`SceneError::render`] or
//!   [`diagnostic::render`].
//! - **settings**: [`RenderSettings::from_scene`] (`R`, the camera's samples,
//!   bounces and threads), then override what the caller wants.
//! - **prepare**: [`PreparedScene::new`] (BVH, f32 shapes), once per scene;
//!   [`PreparedScene::set_camera`] replaces the camera without rebuilding.
//! - **render**: [`render`] (the whole picture over a thread pool),
//!   [`render_region`] (a rectangle of it, the same pixels), or
//!   [`render_bands`] (a region in bands of rows, each handed on when done,
//!   for pictures too big to hold in f32), or [`Accumulator`] (one sample
//!   per pass, for live views); all report to a
//!   [`Progress`] that can cancel. One kernel, [`render_block`], makes every
//!   pixel, so every front end gives the same bytes for the same settings,
//!   whatever the threads or the cut into regions.
//! - **encode**: [`encode`] a [`Film`] as PNG, PPM or EXR ([`ImageFormat`]),
//!   into an [`io::OutputFile`] so that no half-written file is ever seen.
//! - **turntables**: [`orbit::Orbit`] gives the cameras of an orbit about
//!   the vertical through a pivot (by default found from
//!   [`orbit::scene_bounds`], the box of the scene's bounded objects).
//!
//! ```
//! use minirt::{encode, render_region, ImageFormat, LoadOptions, MemoryLoader, NoProgress};
//! use minirt::{PreparedScene, RenderSettings, Scene, TileRect};
//!
//! let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 60 1\nL -3,3,-3 0.8\nsp 0,0,0 2 255,0,0 m t\n\
//!             M m 255,255,255 0\nTC t 255,0,0 255,255,0 0.5\n";
//! let assets = MemoryLoader::new(); // this scene names no image files
//! let options = LoadOptions { loader: &assets, ..LoadOptions::default() };
//! let loaded = Scene::from_str_with(text, "ball.rt", options)?;
//! assert!(loaded.warnings.is_empty());
//! let scene = loaded.scene;
//!
//! let settings = RenderSettings { width: 64, height: 48, ..RenderSettings::from_scene(&scene) };
//! let prepared = PreparedScene::new(&scene);
//! let (whole, stats) = minirt::render(&prepared, &settings, &NoProgress)?;
//! assert_eq!(stats.camera_rays, 64 * 48);
//!
//! // A region of the picture has exactly the whole picture's pixels.
//! let rect = TileRect { x: 20, y: 10, width: 24, height: 20 };
//! let (part, _) = render_region(&prepared, &settings, rect, &NoProgress)?;
//! assert_eq!(part.pixel(3, 4), whole.pixel(23, 14));
//!
//! let mut png = Vec::new();
//! encode(&whole, ImageFormat::Png, &mut png)?;
//! assert_eq!(&png[1..4], b"PNG");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Cargo features: `parallel` (rendering on a rayon thread pool), `exr`
//! (OpenEXR output) and `output-files` ([`io::OutputFile`]: a file written
//! whole or not at all, through a temporary file renamed into place), all
//! on by default. Without them the library renders on the calling thread
//! (the same pixels) and builds for `wasm32-unknown-unknown`.
//!
//! The modules below the front door (`format`, `scene`, `geometry`,
//! `render`, `io`) stay public for tools and tests that work at one stage
//! (the browser's live error markers use [`format::parse`] alone; ray-casting
//! benchmarks use [`geometry::Accelerator`]).

pub(crate) mod chunks;
pub mod diagnostic;
pub mod extent;
pub mod format;
pub mod geometry;
pub mod io;
pub mod maths;
pub mod mesh;
pub mod orbit;
pub mod render;
pub mod scene;
pub(crate) mod threads;

pub use diagnostic::RenderOptions;
pub use diagnostic::{Diagnostic, DiagnosticKind, Note, SceneError, Severity, Span};
pub use io::{encode, ImageFormat};
pub use render::{
    render, render_bands, render_block, render_region, Accumulator, Cancelled, Film, NoProgress, PreparedScene,
    Progress, RenderJob, RenderSettings, RenderStats, TileRect, TraceContext,
};
pub use scene::{
    AssetLoader, Camera, FileLoader, LoadOptions, LoadedScene, MemoryLoader, NoAssets, Scene, SizeOverride,
};

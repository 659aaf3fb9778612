//! The prepare and render stages: `Scene` → [`PreparedScene`] → [`Film`].
//!
//! [`PreparedScene::new`] builds the accelerator and the per-object shading
//! parameters once. Every picture comes from one kernel,
//! [`kernel::render_block`]; [`render`] / [`render_region`] (tiles over a
//! thread pool) and [`Accumulator`] (one sample per pass, for the viewer)
//! schedule its blocks. Each pixel is a pure function of (scene, settings,
//! x, y, sample).

pub mod bands;
pub mod camera;
pub mod context;
pub mod film;
pub mod kernel;
pub mod light;
mod light_lanes;
pub mod material;
pub mod path;
pub mod prepared;
pub mod progress;
pub mod progressive;
pub mod sampler;
pub mod settings;
pub mod shade;
pub(crate) mod shade_packet;
pub mod stats;
pub mod texturing;
pub mod tiles;

pub use bands::render_bands;
pub use context::TraceContext;
pub use film::Film;
pub use kernel::{render_block, RenderJob, TileRect};
pub use prepared::PreparedScene;
pub use progress::{Cancelled, NoProgress, Progress};
pub use progressive::Accumulator;
pub use settings::RenderSettings;
pub use stats::RenderStats;
pub use tiles::{render, render_region};

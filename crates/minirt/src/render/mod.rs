//! The prepare and render stages: `Scene` → [`PreparedScene`] → [`Film`].
//!
//! [`PreparedScene::new`] builds the accelerator and the per-object shading
//! parameters once; [`render`] cuts the image into tiles rendered over a
//! thread pool; each pixel is a pure function of (scene, settings, x, y).

pub mod camera;
pub mod film;
pub mod prepared;
pub mod progress;
pub mod progressive;
pub mod sampler;
pub mod settings;
pub mod shade;
pub mod shade_packet;
pub mod texturing;
pub mod tiles;

pub use film::Film;
pub use prepared::PreparedScene;
pub use progress::{Cancelled, NoProgress, Progress};
pub use progressive::{render_sample, Accumulator};
pub use settings::RenderSettings;
pub use tiles::{render, render_rect, RenderStats, TileRect};

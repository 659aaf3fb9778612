//! The render kernel: the one function every picture comes from.
//!
//! [`render_block`] renders a rectangle of the full image for a range of
//! sample indices, adding each sample's linear color to the rectangle's
//! running sums in index order. In classic mode pixels go in 2×2 blocks
//! whose camera rays, for each sample index, are cast as one four-ray packet
//! through the BVH; their shadow rays towards each light and the mirror
//! rays of their reflective lanes are packets too (`shade_packet`). A packet answers each ray
//! exactly as a single ray would, so a pixel's color is a pure function of
//! (scene, settings, x, y, sample index) and the sums do not depend on how
//! the image was cut into rectangles, on the sample ranges, or on threads.
//!
//! Two integrators share it, chosen by the settings' mode: classic (the
//! packets above, docs/format.md "Lighting") and path (`path::integrator`, pixel by
//! pixel and sample by sample, docs/format.md ("Path mode")); both add each pixel's
//! samples in index order, so every scheduler gives the same bytes in
//! both modes.
//!
//! Schedulers over it: tiles over a thread pool (`tiles`), one sample index
//! per pass over the whole image (`progressive`, the viewer), regions (a
//! cluster task), blocks per Web Worker (the browser).

use crate::geometry::lane_mask;
use crate::render::camera::camera_ray;
use crate::render::context::TraceContext;
use crate::render::path;
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::sampler::SamplePattern;
use crate::render::settings::RenderSettings;
use crate::render::shade_packet::shade_packet;
use crate::scene::RenderMode;
use glam::Vec3;
use std::ops::Range;

/// A rectangle of pixels: columns `x..x + width`, rows `y..y + height`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct TileRect {
    /// First column.
    pub x: u32,
    /// First row (row 0 at the top).
    pub y: u32,
    /// Number of columns.
    pub width: u32,
    /// Number of rows.
    pub height: u32,
}

impl TileRect {
    /// The whole `width × height` image.
    pub fn whole(width: u32, height: u32) -> TileRect {
        TileRect {
            x: 0,
            y: 0,
            width,
            height,
        }
    }

    /// The number of pixels in the rectangle.
    pub fn pixel_count(&self) -> u64 {
        self.width as u64 * self.height as u64
    }

    /// This rectangle cut to the `width × height` image (empty when outside it).
    pub fn clipped_to(&self, width: u32, height: u32) -> TileRect {
        let x = self.x.min(width);
        let y = self.y.min(height);
        TileRect {
            x,
            y,
            width: self.width.min(width - x),
            height: self.height.min(height - y),
        }
    }
}

/// What every block of one picture shares: the prepared scene, the
/// settings, and their sample pattern (worked out once).
#[derive(Debug, Clone, Copy)]
pub struct RenderJob<'a> {
    /// The scene.
    pub prepared: &'a PreparedScene,
    /// The picture's size, samples and bounces.
    pub settings: &'a RenderSettings,
    /// `settings`' sample pattern.
    pub pattern: SamplePattern,
}

impl<'a> RenderJob<'a> {
    /// The job of rendering `prepared` with `settings`.
    pub fn new(prepared: &'a PreparedScene, settings: &'a RenderSettings) -> RenderJob<'a> {
        RenderJob {
            prepared,
            settings,
            pattern: SamplePattern::new(settings.samples_per_pixel()),
        }
    }
}

/// Adds to `sums` (row-major, `rect.width × rect.height`, one entry per
/// pixel of `rect`) the colors of sample indices `samples` of every pixel of
/// `rect`, a rectangle inside the job's `settings.width × settings.height`
/// image; each pixel's samples are added in index order. Rays are counted in
/// `context.stats`, camera rays included.
///
/// `Err(Cancelled)` when `progress` asked to stop (polled before each row of
/// blocks); `sums` then hold a part of the work and must be thrown away.
pub fn render_block(
    job: &RenderJob<'_>,
    rect: TileRect,
    samples: Range<u32>,
    sums: &mut [Vec3],
    context: &mut TraceContext,
    progress: Option<&dyn Progress>,
) -> Result<(), Cancelled> {
    let RenderJob {
        prepared,
        settings,
        pattern,
    } = job;
    debug_assert_eq!(sums.len() as u64, rect.pixel_count());
    if settings.mode == RenderMode::Path {
        for y in 0..rect.height {
            if progress.is_some_and(|progress| progress.is_cancelled()) {
                return Err(Cancelled);
            }
            for x in 0..rect.width {
                let sum = &mut sums[(y * rect.width + x) as usize];
                for index in samples.clone() {
                    *sum += path::integrator::pixel_sample(prepared, settings, rect.x + x, rect.y + y, index, context);
                    context.stats.camera_rays += 1;
                }
            }
        }
        return Ok(());
    }
    for top in (0..rect.height).step_by(2) {
        if progress.is_some_and(|progress| progress.is_cancelled()) {
            return Err(Cancelled);
        }
        for left in (0..rect.width).step_by(2) {
            // The block's pixels in the rectangle, lane by lane; lanes past
            // its edge repeat the first pixel and are not cast.
            let block = [(left, top), (left + 1, top), (left, top + 1), (left + 1, top + 1)];
            let inside = block.map(|(x, y)| x < rect.width && y < rect.height);
            let cast = lane_mask(inside);
            let block = std::array::from_fn::<_, 4, _>(|lane| if inside[lane] { block[lane] } else { (left, top) });
            for index in samples.clone() {
                let rays =
                    block.map(|(x, y)| camera_ray(&prepared.camera, settings, pattern, rect.x + x, rect.y + y, index));
                let hits = prepared.accelerator.nearest_packet(&rays, cast, f32::INFINITY);
                let colors = shade_packet(prepared, &rays, hits, cast, settings.bounces, context);
                for (lane, ((x, y), color)) in block.iter().zip(colors).enumerate() {
                    if cast & (1 << lane) != 0 {
                        context.stats.camera_rays += 1;
                        sums[(y * rect.width + x) as usize] += color;
                    }
                }
            }
        }
    }
    Ok(())
}

//! The render loop: the image is cut into 32×32 tiles in row-major order,
//! tiles are handed out dynamically to a rayon thread pool of
//! `settings.threads` threads, and every pixel is a pure function of
//! (scene, settings, x, y) — so the image is bit-identical for any thread
//! count and any tile order. Inside a tile, pixels go in 2×2 blocks whose
//! rays are cast as packets. Cancellation is polled before each tile and
//! before each row of blocks inside a tile; progress is reported after each
//! tile.

use crate::geometry::lane_mask;
use crate::render::film::Film;
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::progressive::camera_ray;
use crate::render::sampler::SamplePattern;
use crate::render::settings::RenderSettings;
use crate::render::shade_packet::shade_packet;
use glam::Vec3;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, PoisonError};

/// Edge length of the square tiles the image is cut into.
pub const TILE_SIZE: u32 = 32;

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
    /// The number of pixels in the rectangle.
    pub fn pixel_count(&self) -> u64 {
        self.width as u64 * self.height as u64
    }
}

/// Rays cast during a render, summed per tile and then in tile order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RenderStats {
    /// Primary rays (pixels × samples).
    pub camera_rays: u64,
    /// Shadow rays towards lights.
    pub shadow_rays: u64,
    /// Mirror rays.
    pub reflection_rays: u64,
}

impl RenderStats {
    /// Adds `other`'s counts to these.
    pub fn add(&mut self, other: &RenderStats) {
        self.camera_rays += other.camera_rays;
        self.shadow_rays += other.shadow_rays;
        self.reflection_rays += other.reflection_rays;
    }

    /// All rays cast.
    pub fn total_rays(&self) -> u64 {
        self.camera_rays + self.shadow_rays + self.reflection_rays
    }
}

/// The tiles covering a `width × height` image, row-major, each at most
/// [`TILE_SIZE`] square (edge tiles are cut to the image).
pub fn tiles(width: u32, height: u32) -> Vec<TileRect> {
    let mut tiles = Vec::new();
    for y in (0..height).step_by(TILE_SIZE as usize) {
        for x in (0..width).step_by(TILE_SIZE as usize) {
            tiles.push(TileRect {
                x,
                y,
                width: TILE_SIZE.min(width - x),
                height: TILE_SIZE.min(height - y),
            });
        }
    }
    tiles
}

/// Renders the whole image with `settings.threads` threads, reporting to
/// `progress` after each tile; `Err(Cancelled)` when `progress` asked to stop.
pub fn render(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    progress: &dyn Progress,
) -> Result<(Film, RenderStats), Cancelled> {
    let tiles = tiles(settings.width, settings.height);
    let total_pixels = settings.width as u64 * settings.height as u64;
    let done_pixels = AtomicU64::new(0);
    // Each finished tile is pasted straight into the film (one short lock per
    // tile), so memory stays at one film whatever the image size.
    let film = Mutex::new(Film::new(settings.width, settings.height));
    let render_tile = |rect: &TileRect| -> Option<RenderStats> {
        if progress.is_cancelled() {
            return None;
        }
        let (pixels, stats) = render_tile_pixels(prepared, settings, *rect, Some(progress))?;
        paste(&mut film.lock().unwrap_or_else(PoisonError::into_inner), rect, &pixels);
        let done = done_pixels.fetch_add(rect.pixel_count(), Ordering::Relaxed) + rect.pixel_count();
        progress.advance(done, total_pixels);
        Some(stats)
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.worker_threads())
        .build();
    let tile_stats: Vec<Option<RenderStats>> = match pool {
        Ok(pool) => pool.install(|| tiles.par_iter().with_max_len(1).map(render_tile).collect()),
        // No threads could be started: render on the calling thread (same pixels).
        Err(_) => tiles.iter().map(render_tile).collect(),
    };

    // Summed in tile order (integers, so any order would give the same totals).
    let mut stats = RenderStats::default();
    for tile in tile_stats {
        stats.add(&tile.ok_or(Cancelled)?);
    }
    Ok((film.into_inner().unwrap_or_else(PoisonError::into_inner), stats))
}

/// Renders only `rect` (clipped to the image) on the calling thread; its
/// pixels are identical to the same pixels of [`render`]'s film.
pub fn render_rect(prepared: &PreparedScene, settings: &RenderSettings, rect: TileRect) -> Film {
    let x = rect.x.min(settings.width);
    let y = rect.y.min(settings.height);
    let clipped = TileRect {
        x,
        y,
        width: rect.width.min(settings.width - x),
        height: rect.height.min(settings.height - y),
    };
    let pixels = render_tile_pixels(prepared, settings, clipped, None).map_or_else(Vec::new, |(pixels, _)| pixels);
    Film {
        width: clipped.width,
        height: clipped.height,
        pixels,
    }
}

/// The pixels of `rect`, row-major, and the rays they cost; `None` if
/// `progress` cancelled the render between two rows of blocks.
///
/// Pixels go in 2×2 blocks: each sample index is cast for the block's
/// pixels as one ray packet, whose answers are those of single rays. A
/// pixel's color is the equal-weight mean of its samples, summed in index
/// order — the order of the viewer's `progressive::Accumulator` too, so the
/// bits agree once it is complete.
fn render_tile_pixels(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    rect: TileRect,
    progress: Option<&dyn Progress>,
) -> Option<(Vec<Vec3>, RenderStats)> {
    let mut stats = RenderStats::default();
    let mut sums = vec![Vec3::ZERO; rect.pixel_count() as usize];
    let samples = settings.samples_per_pixel();
    let pattern = SamplePattern::new(samples);
    for top in (0..rect.height).step_by(2) {
        if progress.is_some_and(|progress| progress.is_cancelled()) {
            return None;
        }
        for left in (0..rect.width).step_by(2) {
            // The block's pixels in the tile, lane by lane; lanes past the
            // tile's edge repeat the first pixel and are not cast.
            let block = [(left, top), (left + 1, top), (left, top + 1), (left + 1, top + 1)];
            let inside = block.map(|(x, y)| x < rect.width && y < rect.height);
            let cast = lane_mask(inside);
            let block = std::array::from_fn::<_, 4, _>(|lane| if inside[lane] { block[lane] } else { (left, top) });
            for index in 0..samples {
                let rays = block.map(|(x, y)| camera_ray(prepared, settings, &pattern, rect.x + x, rect.y + y, index));
                let hits = prepared.accelerator.nearest_packet(&rays, cast, f32::INFINITY);
                let colors = shade_packet(prepared, &rays, hits, cast, settings.bounces, &mut stats);
                for (lane, ((x, y), color)) in block.iter().zip(colors).enumerate() {
                    if cast & (1 << lane) != 0 {
                        stats.camera_rays += 1;
                        sums[(y * rect.width + x) as usize] += color;
                    }
                }
            }
        }
    }
    let pixels = sums.into_iter().map(|sum| sum / samples as f32).collect();
    Some((pixels, stats))
}

/// Copies a tile's row-major `pixels` into `film` at `rect`.
fn paste(film: &mut Film, rect: &TileRect, pixels: &[Vec3]) {
    let film_width = film.width as usize;
    for (row, line) in pixels.chunks(rect.width.max(1) as usize).enumerate() {
        let start = (rect.y as usize + row) * film_width + rect.x as usize;
        film.pixels[start..start + line.len()].copy_from_slice(line);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_the_image_once() {
        for (width, height) in [(1, 1), (32, 32), (33, 31), (100, 70)] {
            let mut covered = vec![0u8; (width * height) as usize];
            for tile in tiles(width, height) {
                assert!(tile.width >= 1 && tile.width <= TILE_SIZE && tile.height <= TILE_SIZE);
                for y in tile.y..tile.y + tile.height {
                    for x in tile.x..tile.x + tile.width {
                        covered[(y * width + x) as usize] += 1;
                    }
                }
            }
            assert!(covered.iter().all(|&count| count == 1));
        }
        assert_eq!(tiles(65, 10).len(), 3);
    }

    #[test]
    fn stats_add_up() {
        let mut stats = RenderStats {
            camera_rays: 1,
            shadow_rays: 2,
            reflection_rays: 3,
        };
        stats.add(&stats.clone());
        assert_eq!(stats.total_rays(), 12);
    }
}

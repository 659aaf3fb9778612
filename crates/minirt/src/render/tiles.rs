//! Batch rendering, a scheduler over the kernel: the image (or a region of
//! it) is cut into 32×32 tiles in row-major order, tiles are handed out
//! dynamically to `settings.threads` threads, and each tile is one
//! [`render_block`] call over all its samples. Every pixel is a pure
//! function of (scene, settings, x, y), so the picture is bit-identical for
//! any thread count, tile order or region. Cancellation is polled before
//! each tile and inside it; progress is reported after each tile.

use crate::render::context::TraceContext;
use crate::render::film::Film;
use crate::render::kernel::{render_block, RenderJob, TileRect};
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::settings::RenderSettings;
use crate::render::stats::RenderStats;
use crate::threads::{map_blocks, Pool, Threads};
use glam::Vec3;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, PoisonError};

/// Edge length of the square tiles a picture is cut into.
pub const TILE_SIZE: u32 = 32;

/// The tiles covering `region`, row-major, each at most [`TILE_SIZE`]
/// square (edge tiles are cut to the region).
pub fn tiles(region: TileRect) -> Vec<TileRect> {
    let mut tiles = Vec::new();
    for y in (0..region.height).step_by(TILE_SIZE as usize) {
        for x in (0..region.width).step_by(TILE_SIZE as usize) {
            tiles.push(TileRect {
                x: region.x + x,
                y: region.y + y,
                width: TILE_SIZE.min(region.width - x),
                height: TILE_SIZE.min(region.height - y),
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
    render_region(
        prepared,
        settings,
        TileRect::whole(settings.width, settings.height),
        progress,
    )
}

/// Renders `region` of the `settings.width × settings.height` image (cut to
/// the image) with `settings.threads` threads: a film of the region's size
/// whose pixels are exactly those of the same pixels of [`render`]'s film.
pub fn render_region(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    region: TileRect,
    progress: &dyn Progress,
) -> Result<(Film, RenderStats), Cancelled> {
    render_region_on(
        Threads::Pool(&Pool::new(settings.worker_threads())),
        prepared,
        settings,
        region,
        progress,
    )
}

/// [`render_region`] on `threads`.
pub(crate) fn render_region_on(
    threads: Threads<'_>,
    prepared: &PreparedScene,
    settings: &RenderSettings,
    region: TileRect,
    progress: &dyn Progress,
) -> Result<(Film, RenderStats), Cancelled> {
    let region = region.clipped_to(settings.width, settings.height);
    let tiles = tiles(region);
    let samples = settings.samples_per_pixel();
    let job = RenderJob::new(prepared, settings);
    let total_pixels = region.pixel_count();
    let done_pixels = AtomicU64::new(0);
    // Each finished tile is pasted straight into the film (one short lock per
    // tile), so memory stays at one film whatever the image size.
    let film = Mutex::new(Film::new(region.width, region.height).encoded(settings.encoding()));
    let render_tile = |context: &mut TraceContext, rect: &TileRect| -> Option<RenderStats> {
        if progress.is_cancelled() {
            return None;
        }
        let mut sums = vec![Vec3::ZERO; rect.pixel_count() as usize];
        render_block(&job, *rect, 0..samples, &mut sums, context, Some(progress)).ok()?;
        let tile = Film::from_sums(rect.width, rect.height, &sums, samples);
        paste(
            &mut film.lock().unwrap_or_else(PoisonError::into_inner),
            region,
            rect,
            &tile.pixels,
        );
        let done = done_pixels.fetch_add(rect.pixel_count(), Ordering::Relaxed) + rect.pixel_count();
        progress.advance(done, total_pixels);
        Some(context.take_stats())
    };
    let tile_stats = map_blocks(threads, &tiles, TraceContext::new, render_tile);
    // Summed in tile order (integers, so any order would give the same totals).
    let mut stats = RenderStats::default();
    for tile in tile_stats {
        stats.add(&tile.ok_or(Cancelled)?);
    }
    Ok((film.into_inner().unwrap_or_else(PoisonError::into_inner), stats))
}

/// Copies a tile's row-major `pixels` into `film`, which holds `region`.
fn paste(film: &mut Film, region: TileRect, rect: &TileRect, pixels: &[Vec3]) {
    let film_width = film.width as usize;
    let (left, top) = ((rect.x - region.x) as usize, (rect.y - region.y) as usize);
    for (row, line) in pixels.chunks(rect.width.max(1) as usize).enumerate() {
        let start = (top + row) * film_width + left;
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
            for tile in tiles(TileRect::whole(width, height)) {
                assert!(tile.width >= 1 && tile.width <= TILE_SIZE && tile.height <= TILE_SIZE);
                for y in tile.y..tile.y + tile.height {
                    for x in tile.x..tile.x + tile.width {
                        covered[(y * width + x) as usize] += 1;
                    }
                }
            }
            assert!(covered.iter().all(|&count| count == 1));
        }
        assert_eq!(tiles(TileRect::whole(65, 10)).len(), 3);
        let region = TileRect {
            x: 10,
            y: 5,
            width: 40,
            height: 3,
        };
        let cut = tiles(region);
        assert_eq!(cut.len(), 2);
        assert_eq!((cut[1].x, cut[1].y, cut[1].width, cut[1].height), (42, 5, 8, 3));
    }
}

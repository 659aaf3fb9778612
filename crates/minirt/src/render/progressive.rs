//! Progressive rendering: the image built one sample index at a time, for the
//! live viewer. Every pixel's color is the sum of its samples 0, 1, 2, … in
//! index order, divided by their count — exactly the accumulation order of
//! [`crate::render::render`], so once all `settings.samples`
//! passes are in, [`Accumulator::film`] is bit-identical to [`crate::render::render`].

use crate::geometry::Ray;
use crate::render::film::Film;
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::sampler::SamplePattern;
use crate::render::settings::RenderSettings;
use crate::render::shade::trace;
use crate::render::tiles::RenderStats;
use glam::Vec3;
use rayon::prelude::*;

/// The color of sample `index` (0-based, below `settings.samples_per_pixel()`)
/// of pixel (`x`, `y`), before averaging.
pub fn render_sample(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
    index: u32,
    stats: &mut RenderStats,
) -> Vec3 {
    let pattern = SamplePattern::new(settings.samples_per_pixel());
    sample_with(prepared, settings, &pattern, (x, y), index, stats)
}

/// [`render_sample`] with `settings`' sample pattern worked out beforehand.
fn sample_with(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    pattern: &SamplePattern,
    (x, y): (u32, u32),
    index: u32,
    stats: &mut RenderStats,
) -> Vec3 {
    stats.camera_rays += 1;
    let ray = camera_ray(prepared, settings, pattern, x, y, index);
    trace(prepared, &ray, settings.bounces, stats)
}

/// The camera ray of sample `index` of pixel (`x`, `y`); `pattern` is
/// `settings`' (`SamplePattern::new(settings.samples_per_pixel())`).
#[inline]
pub fn camera_ray(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    pattern: &SamplePattern,
    x: u32,
    y: u32,
    index: u32,
) -> Ray {
    let (offset_x, offset_y) = pattern.offset(x, y, index);
    prepared.camera.ray(
        x as f32 + offset_x,
        y as f32 + offset_y,
        settings.width,
        settings.height,
    )
}

/// Running per-pixel sums of the first `samples_done` samples of an image.
#[derive(Debug, Clone, PartialEq)]
pub struct Accumulator {
    width: u32,
    height: u32,
    sums: Vec<Vec3>,
    samples_done: u32,
}

impl Accumulator {
    /// An empty accumulator (no sample taken) for a `width × height` image.
    pub fn new(width: u32, height: u32) -> Accumulator {
        Accumulator {
            width,
            height,
            sums: vec![Vec3::ZERO; width as usize * height as usize],
            samples_done: 0,
        }
    }

    /// How many samples every pixel holds.
    pub fn samples_done(&self) -> u32 {
        self.samples_done
    }

    /// True when every sample of `settings` is in.
    pub fn is_complete(&self, settings: &RenderSettings) -> bool {
        self.samples_done >= settings.samples_per_pixel()
    }

    /// Adds the next sample index to every pixel, rows in parallel on the
    /// current rayon pool. `Err(Cancelled)` (and nothing changed) when
    /// `progress` asked to stop; `Ok` with no work when already complete.
    /// `settings` must have this accumulator's width and height.
    pub fn add_pass(
        &mut self,
        prepared: &PreparedScene,
        settings: &RenderSettings,
        progress: &dyn Progress,
    ) -> Result<RenderStats, Cancelled> {
        if self.is_complete(settings) {
            return Ok(RenderStats::default());
        }
        let index = self.samples_done;
        let width = self.width.max(1) as usize;
        let pattern = SamplePattern::new(settings.samples_per_pixel());
        let rows: Vec<Option<(Vec<Vec3>, RenderStats)>> = (0..self.height)
            .into_par_iter()
            .map(|y| {
                if progress.is_cancelled() {
                    return None;
                }
                let mut stats = RenderStats::default();
                let row = (0..self.width)
                    .map(|x| sample_with(prepared, settings, &pattern, (x, y), index, &mut stats))
                    .collect();
                Some((row, stats))
            })
            .collect();
        let mut stats = RenderStats::default();
        let mut finished = Vec::with_capacity(rows.len());
        for row in rows {
            let (pixels, row_stats) = row.ok_or(Cancelled)?;
            stats.add(&row_stats);
            finished.push(pixels);
        }
        for (sums, samples) in self.sums.chunks_mut(width).zip(finished) {
            for (sum, sample) in sums.iter_mut().zip(samples) {
                *sum += sample;
            }
        }
        self.samples_done += 1;
        Ok(stats)
    }

    /// The picture so far: each pixel's sum divided by `samples_done`
    /// (black before the first pass).
    pub fn film(&self) -> Film {
        let count = self.samples_done.max(1) as f32;
        Film {
            width: self.width,
            height: self.height,
            pixels: self.sums.iter().map(|sum| *sum / count).collect(),
        }
    }
}

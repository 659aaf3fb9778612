//! Progressive rendering, a scheduler over the kernel for the live viewer
//! (and the browser): the image built one sample index at a time. Each pass
//! adds sample index k of every pixel to its running sum through
//! [`render_block`], tile by tile; every pixel's sum is thus its samples 0,
//! 1, 2, … added in index order from zero — exactly what one batch
//! [`render`](crate::render::render) call does — so once all
//! `settings.samples` passes are in, [`Accumulator::film`] is bit-identical
//! to the batch picture.

use crate::render::context::TraceContext;
use crate::render::film::{Encoding, Film};
use crate::render::kernel::{render_block, RenderJob, TileRect};
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::settings::RenderSettings;
use crate::render::stats::RenderStats;
use crate::render::tiles::tiles;
use crate::threads::{map_blocks, Threads};
use glam::Vec3;

/// Running per-pixel sums of the first `samples_done` samples of an image.
#[derive(Debug, Clone, PartialEq)]
pub struct Accumulator {
    width: u32,
    height: u32,
    sums: Vec<Vec3>,
    samples_done: u32,
    /// The encoding of the settings of the passes (the film's).
    encoding: Encoding,
}

impl Accumulator {
    /// An empty accumulator (no sample taken) for a `width × height` image.
    pub fn new(width: u32, height: u32) -> Accumulator {
        Accumulator {
            width,
            height,
            sums: vec![Vec3::ZERO; width as usize * height as usize],
            samples_done: 0,
            encoding: Encoding::Linear,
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

    /// Adds the next sample index to every pixel, tiles in parallel on the
    /// current rayon pool (with the `parallel` feature). `Err(Cancelled)`
    /// (and nothing changed) when `progress` asked to stop; `Ok` with no work
    /// when already complete. `settings` must have this accumulator's width
    /// and height.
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
        let job = RenderJob::new(prepared, settings);
        let tiles = tiles(TileRect::whole(self.width, self.height));
        let passes = map_blocks(Threads::Current, &tiles, TraceContext::new, |context, rect| {
            if progress.is_cancelled() {
                return None;
            }
            let mut samples = vec![Vec3::ZERO; rect.pixel_count() as usize];
            render_block(&job, *rect, index..index + 1, &mut samples, context, Some(progress)).ok()?;
            Some((samples, context.take_stats()))
        });
        let mut stats = RenderStats::default();
        let mut finished = Vec::with_capacity(passes.len());
        for pass in passes {
            let (samples, pass_stats) = pass.ok_or(Cancelled)?;
            stats.add(&pass_stats);
            finished.push(samples);
        }
        let width = self.width as usize;
        for (rect, samples) in tiles.iter().zip(finished) {
            for (row, line) in samples.chunks(rect.width.max(1) as usize).enumerate() {
                let start = (rect.y as usize + row) * width + rect.x as usize;
                // 0 + sample is the sample itself, so each sum grows exactly
                // as a batch render's does: sample by sample in index order.
                for (sum, sample) in self.sums[start..start + line.len()].iter_mut().zip(line) {
                    *sum += *sample;
                }
            }
        }
        self.samples_done += 1;
        self.encoding = settings.encoding();
        Ok(stats)
    }

    /// The picture so far: each pixel's sum divided by `samples_done`
    /// (black before the first pass), encoded as the passes' settings say.
    pub fn film(&self) -> Film {
        Film::from_sums(self.width, self.height, &self.sums, self.samples_done).encoded(self.encoding)
    }
}

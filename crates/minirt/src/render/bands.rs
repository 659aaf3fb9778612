//! Rendering in bands, a scheduler over the region renderer for pictures
//! that must not be held whole in f32: a rectangle of the image is rendered
//! in bands of whole rows from the top (about [`BAND_PIXELS`] pixels each,
//! whole rows of tiles), on one pool of `settings.threads` threads started
//! once for all the bands, and each
//! band's film is handed on as soon as it is done. The pixels are the whole
//! render's (each band is a `render_region`). `minirt render` streams its
//! PNG/PPM rows this way; the Python package fills its array this way.

use crate::render::film::Film;
use crate::render::kernel::TileRect;
use crate::render::prepared::PreparedScene;
use crate::render::progress::{Cancelled, Progress};
use crate::render::settings::RenderSettings;
use crate::render::stats::RenderStats;
use crate::render::tiles::{render_region_on, TILE_SIZE};
use crate::threads::{Pool, Threads};

/// Pixels per band, about: 3 MB of f32 film, and enough 32×32 tiles for
/// every thread (a band is at least one row of tiles).
pub const BAND_PIXELS: u32 = 262_144;

/// Renders `region` of the image (cut to it) band by band from the top,
/// calling `band(film, first_row)` with each band's film and its first row
/// within `region`. `progress` sees the pixels done over the whole region.
/// Stops at the first error `band` returns, or with `Cancelled` (converted
/// into `E`) when `progress` asks.
///
/// With the `parallel` feature the next band renders while `band` handles
/// the last one (on the calling thread: `band` need not be `Send`), so
/// quantising and encoding a band costs no render time; at most three
/// bands are alive at once.
pub fn render_bands<E: From<Cancelled>>(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    region: TileRect,
    progress: &dyn Progress,
    mut band: impl FnMut(&Film, u32) -> Result<(), E>,
) -> Result<RenderStats, E> {
    let region = region.clipped_to(settings.width, settings.height);
    let rows = (BAND_PIXELS / region.width.max(1)).max(1).div_ceil(TILE_SIZE) * TILE_SIZE;
    let bands: Vec<TileRect> = (0..region.height)
        .step_by(rows as usize)
        .map(|top| TileRect {
            y: region.y + top,
            height: rows.min(region.height - top),
            ..region
        })
        .collect();
    let pool = Pool::new(settings.worker_threads());
    let render_band = |rect: TileRect| {
        let offset = OffsetProgress {
            inner: progress,
            before: u64::from(region.width) * u64::from(rect.y - region.y),
            total: region.pixel_count(),
        };
        render_region_on(Threads::Pool(&pool), prepared, settings, rect, &offset)
    };
    let mut stats = RenderStats::default();
    let mut hand_on = |rect: TileRect, rendered: Result<(Film, RenderStats), Cancelled>| {
        let (film, band_stats) = rendered?;
        stats.add(&band_stats);
        band(&film, rect.y - region.y)
    };
    #[cfg(feature = "parallel")]
    if bands.len() > 1 {
        std::thread::scope(|scope| {
            // One band waits in the channel while the next one renders.
            let (finished, arrived) = std::sync::mpsc::sync_channel(1);
            scope.spawn(move || {
                for rect in bands {
                    let rendered = render_band(rect);
                    let stop = rendered.is_err();
                    if finished.send((rect, rendered)).is_err() || stop {
                        break;
                    }
                }
            });
            // Returning early drops `arrived`: the render thread stops after its band.
            arrived
                .into_iter()
                .try_for_each(|(rect, rendered)| hand_on(rect, rendered))
        })?;
        return Ok(stats);
    }
    for rect in bands {
        hand_on(rect, render_band(rect))?;
    }
    Ok(stats)
}

/// A band's progress as progress over the whole region.
struct OffsetProgress<'a> {
    inner: &'a dyn Progress,
    before: u64,
    total: u64,
}

impl Progress for OffsetProgress<'_> {
    fn advance(&self, done_pixels: u64, _band_pixels: u64) {
        self.inner.advance(self.before + done_pixels, self.total);
    }

    fn is_cancelled(&self) -> bool {
        self.inner.is_cancelled()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{render, NoProgress};
    use crate::Scene;

    #[test]
    fn bands_stitch_to_the_region_of_the_whole_render() {
        let scene = Scene::from_str(
            "A 0.2 255,255,255\nC 0,0,-5 0,0,1 60 2 1\nL -3,3,-3 0.8\nsp 0,0,0 2 255,0,0\n",
            "bands.rt",
        )
        .unwrap();
        let prepared = PreparedScene::new(&scene);
        // 2500 wide: 262144 / 2500 → 104 → 128 rows a band, so three bands below.
        let settings = RenderSettings {
            width: 2500,
            height: 300,
            threads: 2,
            ..RenderSettings::from_scene(&scene)
        };
        let (whole, _) = render(&prepared, &settings, &NoProgress).unwrap();
        let region = TileRect {
            x: 7,
            y: 3,
            width: 2400,
            height: 290,
        };
        let mut firsts = Vec::new();
        render_bands::<Cancelled>(&prepared, &settings, region, &NoProgress, |film, top| {
            firsts.push(top);
            for y in 0..film.height {
                for x in 0..film.width {
                    assert_eq!(film.pixel(x, y), whole.pixel(region.x + x, region.y + top + y));
                }
            }
            Ok(())
        })
        .unwrap();
        assert_eq!(firsts, [0, 128, 256]);
    }
}

//! An orbit as one animated GIF that loops forever. GIF holds at most 256
//! colors per frame: each frame gets its own palette from the `gif` crate
//! (`Frame::from_rgb_speed`: the frame's exact colors when it has 256 or
//! fewer, else a NeuQuant palette, without dithering), so a frame is the
//! PNG's picture with its colors rounded to that palette.

use crate::exit::{Failure, OUTPUT_ERROR};
use crate::output::PendingOutput;
use crate::picture::{interrupted_failure, Rendered};
use crate::progress_bar::TerminalProgress;
use minirt::orbit::Orbit;
use minirt::render::{PreparedScene, RenderSettings, RenderStats};
use std::io::Write;
use std::time::{Duration, Instant};

/// NeuQuant's sampling step, 1 (best, slowest) to 30; 10 is the crate's
/// suggested balance (a 1200×800 frame in a fraction of a second).
const QUANTIZER_SPEED: i32 = 10;

/// The delay of frame `index` at `fps` frames per second, in hundredths of a
/// second (GIF's unit), rounded so that the delays add up to the right
/// total: 24 fps gives 4, 4, 5, 4, 4, 4, … (24 frames in 100 hundredths).
pub fn frame_delay(index: u32, fps: u32) -> u16 {
    let at = |frame: u32| (u64::from(frame) * 200 + u64::from(fps)) / (2 * u64::from(fps).max(1));
    u16::try_from(at(index + 1) - at(index)).unwrap_or(u16::MAX)
}

/// Renders every frame of `orbit` into `output` as one GIF at `fps`.
pub fn write_gif(
    output: PendingOutput,
    orbit: &Orbit,
    prepared: &mut PreparedScene,
    settings: &RenderSettings,
    fps: u32,
    progress: &TerminalProgress,
) -> Result<Rendered, Failure> {
    let path = output.path().to_path_buf();
    let too_large = || {
        Failure::new(
            OUTPUT_ERROR,
            format!(
                "error: cannot write {}: a GIF is at most 65535 pixels on a side",
                path.display()
            ),
        )
    };
    let width = u16::try_from(settings.width).map_err(|_| too_large())?;
    let height = u16::try_from(settings.height).map_err(|_| too_large())?;
    let started = Instant::now();
    let mut stats = RenderStats::default();
    let mut render_time = Duration::ZERO;
    let mut cancelled = false;
    let committed = output.commit(|writer: &mut dyn Write| {
        let mut encoder = gif::Encoder::new(writer, width, height, &[]).map_err(std::io::Error::other)?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(std::io::Error::other)?;
        for (index, camera) in orbit.cameras().iter().enumerate() {
            progress.start_frame(index as u64);
            prepared.set_camera(camera);
            let frame_started = Instant::now();
            let Ok((film, frame_stats)) = minirt::render(prepared, settings, progress) else {
                cancelled = true;
                return Err(std::io::Error::other("interrupted"));
            };
            render_time += frame_started.elapsed();
            stats.add(&frame_stats);
            let mut frame = gif::Frame::from_rgb_speed(width, height, &film.to_rgb8(), QUANTIZER_SPEED);
            frame.delay = frame_delay(index as u32, fps);
            encoder.write_frame(&frame).map_err(std::io::Error::other)?;
        }
        encoder.into_inner().map_err(std::io::Error::other)?;
        Ok(())
    });
    if cancelled {
        return Err(interrupted_failure());
    }
    committed.map_err(|message| Failure::new(OUTPUT_ERROR, format!("error: {message}")))?;
    Ok(Rendered {
        label: format!("{} ({} frames, {fps} fps)", path.display(), orbit.frames),
        stats,
        render_time,
        write_time: started.elapsed().saturating_sub(render_time),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_add_up_to_the_right_time() {
        let delays: Vec<u16> = (0..6).map(|index| frame_delay(index, 24)).collect();
        assert_eq!(delays, [4, 4, 5, 4, 4, 4]);
        let second: u32 = (0..24).map(|index| u32::from(frame_delay(index, 24))).sum();
        assert_eq!(second, 100);
        assert!((0..10).all(|index| frame_delay(index, 10) == 10));
        assert!((0..10).all(|index| frame_delay(index, 100) == 1));
    }
}

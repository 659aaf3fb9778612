//! An orbit as one animated GIF that loops forever, through the library's
//! [`GifWriter`] (each frame's own palette of at most 256 colors, so a frame
//! is the PNG's picture with its colors rounded to that palette).

use crate::exit::{Failure, OUTPUT_ERROR};
use crate::output::PendingOutput;
use crate::picture::{interrupted_failure, Rendered};
use crate::progress_bar::TerminalProgress;
use minirt::io::GifWriter;
use minirt::orbit::Orbit;
use minirt::render::{PreparedScene, RenderSettings, RenderStats};
use std::io::Write;
use std::time::{Duration, Instant};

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
    if u16::try_from(settings.width).is_err() || u16::try_from(settings.height).is_err() {
        return Err(too_large());
    }
    let started = Instant::now();
    let mut stats = RenderStats::default();
    let mut render_time = Duration::ZERO;
    let mut cancelled = false;
    let committed = output.commit(|writer: &mut dyn Write| {
        let mut gif = GifWriter::new(writer, settings.width, settings.height, fps)?;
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
            gif.write_frame(&film.to_rgb8())?;
        }
        gif.finish()?;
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

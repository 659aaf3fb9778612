//! Rendering straight into an 8-bit file: the picture is rendered in bands of
//! whole rows ([`render_bands`], so the pixels are the whole render's), and
//! each band is quantised and written as soon as it is done — PNG through
//! the `png` crate's stream writer, PPM as raw rows. No
//! whole-picture f32 film is kept, so a 16384×16384 render needs memory for
//! one band and the encoder, not 3 GB. EXR keeps linear floats of the whole
//! picture and is rendered whole.

use crate::io::png_file::png_writer;
use crate::io::ImageFormat;
use crate::render::{render, render_bands, Cancelled, PreparedScene, Progress, RenderSettings, RenderStats, TileRect};
use std::fmt;
use std::io::Write;

/// Why [`render_to`] stopped.
#[derive(Debug)]
pub enum RenderToError {
    /// The progress observer asked to stop; what was written is incomplete.
    Cancelled,
    /// Writing failed.
    Io(std::io::Error),
}

impl fmt::Display for RenderToError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderToError::Cancelled => Cancelled.fmt(formatter),
            RenderToError::Io(error) => error.fmt(formatter),
        }
    }
}

impl std::error::Error for RenderToError {}

impl From<std::io::Error> for RenderToError {
    fn from(error: std::io::Error) -> Self {
        RenderToError::Io(error)
    }
}

impl From<Cancelled> for RenderToError {
    fn from(_: Cancelled) -> Self {
        RenderToError::Cancelled
    }
}

/// Renders `prepared` with `settings` and writes the picture to `out` in
/// `format`: the same bytes as [`render`] followed by [`encode`](crate::io::encode),
/// in bounded memory for PNG and PPM. `progress` sees the pixels done over the
/// whole picture.
pub fn render_to(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    format: ImageFormat,
    out: &mut dyn Write,
    progress: &dyn Progress,
) -> Result<RenderStats, RenderToError> {
    let (width, height) = (settings.width, settings.height);
    match format {
        ImageFormat::Exr => {
            let (film, stats) = render(prepared, settings, progress)?;
            crate::io::encode(&film, format, out)?;
            Ok(stats)
        }
        ImageFormat::Ppm => {
            write!(out, "P6\n{width} {height}\n255\n")?;
            let stats = render_rows(prepared, settings, progress, |rows| out.write_all(rows))?;
            out.flush()?;
            Ok(stats)
        }
        ImageFormat::Png => {
            let mut writer = png_writer(out, width, height)?;
            let mut stream = writer.stream_writer().map_err(std::io::Error::other)?;
            let stats = render_rows(prepared, settings, progress, |rows| stream.write_all(rows))?;
            stream.finish().map_err(std::io::Error::other)?;
            writer.finish().map_err(std::io::Error::other)?;
            Ok(stats)
        }
    }
}

/// Renders the picture band by band from the top, handing each band's
/// quantised rows (interleaved 8-bit RGB) to `write` as soon as it is done.
fn render_rows(
    prepared: &PreparedScene,
    settings: &RenderSettings,
    progress: &dyn Progress,
    mut write: impl FnMut(&[u8]) -> std::io::Result<()>,
) -> Result<RenderStats, RenderToError> {
    let whole = TileRect::whole(settings.width, settings.height);
    render_bands(prepared, settings, whole, progress, |film, _| {
        write(&film.to_rgb8()).map_err(RenderToError::Io)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::NoProgress;
    use crate::Scene;

    fn scene() -> Scene {
        Scene::from_str(
            "A 0.2 255,255,255\nC 0,0,-5 0,0,1 60 3 2\nL -3,3,-3 0.8\nsp 0,0,0 2 255,0,0\npl 0,-1,0 0,1,0 200,200,200\n",
            "stream.rt",
        )
        .unwrap()
    }

    #[test]
    fn streamed_files_hold_the_whole_renders_pixels() {
        let scene = scene();
        let prepared = PreparedScene::new(&scene);
        // Wide enough for several bands (262144 / 3000 → 96 rows a band).
        let settings = RenderSettings {
            width: 3000,
            height: 250,
            threads: 2,
            ..RenderSettings::from_scene(&scene)
        };
        let (film, whole_stats) = render(&prepared, &settings, &NoProgress).unwrap();
        let expected = film.to_rgb8();
        let mut ppm = Vec::new();
        let stats = render_to(&prepared, &settings, ImageFormat::Ppm, &mut ppm, &NoProgress).unwrap();
        assert_eq!(stats, whole_stats);
        let header = b"P6\n3000 250\n255\n";
        assert_eq!(&ppm[..header.len()], header);
        assert!(
            ppm[header.len()..] == expected[..],
            "PPM rows differ from the whole render"
        );
        let mut png = Vec::new();
        render_to(&prepared, &settings, ImageFormat::Png, &mut png, &NoProgress).unwrap();
        let decoded = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!((decoded.width(), decoded.height()), (3000, 250));
        assert!(
            decoded.into_raw() == expected,
            "PNG pixels differ from the whole render"
        );
        let mut whole_png = Vec::new();
        crate::io::encode(&film, ImageFormat::Png, &mut whole_png).unwrap();
        assert!(
            whole_png == png,
            "a streamed PNG and an encoded film are different files"
        );
    }

    #[test]
    fn progress_counts_the_whole_picture_and_cancelling_stops() {
        use std::sync::atomic::{AtomicU64, Ordering};
        struct Watch(AtomicU64, AtomicU64);
        impl Progress for Watch {
            fn advance(&self, done: u64, total: u64) {
                assert!(done <= total);
                self.0.fetch_max(done, Ordering::Relaxed);
                self.1.store(total, Ordering::Relaxed);
            }
        }
        let scene = scene();
        let prepared = PreparedScene::new(&scene);
        let settings = RenderSettings {
            width: 2000,
            height: 300,
            samples: 1,
            ..RenderSettings::from_scene(&scene)
        };
        let watch = Watch(AtomicU64::new(0), AtomicU64::new(0));
        render_to(&prepared, &settings, ImageFormat::Ppm, &mut Vec::new(), &watch).unwrap();
        assert_eq!(watch.0.load(Ordering::Relaxed), 2000 * 300);
        assert_eq!(watch.1.load(Ordering::Relaxed), 2000 * 300);
        struct Stop;
        impl Progress for Stop {
            fn is_cancelled(&self) -> bool {
                true
            }
        }
        let stopped = render_to(&prepared, &settings, ImageFormat::Png, &mut Vec::new(), &Stop);
        assert!(matches!(stopped, Err(RenderToError::Cancelled)));
    }
}

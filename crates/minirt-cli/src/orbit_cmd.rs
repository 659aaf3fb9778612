//! `minirt render --orbit DEGREES --frames N`: the frames of a turntable (the
//! library's [`Orbit`]), each written exactly as `minirt render` writes a
//! still with that frame's camera — one file per frame named by a `%04d`
//! pattern, or only frame K (`--frame K`) — or all of them in one animated
//! GIF (`gif_output`). The command line is checked before the scene is read.

use crate::args::RenderArgs;
use crate::exit::{Failure, INTERRUPTED, USAGE};
use crate::frame_names::FramePattern;
use crate::gif_output;
use crate::picture::{create_output, refuse_directory, scene_stem, write_picture, Rendered};
use crate::progress_bar::TerminalProgress;
use glam::DVec3;
use minirt::orbit::{Orbit, OrbitError};
use minirt::render::{PreparedScene, RenderSettings};
use minirt::ImageFormat;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// Frames per second of a GIF without `--fps`.
pub const DEFAULT_FPS: u32 = 24;

/// A checked `--orbit` command line.
pub struct OrbitPlan {
    degrees: f64,
    frames: u32,
    pivot: Option<DVec3>,
    /// `--frame K`: only that frame.
    only: Option<u32>,
    output: OrbitOutput,
}

/// Where the frames go.
enum OrbitOutput {
    /// One file per frame: a pattern, or one name for the only frame rendered.
    Files {
        names: Option<FramePattern>,
        written: PathBuf,
        format: ImageFormat,
    },
    /// One animated GIF.
    Gif { path: PathBuf, fps: u32 },
}

/// A usage error (exit status 2) saying `message`.
fn usage(message: String) -> Failure {
    Failure::new(USAGE, format!("error: {message}"))
}

impl OrbitPlan {
    /// The plan of `args` (which has `--orbit`), or why the flags do not fit together.
    pub fn new(args: &RenderArgs) -> Result<OrbitPlan, Failure> {
        let flags = &args.orbit;
        let (Some(degrees), Some(frames)) = (flags.orbit, flags.frames) else {
            return Err(usage("--orbit needs --frames N, the number of frames".into()));
        };
        if let Some(frame) = flags.frame.filter(|&frame| frame >= frames) {
            return Err(usage(format!(
                "--frame {frame} is past the last frame of --frames {frames} (frames are numbered 0 to {})",
                frames - 1
            )));
        }
        let stem = scene_stem(&args.scene.scene);
        let path = args
            .output
            .clone()
            .unwrap_or_else(|| PathBuf::from(format!("{stem}_%04d.png")));
        let output = if is_gif(&path) {
            OrbitOutput::gif(path, flags.frame, flags.fps)?
        } else {
            OrbitOutput::files(path, frames, flags.frame, flags.fps)?
        };
        Ok(OrbitPlan {
            degrees,
            frames,
            pivot: flags.pivot.map(DVec3::from_array),
            only: flags.frame,
            output,
        })
    }

    /// Renders the frames of the plan of `scene` (prepared as `prepared`,
    /// whose camera each frame replaces).
    pub fn render(
        self,
        scene: &minirt::Scene,
        prepared: &mut PreparedScene,
        settings: &RenderSettings,
        quiet: bool,
        interrupted: Arc<AtomicBool>,
    ) -> Result<Rendered, Failure> {
        let orbit =
            Orbit::new(scene, scene.camera(), self.degrees, self.frames, self.pivot).map_err(|error| match error {
                OrbitError::NoBoundedObjects => usage(format!("{}: {error} with --pivot X,Y,Z", scene.name)),
                _ => usage(error.to_string()),
            })?;
        let indices: Vec<u32> = match self.only {
            Some(frame) => vec![frame],
            None => (0..self.frames).collect(),
        };
        let frame_pixels = u64::from(settings.width) * u64::from(settings.height);
        let progress = TerminalProgress::frames(!quiet, indices.len() as u64, frame_pixels, interrupted);
        let rendered = match &self.output {
            OrbitOutput::Gif { path, fps } => {
                gif_output::write_gif(create_output(path)?, &orbit, prepared, settings, *fps, &progress)
            }
            OrbitOutput::Files { names, written, format } => write_frames(
                &orbit,
                &indices,
                names.as_ref(),
                written,
                *format,
                prepared,
                settings,
                &progress,
            ),
        };
        progress.finish();
        rendered
    }
}

impl OrbitOutput {
    /// One GIF at `path`, if the other flags allow it.
    fn gif(path: PathBuf, frame: Option<u32>, fps: Option<u32>) -> Result<OrbitOutput, Failure> {
        if frame.is_some() {
            return Err(usage(format!(
                "--frame writes one picture, and {} is a GIF of every frame: name the picture .png, .ppm or .exr (such as out_%04d.png)",
                path.display()
            )));
        }
        if FramePattern::find(&path).map_or(true, |pattern| pattern.is_some()) {
            return Err(usage(format!(
                "a GIF holds every frame in one file: its name takes no frame number (got {})",
                path.display()
            )));
        }
        refuse_directory(&path)?;
        Ok(OrbitOutput::Gif {
            path,
            fps: fps.unwrap_or(DEFAULT_FPS),
        })
    }

    /// One file per frame rendered, named after `path`.
    fn files(path: PathBuf, frames: u32, frame: Option<u32>, fps: Option<u32>) -> Result<OrbitOutput, Failure> {
        if fps.is_some() {
            return Err(usage(format!(
                "--fps sets the speed of a GIF, and {} is not one: write -o NAME.gif",
                path.display()
            )));
        }
        let names = FramePattern::find(&path).map_err(usage)?;
        refuse_directory(&path)?;
        let format = ImageFormat::from_path(&path).ok_or_else(|| {
            usage(format!(
                "cannot write {}: unsupported output format; use .png, .ppm or .exr (a file per frame) or .gif (one animated GIF)",
                path.display()
            ))
        })?;
        let several = frame.is_none() && frames > 1;
        if names.is_none() && several {
            return Err(usage(format!(
                "--frames {frames} writes {frames} pictures, so the output name needs a frame number: \
                 -o {} (got {}); or write one GIF with -o {}",
                path.with_file_name(format!("{}_%04d.{}", scene_stem(&path), format.extension()))
                    .display(),
                path.display(),
                path.with_extension("gif").display()
            )));
        }
        Ok(OrbitOutput::Files {
            names,
            written: path,
            format,
        })
    }
}

/// True for a name ending in `.gif` (any letter case).
fn is_gif(path: &Path) -> bool {
    path.extension()
        .is_some_and(|extension| extension.eq_ignore_ascii_case("gif"))
}

/// Frames `indices` of `orbit`, each in its own file.
#[allow(clippy::too_many_arguments)]
fn write_frames(
    orbit: &Orbit,
    indices: &[u32],
    names: Option<&FramePattern>,
    written: &Path,
    format: ImageFormat,
    prepared: &mut PreparedScene,
    settings: &RenderSettings,
    progress: &TerminalProgress,
) -> Result<Rendered, Failure> {
    let mut total = Rendered {
        label: String::new(),
        stats: Default::default(),
        render_time: Default::default(),
        write_time: Default::default(),
    };
    for (done, &index) in indices.iter().enumerate() {
        progress.start_frame(done as u64);
        let camera = orbit.camera(index).map_err(|error| usage(error.to_string()))?;
        prepared.set_camera(&camera);
        let path = names.map_or_else(|| written.to_path_buf(), |names| names.name(index));
        let frame = write_picture(create_output(&path)?, format, prepared, settings, progress).map_err(|failure| {
            if failure.status == INTERRUPTED && done > 0 {
                Failure::new(
                    INTERRUPTED,
                    format!("interrupted: frame {index} not written (the frames before it are)"),
                )
            } else {
                failure
            }
        })?;
        total.stats.add(&frame.stats);
        total.render_time += frame.render_time;
        total.write_time += frame.write_time;
        total.label = frame.label;
    }
    if indices.len() > 1 {
        total.label = format!("{} ({} frames)", written.display(), indices.len());
    }
    Ok(total)
}

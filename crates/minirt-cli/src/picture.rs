//! Writing pictures: the format an output's name asks for, the temporary
//! file that becomes it, a still rendered straight into it, and what was
//! written (for the final line and `--stats`). `minirt render` writes
//! stills with it, the turntables of `orbit_cmd` each frame, and
//! `gif_output` its GIF.

use crate::exit::{Failure, INTERRUPTED, OUTPUT_ERROR, USAGE};
use crate::output::PendingOutput;
use crate::progress_bar::TerminalProgress;
use minirt::io::{render_to, ImageFormat, RenderToError};
use minirt::render::{PreparedScene, Progress as _, RenderSettings, RenderStats};
use std::path::Path;
use std::time::{Duration, Instant};

/// What was written, for the final line and `--stats`.
pub struct Rendered {
    /// The name written (an orbit's pattern and frame count).
    pub label: String,
    /// Rays traced.
    pub stats: RenderStats,
    /// Time spent rendering.
    pub render_time: Duration,
    /// Time spent writing beyond the render.
    pub write_time: Duration,
}

/// The format `path`'s extension names, or a usage error.
pub fn output_format(path: &Path) -> Result<ImageFormat, Failure> {
    refuse_directory(path)?;
    ImageFormat::from_path(path).ok_or_else(|| {
        Failure::new(
            USAGE,
            format!(
                "error: cannot write {}: unsupported output format; use .png, .ppm or .exr",
                path.display()
            ),
        )
    })
}

/// The temporary file that becomes `path` (exit status 3 when it cannot be made).
pub fn create_output(path: &Path) -> Result<PendingOutput, Failure> {
    PendingOutput::create(path).map_err(|m| Failure::new(OUTPUT_ERROR, format!("error: {m}")))
}

/// An error (exit status 3) when `path` names a directory.
pub fn refuse_directory(path: &Path) -> Result<(), Failure> {
    if names_a_directory(path) {
        return Err(Failure::new(
            OUTPUT_ERROR,
            format!("error: cannot write {}: is a directory", path.display()),
        ));
    }
    Ok(())
}

/// Renders `prepared` into `output` in `format` (a temporary file, renamed
/// when complete; an interrupted render leaves no file).
pub fn write_picture(
    output: PendingOutput,
    format: ImageFormat,
    prepared: &PreparedScene,
    settings: &RenderSettings,
    progress: &TerminalProgress,
) -> Result<Rendered, Failure> {
    let path = output.path().to_path_buf();
    // Rendered straight into the temporary file, band by band (PNG and PPM
    // keep no whole-picture film); an interrupted render is never persisted.
    let render_started = Instant::now();
    let mut rendered: Option<Result<RenderStats, RenderToError>> = None;
    let mut render_time = Duration::ZERO;
    let committed = output.commit(|writer| {
        let result = render_to(prepared, settings, format, writer, progress);
        render_time = render_started.elapsed();
        let written = match &result {
            Ok(_) => Ok(()),
            Err(RenderToError::Cancelled) => Err(std::io::Error::other("interrupted")),
            Err(RenderToError::Io(error)) => Err(std::io::Error::new(error.kind(), error.to_string())),
        };
        rendered = Some(result);
        written
    });
    let write_time = render_started.elapsed().saturating_sub(render_time);
    let stats = match rendered {
        Some(Err(RenderToError::Cancelled)) => return Err(interrupted_failure()),
        Some(Ok(stats)) => stats,
        _ => RenderStats::default(),
    };
    committed.map_err(|m| Failure::new(OUTPUT_ERROR, format!("error: {m}")))?;
    if progress.is_cancelled() {
        let _ = std::fs::remove_file(&path);
        return Err(interrupted_failure());
    }
    Ok(Rendered {
        label: path.display().to_string(),
        stats,
        render_time,
        write_time,
    })
}

/// A render stopped by Ctrl-C.
pub fn interrupted_failure() -> Failure {
    Failure::new(INTERRUPTED, "interrupted: no picture written")
}

/// True for an existing directory, or a name ending in a path separator
/// (`renders/`, which can only mean a directory, existing or not).
fn names_a_directory(path: &Path) -> bool {
    let text = path.as_os_str().to_string_lossy();
    path.is_dir() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR)
}

/// `scenes/room.rt` → `room`.
pub fn scene_stem(scene: &Path) -> String {
    scene
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "render".into())
}

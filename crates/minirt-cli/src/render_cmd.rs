//! `minirt render`: read the scene, apply the command line's overrides, render
//! with a progress bar, and write the picture in the format its name asks for.

use crate::args::{RenderArgs, TraceArgs};
use crate::exit::{Failure, INTERRUPTED, OUTPUT_ERROR, USAGE};
use crate::load::load_scene_sized;
use crate::output::PendingOutput;
use crate::progress_bar::{interrupt_flag, TerminalProgress};
use minirt::io::{render_to, ImageFormat, RenderToError};
use minirt::render::settings::ThreadChoice;
use minirt::render::{PreparedScene, RenderSettings, RenderStats};
use minirt::scene::{SizeOverride, MAX_THREADS};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Runs `minirt render`.
pub fn run(args: &RenderArgs) -> Result<(), Failure> {
    let started = Instant::now();
    let output_path = args.output.clone().unwrap_or_else(|| default_output(&args.scene.scene));
    // Check the output name before the (possibly long) read and render.
    if names_a_directory(&output_path) {
        return Err(Failure::new(
            OUTPUT_ERROR,
            format!("error: cannot write {}: is a directory", output_path.display()),
        ));
    }
    let format = ImageFormat::from_path(&output_path).ok_or_else(|| {
        Failure::new(
            USAGE,
            format!(
                "error: cannot write {}: unsupported output format; use .png, .ppm or .exr",
                output_path.display()
            ),
        )
    })?;
    let scene = load_scene_sized(&args.scene, size_override(args))?;
    let read_time = started.elapsed();

    let settings = settings_for(&scene, args);
    let threads = ThreadsUsed::new(&settings, ThreadChoice::for_scene(&scene), args.trace.threads.is_some());
    let output = PendingOutput::create(&output_path).map_err(|m| Failure::new(OUTPUT_ERROR, format!("error: {m}")))?;

    let prepare_started = Instant::now();
    let prepared = PreparedScene::new(&scene);
    let prepare_time = prepare_started.elapsed();

    let interrupted = interrupt_flag();
    let total_pixels = u64::from(settings.width) * u64::from(settings.height);
    let progress = TerminalProgress::new(!args.quiet, total_pixels, interrupted.clone());
    // Rendered straight into the temporary file, band by band (PNG and PPM
    // keep no whole-picture film); an interrupted render is never persisted.
    let render_started = Instant::now();
    let mut rendered: Option<Result<RenderStats, RenderToError>> = None;
    let mut render_time = Duration::ZERO;
    let written_path = output.path().to_path_buf();
    let committed = output.commit(|writer| {
        let result = render_to(&prepared, &settings, format, writer, &progress);
        render_time = render_started.elapsed();
        let written = match &result {
            Ok(_) => Ok(()),
            Err(RenderToError::Cancelled) => Err(std::io::Error::other("interrupted")),
            Err(RenderToError::Io(error)) => Err(std::io::Error::new(error.kind(), error.to_string())),
        };
        rendered = Some(result);
        written
    });
    progress.finish();
    let write_time = render_started.elapsed().saturating_sub(render_time);
    let stats = match rendered {
        Some(Err(RenderToError::Cancelled)) => {
            return Err(Failure::new(INTERRUPTED, "interrupted: no picture written"))
        }
        Some(Ok(stats)) => stats,
        _ => RenderStats::default(),
    };
    committed.map_err(|m| Failure::new(OUTPUT_ERROR, format!("error: {m}")))?;
    if interrupted.load(std::sync::atomic::Ordering::Relaxed) {
        let _ = std::fs::remove_file(&written_path);
        return Err(Failure::new(INTERRUPTED, "interrupted: no picture written"));
    }

    if !args.quiet {
        println!(
            "{}",
            final_line(&written_path, &settings, &threads, &stats, render_time)
        );
    }
    if args.stats {
        let stages = [
            ("read", read_time),
            ("prepare", prepare_time),
            ("render", render_time),
            ("write", write_time),
        ];
        println!("{}", stats_report(&stages, &threads, &stats, render_time));
    }
    Ok(())
}

/// True for an existing directory, or a name ending in a path separator
/// (`renders/`, which can only mean a directory, existing or not).
fn names_a_directory(path: &Path) -> bool {
    let text = path.as_os_str().to_string_lossy();
    path.is_dir() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR)
}

/// `scenes/room.rt` → `room.png` in the current directory.
fn default_output(scene: &Path) -> PathBuf {
    let stem = scene
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "render".into());
    PathBuf::from(format!("{stem}.png"))
}

/// `--width` and `--height`: either replaces `R`'s side, one alone keeps `R`'s aspect ratio.
fn size_override(args: &RenderArgs) -> SizeOverride {
    SizeOverride {
        width: args.width,
        height: args.height,
    }
}

/// The scene's settings with the command line's overrides.
fn settings_for(scene: &minirt::Scene, args: &RenderArgs) -> RenderSettings {
    let mut settings = RenderSettings::from_scene_sized(scene, size_override(args));
    apply_overrides(&mut settings, &args.trace);
    settings
}

/// The samples, bounces and threads flags (shared with `minirt view`).
pub fn apply_overrides(settings: &mut RenderSettings, overrides: &TraceArgs) {
    if let Some(samples) = overrides.samples {
        settings.samples = samples;
    }
    if let Some(bounces) = overrides.bounces {
        settings.bounces = bounces;
    }
    if let Some(threads) = overrides.threads {
        if threads > MAX_THREADS {
            eprintln!("warning: --threads {threads} is above {MAX_THREADS}; using {MAX_THREADS}");
        }
        settings.threads = threads.min(MAX_THREADS) as usize;
    }
}

fn rays_per_second(rays: u64, time: Duration) -> f64 {
    rays as f64 / time.as_secs_f64().max(1e-9)
}

/// The threads a render runs and, when the camera asked for more than the
/// CPUs and was cut to them, why: `(2, " (scene asked for 32, capped at 2 CPUs)")`.
/// `--threads` is obeyed, so it never gets a note.
struct ThreadsUsed {
    count: usize,
    note: String,
}

impl ThreadsUsed {
    fn new(settings: &RenderSettings, scene_choice: ThreadChoice, from_command_line: bool) -> ThreadsUsed {
        let note = match scene_choice.asked {
            Some(asked) if !from_command_line && scene_choice.is_capped() => {
                let cpus = scene_choice.cpus;
                format!(
                    " (scene asked for {asked}, capped at {cpus} CPU{})",
                    plural(cpus as u32)
                )
            }
            _ => String::new(),
        };
        ThreadsUsed {
            count: settings.worker_threads(),
            note,
        }
    }
}

/// `room.png: 1200×800, 100 samples, 3 bounces, 2 threads, 12.34 s, 4.56 Mrays/s`.
fn final_line(
    path: &Path,
    settings: &RenderSettings,
    threads: &ThreadsUsed,
    stats: &RenderStats,
    render_time: Duration,
) -> String {
    format!(
        "{}: {}×{}, {} sample{}, {} bounce{}, {} thread{}{}, {:.2} s, {:.2} Mrays/s",
        path.display(),
        settings.width,
        settings.height,
        settings.samples,
        plural(settings.samples),
        settings.bounces,
        plural(settings.bounces),
        threads.count,
        plural(threads.count as u32),
        threads.note,
        render_time.as_secs_f64(),
        rays_per_second(stats.total_rays(), render_time) / 1e6,
    )
}

fn plural(n: u32) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// The `--stats` table: time per stage, rays by kind, throughput, threads.
fn stats_report(
    stages: &[(&str, Duration)],
    threads: &ThreadsUsed,
    stats: &RenderStats,
    render_time: Duration,
) -> String {
    let mut lines = Vec::new();
    for (name, time) in stages {
        lines.push(format!("{name:<12}{:>10.3} s", time.as_secs_f64()));
    }
    let total: Duration = stages.iter().map(|s| s.1).sum();
    lines.push(format!("{:<12}{:>10.3} s", "total", total.as_secs_f64()));
    for (name, count) in [
        ("camera rays", stats.camera_rays),
        ("shadow rays", stats.shadow_rays),
        ("mirror rays", stats.reflection_rays),
    ] {
        lines.push(format!("{name:<12}{count:>12}"));
    }
    lines.push(format!(
        "{:<12}{:>10.2} M/s",
        "rays/s",
        rays_per_second(stats.total_rays(), render_time) / 1e6
    ));
    lines.push(format!("{:<12}{:>12}{}", "threads", threads.count, threads.note));
    lines.join("\n")
}

//! `minirt render`: read the scene, apply the command line's overrides, render
//! with a progress bar, and write the picture in the format its name asks for
//! (or, with `--orbit`, the frames of a turntable: `orbit_cmd`).

use crate::args::RenderArgs;
use crate::exit::Failure;
use crate::load::load_scene_sized;
use crate::orbit_cmd::OrbitPlan;
use crate::picture::{create_output, output_format, scene_stem, write_picture, Rendered};
use crate::progress_bar::{interrupt_flag, TerminalProgress};
use crate::settings::{settings_for, size_override};
use minirt::io::ImageFormat;
use minirt::render::settings::ThreadChoice;
use minirt::render::{PreparedScene, RenderSettings, RenderStats};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Runs `minirt render`.
pub fn run(args: &RenderArgs) -> Result<(), Failure> {
    let started = Instant::now();
    // Check the output name before the (possibly long) read and render.
    let plan = match args.orbit.orbit {
        Some(_) => Plan::Orbit(OrbitPlan::new(args)?),
        None => {
            let path = args.output.clone().unwrap_or_else(|| default_output(&args.scene.scene));
            let format = output_format(&path)?;
            Plan::Still(path, format)
        }
    };
    let scene = load_scene_sized(&args.scene, size_override(args))?;
    let read_time = started.elapsed();

    let settings = settings_for(&scene, args);
    let threads = ThreadsUsed::new(&settings, ThreadChoice::for_scene(&scene), args.trace.threads.is_some());
    let interrupted = interrupt_flag();
    let (rendered, prepare_time) = match plan {
        Plan::Still(path, format) => {
            // Created before the (possibly long) preparation: an unwritable
            // folder is reported at once.
            let output = create_output(&path)?;
            let (prepared, prepare_time) = prepare(&scene);
            let total_pixels = u64::from(settings.width) * u64::from(settings.height);
            let progress = TerminalProgress::new(!args.quiet, total_pixels, interrupted);
            let written = write_picture(output, format, &prepared, &settings, &progress);
            progress.finish();
            (written?, prepare_time)
        }
        Plan::Orbit(plan) => {
            let (mut prepared, prepare_time) = prepare(&scene);
            let rendered = plan.render(&scene, &mut prepared, &settings, args.quiet, interrupted)?;
            (rendered, prepare_time)
        }
    };

    if !args.quiet {
        println!("{}", final_line(&rendered, &settings, &threads));
    }
    if args.stats {
        let stages = [
            ("read", read_time),
            ("prepare", prepare_time),
            ("render", rendered.render_time),
            ("write", rendered.write_time),
        ];
        println!(
            "{}",
            stats_report(&stages, &threads, &rendered.stats, rendered.render_time)
        );
    }
    Ok(())
}

/// `scenes/room.rt` → `room.png` in the current directory.
fn default_output(scene: &Path) -> PathBuf {
    PathBuf::from(format!("{}.png", scene_stem(scene)))
}

/// What `minirt render` writes: one picture, or the frames of an orbit.
enum Plan {
    /// One picture at this path, in this format.
    Still(PathBuf, ImageFormat),
    /// A turntable.
    Orbit(OrbitPlan),
}

/// The scene prepared for rendering, and the time it took.
fn prepare(scene: &minirt::Scene) -> (PreparedScene, Duration) {
    let started = Instant::now();
    (PreparedScene::new(scene), started.elapsed())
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
fn final_line(rendered: &Rendered, settings: &RenderSettings, threads: &ThreadsUsed) -> String {
    let Rendered {
        label,
        stats,
        render_time,
        ..
    } = rendered;
    format!(
        "{}: {}×{}, {} sample{}, {} bounce{}, {} thread{}{}, {:.2} s, {:.2} Mrays/s",
        label,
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
        rays_per_second(stats.total_rays(), *render_time) / 1e6,
    )
}

/// `s` after a count other than 1.
pub fn plural(n: u32) -> &'static str {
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

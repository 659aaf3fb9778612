//! The command line: subcommands and their flags, parsed by clap. Values are
//! range-checked here, so a bad flag is a usage error (exit status 2) before
//! any scene is read.

use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;
use std::path::PathBuf;

/// Exact CPU ray tracer for .rt (miniRT) scene files.
#[derive(Debug, Parser)]
#[command(name = "minirt", version, about)]
#[command(after_help = "Exit status: 0 success, 1 the scene has errors, 2 bad command line, \
3 the output could not be written, 130 interrupted.\n\n`minirt SCENE.rt` is `minirt render SCENE.rt`.")]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The names that start a subcommand (or ask clap for help or the version).
const COMMAND_WORDS: &[&str] = &["check", "render", "help", "-h", "--help", "-V", "--version"];

/// `minirt SCENE.rt …` means `minirt render SCENE.rt …`: inserts `render`
/// when the first argument is not a subcommand or a help/version flag.
pub fn with_default_command(mut args: Vec<OsString>) -> Vec<OsString> {
    let first = args.get(1).and_then(|a| a.to_str());
    if args.len() > 1 && !first.is_some_and(|a| COMMAND_WORDS.contains(&a)) {
        args.insert(1, OsString::from("render"));
    }
    args
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scene: print its errors and warnings and a one-line summary.
    Check(CheckArgs),
    /// Render a scene to a PNG, PPM or EXR file.
    Render(RenderArgs),
}

/// Flags shared by every command that reads a scene.
#[derive(Debug, Args, Clone)]
pub struct SceneArgs {
    /// The scene file (.rt).
    #[arg(value_name = "SCENE.rt")]
    pub scene: PathBuf,
    /// Use the N-th camera of the scene (1 is the first; for scenes with several `c` lines).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub camera: Option<u32>,
    /// Treat warnings as errors.
    #[arg(long)]
    pub strict: bool,
}

/// `minirt check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
}

/// `minirt render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output file; its extension picks the format: .png (default), .ppm (binary P6), .exr (linear float).
    /// Default: the scene's name with .png, in the current directory.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Image width in pixels (overrides `R`; default 1200).
    #[arg(long, value_name = "W", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub width: Option<u32>,
    /// Image height in pixels (overrides `R`; default 800).
    #[arg(long, value_name = "H", value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub height: Option<u32>,
    /// Rays per pixel (overrides the camera's; default 100).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Mirror-reflection bounces (overrides the camera's; default 3).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(0..=64))]
    pub bounces: Option<u32>,
    /// Render threads (overrides the camera's; default all CPUs; above 32 is clamped to 32).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub threads: Option<u32>,
    /// Print nothing but errors and warnings.
    #[arg(short, long)]
    pub quiet: bool,
    /// Print time per stage and rays by kind.
    #[arg(long)]
    pub stats: bool,
}

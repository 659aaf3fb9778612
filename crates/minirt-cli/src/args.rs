//! The command line: subcommands and their flags, parsed by clap. Values are
//! range-checked here, so a bad flag is a usage error (exit status 2) before
//! any scene is read.

use clap::{Args, Parser, Subcommand};
use minirt::format::identifiers::edit_distance;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// Exact CPU ray tracer for .rt (miniRT) scene files.
#[derive(Debug, Parser)]
#[command(name = "minirt", version, about)]
#[command(after_help = "Exit status: 0 success, 1 the scene has errors, 2 bad command line, \
3 the output could not be written, 130 interrupted.\n\n`minirt SCENE.rt` is `minirt view SCENE.rt` when a display is available (and no render-only flag \
is given), else `minirt render SCENE.rt`.")]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The names that start a subcommand (or ask clap for help or the version).
const COMMAND_WORDS: &[&str] = &["check", "render", "view", "help", "-h", "--help", "-V", "--version"];

/// The subcommands a misspelt first word is compared with.
const COMMAND_NAMES: &[&str] = &["check", "render", "view", "help"];

/// A first word this far (in edits) from a command name is taken for a misspelling of it.
const MAX_MISSPELLING: usize = 2;

/// The command a first argument that is no command seems to misspell: one
/// that is not a flag, not an existing path, has no `.rt` extension and no
/// path separator, and is within two edits of `check`, `render`, `view` or
/// `help` (`rendr` → `render`). Anything else is left to be read as a scene.
pub fn misspelt_command(args: &[OsString]) -> Option<(String, &'static str)> {
    let first = args.get(1)?.to_str()?;
    let path = Path::new(first);
    let looks_like_a_path = first.starts_with('-')
        || COMMAND_WORDS.contains(&first)
        || first.contains('/')
        || first.contains(std::path::MAIN_SEPARATOR)
        || path.extension().is_some_and(|e| e.eq_ignore_ascii_case("rt"))
        || path.exists();
    if looks_like_a_path {
        return None;
    }
    let typed = first.to_ascii_lowercase();
    COMMAND_NAMES
        .iter()
        .map(|&name| (edit_distance(&typed, name), name))
        .filter(|&(distance, _)| distance <= MAX_MISSPELLING)
        .min_by_key(|&(distance, _)| distance)
        .map(|(_, name)| (first.to_string(), name))
}

/// Flags only `render` knows: with one of them, a bare scene is always rendered to a file.
const RENDER_ONLY_FLAGS: &[&str] = &["-o", "--output", "--width", "--height", "-q", "--quiet", "--stats"];

/// Which subcommand a bare `minirt SCENE.rt …` became.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DefaultCommand {
    /// The first argument was a subcommand (or help): nothing inserted.
    Explicit,
    /// `view` was inserted: a display is available.
    View,
    /// `render` was inserted because a render-only flag was given.
    Render,
    /// `render` was inserted because there is no display to view on.
    RenderWithoutDisplay,
}

/// `minirt SCENE.rt …` means `minirt view SCENE.rt …` when a display is
/// available and no render-only flag is given, else `minirt render SCENE.rt …`:
/// inserts the subcommand when the first argument is not one (or a help/version flag).
pub fn with_default_command(mut args: Vec<OsString>, display_available: bool) -> (Vec<OsString>, DefaultCommand) {
    let first = args.get(1).and_then(|a| a.to_str());
    if args.len() <= 1 || first.is_some_and(|a| COMMAND_WORDS.contains(&a)) {
        return (args, DefaultCommand::Explicit);
    }
    let render_only = args.iter().skip(1).filter_map(|a| a.to_str()).any(|arg| {
        RENDER_ONLY_FLAGS
            .iter()
            .any(|flag| arg == *flag || (flag.starts_with("--") && arg.starts_with(&format!("{flag}="))))
    });
    let choice = match (render_only, display_available) {
        (true, _) => DefaultCommand::Render,
        (false, true) => DefaultCommand::View,
        (false, false) => DefaultCommand::RenderWithoutDisplay,
    };
    let word = if choice == DefaultCommand::View {
        "view"
    } else {
        "render"
    };
    args.insert(1, OsString::from(word));
    (args, choice)
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scene: print its errors and warnings and a one-line summary.
    Check(CheckArgs),
    /// Render a scene to a PNG, PPM or EXR file.
    Render(RenderArgs),
    /// Open a live window on a scene: progressive render, fly the camera, reload on save.
    #[command(after_help = VIEW_KEYS)]
    View(ViewArgs),
}

/// The keys of `minirt view`, for its `--help`.
pub const VIEW_KEYS: &str = "Keys:\n  W/A/S/D          move forward / left / back / right\n  \
Q/E, Shift/Space  move down / up\n  arrows, left drag look around\n  wheel            move forward / back\n  \
+ / -            larger / smaller steps\n  R                reset the camera to the scene's\n  \
C                print the camera as a `C` line\n  Ctrl+S or P      save the picture as SCENE.png in the current directory\n  \
Escape, close    quit\n\nThe window reloads the scene when the file or its textures change; a broken save keeps \
the last good picture and prints the errors. Without a display, `minirt view` exits with status 2.";

/// `minirt view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    #[command(flatten)]
    pub trace: TraceArgs,
}

/// The samples, bounces and threads flags of `render` and `view`.
#[derive(Debug, Args, Clone, Copy)]
pub struct TraceArgs {
    /// Rays per pixel (overrides the camera's; default 100).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Mirror-reflection bounces (overrides the camera's; default 3).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(0..=64))]
    pub bounces: Option<u32>,
    /// Render threads (overrides the camera's; default all CPUs; above 32 is clamped to 32).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub threads: Option<u32>,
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
    #[command(flatten)]
    pub trace: TraceArgs,
    /// Print nothing but errors and warnings.
    #[arg(short, long)]
    pub quiet: bool,
    /// Print time per stage and rays by kind.
    #[arg(long)]
    pub stats: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(args: &[&str]) -> Vec<OsString> {
        args.iter().map(OsString::from).collect()
    }

    #[test]
    fn a_bare_scene_views_only_with_a_display_and_no_render_flags() {
        let (args, choice) = with_default_command(words(&["minirt", "a.rt"]), true);
        assert_eq!(
            (args, choice),
            (words(&["minirt", "view", "a.rt"]), DefaultCommand::View)
        );
        let (args, choice) = with_default_command(words(&["minirt", "a.rt"]), false);
        assert_eq!(args, words(&["minirt", "render", "a.rt"]));
        assert_eq!(choice, DefaultCommand::RenderWithoutDisplay);
        let (args, choice) = with_default_command(words(&["minirt", "a.rt", "--output=x.png"]), true);
        assert_eq!(
            (args[1].clone(), choice),
            (OsString::from("render"), DefaultCommand::Render)
        );
        let (args, choice) = with_default_command(words(&["minirt", "check", "a.rt"]), true);
        assert_eq!(
            (args, choice),
            (words(&["minirt", "check", "a.rt"]), DefaultCommand::Explicit)
        );
        assert_eq!(
            with_default_command(words(&["minirt"]), true).1,
            DefaultCommand::Explicit
        );
    }

    #[test]
    fn a_word_close_to_a_command_is_a_misspelling_unless_it_names_a_file() {
        let misspelt = |first: &str| misspelt_command(&words(&["minirt", first, "x.rt"])).map(|(_, name)| name);
        assert_eq!(misspelt("rendr"), Some("render"));
        assert_eq!(misspelt("chek"), Some("check"));
        assert_eq!(misspelt("veiw"), Some("view"));
        assert_eq!(misspelt("Hepl"), Some("help"));
        assert_eq!(misspelt("render"), None, "a command is no misspelling");
        assert_eq!(misspelt("frobnicate"), None, "too far from every command");
        assert_eq!(misspelt("rendr.rt"), None, "a scene name");
        assert_eq!(misspelt("scenes/rendr"), None, "a path");
        assert_eq!(misspelt("--rendr"), None, "a flag is clap's business");
        assert_eq!(misspelt_command(&words(&["minirt"])), None);
        let dir = std::env::temp_dir().join(format!("minirt-args-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let file = dir.join("chekc");
        std::fs::write(&file, "").expect("file written");
        let existing = file.to_string_lossy().into_owned();
        assert_eq!(misspelt(&existing), None, "an existing file is a scene");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

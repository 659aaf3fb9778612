//! The command line: subcommands and their flags, parsed by clap. Values are
//! range-checked here, so a bad flag is a usage error (exit status 2) before
//! any scene is read.

use crate::window_support::WindowSupport;
use clap::{Args, Parser, Subcommand};
use minirt::diagnostic::suggest;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// The exit statuses, for the help of `minirt` and `minirt render`.
macro_rules! exit_status {
    () => {
        "Exit status: 0 success, 1 the scene has errors (or warnings, with --strict),\n\
         2 bad command line, 3 the output could not be written, 130 interrupted."
    };
}

/// Exact CPU ray tracer for .rt (miniRT) scene files.
#[derive(Debug, Parser)]
#[command(name = "minirt", version)]
#[command(override_usage = "minirt check|render|view [FLAGS] SCENE.rt\n       \
minirt SCENE.rt [FLAGS]\n       minirt lsp\n       minirt help [COMMAND]")]
#[command(after_help = concat!(
    "Run `minirt help COMMAND` or `minirt COMMAND --help` to see a command's flags.\n\n",
    "`minirt SCENE.rt` is `minirt view SCENE.rt` when a display is available\n",
    "(and no render-only flag is given), else `minirt render SCENE.rt`; always\n",
    "`render` in a build without window support (cargo feature `view`).\n\n",
    exit_status!(),
))]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The names that start a subcommand (or ask clap for help or the version).
const COMMAND_WORDS: &[&str] = &[
    "check",
    "render",
    "view",
    "lsp",
    "help",
    "-h",
    "--help",
    "-V",
    "--version",
];

/// The subcommands a misspelt first word is compared with.
const COMMAND_NAMES: &[&str] = &["check", "render", "view", "lsp", "help"];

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
    suggest::closest(&typed, COMMAND_NAMES.iter().copied(), MAX_MISSPELLING).map(|name| (first.to_string(), name))
}

/// Flags only `render` knows: with one of them, a bare scene is always rendered to a file.
const RENDER_ONLY_FLAGS: &[&str] = &[
    "-o", "--output", "--width", "--height", "-q", "--quiet", "--stats", "--orbit", "--frames", "--pivot", "--frame",
    "--fps",
];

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
    /// `render` was inserted because this build has no viewer.
    RenderWithoutWindowSupport,
}

impl DefaultCommand {
    /// What to say on stderr before rendering instead of viewing, if anything.
    pub fn note(self) -> Option<&'static str> {
        match self {
            DefaultCommand::RenderWithoutDisplay => Some(
                "note: no display (DISPLAY and WAYLAND_DISPLAY unset): rendering to a file instead of opening a window",
            ),
            DefaultCommand::RenderWithoutWindowSupport => {
                Some("note: this minirt was built without window support (cargo feature `view`): rendering to a file")
            }
            DefaultCommand::Explicit | DefaultCommand::View | DefaultCommand::Render => None,
        }
    }
}

/// `minirt SCENE.rt …` means `minirt view SCENE.rt …` when a window can be
/// opened and no render-only flag is given, else `minirt render SCENE.rt …`:
/// inserts the subcommand when the first argument is not one (or a help/version flag).
pub fn with_default_command(mut args: Vec<OsString>, window: WindowSupport) -> (Vec<OsString>, DefaultCommand) {
    let first = args.get(1).and_then(|a| a.to_str());
    if args.len() <= 1 || first.is_some_and(|a| COMMAND_WORDS.contains(&a)) {
        return (args, DefaultCommand::Explicit);
    }
    let render_only = args.iter().skip(1).filter_map(|a| a.to_str()).any(|arg| {
        RENDER_ONLY_FLAGS
            .iter()
            .any(|flag| arg == *flag || (flag.starts_with("--") && arg.starts_with(&format!("{flag}="))))
    });
    let choice = match (render_only, window) {
        (true, _) => DefaultCommand::Render,
        (false, WindowSupport::Available) => DefaultCommand::View,
        (false, WindowSupport::NoDisplay) => DefaultCommand::RenderWithoutDisplay,
        (false, WindowSupport::NotBuilt) => DefaultCommand::RenderWithoutWindowSupport,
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
    #[command(after_help = exit_status!())]
    Render(RenderArgs),
    /// Open a live window on a scene: progressive render, fly the camera, reload on save.
    #[command(after_help = VIEW_KEYS)]
    View(ViewArgs),
    /// Run the language server for editors (Language Server Protocol on stdin/stdout)
    ///
    /// Errors as you type (those of `minirt check`), field docs on hover,
    /// completion of identifiers, names and paths, go to definition,
    /// rename, outline, color swatches, quick fixes and formatting. Your
    /// editor starts it; docs/editors.md has the set-ups for VS Code,
    /// Neovim, Helix and Emacs.
    #[command(verbatim_doc_comment)]
    Lsp(LspArgs),
}

/// `minirt lsp`.
#[derive(Debug, Args)]
pub struct LspArgs {
    /// Talk over stdin and stdout (the only way; accepted for clients that pass it)
    #[arg(long)]
    pub stdio: bool,
}

/// The keys of `minirt view`, for its `--help`.
pub const VIEW_KEYS: &str = "Keys:\n  W/A/S/D          move forward / left / back / right\n  \
Q/E, Shift/Space  move down / up\n  arrows, left drag look around\n  wheel            move forward / back\n  \
+ / -            larger / smaller steps\n  R                reset the camera to the scene's\n  \
C                print the camera as a `C` line (exact: pasted into the scene, it renders this view)\n  \
Ctrl+S or P      save the picture as SCENE.png in the current directory (SCENE-2.png, ... if taken)\n  \
Escape, close    quit\n\nThe window reloads the scene when the file or its textures change; a broken save keeps \
the last good picture and prints the errors. Without a display, or in a build without window support \
(cargo feature `view`), `minirt view` exits with status 2.";

/// `minirt view`.
#[derive(Debug, Args)]
pub struct ViewArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    #[command(flatten)]
    pub trace: TraceArgs,
    /// Print the preview's frame rate after each camera move
    ///
    /// When the camera stops moving (a drag, held keys, the wheel), print
    /// `moving: N coarse frames in T s, F per second; M ms to render each`:
    /// the coarse previews the window showed during the move.
    #[arg(long, verbatim_doc_comment)]
    pub stats: bool,
}

/// How a render is computed: the `--mode` flag's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModeArg {
    /// The classic miniRT look: Phong shading, hard shadows, mirrors
    Classic,
    /// Physically based path tracing: soft shadows, glass, metal, light bouncing between surfaces
    Path,
}

impl ModeArg {
    /// The library's mode.
    pub fn mode(self) -> minirt::scene::RenderMode {
        match self {
            ModeArg::Classic => minirt::scene::RenderMode::Classic,
            ModeArg::Path => minirt::scene::RenderMode::Path,
        }
    }
}

/// The samples, bounces, mode and threads flags of `render` and `view`.
#[derive(Debug, Args, Clone, Copy)]
pub struct TraceArgs {
    /// classic or path (replaces the scene's; default classic, path with a PT line)
    ///
    /// classic: the Phong look of miniRT, hard shadows from point lights,
    /// mirrors. path: a physically based path tracer (light bouncing
    /// between surfaces, soft shadows from sphere lights, glass, metal,
    /// emission); it needs more samples to look clean (hundreds), and
    /// writes sRGB-encoded PNG/PPM and linear EXR.
    #[arg(long, value_name = "MODE", verbatim_doc_comment)]
    pub mode: Option<ModeArg>,
    /// Rays per pixel, 1-4096 (replaces the camera's; default 100)
    ///
    /// Replaces the samples field of the camera line; without either,
    /// 100. More samples smooth edges and textures; 1 shoots one ray
    /// through the centre of each pixel.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    #[arg(value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub samples: Option<u32>,
    /// Mirror reflections (path mode: scattering events) followed, 0-64 (default: the camera's, else 3)
    ///
    /// Replaces the bounces field of the camera line; without either, 3.
    /// Classic mode: 0 turns reflections off (mirrors show only their own
    /// color). Path mode: the scattering events after the first hit (0 is
    /// direct light only).
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    #[arg(value_parser = clap::value_parser!(u32).range(0..=64))]
    pub bounces: Option<u32>,
    /// Render threads, 1-32 (default: the camera's, at most one per CPU)
    ///
    /// Used as given, up to 32 (more is reduced to 32 with a warning).
    /// Without this flag the camera line's threads field is used, but no
    /// more threads than the machine has CPUs; without either, one per
    /// CPU. The thread count never changes the picture.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    #[arg(value_parser = at_least_one)]
    pub threads: Option<u32>,
}

/// Flags shared by every command that reads a scene.
#[derive(Debug, Args, Clone)]
pub struct SceneArgs {
    /// The scene file to read
    ///
    /// Texture, bump map and mesh paths in it are looked up beside it,
    /// then in the current directory. A name not ending in .rt is read
    /// anyway, with a warning.
    #[arg(value_name = "SCENE.rt", verbatim_doc_comment)]
    pub scene: PathBuf,
    /// Use the N-th camera of the scene (default: the first)
    ///
    /// For scenes with several old-style `c` lines, numbered from 1 in
    /// file order; N above the number of cameras is an error.
    #[arg(long, value_name = "N", verbatim_doc_comment)]
    #[arg(value_parser = at_least_one)]
    pub camera: Option<u32>,
    /// Treat warnings as errors: report them and stop (exit status 1)
    ///
    /// Warnings are things the renderer works around: FOV 180, threads
    /// above 32, rounded color components, a file name not ending in
    /// .rt, a texture that cannot show. Without --strict they are
    /// printed and the command goes on.
    #[arg(long, verbatim_doc_comment)]
    pub strict: bool,
}

/// Parses a count that starts at 1 (`--threads`, `--camera`), saying so
/// when it is 0 (clap prints `invalid value '0' for '--threads <N>': …`).
fn at_least_one(text: &str) -> Result<u32, String> {
    match text.parse::<u32>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(count) => Ok(count),
        Err(error) if *error.kind() == std::num::IntErrorKind::PosOverflow => Err("is far too large".into()),
        Err(_) => Err("must be a whole number, at least 1".into()),
    }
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
    /// Output file: .png, .ppm or .exr (default: SCENE.png here)
    ///
    /// The extension picks the format: .png (8-bit sRGB), .ppm (binary
    /// P6) or .exr (linear 32-bit float). Default: the scene file's name
    /// with .png, in the current directory. The picture is written under
    /// a temporary name beside OUT and renamed when complete, so a failed
    /// or interrupted render leaves no file; an unwritable OUT is
    /// reported before the scene is read (exit status 3).
    /// With --orbit: a name with a frame number (out_%04d.png, one file
    /// per frame; default SCENE_%04d.png) or a .gif (one animated GIF).
    #[arg(short, long, value_name = "OUT", verbatim_doc_comment)]
    pub output: Option<PathBuf>,
    /// Picture width in pixels, 1-16384 (replaces R's; default 1200)
    ///
    /// Replaces the width of the scene's `R` line (1200 without one).
    /// Without --height, the height follows R's aspect ratio (1200x800
    /// without R), so the framing stays the same: --width 480 on a
    /// 1200x800 scene gives 480x320. With --width or --height, an `R`
    /// larger than 16384 is accepted. The camera's FOV is horizontal:
    /// giving both flags with another aspect ratio than R's shows more
    /// or less above and below.
    #[arg(long, value_name = "W", verbatim_doc_comment)]
    #[arg(value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub width: Option<u32>,
    /// Picture height in pixels, 1-16384 (replaces R's; default 800)
    ///
    /// Replaces the height of the scene's `R` line (800 without one).
    /// Without --width, the width follows R's aspect ratio (1200x800
    /// without R): --height 320 on a 1200x800 scene gives 480x320.
    #[arg(long, value_name = "H", verbatim_doc_comment)]
    #[arg(value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub height: Option<u32>,
    #[command(flatten)]
    pub trace: TraceArgs,
    #[command(flatten)]
    pub orbit: OrbitArgs,
    /// Print nothing but errors and warnings
    ///
    /// No progress bar and no final line. (The bar is only drawn when
    /// stderr is a terminal.)
    #[arg(short, long, verbatim_doc_comment)]
    pub quiet: bool,
    /// Also print time per stage, rays by kind and threads
    ///
    /// After the final line: the time to read, prepare, render and write,
    /// the camera, shadow and mirror rays traced, rays per second, and
    /// the threads used (and why, when the scene asked for more).
    #[arg(long, verbatim_doc_comment)]
    pub stats: bool,
}

/// The turntable flags of `minirt render`.
#[derive(Debug, Args, Clone, Copy)]
pub struct OrbitArgs {
    /// Render a turntable: the camera turned by DEGREES about the vertical
    ///
    /// Needs --frames N. Frame k (from 0) is the scene's camera turned by
    /// DEGREES·k/N about the vertical (+Y) axis through the pivot, its
    /// position and its direction both, so it keeps looking at the pivot
    /// (360 in N frames loops without repeating frame 0). Positive turns
    /// +Z towards +X. Each frame is the picture `minirt render` makes of
    /// the scene with that frame's camera. Write the frames with
    /// -o out_%04d.png (one file each) or -o orbit.gif (one GIF).
    #[arg(long, value_name = "DEGREES", verbatim_doc_comment, requires = "frames")]
    #[arg(allow_negative_numbers = true, value_parser = finite_degrees)]
    pub orbit: Option<f64>,
    /// Frames of the --orbit, 1-100000
    #[arg(long, value_name = "N", requires = "orbit")]
    #[arg(value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub frames: Option<u32>,
    /// The point the --orbit turns about (default: on the camera's axis, by the objects' centre)
    ///
    /// Default: the point on the camera's viewing axis nearest to the
    /// centre of the bounding box of the scene's objects (planes left
    /// out); a scene of planes alone needs --pivot.
    #[arg(long, value_name = "X,Y,Z", verbatim_doc_comment, requires = "orbit")]
    #[arg(allow_hyphen_values = true, value_parser = point)]
    pub pivot: Option<[f64; 3]>,
    /// Render only frame K (from 0) of the --orbit, for job arrays
    ///
    /// Written to the -o name with K as its frame number (out_%04d.png
    /// → out_0007.png for K = 7), the same picture as frame K of the
    /// whole orbit.
    #[arg(long, value_name = "K", verbatim_doc_comment, requires = "orbit")]
    pub frame: Option<u32>,
    /// Frames per second of an --orbit GIF, 1-100 (default 24)
    ///
    /// GIF counts time in hundredths of a second: frame times are
    /// rounded so that they add up to the right total (24 fps: 4, 4, 5,
    /// 4, 4, 4, ... hundredths, 100 in 24 frames). Browsers show delays
    /// under 2 hundredths (above 50 fps) slower.
    #[arg(long, value_name = "FPS", verbatim_doc_comment, requires = "orbit")]
    #[arg(value_parser = clap::value_parser!(u32).range(1..=100))]
    pub fps: Option<u32>,
}

/// An angle in degrees: any finite number.
fn finite_degrees(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(degrees) if degrees.is_finite() => Ok(degrees),
        _ => Err("must be a finite number of degrees, such as 360 or -90".into()),
    }
}

/// A point `x,y,z`, as in a scene file.
fn point(text: &str) -> Result<[f64; 3], String> {
    let usage = || "must be three finite numbers x,y,z, such as 0,1.5,-2".to_string();
    let numbers: Vec<f64> = text
        .split(',')
        .map(|part| part.trim().parse::<f64>().ok().filter(|n| n.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(usage)?;
    numbers.try_into().map_err(|_| usage())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(args: &[&str]) -> Vec<OsString> {
        args.iter().map(OsString::from).collect()
    }

    #[test]
    fn a_bare_scene_views_only_with_a_display_and_no_render_flags() {
        let available = WindowSupport::decide(true, true);
        let (args, choice) = with_default_command(words(&["minirt", "a.rt"]), available);
        assert_eq!(
            (args, choice),
            (words(&["minirt", "view", "a.rt"]), DefaultCommand::View)
        );
        let no_display = WindowSupport::decide(true, false);
        let (args, choice) = with_default_command(words(&["minirt", "a.rt"]), no_display);
        assert_eq!(args, words(&["minirt", "render", "a.rt"]));
        assert_eq!(choice, DefaultCommand::RenderWithoutDisplay);
        let (args, choice) = with_default_command(words(&["minirt", "a.rt", "--output=x.png"]), available);
        assert_eq!(
            (args[1].clone(), choice),
            (OsString::from("render"), DefaultCommand::Render)
        );
        let (args, choice) = with_default_command(words(&["minirt", "check", "a.rt"]), available);
        assert_eq!(
            (args, choice),
            (words(&["minirt", "check", "a.rt"]), DefaultCommand::Explicit)
        );
        assert_eq!(
            with_default_command(words(&["minirt"]), available).1,
            DefaultCommand::Explicit
        );
    }

    #[test]
    fn a_build_without_window_support_always_renders_a_bare_scene_and_says_why() {
        for display in [true, false] {
            let window = WindowSupport::decide(false, display);
            let (args, choice) = with_default_command(words(&["minirt", "a.rt"]), window);
            assert_eq!(args, words(&["minirt", "render", "a.rt"]));
            assert_eq!(choice, DefaultCommand::RenderWithoutWindowSupport);
            let note = choice.note().expect("a note");
            assert!(note.contains("without window support"), "{note}");
        }
        let window = WindowSupport::decide(false, true);
        let (args, choice) = with_default_command(words(&["minirt", "view", "a.rt"]), window);
        assert_eq!(
            (args[1].clone(), choice),
            (OsString::from("view"), DefaultCommand::Explicit)
        );
        assert_eq!(DefaultCommand::View.note(), None);
        assert_eq!(DefaultCommand::Render.note(), None);
    }

    #[test]
    fn pivots_are_three_finite_numbers_and_angles_finite() {
        assert_eq!(point("0,1.5,-2"), Ok([0.0, 1.5, -2.0]));
        assert_eq!(point(" 1, 2 ,3"), Ok([1.0, 2.0, 3.0]));
        for bad in ["1,2", "1,2,3,4", "a,b,c", "1,inf,0", ""] {
            assert!(point(bad).is_err(), "{bad}");
        }
        assert_eq!(finite_degrees("-90"), Ok(-90.0));
        assert!(finite_degrees("NaN").is_err());
        assert!(finite_degrees("full").is_err());
    }

    #[test]
    fn counts_start_at_one() {
        assert_eq!(at_least_one("0"), Err("must be at least 1".into()));
        assert_eq!(at_least_one("1"), Ok(1));
        assert_eq!(at_least_one("36"), Ok(36));
        assert!(at_least_one("two").is_err());
        assert!(at_least_one("-1").is_err());
        assert!(at_least_one("99999999999").is_err());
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

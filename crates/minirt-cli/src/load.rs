//! Reading the scene a command names, and reporting its problems: errors stop
//! the command (exit status 1), warnings are printed and the command goes on,
//! unless `--strict` makes them errors.

use crate::args::SceneArgs;
use crate::exit::{Failure, SCENE_ERRORS};
use crate::report;
use minirt::scene::{FileLoader, LoadOptions, SizeOverride};
use minirt::Scene;

/// Why a scene cannot be used: the report to print (`Error`, then every
/// problem) and how many errors and warnings it lists (with `--strict`,
/// warnings are counted as errors, as they are printed).
#[derive(Debug)]
pub struct SceneProblems {
    /// `Error` on its own line, then every diagnostic, each ending in a newline.
    pub report: String,
    /// Problems printed as errors.
    pub errors: usize,
    /// Problems printed as warnings.
    pub warnings: usize,
}

/// Reads and resolves the scene of `args`, printing warnings to stderr.
pub fn load_scene(args: &SceneArgs) -> Result<Scene, Failure> {
    load_scene_sized(args, SizeOverride::default())
}

/// Like [`load_scene`], for a render at `size` instead of the scene's `R`
/// (so an `R` above the size limit is no error).
pub fn load_scene_sized(args: &SceneArgs, size: SizeOverride) -> Result<Scene, Failure> {
    read_scene(args, size)
        .map(|(scene, _)| scene)
        .map_err(|problems| Failure::new(SCENE_ERRORS, problems.report))
}

/// Like [`load_scene_sized`], keeping the counts: of the problems of a
/// failure, of the warnings printed on success.
pub fn read_scene(args: &SceneArgs, size: SizeOverride) -> Result<(Scene, usize), SceneProblems> {
    let loader = FileLoader::for_scene_file(&args.scene);
    let options = LoadOptions {
        camera: args.camera.map(|n| n as usize - 1),
        loader: &loader,
        size_override: size,
    };
    let loaded = Scene::from_file_with(&args.scene, options).map_err(|error| {
        let counts = error.counts();
        let (errors, warnings) = if args.strict {
            (counts.total(), 0)
        } else {
            (counts.errors, counts.warnings)
        };
        SceneProblems {
            report: report::failure(&error, args.strict),
            errors,
            warnings,
        }
    })?;
    if !loaded.warnings.is_empty() {
        if args.strict {
            let error = loaded.warnings_as_error();
            return Err(SceneProblems {
                report: report::failure(&error, true),
                errors: error.counts().total(),
                warnings: 0,
            });
        }
        eprint!(
            "{}",
            report::warnings(&loaded.file, &loaded.source, &loaded.warnings, false)
        );
    }
    // The warnings listed and those left out of the list alike.
    Ok((loaded.scene, loaded.warnings.len() + loaded.omitted_warnings))
}

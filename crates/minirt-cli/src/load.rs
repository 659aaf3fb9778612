//! Reading the scene a command names, and reporting its problems: errors stop
//! the command (exit status 1), warnings are printed and the command goes on,
//! unless `--strict` makes them errors.

use crate::args::SceneArgs;
use crate::exit::{Failure, SCENE_ERRORS};
use crate::report;
use minirt::scene::{FileLoader, LoadOptions, SizeOverride};
use minirt::Scene;

/// Reads and resolves the scene of `args`, printing warnings to stderr.
pub fn load_scene(args: &SceneArgs) -> Result<Scene, Failure> {
    load_scene_sized(args, SizeOverride::default())
}

/// Like [`load_scene`], for a render at `size` instead of the scene's `R`
/// (so an `R` above the size limit is no error).
pub fn load_scene_sized(args: &SceneArgs, size: SizeOverride) -> Result<Scene, Failure> {
    let loader = FileLoader::for_scene_file(&args.scene);
    let options = LoadOptions {
        camera: args.camera.map(|n| n as usize - 1),
        loader: &loader,
        size_override: size,
    };
    let scene = Scene::from_file_with(&args.scene, options)
        .map_err(|error| Failure::new(SCENE_ERRORS, report::format_failure(&error)))?;
    if !scene.warnings.is_empty() {
        let file = args.scene.display().to_string();
        let source = std::fs::read_to_string(&args.scene).unwrap_or_default();
        let text = report::format_diagnostics(&file, &source, &scene.warnings, args.strict);
        if args.strict {
            return Err(Failure::new(SCENE_ERRORS, format!("Error\n{text}")));
        }
        eprint!("{text}");
    }
    Ok(scene)
}

//! Checking a scene as `minirt check` does: parse and resolve with its
//! textures and models read through the caller's loader, every error and
//! warning listed in file order (the first
//! [`MAX_LISTED_DIAGNOSTICS`](minirt::diagnostic::MAX_LISTED_DIAGNOSTICS)),
//! the others counted.

use minirt::diagnostic::Counts;
use minirt::scene::{extension_warning, AssetLoader, LoadOptions, Scene};
use minirt::Diagnostic;
use std::path::Path;

/// What checking a scene found.
#[derive(Debug, Clone, Default)]
pub struct Check {
    /// The problems listed, in file order.
    pub diagnostics: Vec<Diagnostic>,
    /// The problems found beyond those listed, only counted.
    pub omitted: Counts,
}

impl Check {
    /// True when the scene has an error.
    pub fn has_errors(&self) -> bool {
        self.omitted.errors > 0 || self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Checks scene `text`, the file at `path` when it has one (for the
/// warning of a name not ending in `.rt`), reading its files through `loader`.
pub fn check(text: &str, path: Option<&Path>, loader: &dyn AssetLoader) -> Check {
    let name = path.map_or_else(|| "scene.rt".to_string(), |p| p.display().to_string());
    let options = LoadOptions {
        loader,
        ..LoadOptions::default()
    };
    let mut check = match Scene::from_str_with(text, &name, options) {
        Ok(loaded) => Check {
            diagnostics: loaded.warnings,
            omitted: Counts {
                errors: 0,
                warnings: loaded.omitted_warnings,
            },
        },
        Err(error) => Check {
            diagnostics: error.diagnostics,
            omitted: error.omitted,
        },
    };
    if let Some(warning) = path.and_then(extension_warning) {
        check.diagnostics.insert(0, warning);
        if check.diagnostics.len() > minirt::diagnostic::MAX_LISTED_DIAGNOSTICS {
            if let Some(last) = check.diagnostics.pop() {
                match last.severity {
                    minirt::Severity::Error => check.omitted.errors += 1,
                    minirt::Severity::Warning => check.omitted.warnings += 1,
                }
            }
        }
    }
    check
}

#[cfg(test)]
mod tests {
    use super::*;
    use minirt::{DiagnosticKind, MemoryLoader, NoAssets};

    #[test]
    fn errors_and_warnings_are_those_of_the_library() {
        let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 180\nsph 1\n";
        let found = check(text, None, &NoAssets);
        let kinds: Vec<DiagnosticKind> = found.diagnostics.iter().map(|d| d.kind).collect();
        assert_eq!(kinds, [DiagnosticKind::FovClamped, DiagnosticKind::UnknownIdentifier]);
        assert!(found.has_errors());
    }

    #[test]
    fn a_file_not_named_rt_is_warned_about_first() {
        let text = "A 0.2 255,255,255\nC 0,0,-5 0,0,1 70\nsp 0,0,0 1 9,9,9\n";
        let found = check(text, Some(Path::new("scene.txt")), &MemoryLoader::new());
        assert_eq!(found.diagnostics.len(), 1);
        assert_eq!(found.diagnostics[0].kind, DiagnosticKind::FileExtension);
        assert!(!found.has_errors());
        assert!(check(text, Some(Path::new("a.rt")), &NoAssets).diagnostics.is_empty());
    }

    #[test]
    fn many_problems_are_cut_and_counted() {
        let text = "sph 1\n".repeat(60);
        let found = check(&text, Some(Path::new("x.txt")), &NoAssets);
        assert_eq!(found.diagnostics.len(), minirt::diagnostic::MAX_LISTED_DIAGNOSTICS);
        assert_eq!(
            found.diagnostics.len() + found.omitted.total(),
            60 + 3,
            "and no A, no C"
        );
    }
}

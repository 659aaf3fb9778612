//! The stages import one way: `diagnostic` (spans, kinds, suggestions) and
//! `mesh` (triangle storage, the OBJ reader) are leaves, the parse stage
//! (`format/`) builds on them alone, the resolve stage (`scene/`) on those. A `use` pointing the other way is a seam coming
//! apart, so this reads the sources and says which file holds it.

use std::path::{Path, PathBuf};

/// Every `.rs` file under `src/<module>`.
fn sources(module: &str) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut folders = vec![Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(module)];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("source folder").flatten() {
            let path = entry.path();
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                found.push(path);
            }
        }
    }
    assert!(!found.is_empty(), "no sources under src/{module}");
    found
}

/// The lines of `module`'s files (comments left out) that name `crate::<other>`
/// for an `other` not in `allowed`.
fn imports_outside(module: &str, allowed: &[&str]) -> Vec<String> {
    let mut wrong = Vec::new();
    for path in sources(module) {
        let text = std::fs::read_to_string(&path).expect("readable source");
        for (number, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            for (at, _) in line.match_indices("crate::") {
                let named = line[at + "crate::".len()..]
                    .split(|c: char| !c.is_alphanumeric() && c != '_')
                    .next()
                    .unwrap_or("");
                if !allowed.contains(&named) {
                    wrong.push(format!("{}:{}: {}", path.display(), number + 1, line.trim()));
                }
            }
        }
    }
    wrong
}

#[test]
fn diagnostics_import_nothing_else_of_the_crate() {
    assert_eq!(imports_outside("diagnostic", &["diagnostic"]), Vec::<String>::new());
}

#[test]
fn meshes_import_nothing_else_of_the_crate() {
    assert_eq!(imports_outside("mesh", &["mesh"]), Vec::<String>::new());
}

#[test]
fn the_parse_stage_imports_only_diagnostics_and_meshes() {
    assert_eq!(
        imports_outside("format", &["diagnostic", "mesh", "format"]),
        Vec::<String>::new()
    );
}

#[test]
fn the_resolve_stage_imports_only_the_parse_stage_diagnostics_and_meshes() {
    assert_eq!(
        imports_outside("scene", &["diagnostic", "format", "mesh", "scene"]),
        Vec::<String>::new()
    );
}

#[test]
fn the_parse_stage_is_usable_alone() {
    let mut diagnostics = minirt::diagnostic::Diagnostics::new();
    let desc = minirt::format::parse("A 0.2 255,255,255\nsp 0,0,0 2 10,20,30\nsph 1\n", &mut diagnostics);
    assert_eq!(desc.ambients.len(), 1);
    assert_eq!(desc.objects[0].color.value, minirt::format::Rgb([10, 20, 30]));
    let kinds: Vec<_> = diagnostics.iter().map(|d| d.kind).collect();
    assert_eq!(kinds, [minirt::DiagnosticKind::UnknownIdentifier]);
}

#[test]
fn scene_rgb_is_the_same_type_as_format_rgb() {
    let written: minirt::format::Rgb = minirt::scene::Rgb::WHITE;
    assert_eq!(written, minirt::scene::Rgb([255, 255, 255]));
}

/// The methods that call the platform's maths library, whose last bit
/// differs between glibc and the browser build's (see `src/maths.rs`).
const PLATFORM_MATHS: [&str; 14] = [
    ".atan2(",
    ".atan(",
    ".acos(",
    ".asin(",
    ".powf(",
    ".tan(",
    ".sin(",
    ".cos(",
    ".sin_cos(",
    ".exp(",
    ".ln(",
    ".log(",
    ".cbrt(",
    ".hypot(",
];

#[test]
fn the_render_path_calls_transcendental_functions_through_maths_only() {
    let mut wrong = Vec::new();
    for module in ["geometry", "mesh", "render", "scene", "format", "io"] {
        for path in sources(module) {
            let text = std::fs::read_to_string(&path).expect("readable source");
            // Unit tests (at the end of a file, after `#[cfg(test)]`) may use std.
            let code = text.split("#[cfg(test)]\nmod tests").next().unwrap_or("");
            for (number, line) in code.lines().enumerate() {
                let line = line.split("//").next().unwrap_or("");
                if PLATFORM_MATHS.iter().any(|call| line.contains(call)) {
                    wrong.push(format!("{}:{}: {}", path.display(), number + 1, line.trim()));
                }
            }
        }
    }
    assert_eq!(
        wrong,
        Vec::<String>::new(),
        "use minirt::maths (one implementation on every target)"
    );
}

//! The stages import one way: `diagnostic` (spans, kinds, suggestions),
//! `mesh` (triangle storage, the OBJ reader), `maths` (the one
//! implementation of transcendental functions) and `extent` (each analytic
//! shape's box) are leaves, the parse stage (`format/`) builds on the first
//! two alone, the resolve stage (`scene/`) on all of them. `chunks` (text
//! cut into chunks of lines) and `threads` are ground-floor helpers that
//! import nothing of the crate, which the parse stage and `mesh` may use. A `use` pointing the other way is a seam coming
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
fn extents_maths_chunks_and_threads_import_nothing_else_of_the_crate() {
    for leaf in ["extent.rs", "maths.rs", "chunks.rs", "threads.rs"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join(leaf);
        let text = std::fs::read_to_string(&path).expect("readable source");
        assert!(!text.contains("crate::"), "{leaf} imports the crate");
    }
}

#[test]
fn meshes_import_nothing_else_of_the_crate() {
    assert_eq!(
        imports_outside("mesh", &["mesh", "chunks", "threads"]),
        Vec::<String>::new()
    );
}

#[test]
fn the_parse_stage_imports_only_diagnostics_and_meshes() {
    assert_eq!(
        imports_outside("format", &["diagnostic", "mesh", "format", "chunks", "threads"]),
        Vec::<String>::new()
    );
}

#[test]
fn the_resolve_stage_imports_only_the_parse_stage_and_the_leaves() {
    assert_eq!(
        imports_outside("scene", &["diagnostic", "extent", "format", "maths", "mesh", "scene"]),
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

/// Files of the repository under `folder` (relative to its root; or that
/// file itself) whose names end in one of `extensions`.
fn repository_files(folder: &str, extensions: &[&str]) -> Vec<PathBuf> {
    let start = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(folder);
    if start.is_file() {
        return vec![start];
    }
    let mut found = Vec::new();
    let mut folders = vec![start];
    while let Some(folder) = folders.pop() {
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            let name = entry.file_name().to_string_lossy().to_string();
            if path.is_dir() {
                if !matches!(name.as_str(), "target" | "node_modules" | "dist" | ".git") {
                    folders.push(path);
                }
            } else if extensions.iter().any(|extension| name.ends_with(extension)) {
                found.push(path);
            }
        }
    }
    found
}

#[test]
fn no_file_points_to_the_specification_outside_the_repository() {
    // Users have `docs/format.md`; the project's own specification lives
    // beside the repository, where a clone does not have it.
    let outside = concat!("FORMAT", ".md");
    let mut wrong = Vec::new();
    for folder in [
        "crates",
        "docs",
        "scenes",
        "scripts",
        "web/src",
        "web/test",
        "README.md",
    ] {
        for path in repository_files(
            folder,
            &[".rs", ".md", ".py", ".js", ".mjs", ".sh", ".rt", ".html", ".toml"],
        ) {
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            for (number, line) in text.lines().enumerate() {
                if line.contains(outside) && !line.contains("docs/format.md") {
                    wrong.push(format!("{}:{}", path.display(), number + 1));
                }
            }
        }
    }
    assert_eq!(wrong, Vec::<String>::new(), "point to docs/format.md instead");
}

#[test]
fn the_obj_line_reader_does_not_use_the_chunked_reader_built_on_it() {
    // `obj_chunks` uses the line reader's rules; `obj_read` chooses between the two.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/mesh/obj.rs");
    let text = std::fs::read_to_string(path).expect("readable source");
    let code: Vec<&str> = text
        .lines()
        .filter(|line| !line.trim_start().starts_with("//"))
        .collect();
    assert!(
        !code.iter().any(|line| line.contains("obj_chunks")),
        "obj.rs names obj_chunks"
    );
}

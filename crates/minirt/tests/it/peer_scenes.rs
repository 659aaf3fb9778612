//! The scenes of other miniRT renderers (`../shared/peer-scenes`): every
//! flomero/miniRT scene is accepted except `earth.rt` (its earth texture is
//! absent), every deliberately broken scene is refused, and the plain- and
//! old-subject scenes listed below are accepted. `UPDATE_COMPATIBILITY=1`
//! rewrites the verdict table of `docs/compatibility.md`.
//!
//! The peer scenes live outside the repository. On a fresh clone without
//! them each test prints one line saying it was skipped and passes; with
//! `MINIRT_REQUIRE_PEER_SCENES=1` (set by `.ci/run`) their absence fails.

use minirt::scene::{AssetLoader, FileLoader, LoadOptions, LoadedAsset};
use minirt::{DiagnosticKind, Scene, SceneError};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Scenes in the current or older 42 subject's syntax that must be accepted
/// (folder/path under `peer-scenes`).
const SUBJECT_SCENES: &[&str] = &[
    "Nuno-Jesus__42_miniRT/code/scenes/subject/sphere.rt",
    "Nuno-Jesus__42_miniRT/code/scenes/subject/plane.rt",
    "Nuno-Jesus__42_miniRT/code/scenes/subject/cylinder.rt",
    "Nuno-Jesus__42_miniRT/code/scenes/mandatory/snowman.rt",
    "juzzrespecter__42cc-miniRT/scenes/squares.rt",
    "juzzrespecter__42cc-miniRT/scenes/triangles.rt",
    "juzzrespecter__42cc-miniRT/scenes/cylinders.rt",
    "VictorTennekes__miniRT/testscenes/triangle.rt",
    "librity__ft_minirt/scenes/subject.rt",
    "u413-284-si__miniRT/scenes/basic_spheres.rt",
];

/// Where the peer scenes are expected: the shared folder beside the repository.
fn expected_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/peer-scenes")
}

/// The peer-scene folder, or `None` (after printing why the test is skipped)
/// when it is absent and not required. Panics when absent but required.
fn peer_root() -> Option<PathBuf> {
    let root = expected_root();
    if root.is_dir() {
        return Some(root);
    }
    let required = std::env::var_os("MINIRT_REQUIRE_PEER_SCENES").is_some_and(|v| !v.is_empty() && v != "0");
    assert!(
        !required,
        "the peer scenes are missing: expected them at {} (MINIRT_REQUIRE_PEER_SCENES is set)",
        root.display()
    );
    // Once for all the peer-scene tests, and straight to stderr: the test
    // harness would hide an `eprintln!` of a passing test.
    static SAID: std::sync::Once = std::sync::Once::new();
    SAID.call_once(|| {
        use std::io::Write as _;
        let _ = writeln!(
            std::io::stderr(),
            "skipped: the peer-scene tests, because the peer scenes are not at {} (the shared folder \
             beside the repository); set MINIRT_REQUIRE_PEER_SCENES=1 to make this a failure",
            root.display()
        );
    });
    None
}

/// Looks a path up against the scene's folder, the working directory, then
/// the root of the project the scene comes from (flomero's paths start there).
struct PeerLoader {
    beside_scene: FileLoader,
    project_root: FileLoader,
}

impl AssetLoader for PeerLoader {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        self.beside_scene.load(path).or_else(|first| {
            self.project_root
                .load(path)
                .map_err(|second| format!("{first}; {second}"))
        })
    }
}

/// One scene and what became of it.
struct Verdict {
    /// Path under `peer-scenes`.
    name: String,
    /// `Ok(warning count)` or the error.
    outcome: Result<usize, SceneError>,
}

fn read(root: &Path, scene: &Path) -> Verdict {
    let relative = scene.strip_prefix(root).unwrap_or(scene);
    let project = root.join(relative.components().next().unwrap());
    let loader = PeerLoader {
        beside_scene: FileLoader::for_scene_file(scene),
        project_root: FileLoader {
            scene_dir: Some(project),
        },
    };
    let options = LoadOptions {
        camera: None,
        loader: &loader,
        ..Default::default()
    };
    Verdict {
        name: relative.display().to_string(),
        outcome: Scene::from_file_with(scene, options).map(|s| s.warnings.len()),
    }
}

fn scenes_under(dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            scenes_under(&path, found);
        } else if path.extension().is_some_and(|e| e == "rt") {
            found.push(path);
        }
    }
}

/// Every peer scene's verdict, computed once for all the tests; `None` when
/// the peer scenes are absent (and not required).
fn all_verdicts() -> Option<&'static [Verdict]> {
    static VERDICTS: OnceLock<Vec<Verdict>> = OnceLock::new();
    let root = peer_root()?;
    Some(VERDICTS.get_or_init(|| {
        let mut scenes = Vec::new();
        scenes_under(&root, &mut scenes);
        assert!(scenes.len() > 100, "only {} peer scenes found", scenes.len());
        scenes.iter().map(|scene| read(&root, scene)).collect()
    }))
}

fn is_broken(name: &str) -> bool {
    let lower = name.to_lowercase();
    ["err", "invalid", "bad", "fail"]
        .iter()
        .any(|word| lower.contains(word))
}

#[test]
fn flomero_scenes_are_all_accepted_except_earth() {
    let Some(verdicts) = all_verdicts() else { return };
    let flomero: Vec<&Verdict> = verdicts
        .iter()
        .filter(|v| v.name.starts_with("flomero__miniRT"))
        .collect();
    assert_eq!(flomero.len(), 10);
    for verdict in flomero {
        if verdict.name.ends_with("scenes/bonus/earth.rt") {
            let error = verdict.outcome.as_ref().expect_err("earth.rt names a missing image");
            assert!(
                error
                    .errors()
                    .any(|d| d.kind == DiagnosticKind::Asset && d.message.contains("earth.png")),
                "{error}"
            );
        } else if let Err(error) = &verdict.outcome {
            panic!("{} should be accepted:\n{error}", verdict.name);
        }
    }
}

#[test]
fn broken_scenes_are_refused() {
    let Some(verdicts) = all_verdicts() else { return };
    let broken: Vec<&Verdict> = verdicts.iter().filter(|v| is_broken(&v.name)).collect();
    assert!(broken.len() >= 15, "only {} broken scenes", broken.len());
    for verdict in broken {
        let Err(error) = &verdict.outcome else {
            panic!("{} should be refused", verdict.name)
        };
        assert!(
            error.errors().next().is_some(),
            "{} refused without an error",
            verdict.name
        );
    }
}

#[test]
fn subject_scenes_are_accepted() {
    let Some(root) = peer_root() else { return };
    for name in SUBJECT_SCENES {
        let verdict = read(&root, &root.join(name));
        if let Err(error) = verdict.outcome {
            panic!("{name} should be accepted:\n{error}");
        }
    }
}

#[test]
fn refusals_name_what_is_wrong() {
    let Some(verdicts) = all_verdicts() else { return };
    for verdict in verdicts {
        if let Err(error) = &verdict.outcome {
            for d in error.errors() {
                assert!(!d.message.is_empty(), "{}", verdict.name);
                if d.kind == DiagnosticKind::UnknownIdentifier {
                    assert!(d.message.contains('`'), "{}: {}", verdict.name, d.message);
                }
            }
        }
    }
}

/// The first error of a refused scene, as a table cell.
fn cell(error: &SceneError) -> String {
    let first = error.errors().next();
    let text = match first {
        Some(d) => match d.span {
            Some(s) => format!("{}:{}: {}", s.line, s.column, d.message),
            None => d.message.clone(),
        },
        None => "refused".to_string(),
    };
    let more = error.counts().errors.saturating_sub(1);
    let text = if more > 0 {
        format!("{text} (+{more} more)")
    } else {
        text
    };
    let text = text.replace(&expected_root().display().to_string(), "peer-scenes");
    let text = match text.char_indices().nth(160) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text,
    };
    text.replace('|', "\\|")
}

#[test]
fn compatibility_table() {
    let Some(verdicts) = all_verdicts() else { return };
    let mut rows = String::new();
    let mut folders: Vec<(String, usize, usize)> = Vec::new();
    for verdict in verdicts {
        let folder = verdict.name.split('/').next().unwrap_or("").to_string();
        if folders.last().map(|(f, _, _)| f.as_str()) != Some(folder.as_str()) {
            folders.push((folder, 0, 0));
        }
        let counts = folders.last_mut().unwrap();
        let (verdict_text, detail) = match &verdict.outcome {
            Ok(0) => {
                counts.1 += 1;
                ("accepted".to_string(), String::new())
            }
            Ok(warnings) => {
                counts.1 += 1;
                (
                    format!("accepted ({warnings} warning{})", if *warnings == 1 { "" } else { "s" }),
                    String::new(),
                )
            }
            Err(error) => {
                counts.2 += 1;
                ("refused".to_string(), cell(error))
            }
        };
        rows.push_str(&format!("| `{}` | {verdict_text} | {detail} |\n", verdict.name));
    }
    let mut table = String::from("| project | accepted | refused |\n|---|---|---|\n");
    for (folder, accepted, refused) in &folders {
        table.push_str(&format!("| {folder} | {accepted} | {refused} |\n"));
    }
    let accepted: usize = folders.iter().map(|f| f.1).sum();
    let refused: usize = folders.iter().map(|f| f.2).sum();
    table.push_str(&format!("| **all {}** | {accepted} | {refused} |\n\n", verdicts.len()));
    table.push_str("| scene | verdict | first error |\n|---|---|---|\n");
    table.push_str(&rows);

    let doc = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/compatibility.md");
    const BEGIN: &str = "<!-- verdicts: begin -->\n";
    const END: &str = "<!-- verdicts: end -->";
    if std::env::var_os("UPDATE_COMPATIBILITY").is_some() {
        let old = std::fs::read_to_string(&doc).unwrap_or_default();
        let (head, tail) = match (old.find(BEGIN), old.find(END)) {
            (Some(b), Some(e)) => (old[..b].to_string(), old[e + END.len()..].to_string()),
            _ => (
                "# Compatibility with other miniRT scenes\n\n".to_string(),
                "\n".to_string(),
            ),
        };
        std::fs::write(&doc, format!("{head}{BEGIN}{table}{END}{tail}")).unwrap();
    }
    // A floor against regressions: most refusals are other projects' private syntax.
    assert!(accepted >= 80, "only {accepted} scenes accepted ({refused} refused)");
}

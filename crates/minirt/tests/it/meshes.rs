//! The `mesh` element and the triangle storage behind it: a model renders
//! exactly like the same triangles written as `tr` lines, vertex normals
//! make a tessellated sphere look like the analytic one, placement follows
//! docs/format.md's formula, and every malformed model is an error that says
//! where (`FILE.obj:LINE:COL`, with a note at the `mesh` line).

use glam::{DVec3, Vec3};
use minirt::diagnostic::{DiagnosticKind, RenderOptions};
use minirt::{render, LoadOptions, LoadedScene, MemoryLoader, NoProgress, PreparedScene, RenderSettings, Scene};
use minirt::{Film, SceneError};

/// The scene `text` with `files` available by name.
fn load(text: &str, files: &[(&str, &[u8])]) -> Result<LoadedScene, SceneError> {
    let assets: MemoryLoader = files.iter().map(|&(name, bytes)| (name, bytes.to_vec())).collect();
    let options = LoadOptions {
        loader: &assets,
        ..LoadOptions::default()
    };
    Scene::from_str_with(text, "mesh.rt", options)
}

fn render_scene(scene: &Scene) -> Film {
    let prepared = PreparedScene::new(scene);
    match render(&prepared, &RenderSettings::from_scene(scene), &NoProgress) {
        Ok((film, _)) => film,
        Err(_) => panic!("render cancelled"),
    }
}

fn rendered(text: &str, files: &[(&str, &[u8])]) -> Film {
    match load(text, files) {
        Ok(loaded) => render_scene(&loaded.scene),
        Err(error) => panic!("{}", error.render(RenderOptions::default())),
    }
}

/// The error report of a scene that must not load.
fn refused(text: &str, files: &[(&str, &[u8])]) -> (SceneError, String) {
    match load(text, files) {
        Ok(_) => panic!("the scene loaded:\n{text}"),
        Err(error) => {
            let report = error.render(RenderOptions::default());
            (error, report)
        }
    }
}

const HEADER: &str = "R 96 72\nA 0.2 255,255,255\nC 2.5,2,-4 -0.45,-0.35,0.8 60\nL -3,5,-4 0.8 255,255,255\n\
                      pl 0,-1,0 0,1,0 120,120,120\n";

/// A unit cube around the origin as six quads (fanned into 12 triangles).
const CUBE_OBJ: &str = "# cube\nv -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
                        f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\nf 2 6 7 3\n";

/// The 12 triangles of [`CUBE_OBJ`] as `tr` lines, in the order fanning gives them.
fn cube_as_tr_lines() -> String {
    let v = [
        "-1,-1,-1", "1,-1,-1", "1,1,-1", "-1,1,-1", "-1,-1,1", "1,-1,1", "1,1,1", "-1,1,1",
    ];
    let quads = [
        [1, 2, 3, 4],
        [5, 8, 7, 6],
        [1, 5, 6, 2],
        [4, 3, 7, 8],
        [1, 4, 8, 5],
        [2, 6, 7, 3],
    ];
    let mut lines = String::new();
    for q in quads {
        for k in 1..3 {
            let corner = |i: usize| v[q[i] - 1];
            lines += &format!("tr {} {} {} 200,80,40\n", corner(0), corner(k), corner(k + 1));
        }
    }
    lines
}

#[test]
fn a_cube_model_renders_exactly_like_the_same_tr_lines() {
    let model = rendered(
        &format!("{HEADER}mesh cube.obj 0,0,0 0,1,0 1 200,80,40\n"),
        &[("cube.obj", CUBE_OBJ.as_bytes())],
    );
    let lines = rendered(&format!("{HEADER}{}", cube_as_tr_lines()), &[]);
    assert_eq!(model.pixels, lines.pixels);
    let lit = model.pixels.iter().filter(|p| p.x > p.z * 2.0).count();
    assert!(lit > 500, "the cube is hardly visible: {lit} pixels");
}

#[test]
fn runs_of_alike_tr_lines_are_one_mesh_and_unlike_ones_are_not() {
    let scene = load(
        &format!("{HEADER}{}sp 0,3,0 1 255,0,0\ntr 0,0,0 1,0,0 0,1,0 1,2,3\ntr 0,0,0 1,0,0 0,1,0 1,2,3 m\nM m 255,255,255 0\n", cube_as_tr_lines()),
        &[],
    )
    .unwrap()
    .scene;
    // The plane, the 12 cube lines, the sphere, then two triangles that differ in their material.
    assert_eq!(scene.objects.len(), 5);
    assert_eq!(
        scene.meshes.iter().map(|m| m.triangle_count()).collect::<Vec<_>>(),
        [12, 1, 1]
    );
}

/// A UV sphere of radius 1 at the origin: `rings` × `segments` quads, with
/// vertex normals (`v//n` corners) when `normals`.
fn sphere_obj(rings: usize, segments: usize, normals: bool) -> String {
    let mut obj = String::new();
    for i in 0..=rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            let p = DVec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            obj += &format!("v {} {} {}\n", p.x, p.y, p.z);
            if normals {
                obj += &format!("vn {} {} {}\n", p.x, p.y, p.z);
            }
        }
    }
    let index = |i: usize, j: usize| i * segments + j % segments + 1;
    let corner = |k: usize| if normals { format!("{k}//{k}") } else { k.to_string() };
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
            obj += &format!("f {} {} {} {}\n", corner(a), corner(b), corner(c), corner(d));
        }
    }
    obj
}

/// Mean absolute difference per channel (0–255) between two pictures.
fn mean_difference(a: &Film, b: &Film) -> f64 {
    let (a, b) = (a.to_rgb8(), b.to_rgb8());
    let total: u64 = a.iter().zip(&b).map(|(x, y)| u64::from(x.abs_diff(*y))).sum();
    total as f64 / a.len() as f64
}

#[test]
fn vertex_normals_make_a_tessellated_sphere_look_like_the_analytic_one() {
    let header = "R 120 120\nA 0.15 255,255,255\nC 0,0,-3.2 0,0,1 50\nL -3,4,-5 0.9 255,255,255\n";
    let analytic = rendered(&format!("{header}sp 0,0,0 2 220,200,180\n"), &[]);
    let smooth_obj = sphere_obj(96, 192, true);
    let flat_obj = sphere_obj(96, 192, false);
    let files: [(&str, &[u8]); 2] = [("smooth.obj", smooth_obj.as_bytes()), ("flat.obj", flat_obj.as_bytes())];
    let smooth = rendered(&format!("{header}mesh smooth.obj 0,0,0 0,1,0 1 220,200,180\n"), &files);
    let flat = rendered(&format!("{header}mesh flat.obj 0,0,0 0,1,0 1 220,200,180\n"), &files);
    let (smooth_difference, flat_difference) = (mean_difference(&smooth, &analytic), mean_difference(&flat, &analytic));
    assert!(
        smooth_difference <= 2.0,
        "smooth sphere differs by {smooth_difference:.3}"
    );
    assert!(
        flat_difference > smooth_difference * 1.5,
        "the faceted sphere ({flat_difference:.3}) should differ more than the smooth one ({smooth_difference:.3})"
    );
}

/// A coarse UV sphere of radius about 1 (`rings` × `segments` quads) whose
/// vertices lie at radii jittered by up to ±`jitter` (seeded), each with the
/// unit normal of the true sphere at its direction: a smooth model whose
/// flat faces stick out of and sink below the surface its normals describe.
fn jittered_sphere_obj(rings: usize, segments: usize, jitter: f32) -> String {
    let mut rng = crate::common::Rng(7);
    let mut obj = String::new();
    for i in 0..=rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            let n = DVec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            let p = n * f64::from(1.0 + rng.range(-jitter, jitter));
            obj += &format!("v {} {} {}\nvn {} {} {}\n", p.x, p.y, p.z, n.x, n.y, n.z);
        }
    }
    let index = |i: usize, j: usize| i * segments + j % segments + 1;
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
            obj += &format!("f {a}//{a} {b}//{b} {c}//{c} {d}//{d}\n");
        }
    }
    obj
}

/// The largest amount by which a `block`-pixel square of `dark` is darker
/// on average (0–255, all channels) than the same square of `reference`,
/// over the squares lying wholly where both pictures show the object (not
/// black) at least `margin` pixels inside.
fn darkest_block(reference: &Film, dark: &Film, block: u32, margin: u32) -> f64 {
    let (width, height) = (reference.width, reference.height);
    let on_object = |x: i64, y: i64| {
        let inside = |film: &Film| {
            x >= 0
                && y >= 0
                && x < i64::from(width)
                && y < i64::from(height)
                && film.pixel(x as u32, y as u32).max_element() > 0.0
        };
        inside(reference) && inside(dark)
    };
    let margin = i64::from(margin);
    let mut worst = 0.0f64;
    for top in (0..height - block).step_by(block as usize / 2) {
        for left in (0..width - block).step_by(block as usize / 2) {
            let pixels: Vec<(u32, u32)> = (top..top + block)
                .flat_map(|y| (left..left + block).map(move |x| (x, y)))
                .collect();
            let interior = pixels.iter().all(|&(x, y)| {
                let (x, y) = (i64::from(x), i64::from(y));
                (-margin..=margin).all(|dy| (-margin..=margin).all(|dx| on_object(x + dx, y + dy)))
            });
            if !interior {
                continue;
            }
            let mean = |film: &Film| {
                let sum: f64 = pixels
                    .iter()
                    .map(|&(x, y)| f64::from(film.pixel(x, y).min(Vec3::ONE).element_sum()))
                    .sum();
                255.0 * sum / (3 * pixels.len()) as f64
            };
            worst = worst.max(mean(reference) - mean(dark));
        }
    }
    worst
}

#[test]
fn a_coarse_smooth_mesh_lit_at_a_grazing_angle_has_no_dark_triangles() {
    // The shadow terminator: near the edge of the lit side, the flat faces
    // of a coarse model turn away from a light that the smooth surface
    // their vertex normals describe still faces, and their neighbours
    // block it. That left whole triangles at the ambient level, 25 to 49
    // levels darker (of 255) than the analytic sphere there; lit from the
    // smooth surface (Hanika's lifted point) they are within 3.
    let obj = jittered_sphere_obj(8, 14, 0.03);
    let files: [(&str, &[u8]); 1] = [("coarse.obj", obj.as_bytes())];
    for light in ["8,0.5,-0.6", "6,4,-2"] {
        let header = format!("R 160 160\nA 0.1 255,255,255\nC 0,0,-3.4 0,0,1 50\nL {light} 1 255,255,255\n");
        let analytic = rendered(&format!("{header}sp 0,0,0 2 230,230,230\n"), &[]);
        let mesh = rendered(&format!("{header}mesh coarse.obj 0,0,0 0,1,0 1 230,230,230\n"), &files);
        let worst = darkest_block(&analytic, &mesh, 8, 3);
        assert!(
            worst < 8.0,
            "light at {light}: a part of the smooth mesh is {worst:.1} levels darker than the analytic sphere there"
        );
    }
}

#[test]
fn placement_turns_moves_and_scales_the_model_as_the_format_says() {
    // One triangle; orientation +X: the smallest rotation taking +Y to +X is
    // −90° about Z, (x, y, z) → (y, −x, z); then scale 2, then move.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0.5\nf 1 2 3\n";
    let turned = |x: f64, y: f64, z: f64| DVec3::new(3.0, 0.5, 1.0) + DVec3::new(y, -x, z) * 2.0;
    let expected = [turned(0.0, 0.0, 0.0), turned(1.0, 0.0, 0.0), turned(0.0, 1.0, 0.5)];
    let header = "R 64 64\nA 0.3 255,255,255\nC 4,-0.3,-5 0,0,1 60\nL 4,0,-4 0.8 255,255,255\n";
    let text = format!("{header}mesh t.obj 3,0.5,1 1,0,0 2 255,255,255\n");
    let scene = load(&text, &[("t.obj", obj.as_bytes())]).unwrap().scene;
    let mesh = &scene.meshes[0];
    for (k, want) in expected.iter().enumerate() {
        let got = mesh.positions[mesh.triangles[0][k] as usize];
        assert!((got.as_dvec3() - *want).length() < 1e-6, "vertex {k}: {got} != {want}");
    }
    // Rendered: the same as the `tr` line with the predicted vertices.
    let v = |p: DVec3| format!("{},{},{}", p.x, p.y, p.z);
    let by_hand = format!(
        "{header}tr {} {} {} 255,255,255\n",
        v(expected[0]),
        v(expected[1]),
        v(expected[2])
    );
    let placed = render_scene(&scene);
    assert_eq!(placed.pixels, rendered(&by_hand, &[]).pixels);
    assert!(placed.pixels.iter().any(|p| p.x > 0.5), "the triangle is in view");
}

#[test]
fn vt_gives_texture_coordinates() {
    // A quad facing the camera with (u, v) spanning a checker 2 × 2 times:
    // its corners' colors follow the vt, not the barycentric default.
    let quad = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
    let text = "R 40 40\nA 1 255,255,255\nC 0,0,-2.5 0,0,1 50\nmesh q.obj 0,0,0 0,1,0 1 255,255,255 m check\n\
                M m 255,255,255 0\nTUC check 255,0,0 0,0,255 2\n";
    let film = rendered(text, &[("q.obj", quad.as_bytes())]);
    let red = |x: u32, y: u32| film.pixel(x, y).x > film.pixel(x, y).z;
    // (u, v) = (0, 0) is at x = y = −1, the bottom right as this camera
    // sees it (+X is to its left); cells alternate across and up.
    assert!(red(28, 28) && !red(12, 28) && !red(28, 12) && red(12, 12));
}

fn first_error(error: &SceneError) -> &minirt::Diagnostic {
    error.errors().next().expect("an error")
}

#[test]
fn a_missing_model_is_an_error_at_the_mesh_line_naming_the_file() {
    let (error, report) = refused(&format!("{HEADER}mesh gone.obj 0,0,0 0,1,0 1 255,255,255\n"), &[]);
    let diagnostic = first_error(&error);
    assert_eq!(diagnostic.kind, DiagnosticKind::Asset);
    let span = diagnostic.span.unwrap();
    assert_eq!((span.line, span.column), (6, 6));
    assert!(
        report.contains("mesh.rt:6:6: error: mesh model file `gone.obj`"),
        "{report}"
    );
}

#[test]
fn a_malformed_model_line_is_reported_in_the_model_with_a_note_at_the_mesh_line() {
    let cases: [(&str, (u32, u32), &str); 6] = [
        ("v 0 0 0\nv 1 zero 0\n", (2, 5), "`zero` is not a number"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
            (4, 7),
            "vertex index 4 is out of range: 3 read so far",
        ),
        (
            "v 0 0 0\nv 1 0 0\nf 1 2\n",
            (3, 1),
            "a face needs at least 3 corners, this one has 2",
        ),
        ("v 0 0 inf\n", (1, 7), "`inf` is not a finite number"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
            (5, 13),
            "normal index 2 is out of range: 1 read so far",
        ),
        ("v 0 0 0\n\nl 1 2\n", (3, 1), "unknown OBJ statement `l`"),
    ];
    for (obj, (line, column), message) in cases {
        let (error, report) = refused(
            &format!("{HEADER}\nmesh models/bad.obj 0,0,0 0,1,0 1 255,255,255\n"),
            &[("models/bad.obj", obj.as_bytes())],
        );
        let diagnostic = first_error(&error);
        assert_eq!(diagnostic.kind, DiagnosticKind::MalformedModel, "{report}");
        assert_eq!(
            diagnostic.file.as_ref().map(|f| f.name.as_str()),
            Some("models/bad.obj")
        );
        let span = diagnostic.span.unwrap();
        assert_eq!(
            (span.line, span.column, diagnostic.message.as_str()),
            (line, column, message),
            "{report}"
        );
        let header = format!("models/bad.obj:{line}:{column}: error: {message}");
        assert!(report.contains(&header), "{report}");
        assert!(
            report.contains("mesh.rt:7:1: note: in the model read by this `mesh` line"),
            "{report}"
        );
    }
}

#[test]
fn a_model_is_read_once_and_its_error_said_once() {
    let text = format!("{HEADER}mesh bad.obj 0,0,0 0,1,0 1 255,0,0\nmesh bad.obj 1,0,0 0,1,0 1 0,255,0\n");
    let (error, _) = refused(&text, &[("bad.obj", b"v 1 2\n")]);
    assert_eq!(error.errors().count(), 1);
}

#[test]
fn faces_without_area_are_left_out_with_one_warning_per_mesh() {
    let obj = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\nf 1 3 2\n";
    let loaded = load(
        &format!("{HEADER}mesh m.obj 0,0,0 0,1,0 1 255,255,255\n"),
        &[("m.obj", obj.as_bytes())],
    )
    .unwrap();
    assert_eq!(loaded.scene.meshes[0].triangle_count(), 1);
    let kinds: Vec<_> = loaded.warnings.iter().map(|w| (w.kind, w.message.clone())).collect();
    assert_eq!(
        kinds,
        [(
            DiagnosticKind::DegenerateFaces,
            "mesh model `m.obj`: 2 triangles without area were left out (the first on line 5)".to_string()
        )]
    );
}

#[test]
fn a_model_without_faces_and_bad_placements_are_errors() {
    let (error, _) = refused(
        &format!("{HEADER}mesh p.obj 0,0,0 0,1,0 1 255,255,255\n"),
        &[("p.obj", b"v 0 0 0\n")],
    );
    assert!(first_error(&error).message.contains("has no faces"));
    let (error, _) = refused(&format!("{HEADER}mesh p.obj 0,0,0 0,0,0 0 255,255,255\n"), &[]);
    let kinds: Vec<_> = error.errors().map(|d| d.kind).collect();
    assert_eq!(kinds, [DiagnosticKind::BadDirection, DiagnosticKind::OutOfRange]);
}

#[test]
fn other_projects_mesh_lines_are_refused_with_this_syntax_in_the_help() {
    for line in [
        "mesh assets/x.obj 30,-35,-42 0.5,-0.5,0 0,0,1 300 1",
        "mesh 79.1,0.6,18.0 0,350,0 0.5,0.5,0.5 81,81,81 \"x.obj\"",
    ] {
        let (error, report) = refused(&format!("{HEADER}{line}\n"), &[]);
        let diagnostic = first_error(&error);
        assert_eq!(diagnostic.kind, DiagnosticKind::ForeignSyntax, "{report}");
        assert_eq!(error.errors().count(), 1, "{report}");
        let help = diagnostic.help.as_deref().unwrap_or("");
        assert!(
            help.contains("mesh model.obj position orientation scale rgb [material] [texture] [texture]"),
            "{help}"
        );
    }
}

#[test]
fn a_hundred_megabytes_of_garbage_is_refused_at_its_first_line() {
    let mut rng = crate::common::Rng(7);
    let garbage: Vec<u8> = (0..100 << 20).map(|_| (rng.next_u64() >> 56) as u8).collect();
    let started = std::time::Instant::now();
    let (error, _) = refused(
        &format!("{HEADER}mesh junk.obj 0,0,0 0,1,0 1 255,255,255\n"),
        &[("junk.obj", &garbage)],
    );
    assert_eq!(first_error(&error).kind, DiagnosticKind::MalformedModel);
    assert_eq!(first_error(&error).span.map(|s| s.line), Some(1));
    // Not a timing claim: a hang would never get here; this only says how long it took.
    eprintln!("100 MB of garbage refused in {:?}", started.elapsed());
}

#[test]
fn check_counts_and_bounds_of_a_mesh() {
    let scene = load(
        &format!("{HEADER}mesh cube.obj 0,2,0 0,1,0 0.5 200,80,40\n"),
        &[("cube.obj", CUBE_OBJ.as_bytes())],
    )
    .unwrap()
    .scene;
    let mesh = &scene.meshes[0];
    assert_eq!(mesh.triangle_count(), 12);
    assert_eq!(
        mesh.extent(),
        Some((Vec3::new(-0.5, 1.5, -0.5), Vec3::new(0.5, 2.5, 0.5)))
    );
}

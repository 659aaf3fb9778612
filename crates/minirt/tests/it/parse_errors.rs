//! Every diagnostic the parse and resolve stages can produce, with its kind,
//! its line:column and a message naming the element, field and value.

use minirt::scene::{AssetLoader, LoadOptions, LoadedAsset, NoAssets};
use minirt::{Diagnostic, DiagnosticKind, Scene, Severity, Span};
use std::io::Cursor;

/// Lines 1–3 of every test scene: a valid ambient light, camera and light.
const HEAD: &str = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.5\n";

/// All diagnostics of a scene that must be refused.
fn refused(text: &str) -> Vec<Diagnostic> {
    match Scene::from_str(text, "test.rt") {
        Ok(_) => panic!("scene should be refused:\n{text}"),
        Err(error) => error.diagnostics,
    }
}

/// The only diagnostic of `HEAD` + `line` (so at line 4), checked to be of `kind`.
fn only(line: &str, kind: DiagnosticKind) -> Diagnostic {
    let text = format!("{HEAD}{line}\n");
    let diagnostics = refused(&text);
    assert_eq!(
        diagnostics.len(),
        1,
        "expected one diagnostic for `{line}`, got {diagnostics:#?}"
    );
    let found = diagnostics.into_iter().next().unwrap();
    assert_eq!(found.kind, kind, "{found:#?}");
    found
}

/// Asserts `d` is at line 4, `column`, covering `len` characters.
fn at(d: &Diagnostic, column: u32, len: u32) {
    assert_eq!(d.span, Some(Span::new(4, column, len)), "{d:#?}");
}

/// The warnings of a scene that must be accepted.
fn warnings(text: &str) -> Vec<Diagnostic> {
    match Scene::from_str_with(text, "test.rt", LoadOptions::default()) {
        Ok(loaded) => loaded.warnings,
        Err(error) => panic!("scene should be accepted:\n{error}"),
    }
}

#[test]
fn unknown_identifier_suggests_the_closest() {
    let d = only("sph 0,0,0 5 255,0,0", DiagnosticKind::UnknownIdentifier);
    at(&d, 1, 3);
    assert!(d.message.contains("`sph`"), "{}", d.message);
    assert_eq!(d.help.as_deref(), Some("did you mean `sp`?"));
}

#[test]
fn missing_field_is_named_at_the_end_of_the_line() {
    let d = only("sp 0,0,0", DiagnosticKind::MissingField);
    assert_eq!(d.message, "sphere diameter is missing");
    at(&d, 9, 0);
}

#[test]
fn missing_object_color() {
    let d = only("pl 0,0,0 0,1,0   # floor", DiagnosticKind::MissingField);
    assert_eq!(d.message, "plane color is missing");
    at(&d, 15, 0);
}

#[test]
fn extra_field_is_reported_on_it() {
    let d = only("A 0.2 255,255,255 7", DiagnosticKind::ExtraField);
    assert_eq!(d.span, Some(Span::new(4, 19, 1)));
    assert!(
        d.message.contains("ambient light") && d.message.contains("`7`"),
        "{}",
        d.message
    );
    // Line 4 has a second A too, but an unreadable line is not counted as a duplicate.
}

#[test]
fn an_extra_field_split_at_its_commas_by_a_tab_gets_the_blank_hint() {
    // Once told by looking for ", " in the field's text, which a tab is not.
    for line in ["L 0,0,0 0.5 255,255,255 2 1, 2,3", "L 0,0,0 0.5 255,255,255 2 1,\t2,3"] {
        let d = only(line, DiagnosticKind::ExtraField);
        at(&d, 27, 6);
        assert_eq!(
            d.help.as_deref(),
            Some("remove the blanks after the commas"),
            "{line:?}"
        );
    }
    let d = only("L 0,0,0 0.5 255,255,255 2 1", DiagnosticKind::ExtraField);
    assert_eq!(
        d.help.as_deref(),
        Some("the line reads `L position intensity [rgb] [radius]`")
    );
}

#[test]
fn extra_name_after_two_textures() {
    let text = format!("{HEAD}sp 0,0,0 5 255,0,0 m t b x\nM m 1,2,3 0\nTC t 0,0,0 9,9,9 1\nB b b.png\n");
    let diagnostics = refused(&text);
    let extra: Vec<&Diagnostic> = diagnostics
        .iter()
        .filter(|d| d.kind == DiagnosticKind::ExtraField)
        .collect();
    assert_eq!(extra.len(), 1, "{diagnostics:#?}");
    at(extra[0], 26, 1);
}

#[test]
fn malformed_number() {
    let d = only("sp 0,0,0 abc 255,0,0", DiagnosticKind::MalformedNumber);
    at(&d, 10, 3);
    assert_eq!(d.message, "sphere diameter must be a number, found `abc`");
}

#[test]
fn nan_inf_and_hex_are_not_numbers() {
    for (text, word) in [
        ("nan", "finite"),
        ("inf", "finite"),
        ("-infinity", "finite"),
        ("0x10", "hex"),
    ] {
        let d = only(&format!("sp 0,0,0 {text} 255,0,0"), DiagnosticKind::MalformedNumber);
        at(&d, 10, text.len() as u32);
        assert!(d.message.contains(word), "{}", d.message);
    }
}

#[test]
fn fractional_integer() {
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 10.5\n";
    let d = &refused(text)[0];
    assert_eq!(d.kind, DiagnosticKind::NotAnInteger);
    assert_eq!(d.span, Some(Span::new(2, 20, 4)));
    assert_eq!(d.message, "camera samples must be a whole number, found `10.5`");
}

#[test]
fn malformed_vector() {
    let d = only("sp 0,0 5 255,0,0", DiagnosticKind::MalformedVector);
    at(&d, 4, 3);
    assert!(
        d.message.starts_with("sphere center must be three numbers"),
        "{}",
        d.message
    );
}

#[test]
fn blanks_after_commas_are_one_error_with_a_fix() {
    let d = only("sp 0, 0, 1 5 255,0,0", DiagnosticKind::MalformedVector);
    at(&d, 4, 7);
    assert!(
        d.help
            .as_deref()
            .unwrap_or("")
            .contains("remove the blanks after the commas"),
        "{d:#?}"
    );
}

#[test]
fn malformed_color_range() {
    let d = only("sp 0,0,0 5 255.5,0,0", DiagnosticKind::MalformedColor);
    at(&d, 12, 9);
    assert!(d.message.contains("`255.5` is out of range"), "{}", d.message);
    let d = only("sp 0,0,0 5 0,256,0", DiagnosticKind::MalformedColor);
    at(&d, 12, 7);
    assert!(d.message.contains("`256` is out of range"), "{}", d.message);
}

#[test]
fn out_of_range_names_element_field_and_value() {
    let d = only("sp 0,0,0 -3 255,0,0", DiagnosticKind::OutOfRange);
    at(&d, 10, 2);
    assert_eq!(d.message, "sphere diameter must be > 0, found -3");
    let d = only("L 1,1,1 1.5", DiagnosticKind::OutOfRange);
    at(&d, 9, 3);
    assert_eq!(d.message, "light intensity must be in [0, 1], found 1.5");
}

#[test]
fn camera_limits_are_checked() {
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 1000000000\n";
    let d = &refused(text)[0];
    assert_eq!(d.kind, DiagnosticKind::OutOfRange);
    assert_eq!(d.span, Some(Span::new(2, 20, 10)));
    assert!(
        d.message.contains("samples") && d.message.contains("1000000000"),
        "{}",
        d.message
    );
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 200\n";
    assert_eq!(refused(text)[0].kind, DiagnosticKind::OutOfRange);
}

#[test]
fn huge_resolution_is_refused() {
    let d = only("R 100000 100", DiagnosticKind::OutOfRange);
    at(&d, 3, 6);
    assert_eq!(
        d.message,
        "resolution width must be an integer in 1..=16384, found 100000"
    );
    let both = refused(&format!("{HEAD}R 100000 100000\n"));
    let columns: Vec<Option<Span>> = both.iter().map(|d| d.span).collect();
    assert_eq!(columns, [Some(Span::new(4, 3, 6)), Some(Span::new(4, 10, 6))]);
}

#[test]
fn bad_direction() {
    let d = only("pl 0,0,0 0,0,0 255,0,0", DiagnosticKind::BadDirection);
    at(&d, 10, 5);
    assert!(
        d.message.contains("plane normal") && d.message.contains("zero"),
        "{}",
        d.message
    );
    let d = only("cy 0,0,0 2,0,0 1 1 255,0,0", DiagnosticKind::BadDirection);
    at(&d, 10, 5);
    assert!(
        d.message.contains("cylinder axis") && d.message.contains("2,0,0"),
        "{}",
        d.message
    );
}

#[test]
fn degenerate_triangle() {
    let d = only("tr 0,0,0 1,1,1 2,2,2 255,0,0", DiagnosticKind::DegenerateTriangle);
    at(&d, 4, 17);
}

#[test]
fn duplicate_scene_wide_elements() {
    let d = only("A 0.5 255,255,255", DiagnosticKind::DuplicateElement);
    at(&d, 1, 1);
    assert!(d.help.as_deref().unwrap_or("").contains("line 1"), "{d:#?}");
    let d = only("R 10 10\nR 20 20", DiagnosticKind::DuplicateElement);
    assert_eq!(d.span, Some(Span::new(5, 1, 1)));
    let d = only("c 0,0,0 0,0,1 60", DiagnosticKind::DuplicateElement);
    at(&d, 1, 1);
    assert!(d.message.contains("`c`") && d.message.contains("`C`"), "{}", d.message);
    let d = only("C 0,0,0 0,0,1 60", DiagnosticKind::DuplicateElement);
    at(&d, 1, 1);
}

#[test]
fn missing_camera_and_ambient() {
    let diagnostics = refused("L 0,10,0 0.5\nsp 0,0,0 1 255,0,0\n");
    let kinds: Vec<DiagnosticKind> = diagnostics.iter().map(|d| d.kind).collect();
    assert_eq!(kinds, [DiagnosticKind::MissingElement, DiagnosticKind::MissingElement]);
    assert!(diagnostics.iter().all(|d| d.span.is_none()));
    assert!(diagnostics.iter().any(|d| d.message.contains("camera")));
    assert!(diagnostics.iter().any(|d| d.message.contains("ambient")));
}

#[test]
fn malformed_camera_does_not_also_report_a_missing_one() {
    let diagnostics = refused("A 0.2 255,255,255\nC 0,0,-10 0,0,1\n");
    assert_eq!(diagnostics.len(), 1, "{diagnostics:#?}");
    assert_eq!(diagnostics[0].kind, DiagnosticKind::MissingField);
    assert_eq!(diagnostics[0].span, Some(Span::new(2, 16, 0)));
}

#[test]
fn duplicate_names() {
    let d = only("M a 1,2,3 0\nM a 1,2,3 0", DiagnosticKind::DuplicateName);
    assert_eq!(d.span, Some(Span::new(5, 3, 1)));
    assert!(d.help.as_deref().unwrap_or("").contains("line 4"), "{d:#?}");
    let d = only("TC t 1,2,3 4,5,6 1\nTUC t 1,2,3 4,5,6 1", DiagnosticKind::DuplicateName);
    assert_eq!(d.span, Some(Span::new(5, 5, 1)));
}

#[test]
fn undefined_material_lists_the_defined_ones() {
    let d = only(
        "sp 0,0,0 1 255,0,0 shiny\nM matte 1,2,3 0\nM glass 1,2,3 1",
        DiagnosticKind::UndefinedName,
    );
    at(&d, 20, 5);
    assert_eq!(d.message, "sphere material `shiny` is not defined");
    let help = d.help.unwrap_or_default();
    assert!(help.contains("`matte`") && help.contains("`glass`"), "{help}");
}

#[test]
fn a_misspelt_name_whose_nearest_definition_has_errors_says_so() {
    // `M shiny` lacks its reflection (the line cannot be read); `TC chek`'s
    // scale is out of range (read, then refused).
    let text = format!("{HEAD}M shiny 255,0,0\nsp 0,0,0 1 255,0,0 shinny\nM matte 1,2,3 0\nTC check 0,0,0 1,1,1 -1\nsp 0,2,0 1 1,2,3 matte chek\n");
    let found = refused(&text);
    let undefined: Vec<&Diagnostic> = found
        .iter()
        .filter(|d| d.kind == DiagnosticKind::UndefinedName)
        .collect();
    assert_eq!(undefined.len(), 2, "{found:#?}");
    assert_eq!(
        undefined[0].help.as_deref(),
        Some("did you mean `shiny`, defined on line 4, which has errors?")
    );
    assert_eq!(
        undefined[1].help.as_deref(),
        Some("did you mean `check`, defined on line 7, which has errors?")
    );
    // With only broken material lines, the help names them.
    let text = format!("{HEAD}M shiny 255,0,0\nsp 0,0,0 1 255,0,0 glossy\n");
    let found = refused(&text);
    let undefined = found
        .iter()
        .find(|d| d.kind == DiagnosticKind::UndefinedName)
        .expect("the undefined name");
    assert_eq!(
        undefined.help.as_deref(),
        Some("every material line has errors: `shiny` on line 4")
    );
}

#[test]
fn undefined_texture() {
    let d = only(
        "sp 0,0,0 1 255,0,0 m chek\nM m 1,2,3 0\nTC check 0,0,0 1,1,1 1",
        DiagnosticKind::UndefinedName,
    );
    at(&d, 22, 4);
    assert!(d.help.unwrap_or_default().contains("did you mean `check`?"));
}

#[test]
fn an_undefined_name_with_nothing_defined_shows_a_line_to_add() {
    let d = only("sp 0,0,0 1 255,0,0 shiny", DiagnosticKind::UndefinedName);
    assert_eq!(
        d.help.as_deref(),
        Some("no material is defined; add a line such as `M shiny 255,255,255 0`")
    );
    let d = only("sp 0,0,0 1 255,0,0 m wood\nM m 1,2,3 0", DiagnosticKind::UndefinedName);
    assert_eq!(
        d.help.as_deref(),
        Some("no texture is defined; add a line such as `TC wood 255,255,255 0,0,0 1`")
    );
}

#[test]
fn forward_references_are_fine() {
    let text = format!("{HEAD}sp 0,0,0 1 255,0,0 m check\nM m 1,2,3 0.5\nTC check 0,0,0 1,1,1 1\n");
    let scene = Scene::from_str(&text, "t.rt").unwrap();
    assert_eq!(scene.objects[0].material, Some(minirt::scene::MaterialId(0)));
    assert_eq!(scene.objects[0].texture, Some(minirt::scene::TextureId(0)));
}

#[test]
fn texture_in_the_material_slot() {
    let d = only(
        "sp 0,0,0 1 255,0,0 Check\nTC Check 0,0,0 1,1,1 1",
        DiagnosticKind::WrongNameKind,
    );
    at(&d, 20, 5);
    assert_eq!(d.message, "`Check` is a texture, not a material");
    let d = only("sp 0,0,0 1 255,0,0 m m\nM m 1,2,3 0", DiagnosticKind::WrongNameKind);
    at(&d, 22, 1);
    assert_eq!(d.message, "`m` is a material, not a texture");
}

#[test]
fn bad_names() {
    let d = only("sp 0,0,0 1 255,0,0 12", DiagnosticKind::BadName);
    at(&d, 20, 2);
    assert!(d.message.contains("the number `12`"), "{}", d.message);
    let long = "n".repeat(51);
    let d = only(&format!("M {long} 1,2,3 0"), DiagnosticKind::BadName);
    at(&d, 3, 51);
    assert!(d.message.contains("51 characters"), "{}", d.message);
}

#[test]
fn two_color_textures() {
    let d = only(
        "sp 0,0,0 1 255,0,0 m a b\nM m 1,2,3 0\nTC a 0,0,0 1,1,1 1\nTUC b 0,0,0 1,1,1 1",
        DiagnosticKind::DuplicateTexture,
    );
    at(&d, 24, 1);
}

#[test]
fn bump_and_color_texture_in_either_order() {
    let text = format!(
        "{HEAD}sp 0,0,0 1 255,0,0 m b t\nsp 0,0,0 1 255,0,0 m t b\nM m 1,2,3 0\nTC t 0,0,0 1,1,1 1\nB b bump.png 2\n"
    );
    let loader = PngLoader;
    let options = LoadOptions {
        camera: None,
        loader: &loader,
        ..Default::default()
    };
    let scene = Scene::from_str_with(&text, "t.rt", options).unwrap().scene;
    assert_eq!(scene.objects[0].bump, scene.objects[1].bump);
    assert!(scene.objects[0].bump.is_some() && scene.objects[0].texture.is_some());
    assert_eq!(scene.bumps[0].strength, 2.0);
}

#[test]
fn missing_image_is_an_asset_error_at_its_line() {
    let d = only("TF earth scenes/earth.png", DiagnosticKind::Asset);
    at(&d, 10, 16);
    assert!(d.message.contains("earth.png"), "{}", d.message);
}

#[test]
fn undecodable_image_is_an_asset_error() {
    let text = format!("{HEAD}B rough garbage.png\n");
    let loader = PngLoader;
    let options = LoadOptions {
        camera: None,
        loader: &loader,
        ..Default::default()
    };
    let error = Scene::from_str_with(&text, "t.rt", options).unwrap_err();
    assert_eq!(error.diagnostics.len(), 1);
    assert_eq!(error.diagnostics[0].kind, DiagnosticKind::Asset);
    assert_eq!(error.diagnostics[0].span, Some(Span::new(4, 9, 11)));
}

#[test]
fn each_image_is_decoded_once() {
    let text = format!("{HEAD}TF a bump.png\nTF b bump.png 3\nB c bump.png\n");
    let loader = PngLoader;
    let options = LoadOptions {
        camera: None,
        loader: &loader,
        ..Default::default()
    };
    let scene = Scene::from_str_with(&text, "t.rt", options).unwrap().scene;
    assert_eq!(scene.images.len(), 1);
    assert_eq!(scene.textures.len(), 2);
    assert_eq!((scene.images[0].width, scene.images[0].height), (2, 2));
}

#[test]
fn no_such_camera() {
    let text = "A 0.2 255,255,255\nc 0,0,0 0,0,1 60\nc 0,0,0 0,0,-1 60\n";
    let pick = |n| {
        Scene::from_str_with(
            text,
            "t.rt",
            LoadOptions {
                camera: Some(n),
                loader: &NoAssets,
                ..Default::default()
            },
        )
    };
    assert_eq!(pick(1).unwrap().scene.active_camera, 1);
    let error = pick(2).unwrap_err();
    assert_eq!(error.diagnostics.len(), 1);
    assert_eq!(error.diagnostics[0].kind, DiagnosticKind::NoSuchCamera);
    assert_eq!(error.diagnostics[0].span, None);
}

#[test]
fn fov_180_is_clamped_with_a_warning() {
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 180\nsp 0,0,0 1 255,0,0\n";
    let found = warnings(text);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].kind, DiagnosticKind::FovClamped);
    assert_eq!(found[0].severity, Severity::Warning);
    assert_eq!(found[0].span, Some(Span::new(2, 17, 3)));
    assert_eq!(Scene::from_str(text, "t.rt").unwrap().camera().fov_degrees, 179.9);
}

#[test]
fn threads_above_32_are_clamped_with_a_warning() {
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 200 3 36\nsp 0,0,0 1 255,0,0\n";
    let found = warnings(text);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].kind, DiagnosticKind::ThreadsClamped);
    assert_eq!(found[0].span, Some(Span::new(2, 26, 2)));
    let scene = Scene::from_str(text, "t.rt").unwrap();
    assert_eq!(
        (scene.camera().samples, scene.camera().bounces, scene.camera().threads),
        (Some(200), Some(3), Some(32))
    );
}

#[test]
fn texture_on_a_perfect_mirror_is_ineffective() {
    let text = format!("{HEAD}sp 0,0,0 1 0,0,0 mirror check\nM mirror 0,0,255 1\nTC check 0,0,0 1,1,1 1\n");
    let found = warnings(&text);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].kind, DiagnosticKind::IneffectiveTexture);
    assert_eq!(found[0].span, Some(Span::new(4, 25, 5)));
}

#[test]
fn flat_bump_map_is_ineffective() {
    let text = format!("{HEAD}B flat flat.png\nsp 0,0,0 1 255,0,0\n");
    let loader = PngLoader;
    let options = LoadOptions {
        camera: None,
        loader: &loader,
        ..Default::default()
    };
    let scene = Scene::from_str_with(&text, "t.rt", options).unwrap();
    assert_eq!(scene.warnings.len(), 1);
    assert_eq!(scene.warnings[0].kind, DiagnosticKind::IneffectiveTexture);
    assert_eq!(scene.warnings[0].span, Some(Span::new(4, 8, 8)));
}

#[test]
fn several_errors_are_all_reported_in_order() {
    let text =
        "A 2 255,255,255\nC 0,0,-10 0,0,1 70\nsph 1,1,1 1 1,1,1\nsp 0,0,0 -3 255,0,0\ncy 0,0,0 0,1,0 1 255,0,0\n\
                tr 0,0,0 1,1,1 2,2,2 1,1,1\npl 0,0,0 0,1,0 256,0,0\n";
    let diagnostics = refused(text);
    let found: Vec<(DiagnosticKind, u32)> = diagnostics
        .iter()
        .map(|d| (d.kind, d.span.map_or(0, |s| s.line)))
        .collect();
    assert_eq!(
        found,
        [
            (DiagnosticKind::OutOfRange, 1),
            (DiagnosticKind::UnknownIdentifier, 3),
            (DiagnosticKind::OutOfRange, 4),
            (DiagnosticKind::MalformedNumber, 5),
            (DiagnosticKind::MissingField, 5),
            (DiagnosticKind::DegenerateTriangle, 6),
            (DiagnosticKind::MalformedColor, 7),
        ]
    );
}

#[test]
fn columns_count_characters() {
    let text = format!("{HEAD}M é 1,2,3 0\nsp 0,0,0 1 1,2,3 é ü\n");
    let d = &refused(&text)[0];
    assert_eq!(d.kind, DiagnosticKind::UndefinedName);
    assert_eq!(d.span, Some(Span::new(5, 20, 1)));
}

#[test]
fn crlf_tabs_and_comments() {
    let text = "A\t0.2\t255,255,255\r\n# comment\r\nC 0,0,-10 0,0,1 70 # trailing\r\n\r\nsp 0,0,0 2 1,2,3\r\n";
    let scene = Scene::from_str(text, "t.rt").unwrap();
    assert_eq!(scene.objects.len(), 1);
}

#[test]
fn empty_file() {
    for text in ["", "\n\n  \t\n", "# only\n   # comments\n"] {
        let d = refused(text);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].kind, DiagnosticKind::EmptyFile);
        assert_eq!(d[0].span, None);
    }
}

/// A scratch file under the system's temporary folder, removed on drop.
struct Scratch(std::path::PathBuf);

impl Scratch {
    fn new(name: &str, bytes: &[u8]) -> Scratch {
        let dir = std::env::temp_dir().join(format!("minirt-parse-errors-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        Scratch(path)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn file_diagnostics(path: &std::path::Path) -> Vec<Diagnostic> {
    match Scene::from_file(path) {
        Ok(_) => panic!("{} should be refused", path.display()),
        Err(e) => e.diagnostics,
    }
}

#[test]
fn io_errors_have_no_span() {
    let missing = file_diagnostics(std::path::Path::new("/no/such/dir/scene.rt"));
    assert_eq!(missing.len(), 1);
    assert_eq!((missing[0].kind, missing[0].span), (DiagnosticKind::Io, None));
    let directory = file_diagnostics(&std::env::temp_dir());
    assert_eq!(directory[0].kind, DiagnosticKind::Io);
    assert!(directory[0].message.contains("directory"));
    let latin1 = Scratch::new("latin1.rt", b"A 0.2 255,255,255\n# caf\xe9\n");
    let not_utf8 = file_diagnostics(&latin1.0);
    assert_eq!(not_utf8[0].kind, DiagnosticKind::Io);
    assert!(not_utf8[0].message.contains("UTF-8") && not_utf8[0].message.contains("line 2"));
    let empty = Scratch::new("empty.rt", b"");
    assert_eq!(file_diagnostics(&empty.0)[0].kind, DiagnosticKind::EmptyFile);
}

#[test]
fn file_name_not_ending_in_rt_is_a_warning() {
    let text = format!("{HEAD}sp 0,0,0 1 255,0,0\n");
    let file = Scratch::new("scene.txt", text.as_bytes());
    let loaded = Scene::from_file_with(&file.0, LoadOptions::default()).unwrap();
    assert_eq!(loaded.warnings.len(), 1);
    assert_eq!(loaded.warnings[0].kind, DiagnosticKind::FileExtension);
    let good = Scratch::new("scene.rt", text.as_bytes());
    assert!(Scene::from_file_with(&good.0, LoadOptions::default())
        .unwrap()
        .warnings
        .is_empty());
}

/// Serves `bump.png` (a 2×2 gradient), `flat.png` (one grey) and
/// `garbage.png` (not an image); everything else is missing.
struct PngLoader;

fn png(pixels: [[u8; 3]; 4]) -> Vec<u8> {
    let mut image = image::RgbImage::new(2, 2);
    for (i, pixel) in image.pixels_mut().enumerate() {
        *pixel = image::Rgb(pixels[i]);
    }
    let mut bytes = Vec::new();
    image
        .write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)
        .unwrap();
    bytes
}

impl AssetLoader for PngLoader {
    fn load(&self, path: &str) -> Result<LoadedAsset, String> {
        let bytes = match path {
            "bump.png" => png([[0, 0, 0], [80, 80, 80], [160, 160, 160], [255, 255, 255]]),
            "flat.png" => png([[90, 90, 90]; 4]),
            "garbage.png" => b"GIF89a but not really".to_vec(),
            _ => return Err(format!("no file `{path}`")),
        };
        Ok(LoadedAsset {
            resolved: format!("/memory/{path}"),
            bytes,
        })
    }
}

#[test]
fn messages_read_well_after_error_colon() {
    let text = "A 2 255,255,255\nC 0,0,-10 0,0,0 180 0 99 64\nC 1,1,1 0,0,1 70\nsph 1\nSP 1\nsp 0, 0, 1 5 1,1,1 a b c d\n\
                cy 0,0,0 0,2,0 -1 0 1.5,0,0\ntr 0,0,0 0,0,0 0,0,0 1,1,1 m\nM m 1,1,1 2\nM m 1,1,1 0\nMA x 1,1,1 0 2 2 0\n\
                TF t t.png -1\nTC c 1,1,1 1,1,1 0\nB b b.png 0\nR 0 99999\nR 1 1\nL 0,0,0 nan 300,0,0\nsq 0,0,0 1,1,1 0 1,1,1 c m\n";
    let diagnostics = refused(text);
    assert!(diagnostics.len() >= 25, "{}", diagnostics.len());
    for d in &diagnostics {
        let first = d.message.chars().next().unwrap_or('?');
        assert!(!first.is_uppercase(), "message starts with a capital: {}", d.message);
        assert!(!d.message.ends_with('.'), "message ends with a period: {}", d.message);
        if let Some(help) = &d.help {
            assert!(!help.ends_with('.'), "help ends with a period: {help}");
        }
    }
}

#[test]
fn a_line_with_a_bad_color_still_has_its_shape_checked() {
    let diagnostics = refused(&format!("{HEAD}pl 0,0,0 0,0,0 255,255,256\n"));
    let found: Vec<(DiagnosticKind, Option<Span>)> = diagnostics.iter().map(|d| (d.kind, d.span)).collect();
    assert_eq!(
        found,
        [
            (DiagnosticKind::BadDirection, Some(Span::new(4, 10, 5))),
            (DiagnosticKind::MalformedColor, Some(Span::new(4, 16, 11))),
        ]
    );
}

// ------------------------------------------------ scenes from the wild (issue 11)

#[test]
fn decimal_colors_near_integers_are_taken_silently() {
    let text = format!("{HEAD}sp 0,0,0 1 255.000000,183.000000,186.000000\npl 0,-1,0 0,1,0 234.000015,0.0,12\n");
    assert!(warnings(&text).is_empty());
    let scene = Scene::from_str(&text, "test.rt").unwrap_or_else(|error| panic!("{error}"));
    assert_eq!(scene.objects[0].color, minirt::scene::Rgb([255, 183, 186]));
    assert_eq!(scene.objects[1].color, minirt::scene::Rgb([234, 0, 12]));
}

#[test]
fn other_color_fractions_are_errors_at_each_color_naming_the_component() {
    let text = format!("{HEAD}sp 0,0,0 1 40.5,10,0\nsp 0,2,0 1 0,0.1,0\nL 0,4,0 0.5 0,0,20.6\n");
    let found = refused(&text);
    assert_eq!(found.len(), 3, "{found:#?}");
    for (diagnostic, (line, column, component)) in found.iter().zip([(4, 12, "red"), (5, 12, "green"), (6, 13, "blue")])
    {
        assert_eq!(diagnostic.kind, DiagnosticKind::MalformedColor, "{diagnostic:#?}");
        assert_eq!(
            diagnostic.span.map(|s| (s.line, s.column)),
            Some((line, column)),
            "{diagnostic:#?}"
        );
        assert!(
            diagnostic.message.contains(&format!("its {component} component")),
            "{}",
            diagnostic.message
        );
    }
    assert!(
        found[0].message.starts_with("sphere color must be"),
        "{}",
        found[0].message
    );
}

#[test]
fn the_smallest_c_int_is_a_number_and_one_less_is_too_large() {
    // The rcollas tester's map03.rt writes `-2147483648.0` and calls the file correct.
    assert!(warnings(&format!("{HEAD}L -2147483648.0,0,0 0.5\nsp 0,0,0 1 255,0,0\n")).is_empty());
    let d = only("sp 0,-2147483649,0 1 255,0,0", DiagnosticKind::MalformedVector);
    assert!(d.message.contains("too large"), "{}", d.message);
    let d = only("sp 0,0,0 2147483648 255,0,0", DiagnosticKind::MalformedNumber);
    assert!(d.message.contains("-2147483648 ..= 2147483647"), "{}", d.message);
}

#[test]
fn numbers_of_two_to_the_31_or_more_are_too_large() {
    for line in [
        "sp 2147483648.0,0,0 1 255,0,0",
        "sp -1e19,0,0 1 255,0,0",
        "sp 0,0,0 2.1e17 255,0,0",
    ] {
        let diagnostics = refused(&format!("{HEAD}{line}\n"));
        assert_eq!(diagnostics.len(), 1, "{line}: {diagnostics:#?}");
        assert!(
            diagnostics[0].message.contains("too large"),
            "{line}: {}",
            diagnostics[0].message
        );
    }
}

#[test]
fn another_projects_bonus_fields_before_the_color_are_one_error() {
    let d = only("pl 0,0,0 0,1,0 32 0.7 0 38,18,83", DiagnosticKind::ExtraField);
    at(&d, 16, 8);
    assert!(
        d.message
            .contains("3 unexpected fields (`32 0.7 0`) before its color `38,18,83`"),
        "{}",
        d.message
    );
    let help = d.help.unwrap_or_default();
    assert!(help.contains("pl point normal rgb"), "{help}");
    let d = only("sp 0,0,0 5 10 255,0,0 extra", DiagnosticKind::ExtraField);
    assert!(d.message.contains("1 unexpected field (`10`)"), "{}", d.message);
}

#[test]
fn a_second_cameras_own_field_errors_are_reported_too() {
    let text = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nC 0,0,0 0,0,0 200\n";
    let kinds: Vec<DiagnosticKind> = refused(text).iter().map(|d| d.kind).collect();
    assert!(kinds.contains(&DiagnosticKind::DuplicateElement), "{kinds:?}");
    assert!(kinds.contains(&DiagnosticKind::BadDirection), "{kinds:?}");
    assert!(kinds.contains(&DiagnosticKind::OutOfRange), "{kinds:?}");
}

#[test]
fn a_name_in_the_wrong_slot_notes_where_it_is_defined() {
    let text = format!("{HEAD}sp 0,0,0 1 255,0,0 Check\nTC Check 0,0,0 255,255,255 1\n");
    let diagnostics = refused(&text);
    assert_eq!(diagnostics.len(), 1, "{diagnostics:#?}");
    let d = &diagnostics[0];
    assert_eq!(d.kind, DiagnosticKind::WrongNameKind);
    assert!(d.message.contains("not a material"), "{}", d.message);
    assert_eq!(d.notes.len(), 1);
    assert_eq!(d.notes[0].span, Some(Span::new(5, 4, 5)));
    assert_eq!(d.notes[0].message, "`Check` is defined here");
    let text = format!("{HEAD}sp 0,0,0 1 255,0,0 red red\nM red 255,0,0 0\n");
    let d = &refused(&text)[0];
    assert_eq!(d.notes[0].span, Some(Span::new(5, 3, 3)));
}

#[test]
fn a_scene_with_no_objects_gets_a_warning() {
    let found = warnings(HEAD);
    assert_eq!(found.len(), 1, "{found:#?}");
    assert_eq!(found[0].kind, DiagnosticKind::NothingToRender);
    assert!(found[0].message.contains("nothing to render"));
    assert!(warnings(&format!("{HEAD}sp 0,0,0 1 255,0,0\n")).is_empty());
}

// ------------------------------------------------ path mode elements (issue 23)

/// The scene of `HEAD` + `lines`, which must load without warnings.
fn accepted(lines: &str) -> Scene {
    let text = format!("{HEAD}{lines}\nsp 0,0,0 1 255,0,0\n");
    assert!(warnings(&text).is_empty(), "{:#?}", warnings(&text));
    Scene::from_str(&text, "test.rt").unwrap_or_else(|error| panic!("{error}"))
}

#[test]
fn pt_makes_path_the_scene_s_mode_once() {
    assert_eq!(accepted("").mode, minirt::scene::RenderMode::Classic);
    assert_eq!(accepted("PT").mode, minirt::scene::RenderMode::Path);
    let d = only("PT 1", DiagnosticKind::ExtraField);
    assert_eq!(d.message, "path mode has an extra field `1`");
    let d = only("PT\nPT", DiagnosticKind::DuplicateElement);
    assert_eq!(d.span, Some(Span::new(5, 1, 2)));
}

#[test]
fn dof_has_a_radius_of_zero_or_more_and_a_positive_focus() {
    let lens = accepted("DOF 0.25 12").depth_of_field.expect("a lens");
    assert_eq!((lens.aperture_radius, lens.focus_distance), (0.25, 12.0));
    assert!(accepted("DOF 0 1").depth_of_field.is_some());
    let d = only("DOF -1 10", DiagnosticKind::OutOfRange);
    assert_eq!(d.message, "depth of field aperture radius must be >= 0, found -1");
    let d = only("DOF 1 0", DiagnosticKind::OutOfRange);
    assert_eq!(d.message, "depth of field focus distance must be > 0, found 0");
    let d = only("DOF 1", DiagnosticKind::MissingField);
    assert_eq!(d.message, "depth of field focus distance is missing");
    only("DOF 1 2\nDOF 1 2", DiagnosticKind::DuplicateElement);
}

#[test]
fn a_light_radius_follows_its_color() {
    let scene = accepted("L 0,5,0 0.6 255,200,100 1.5\nL 1,5,0 0.6");
    assert_eq!(scene.lights[1].radius, 1.5);
    assert_eq!(scene.lights[0].radius, 0.0);
    assert_eq!(scene.lights[2].radius, 0.0);
    let d = only("L 0,5,0 0.6 2", DiagnosticKind::MalformedColor);
    at(&d, 13, 1);
    assert!(
        d.help
            .as_deref()
            .unwrap_or("")
            .contains("the radius comes after the color"),
        "{d:#?}"
    );
    let d = only("L 0,5,0 0.6 255,255,255 -1", DiagnosticKind::OutOfRange);
    assert_eq!(d.message, "light radius must be >= 0, found -1");
}

#[test]
fn mat_has_every_field_in_range_and_shares_names_with_m() {
    let scene =
        accepted("mat glass 250,250,255 0 0.1 1.5 1 0 255,255,255\nmat lamp 255,255,255 0 1 1 0 20 255,200,150");
    let glass = scene.materials[0].physical.expect("a mat");
    assert_eq!((glass.roughness, glass.ior, glass.transmission), (0.1, 1.5, 1.0));
    let lamp = scene.materials[1].physical.expect("a mat");
    assert_eq!(
        (lamp.emission_strength, lamp.emission_color),
        (20.0, minirt::scene::Rgb([255, 200, 150]))
    );
    for (line, message) in [
        (
            "mat m 1,2,3 2 0 1.5 0 0 0,0,0",
            "material metallic must be in [0, 1], found 2",
        ),
        (
            "mat m 1,2,3 0 -0.5 1.5 0 0 0,0,0",
            "material roughness must be in [0, 1], found -0.5",
        ),
        (
            "mat m 1,2,3 0 0 0.5 0 0 0,0,0",
            "material ior must be in [1, 3], found 0.5",
        ),
        (
            "mat m 1,2,3 0 0 1.5 1.2 0 0,0,0",
            "material transmission must be in [0, 1], found 1.2",
        ),
        (
            "mat m 1,2,3 0 0 1.5 0 2e6 0,0,0",
            "material emission strength must be in [0, 1000000], found 2000000",
        ),
    ] {
        let d = only(line, DiagnosticKind::OutOfRange);
        assert_eq!(d.message, message);
    }
    let d = only("mat m 1,2,3 0 0 1.5 0", DiagnosticKind::MissingField);
    assert_eq!(d.message, "material emission strength is missing");
    assert!(d
        .help
        .as_deref()
        .unwrap_or("")
        .contains("mat name rgb metallic roughness ior transmission"));
    let d = only(
        "mat shiny 1,2,3 0 0 1.5 0 0 0,0,0\nM shiny 1,2,3 0",
        DiagnosticKind::DuplicateName,
    );
    assert_eq!(d.span, Some(Span::new(5, 3, 5)));
    let scene = accepted("mat gold 255,200,80 1 0.3 1.5 0 0 0,0,0\nsp 0,2,0 1 255,0,0 gold");
    assert!(scene.objects[0].material.is_some());
}

//! No input makes the reader panic, hang or allocate without bound: random
//! bytes, mutated valid scenes, and the nasty cases docs/format.md ("Errors and warnings") lists.

use minirt::{DiagnosticKind, Scene};
use proptest::prelude::*;

const VALID: &str = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 4 2 2\nL 0,10,0 0.5 255,200,100\nR 64 48\n\
sp 0,0,0 2 255,0,0 shiny check bumpy\npl 0,-1,0 0,1,0 0,255,0\ncy 1,1,1 0,1,0 1 2 0,0,255 shiny\n\
co 0,0,0 0,-1,0 1 2 9,9,9\ntr 0,0,0 1,0,0 0,1,0 1,2,3\nsq 0,0,5 0,0,1 3 4,5,6\nM shiny 255,255,255 0.5\n\
MA matte 10,20,30 0 0.8 0.2 50\nTC check 0,0,0 255,255,255 2\nTUC uv 0,0,0 255,255,255 8\nB bumpy bump.png 1\n";

/// Reading must return (either way) without panicking.
fn read(text: &str) -> Result<Scene, minirt::SceneError> {
    Scene::from_str(text, "fuzz.rt")
}

/// The kinds of the errors of `text`, which must be refused.
fn error_kinds(text: &str) -> Vec<DiagnosticKind> {
    match read(text) {
        Ok(_) => panic!("should be refused"),
        Err(e) => e.errors().map(|d| d.kind).collect(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = read(&text);
    }

    #[test]
    fn random_field_soup_never_panics(
        lines in proptest::collection::vec(
            proptest::collection::vec(
                prop_oneof![
                    Just("sp"), Just("C"), Just("A"), Just("tr"), Just("MA"), Just("TF"), Just("B"), Just("c"),
                    Just("0,0,0"), Just("1,1"), Just("-1e308"), Just("nan"), Just("255,255,255"), Just("0, 0"),
                    Just(","), Just("#"), Just("x"), Just("1e400"), Just("0.5"), Just("70"), Just("é"),
                ],
                0..9,
            ),
            0..12,
        )
    ) {
        let text: Vec<String> = lines.iter().map(|l| l.join(" ")).collect();
        let _ = read(&text.join("\n"));
    }

    #[test]
    fn mutated_valid_scenes_never_panic(
        edits in proptest::collection::vec((0usize..VALID.len(), any::<char>(), 0u8..3), 1..8)
    ) {
        let mut text: Vec<char> = VALID.chars().collect();
        for (position, c, action) in edits {
            let at = position % (text.len() + 1);
            match action {
                0 => text.insert(at, c),
                1 if at < text.len() => { text.remove(at); }
                _ if at < text.len() => text[at] = c,
                _ => {}
            }
        }
        let text: String = text.into_iter().collect();
        let _ = read(&text);
    }
}

#[test]
fn valid_scene_is_valid_apart_from_its_image() {
    // The bump image cannot be loaded from text: that is the only error.
    assert_eq!(error_kinds(VALID), [DiagnosticKind::Asset]);
}

#[test]
fn one_megabyte_line() {
    let long = format!("A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nsp {}\n", "9".repeat(1 << 20));
    let errors = read(&long).unwrap_err();
    // The center is not a vector, and the diameter is missing.
    assert_eq!(errors.diagnostics.len(), 2);
    assert!(
        errors.diagnostics.iter().all(|d| d.message.len() < 200),
        "a message quotes the field in full"
    );
    let fields = format!(
        "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nsp 0,0,0 1 1,1,1 {}\n",
        "ab ".repeat(300_000)
    );
    let errors = read(&fields).unwrap_err();
    assert_eq!(errors.diagnostics.len(), 1, "one error for all the extra fields");
    assert_eq!(errors.diagnostics[0].kind, DiagnosticKind::ExtraField);
    let accents = format!(
        "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nsp 0,0,0 1 1,1,1 {}\n",
        "é ".repeat(300_000)
    );
    let started = std::time::Instant::now();
    let errors = read(&accents).unwrap_err();
    assert_eq!(errors.diagnostics.len(), 1);
    assert!(
        started.elapsed().as_secs() < 5,
        "columns of a long non-ASCII line are counted in quadratic time"
    );
    let identifier = "x".repeat(1 << 20);
    let errors = read(&identifier).unwrap_err();
    assert!(errors.diagnostics.iter().all(|d| d.message.len() < 300));
}

#[test]
fn huge_numbers_are_checked_not_trusted() {
    let head = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\n";
    assert!(read(&format!("{head}sp 0,0,0 2147483647 1,1,1\n")).is_ok());
    for huge in ["2147483648", "1e308", "1e309", "2.1e17"] {
        assert_eq!(
            error_kinds(&format!("{head}sp 0,0,0 {huge} 1,1,1\n")),
            [DiagnosticKind::MalformedNumber],
            "{huge}"
        );
    }
    assert_eq!(
        error_kinds(&format!("{head}sp 1e400,0,0 1 1,1,1\n")),
        [DiagnosticKind::MalformedVector]
    );
    assert_eq!(
        error_kinds(&format!("{head}R 100000 100000\n")),
        [DiagnosticKind::OutOfRange, DiagnosticKind::OutOfRange]
    );
    assert_eq!(
        error_kinds("A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 1000000000\n"),
        [DiagnosticKind::OutOfRange]
    );
    assert_eq!(
        error_kinds("A 0.2 255,255,255\nC 0,0,-10 0,0,1 70 99999999999999999999999999 1\n"),
        [DiagnosticKind::MalformedNumber]
    );
    assert_eq!(
        error_kinds(&format!("{head}R 0 -5\n")),
        [DiagnosticKind::OutOfRange, DiagnosticKind::OutOfRange]
    );
    let tiny_axis = read(&format!("{head}cy 0,0,0 1e-320,0,0 1 1 1,1,1\n")).unwrap();
    assert!(matches!(tiny_axis.objects[0].shape, minirt::scene::Shape::Cylinder { axis, .. } if axis.x == 1.0));
}

#[test]
fn long_names_are_refused() {
    let name = "m".repeat(51);
    let text = format!("A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nsp 0,0,0 1 1,1,1 {name}\nM {name} 1,1,1 0\n");
    assert_eq!(error_kinds(&text), [DiagnosticKind::BadName, DiagnosticKind::BadName]);
}

#[test]
fn many_errors_are_all_counted_and_the_first_50_listed() {
    let text = "sp 0,0,0 -1 1,1,1\n".repeat(10_000);
    let errors = read(&text).unwrap_err();
    // 10000 bad diameters + missing A + missing C.
    assert_eq!(errors.counts().errors, 10_002);
    assert_eq!(errors.diagnostics.len(), 50);
    // The file-wide ones (missing A and C) first, then lines 1..=48 in order.
    assert_eq!(errors.diagnostics[2].span.map(|s| s.line), Some(1));
    assert_eq!(errors.diagnostics[49].span.map(|s| s.line), Some(48));
    assert_eq!(errors.omitted_line().as_deref(), Some("... and 9952 more errors"));
    assert!(errors.to_string().ends_with("... and 9952 more errors\n"));
}

#[test]
fn a_million_bad_lines_are_read_in_bounded_time_and_memory() {
    let text = "sph 0,0,0 1 255,0,0\n".repeat(1_000_000);
    let started = std::time::Instant::now();
    let errors = read(&text).unwrap_err();
    assert_eq!(errors.counts().errors, 1_000_002);
    assert_eq!(errors.diagnostics.len(), 50);
    assert!(started.elapsed().as_secs() < 20, "{:?}", started.elapsed());
}

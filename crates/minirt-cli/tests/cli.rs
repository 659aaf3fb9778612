//! Runs the `minirt` binary the way a user would and checks exit statuses,
//! diagnostics, and the files written (or not written).

mod common;

use common::{minirt, outputs_in, png_size, stderr, stdout, write_scene, SMALL_SCENE};
use std::process::Command;

#[test]
fn check_accepts_a_valid_scene_and_summarises_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(&["check", "ok.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("ok.rt: ok"), "{text}");
    assert!(
        text.contains("1 camera, 1 light, 2 objects (1 sphere, 1 plane)"),
        "{text}"
    );
    assert!(text.trim_end().ends_with(", classic mode"), "{text}");
    write_scene(dir.path(), "path.rt", &format!("{SMALL_SCENE}PT\n"));
    let out = minirt(&["check", "path.rt"], dir.path());
    assert!(stdout(&out).trim_end().ends_with(", path mode"), "{}", stdout(&out));
}

#[test]
fn check_counts_tr_lines_one_by_one_and_a_model_as_one_object_with_its_triangles() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(
        dir.path().join("quad.obj"),
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
    )
    .expect("model written");
    let text = format!(
        "{SMALL_SCENE}tr 0,0,0 1,0,0 0,1,0 9,9,9\ntr 0,0,1 1,0,1 0,1,1 9,9,9\ntr 0,0,2 1,0,2 0,1,2 9,9,8\n\
         mesh quad.obj 0,0,0 0,1,0 1 9,9,9\nmesh quad.obj 0,2,0 0,1,0 1 9,9,9\n"
    );
    write_scene(dir.path(), "mesh.rt", &text);
    let out = minirt(&["check", "mesh.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let summary = stdout(&out);
    assert!(
        summary.contains("7 objects (1 sphere, 1 plane, 3 triangles, 2 meshes of 4 triangles)"),
        "{summary}"
    );
}

#[test]
fn a_malformed_model_is_reported_at_its_own_line_with_a_note_at_the_mesh_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("bad.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 9\n").expect("model written");
    write_scene(
        dir.path(),
        "bad.rt",
        &format!("{SMALL_SCENE}mesh bad.obj 0,0,0 0,1,0 1 9,9,9\n"),
    );
    let out = minirt(&["render", "bad.rt", "-o", "bad.png"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let report = stderr(&out);
    assert!(
        report.contains("bad.obj:3:7: error: vertex index 9 is out of range: 2 read so far"),
        "{report}"
    );
    assert!(report.contains("3 | f 1 2 9"), "{report}");
    assert!(
        report.contains("bad.rt:6:1: note: in the model read by this `mesh` line"),
        "{report}"
    );
    assert_eq!(outputs_in(dir.path()), ["bad.obj"]);
}

#[test]
fn check_points_at_a_typo_with_a_suggestion() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = SMALL_SCENE.replace("sp 0,0,0", "sph 0,0,0");
    write_scene(dir.path(), "typo.rt", &scene);
    let out = minirt(&["check", "typo.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert_eq!(text.lines().next(), Some("Error"), "{text}");
    assert!(text.contains("typo.rt:4:1: error:"), "{text}");
    assert!(text.contains("sph 0,0,0 2 255,0,0\n  | ^^^\n"), "{text}");
    assert!(text.contains("did you mean `sp`?"), "{text}");
    assert!(stdout(&out).is_empty());
}

#[test]
fn every_error_in_the_file_is_reported() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = "A 1.5 255,255,255\nC 0,0,0 0,0,1 70\nsp 0,0,0 -3 255,0,0\ncy 0,0,0 0, 1, 0 2 2 255,0,0\n";
    write_scene(dir.path(), "many.rt", scene);
    let out = minirt(&["check", "many.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert!(text.contains("many.rt:1:3: error:"), "{text}");
    assert!(text.contains("many.rt:3:10: error:"), "{text}");
    assert!(text.contains("many.rt:4:"), "{text}");
    assert!(text.contains("-3"), "{text}");
}

#[test]
fn a_missing_file_is_an_error_not_a_panic() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = minirt(&["check", "nothing-here.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert_eq!(text.lines().next(), Some("Error"), "{text}");
    assert!(text.contains("nothing-here.rt"), "{text}");
    assert!(!text.contains("panicked"), "{text}");
}

#[test]
fn a_directory_or_a_binary_file_is_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir(dir.path().join("folder.rt")).expect("mkdir");
    let out = minirt(&["check", "folder.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    std::fs::write(dir.path().join("binary.rt"), [0u8, 159, 146, 150, 255, 0, 12]).expect("write");
    let out = minirt(&["check", "binary.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"));
}

#[test]
fn warnings_do_not_stop_the_run_but_strict_makes_them_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "wide.rt", &SMALL_SCENE.replace(" 60 1 1", " 180 1 1"));
    let out = minirt(&["check", "wide.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).contains("wide.rt:2:"), "{}", stderr(&out));
    assert!(stderr(&out).contains("warning:"), "{}", stderr(&out));

    let out = minirt(&["check", "--strict", "wide.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert_eq!(text.lines().next(), Some("Error"), "{text}");
    assert!(text.contains("wide.rt:2:") && text.contains("error:"), "{text}");
}

#[test]
fn a_file_name_without_rt_gets_a_warning() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "scene.txt", SMALL_SCENE);
    let out = minirt(&["check", "scene.txt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).contains("warning:"), "{}", stderr(&out));
    let out = minirt(&["check", "--strict", "scene.txt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn bad_command_lines_exit_with_status_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    for args in [
        &["render", "ok.rt", "--samples", "0"][..],
        &["render", "ok.rt", "--width", "100000"],
        &["render", "ok.rt", "--frobnicate"],
        &["render"],
        &["render", "ok.rt", "-o", "picture.jpg"],
    ] {
        let out = minirt(args, dir.path());
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    }
    assert!(outputs_in(dir.path()).is_empty(), "{:?}", outputs_in(dir.path()));
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(
        &["render", "ok.rt", "-o", "out.png", "--width", "40", "--height", "30"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("out.png")), (40, 30));
    let line = stdout(&out);
    assert!(line.contains("out.png: 40×30, 1 sample"), "{line}");
    assert!(line.contains("Mrays/s"), "{line}");
    assert_eq!(outputs_in(dir.path()), vec!["out.png"]);
}

#[test]
fn render_without_output_names_the_picture_after_the_scene() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "room.rt", &format!("{SMALL_SCENE}R 32 20\n"));
    let out = minirt(&["render", "room.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("room.png")), (32, 20));
}

#[test]
fn a_bare_scene_argument_renders() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "bare.rt", SMALL_SCENE);
    let out = minirt(&["bare.rt", "--width", "16", "--height", "8", "--quiet"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("bare.png")), (16, 8));
    assert!(stdout(&out).is_empty(), "--quiet prints nothing: {}", stdout(&out));
}

#[test]
fn ppm_and_exr_outputs_follow_the_extension() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(
        &[
            "render", "ok.rt", "-o", "out.ppm", "--width", "20", "--height", "10", "-q",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let ppm = std::fs::read(dir.path().join("out.ppm")).expect("ppm");
    assert!(ppm.starts_with(b"P6\n20 10\n255\n"), "{:?}", &ppm[..16.min(ppm.len())]);
    assert_eq!(ppm.len(), b"P6\n20 10\n255\n".len() + 20 * 10 * 3);

    let out = minirt(
        &[
            "render", "ok.rt", "-o", "out.exr", "--width", "20", "--height", "10", "-q",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let exr = std::fs::read(dir.path().join("out.exr")).expect("exr");
    assert_eq!(&exr[..4], &[0x76, 0x2f, 0x31, 0x01], "OpenEXR magic number");
}

#[test]
fn a_scene_with_errors_leaves_no_file_behind() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "bad.rt", &SMALL_SCENE.replace("255,0,0", "256,0,0"));
    let out = minirt(&["render", "bad.rt", "-o", "bad.png"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(stderr(&out).lines().next(), Some("Error"));
    assert!(outputs_in(dir.path()).is_empty(), "{:?}", outputs_in(dir.path()));
}

#[test]
fn an_unwritable_output_is_reported_before_rendering() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(&["render", "ok.rt", "-o", "no/such/folder/out.png"], dir.path());
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(stderr(&out).contains("no/such/folder/out.png"), "{}", stderr(&out));
}

#[test]
fn stats_print_every_stage_and_ray_kind() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(
        &["render", "ok.rt", "--width", "10", "--height", "10", "--stats"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for word in [
        "read",
        "prepare",
        "render",
        "write",
        "camera rays",
        "shadow rays",
        "mirror rays",
    ] {
        assert!(text.contains(word), "{word} missing: {text}");
    }
    let camera_line = text.lines().find(|l| l.starts_with("camera rays")).unwrap_or_default();
    assert_eq!(
        camera_line.split_whitespace().last(),
        Some("100"),
        "10×10 pixels, 1 sample: {text}"
    );
}

#[test]
fn the_camera_flag_picks_one_of_several_old_style_cameras() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = "A 0.2 255,255,255\nc 0,0,-5 0,0,1 60\nc 0,0,5 0,0,-1 60\nsp 0,0,0 2 255,0,0\n";
    write_scene(dir.path(), "two.rt", scene);
    let out = minirt(&["check", "two.rt", "--camera", "2"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains("2 cameras"), "{}", stdout(&out));
    let out = minirt(&["check", "two.rt", "--camera", "3"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
}

/// Starts a long render, sends it `interrupts` SIGINTs (back to back) after
/// 1.5 s, and checks it ends within 20 s with status 130 and no file left.
#[cfg(unix)]
fn interrupt_a_long_render(interrupts: usize) {
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "slow.rt", SMALL_SCENE);
    let mut child = Command::new(env!("CARGO_BIN_EXE_minirt"))
        .args([
            "render",
            "slow.rt",
            "-o",
            "slow.png",
            "--width",
            "4000",
            "--height",
            "4000",
            "--samples",
            "256",
        ])
        .current_dir(dir.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary starts");
    std::thread::sleep(Duration::from_millis(1500));
    for _ in 0..interrupts {
        let sent = Command::new("kill")
            .args(["-INT", &child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(sent.success());
    }
    let interrupted = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        assert!(
            interrupted.elapsed() < Duration::from_secs(20),
            "still running 20 s after Ctrl-C"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert_eq!(status.code(), Some(130), "{status:?}");
    assert!(outputs_in(dir.path()).is_empty(), "{:?}", outputs_in(dir.path()));
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_the_render_promptly_and_leaves_no_file() {
    interrupt_a_long_render(1);
}

/// A second Ctrl-C exits at once, without unwinding: the temporary file
/// must still go.
#[cfg(unix)]
#[test]
fn a_second_ctrl_c_exits_at_once_and_leaves_no_temporary_file() {
    interrupt_a_long_render(2);
}

#[test]
fn view_without_a_display_exits_with_status_2_and_says_why() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    let out = minirt(&["view", "ok.rt"], dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let why = if cfg!(feature = "view") {
        "needs a display"
    } else {
        "built without window support"
    };
    assert!(stderr(&out).contains(why), "{}", stderr(&out));
    assert!(outputs_in(dir.path()).is_empty());
}

#[test]
fn a_bare_scene_without_a_display_renders_and_says_so() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "plain.rt", SMALL_SCENE);
    let out = minirt(&["plain.rt", "--samples", "1"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let why = if cfg!(feature = "view") {
        "no display"
    } else {
        "without window support"
    };
    assert!(stderr(&out).contains(why), "{}", stderr(&out));
    assert!(dir.path().join("plain.png").exists());
}

/// Runs only in a build without the viewer
/// (`cargo test -p minirt-cli --no-default-features`): a display changes nothing.
#[cfg(not(feature = "view"))]
#[test]
fn a_build_without_window_support_renders_even_with_a_display_and_refuses_view() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "plain.rt", SMALL_SCENE);
    let with_display = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_minirt"))
            .args(args)
            .current_dir(dir.path())
            .env("DISPLAY", ":0")
            .output()
            .expect("the binary runs")
    };
    let out = with_display(&["plain.rt", "--samples", "1"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).contains("without window support"), "{}", stderr(&out));
    assert!(dir.path().join("plain.png").exists());
    let out = with_display(&["view", "plain.rt"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("built without window support"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn width_and_height_override_an_r_above_the_limit() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "huge.rt", &format!("{SMALL_SCENE}R 50000 50000\n"));
    let out = minirt(
        &[
            "render", "huge.rt", "-o", "out.png", "--width", "48", "--height", "32", "-q",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("out.png")), (48, 32));
    // One side alone is enough; the other follows R's aspect ratio (1:1 here).
    let out = minirt(
        &["render", "huge.rt", "-o", "one.png", "--width", "30", "-q"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("one.png")), (30, 30));
    // Without an override R is still range-checked, and R 0 always is.
    let out = minirt(&["check", "huge.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    write_scene(dir.path(), "zero.rt", &format!("{SMALL_SCENE}R 0 50\n"));
    let out = minirt(&["render", "zero.rt", "--width", "30", "-q"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
}

#[test]
fn one_of_width_and_height_keeps_the_scene_aspect_ratio() {
    let dir = tempfile::tempdir().expect("tempdir");
    // No R: the 1200×800 default.
    write_scene(dir.path(), "plain.rt", SMALL_SCENE);
    let out = minirt(
        &["render", "plain.rt", "-o", "w.png", "--width", "48", "-q"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("w.png")), (48, 32));
    write_scene(dir.path(), "tall.rt", &format!("{SMALL_SCENE}R 20 40\n"));
    let out = minirt(
        &["render", "tall.rt", "-o", "h.png", "--height", "25", "-q"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // 25 · 20 / 40 = 12.5, rounded to 13.
    assert_eq!(png_size(&dir.path().join("h.png")), (13, 25));
}

#[test]
fn a_misspelt_command_gets_a_suggestion() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "x.rt", SMALL_SCENE);
    let out = minirt(&["rendr", "x.rt"], dir.path());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert_eq!(stderr(&out), "error: unknown command 'rendr'; did you mean 'render'?\n");
    assert!(outputs_in(dir.path()).is_empty(), "{:?}", outputs_in(dir.path()));
    let out = minirt(&["chek", "x.rt"], dir.path());
    assert!(stderr(&out).contains("did you mean 'check'?"), "{}", stderr(&out));
}

#[test]
fn a_word_that_is_neither_command_nor_file_is_a_missing_scene_without_the_display_note() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = minirt(&["frobnicate"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let text = stderr(&out);
    assert!(text.contains("cannot read `frobnicate`: no such file"), "{text}");
    assert!(!text.contains("no display"), "{text}");
    assert!(!text.contains("did you mean"), "{text}");
}

#[test]
fn a_file_named_like_a_misspelt_command_is_read_as_a_scene() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "rendr", SMALL_SCENE);
    let out = minirt(&["rendr", "--width", "8", "--height", "8", "-q"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(png_size(&dir.path().join("rendr.png")), (8, 8));
}

#[test]
fn help_lists_the_commands_and_says_how_to_see_their_flags() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = minirt(&["--help"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for command in ["check ", "render ", "view ", "help "] {
        assert!(
            text.lines().any(|line| line.trim_start().starts_with(command)),
            "no line for {command}: {text}"
        );
    }
    assert!(
        text.contains("minirt help COMMAND") && text.contains("minirt COMMAND --help"),
        "{text}"
    );
    assert!(text.contains("Exit status"), "{text}");
}

#[test]
fn render_help_explains_every_flag() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = minirt(&["render", "--help"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for flag in [
        "--output",
        "--width",
        "--height",
        "--samples",
        "--bounces",
        "--threads",
        "--camera",
        "--strict",
        "--quiet",
        "--stats",
    ] {
        assert!(text.contains(flag), "{flag} missing: {text}");
    }
    // The long help says how each flag meets the scene's own fields.
    for explanation in [
        "aspect ratio",
        "480x320",
        "`R`",
        "samples field of the camera line",
        "bounces field of the camera line",
        "than the machine has CPUs",
        ".exr (linear 32-bit float)",
        "numbered from 1",
    ] {
        assert!(text.contains(explanation), "{explanation:?} missing: {text}");
    }
    assert_eq!(stdout(&minirt(&["help", "render"], dir.path())), text);
}

#[test]
fn threads_and_camera_zero_say_they_must_be_at_least_1() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ok.rt", SMALL_SCENE);
    for args in [
        &["render", "ok.rt", "--threads", "0"][..],
        &["render", "ok.rt", "--camera", "0"],
        &["check", "ok.rt", "--camera", "0"],
    ] {
        let out = minirt(args, dir.path());
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let text = stderr(&out);
        assert!(
            text.contains(&format!("invalid value '0' for '{} <N>': must be at least 1", args[2])),
            "{text}"
        );
    }
    assert!(outputs_in(dir.path()).is_empty(), "{:?}", outputs_in(dir.path()));
}

#[test]
fn an_output_that_is_a_directory_is_refused_before_the_scene_is_read() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir(dir.path().join("renders")).expect("mkdir");
    // A scene with errors: refusing the output first means they are never printed.
    write_scene(dir.path(), "bad.rt", "sph 0,0,0\n");
    for (output, shown) in [("renders/", "renders/"), ("renders", "renders"), ("new/", "new/")] {
        let out = minirt(&["render", "bad.rt", "-o", output], dir.path());
        assert_eq!(out.status.code(), Some(3), "{output}: {}", stderr(&out));
        assert_eq!(stderr(&out), format!("error: cannot write {shown}: is a directory\n"));
    }
    assert!(!dir.path().join("new").exists());
    assert_eq!(std::fs::read_dir(dir.path().join("renders")).expect("dir").count(), 0);
}

/// The CPUs the binary will see (the tests run it on the same machine).
fn cpus() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[test]
fn a_scene_asking_for_more_threads_than_cpus_runs_one_per_cpu_and_says_so() {
    let cpus = cpus();
    if cpus >= 32 {
        return; // 32 is the most a scene may ask for: nothing to cap on this machine.
    }
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "many.rt", &SMALL_SCENE.replace(" 60 1 1", " 60 1 1 36"));
    let out = minirt(
        &["render", "many.rt", "--width", "8", "--height", "8", "--stats"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    let cpu_word = if cpus == 1 { "CPU" } else { "CPUs" };
    let used = format!(
        "{cpus} thread{} (scene asked for 32, capped at {cpus} {cpu_word})",
        if cpus == 1 { "" } else { "s" }
    );
    let final_line = text.lines().next().unwrap_or_default();
    assert!(final_line.contains(&format!(", {used}, ")), "{text}");
    let stats_line = text.lines().find(|l| l.starts_with("threads")).unwrap_or_default();
    assert!(
        stats_line.ends_with(&format!("{cpus} (scene asked for 32, capped at {cpus} {cpu_word})")),
        "{text}"
    );
    // The command line is obeyed as given, with no note.
    let out = minirt(
        &["render", "many.rt", "--width", "8", "--height", "8", "--threads", "3"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains(", 3 threads, "), "{}", stdout(&out));
    // Above 32 it is cut to 32, with a warning.
    let out = minirt(
        &["render", "many.rt", "--width", "8", "--height", "8", "--threads", "40"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stdout(&out).contains(", 32 threads, "), "{}", stdout(&out));
    assert!(
        stderr(&out).contains("warning: --threads 40 is above 32"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_threads_warning_is_true_when_strict_makes_it_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "many.rt", &SMALL_SCENE.replace(" 60 1 1", " 60 1 1 36"));
    let out = minirt(&["check", "--strict", "many.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let text = stderr(&out);
    assert!(
        text.contains("many.rt:2:23: error: camera threads 36 is more than the 32 allowed\n"),
        "{text}"
    );
    assert!(!text.contains("using 32"), "nothing is rendered under --strict: {text}");
}

#[test]
fn check_counts_the_warnings_of_a_scene_that_is_ok() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Two warnings: FOV 180 and the file name.
    write_scene(dir.path(), "wide.txt", &SMALL_SCENE.replace(" 60 1 1", " 180 1 1"));
    let out = minirt(&["check", "wide.txt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.starts_with("wide.txt: ok, 2 warnings: 1 camera, 1 light,"),
        "{text}"
    );
    assert_eq!(stderr(&out).matches(": warning: ").count(), 2, "{}", stderr(&out));
}

#[test]
fn check_counts_the_warnings_left_out_of_the_listing_too() {
    let dir = tempfile::tempdir().expect("tempdir");
    // 60 cameras of FOV 180, one warning each: more than the 50 listed.
    let cameras = "c 0,0,-5 0,0,1 180\n".repeat(60);
    write_scene(
        dir.path(),
        "many.rt",
        &format!("A 0.2 255,255,255\n{cameras}L 0,3,-3 0.5\nsp 0,0,0 2 255,0,0\n"),
    );
    let out = minirt(&["check", "many.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stdout(&out).starts_with("many.rt: ok, 60 warnings: 60 cameras,"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn check_ends_with_a_count_of_errors_and_warnings_when_the_scene_fails() {
    let dir = tempfile::tempdir().expect("tempdir");
    // One error (the typo), one warning (FOV 180).
    let scene = SMALL_SCENE
        .replace("sp 0,0,0", "sph 0,0,0")
        .replace(" 60 1 1", " 180 1 1");
    write_scene(dir.path(), "typo.rt", &scene);
    let out = minirt(&["check", "typo.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert_eq!(text.lines().last(), Some("typo.rt: 1 error, 1 warning"), "{text}");
    assert!(stdout(&out).is_empty(), "{}", stdout(&out));
    // Under --strict the warning is printed, and counted, as an error.
    let out = minirt(&["check", "--strict", "typo.rt"], dir.path());
    let text = stderr(&out);
    assert_eq!(text.lines().last(), Some("typo.rt: 2 errors, 0 warnings"), "{text}");
    assert!(!text.contains("warning:"), "{text}");

    write_scene(dir.path(), "wide.rt", &SMALL_SCENE.replace(" 60 1 1", " 180 1 1"));
    let out = minirt(&["check", "--strict", "wide.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out).lines().last(),
        Some("wide.rt: 1 error, 0 warnings"),
        "{}",
        stderr(&out)
    );

    let out = minirt(&["check", "missing.rt"], dir.path());
    assert_eq!(
        stderr(&out).lines().last(),
        Some("missing.rt: 1 error, 0 warnings"),
        "{}",
        stderr(&out)
    );

    let scene = SMALL_SCENE.replace("255,0,0", "256,0,0").replace("0.8 255", "1.8 255");
    write_scene(dir.path(), "two.rt", &scene);
    let out = minirt(&["check", "two.rt"], dir.path());
    assert_eq!(
        stderr(&out).lines().last(),
        Some("two.rt: 2 errors, 0 warnings"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn a_file_with_very_many_problems_lists_the_first_50_and_counts_the_rest() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut scene = String::from("A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\n");
    scene.push_str(&"sph 0,0,0 1 255,0,0\n".repeat(1000));
    write_scene(dir.path(), "many.rt", &scene);
    let out = minirt(&["check", "many.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let text = stderr(&out);
    assert_eq!(text.matches(": error: unknown identifier").count(), 50, "{text}");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[lines.len() - 2], "... and 950 more errors", "{text}");
    assert_eq!(lines[lines.len() - 1], "many.rt: 1000 errors, 0 warnings");
}

#[test]
fn a_name_in_the_wrong_slot_prints_a_note_at_its_definition() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = format!("{SMALL_SCENE}sp 0,1,0 1 255,0,0 Check\nTC Check 0,0,0 255,255,255 1\n");
    write_scene(dir.path(), "slot.rt", &scene);
    let out = minirt(&["check", "slot.rt"], dir.path());
    let text = stderr(&out);
    assert!(
        text.contains("slot.rt:6:20: error: `Check` is a texture, not a material"),
        "{text}"
    );
    assert!(
        text.contains("slot.rt:7:4: note: `Check` is defined here\n7 | TC Check"),
        "{text}"
    );
}

#[test]
fn the_fov_180_warning_is_true_when_strict_makes_it_an_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "wide.rt", &SMALL_SCENE.replace(" 60 1 1", " 180 1 1"));
    let out = minirt(&["check", "--strict", "wide.rt"], dir.path());
    let text = stderr(&out);
    assert!(
        text.contains("error: camera field of view 180 would make the image plane infinite"),
        "{text}"
    );
    assert!(
        !text.contains("rendering with"),
        "nothing renders under --strict: {text}"
    );
    assert!(text.contains("without --strict, 179.9 is used"), "{text}");
}

#[test]
fn the_report_reads_exactly_as_format_md_shows_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = format!("{SMALL_SCENE}sph 0,0,0 5 255,0,0\nsp 0,1,0 1 255,0,0 Check\nTC Check 0,0,0 255,255,255 1\n");
    write_scene(dir.path(), "scene.rt", &scene);
    let out = minirt(&["check", "scene.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        "Error\n\
         scene.rt:6:1: error: unknown identifier `sph`\n\
         6 | sph 0,0,0 5 255,0,0\n\
         \x20 | ^^^\n\
         \x20 = help: did you mean `sp`?\n\
         scene.rt:7:20: error: `Check` is a texture, not a material\n\
         7 | sp 0,1,0 1 255,0,0 Check\n\
         \x20 |                    ^^^^^\n\
         \x20 = help: the first name after the color is the material; no material is defined: \
         add a line such as `M shiny 255,255,255 0.5` and put one before it\n\
         scene.rt:8:4: note: `Check` is defined here\n\
         8 | TC Check 0,0,0 255,255,255 1\n\
         \x20 |    ^^^^^\n\
         scene.rt: 2 errors, 0 warnings\n"
    );
}

#[test]
fn warnings_are_printed_with_their_line_and_strict_makes_them_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene = SMALL_SCENE.replace("0,0,1 60 1 1", "0,0,1 180 1 1");
    write_scene(dir.path(), "wide.rt", &scene);
    let out = minirt(&["check", "wide.rt"], dir.path());
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let warning = "wide.rt:2:16: warning: camera field of view 180 would make the image plane infinite\n\
                   2 | C 0,0,-5 0,0,1 180 1 1\n  |                ^^^\n  = help: use a field of view below 180; \
                   without --strict, 179.9 is used\n";
    assert_eq!(stderr(&out), warning);
    let out = minirt(&["check", "--strict", "wide.rt"], dir.path());
    assert_eq!(out.status.code(), Some(1));
    let as_error = warning.replace(": warning: ", ": error: ");
    assert_eq!(stderr(&out), format!("Error\n{as_error}wide.rt: 1 error, 0 warnings\n"));
}

//! `minirt render --orbit`: turntable frames, each the picture of a plain
//! render with that frame's camera (in either mode); `--frame K`; the animated GIF; and the
//! command lines that do not fit together.

mod common;

use common::{minirt, outputs_in, stderr, stdout, write_scene, SMALL_SCENE};
use std::path::Path;
use std::process::Output;

/// Runs `minirt ARGUMENTS` (split at spaces) in `dir`.
fn run(dir: &Path, arguments: &str) -> Output {
    let words: Vec<&str> = arguments.split_whitespace().collect();
    minirt(&words, dir)
}

/// Like [`run`], and checks that it succeeded.
fn run_ok(dir: &Path, arguments: &str) -> Output {
    let out = run(dir, arguments);
    assert_eq!(out.status.code(), Some(0), "minirt {arguments}: {}", stderr(&out));
    out
}

/// A folder holding SMALL_SCENE as `ball.rt`.
fn ball_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ball.rt", SMALL_SCENE);
    dir
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|error| panic!("{}: {error}", path.display()))
}

/// The PNG of a plain render of SMALL_SCENE with its camera line replaced
/// by `camera`, 48 pixels wide.
fn plain_render(dir: &Path, camera: &str) -> Vec<u8> {
    write_scene(dir, "plain.rt", &SMALL_SCENE.replace("C 0,0,-5 0,0,1 60 1 1", camera));
    run_ok(dir, "render plain.rt --width 48 -q -o plain.png");
    read(&dir.join("plain.png"))
}

#[test]
fn each_frame_is_a_plain_render_with_the_camera_turned_by_hand() {
    let dir = ball_folder();
    let out = run_ok(
        dir.path(),
        "render ball.rt --orbit 360 --frames 4 --width 48 -o turn_%04d.png",
    );
    assert!(
        stdout(&out).starts_with("turn_%04d.png (4 frames): 48×32"),
        "{}",
        stdout(&out)
    );
    let frames: Vec<String> = (0..4).map(|k| format!("turn_{k:04}.png")).collect();
    assert_eq!(outputs_in(dir.path()), frames);
    // The pivot is the sphere's centre (the floor plane is unbounded), on
    // the camera's axis: a quarter turn puts the camera at -x looking +x,
    // half a turn behind the sphere looking back.
    let by_hand = [
        "C 0,0,-5 0,0,1 60 1 1",
        "C -5,0,0 1,0,0 60 1 1",
        "C 0,0,5 0,0,-1 60 1 1",
        "C 5,0,0 -1,0,0 60 1 1",
    ];
    for (frame, camera) in frames.iter().zip(by_hand) {
        let plain = plain_render(dir.path(), camera);
        assert!(
            read(&dir.path().join(frame)) == plain,
            "{frame} differs from a render with `{camera}`"
        );
    }
    assert_ne!(read(&dir.path().join(&frames[0])), read(&dir.path().join(&frames[2])));
}

#[test]
fn a_path_mode_orbit_is_path_mode_renders_with_the_cameras_turned() {
    let dir = ball_folder();
    run_ok(
        dir.path(),
        "render ball.rt --mode path --samples 2 --orbit 360 --frames 4 --width 48 -q -o turn_%04d.png",
    );
    for (frame, camera) in [(0, "C 0,0,-5 0,0,1 60 1 1"), (1, "C -5,0,0 1,0,0 60 1 1")] {
        write_scene(
            dir.path(),
            "plain.rt",
            &SMALL_SCENE.replace("C 0,0,-5 0,0,1 60 1 1", camera),
        );
        run_ok(
            dir.path(),
            "render plain.rt --mode path --samples 2 --width 48 -q -o plain.png",
        );
        let path_mode = read(&dir.path().join("plain.png"));
        let classic = plain_render(dir.path(), camera);
        let picture = read(&dir.path().join(format!("turn_{frame:04}.png")));
        assert!(
            picture == path_mode,
            "frame {frame} differs from `{camera}` in path mode"
        );
        assert!(picture != classic, "frame {frame} is the classic picture");
    }
}

#[test]
fn frame_k_alone_is_frame_k_of_the_whole_orbit_and_default_names_follow_the_scene() {
    let dir = ball_folder();
    let orbit = "render ball.rt --orbit 90 --frames 3 --width 48 -q";
    run_ok(dir.path(), orbit);
    assert_eq!(
        outputs_in(dir.path()),
        ["ball_0000.png", "ball_0001.png", "ball_0002.png"]
    );
    run_ok(dir.path(), &format!("{orbit} --frame 2 -o only_%d.png"));
    assert_eq!(
        read(&dir.path().join("only_2.png")),
        read(&dir.path().join("ball_0002.png"))
    );
    assert!(!dir.path().join("only_0.png").exists());
}

#[test]
fn a_pivot_at_the_eye_turns_the_camera_on_the_spot() {
    let dir = ball_folder();
    let orbit = "render ball.rt --orbit 360 --frames 2 --frame 1 --pivot 0,0,-5";
    run_ok(dir.path(), &format!("{orbit} --width 48 -q -o back.png"));
    assert!(read(&dir.path().join("back.png")) == plain_render(dir.path(), "C 0,0,-5 0,0,-1 60 1 1"));
}

#[test]
fn a_gif_holds_every_frame_with_delays_adding_up_to_the_frame_rate() {
    let dir = ball_folder();
    run_ok(
        dir.path(),
        "render ball.rt --orbit 360 --frames 5 --width 48 --fps 10 -o turn.gif",
    );
    assert_eq!(outputs_in(dir.path()), ["turn.gif"]);
    let file = std::fs::File::open(dir.path().join("turn.gif")).expect("gif");
    let mut decoder = gif::DecodeOptions::new().read_info(file).expect("a GIF");
    assert_eq!((decoder.width(), decoder.height()), (48, 32));
    let mut delays = Vec::new();
    while let Some(frame) = decoder.read_next_frame().expect("a frame") {
        delays.push(frame.delay);
    }
    assert_eq!(delays, [10; 5]);
}

/// Runs `minirt render ball.rt ARGUMENTS` on `scene` and checks it is
/// refused with exit status 2, a message containing `expected`, and no file
/// written.
fn refused_scene(scene: &str, arguments: &str, expected: &str) {
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "ball.rt", scene);
    let out = run(dir.path(), &format!("render ball.rt {arguments}"));
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{arguments}: {message}");
    assert!(
        message.starts_with("error: ") && message.contains(expected),
        "{arguments}: {message}"
    );
    assert!(
        outputs_in(dir.path()).is_empty(),
        "{arguments}: {:?}",
        outputs_in(dir.path())
    );
}

#[test]
fn flags_that_do_not_fit_together_are_usage_errors_that_say_why() {
    let refused = |arguments: &str, expected: &str| refused_scene(SMALL_SCENE, arguments, expected);
    refused("--frames 4", "--orbit <DEGREES>");
    refused("--orbit 360", "--frames <N>");
    refused("--pivot 0,0,0", "--orbit <DEGREES>");
    refused(
        "--orbit 360 --frames 4 -o turn.png",
        "the output name needs a frame number: -o turn_%04d.png (got turn.png); or write one GIF with -o turn.gif",
    );
    refused("--orbit 360 --frames 4 --frame 4", "--frame 4 is past the last frame");
    refused("--orbit 360 --frames 0", "0 is not in 1..=100000");
    refused("--orbit 360 --frames 4 --fps 0 -o t.gif", "0 is not in 1..=100");
    refused("--orbit 360 --frames 4 --fps 12", "--fps sets the speed of a GIF");
    refused("--orbit 360 --frames 4 -o t_%04d.gif", "takes no frame number");
    refused(
        "--orbit 360 --frames 4 --frame 1 -o t.gif",
        "--frame writes one picture",
    );
    refused(
        "--orbit 360 --frames 4 -o t_%s.png",
        "needs one frame number, %d or %04d",
    );
    refused("--orbit 360 --frames 4 -o t_%d_%d.png", "and no other `%`");
    refused("--orbit full --frames 4", "finite number of degrees");
    refused("--orbit 360 --frames 4 --pivot 1,2", "three finite numbers");
    refused("--orbit 360 --frames 4 -o t_%04d.jpg", "unsupported output format");
}

#[test]
fn a_scene_of_planes_alone_needs_a_pivot() {
    let planes = "A 0.2 255,255,255\nC 0,1,-5 0,0,1 60 1 1\nL 0,3,0 0.8\npl 0,0,0 0,1,0 200,200,200\n";
    refused_scene(
        planes,
        "--orbit 90 --frames 2",
        "ball.rt: the scene has no bounded object",
    );
    let dir = tempfile::tempdir().expect("tempdir");
    write_scene(dir.path(), "floor.rt", planes);
    run_ok(
        dir.path(),
        "render floor.rt --orbit 90 --frames 2 --pivot=-1,0,0 --width 16 -q",
    );
    assert_eq!(outputs_in(dir.path()), ["floor_0000.png", "floor_0001.png"]);
}

//! The viewer's `C` line, pasted into the scene in place of its camera,
//! renders the very bytes the viewer renders through its flown camera
//! (without a window: the same library calls the viewer's render thread
//! makes, `PreparedScene::set_camera` then `render`).

use minirt::{NoProgress, PreparedScene, RenderSettings, Scene};
use minirt_view::c_line::c_line;
use minirt_view::camera_control::{look, translate};

const SCENE: &str = "\
R 64 48
A 0.2 255,255,255
C 0,1,6 0,-0.2,-1 70 4
L -3,4,4 0.8 255,240,220
M mirror 230,230,230 0.8
M plain 120,120,200 0
TC checks 255,255,255 30,30,30 0.5
sp 0,0.5,0 2 200,40,40
sp 2,0.5,-1 1 40,200,40 mirror
cy -2,0,-1 0,1,0.2 1 2 40,40,200
pl 0,-0.5,0 0,1,0 120,120,200 plain checks
";

fn load(text: &str) -> Scene {
    Scene::from_str(text, "flown.rt").expect("valid scene")
}

fn pixels(prepared: &PreparedScene, scene: &Scene) -> Vec<u8> {
    let settings = RenderSettings::from_scene(scene);
    let (film, _) = minirt::render(prepared, &settings, &NoProgress).expect("not cancelled");
    film.to_rgb8()
}

/// `SCENE` with its camera line replaced by `line`.
fn with_camera(line: &str) -> String {
    SCENE
        .lines()
        .map(|l| if l.starts_with("C ") { line } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_printed_line_renders_the_flown_view_byte_for_byte() {
    let scene = load(SCENE);
    let mut prepared = PreparedScene::new(&scene);
    let mut camera = scene.camera().clone();
    let moves: [(f64, f64, f64, f64, f64); 5] = [
        (0.0, 0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 1.0, 0.3, 0.1),
        (23.0, -7.5, 0.0, 0.0, 0.0),
        (-41.3, 12.9, -0.7, 1.1, 0.45),
        (0.2, -0.1, 0.33, -0.25, -0.05),
    ];
    for (yaw, pitch, forward, right, up) in moves {
        // The first two keep the scene's own direction (unmoved, then only moved).
        if (yaw, pitch) != (0.0, 0.0) {
            look(&mut camera, yaw, pitch);
        }
        translate(&mut camera, forward, right, up, 0.37);
        prepared.set_camera(&camera);
        let flown = pixels(&prepared, &scene);
        let line = c_line(&camera);
        let pasted = load(&with_camera(&line));
        assert_eq!(pixels(&PreparedScene::new(&pasted), &pasted), flown, "{line}");
    }
}

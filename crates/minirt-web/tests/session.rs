//! The browser build's session, natively: its blocks, added pass by pass in
//! any order of blocks, give `minirt::render`'s bytes in either mode; its reports carry the
//! library's diagnostics; the C-ABI functions answer through the result
//! buffer and refuse bad calls with a message.

use glam::Vec3;
use minirt::render::TileRect;
use minirt::scene::RenderMode;
use minirt::{render, NoProgress, PreparedScene, RenderSettings, Scene};
use minirt_web::abi;
use minirt_web::buffer::result_bytes;
use minirt_web::pixels::rgba_of_sums;
use minirt_web::Session;

const SCENE: &str = "R 50 30\nA 0.2 255,255,255\nC 0,1,6 0,-0.15,-1 60 5 2\nL -3,4,4 0.8\n\
                     sp -1,0,0 2 230,60,60 shiny\nsp 1.2,0,-1 2 220,220,220 mirror\n\
                     pl 0,-1,0 0,1,0 255,255,255 floor check\nMA shiny 230,60,60 0 0.8 0.6 40\n\
                     M mirror 220,220,220 0.5\nM floor 255,255,255 0\nTC check 255,255,255 30,30,30 1\n";

#[test]
fn blocks_added_pass_by_pass_give_the_batch_bytes() {
    for mode in [RenderMode::Classic, RenderMode::Path] {
        let mut session = Session::new();
        session.set_mode(Some(mode));
        assert!(session.load(SCENE).ok);
        let (width, height) = session.size().expect("loaded");
        let blocks: Vec<TileRect> = minirt::render::tiles::tiles(TileRect::whole(width, height));
        let mut sums: Vec<Vec<Vec3>> = blocks
            .iter()
            .map(|b| vec![Vec3::ZERO; b.pixel_count() as usize])
            .collect();
        // Sample ranges 0..1, 1..3, 3..5, blocks in reverse order each pass.
        for samples in [0..1, 1..3, 3..5] {
            for (block, sums) in blocks.iter().zip(&mut sums).rev() {
                session.render_block(*block, samples.clone(), sums).expect("inside");
            }
        }
        let encoding = session.encoding().expect("loaded");
        let mut picture = vec![0u8; (width * height * 4) as usize];
        for (block, sums) in blocks.iter().zip(&sums) {
            let rgba = rgba_of_sums(block.width, block.height, sums, 5, encoding);
            for row in 0..block.height {
                let from = (row * block.width * 4) as usize;
                let to = (((block.y + row) * width + block.x) * 4) as usize;
                picture[to..to + (block.width * 4) as usize]
                    .copy_from_slice(&rgba[from..from + (block.width * 4) as usize]);
            }
        }
        let scene = Scene::from_str(SCENE, "scene.rt").expect("valid");
        let settings = RenderSettings {
            mode,
            ..RenderSettings::from_scene(&scene)
        };
        let (film, _) = render(&PreparedScene::new(&scene), &settings, &NoProgress).expect("done");
        let rgb: Vec<u8> = picture.chunks(4).flat_map(|pixel| pixel[..3].to_vec()).collect();
        let batch = film.encoded(settings.encoding()).to_rgb8();
        assert!(
            rgb == batch,
            "{mode:?}: the session's blocks differ from minirt::render"
        );
    }
}

#[test]
fn reports_carry_the_library_diagnostics() {
    let session = Session::new();
    let report = session.check("A 0.2 255,255,255\nC 0,0,0 0,0,1 60\nsph 0,0,0 1 255,0,0\n");
    assert!(!report.ok);
    let marker = &report.diagnostics[0];
    assert_eq!((marker.line, marker.column, marker.from, marker.to), (3, 1, 35, 38));
    assert_eq!(marker.kind, "UnknownIdentifier");
    assert!(
        marker.help.as_deref().is_some_and(|help| help.contains("`sp`")),
        "{:?}",
        marker.help
    );
    assert!(report.text.starts_with("scene.rt:3:1: error: "), "{}", report.text);
}

#[test]
fn a_failed_load_keeps_the_previous_scene() {
    let mut session = Session::new();
    assert!(session.load(SCENE).ok);
    assert!(!session.load("sph\n").ok);
    assert_eq!(session.size(), Some((50, 30)));
}

#[test]
fn bad_calls_are_refused_with_a_message() {
    let mut session = Session::new();
    let block = TileRect {
        x: 0,
        y: 0,
        width: 2,
        height: 2,
    };
    assert_eq!(
        session.render_block(block, 0..1, &mut [Vec3::ZERO; 4]),
        Err("no scene is loaded".into())
    );
    assert!(session.load(SCENE).ok);
    let outside = TileRect {
        x: 49,
        y: 0,
        width: 2,
        height: 2,
    };
    assert!(session.render_block(outside, 0..1, &mut [Vec3::ZERO; 4]).is_err());
    assert!(session.render_block(block, 4..6, &mut [Vec3::ZERO; 4]).is_err());
    assert!(session.render_block(block, 0..1, &mut [Vec3::ZERO; 3]).is_err());
    assert!(session.set_camera([0.0; 3], [0.0; 3]).is_err());
    assert!(session.set_camera([f64::NAN, 0.0, 0.0], [0.0, 0.0, 1.0]).is_err());
    assert!(session.set_camera([0.0, 1.0, 6.0], [0.0, 0.0, -2.0]).is_ok());
}

#[test]
fn the_exports_answer_through_the_result_buffer() {
    let text = SCENE.as_bytes();
    // SAFETY: `text` is `len` readable bytes.
    assert_eq!(unsafe { abi::minirt_load(text.as_ptr(), text.len()) }, abi::SCENE_OK);
    let report: serde_json::Value = serde_json::from_slice(&result_bytes()).expect("JSON");
    assert_eq!(report["scene"]["width"], 50);
    let mut sums = vec![0u8; 4 * 4 * 12];
    // SAFETY: 4 × 4 pixels of 12 bytes each (a block in the middle, on the spheres).
    let status = unsafe { abi::minirt_render_block(20, 12, 4, 4, 0, 1, sums.as_mut_ptr()) };
    assert_eq!(status, abi::OK);
    assert_eq!(result_bytes().len(), 4 * 4 * 4);
    assert!(sums.iter().any(|&byte| byte != 0), "the sums were written back");
    // SAFETY: as above.
    let refused = unsafe { abi::minirt_render_block(48, 0, 4, 4, 0, 1, sums.as_mut_ptr()) };
    assert_eq!(refused, abi::REFUSED);
    assert!(String::from_utf8(result_bytes()).expect("UTF-8").contains("not inside"));
    assert_eq!(abi::minirt_set_camera(0.0, 0.0, 0.0, 0.0, 0.0, 0.0), abi::REFUSED);
    let bad = [0xffu8, 0xfe];
    // SAFETY: two readable bytes.
    assert_eq!(unsafe { abi::minirt_check(bad.as_ptr(), bad.len()) }, abi::REFUSED);
}

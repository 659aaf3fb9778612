//! The camera as a ready-to-paste `C` line that gives back exactly that
//! camera: pasted into the scene, `minirt render` renders the viewer's
//! picture byte for byte.
//!
//! - Each number is written with the fewest digits that read back as the
//!   very same f64 (Rust's shortest round-trip formatting, which the
//!   parser's correctly rounded reading undoes), in plain decimals, or with
//!   an exponent (`1.5e-7`) below 1e-4, where plain decimals get long; the
//!   format accepts both (docs/format.md, "Lexical rules"). The viewer
//!   keeps the position inside the format's range of numbers
//!   (`camera_control::translate`).
//! - A scene normalizes the orientation it reads
//!   ([`minirt::scene::unit_direction`]), and normalizing a unit vector
//!   again may move its last bits (a quarter of random directions), so the
//!   orientation written is the first of a few vectors next to the camera's
//!   direction — within two units in the last place of each component, of
//!   the direction itself or of it scaled to a largest component of ±1 —
//!   that a scene normalizes to exactly that direction, bit for bit. The
//!   viewer's directions are always ones a scene can hold (the scene's own,
//!   or normalized the scene's way after each turn, `camera_control::look`);
//!   for those one was found in every one of four million random tries.
//!   Should none be found, the direction itself is written.

use glam::DVec3;
use minirt::render::settings::{DEFAULT_BOUNCES, DEFAULT_SAMPLES};
use minirt::scene::{unit_direction, Camera};

/// How many units in the last place an orientation component may be moved.
const NUDGE: i64 = 2;

/// The camera as a `C` line: position, orientation, FOV, and the samples /
/// bounces / threads fields the scene's camera line had. Read back, it is
/// `camera` (its direction as a scene normalizes it) bit for bit.
pub fn c_line(camera: &Camera) -> String {
    let mut line = format!(
        "C {} {} {}",
        vector(camera.position),
        vector(written_orientation(camera.direction)),
        number(camera.fov_degrees)
    );
    let given = if camera.threads.is_some() {
        3
    } else if camera.bounces.is_some() {
        2
    } else {
        usize::from(camera.samples.is_some())
    };
    let fields = [
        camera.samples.unwrap_or(DEFAULT_SAMPLES),
        camera.bounces.unwrap_or(DEFAULT_BOUNCES),
        camera.threads.unwrap_or(1),
    ];
    for field in &fields[..given] {
        line.push_str(&format!(" {field}"));
    }
    line
}

/// An orientation that a scene normalizes to exactly `direction` (every
/// component in [−1, 1]), or `direction` itself when none is found nearby.
pub fn written_orientation(direction: DVec3) -> DVec3 {
    let largest = direction.abs().max_element();
    let bases = [direction, direction / largest];
    let mut offsets: Vec<[i64; 3]> = Vec::new();
    for x in -NUDGE..=NUDGE {
        for y in -NUDGE..=NUDGE {
            for z in -NUDGE..=NUDGE {
                offsets.push([x, y, z]);
            }
        }
    }
    offsets.sort_by_key(|offset| offset.iter().map(|k| k.abs()).sum::<i64>());
    bases
        .iter()
        .flat_map(|base| offsets.iter().filter_map(move |offset| nudged(*base, *offset)))
        .find(|candidate| unit_direction(*candidate).is_some_and(|unit| same_bits(unit, direction)))
        .unwrap_or(direction)
}

/// `base` with each component moved by `offset` units in the last place
/// (zeros kept as they are), if every component stays finite, in [−1, 1]
/// and on its side of zero.
fn nudged(base: DVec3, offset: [i64; 3]) -> Option<DVec3> {
    let mut components = base.to_array();
    for (component, k) in components.iter_mut().zip(offset) {
        if *component == 0.0 || k == 0 {
            continue;
        }
        let sign = component.to_bits() & (1 << 63);
        let magnitude = (component.to_bits() & !(1 << 63)).checked_add_signed(k)?;
        let moved = f64::from_bits(sign | magnitude);
        if magnitude == 0 || !moved.is_finite() || moved.abs() > 1.0 {
            return None;
        }
        *component = moved;
    }
    Some(DVec3::from_array(components))
}

/// True when `a` and `b` have the same bits (`-0` is not `0`: a ray's
/// direction keeps the sign of a zero, and a slab test sees it).
fn same_bits(a: DVec3, b: DVec3) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

/// `x,y,z` with [`number`] components.
fn vector(value: DVec3) -> String {
    format!("{},{},{}", number(value.x), number(value.y), number(value.z))
}

/// `value` with the fewest digits that read back as exactly `value`:
/// plain decimals, or an exponent for magnitudes below 1e-4 (`-0` stays `-0`).
fn number(value: f64) -> String {
    if value != 0.0 && value.abs() < 1e-4 {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera_control::{look, translate};
    use minirt::Scene;

    const BASE: &str = "A 0.2 255,255,255\nL 0,5,0 0.5\nsp 0,0,-5 1 255,0,0\n";

    fn camera_of(line: &str) -> Camera {
        Scene::from_str(&format!("{BASE}{line}\n"), "t.rt")
            .expect("valid scene")
            .camera()
            .clone()
    }

    /// The fields a render reads, as bits.
    fn bits(camera: &Camera) -> Vec<u64> {
        let mut bits: Vec<u64> = camera.position.to_array().iter().map(|x| x.to_bits()).collect();
        bits.extend(camera.direction.to_array().iter().map(|x| x.to_bits()));
        bits.push(camera.fov_degrees.to_bits());
        bits
    }

    #[test]
    fn numbers_read_back_exactly() {
        for value in [
            0.1,
            -0.5,
            1.0 / 3.0,
            2147483647.0,
            -2147483648.0,
            1e-7,
            -3.25e-300,
            70.0,
            5e-324,
        ] {
            let text = number(value);
            let read = minirt::format::fields::number(&text).expect("a number");
            assert_eq!(read.to_bits(), value.to_bits(), "{text}");
        }
        assert_eq!(number(-0.0), "-0");
        assert_eq!(number(60.0), "60");
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(1.5e-7), "1.5e-7");
    }

    #[test]
    fn the_line_reads_back_as_the_very_camera() {
        for camera_line in [
            "C -1.5,2,10 0.3,-0.2,-1 70",
            "C 0,1,6 0,0,-1 90 16 4",
            "C 3,3,3 -1,-1,-1 45 8 2 2",
            "C 0,1,-6 0,0,1 179.9 5",
        ] {
            let mut camera = camera_of(camera_line);
            assert_eq!(
                bits(&camera_of(&c_line(&camera))),
                bits(&camera),
                "unmoved {camera_line}"
            );
            look(&mut camera, 17.0, -8.0);
            translate(&mut camera, 0.7, -0.3, 0.2, 1.3);
            let line = c_line(&camera);
            let parsed = camera_of(&line);
            assert_eq!(bits(&parsed), bits(&camera), "{line}");
            assert_eq!(
                (parsed.samples, parsed.bounces, parsed.threads),
                (camera.samples, camera.bounces, camera.threads)
            );
        }
        assert_eq!(c_line(&camera_of("C 0,0,0 0,0,-1 60 5")), "C 0,0,0 0,0,-1 60 5");
    }

    #[test]
    fn every_turn_and_every_scene_direction_is_written_exactly() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut random = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut camera = camera_of("C 0,0,0 0,0,-1 60");
        for _ in 0..20_000 {
            look(&mut camera, random() * 180.0, random() * 90.0);
            let written = written_orientation(camera.direction);
            assert!(written.abs().max_element() <= 1.0);
            let unit = unit_direction(written).expect("not zero");
            assert!(same_bits(unit, camera.direction), "{:?}", camera.direction);
            let scene = DVec3::new(random(), random(), random());
            if let Some(direction) = unit_direction(scene) {
                let unit = unit_direction(written_orientation(direction)).expect("not zero");
                assert!(same_bits(unit, direction), "{direction:?} from {scene:?}");
            }
        }
    }

    #[test]
    fn zeros_keep_their_sign() {
        let direction = DVec3::new(-0.0, 0.0, -1.0);
        let written = written_orientation(direction);
        assert!(same_bits(written, direction));
        assert_eq!(vector(written), "-0,0,-1");
    }
}

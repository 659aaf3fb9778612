//! The watertight triangle test for four rays at once, one SIMD lane per
//! ray, for packets whose rays share their ray-frame axes (coherent camera
//! and shadow rays nearly always do). Each lane goes through the very
//! floating-point operations of [`Triangle::intersect_with`], in the same
//! order (IEEE single precision is the same in a vector lane as in a
//! scalar register, and nothing is fused), so every lane gets exactly the
//! single-ray answer; a lane that lands exactly on an edge in f32 — where
//! the single-ray test decides in f64 — is handed to the single-ray test.

use super::bvh::PACKET_SIZE;
use super::{Ray, Triangle, TriangleRay};
use glam::{BVec4A, Vec2, Vec3, Vec4};

/// What four rays with the same frame axes share for the test: the axes,
/// and per lane the origin in frame order and the shear.
pub struct TrianglePacket {
    axes: [usize; 3],
    origin: [Vec4; 3],
    shear: [Vec4; 3],
}

impl TrianglePacket {
    /// The packet of `rays` (whose frames are `frames`), or `None` when
    /// their frames do not put the same axes first (they are then tested
    /// one by one).
    #[inline]
    pub fn new(rays: &[Ray; PACKET_SIZE], frames: &[TriangleRay; PACKET_SIZE]) -> Option<TrianglePacket> {
        let axes = frames[0].axes();
        if frames.iter().any(|frame| frame.axes() != axes) {
            return None;
        }
        let lanes = |value: &dyn Fn(usize) -> f32| Vec4::from_array(std::array::from_fn(value));
        let origin = axes.map(|axis| lanes(&|lane| rays[lane].origin[axis]));
        let shears = frames.map(|frame| frame.shear());
        let shear = [0, 1, 2].map(|k| lanes(&|lane| shears[lane][k]));
        Some(TrianglePacket { axes, origin, shear })
    }
}

impl Triangle {
    /// [`Triangle::intersect_with`] for the lanes of `packet` whose bit is
    /// set in `cast`, each up to its own `t_max` lane: lane `i` gets what
    /// `intersect_with(&rays[i], &frames[i], t_min, t_max[i])` gives, bit for
    /// bit (`rays` and `frames` are the packet's); the other lanes `None`.
    #[inline]
    pub fn intersect_packet(
        &self,
        packet: &TrianglePacket,
        rays: &[Ray; PACKET_SIZE],
        frames: &[TriangleRay; PACKET_SIZE],
        t_min: f32,
        t_max: Vec4,
        cast: u32,
    ) -> [Option<(f32, Vec2)>; PACKET_SIZE] {
        let [x, y, z] = packet.axes;
        let [origin_x, origin_y, origin_z] = packet.origin;
        let [shear_x, shear_y, shear_z] = packet.shear;
        // The vertices relative to the origins, in the ray frame, sheared.
        let relative = |vertex: Vec3| {
            let vertex = vertex.to_array();
            let (px, py, pz) = (
                Vec4::splat(vertex[x]) - origin_x,
                Vec4::splat(vertex[y]) - origin_y,
                Vec4::splat(vertex[z]) - origin_z,
            );
            (px - shear_x * pz, py - shear_y * pz, pz)
        };
        let [(ax, ay, az), (bx, by, bz), (cx, cy, cz)] = self.vertices.map(relative);
        let weight_a = cx * by - cy * bx;
        let weight_b = ax * cy - ay * cx;
        let weight_c = bx * ay - by * ax;
        let zero = Vec4::ZERO;
        let on_edge = weight_a.cmpeq(zero) | weight_b.cmpeq(zero) | weight_c.cmpeq(zero);
        let any_negative = weight_a.cmplt(zero) | weight_b.cmplt(zero) | weight_c.cmplt(zero);
        let any_positive = weight_a.cmpgt(zero) | weight_b.cmpgt(zero) | weight_c.cmpgt(zero);
        let determinant = weight_a + weight_b + weight_c;
        let scaled_t = (weight_a * az + weight_b * bz + weight_c * cz) * shear_z;
        let t = scaled_t / determinant;
        let inside = !(any_negative & any_positive) & determinant.cmpne(zero);
        let hit = inside & t.cmpgt(Vec4::splat(t_min)) & t.cmplt(t_max);
        let (u, v) = (weight_b / determinant, weight_c / determinant);
        let (hit, on_edge) = (lane_bits(hit), lane_bits(on_edge));
        std::array::from_fn(|lane| {
            if cast & (1 << lane) == 0 {
                None
            } else if on_edge & (1 << lane) != 0 {
                self.intersect_with(&rays[lane], &frames[lane], t_min, t_max[lane])
            } else {
                (hit & (1 << lane) != 0).then(|| (t[lane], Vec2::new(u[lane], v[lane])))
            }
        })
    }
}

/// The lane mask of `mask` (bit `i` for lane `i`).
#[inline]
fn lane_bits(mask: BVec4A) -> u32 {
    mask.bitmask()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testing::numbers;

    #[test]
    fn every_lane_gets_the_single_ray_answer_bit_for_bit() {
        let mut next = numbers(0x2545_F491_4F6C_DD1D);
        let mut tested = [0usize; 2];
        for round in 0..20_000 {
            let triangle = Triangle::new(
                Vec3::new(next(), next(), 2.0 + next()),
                Vec3::new(next(), next(), 2.0 + next()),
                Vec3::new(next(), next(), 2.0 + next()),
            );
            // Four rays from near one point towards +z, like a pixel block's;
            // every seventh round one goes through a vertex exactly.
            let base = Vec3::new(next() * 0.1, next() * 0.1, -1.0);
            let rays: [Ray; PACKET_SIZE] = std::array::from_fn(|lane| {
                let origin = base + Vec3::new(lane as f32 * 0.01, 0.0, 0.0);
                let target = if round % 7 == 0 && lane == 0 {
                    triangle.vertices[1]
                } else {
                    Vec3::new(next() * 0.8, next() * 0.8, 2.0)
                };
                Ray {
                    origin,
                    direction: (target - origin).normalize(),
                }
            });
            let frames = rays.map(|ray| TriangleRay::new(ray.direction));
            let Some(packet) = TrianglePacket::new(&rays, &frames) else {
                continue;
            };
            let t_max = Vec4::new(f32::INFINITY, 3.0, 2.5, f32::INFINITY);
            let cast = if round % 5 == 0 { 0b1011 } else { 0b1111 };
            let lanes = triangle.intersect_packet(&packet, &rays, &frames, 1e-4, t_max, cast);
            for lane in 0..PACKET_SIZE {
                let single = (cast & (1 << lane) != 0)
                    .then(|| triangle.intersect_with(&rays[lane], &frames[lane], 1e-4, t_max[lane]))
                    .flatten();
                let bits = |hit: Option<(f32, Vec2)>| hit.map(|(t, uv)| (t.to_bits(), uv.x.to_bits(), uv.y.to_bits()));
                assert_eq!(bits(lanes[lane]), bits(single), "round {round}, lane {lane}");
                tested[usize::from(single.is_some())] += 1;
            }
        }
        assert!(
            tested[0] > 1000 && tested[1] > 1000,
            "hits and misses both tested: {tested:?}"
        );
    }

    #[test]
    fn rays_with_other_frame_axes_are_no_packet() {
        let ray = |direction: Vec3| Ray {
            origin: Vec3::ZERO,
            direction: direction.normalize(),
        };
        let rays = [ray(Vec3::Z), ray(Vec3::Z), ray(Vec3::X), ray(Vec3::Z)];
        let frames = rays.map(|ray| TriangleRay::new(ray.direction));
        assert!(TrianglePacket::new(&rays, &frames).is_none());
        let along = [ray(Vec3::Z); PACKET_SIZE];
        assert!(TrianglePacket::new(&along, &along.map(|ray| TriangleRay::new(ray.direction))).is_some());
    }
}

//! One light at the four hits of a packet, one SIMD lane per hit: the
//! shadow rays ([`SurfaceHit::shadow_ray`]) and what the light adds where
//! it gets through ([`SurfaceHit::lit_by`], the Phong terms), with the very
//! floating-point operations of the single-hit code, in the same order
//! (IEEE single precision is the same in a vector lane as in a scalar
//! register, nothing is fused, and the square roots and `powf` are taken
//! lane by lane), so each lane's color is the single hit's, bit for bit.
//! `tests/it/progressive.rs` holds it so: a render through packets equals
//! the same picture traced ray by ray, bit for bit, on a scene of every
//! shape and several materials (one ulp off anywhere fails it).

use crate::geometry::{lane_mask, shadow_ray_limit, Ray, PACKET_SIZE};
use crate::maths;
use crate::render::light::Light;
use crate::render::material::{Material, Phong};
use crate::render::shade::SurfaceHit;
use glam::{Vec3, Vec4};

/// Three coordinates of four lanes.
#[derive(Debug, Clone, Copy)]
struct Lanes {
    x: Vec4,
    y: Vec4,
    z: Vec4,
}

impl Lanes {
    fn gather(vectors: [Vec3; PACKET_SIZE]) -> Lanes {
        let axis = |axis: usize| Vec4::from_array(vectors.map(|vector| vector[axis]));
        Lanes {
            x: axis(0),
            y: axis(1),
            z: axis(2),
        }
    }

    /// The four vectors, lane by lane.
    fn vectors(&self) -> [Vec3; PACKET_SIZE] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        std::array::from_fn(|lane| Vec3::new(x[lane], y[lane], z[lane]))
    }

    /// `Vec3::dot` lane by lane: `(x·x' + y·y') + z·z'`.
    fn dot(&self, other: &Lanes) -> Vec4 {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    fn minus(&self, other: &Lanes) -> Lanes {
        Lanes {
            x: self.x - other.x,
            y: self.y - other.y,
            z: self.z - other.z,
        }
    }

    fn negated(&self) -> Lanes {
        Lanes {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }

    fn divided_by(&self, divisor: Vec4) -> Lanes {
        Lanes {
            x: self.x / divisor,
            y: self.y / divisor,
            z: self.z / divisor,
        }
    }

    /// `factor * vector` (`f32 * Vec3`) lane by lane.
    fn scaled(&self, factor: Vec4) -> Lanes {
        Lanes {
            x: factor * self.x,
            y: factor * self.y,
            z: factor * self.z,
        }
    }

    /// `Vec3::length` lane by lane (the square root of [`Lanes::dot`]).
    fn length(&self) -> Vec4 {
        Vec4::from_array(self.dot(self).to_array().map(f32::sqrt))
    }
}

/// The hits of a packet, gathered lane by lane once for all the lights.
pub(super) struct SurfaceLanes {
    /// The lanes with a surface.
    present: u32,
    /// The hit points, lane by lane (where lights are aimed from).
    points: [Vec3; PACKET_SIZE],
    point: Lanes,
    smooth_normal: Lanes,
    origin: Lanes,
    normal: Lanes,
    base_color: Lanes,
    view: Lanes,
    diffuse: Vec4,
    /// Each lane's Phong parameters (zero where there is no surface).
    phong: [Phong; PACKET_SIZE],
}

impl SurfaceLanes {
    /// The lanes of `surfaces`.
    pub fn new(surfaces: &[Option<SurfaceHit>; PACKET_SIZE]) -> SurfaceLanes {
        let field = |value: fn(&SurfaceHit) -> Vec3| {
            Lanes::gather(std::array::from_fn(|lane| {
                surfaces[lane].as_ref().map_or(Vec3::ZERO, value)
            }))
        };
        let phong = surfaces.each_ref().map(|surface| match surface {
            Some(surface) => {
                let Material::Phong(phong) = surface.look.material;
                phong
            }
            None => Phong {
                diffuse: 0.0,
                specular: 0.0,
                shininess: 0.0,
            },
        });
        let points = std::array::from_fn(|lane| surfaces[lane].as_ref().map_or(Vec3::ZERO, |surface| surface.point));
        SurfaceLanes {
            present: lane_mask(surfaces.each_ref().map(Option::is_some)),
            points,
            point: Lanes::gather(points),
            smooth_normal: field(|surface| surface.smooth_normal),
            origin: field(|surface| surface.shadow_origin),
            normal: field(|surface| surface.normal),
            base_color: field(|surface| surface.base_color),
            view: field(|surface| surface.view),
            diffuse: Vec4::from_array(phong.map(|phong| phong.diffuse)),
            phong,
        }
    }
}

/// The shadow rays of one light from the hits of a packet: per lane the
/// ray, how far it looks, and the mask of lanes that cast one (a hit with a
/// surface, the light on its side); then what the light adds to each.
pub(super) struct LightLanes {
    /// The rays (lanes not cast carry a cast lane's ray, or an unused one).
    pub rays: [Ray; PACKET_SIZE],
    /// How far each looks for occluders.
    pub distances: [f32; PACKET_SIZE],
    /// The lanes with a shadow ray.
    pub cast: u32,
    /// Unit direction from each hit point to the light.
    direction: Lanes,
    radiance: Vec3,
}

impl LightLanes {
    /// The shadow rays towards `light` (the scene's light `light_index`)
    /// from `surfaces`, as [`SurfaceHit::shadow_ray`] gives each of them.
    pub fn new(surfaces: &SurfaceLanes, light: &Light, light_index: usize) -> LightLanes {
        let targets = surfaces.points.map(|point| light.target(point, light_index));
        let position = Lanes::gather(targets);
        // Seen from the point: the direction that shades, and which side it is on.
        let to_light = position.minus(&surfaces.point);
        let distance = to_light.length();
        let direction = to_light.divided_by(distance);
        let facing = surfaces.smooth_normal.dot(&direction);
        let seen = !distance.cmple(Vec4::ZERO) & !facing.cmple(Vec4::ZERO);
        let cast = seen.bitmask() & surfaces.present;
        // From the ray's start: where the shadow ray goes, and how far.
        let to_light_from_origin = position.minus(&surfaces.origin);
        let distance_from_origin = to_light_from_origin.length();
        let directions_from_origin = to_light_from_origin.divided_by(distance_from_origin).vectors();
        let distances_from_origin = distance_from_origin.to_array();
        let (directions, origins) = (direction.vectors(), surfaces.origin.vectors());
        let ray_of = |lane: usize| {
            // A light exactly at the ray's start has nothing in between: a zero-length ray.
            let (direction, distance) = if distances_from_origin[lane] <= 0.0 {
                (directions[lane], 0.0)
            } else {
                (
                    directions_from_origin[lane],
                    shadow_ray_limit(distances_from_origin[lane], targets[lane]),
                )
            };
            (
                Ray {
                    origin: origins[lane],
                    direction,
                },
                distance,
            )
        };
        // Lanes without a shadow ray carry a copy of one that has, uncast.
        let first = (0..PACKET_SIZE).find(|&lane| cast & (1 << lane) != 0).unwrap_or(0);
        let copy = ray_of(first).0;
        let shadows: [(Ray, f32); PACKET_SIZE] = std::array::from_fn(|lane| {
            if cast & (1 << lane) != 0 {
                ray_of(lane)
            } else {
                (copy, 0.0)
            }
        });
        LightLanes {
            rays: shadows.map(|(ray, _)| ray),
            distances: shadows.map(|(_, distance)| distance),
            cast,
            direction,
            radiance: light.radiance(),
        }
    }

    /// What the light adds at each of `surfaces` whose lane is in `lit`
    /// (cast and not blocked), as [`SurfaceHit::lit_by`] gives it; zero elsewhere.
    pub fn added(&self, surfaces: &SurfaceLanes, lit: u32) -> [Vec3; PACKET_SIZE] {
        let lit = lit & self.cast;
        if lit == 0 {
            return [Vec3::ZERO; PACKET_SIZE];
        }
        // Phong::light, lane by lane.
        let normal = &surfaces.normal;
        let lambert = normal.dot(&self.direction);
        let facing = (!lambert.cmple(Vec4::ZERO)).bitmask();
        let diffuse = surfaces.base_color.scaled(surfaces.diffuse * lambert);
        let against = self.direction.negated();
        let mirrored = against.minus(&normal.scaled(Vec4::splat(2.0) * against.dot(normal)));
        let highlight = mirrored.dot(&surfaces.view).max(Vec4::ZERO).to_array();
        let diffuse = diffuse.vectors();
        std::array::from_fn(|lane| {
            if lit & facing & (1 << lane) == 0 {
                return Vec3::ZERO;
            }
            let phong = &surfaces.phong[lane];
            let specular = if phong.specular > 0.0 && highlight[lane] > 0.0 {
                phong.specular * maths::powf(highlight[lane], phong.shininess)
            } else {
                0.0
            };
            self.radiance * (diffuse[lane] + Vec3::splat(specular))
        })
    }
}

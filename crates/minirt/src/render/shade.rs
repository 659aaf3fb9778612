//! Whitted-style shading with the Phong model of docs/format.md ("Lighting"):
//!
//! ```text
//! local = K ⊙ ambient_rgb · ambient_ratio
//!       + Σ lights not in shadow: I · light_rgb ⊙ (kd · K · max(0, N·Ld) + ks · max(0, Rl·V)^n)
//! color = (1 − r) · local + r · trace(mirror ray, bounces − 1)      (r > 0)
//! ```
//!
//! Decisions where the spec leaves room:
//! - The shading normal N and the geometric normal Ng are flipped to face the
//!   incoming ray (so both sides of planes, triangles and squares are lit the
//!   same way); a bump map then tilts N.
//! - A light on the other side of the surface from the viewer (Ng·Ld ≤ 0)
//!   contributes nothing, not even a shadow ray. On a smooth mesh face the
//!   side is that of the blended vertex normal instead (the smooth surface
//!   the normals describe is lit where its flat face may not be). When the bumped N faces away
//!   from the light (N·Ld ≤ 0) the diffuse term is 0 and the specular term is
//!   skipped too, so no highlight appears on the unlit side.
//! - Shadow rays start at `offset_origin(P, Ng)` (Ng facing the light's side)
//!   and stop just short of the light (`shadow_ray_limit`): objects behind
//!   the light, and a surface the light lies on, do not shadow. On a smooth
//!   mesh face P is first lifted onto the curved surface its vertex normals
//!   imply (`Shape::smooth_point`), so the flat faces do not cast
//!   hard-edged shadows where the smooth surface is lit (the shadow
//!   terminator; Hanika, *Ray Tracing Gems II* ch. 4); mirror rays leave
//!   from the face itself.
//! - A reflective surface (r > 0) whose mirror ray has no bounce left gets
//!   black as the reflected color: color = (1 − r) · local. A ray that hits
//!   nothing is black.
//! - A `mat` (docs/format.md, "The path mode's elements in classic mode") is shaded as
//!   its nearest classic material (`PhysicalMaterial::classic_look`); its
//!   transmission t then mixes in a refracted ray, color = (1 − t) ·
//!   color + t · trace(refracted ray, bounces − 1) (Snell's law with its ior,
//!   entering where the ray meets the outward side; total internal
//!   reflection turns it into the mirror ray; black once no bounce is
//!   left), and its emission e · rgb is added unlit.

use crate::geometry::{offset_origin, shadow_ray_limit, Hit, Ray};
use crate::render::context::TraceContext;
use crate::render::light::Light;
use crate::render::material::reflect;
use crate::render::prepared::{PreparedScene, SurfaceLook};
use glam::Vec3;

/// The color seen along `ray`, with `bounces_left` mirror bounces still
/// allowed. Counts the shadow and reflection rays it casts into `context`.
pub fn trace(scene: &PreparedScene, ray: &Ray, bounces_left: u32, context: &mut TraceContext) -> Vec3 {
    shade(
        scene,
        ray,
        scene.accelerator.nearest(ray, f32::INFINITY),
        bounces_left,
        context,
    )
}

/// The color seen along `ray` whose nearest hit is `hit` (`None`: nothing,
/// black), as [`trace`] gives it, for rays whose hits were found together.
pub fn shade(
    scene: &PreparedScene,
    ray: &Ray,
    hit: Option<Hit>,
    bounces_left: u32,
    context: &mut TraceContext,
) -> Vec3 {
    let Some(surface) = SurfaceHit::new(scene, ray, hit) else {
        return Vec3::ZERO;
    };
    let mut local = surface.ambient(scene);
    for (light_index, light) in scene.lights.iter().enumerate() {
        let Some(shadow) = surface.shadow_ray(light, light_index) else {
            continue;
        };
        context.stats.shadow_rays += 1;
        let blocked = match context.occluder_hint(light_index) {
            Some(hint) => scene.accelerator.occluded_with_hint(&shadow.ray, shadow.distance, hint),
            None => scene.accelerator.occluded(&shadow.ray, shadow.distance),
        };
        if !blocked {
            local += surface.lit_by(&shadow);
        }
    }
    let mixed = surface.with_reflection(scene, ray, local, bounces_left, context);
    surface.finished(scene, ray, mixed, bounces_left, context)
}

/// A hit made ready for lighting: where it is, which way it faces (towards
/// the viewer), its color and how it is shaded.
pub(super) struct SurfaceHit<'a> {
    pub(super) point: Vec3,
    /// The normal before bump mapping, facing the viewer's side: the
    /// geometric one, or on a smooth mesh face the blend of its vertex
    /// normals. It decides which side of the surface a light is on.
    pub(super) smooth_normal: Vec3,
    /// The shading normal (`smooth_normal`, or tilted by a bump map).
    pub(super) normal: Vec3,
    pub(super) base_color: Vec3,
    pub(super) view: Vec3,
    /// Where mirror rays leave from, on the viewer's side.
    pub(super) origin: Vec3,
    /// Where shadow rays leave from: `origin`, or on a smooth mesh face the
    /// same offset from the point on its smooth surface.
    pub(super) shadow_origin: Vec3,
    /// The geometric normal facing the viewer.
    geometric_normal: Vec3,
    /// True when the ray meets the side the outward normal points to.
    entering: bool,
    pub(super) look: &'a SurfaceLook,
}

/// A shadow ray towards one light, how far it goes, and the direction to
/// the light and its radiance from the surface point itself (for shading).
pub(super) struct ShadowRay {
    pub ray: Ray,
    pub distance: f32,
    light_direction: Vec3,
    radiance: Vec3,
}

impl<'a> SurfaceHit<'a> {
    /// The surface seen along `ray` at `hit`; `None` when nothing is hit.
    pub fn new(scene: &'a PreparedScene, ray: &Ray, hit: Option<Hit>) -> Option<SurfaceHit<'a>> {
        let hit = hit?;
        let shape = scene.accelerator.shapes().get(hit.shape as usize)?;
        let look = scene.looks.get(hit.shape as usize)?;
        // (u, v) and tangents are only worked out for textured or bumped surfaces.
        let (point, outward, surface) = if look.texture.is_none() && look.bump.is_none() {
            let (point, outward) = shape.point_and_normal(ray, &hit);
            (point, outward, None)
        } else {
            let surface = shape.surface(ray, &hit);
            (surface.point, surface.normal, Some(surface))
        };
        let geometric_normal = face_towards(outward, -ray.direction);
        // A smooth mesh face shades with its blended vertex normal, turned
        // to the side the facing geometric normal is on (vertex normals say
        // nothing of the faces' winding); everything else with the geometric
        // normal. A bump map tilts whichever it is.
        let shading_normal = face_towards(shape.shading_normal(&hit, outward), geometric_normal);
        let normal = match (look.bump, &surface) {
            (Some(bump), Some(surface)) => scene.texturing.bump(bump, surface, shading_normal),
            _ => shading_normal,
        };
        let base_color = match (look.texture, &surface) {
            (Some(texture), Some(surface)) => scene.texturing.color(texture, surface),
            _ => look.color,
        };
        Some(SurfaceHit {
            point,
            smooth_normal: shading_normal,
            normal,
            base_color,
            view: -ray.direction,
            origin: offset_origin(point, geometric_normal),
            shadow_origin: offset_origin(shape.smooth_point(&hit, point, geometric_normal), geometric_normal),
            geometric_normal,
            entering: outward.dot(ray.direction) < 0.0,
            look,
        })
    }

    /// The ambient term, where every light's contribution is added.
    pub fn ambient(&self, scene: &PreparedScene) -> Vec3 {
        self.base_color * scene.ambient
    }

    /// The shadow ray towards `light` (the scene's light `light_index`),
    /// or `None` when the light is on the other side of the surface (or at
    /// the point itself) and adds nothing.
    pub fn shadow_ray(&self, light: &Light, light_index: usize) -> Option<ShadowRay> {
        let target = light.target(self.point, light_index);
        let seen = light.sample(self.point, target)?;
        if self.smooth_normal.dot(seen.direction) <= 0.0 {
            return None;
        }
        // A light exactly at the ray's start has nothing in between: a zero-length ray.
        let (direction, distance) = match light.sample(self.shadow_origin, target) {
            Some(from_origin) => (
                from_origin.direction,
                shadow_ray_limit(from_origin.distance, from_origin.position),
            ),
            None => (seen.direction, 0.0),
        };
        Some(ShadowRay {
            ray: Ray {
                origin: self.shadow_origin,
                direction,
            },
            distance,
            light_direction: seen.direction,
            radiance: seen.radiance,
        })
    }

    /// What the light of `shadow` adds when `shadow` gets through.
    pub fn lit_by(&self, shadow: &ShadowRay) -> Vec3 {
        self.look.material.light(
            self.base_color,
            self.normal,
            self.view,
            shadow.light_direction,
            shadow.radiance,
        )
    }

    /// The final color from the `local` (lit) color: mixed with the mirror
    /// ray's color for a reflective surface (black once no bounce is left).
    pub fn with_reflection(
        &self,
        scene: &PreparedScene,
        ray: &Ray,
        local: Vec3,
        bounces_left: u32,
        context: &mut TraceContext,
    ) -> Vec3 {
        let reflected = match self.mirror_ray(ray, bounces_left) {
            Some(mirror) => {
                context.stats.reflection_rays += 1;
                trace(scene, &mirror, bounces_left - 1, context)
            }
            None => Vec3::ZERO,
        };
        self.mixed(local, reflected)
    }

    /// The mirror ray of `ray` off a reflective surface (r > 0), while a bounce is left.
    pub fn mirror_ray(&self, ray: &Ray, bounces_left: u32) -> Option<Ray> {
        (self.look.reflection > 0.0 && bounces_left > 0).then(|| Ray {
            origin: self.origin,
            direction: reflect(ray.direction, self.normal).normalize(),
        })
    }

    /// The color of a `mat` from its reflection-mixed color `mixed`: with
    /// its refracted ray mixed in by its transmission and its emission
    /// added; `mixed` itself for every other surface.
    pub fn finished(
        &self,
        scene: &PreparedScene,
        ray: &Ray,
        mixed: Vec3,
        bounces_left: u32,
        context: &mut TraceContext,
    ) -> Vec3 {
        let look = self.look;
        let mut color = mixed;
        if look.transmission > 0.0 {
            let refracted = match (bounces_left > 0).then(|| self.refracted_ray(ray)) {
                Some(refracted) => {
                    context.stats.reflection_rays += 1;
                    trace(scene, &refracted, bounces_left - 1, context)
                }
                None => Vec3::ZERO,
            };
            color = (1.0 - look.transmission) * color + look.transmission * refracted;
        }
        if look.emission != Vec3::ZERO {
            color += look.emission;
        }
        color
    }

    /// The ray refracted through the surface (Snell's law with the
    /// material's ior), or the mirror ray under total internal reflection.
    fn refracted_ray(&self, ray: &Ray) -> Ray {
        let eta = if self.entering {
            1.0 / self.look.ior
        } else {
            self.look.ior
        };
        let normal = self.geometric_normal;
        let cos_incident = -ray.direction.dot(normal);
        let k = 1.0 - eta * eta * (1.0 - cos_incident * cos_incident);
        if k < 0.0 {
            return Ray {
                origin: self.origin,
                direction: reflect(ray.direction, normal).normalize(),
            };
        }
        let direction = (ray.direction * eta + normal * (eta * cos_incident - k.sqrt())).normalize();
        Ray {
            origin: offset_origin(self.point, -normal),
            direction,
        }
    }

    /// `local` mixed with the `reflected` color by the surface's reflection
    /// r: `(1 − r)·local + r·reflected`, or `local` itself when r = 0.
    pub fn mixed(&self, local: Vec3, reflected: Vec3) -> Vec3 {
        let reflection = self.look.reflection;
        if reflection <= 0.0 {
            return local;
        }
        (1.0 - reflection) * local + reflection * reflected
    }
}

/// `normal` or its opposite, whichever points to the side of `towards`.
pub fn face_towards(normal: Vec3, towards: Vec3) -> Vec3 {
    if normal.dot(towards) < 0.0 {
        -normal
    } else {
        normal
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_towards_turns_to_the_given_side() {
        assert_eq!(face_towards(Vec3::Y, Vec3::NEG_Y), Vec3::NEG_Y);
        assert_eq!(face_towards(Vec3::Y, Vec3::new(0.0, 0.1, 5.0)), Vec3::Y);
    }

    mod whole_scene {
        use super::super::*;
        use crate::render::camera::CameraBasis;
        use crate::scene::{Material, MaterialId, Rgb, Scene, SceneBuilder};
        use glam::DVec3;

        /// A sphere to add to a scene: center, radius, color.
        type Extra = (DVec3, f64, [u8; 3]);

        /// A unit sphere at the origin seen from +Z, color (255, 0, 255) or,
        /// with a reflection, the red "mirror" material; ambient 0.2 white;
        /// `lights` as (position, intensity) in white; `extra` spheres.
        fn scene(lights: Vec<(DVec3, f64)>, extra: Vec<Extra>, reflection: Option<f64>) -> Scene {
            let mut builder = SceneBuilder::new()
                .name("unit")
                .camera(DVec3::new(0.0, 0.0, 5.0), DVec3::NEG_Z, 60.0)
                .ambient(0.2, Rgb::WHITE)
                .sphere(DVec3::ZERO, 1.0, Rgb([255, 0, 255]));
            if let Some(reflection) = reflection {
                builder = builder
                    .material(Material {
                        name: "mirror".into(),
                        color: Rgb([255, 0, 0]),
                        reflection,
                        diffuse: 0.9,
                        specular: 0.1,
                        shininess: 5.0,
                        physical: None,
                    })
                    .with_material(MaterialId(0));
            }
            for (position, intensity) in lights {
                builder = builder.light(position, intensity, Rgb::WHITE);
            }
            for (center, radius, color) in extra {
                builder = builder.sphere(center, radius, Rgb(color));
            }
            builder.build()
        }

        fn light(position: DVec3, intensity: f64) -> (DVec3, f64) {
            (position, intensity)
        }

        fn sphere(center: DVec3, radius: f64, color: [u8; 3]) -> Extra {
            (center, radius, color)
        }

        fn center_color(scene: &Scene, bounces: u32) -> (Vec3, crate::render::RenderStats) {
            let prepared = PreparedScene::new(scene);
            let ray = CameraBasis::new(scene.camera()).ray(0.5, 0.5, 1, 1);
            let mut context = TraceContext::new();
            (trace(&prepared, &ray, bounces, &mut context), context.stats)
        }

        fn assert_close(actual: Vec3, expected: Vec3) {
            assert!(
                (actual - expected).abs().max_element() < 1e-5,
                "{actual:?} != {expected:?}"
            );
        }

        #[test]
        fn head_on_light_gives_ambient_plus_diffuse_plus_full_specular() {
            // P = (0,0,1), N = V = Ld = +Z: N·Ld = 1, Rl·V = 1. K = (1, 0, 1).
            // local = K·0.2 + 0.5·(0.9·K + 0.1) → red/blue 0.2 + 0.5 = 0.7, green 0.05.
            let scene = scene(vec![light(DVec3::new(0.0, 0.0, 10.0), 0.5)], vec![], None);
            let (color, stats) = center_color(&scene, 0);
            assert_close(color, Vec3::new(0.7, 0.05, 0.7));
            assert_eq!(stats.shadow_rays, 1);
        }

        #[test]
        fn light_behind_the_surface_adds_nothing_and_casts_no_shadow_ray() {
            let scene = scene(vec![light(DVec3::new(0.0, 0.0, -10.0), 1.0)], vec![], None);
            let (color, stats) = center_color(&scene, 0);
            assert_close(color, Vec3::new(0.2, 0.0, 0.2));
            assert_eq!(stats.shadow_rays, 0);
        }

        #[test]
        fn blocked_light_is_in_shadow_but_blockers_beyond_the_light_are_not() {
            // Light at (0,5,5); a small sphere halfway between P = (0,0,1) and it blocks it.
            let blocker = sphere(DVec3::new(0.0, 2.5, 3.0), 0.3, [0, 255, 0]);
            let lit = scene(vec![light(DVec3::new(0.0, 5.0, 5.0), 1.0)], vec![], None);
            let shadowed = scene(vec![light(DVec3::new(0.0, 5.0, 5.0), 1.0)], vec![blocker], None);
            let (lit_color, _) = center_color(&lit, 0);
            let (shadowed_color, stats) = center_color(&shadowed, 0);
            assert!(lit_color.x > 0.5);
            assert_close(shadowed_color, Vec3::new(0.2, 0.0, 0.2));
            assert_eq!(stats.shadow_rays, 1);
            // The same blocker beyond the light (light moved to a quarter of the way) does not shadow.
            let beyond = scene(vec![light(DVec3::new(0.0, 1.25, 2.0), 1.0)], vec![blocker], None);
            let (beyond_color, _) = center_color(&beyond, 0);
            assert!(beyond_color.x > 0.5, "{beyond_color:?}");
        }

        #[test]
        fn mirror_mixes_local_and_reflected_colors() {
            // Material red (1,0,0), r = 0.5, no lights: local = 0.2·K = (0.2, 0, 0).
            // The mirror ray at the sphere's front goes back to +Z and misses: black.
            let mirror = scene(vec![], vec![], Some(0.5));
            let (no_bounce, stats) = center_color(&mirror, 0);
            assert_close(no_bounce, Vec3::new(0.1, 0.0, 0.0));
            assert_eq!(stats.reflection_rays, 0);
            let (one_bounce, stats) = center_color(&mirror, 1);
            assert_close(one_bounce, Vec3::new(0.1, 0.0, 0.0));
            assert_eq!(stats.reflection_rays, 1);
            // A green sphere behind the camera is seen in the mirror: 0.5·local + 0.5·(0.2·green).
            let behind = sphere(DVec3::new(0.0, 0.0, 20.0), 3.0, [0, 255, 0]);
            let mirror = scene(vec![], vec![behind], Some(0.5));
            let (reflected, _) = center_color(&mirror, 1);
            assert_close(reflected, Vec3::new(0.1, 0.1, 0.0));
        }

        #[test]
        fn nothing_hit_is_black() {
            let mut empty = scene(vec![light(DVec3::new(0.0, 0.0, 10.0), 1.0)], vec![], None);
            empty.objects.clear();
            let (color, _) = center_color(&empty, 3);
            assert_eq!(color, Vec3::ZERO);
        }
    }
}

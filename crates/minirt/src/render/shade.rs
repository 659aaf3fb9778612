//! Whitted-style shading with the Phong model of FORMAT.md section 4:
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
//!   contributes nothing, not even a shadow ray. When the bumped N faces away
//!   from the light (N·Ld ≤ 0) the diffuse term is 0 and the specular term is
//!   skipped too, so no highlight appears on the unlit side.
//! - Shadow rays start at `offset_origin(P, Ng)` (Ng facing the light's side)
//!   and stop at the light (t_max = the distance to it): objects behind the
//!   light do not shadow.
//! - A reflective surface (r > 0) whose mirror ray has no bounce left gets
//!   black as the reflected color: color = (1 − r) · local. A ray that hits
//!   nothing is black.

use crate::geometry::offset_origin;
use crate::geometry::Ray;
use crate::render::prepared::{PreparedScene, SurfaceLook};
use crate::render::tiles::RenderStats;
use glam::Vec3;

/// The color seen along `ray`, with `bounces_left` mirror bounces still
/// allowed. Counts the shadow and reflection rays it casts into `stats`.
pub fn trace(scene: &PreparedScene, ray: &Ray, bounces_left: u32, stats: &mut RenderStats) -> Vec3 {
    let Some(hit) = scene.accelerator.nearest(ray, f32::INFINITY) else {
        return Vec3::ZERO;
    };
    let shapes = scene.accelerator.shapes();
    let (Some(shape), Some(look)) = (shapes.get(hit.shape as usize), scene.looks.get(hit.shape as usize)) else {
        return Vec3::ZERO;
    };
    let surface = shape.surface(ray, &hit);
    let geometric_normal = face_towards(surface.normal, -ray.direction);
    let normal = match look.bump {
        Some(bump) => scene.texturing.bump(bump, &surface, geometric_normal),
        None => geometric_normal,
    };
    let base_color = match look.texture {
        Some(texture) => scene.texturing.color(texture, &surface),
        None => look.color,
    };
    let point = surface.point;
    let view = -ray.direction;

    let mut local = base_color * scene.ambient;
    for light in &scene.lights {
        let to_light = light.position - point;
        let distance = to_light.length();
        if distance <= 0.0 {
            continue;
        }
        let light_direction = to_light / distance;
        if geometric_normal.dot(light_direction) <= 0.0 {
            continue;
        }
        let origin = offset_origin(point, geometric_normal);
        let to_light_from_origin = light.position - origin;
        let shadow_distance = to_light_from_origin.length();
        let shadow_ray = Ray {
            origin,
            direction: to_light_from_origin / shadow_distance,
        };
        stats.shadow_rays += 1;
        if scene.accelerator.occluded(&shadow_ray, shadow_distance) {
            continue;
        }
        local += phong_light(base_color, normal, view, light_direction, light.radiance, look);
    }

    if look.reflection <= 0.0 {
        return local;
    }
    let reflected = if bounces_left > 0 {
        let mirror = Ray {
            origin: offset_origin(point, geometric_normal),
            direction: reflect(ray.direction, normal).normalize(),
        };
        stats.reflection_rays += 1;
        trace(scene, &mirror, bounces_left - 1, stats)
    } else {
        Vec3::ZERO
    };
    (1.0 - look.reflection) * local + look.reflection * reflected
}

/// One unshadowed light's Phong term
/// `radiance ⊙ (kd · K · max(0, N·Ld) + ks · max(0, Rl·V)^n)` with
/// `Rl = reflect(−Ld, N)`; zero when N·Ld ≤ 0 (light behind the surface).
/// All directions unit length; `radiance` is I · light_rgb.
pub fn phong_light(
    base_color: Vec3,
    normal: Vec3,
    view: Vec3,
    light_direction: Vec3,
    radiance: Vec3,
    look: &SurfaceLook,
) -> Vec3 {
    let lambert = normal.dot(light_direction);
    if lambert <= 0.0 {
        return Vec3::ZERO;
    }
    let diffuse = look.diffuse * lambert * base_color;
    let mirrored_light = reflect(-light_direction, normal);
    let highlight = mirrored_light.dot(view).max(0.0);
    let specular = if look.specular > 0.0 && highlight > 0.0 {
        look.specular * highlight.powf(look.shininess)
    } else {
        0.0
    };
    radiance * (diffuse + Vec3::splat(specular))
}

/// `direction` mirrored about the plane with unit normal `normal`.
pub fn reflect(direction: Vec3, normal: Vec3) -> Vec3 {
    direction - 2.0 * direction.dot(normal) * normal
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

    fn look(diffuse: f32, specular: f32, shininess: f32) -> SurfaceLook {
        SurfaceLook {
            color: Vec3::ONE,
            diffuse,
            specular,
            shininess,
            reflection: 0.0,
            texture: None,
            bump: None,
        }
    }

    #[test]
    fn phong_at_a_known_point() {
        // Floor point, normal +Y, light up and to the right at 45°, viewer straight above.
        let normal = Vec3::Y;
        let light_direction = Vec3::new(1.0, 1.0, 0.0).normalize();
        let view = Vec3::Y;
        let base = Vec3::new(1.0, 0.5, 0.0);
        let radiance = Vec3::new(0.8, 0.8, 0.4);
        let color = phong_light(base, normal, view, light_direction, radiance, &look(0.9, 0.1, 5.0));
        // By hand: N·Ld = 1/√2 ≈ 0.70711. Rl = reflect(−Ld, N) = (−1, 1, 0)/√2, Rl·V = 0.70711,
        // 0.70711^5 = 0.17678; specular = 0.1 · 0.17678 = 0.017678.
        // diffuse = 0.9 · 0.70711 · K = 0.63640 · K.
        // red   = 0.8 · (0.63640 · 1.0 + 0.017678) = 0.52326
        // green = 0.8 · (0.63640 · 0.5 + 0.017678) = 0.26870
        // blue  = 0.4 · (0.63640 · 0.0 + 0.017678) = 0.0070711
        let expected = Vec3::new(0.52326, 0.26870, 0.0070711);
        assert!((color - expected).abs().max_element() < 1e-4, "{color:?}");
    }

    #[test]
    fn highlight_peaks_on_the_mirror_direction() {
        let light_direction = Vec3::new(-1.0, 1.0, 0.0).normalize();
        let view = Vec3::new(1.0, 1.0, 0.0).normalize();
        let color = phong_light(
            Vec3::ZERO,
            Vec3::Y,
            view,
            light_direction,
            Vec3::ONE,
            &look(0.0, 0.5, 50.0),
        );
        assert!((color - Vec3::splat(0.5)).abs().max_element() < 1e-5, "{color:?}");
    }

    #[test]
    fn light_behind_the_surface_gives_nothing() {
        let color = phong_light(
            Vec3::ONE,
            Vec3::Y,
            Vec3::Y,
            Vec3::new(0.3, -1.0, 0.0).normalize(),
            Vec3::ONE,
            &look(0.9, 1.0, 1.0),
        );
        assert_eq!(color, Vec3::ZERO);
    }

    #[test]
    fn reflect_and_face_towards() {
        assert_eq!(reflect(Vec3::new(1.0, -1.0, 0.0), Vec3::Y), Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(face_towards(Vec3::Y, Vec3::NEG_Y), Vec3::NEG_Y);
        assert_eq!(face_towards(Vec3::Y, Vec3::new(0.0, 0.1, 5.0)), Vec3::Y);
    }
}

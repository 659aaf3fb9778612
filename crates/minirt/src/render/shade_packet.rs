//! Shading the four hits of a camera-ray packet together, so that their
//! shadow rays towards each light go through the BVH as one packet too (the
//! points of a 2×2 block of pixels, towards one light, are coherent rays).
//!
//! Each ray's color is exactly what [`shade`](super::shade::shade) gives it:
//! the same terms, added in the same light order; only the occlusion tests
//! are batched, and a packet answers each ray as a single ray would. The
//! mirror rays of the reflective lanes go on as a packet too (the same
//! function, one bounce less), so their hits' shadow rays are packets as
//! well.

use crate::geometry::{lane_mask, Hit, Ray, NO_HINT, PACKET_SIZE};
use crate::render::context::TraceContext;
use crate::render::prepared::PreparedScene;
use crate::render::shade::{ShadowRay, SurfaceHit};
use glam::Vec3;

/// The colors seen along `rays` whose nearest hits are `hits`, lane by lane
/// as [`shade`](super::shade::shade) gives them; lanes whose bit in `cast`
/// is clear are left black and cast nothing.
pub fn shade_packet(
    scene: &PreparedScene,
    rays: &[Ray; PACKET_SIZE],
    hits: [Option<Hit>; PACKET_SIZE],
    cast: u32,
    bounces_left: u32,
    context: &mut TraceContext,
) -> [Vec3; PACKET_SIZE] {
    let surfaces: [Option<SurfaceHit>; PACKET_SIZE] = std::array::from_fn(|lane| {
        if cast & (1 << lane) == 0 {
            return None;
        }
        SurfaceHit::new(scene, &rays[lane], hits[lane])
    });
    let mut local = surfaces
        .each_ref()
        .map(|surface| surface.as_ref().map_or(Vec3::ZERO, |surface| surface.ambient(scene)));
    for (light_index, light) in scene.lights.iter().enumerate() {
        let shadows: [Option<ShadowRay>; PACKET_SIZE] = surfaces
            .each_ref()
            .map(|surface| surface.as_ref().and_then(|surface| surface.shadow_ray(light)));
        let Some(any) = shadows.iter().flatten().next() else {
            continue;
        };
        // Lanes without a shadow ray carry a copy of one that has, uncast.
        let shadow_cast = lane_mask(shadows.each_ref().map(Option::is_some));
        let shadow_rays = shadows.each_ref().map(|shadow| shadow.as_ref().unwrap_or(any).ray);
        let distances = shadows
            .each_ref()
            .map(|shadow| shadow.as_ref().map_or(0.0, |shadow| shadow.distance));
        context.stats.shadow_rays += u64::from(shadow_cast.count_ones());
        let mut no_hint = NO_HINT;
        let hint = context.occluder_hint(light_index).unwrap_or(&mut no_hint);
        let blocked = scene
            .accelerator
            .occluded_packet(&shadow_rays, distances, shadow_cast, hint);
        for (lane, (shadow, surface)) in shadows.iter().zip(&surfaces).enumerate() {
            if let (Some(shadow), Some(surface)) = (shadow, surface) {
                if blocked & (1 << lane) == 0 {
                    local[lane] += surface.lit_by(shadow);
                }
            }
        }
    }
    let mirrors: [Option<Ray>; PACKET_SIZE] = std::array::from_fn(|lane| {
        surfaces[lane]
            .as_ref()
            .and_then(|surface| surface.mirror_ray(&rays[lane], bounces_left))
    });
    let reflected = match mirrors.iter().flatten().next() {
        Some(&any) => {
            // Lanes without a mirror ray carry a copy of one that has, uncast.
            let mirror_cast = lane_mask(mirrors.each_ref().map(Option::is_some));
            let mirror_rays = mirrors.map(|mirror| mirror.unwrap_or(any));
            context.stats.reflection_rays += u64::from(mirror_cast.count_ones());
            let hits = scene
                .accelerator
                .nearest_packet(&mirror_rays, mirror_cast, f32::INFINITY);
            shade_packet(scene, &mirror_rays, hits, mirror_cast, bounces_left - 1, context)
        }
        None => [Vec3::ZERO; PACKET_SIZE],
    };
    std::array::from_fn(|lane| match &surfaces[lane] {
        Some(surface) => surface.mixed(local[lane], reflected[lane]),
        None => Vec3::ZERO,
    })
}

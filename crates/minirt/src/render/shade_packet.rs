//! Shading the four hits of a camera-ray packet together, so that their
//! shadow rays towards each light go through the BVH as one packet too (the
//! points of a 2×2 block of pixels, towards one light, are coherent rays).
//!
//! Each ray's color is exactly what [`shade`](super::shade::shade) gives it:
//! the same terms, added in the same light order, worked out four lanes at
//! a time (`light_lanes`); the occlusion tests are batched, and a packet
//! answers each ray as a single ray would. The mirror rays of the
//! reflective lanes go on as a packet too (the same function, one bounce
//! less), so their hits' shadow rays are packets as well.

use crate::geometry::{lane_mask, Hit, Ray, NO_HINT, PACKET_SIZE};
use crate::render::context::TraceContext;
use crate::render::light_lanes::{LightLanes, SurfaceLanes};
use crate::render::prepared::PreparedScene;
use crate::render::shade::SurfaceHit;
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
    let lanes = SurfaceLanes::new(&surfaces);
    for (light_index, light) in scene.lights.iter().enumerate() {
        let shadows = LightLanes::new(&lanes, light, light_index);
        if shadows.cast == 0 {
            continue;
        }
        context.stats.shadow_rays += u64::from(shadows.cast.count_ones());
        let mut no_hint = NO_HINT;
        let hint = context.occluder_hint(light_index).unwrap_or(&mut no_hint);
        let blocked = scene
            .accelerator
            .occluded_packet(&shadows.rays, shadows.distances, shadows.cast, hint);
        // Added where the shadow ray got through, as `shade` adds it (even a zero).
        let lit = shadows.cast & !blocked;
        let added = shadows.added(&lanes, lit);
        for lane in (0..PACKET_SIZE).filter(|&lane| lit & (1 << lane) != 0) {
            local[lane] += added[lane];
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
        Some(surface) => {
            let mixed = surface.mixed(local[lane], reflected[lane]);
            surface.finished(scene, &rays[lane], mixed, bounces_left, context)
        }
        None => Vec3::ZERO,
    })
}

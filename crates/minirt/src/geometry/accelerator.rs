//! The scene's ray queries: a BVH over the bounded shapes plus a linear list
//! of the unbounded ones (planes). Nearest hit for shading, any hit for
//! shadows, and brute-force versions of both for tests.
//!
//! Ties (two shapes hit at exactly the same distance) go to the lower shape
//! index, in every query, so that the BVH and the linear scan agree exactly.

use super::bvh::{Bvh, Visit, PACKET_SIZE};
use super::offset::MIN_DISTANCE;
use super::{next_above, Hit, Ray, Shape, TriangleRay};
use glam::{BVec4A, Vec2, Vec4};
use std::cell::OnceCell;

/// Shapes prepared for ray queries. Read-only once built; `Send + Sync`.
#[derive(Debug, Clone)]
pub struct Accelerator {
    /// Every shape, in the caller's order (what `Hit::shape` indexes).
    shapes: Vec<Shape>,
    /// The bounded shapes again, in BVH leaf order (for cache-friendly leaves).
    ordered: Vec<Shape>,
    /// For each entry of `ordered`, its index in `shapes`.
    ordered_index: Vec<u32>,
    /// Indices in `shapes` of the unbounded shapes, tested one by one.
    unbounded: Vec<u32>,
    /// Hierarchy over `ordered`.
    bvh: Bvh,
    /// Whether any shape is a triangle: only then do rays need a [`TriangleRay`].
    has_triangles: bool,
}

impl Accelerator {
    /// Builds the BVH (binned SAH) over the bounded shapes; planes go to a
    /// separate list. `Hit::shape` in every answer is an index into `shapes`.
    pub fn new(shapes: Vec<Shape>) -> Accelerator {
        let mut bounded_index = Vec::new();
        let mut boxes = Vec::new();
        let mut unbounded = Vec::new();
        for (index, shape) in shapes.iter().enumerate() {
            match shape.bounds() {
                Some(bounds) => {
                    bounded_index.push(index as u32);
                    boxes.push(bounds);
                }
                None => unbounded.push(index as u32),
            }
        }
        let (bvh, order) = Bvh::build(&boxes);
        drop(boxes);
        let ordered_index: Vec<u32> = order.iter().map(|&k| bounded_index[k as usize]).collect();
        drop(order);
        drop(bounded_index);
        let ordered = ordered_index
            .iter()
            .map(|&index| shapes[index as usize].clone())
            .collect();
        let has_triangles = shapes.iter().any(Shape::has_triangles);
        Accelerator {
            has_triangles,
            shapes,
            ordered,
            ordered_index,
            unbounded,
            bvh,
        }
    }

    /// Every shape, in the order given to [`Accelerator::new`].
    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// The triangle frame of `ray`, worked out only when there are triangles
    /// (no other shape reads it).
    #[inline]
    fn frame(&self, ray: &Ray) -> TriangleRay {
        if self.has_triangles {
            TriangleRay::new(ray.direction)
        } else {
            TriangleRay::UNUSED
        }
    }

    /// Number of BVH nodes (statistics for benchmarks and logs).
    pub fn bvh_node_count(&self) -> usize {
        self.bvh.node_count()
    }

    /// The node width of the scene's BVH (see [`super::BvhLayout`]).
    pub fn bvh_layout(&self) -> super::BvhLayout {
        self.bvh.layout()
    }

    /// The nearest hit with `0 < t < t_max`.
    pub fn nearest(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        let mut nearest = Nearest::new(ray, self.frame(ray), t_max);
        for &index in &self.unbounded {
            nearest.consider(&self.shapes[index as usize], index);
        }
        self.bvh.traverse(ray, nearest.search_limit(), |first, count, _| {
            for position in first..first + count {
                nearest.consider(&self.ordered[position], self.ordered_index[position]);
            }
            Visit::Continue(nearest.search_limit())
        });
        nearest.hit
    }

    /// [`Accelerator::nearest`] for up to four coherent rays at once (e.g. the
    /// camera rays of a 2×2 block of pixels): ray `i` is cast when bit `i` of
    /// `cast` is set, and its answer is exactly what `nearest` gives it; the
    /// others get `None`.
    pub fn nearest_packet(&self, rays: &[Ray; PACKET_SIZE], cast: u32, t_max: f32) -> [Option<Hit>; PACKET_SIZE] {
        let cast = cast & ALL_LANES;
        if !packet_safe(rays) {
            return std::array::from_fn(|lane| {
                (cast & (1 << lane) != 0)
                    .then(|| self.nearest(&rays[lane], t_max))
                    .flatten()
            });
        }
        let mut nearest: [Nearest; PACKET_SIZE] = std::array::from_fn(|lane| {
            let limit = if cast & (1 << lane) != 0 {
                t_max
            } else {
                f32::NEG_INFINITY
            };
            // The triangle frames are worked out when a triangle is first met.
            Nearest::new(&rays[lane], TriangleRay::UNUSED, limit)
        });
        let mut framed = false;
        let mut frame_for = |nearest: &mut [Nearest; PACKET_SIZE], shape: &Shape| {
            if !framed && shape.has_triangles() {
                framed = true;
                for (tracker, ray) in nearest.iter_mut().zip(rays) {
                    tracker.frame = TriangleRay::new(ray.direction);
                }
            }
        };
        let limits = |nearest: &[Nearest; PACKET_SIZE]| Vec4::from_array(nearest.each_ref().map(Nearest::search_limit));
        for &index in &self.unbounded {
            let shape = &self.shapes[index as usize];
            frame_for(&mut nearest, shape);
            consider_packet(&mut nearest, cast, shape, index, rays);
        }
        self.bvh
            .traverse_packet(rays, limits(&nearest), |first, count, wanted| {
                for position in first..first + count {
                    let index = self.ordered_index[position];
                    frame_for(&mut nearest, &self.ordered[position]);
                    if let Shape::Mesh(mesh) = &self.ordered[position] {
                        let frames = nearest.each_ref().map(|lane| lane.frame);
                        // A mesh's own BVH is traversed as a packet too.
                        let search = std::array::from_fn(|lane| {
                            if wanted & (1 << lane) != 0 {
                                nearest[lane].search_limit()
                            } else {
                                f32::NEG_INFINITY
                            }
                        });
                        let hits = mesh.intersect_packet(rays, &frames, MIN_DISTANCE, search);
                        for (lane, found) in hits.into_iter().enumerate() {
                            if let Some((t, primitive, extra)) = found {
                                nearest[lane].offer((t, 0, extra, primitive), index);
                            }
                        }
                        continue;
                    }
                    consider_packet(&mut nearest, wanted, &self.ordered[position], index, rays);
                }
                limits(&nearest)
            });
        nearest.map(|ray| ray.hit)
    }

    /// True when anything is hit with `0 < t < t_max` (shadow rays); stops at the first hit found.
    pub fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        let mut hint = NO_HINT;
        self.occluded_with_hint(ray, t_max, &mut hint)
    }

    /// [`Accelerator::occluded`], trying shape `*hint` first (an index into
    /// [`Accelerator::shapes`], e.g. the occluder of a neighbouring pixel's
    /// shadow ray towards the same light), and leaving in `hint` the occluder
    /// found, or [`NO_HINT`] when nothing blocks the ray. The answer is the
    /// same for any hint; only the speed changes.
    pub fn occluded_with_hint(&self, ray: &Ray, t_max: f32, hint: &mut u32) -> bool {
        let frame = self.frame(ray);
        let blocks = |shape: &Shape| shape.blocks(ray, &frame, MIN_DISTANCE, t_max);
        let mut found = self.blocked_outside_bvh(*hint, blocks);
        if found.is_none() {
            self.bvh.traverse(ray, t_max, |first, count, limit| {
                match self.ordered[first..first + count].iter().position(blocks) {
                    Some(position) => {
                        found = Some(self.ordered_index[first + position]);
                        Visit::Stop
                    }
                    None => Visit::Continue(limit),
                }
            });
        }
        // A ray that gets through clears the hint, so runs of lit pixels pay no extra test.
        *hint = found.unwrap_or(NO_HINT);
        found.is_some()
    }

    /// [`Accelerator::occluded_with_hint`] for up to four coherent rays at
    /// once (e.g. shadow rays of neighbouring points towards one light): ray
    /// `i`, tested up to `t_max[i]`, is cast when bit `i` of `cast` is set.
    /// Returns the mask of cast rays that are blocked, each exactly as
    /// `occluded` answers it. `hint` is tried first for every ray and is left
    /// naming the last cast ray's occluder ([`NO_HINT`] when it got through).
    pub fn occluded_packet(
        &self,
        rays: &[Ray; PACKET_SIZE],
        t_max: [f32; PACKET_SIZE],
        cast: u32,
        hint: &mut u32,
    ) -> u32 {
        let cast = cast & ALL_LANES;
        if !packet_safe(rays) {
            let mut blocked = 0;
            for lane in lanes(cast) {
                if self.occluded_with_hint(&rays[lane], t_max[lane], hint) {
                    blocked |= 1 << lane;
                }
            }
            return blocked;
        }
        // The rays' triangle frames, worked out when a triangle is first met.
        let frames = OnceCell::new();
        let frames = || frames.get_or_init(|| rays.each_ref().map(|ray| self.frame(ray)));
        let blocks = |lane: usize, shape: &Shape| {
            let frame = if shape.has_triangles() {
                frames()[lane]
            } else {
                TriangleRay::UNUSED
            };
            shape.blocks(&rays[lane], &frame, MIN_DISTANCE, t_max[lane])
        };
        // The `open` rays `shape` blocks: four at a time where the shape can.
        let blocking_lanes =
            |shape: &Shape, open: u32| match shape.distances_packet(rays, MIN_DISTANCE, Vec4::from_array(t_max)) {
                Some((hits, _)) => hits & open,
                None => lane_mask(std::array::from_fn(|lane| {
                    open & (1 << lane) != 0 && blocks(lane, shape)
                })),
            };
        let mut found = [None; PACKET_SIZE];
        let blocked_mask = |found: &[Option<u32>; PACKET_SIZE]| lane_mask(found.each_ref().map(Option::is_some));
        if let Some(hinted) = self.hinted(*hint) {
            for lane in lanes(cast) {
                if blocks(lane, hinted) {
                    found[lane] = Some(*hint);
                }
            }
        }
        // The unbounded shapes in order, each for the rays still open (planes
        // four at a time), so each ray's first blocker is the single ray's.
        for &index in &self.unbounded {
            let open = cast & !blocked_mask(&found);
            if open == 0 {
                break;
            }
            let newly = blocking_lanes(&self.shapes[index as usize], open);
            for lane in lanes(newly) {
                found[lane] = Some(index);
            }
        }
        let open = cast & !blocked_mask(&found);
        if open != 0 {
            let limits = Vec4::from_array(std::array::from_fn(|lane| {
                if open & (1 << lane) != 0 {
                    t_max[lane]
                } else {
                    f32::NEG_INFINITY
                }
            }));
            self.bvh
                .traverse_packet_any_order(rays, limits, |first, count, wanted| {
                    for position in first..first + count {
                        let open = wanted & !blocked_mask(&found);
                        let index = self.ordered_index[position];
                        let shape = &self.ordered[position];
                        let newly = match shape {
                            // A mesh's own BVH is traversed as a packet too.
                            Shape::Mesh(mesh) => mesh.occludes_packet(rays, frames(), MIN_DISTANCE, t_max, open),
                            _ => blocking_lanes(shape, open),
                        };
                        for lane in lanes(newly) {
                            found[lane] = Some(index);
                        }
                    }
                    // A blocked ray is done: no box passes a negative limit.
                    let [a, b, c, d] = found.map(|found| found.is_some());
                    Vec4::select(BVec4A::new(a, b, c, d), Vec4::NEG_INFINITY, limits)
                });
        }
        if cast != 0 {
            *hint = found[31 - cast.leading_zeros() as usize].unwrap_or(NO_HINT);
        }
        blocked_mask(&found) & cast
    }

    /// The first blocker of a shadow ray outside the BVH: shape `hint` (an
    /// index into [`Accelerator::shapes`]; anything else is ignored), then
    /// the unbounded shapes; `blocks` tests one shape. A mesh is not tried
    /// as a hint: testing it is a traversal of its own BVH, which the
    /// scene's traversal (as a packet, for packets) does anyway when it
    /// gets there, so a ray that passes the mesh would pay for it twice.
    #[inline]
    fn blocked_outside_bvh(&self, hint: u32, blocks: impl Fn(&Shape) -> bool) -> Option<u32> {
        if self.hinted(hint).is_some_and(&blocks) {
            return Some(hint);
        }
        self.unbounded
            .iter()
            .copied()
            .find(|&index| blocks(&self.shapes[index as usize]))
    }

    /// The shape a hint names, unless it is a mesh (see [`Accelerator::blocked_outside_bvh`]).
    #[inline]
    fn hinted(&self, hint: u32) -> Option<&Shape> {
        self.shapes
            .get(hint as usize)
            .filter(|shape| !matches!(shape, Shape::Mesh(_)))
    }

    /// [`Accelerator::nearest`] by testing every shape (reference for tests).
    pub fn nearest_linear(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        let mut nearest = Nearest::new(ray, TriangleRay::new(ray.direction), t_max);
        for (index, shape) in self.shapes.iter().enumerate() {
            nearest.consider(shape, index as u32);
        }
        nearest.hit
    }

    /// [`Accelerator::occluded`] by testing every shape (reference for tests).
    pub fn occluded_linear(&self, ray: &Ray, t_max: f32) -> bool {
        self.shapes
            .iter()
            .any(|shape| shape.blocks(ray, &TriangleRay::new(ray.direction), MIN_DISTANCE, t_max))
    }
}

/// Offers `shape` (index `index`) to the `cast` lanes of `nearest`, the
/// trackers of `rays`: four at a time where the shape can, each lane up to
/// its own search limit, else ray by ray.
#[inline(always)]
fn consider_packet(
    nearest: &mut [Nearest; PACKET_SIZE],
    cast: u32,
    shape: &Shape,
    index: u32,
    rays: &[Ray; PACKET_SIZE],
) {
    let limits = Vec4::from_array(nearest.each_ref().map(Nearest::search_limit));
    match shape.distances_packet(rays, MIN_DISTANCE, limits) {
        Some((hits, distances)) => {
            for lane in lanes(hits & cast) {
                nearest[lane].offer((distances[lane], 0, Vec2::ZERO, 0), index);
            }
        }
        None => {
            for lane in lanes(cast) {
                nearest[lane].consider(shape, index);
            }
        }
    }
}

/// A hint that names no shape.
pub const NO_HINT: u32 = u32::MAX;

/// The lane mask with every lane of a packet cast.
const ALL_LANES: u32 = (1 << PACKET_SIZE) - 1;

/// The lane mask (bit `i` for lane `i`) of the lanes that are `true`.
pub fn lane_mask(lanes: [bool; PACKET_SIZE]) -> u32 {
    (0..PACKET_SIZE)
        .filter(|&lane| lanes[lane])
        .fold(0, |mask, lane| mask | 1 << lane)
}

/// The lanes set in `mask`, in increasing order.
fn lanes(mask: u32) -> impl Iterator<Item = usize> {
    (0..PACKET_SIZE).filter(move |&lane| mask & (1 << lane) != 0)
}

/// True when the packet traversal surely gives the rays their single-ray
/// answers: the sum of every origin coordinate is finite, so each one is
/// and no slab distance is NaN (an overflowing sum of huge but finite
/// coordinates only sends the rays one by one).
#[inline]
fn packet_safe(rays: &[Ray; PACKET_SIZE]) -> bool {
    rays.iter()
        .map(|ray| ray.origin.x + ray.origin.y + ray.origin.z)
        .sum::<f32>()
        .is_finite()
}

/// The nearest hit of one ray so far, with the lower-index rule for ties.
struct Nearest<'a> {
    ray: &'a Ray,
    frame: TriangleRay,
    t_max: f32,
    hit: Option<Hit>,
}

impl<'a> Nearest<'a> {
    /// No hit yet for `ray` (whose triangle frame is `frame`) below `t_max`.
    fn new(ray: &'a Ray, frame: TriangleRay, t_max: f32) -> Nearest<'a> {
        Nearest {
            ray,
            frame,
            t_max,
            hit: None,
        }
    }

    /// Exclusive distance limit for further tests: `t_max` before any hit,
    /// then just above the best distance so that equal-distance hits are
    /// still seen (and resolved by index).
    #[inline]
    fn search_limit(&self) -> f32 {
        match self.hit {
            Some(hit) => next_above(hit.t).min(self.t_max),
            None => self.t_max,
        }
    }

    #[inline]
    fn consider(&mut self, shape: &Shape, index: u32) {
        if let Some(found) = shape.intersect_primitive(self.ray, &self.frame, MIN_DISTANCE, self.search_limit()) {
            self.offer(found, index);
        }
    }

    /// Takes `(t, part, extra, primitive)` on shape `index` if it beats the hit so far.
    #[inline]
    fn offer(&mut self, (t, part, extra, primitive): (f32, u8, Vec2, u32), index: u32) {
        let better = match self.hit {
            Some(best) => t < best.t || (t == best.t && (index, primitive) < (best.shape, best.primitive)),
            None => true,
        };
        if better {
            self.hit = Some(Hit {
                t,
                shape: index,
                primitive,
                part,
                extra,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Plane, Sphere, Triangle};
    use glam::Vec3;

    fn scene() -> Vec<Shape> {
        vec![
            Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -10.0), 1.0)),
            Shape::Plane(Plane::new(Vec3::new(0.0, -1.0, 0.0), Vec3::Y)),
            Shape::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0)),
            Shape::Triangle(Triangle::new(
                Vec3::new(-1.0, -1.0, -20.0),
                Vec3::new(1.0, -1.0, -20.0),
                Vec3::new(0.0, 1.0, -20.0),
            )),
        ]
    }

    #[test]
    fn nearest_reports_original_indices() {
        let accelerator = Accelerator::new(scene());
        let forward = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::NEG_Z,
        };
        let hit = accelerator.nearest(&forward, f32::INFINITY).unwrap();
        assert_eq!((hit.shape, hit.t), (2, 4.0));
        let down = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::NEG_Y,
        };
        assert_eq!(accelerator.nearest(&down, f32::INFINITY).unwrap().shape, 1);
        assert!(accelerator.nearest(&down, 1.0).is_none());
        let up = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::Y,
        };
        assert!(accelerator.nearest(&up, f32::INFINITY).is_none());
        assert_eq!(accelerator.shapes().len(), 4);
    }

    #[test]
    fn occluded_respects_t_max() {
        let accelerator = Accelerator::new(scene());
        let forward = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::NEG_Z,
        };
        assert!(accelerator.occluded(&forward, 100.0));
        assert!(!accelerator.occluded(&forward, 4.0));
        assert!(accelerator.occluded_linear(&forward, 4.5));
        assert!(!accelerator.occluded_linear(&forward, 4.0));
    }

    #[test]
    fn equal_distance_hits_go_to_the_lower_index() {
        let square_a = Triangle::new(
            Vec3::new(-1.0, -1.0, -3.0),
            Vec3::new(1.0, -1.0, -3.0),
            Vec3::new(0.0, 1.0, -3.0),
        );
        let shapes: Vec<Shape> = (0..20).map(|_| Shape::Triangle(square_a)).collect();
        let accelerator = Accelerator::new(shapes);
        let forward = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::NEG_Z,
        };
        assert_eq!(accelerator.nearest(&forward, f32::INFINITY).unwrap().shape, 0);
        assert_eq!(accelerator.nearest_linear(&forward, f32::INFINITY).unwrap().shape, 0);
    }

    #[test]
    fn empty_scene_hits_nothing() {
        let accelerator = Accelerator::new(Vec::new());
        let ray = Ray {
            origin: Vec3::ZERO,
            direction: Vec3::X,
        };
        assert!(accelerator.nearest(&ray, f32::INFINITY).is_none());
        assert!(!accelerator.occluded(&ray, f32::INFINITY));
    }
}

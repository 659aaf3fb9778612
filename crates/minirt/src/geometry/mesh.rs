//! A triangle mesh ready for rays: the shared [`TriangleMesh`] (positions,
//! normals, (u, v), index triples) with a BVH of its own over its
//! triangles. The scene's BVH sees the whole mesh as one shape; a hit
//! names the triangle in [`Hit::primitive`].
//!
//! Each triangle is intersected with the same watertight test as a `tr`
//! ([`Triangle`]), from its three indexed corners, so a flat face renders
//! exactly like the `tr` line with the same vertices. Where its face has
//! vertex normals, the shading normal is their barycentric blend (the
//! geometric normal still decides sides and where secondary rays start);
//! where it has `vt`, those give (u, v) and the tangent frame follows the
//! (u, v) gradient over the face.

use super::bvh::{Bvh, Visit, PACKET_SIZE};
use super::triangle_packet::TrianglePacket;
use super::{Aabb, Hit, Ray, SurfacePoint, Triangle, TriangleRay};
use crate::mesh::TriangleMesh;
use glam::{Vec2, Vec3, Vec4};
use std::sync::Arc;

/// A hit on a mesh: distance, triangle index, barycentrics of its second and third corners.
pub type MeshHit = (f32, u32, Vec2);

/// A mesh with its BVH. Shared (`Arc`) by every shape that uses it.
pub struct Mesh {
    data: Arc<TriangleMesh>,
    bvh: Bvh,
    /// Position indices of each triangle, in BVH leaf order.
    ordered: Vec<[u32; 3]>,
    /// For each entry of `ordered`, its triangle index in `data`.
    ordered_ids: Vec<u32>,
    /// Box around every triangle (`None` without triangles).
    bounds: Option<Aabb>,
}

impl std::fmt::Debug for Mesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mesh")
            .field("triangles", &self.data.triangle_count())
            .field("bvh_nodes", &self.bvh.node_count())
            .finish()
    }
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Mesh) -> bool {
        self.data == other.data
    }
}

impl Mesh {
    /// Builds the BVH over `data`'s triangles (shared, not copied).
    pub fn new(data: Arc<TriangleMesh>) -> Mesh {
        let (bvh, order) = Bvh::build_with(data.triangle_count(), |k| {
            Triangle {
                vertices: data.corners(k),
            }
            .bounds()
        });
        let bounds = bvh.bounds();
        let ordered = order.iter().map(|&k| data.triangles[k as usize]).collect();
        Mesh {
            data,
            bvh,
            ordered,
            ordered_ids: order,
            bounds,
        }
    }

    /// The mesh's triangles and vertices.
    pub fn data(&self) -> &Arc<TriangleMesh> {
        &self.data
    }

    /// The node width of the mesh's BVH (see [`super::BvhLayout`]).
    pub fn bvh_layout(&self) -> super::BvhLayout {
        self.bvh.layout()
    }

    /// Bounding box of every triangle; `None` for a mesh without any.
    pub fn bounds(&self) -> Option<Aabb> {
        self.bounds
    }

    /// The triangle at `position` in leaf order.
    #[inline(always)]
    fn leaf_triangle(&self, position: usize) -> Triangle {
        let positions = &self.data.positions;
        Triangle {
            vertices: self.ordered[position].map(|index| positions[index as usize]),
        }
    }

    /// The triangle with index `k` in the mesh.
    #[inline]
    fn triangle(&self, k: usize) -> Triangle {
        Triangle {
            vertices: self.data.corners(k),
        }
    }

    /// Nearest hit in `(t_min, t_max)`: distance, triangle index and the
    /// barycentrics of its second and third corners. Ties go to the lower
    /// triangle index, as they do between shapes.
    #[inline]
    pub fn intersect(&self, ray: &Ray, frame: &TriangleRay, t_min: f32, t_max: f32) -> Option<MeshHit> {
        let mut closest = Closest::new(t_max);
        self.bvh.traverse(ray, t_max, |first, count, _| {
            for position in first..first + count {
                closest.test(self, position, ray, frame, t_min);
            }
            Visit::Continue(closest.limit())
        });
        closest.best
    }

    /// [`Mesh::intersect`] for up to four coherent rays at once, traversing
    /// the mesh's BVH as a packet: ray `i` is cast when its `limits[i]` is
    /// not negative, and gets exactly the answer `intersect` gives it with
    /// `t_max = limits[i]`.
    #[inline]
    pub fn intersect_packet(
        &self,
        rays: &[Ray; PACKET_SIZE],
        frames: &[TriangleRay; PACKET_SIZE],
        t_min: f32,
        limits: [f32; PACKET_SIZE],
    ) -> [Option<MeshHit>; PACKET_SIZE] {
        let mut closest = limits.map(Closest::new);
        let packet = TrianglePacket::new(rays, frames);
        self.bvh
            .traverse_packet(rays, Vec4::from_array(limits), |first, count, wanted| {
                match &packet {
                    // Triangle by triangle, four rays at a time (each ray's
                    // tests still come in leaf order, so its answer is the same).
                    Some(packet) => {
                        for position in first..first + count {
                            let limits = Vec4::from_array(closest.each_ref().map(Closest::limit));
                            let hits = self
                                .leaf_triangle(position)
                                .intersect_packet(packet, rays, frames, t_min, limits, wanted);
                            for (lane, hit) in hits.into_iter().enumerate() {
                                if let Some(hit) = hit {
                                    closest[lane].offer(hit, self.ordered_ids[position]);
                                }
                            }
                        }
                    }
                    None => {
                        for lane in (0..PACKET_SIZE).filter(|&lane| wanted & (1 << lane) != 0) {
                            for position in first..first + count {
                                closest[lane].test(self, position, &rays[lane], &frames[lane], t_min);
                            }
                        }
                    }
                }
                Vec4::from_array(closest.each_ref().map(Closest::limit))
            });
        closest.map(|lane| lane.best)
    }

    /// [`Mesh::occludes`] for up to four coherent rays at once (shadow rays
    /// of neighbouring points): ray `i` is tested up to `t_max[i]` when bit
    /// `i` of `cast` is set. Returns the mask of those blocked, each exactly
    /// as `occludes` answers it.
    #[inline]
    pub fn occludes_packet(
        &self,
        rays: &[Ray; PACKET_SIZE],
        frames: &[TriangleRay; PACKET_SIZE],
        t_min: f32,
        t_max: [f32; PACKET_SIZE],
        cast: u32,
    ) -> u32 {
        let mut blocked = 0u32;
        let limits = |blocked: u32| {
            Vec4::from_array(std::array::from_fn(|lane| {
                if cast & !blocked & (1 << lane) != 0 {
                    t_max[lane]
                } else {
                    f32::NEG_INFINITY
                }
            }))
        };
        let packet = TrianglePacket::new(rays, frames);
        self.bvh
            .traverse_packet_any_order(rays, limits(0), |first, count, wanted| {
                let open = wanted & !blocked;
                match &packet {
                    Some(packet) => {
                        let mut open = open;
                        for position in first..first + count {
                            if open == 0 {
                                break;
                            }
                            let hits = self.leaf_triangle(position).intersect_packet(
                                packet,
                                rays,
                                frames,
                                t_min,
                                Vec4::from_array(t_max),
                                open,
                            );
                            let newly = super::lane_mask(hits.map(|hit| hit.is_some()));
                            blocked |= newly;
                            open &= !newly;
                        }
                    }
                    None => {
                        for lane in (0..PACKET_SIZE).filter(|&lane| open & (1 << lane) != 0) {
                            if (first..first + count).any(|position| {
                                self.leaf_triangle(position)
                                    .intersect_with(&rays[lane], &frames[lane], t_min, t_max[lane])
                                    .is_some()
                            }) {
                                blocked |= 1 << lane;
                            }
                        }
                    }
                }
                limits(blocked)
            });
        blocked & cast
    }

    /// True when any triangle is hit in `(t_min, t_max)`.
    #[inline]
    pub fn occludes(&self, ray: &Ray, frame: &TriangleRay, t_min: f32, t_max: f32) -> bool {
        let mut found = false;
        self.bvh.traverse(ray, t_max, |first, count, limit| {
            if (first..first + count).any(|position| {
                self.leaf_triangle(position)
                    .intersect_with(ray, frame, t_min, t_max)
                    .is_some()
            }) {
                found = true;
                Visit::Stop
            } else {
                Visit::Continue(limit)
            }
        });
        found
    }

    /// The point and the outward geometric normal at `hit` (as a `tr` gives them).
    #[inline]
    pub fn point_and_normal(&self, hit: &Hit) -> (Vec3, Vec3) {
        self.triangle(hit.primitive as usize).point_and_normal(hit)
    }

    /// The normal to shade with at `hit`: the blend of the face's vertex
    /// normals where it has them, else `geometric`.
    #[inline]
    pub fn shading_normal(&self, hit: &Hit, geometric: Vec3) -> Vec3 {
        let Some([na, nb, nc]) = self.data.corner_normals(hit.primitive as usize) else {
            return geometric;
        };
        let (u, v) = (hit.extra.x, hit.extra.y);
        let blend = na * (1.0 - u - v) + nb * u + nc * v;
        blend.try_normalize().unwrap_or(geometric)
    }

    /// Where secondary rays leave a smooth face from: the hit `point`
    /// lifted onto the curved surface its vertex normals imply (Hanika,
    /// "Hacking the shadow terminator", *Ray Tracing Gems II* ch. 4). Each
    /// corner's tangent plane (through the corner, across its normal turned
    /// to the side of `side`) takes the point if it lies below that plane,
    /// and the three projections are blended with the hit's barycentrics, so
    /// a ray towards a light that the smooth surface would see is not
    /// blocked by the flat neighbouring face. `point` itself for a flat face
    /// or one seen from the side its normals do not point to (nothing to lift).
    pub fn smooth_point(&self, hit: &Hit, point: Vec3, side: Vec3) -> Vec3 {
        let k = hit.primitive as usize;
        let Some(normals) = self.data.corner_normals(k) else {
            return point;
        };
        let (u, v) = (hit.extra.x, hit.extra.y);
        let weights = [1.0 - u - v, u, v];
        let blend = normals[0] * weights[0] + normals[1] * weights[1] + normals[2] * weights[2];
        let sign = if blend.dot(side) < 0.0 { -1.0 } else { 1.0 };
        let corners = self.data.corners(k);
        let mut lifted = Vec3::ZERO;
        for ((corner, normal), weight) in corners.into_iter().zip(normals).zip(weights) {
            let normal = normal * sign;
            let below = (point - corner).dot(normal).min(0.0);
            lifted += weight * (point - below * normal);
        }
        lifted
    }

    /// Full surface information at `hit`: the `tr` surface, with the face's
    /// `vt` as (u, v) and the tangent frame along their gradient when it has them.
    pub fn surface(&self, hit: &Hit) -> SurfacePoint {
        let k = hit.primitive as usize;
        let triangle = self.triangle(k);
        let mut surface = triangle.surface(hit);
        if let Some([ta, tb, tc]) = self.data.corner_uvs(k) {
            let (u, v) = (hit.extra.x, hit.extra.y);
            surface.uv = ta * (1.0 - u - v) + tb * u + tc * v;
            if let Some((tangent, bitangent)) = uv_frame(triangle.vertices, [ta, tb, tc], surface.normal) {
                surface.tangent = tangent;
                surface.bitangent = bitangent;
            }
        }
        surface
    }
}

/// The nearest triangle hit so far of one ray, with the lower-index rule for ties.
struct Closest {
    best: Option<MeshHit>,
    t_max: f32,
}

impl Closest {
    fn new(t_max: f32) -> Closest {
        Closest { best: None, t_max }
    }

    /// The limit for further tests: just above the best distance, so that
    /// hits at exactly that distance are still seen.
    #[inline]
    fn limit(&self) -> f32 {
        self.best
            .map_or(self.t_max, |(t, _, _)| super::next_above(t).min(self.t_max))
    }

    /// Tests the triangle at leaf `position` of `mesh`.
    #[inline(always)]
    fn test(&mut self, mesh: &Mesh, position: usize, ray: &Ray, frame: &TriangleRay, t_min: f32) {
        let found = mesh
            .leaf_triangle(position)
            .intersect_with(ray, frame, t_min, self.limit());
        if let Some(hit) = found {
            self.offer(hit, mesh.ordered_ids[position]);
        }
    }

    /// A hit `(t, barycentrics)` on triangle `id` below [`Closest::limit`]:
    /// kept when nearer, or as near with a lower index.
    #[inline(always)]
    fn offer(&mut self, (t, barycentrics): (f32, Vec2), id: u32) {
        let better = match self.best {
            Some((best_t, best_id, _)) => t < best_t || (t == best_t && id < best_id),
            None => true,
        };
        if better {
            self.best = Some((t, id, barycentrics));
        }
    }
}

/// The unit directions of increasing u and v over a face whose corners
/// `p` carry texture coordinates `t`, kept in the face's plane; `None` when
/// the (u, v) do not span the face.
fn uv_frame(p: [Vec3; 3], t: [Vec2; 3], normal: Vec3) -> Option<(Vec3, Vec3)> {
    let (edge1, edge2) = (p[1] - p[0], p[2] - p[0]);
    let (duv1, duv2) = (t[1] - t[0], t[2] - t[0]);
    let determinant = duv1.x * duv2.y - duv2.x * duv1.y;
    if determinant.abs() < 1e-12 || !determinant.is_finite() {
        return None;
    }
    let inverse = 1.0 / determinant;
    let along_u = (edge1 * duv2.y - edge2 * duv1.y) * inverse;
    let along_v = (edge2 * duv1.x - edge1 * duv2.x) * inverse;
    let flatten = |d: Vec3| (d - normal * d.dot(normal)).try_normalize();
    Some((flatten(along_u)?, flatten(along_v)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{CornerIndices, NO_INDEX};

    fn quad() -> TriangleMesh {
        TriangleMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y],
            normals: vec![
                Vec3::new(-1.0, 0.0, 1.0).normalize(),
                Vec3::new(1.0, 0.0, 1.0).normalize(),
            ],
            uvs: vec![
                Vec2::ZERO,
                Vec2::new(2.0, 0.0),
                Vec2::new(2.0, 2.0),
                Vec2::new(0.0, 2.0),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            normal_indices: CornerIndices::PerTriangle(vec![[0, 1, 1], [NO_INDEX; 3]]),
            uv_indices: CornerIndices::SameAsPositions,
        }
    }

    fn down_at(x: f32, y: f32) -> Ray {
        Ray {
            origin: Vec3::new(x, y, 5.0),
            direction: Vec3::NEG_Z,
        }
    }

    fn hit(mesh: &Mesh, ray: &Ray) -> Hit {
        let (t, primitive, extra) = mesh
            .intersect(ray, &TriangleRay::new(ray.direction), 0.0, f32::INFINITY)
            .expect("a hit");
        Hit {
            t,
            shape: 0,
            primitive,
            part: 0,
            extra,
        }
    }

    #[test]
    fn hits_name_the_triangle_and_blend_its_normals() {
        let mesh = Mesh::new(Arc::new(quad()));
        let lower = hit(&mesh, &down_at(0.9, 0.1));
        assert_eq!((lower.t, lower.primitive), (5.0, 0));
        let shading = mesh.shading_normal(&lower, Vec3::Z);
        assert!(shading.x > 0.5, "near the +x corners the blend leans to +x: {shading}");
        let upper = hit(&mesh, &down_at(0.1, 0.9));
        assert_eq!(upper.primitive, 1);
        assert_eq!(
            mesh.shading_normal(&upper, Vec3::Z),
            Vec3::Z,
            "a face without normals is flat"
        );
        assert!(!mesh.occludes(&down_at(2.0, 2.0), &TriangleRay::new(Vec3::NEG_Z), 0.0, 10.0));
        assert!(mesh.occludes(&down_at(0.5, 0.6), &TriangleRay::new(Vec3::NEG_Z), 0.0, 10.0));
    }

    #[test]
    fn texture_coordinates_come_from_vt_with_a_frame_along_them() {
        let mesh = Mesh::new(Arc::new(quad()));
        let upper = hit(&mesh, &down_at(0.25, 0.75));
        let surface = mesh.surface(&upper);
        assert!((surface.uv - Vec2::new(0.5, 1.5)).length() < 1e-5, "{}", surface.uv);
        assert!((surface.tangent - Vec3::X).length() < 1e-5);
        assert!((surface.bitangent - Vec3::Y).length() < 1e-5);
        assert_eq!(mesh.point_and_normal(&upper), (surface.point, surface.normal));
    }

    #[test]
    fn packets_give_each_ray_its_own_answer() {
        let mesh = Mesh::new(Arc::new(quad()));
        let rays = [
            down_at(0.9, 0.1),
            down_at(0.1, 0.9),
            down_at(3.0, 3.0),
            down_at(0.5, 0.5),
        ];
        let frames = rays.map(|ray| TriangleRay::new(ray.direction));
        let limits = [f32::INFINITY, 4.0, f32::INFINITY, -1.0];
        let packet = mesh.intersect_packet(&rays, &frames, 0.0, limits);
        for lane in 0..4 {
            let alone = (limits[lane] >= 0.0)
                .then(|| mesh.intersect(&rays[lane], &frames[lane], 0.0, limits[lane]))
                .flatten();
            assert_eq!(packet[lane], alone, "lane {lane}");
        }
        assert!(packet[0].is_some() && packet[1].is_none());
        let t_max = [10.0, 10.0, 10.0, 3.0];
        let blocked = mesh.occludes_packet(&rays, &frames, 0.0, t_max, 0b1101);
        let alone = (0..4)
            .filter(|&lane| 0b1101 & (1 << lane) != 0 && mesh.occludes(&rays[lane], &frames[lane], 0.0, t_max[lane]));
        assert_eq!(blocked, alone.fold(0, |mask, lane| mask | 1 << lane));
        assert_eq!(blocked, 0b0001);
    }

    #[test]
    fn a_flat_mesh_triangle_is_a_tr() {
        let corners = [
            Vec3::new(-1.0, -1.0, 0.2),
            Vec3::new(1.5, -0.5, 0.0),
            Vec3::new(0.0, 1.2, -0.3),
        ];
        let mesh = Mesh::new(Arc::new(TriangleMesh::from_triangles([corners])));
        let single = Triangle { vertices: corners };
        let ray = Ray {
            origin: Vec3::new(0.1, 0.2, 4.0),
            direction: Vec3::new(0.01, -0.02, -1.0).normalize(),
        };
        let frame = TriangleRay::new(ray.direction);
        let (t, _, extra) = mesh.intersect(&ray, &frame, 0.0, f32::INFINITY).unwrap();
        assert_eq!(Some((t, extra)), single.intersect(&ray, 0.0, f32::INFINITY));
        let h = hit(&mesh, &ray);
        assert_eq!(mesh.surface(&h), single.surface(&h));
    }
}

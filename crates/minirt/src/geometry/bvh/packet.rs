//! Four rays through the tree at once, for coherent rays (the camera rays of
//! a 2×2 block of pixels): each wide node is fetched and decided on once for
//! the packet instead of once per ray, and each child box is tested against
//! the four rays in one SIMD pass.
//!
//! Per ray, the box tests give the values of the single-ray traversal's
//! ([`Aabb::hit_distance`] for the root, `WideNode::hit` below it) for rays
//! with finite origins (callers send other rays alone), a ray tests only the
//! leaves whose boxes it crosses itself, and a subtree is skipped only when
//! the ray's own limit says so; so every ray gets exactly the answer the
//! single-ray traversal gives it (the nearest hit does not depend on the
//! order in which candidates are tried).

use super::wide::WideNode;
use super::{Bvh, Child, Nodes, MEDIUM_STACK, SMALL_STACK, STACK_SIZE};
use crate::geometry::aabb::{safe_inverse, Aabb, ROUNDING_GUARD};
use crate::geometry::Ray;
use glam::{BVec4A, Vec3, Vec4};

/// Rays in a packet.
pub const PACKET_SIZE: usize = 4;

/// The packet's rays lane by lane: one vector per axis of the origins and of
/// the safe inverse directions.
struct PacketRays {
    origin: [Vec4; 3],
    inverse: [Vec4; 3],
    /// When the four directions agree in sign on every axis (as camera rays
    /// of neighbouring pixels nearly always do): per axis, the node bound
    /// plane (see [`WideNode::bound`]) each ray enters that slab through.
    entry_planes: Option<[usize; 3]>,
}

impl PacketRays {
    fn new(rays: &[Ray; PACKET_SIZE]) -> PacketRays {
        let by_axis =
            |vectors: [Vec3; PACKET_SIZE]| [0, 1, 2].map(|axis| Vec4::from_array(vectors.map(|vector| vector[axis])));
        let inverse = by_axis(rays.map(|ray| safe_inverse(ray.direction)));
        let mut entry_planes = Some([0, 1, 2]);
        for (axis, inverse) in inverse.iter().enumerate() {
            match inverse.is_negative_bitmask() {
                0 => {}
                0b1111 => {
                    entry_planes = entry_planes.map(|mut planes| {
                        planes[axis] += 3;
                        planes
                    })
                }
                _ => entry_planes = None,
            }
        }
        PacketRays {
            origin: by_axis(rays.map(|ray| ray.origin)),
            inverse,
            entry_planes,
        }
    }

    /// [`PacketRays::hit`] for child `lane` of `node`. With shared signs the
    /// entry and exit planes are known beforehand, and the min/max that sort
    /// each slab's two distances are skipped: for a positive inverse
    /// `(min − o)·inv ≤ (max − o)·inv` holds in floating point too (both
    /// steps are monotonic), so the distances have the same values (the sign
    /// of a zero may differ; entries are only compared). This needs NaN-free
    /// slabs: finite origins (`safe_inverse` is never 0 or infinite).
    #[inline(always)]
    fn hit_child<const W: usize>(&self, node: &WideNode<W>, lane: usize, limits: Vec4) -> (BVec4A, Vec4) {
        let Some(planes) = self.entry_planes else {
            return self.hit(&node.child_bounds(lane), limits);
        };
        let slab = |axis: usize| {
            let entry_plane = planes[axis];
            let exit_plane = (entry_plane + 3) % 6;
            let near = (Vec4::splat(node.bound(entry_plane, lane)) - self.origin[axis]) * self.inverse[axis];
            let far = (Vec4::splat(node.bound(exit_plane, lane)) - self.origin[axis]) * self.inverse[axis];
            (near, far)
        };
        crossing([0, 1, 2].map(slab), limits)
    }

    /// Which rays cross `bounds` within `[0, limits]` (lane `i` for ray `i`),
    /// and their entry distances. A ray with a negative limit never crosses.
    #[inline(always)]
    fn hit(&self, bounds: &Aabb, limits: Vec4) -> (BVec4A, Vec4) {
        let slab = |axis: usize| {
            let near = (Vec4::splat(bounds.min[axis]) - self.origin[axis]) * self.inverse[axis];
            let far = (Vec4::splat(bounds.max[axis]) - self.origin[axis]) * self.inverse[axis];
            (near.min(far), near.max(far))
        };
        crossing([0, 1, 2].map(slab), limits)
    }
}

/// The rays whose latest slab entry comes no later than their earliest slab
/// exit (enlarged by the rounding guard and capped at `limits`), from each
/// axis' (entry, exit) distances, and those entries (at least 0).
#[inline(always)]
fn crossing(slabs: [(Vec4, Vec4); 3], limits: Vec4) -> (BVec4A, Vec4) {
    let [(near_x, far_x), (near_y, far_y), (near_z, far_z)] = slabs;
    let near = near_x.max(near_y).max(near_z).max(Vec4::ZERO);
    let far = (far_x.min(far_y).min(far_z) * ROUNDING_GUARD).min(limits);
    (near.cmple(far), near)
}

/// A subtree waiting on the stack: the entry distance of each ray that
/// crosses its box, NaN for the others (no limit, not even +∞, admits a
/// NaN entry), and the nearest entry, which orders the stack.
#[derive(Clone, Copy)]
struct Pending {
    child: Child,
    nearest: f32,
    entry: Vec4,
}

impl Bvh {
    /// Visits every leaf whose box one of `rays` crosses within its limit
    /// (`limits`, lane `i` for ray `i`; a negative limit leaves that ray out),
    /// roughly nearer first, calling `leaf(first, count, rays)` with the
    /// mask of rays (bit `i` for ray `i`) that should test the leaf; the
    /// callback returns the new limits, and the traversal stops once all
    /// four are negative.
    #[inline]
    pub fn traverse_packet(
        &self,
        rays: &[Ray; PACKET_SIZE],
        limits: Vec4,
        leaf: impl FnMut(usize, usize, u32) -> Vec4,
    ) {
        self.traverse_packet_in::<true>(rays, limits, leaf)
    }

    /// [`Bvh::traverse_packet`] without ordering the children nearer
    /// first, for questions whose answer does not depend on the order
    /// (is anything in the way?): the same leaves, for the same rays, minus
    /// the sorting.
    #[inline]
    pub fn traverse_packet_any_order(
        &self,
        rays: &[Ray; PACKET_SIZE],
        limits: Vec4,
        leaf: impl FnMut(usize, usize, u32) -> Vec4,
    ) {
        self.traverse_packet_in::<false>(rays, limits, leaf)
    }

    /// [`Bvh::traverse_packet`], children sorted nearer first when `SORTED`.
    #[inline]
    fn traverse_packet_in<const SORTED: bool>(
        &self,
        rays: &[Ray; PACKET_SIZE],
        limits: Vec4,
        leaf: impl FnMut(usize, usize, u32) -> Vec4,
    ) {
        if self.root_bounds.is_empty() {
            return;
        }
        match &self.nodes {
            Nodes::Four(nodes) => self.traverse_packet_sized::<4, SORTED>(nodes, rays, limits, leaf),
            #[cfg(target_arch = "x86_64")]
            Nodes::Eight(nodes) => self.traverse_packet_sized::<8, SORTED>(nodes, rays, limits, leaf),
        }
    }

    /// [`Bvh::traverse_packet_with_stack`] with the smallest of the stack
    /// sizes that holds `stack_need` entries.
    #[inline(always)]
    fn traverse_packet_sized<const W: usize, const SORTED: bool>(
        &self,
        nodes: &[WideNode<W>],
        rays: &[Ray; PACKET_SIZE],
        limits: Vec4,
        leaf: impl FnMut(usize, usize, u32) -> Vec4,
    ) {
        if self.stack_need <= SMALL_STACK {
            self.traverse_packet_with_stack::<W, SMALL_STACK, SORTED>(nodes, rays, limits, leaf)
        } else if self.stack_need <= MEDIUM_STACK {
            self.traverse_packet_with_stack::<W, MEDIUM_STACK, SORTED>(nodes, rays, limits, leaf)
        } else {
            self.traverse_packet_with_stack::<W, STACK_SIZE, SORTED>(nodes, rays, limits, leaf)
        }
    }

    /// [`Bvh::traverse_packet`] over `nodes` (this BVH's, `W` wide) with a
    /// stack of `N ≥ stack_need` entries; each child box is tested against
    /// the four rays in one 4-wide pass, child after child.
    #[inline(always)]
    fn traverse_packet_with_stack<const W: usize, const N: usize, const SORTED: bool>(
        &self,
        nodes: &[WideNode<W>],
        rays: &[Ray; PACKET_SIZE],
        mut limits: Vec4,
        mut leaf: impl FnMut(usize, usize, u32) -> Vec4,
    ) {
        let packet = PacketRays::new(rays);
        let (crossed, entry) = packet.hit(&self.root_bounds, limits);
        if !crossed.any() {
            return;
        }
        let pending = |child: Child, crossed: BVec4A, near: Vec4| Pending {
            child,
            nearest: Vec4::select(crossed, near, Vec4::INFINITY).min_element(),
            entry: Vec4::select(crossed, near, Vec4::NAN),
        };
        let mut stack = [pending(self.root, BVec4A::FALSE, Vec4::ZERO); N];
        let mut depth = 0;
        let mut next = Some(pending(self.root, crossed, entry));
        loop {
            let Pending { child, entry, .. } = match next.take() {
                Some(subtree) => subtree,
                None => loop {
                    if depth == 0 {
                        return;
                    }
                    depth -= 1;
                    if stack[depth].entry.cmple(limits).any() {
                        break stack[depth];
                    }
                },
            };
            let wanted = entry.cmple(limits);
            if child.is_leaf() {
                limits = leaf(child.index as usize, child.count as usize, wanted.bitmask());
                if limits.cmplt(Vec4::ZERO).all() {
                    // Every ray is done (e.g. every shadow ray blocked).
                    return;
                }
                continue;
            }
            // Rays that do not want this subtree get a limit no box passes.
            let node_limits = Vec4::select(wanted, limits, Vec4::NEG_INFINITY);
            let node = &nodes[child.index as usize];
            let bottom = depth;
            for lane in 0..node.lanes() {
                let (crossed, near) = packet.hit_child(node, lane, node_limits);
                if !crossed.any() {
                    continue;
                }
                // Sorted in, the nearest on top.
                let subtree = pending(node.child(lane), crossed, near);
                let mut position = depth;
                while SORTED && position > bottom && stack[position - 1].nearest < subtree.nearest {
                    stack[position] = stack[position - 1];
                    position -= 1;
                }
                stack[position] = subtree;
                depth += 1;
            }
            if depth > bottom {
                depth -= 1;
                next = Some(stack[depth]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::bvh::{with_layout, Layout};
    use glam::Vec3;

    #[test]
    fn a_ray_is_sent_only_to_leaves_it_crosses() {
        let boxes: Vec<Aabb> = (0..64)
            .map(|i| {
                Aabb::from_corners(
                    Vec3::new(i as f32 * 2.0, 0.0, 0.0),
                    Vec3::new(i as f32 * 2.0 + 1.0, 1.0, 1.0),
                )
            })
            .collect();
        for layout in [Layout::Four, Layout::widest()] {
            let (bvh, _) = with_layout(layout, || Bvh::build(&boxes));
            let along = |y: f32| Ray {
                origin: Vec3::new(-5.0, y, 0.5),
                direction: Vec3::X,
            };
            // Ray 1 passes above every box; its limit, like a camera ray's, is +∞.
            let rays = [along(0.5), along(3.0), along(0.25), along(0.75)];
            let mut visits = [0; PACKET_SIZE];
            bvh.traverse_packet(&rays, Vec4::INFINITY, |_, count, wanted| {
                for (lane, visit) in visits.iter_mut().enumerate() {
                    if wanted & (1 << lane) != 0 {
                        *visit += count;
                    }
                }
                Vec4::INFINITY
            });
            assert_eq!(visits, [64, 0, 64, 64]);
            // Without the sorting: the same leaves for the same rays.
            let mut unordered = [0; PACKET_SIZE];
            bvh.traverse_packet_any_order(&rays, Vec4::INFINITY, |_, count, wanted| {
                for (lane, visit) in unordered.iter_mut().enumerate() {
                    if wanted & (1 << lane) != 0 {
                        *visit += count;
                    }
                }
                Vec4::INFINITY
            });
            assert_eq!(unordered, visits);
            // Once every limit is negative the traversal stops.
            let mut calls = 0;
            bvh.traverse_packet(&rays, Vec4::INFINITY, |_, _, _| {
                calls += 1;
                Vec4::splat(-1.0)
            });
            assert_eq!(calls, 1);
        }
    }
}

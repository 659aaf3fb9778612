//! Bounding volume hierarchy over primitive boxes: a binary tree built with
//! binned SAH ([`build`]), collapsed into four-wide nodes ([`wide`]) whose
//! four child boxes one SIMD pass tests, traversed iteratively with a small
//! stack, nearer children first — one ray at a time, or four coherent rays
//! together ([`packet`]).
//!
//! The BVH knows nothing about shapes: it orders primitive indices and
//! calls back for each leaf's range; [`super::Accelerator`] does the rest.

mod build;
mod packet;
mod wide;

use super::aabb::{safe_inverse, Aabb};
use super::Ray;
use build::{build_binary, MEDIAN_DEPTH};
use glam::{Vec3A, Vec4};
pub use packet::PACKET_SIZE;
use wide::{widen, WideNode, WIDTH};

/// Largest number of primitives in a leaf.
pub const MAX_LEAF_SIZE: usize = 4;
/// Binary tree depth bound: `MEDIAN_DEPTH` levels of SAH splits, then median
/// splits, which halve the count, for any u32 primitive count.
const BINARY_DEPTH_LIMIT: usize = MEDIAN_DEPTH + 34;
/// Traversal stack capacity that covers any tree: a wide path is no longer
/// than a binary one, and each wide node leaves at most `WIDTH − 1` entries.
const STACK_SIZE: usize = (WIDTH - 1) * BINARY_DEPTH_LIMIT + 1;
/// Smaller stacks for shallower trees: the stack is cleared for every ray, and
/// clearing the largest one cost a third of the traversal time of a
/// 15-shape scene.
const SMALL_STACK: usize = 16;
/// See [`SMALL_STACK`]; enough for a million triangles.
const MEDIUM_STACK: usize = 64;

/// A reference to a subtree: an interior node (`count == 0`, `index` into
/// the nodes) or a leaf of `count ≥ 1` primitives starting at `index` in the
/// primitive order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Child {
    index: u32,
    count: u32,
}

impl Child {
    #[inline]
    fn is_leaf(self) -> bool {
        self.count > 0
    }

    /// The same reference with an interior node index moved by `shift`.
    fn shifted(self, shift: u32) -> Child {
        if self.is_leaf() {
            self
        } else {
            Child {
                index: self.index + shift,
                count: 0,
            }
        }
    }
}

/// A built hierarchy.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<WideNode>,
    root: Child,
    root_bounds: Aabb,
    /// The most entries the traversal stack can hold at once.
    stack_need: usize,
}

/// What a leaf callback tells the traversal.
pub enum Visit {
    /// Keep going, with this (possibly shrunk) distance limit.
    Continue(f32),
    /// Stop the traversal (any-hit found).
    Stop,
}

impl Bvh {
    /// Builds the hierarchy over one box per primitive. Returns it and the
    /// primitive order: leaf ranges index into that order, whose entries are
    /// indices into `boxes`.
    pub fn build(boxes: &[Aabb]) -> (Bvh, Vec<u32>) {
        Bvh::build_with(boxes.len(), |k| boxes[k])
    }

    /// [`Bvh::build`] over `count` primitives whose boxes `box_of(k)` gives
    /// (asked once each), without a slice of them: a 10-million-triangle
    /// mesh saves its 240 MB.
    pub fn build_with(count: usize, box_of: impl Fn(usize) -> Aabb) -> (Bvh, Vec<u32>) {
        let binary = build_binary(count, box_of);
        let (nodes, root) = widen(&binary.nodes, binary.root);
        drop(binary.nodes);
        let stack_need = if root.is_leaf() {
            0
        } else {
            nodes.get(root.index as usize).map_or(0, |node| node.stack_need(&nodes))
        };
        let bvh = Bvh {
            nodes,
            root,
            root_bounds: binary.root_bounds,
            stack_need,
        };
        (bvh, binary.order)
    }

    /// The box around every primitive (`None` without primitives).
    pub fn bounds(&self) -> Option<Aabb> {
        (!self.root_bounds.is_empty()).then_some(self.root_bounds)
    }

    /// Number of interior (four-wide) nodes, for tests and statistics.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Visits, nearer first, every leaf whose box `ray` crosses within
    /// `[0, t_max]`, calling `leaf(first, count, t_max)`; the callback returns
    /// the new limit or asks to stop.
    #[inline]
    pub fn traverse(&self, ray: &Ray, t_max: f32, leaf: impl FnMut(usize, usize, f32) -> Visit) {
        if self.stack_need <= SMALL_STACK {
            self.traverse_with_stack::<SMALL_STACK>(ray, t_max, leaf)
        } else if self.stack_need <= MEDIUM_STACK {
            self.traverse_with_stack::<MEDIUM_STACK>(ray, t_max, leaf)
        } else {
            self.traverse_with_stack::<STACK_SIZE>(ray, t_max, leaf)
        }
    }

    /// [`Bvh::traverse`] with a stack of `N ≥ stack_need` entries.
    #[inline]
    fn traverse_with_stack<const N: usize>(
        &self,
        ray: &Ray,
        t_max: f32,
        mut leaf: impl FnMut(usize, usize, f32) -> Visit,
    ) {
        if self.root_bounds.is_empty() {
            return;
        }
        let inverse = Vec3A::from(safe_inverse(ray.direction));
        let origin = Vec3A::from(ray.origin);
        let mut limit = t_max;
        if self.root_bounds.hit_distance(origin, inverse, 0.0, limit).is_none() {
            return;
        }
        let wide_origin = [origin.x, origin.y, origin.z].map(Vec4::splat);
        let wide_inverse = [inverse.x, inverse.y, inverse.z].map(Vec4::splat);
        // Entries (subtree, entry distance); all-zero, so clearing is one memset.
        let mut stack = [(Child { index: 0, count: 0 }, 0.0f32); N];
        let mut depth = 0;
        let mut next = Some(self.root);
        loop {
            // The next subtree to enter: the nearest crossed child, else the stack.
            let child = match next.take() {
                Some(child) => child,
                None => loop {
                    if depth == 0 {
                        return;
                    }
                    depth -= 1;
                    let (child, entry) = stack[depth];
                    if entry <= limit {
                        break child;
                    }
                },
            };
            if child.is_leaf() {
                match leaf(child.index as usize, child.count as usize, limit) {
                    Visit::Continue(new_limit) => limit = new_limit,
                    Visit::Stop => return,
                }
                continue;
            }
            let node = &self.nodes[child.index as usize];
            let (mut crossed, entries) = node.hit(&wide_origin, &wide_inverse, limit);
            if crossed == 0 {
                continue;
            }
            if crossed & (crossed - 1) == 0 {
                next = Some(node.child(crossed.trailing_zeros() as usize));
                continue;
            }
            // Push every crossed child, sorted so the nearest is on top, then take it.
            let entries = entries.to_array();
            let bottom = depth;
            while crossed != 0 {
                let lane = crossed.trailing_zeros() as usize;
                crossed &= crossed - 1;
                let entry = (node.child(lane), entries[lane]);
                let mut position = depth;
                while position > bottom && stack[position - 1].1 < entry.1 {
                    stack[position] = stack[position - 1];
                    position -= 1;
                }
                stack[position] = entry;
                depth += 1;
            }
            depth -= 1;
            next = Some(stack[depth].0);
        }
    }
}
#[cfg(test)]
mod tests {
    use super::build::PARALLEL_THRESHOLD;
    use super::*;
    use glam::Vec3;

    fn unit_boxes_along_x(count: usize) -> Vec<Aabb> {
        (0..count)
            .map(|i| {
                Aabb::from_corners(
                    Vec3::new(i as f32 * 2.0, 0.0, 0.0),
                    Vec3::new(i as f32 * 2.0 + 1.0, 1.0, 1.0),
                )
            })
            .collect()
    }

    /// Checks the tree: every primitive in exactly one leaf, leaves small,
    /// every primitive inside its leaf's box, every child box inside its parent's.
    fn check(bvh: &Bvh, order: &[u32], boxes: &[Aabb]) {
        let mut seen = vec![false; boxes.len()];
        let mut stack = vec![(bvh.root, bvh.root_bounds, 0)];
        let mut deepest = 0;
        while let Some((child, child_bounds, depth)) = stack.pop() {
            if child.is_leaf() {
                deepest = deepest.max(depth);
                assert!(child.count as usize <= MAX_LEAF_SIZE);
                for &primitive in &order[child.index as usize..(child.index + child.count) as usize] {
                    assert!(!seen[primitive as usize], "primitive {primitive} twice");
                    seen[primitive as usize] = true;
                    let b = boxes[primitive as usize];
                    assert!(child_bounds.contains(b.min) && child_bounds.contains(b.max));
                }
            } else {
                let node = bvh.nodes[child.index as usize];
                assert!((2..=WIDTH).contains(&node.lanes()));
                for lane in 0..node.lanes() {
                    let inner = node.child_bounds(lane);
                    assert!(child_bounds.contains(inner.min) && child_bounds.contains(inner.max));
                    stack.push((node.child(lane), inner, depth + 1));
                }
            }
        }
        assert!(seen.iter().all(|&s| s), "some primitive is in no leaf");
        // Each wide node on the deepest path may leave up to WIDTH − 1 entries.
        assert!(bvh.stack_need >= deepest && bvh.stack_need <= (WIDTH - 1) * deepest + 1);
        assert!(bvh.stack_need <= STACK_SIZE);
    }

    #[test]
    fn build_covers_every_primitive_once() {
        for count in [1, 3, 4, 5, 17, 100, 1000] {
            let boxes = unit_boxes_along_x(count);
            let (bvh, order) = Bvh::build(&boxes);
            check(&bvh, &order, &boxes);
        }
    }

    #[test]
    fn parallel_build_of_a_large_scene_is_complete_and_deterministic() {
        let count = 3 * PARALLEL_THRESHOLD + 17;
        let boxes: Vec<Aabb> = (0..count)
            .map(|i| {
                let x = ((i * 7919) % count) as f32;
                let y = ((i * 104_729) % 1000) as f32;
                Aabb::from_corners(Vec3::new(x, y, 0.0), Vec3::new(x + 1.5, y + 0.5, 1.0))
            })
            .collect();
        let (bvh, order) = Bvh::build(&boxes);
        check(&bvh, &order, &boxes);
        let (again, order_again) = Bvh::build(&boxes);
        assert_eq!(order, order_again);
        assert_eq!(bvh.node_count(), again.node_count());
    }

    #[test]
    fn identical_boxes_still_split_into_small_leaves() {
        let boxes = vec![Aabb::from_corners(Vec3::ZERO, Vec3::ONE); 1000];
        let (bvh, order) = Bvh::build(&boxes);
        check(&bvh, &order, &boxes);
        // At least 250 leaves, and a wide node joins at most four subtrees.
        assert!(bvh.node_count() >= (1000 / MAX_LEAF_SIZE - 1) / (WIDTH - 1));
        assert_eq!(std::mem::size_of::<WideNode>(), 128);
    }

    #[test]
    fn exponentially_spaced_boxes_keep_the_depth_bounded() {
        let boxes: Vec<Aabb> = (0..120)
            .map(|i| {
                let x = 1.3f32.powi(i);
                Aabb::from_corners(Vec3::splat(x), Vec3::splat(x * 1.01))
            })
            .collect();
        let (bvh, order) = Bvh::build(&boxes);
        check(&bvh, &order, &boxes);
        // Every leaf is reachable by traversal along the diagonal (no stack overflow).
        let ray = Ray {
            origin: Vec3::splat(-1.0),
            direction: Vec3::ONE.normalize(),
        };
        let mut visited = 0;
        bvh.traverse(&ray, f32::INFINITY, |_, count, limit| {
            visited += count;
            Visit::Continue(limit)
        });
        assert_eq!(visited, 120);
    }

    #[test]
    fn traversal_visits_crossed_leaves_nearest_first_and_stops() {
        let boxes = unit_boxes_along_x(64);
        let (bvh, order) = Bvh::build(&boxes);
        let ray = Ray {
            origin: Vec3::new(-5.0, 0.5, 0.5),
            direction: Vec3::X,
        };
        let mut firsts = Vec::new();
        let mut visited = 0;
        bvh.traverse(&ray, f32::INFINITY, |first, count, limit| {
            firsts.push(order[first..first + count].iter().copied().min().unwrap());
            visited += count;
            Visit::Continue(limit)
        });
        assert_eq!(visited, 64);
        assert!(firsts.windows(2).all(|w| w[0] < w[1]), "{firsts:?}");
        let mut calls = 0;
        bvh.traverse(&ray, f32::INFINITY, |_, _, _| {
            calls += 1;
            Visit::Stop
        });
        assert_eq!(calls, 1);
        // A ray above every box visits nothing.
        let above = Ray {
            origin: Vec3::new(-5.0, 3.0, 0.5),
            direction: Vec3::X,
        };
        bvh.traverse(&above, f32::INFINITY, |_, _, _| panic!("no leaf is crossed"));
    }
}

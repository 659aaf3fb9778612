//! Bounding volume hierarchy over primitive boxes: a binary tree built with
//! binned SAH ([`build`]), collapsed into wide nodes ([`wide`]: four
//! children, or on request eight tested with AVX2, [`layout`], [`wide8`]) whose
//! child boxes one SIMD pass tests, traversed iteratively with a small
//! stack, nearer children first — one ray at a time, or four coherent rays
//! together ([`packet`]).
//!
//! The BVH knows nothing about shapes: it orders primitive indices and
//! calls back for each leaf's range; [`super::Accelerator`] does the rest.
//!
//! Both widths give every ray the same answer: their leaves are the binary
//! tree's leaves, each tested by the caller's own arithmetic, and a wide
//! node's box test has per lane the arithmetic of [`Aabb::hit_distance`].
//! An eight-wide node skips some of the four-wide tree's boxes, but those
//! only enclose the boxes below them (and the slab distances are monotonic
//! in the bounds), so the leaves a ray can reach within a limit are the
//! same; the nearest hit, ties to the lower index, does not depend on the
//! order the leaves come in.

mod build;
mod layout;
mod packet;
mod wide;
#[cfg(target_arch = "x86_64")]
mod wide8;

use super::aabb::{safe_inverse, Aabb};
use super::Ray;
use build::{build_binary, MEDIAN_DEPTH};
use glam::{Vec3A, Vec4};
pub use layout::{with_layout, Layout};
pub use packet::PACKET_SIZE;
use wide::{widen, WideNode, MAX_WIDTH};

/// Largest number of primitives in a leaf.
pub const MAX_LEAF_SIZE: usize = 4;
/// Binary tree depth bound: `MEDIAN_DEPTH` levels of SAH splits, then median
/// splits, which halve the count, for any u32 primitive count.
const BINARY_DEPTH_LIMIT: usize = MEDIAN_DEPTH + 34;
/// Traversal stack capacity that covers any tree: a wide path is no longer
/// than a binary one, and each wide node leaves at most `MAX_WIDTH − 1`
/// entries.
const STACK_SIZE: usize = (MAX_WIDTH - 1) * BINARY_DEPTH_LIMIT + 1;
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

/// The interior nodes, in one of the two widths.
#[derive(Debug, Clone)]
enum Nodes {
    Four(Vec<WideNode<4>>),
    #[cfg(target_arch = "x86_64")]
    Eight(Vec<WideNode<8>>),
}

/// A built hierarchy.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Nodes,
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

/// The most stack entries a traversal of the tree rooted at `root` needs.
fn stack_need<const W: usize>(nodes: &[WideNode<W>], root: Child) -> usize {
    if root.is_leaf() {
        0
    } else {
        nodes.get(root.index as usize).map_or(0, |node| node.stack_need(nodes))
    }
}

impl Bvh {
    /// Builds the hierarchy over one box per primitive, four-wide (or as
    /// [`with_layout`] asks, see [`Layout`]). Returns it
    /// and the primitive order: leaf ranges index into that order, whose
    /// entries are indices into `boxes`.
    pub fn build(boxes: &[Aabb]) -> (Bvh, Vec<u32>) {
        Bvh::build_with(boxes.len(), |k| boxes[k])
    }

    /// [`Bvh::build`] over `count` primitives whose boxes `box_of(k)` gives
    /// (asked once each), without a slice of them: a 10-million-triangle
    /// mesh saves its 240 MB.
    pub fn build_with(count: usize, box_of: impl Fn(usize) -> Aabb) -> (Bvh, Vec<u32>) {
        let layout = Layout::current();
        let binary = build_binary(count, box_of);
        let (nodes, root, stack_need) = match layout {
            #[cfg(target_arch = "x86_64")]
            Layout::Eight => {
                let (nodes, root) = widen::<8>(&binary.nodes, binary.root);
                let need = stack_need(&nodes, root);
                (Nodes::Eight(nodes), root, need)
            }
            _ => {
                let (nodes, root) = widen::<4>(&binary.nodes, binary.root);
                let need = stack_need(&nodes, root);
                (Nodes::Four(nodes), root, need)
            }
        };
        drop(binary.nodes);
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

    /// Number of interior (wide) nodes, for tests and statistics.
    pub fn node_count(&self) -> usize {
        match &self.nodes {
            Nodes::Four(nodes) => nodes.len(),
            #[cfg(target_arch = "x86_64")]
            Nodes::Eight(nodes) => nodes.len(),
        }
    }

    /// The width the nodes were built with.
    pub fn layout(&self) -> Layout {
        match &self.nodes {
            Nodes::Four(_) => Layout::Four,
            #[cfg(target_arch = "x86_64")]
            Nodes::Eight(_) => Layout::Eight,
        }
    }

    /// Visits, nearer first, every leaf whose box `ray` crosses within
    /// `[0, t_max]`, calling `leaf(first, count, t_max)`; the callback returns
    /// the new limit or asks to stop.
    #[inline]
    pub fn traverse(&self, ray: &Ray, t_max: f32, leaf: impl FnMut(usize, usize, f32) -> Visit) {
        if self.root_bounds.is_empty() {
            return;
        }
        let inverse = Vec3A::from(safe_inverse(ray.direction));
        let origin = Vec3A::from(ray.origin);
        if self.root_bounds.hit_distance(origin, inverse, 0.0, t_max).is_none() {
            return;
        }
        match &self.nodes {
            Nodes::Four(nodes) => {
                let wide_origin = [origin.x, origin.y, origin.z].map(Vec4::splat);
                let wide_inverse = [inverse.x, inverse.y, inverse.z].map(Vec4::splat);
                let hit = |node: &WideNode<4>, limit: f32| node.hit(&wide_origin, &wide_inverse, limit);
                walk_sized(
                    nodes,
                    self.root,
                    self.stack_need,
                    t_max,
                    hit,
                    |entries| entries.to_array(),
                    leaf,
                );
            }
            #[cfg(target_arch = "x86_64")]
            // SAFETY: eight-wide nodes are only built when the CPU has AVX2 (`Layout::current`).
            Nodes::Eight(nodes) => unsafe {
                wide8::traverse(nodes, self.root, self.stack_need, origin, inverse, t_max, leaf)
            },
        }
    }
}

/// [`walk`] with the smallest of the stack sizes that holds `stack_need`
/// entries.
#[inline(always)]
fn walk_sized<const W: usize, E>(
    nodes: &[WideNode<W>],
    root: Child,
    stack_need: usize,
    t_max: f32,
    hit: impl Fn(&WideNode<W>, f32) -> (u32, E),
    lanes: impl Fn(E) -> [f32; W],
    leaf: impl FnMut(usize, usize, f32) -> Visit,
) {
    if stack_need <= SMALL_STACK {
        walk::<W, SMALL_STACK, E>(nodes, root, t_max, hit, lanes, leaf)
    } else if stack_need <= MEDIUM_STACK {
        walk::<W, MEDIUM_STACK, E>(nodes, root, t_max, hit, lanes, leaf)
    } else {
        walk::<W, STACK_SIZE, E>(nodes, root, t_max, hit, lanes, leaf)
    }
}

/// The single-ray traversal below a root the ray crosses, with a stack of
/// `N ≥ stack_need` entries: `hit(node, limit)` says which children the ray
/// crosses within `[0, limit]` and their entry distances, which `lanes`
/// turns into one float per child.
#[inline(always)]
fn walk<const W: usize, const N: usize, E>(
    nodes: &[WideNode<W>],
    root: Child,
    t_max: f32,
    hit: impl Fn(&WideNode<W>, f32) -> (u32, E),
    lanes: impl Fn(E) -> [f32; W],
    mut leaf: impl FnMut(usize, usize, f32) -> Visit,
) {
    let mut limit = t_max;
    // Entries (subtree, entry distance); all-zero, so clearing is one memset.
    let mut stack = [(Child { index: 0, count: 0 }, 0.0f32); N];
    let mut depth = 0;
    let mut next = Some(root);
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
        let node = &nodes[child.index as usize];
        let (mut crossed, entries) = hit(node, limit);
        if crossed == 0 {
            continue;
        }
        if crossed & (crossed - 1) == 0 {
            next = Some(node.child(crossed.trailing_zeros() as usize));
            continue;
        }
        // Push every crossed child, sorted so the nearest is on top, then take it.
        let entries = lanes(entries);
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

    /// Both widths this CPU runs (eight only with AVX2).
    fn layouts() -> Vec<Layout> {
        let mut layouts = vec![Layout::Four];
        if Layout::widest() == Layout::Eight {
            layouts.push(Layout::Eight);
        }
        layouts
    }

    /// [`Bvh::build`] with `layout`'s width, checking it got that width.
    fn build_as(layout: Layout, boxes: &[Aabb]) -> (Bvh, Vec<u32>) {
        let (bvh, order) = with_layout(layout, || Bvh::build(boxes));
        assert_eq!(bvh.layout(), layout);
        (bvh, order)
    }

    /// Checks the tree: every primitive in exactly one leaf, leaves small,
    /// every primitive inside its leaf's box, every child box inside its parent's.
    fn check(bvh: &Bvh, order: &[u32], boxes: &[Aabb]) {
        match &bvh.nodes {
            Nodes::Four(nodes) => check_nodes(bvh, nodes, order, boxes),
            #[cfg(target_arch = "x86_64")]
            Nodes::Eight(nodes) => check_nodes(bvh, nodes, order, boxes),
        }
    }

    /// [`check`] for `W`-wide `nodes`.
    fn check_nodes<const W: usize>(bvh: &Bvh, nodes: &[WideNode<W>], order: &[u32], boxes: &[Aabb]) {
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
                let node = nodes[child.index as usize];
                assert!((2..=W).contains(&node.lanes()));
                for lane in 0..node.lanes() {
                    let inner = node.child_bounds(lane);
                    assert!(child_bounds.contains(inner.min) && child_bounds.contains(inner.max));
                    stack.push((node.child(lane), inner, depth + 1));
                }
            }
        }
        assert!(seen.iter().all(|&s| s), "some primitive is in no leaf");
        // Each wide node on the deepest path may leave up to W − 1 entries.
        assert!(bvh.stack_need >= deepest && bvh.stack_need <= (W - 1) * deepest + 1);
        assert!(bvh.stack_need <= STACK_SIZE);
    }

    #[test]
    fn build_covers_every_primitive_once() {
        for layout in layouts() {
            for count in [1, 3, 4, 5, 17, 100, 1000] {
                let boxes = unit_boxes_along_x(count);
                let (bvh, order) = build_as(layout, &boxes);
                check(&bvh, &order, &boxes);
            }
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
        for layout in layouts() {
            let (bvh, order) = build_as(layout, &boxes);
            check(&bvh, &order, &boxes);
            let (again, order_again) = build_as(layout, &boxes);
            assert_eq!(order, order_again);
            assert_eq!(bvh.node_count(), again.node_count());
        }
    }

    #[test]
    fn identical_boxes_still_split_into_small_leaves() {
        let boxes = vec![Aabb::from_corners(Vec3::ZERO, Vec3::ONE); 1000];
        for layout in layouts() {
            let (bvh, order) = build_as(layout, &boxes);
            check(&bvh, &order, &boxes);
            // At least 250 leaves, and a wide node joins at most `width` subtrees.
            let width = layout.width();
            assert!(bvh.node_count() >= (1000 / MAX_LEAF_SIZE - 1) / (width - 1));
        }
        assert_eq!(std::mem::size_of::<WideNode<4>>(), 128);
        assert_eq!(std::mem::size_of::<WideNode<8>>(), 256);
    }

    #[test]
    fn renders_get_four_wide_nodes_and_eight_where_asked_and_the_cpu_has_avx2() {
        let boxes = unit_boxes_along_x(100);
        assert_eq!(Bvh::build(&boxes).0.layout(), Layout::Four);
        #[cfg(target_arch = "x86_64")]
        let widest = if std::arch::is_x86_feature_detected!("avx2") {
            Layout::Eight
        } else {
            Layout::Four
        };
        #[cfg(not(target_arch = "x86_64"))]
        let widest = Layout::Four;
        assert_eq!(Layout::widest(), widest);
        // Asking for eight lanes on one thread leaves other threads' choice alone.
        with_layout(Layout::Eight, || {
            assert_eq!(Bvh::build(&boxes).0.layout(), widest);
            let moved = boxes.clone();
            let other = std::thread::spawn(move || Bvh::build(&moved).0.layout());
            assert_eq!(other.join().ok(), Some(Layout::Four));
        });
        assert_eq!(
            Bvh::build(&boxes).0.layout(),
            Layout::Four,
            "the request ends with its closure"
        );
    }

    #[test]
    fn exponentially_spaced_boxes_keep_the_depth_bounded() {
        let boxes: Vec<Aabb> = (0..120)
            .map(|i| {
                let x = 1.3f32.powi(i);
                Aabb::from_corners(Vec3::splat(x), Vec3::splat(x * 1.01))
            })
            .collect();
        for layout in layouts() {
            let (bvh, order) = build_as(layout, &boxes);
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
    }

    #[test]
    fn traversal_visits_crossed_leaves_nearest_first_and_stops() {
        let boxes = unit_boxes_along_x(64);
        for layout in layouts() {
            let (bvh, order) = build_as(layout, &boxes);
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
}

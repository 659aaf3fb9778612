//! Bounding volume hierarchy over primitive boxes: built with binned SAH,
//! stored as a flat array of 64-byte nodes (one cache line holding both
//! children's boxes), traversed iteratively with a small stack, nearer child
//! first.
//!
//! The BVH knows nothing about shapes: it orders primitive indices and
//! calls back for each leaf's range; [`super::Accelerator`] does the rest.

use super::aabb::{safe_inverse, Aabb, ROUNDING_GUARD};
use super::Ray;
use glam::{Vec3, Vec3A, Vec4, Vec4Swizzles};

/// Largest number of primitives in a leaf.
pub const MAX_LEAF_SIZE: usize = 4;
/// Number of SAH bins per axis.
const BIN_COUNT: usize = 12;
/// Depth beyond which nodes are split at the median (halving the count), which
/// bounds the tree depth by `MEDIAN_DEPTH + log2(n)` and so the traversal stack.
const MEDIAN_DEPTH: usize = 40;
/// Traversal stack capacity: `MEDIAN_DEPTH + 32` covers any u32 primitive count.
const STACK_SIZE: usize = MEDIAN_DEPTH + 34;
/// Smaller stacks for shallower trees: the stack is cleared for every ray, and
/// clearing 74 entries cost a third of the traversal time of a 15-shape scene.
const SMALL_STACK: usize = 12;
/// See [`SMALL_STACK`]; enough for a million triangles.
const MEDIUM_STACK: usize = 40;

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

/// An interior node: the boxes of its two children side by side, one SIMD
/// vector per axis laid out `[min₀, min₁, max₀, max₁]`, so one cache line
/// and one pass of 4-wide instructions answer both slab tests.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
struct Node {
    x: Vec4,
    y: Vec4,
    z: Vec4,
    children: [Child; 2],
}

impl Node {
    /// The node whose children `children` have boxes `left` and `right`.
    fn new(left: Aabb, right: Aabb, children: [Child; 2]) -> Node {
        Node {
            x: Vec4::new(left.min.x, right.min.x, left.max.x, right.max.x),
            y: Vec4::new(left.min.y, right.min.y, left.max.y, right.max.y),
            z: Vec4::new(left.min.z, right.min.z, left.max.z, right.max.z),
            children,
        }
    }

    /// The same node with its interior children's indices moved by `shift`.
    fn shifted(self, shift: u32) -> Node {
        Node {
            children: self.children.map(|child| child.shifted(shift)),
            ..self
        }
    }

    /// The box of child `side` (0 or 1).
    #[cfg(test)]
    fn bounds(&self, side: usize) -> Aabb {
        Aabb {
            min: Vec3::new(self.x[side], self.y[side], self.z[side]),
            max: Vec3::new(self.x[side + 2], self.y[side + 2], self.z[side + 2]),
        }
    }

    /// Entry distances of the ray into both children's boxes within
    /// `[0, t_max]` (`None` for a miss). The same arithmetic as
    /// [`Aabb::hit_distance`] per child, so the answers are identical.
    #[inline(always)]
    fn hit_distances(&self, origin: &[Vec4; 3], inverse: &[Vec4; 3], t_max: f32) -> [Option<f32>; 2] {
        let tx = (self.x - origin[0]) * inverse[0];
        let ty = (self.y - origin[1]) * inverse[1];
        let tz = (self.z - origin[2]) * inverse[2];
        // Lanes 0 and 1 of min(t, swapped t) hold min(t_min_side, t_max_side) per child.
        let (sx, sy, sz) = (tx.zwxy(), ty.zwxy(), tz.zwxy());
        let near = tx.min(sx).max(ty.min(sy)).max(tz.min(sz)).max(Vec4::ZERO);
        let far = (tx.max(sx).min(ty.max(sy)).min(tz.max(sz)) * ROUNDING_GUARD).min(Vec4::splat(t_max));
        let crossed = near.cmple(far).bitmask();
        [
            (crossed & 1 != 0).then_some(near.x),
            (crossed & 2 != 0).then_some(near.y),
        ]
    }
}

/// A built hierarchy.
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    root: Child,
    root_bounds: Aabb,
    /// The most interior nodes on one root-to-leaf path: the deepest the
    /// traversal stack can get.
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
        let mut primitives: Vec<Primitive> = boxes
            .iter()
            .enumerate()
            .map(|(index, &bounds)| Primitive {
                bounds,
                index: index as u32,
            })
            .collect();
        let (nodes, root, root_bounds) = if primitives.is_empty() {
            (Vec::new(), Child { index: 0, count: 0 }, Aabb::EMPTY)
        } else {
            let range = RangeBounds::of(&primitives);
            build_parallel(&mut primitives, 0, 0, range)
        };
        let stack_need = interior_depth(&nodes, root);
        let bvh = Bvh {
            nodes,
            root,
            root_bounds,
            stack_need,
        };
        (bvh, primitives.iter().map(|primitive| primitive.index).collect())
    }

    /// Number of interior nodes (for tests and statistics).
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
        // All-zero entries, so clearing is one memset.
        let mut stack = [(Child { index: 0, count: 0 }, 0.0f32); N];
        let mut depth = 0;
        let mut next = Some(self.root);
        loop {
            // Find the next subtree to enter: the chosen child, else the stack.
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
            let [first, second] = node.hit_distances(&wide_origin, &wide_inverse, limit);
            next = match (first, second) {
                (Some(a), Some(b)) => {
                    let (near, far, far_entry) = if a <= b { (0, 1, b) } else { (1, 0, a) };
                    stack[depth] = (node.children[far], far_entry);
                    depth += 1;
                    Some(node.children[near])
                }
                (Some(_), None) => Some(node.children[0]),
                (None, Some(_)) => Some(node.children[1]),
                (None, None) => None,
            };
        }
    }
}

/// The most interior nodes on any path from `root` down to a leaf.
fn interior_depth(nodes: &[Node], root: Child) -> usize {
    let mut deepest = 0;
    let mut pending = vec![(root, 0)];
    while let Some((child, depth)) = pending.pop() {
        if child.is_leaf() {
            deepest = deepest.max(depth);
        } else if let Some(node) = nodes.get(child.index as usize) {
            pending.extend(node.children.iter().map(|&below| (below, depth + 1)));
        }
    }
    deepest
}

/// A primitive being sorted into leaves: its box and its index in the input.
/// The records themselves are partitioned, so the build reads memory in order.
#[derive(Clone, Copy)]
struct Primitive {
    bounds: Aabb,
    index: u32,
}

impl Primitive {
    /// Twice the centroid (the factor does not matter for binning and saves a multiply).
    #[inline]
    fn doubled_centroid(&self) -> Vec3 {
        self.bounds.min + self.bounds.max
    }
}

/// One SAH bin: the box of the primitives whose centroid falls in it, the
/// box of those (doubled) centroids, and their number.
#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    centroid_bounds: Aabb,
    count: u32,
}

impl Bin {
    const EMPTY: Bin = Bin {
        bounds: Aabb::EMPTY,
        centroid_bounds: Aabb::EMPTY,
        count: 0,
    };

    fn merged(self, other: Bin) -> Bin {
        Bin {
            bounds: self.bounds.union(other.bounds),
            centroid_bounds: self.centroid_bounds.union(other.centroid_bounds),
            count: self.count + other.count,
        }
    }
}

/// A [`Bin`] while it is being filled, in SIMD vectors.
#[derive(Clone, Copy)]
struct WideBin {
    min: Vec3A,
    max: Vec3A,
    centroid_min: Vec3A,
    centroid_max: Vec3A,
    count: u32,
}

impl WideBin {
    const EMPTY: WideBin = WideBin {
        min: Vec3A::splat(f32::INFINITY),
        max: Vec3A::splat(f32::NEG_INFINITY),
        centroid_min: Vec3A::splat(f32::INFINITY),
        centroid_max: Vec3A::splat(f32::NEG_INFINITY),
        count: 0,
    };

    fn narrow(self) -> Bin {
        Bin {
            bounds: Aabb {
                min: self.min.into(),
                max: self.max.into(),
            },
            centroid_bounds: Aabb {
                min: self.centroid_min.into(),
                max: self.centroid_max.into(),
            },
            count: self.count,
        }
    }
}

/// The boxes of a range of primitives, known before it is built.
#[derive(Clone, Copy)]
struct RangeBounds {
    /// Box of the primitives.
    bounds: Aabb,
    /// Box of their doubled centroids.
    centroid_bounds: Aabb,
}

impl RangeBounds {
    fn of(primitives: &[Primitive]) -> RangeBounds {
        let mut range = RangeBounds {
            bounds: Aabb::EMPTY,
            centroid_bounds: Aabb::EMPTY,
        };
        for primitive in primitives {
            range.bounds = range.bounds.union(primitive.bounds);
            range.centroid_bounds = range.centroid_bounds.grown(primitive.doubled_centroid());
        }
        range
    }
}

/// Ranges with at least this many primitives build their two halves in
/// parallel (the split itself stays sequential, so the tree is the same for
/// any number of threads).
const PARALLEL_THRESHOLD: usize = 32 * 1024;

/// Builds the subtree over `primitives` (whose boxes are `range`; leaf
/// indices are offset by `offset`, the slice's place in the whole order).
/// Returns its nodes (indices local to the returned `Vec`), the reference to
/// it and its box.
fn build_parallel(
    primitives: &mut [Primitive],
    offset: usize,
    depth: usize,
    range: RangeBounds,
) -> (Vec<Node>, Child, Aabb) {
    if primitives.len() < PARALLEL_THRESHOLD {
        let mut nodes = Vec::with_capacity(primitives.len() / 2 + 1);
        let (child, bounds) = build_sequential(&mut nodes, primitives, offset, depth, range);
        return (nodes, child, bounds);
    }
    let (middle, left_range, right_range) = split(primitives, depth, &range.centroid_bounds);
    let (left_primitives, right_primitives) = primitives.split_at_mut(middle);
    let ((left_nodes, left, left_bounds), (right_nodes, right, right_bounds)) = rayon::join(
        || build_parallel(left_primitives, offset, depth + 1, left_range),
        || build_parallel(right_primitives, offset + middle, depth + 1, right_range),
    );
    // Parent first, then the left subtree, then the right one (depth-first order).
    let left_shift = 1;
    let right_shift = 1 + left_nodes.len() as u32;
    let mut nodes = Vec::with_capacity(1 + left_nodes.len() + right_nodes.len());
    nodes.push(Node::new(
        left_bounds,
        right_bounds,
        [left.shifted(left_shift), right.shifted(right_shift)],
    ));
    nodes.extend(left_nodes.into_iter().map(|node| node.shifted(left_shift)));
    nodes.extend(right_nodes.into_iter().map(|node| node.shifted(right_shift)));
    (nodes, Child { index: 0, count: 0 }, range.bounds)
}

/// Builds the subtree over `primitives` (whose boxes are `range`) into
/// `nodes`, depth first; leaf indices are offset by `offset`. Returns the
/// reference to the subtree and its box.
fn build_sequential(
    nodes: &mut Vec<Node>,
    primitives: &mut [Primitive],
    offset: usize,
    depth: usize,
    range: RangeBounds,
) -> (Child, Aabb) {
    let leaf = Child {
        index: offset as u32,
        count: primitives.len() as u32,
    };
    if primitives.len() == 1 {
        return (leaf, range.bounds);
    }
    let (middle, left_range, right_range) = split(primitives, depth, &range.centroid_bounds);
    if primitives.len() <= MAX_LEAF_SIZE
        && !split_pays(&range, (middle, &left_range), (primitives.len() - middle, &right_range))
    {
        return (leaf, range.bounds);
    }
    let node_index = nodes.len();
    nodes.push(Node::new(Aabb::EMPTY, Aabb::EMPTY, [Child { index: 0, count: 0 }; 2]));
    let (left_primitives, right_primitives) = primitives.split_at_mut(middle);
    let (left, left_bounds) = build_sequential(nodes, left_primitives, offset, depth + 1, left_range);
    let (right, right_bounds) = build_sequential(nodes, right_primitives, offset + middle, depth + 1, right_range);
    nodes[node_index] = Node::new(left_bounds, right_bounds, [left, right]);
    let node = Child {
        index: node_index as u32,
        count: 0,
    };
    (node, range.bounds)
}

/// Cost of visiting a node relative to testing one primitive, in the surface
/// area heuristic that decides whether a small range becomes a leaf.
const TRAVERSAL_COST: f32 = 1.0;

/// True when splitting a small range into `left` and `right` (each a count
/// and its boxes) is expected to cost fewer primitive tests than one leaf:
/// `TRAVERSAL_COST·A + A_left·n_left + A_right·n_right < A·n`. Separate shapes
/// get their own boxes; overlapping ones share a leaf.
fn split_pays(whole: &RangeBounds, left: (usize, &RangeBounds), right: (usize, &RangeBounds)) -> bool {
    let area = whole.bounds.half_area();
    let split =
        TRAVERSAL_COST * area + left.1.bounds.half_area() * left.0 as f32 + right.1.bounds.half_area() * right.0 as f32;
    area > 0.0 && split < area * (left.0 + right.0) as f32
}

/// Reorders `primitives` into two non-empty halves and returns where the
/// second starts, with both halves' boxes: at the cheapest SAH bin boundary,
/// or at the median when binning cannot separate the centroids or the tree
/// is deep.
fn split(primitives: &mut [Primitive], depth: usize, centroid_bounds: &Aabb) -> (usize, RangeBounds, RangeBounds) {
    let axis = centroid_bounds.longest_axis();
    let low = centroid_bounds.min[axis];
    let extent = centroid_bounds.max[axis] - low;
    if extent > 0.0 && depth < MEDIAN_DEPTH {
        let scale = BIN_COUNT as f32 / extent;
        let bin_of =
            |primitive: &Primitive| (((primitive.doubled_centroid()[axis] - low) * scale) as usize).min(BIN_COUNT - 1);
        // Accumulate in SIMD registers (one min/max instruction per box), then convert.
        let mut wide = [WideBin::EMPTY; BIN_COUNT];
        for primitive in primitives.iter() {
            let (min, max) = (Vec3A::from(primitive.bounds.min), Vec3A::from(primitive.bounds.max));
            let centroid = min + max;
            let bin = &mut wide[bin_of(primitive)];
            bin.min = bin.min.min(min);
            bin.max = bin.max.max(max);
            bin.centroid_min = bin.centroid_min.min(centroid);
            bin.centroid_max = bin.centroid_max.max(centroid);
            bin.count += 1;
        }
        let bins = wide.map(WideBin::narrow);
        if let Some(boundary) = cheapest_boundary(&bins) {
            let count = partition(primitives, |primitive| bin_of(primitive) < boundary);
            let left = bins[..boundary].iter().fold(Bin::EMPTY, |a, &b| a.merged(b));
            let right = bins[boundary..].iter().fold(Bin::EMPTY, |a, &b| a.merged(b));
            if count > 0 && count < primitives.len() && count == left.count as usize {
                let as_range = |bin: Bin| RangeBounds {
                    bounds: bin.bounds,
                    centroid_bounds: bin.centroid_bounds,
                };
                return (count, as_range(left), as_range(right));
            }
        }
    }
    let half = primitives.len() / 2;
    primitives.select_nth_unstable_by(half, |a, b| {
        a.doubled_centroid()[axis].total_cmp(&b.doubled_centroid()[axis])
    });
    let (left, right) = primitives.split_at(half);
    (half, RangeBounds::of(left), RangeBounds::of(right))
}

/// The bin boundary (1..BIN_COUNT) minimizing `area_left·count_left +
/// area_right·count_right`, or `None` if every split leaves a side empty.
fn cheapest_boundary(bins: &[Bin; BIN_COUNT]) -> Option<usize> {
    let mut right_costs = [f32::INFINITY; BIN_COUNT];
    let mut right = Aabb::EMPTY;
    let mut right_count = 0u32;
    for boundary in (1..BIN_COUNT).rev() {
        right = right.union(bins[boundary].bounds);
        right_count += bins[boundary].count;
        if right_count > 0 {
            right_costs[boundary] = right.half_area() * right_count as f32;
        }
    }
    let mut left = Aabb::EMPTY;
    let mut left_count = 0u32;
    let mut best: Option<(usize, f32)> = None;
    for boundary in 1..BIN_COUNT {
        left = left.union(bins[boundary - 1].bounds);
        left_count += bins[boundary - 1].count;
        if left_count == 0 || !right_costs[boundary].is_finite() {
            continue;
        }
        let cost = left.half_area() * left_count as f32 + right_costs[boundary];
        if best.map_or(true, |(_, best_cost)| cost < best_cost) {
            best = Some((boundary, cost));
        }
    }
    best.map(|(boundary, _)| boundary)
}

/// Moves the items satisfying `goes_left` to the front; returns how many there are.
fn partition<T>(items: &mut [T], mut goes_left: impl FnMut(&T) -> bool) -> usize {
    let (mut front, mut back) = (0, items.len());
    loop {
        while front < back && goes_left(&items[front]) {
            front += 1;
        }
        while front < back && !goes_left(&items[back - 1]) {
            back -= 1;
        }
        if front >= back {
            return front;
        }
        items.swap(front, back - 1);
        front += 1;
        back -= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
                for side in 0..2 {
                    let inner = node.bounds(side);
                    assert!(child_bounds.contains(inner.min) && child_bounds.contains(inner.max));
                    stack.push((node.children[side], inner, depth + 1));
                }
            }
        }
        assert!(seen.iter().all(|&s| s), "some primitive is in no leaf");
        assert_eq!(bvh.stack_need, deepest, "stack need is the interior depth");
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
        assert!(bvh.node_count() >= 1000 / MAX_LEAF_SIZE - 1);
        assert_eq!(std::mem::size_of::<Node>(), 64);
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

//! The binary hierarchy the wide one is made from: binned SAH over the
//! primitives' boxes (12 bins on the longest centroid axis), median splits
//! beyond a depth limit, small ranges kept as leaves when the SAH says a split
//! does not pay, and large ranges built in parallel. The tree is the same for
//! any number of threads.

use super::{Child, MAX_LEAF_SIZE};
use crate::geometry::aabb::Aabb;
use glam::{Vec3, Vec3A};

/// Number of SAH bins per axis.
const BIN_COUNT: usize = 12;
/// Depth beyond which nodes are split at the median (halving the count), which
/// bounds the tree depth by `MEDIAN_DEPTH + log2(n)`.
pub(super) const MEDIAN_DEPTH: usize = 40;

/// An interior node of the binary tree: its two children and their boxes.
#[derive(Debug, Clone, Copy)]
pub(super) struct BinaryNode {
    /// Boxes of the left and right child.
    pub bounds: [Aabb; 2],
    /// The left and right child.
    pub children: [Child; 2],
}

impl BinaryNode {
    /// The same node with its interior children's indices moved by `shift`.
    fn shifted(self, shift: u32) -> BinaryNode {
        BinaryNode {
            children: self.children.map(|child| child.shifted(shift)),
            ..self
        }
    }
}

/// A built binary tree: its nodes (parent before children), the root, the
/// root's box, and the primitive order its leaves index into (entries are
/// indices into the input boxes).
pub(super) struct BinaryTree {
    pub nodes: BinaryNodes,
    pub root: Child,
    pub root_bounds: Aabb,
    pub order: Vec<u32>,
}

/// The nodes of a binary tree, numbered depth first (parent, left subtree,
/// right subtree), kept in the parts the threads built them in rather than
/// copied into one array: a 10-million-triangle tree is 300 MB.
pub(super) struct BinaryNodes {
    /// Each part's first node number, increasing.
    starts: Vec<u32>,
    /// The parts: nodes whose interior children are numbered from the
    /// part's start (`true`) or already numbered in the whole tree.
    parts: Vec<(bool, Vec<BinaryNode>)>,
    len: usize,
    /// The part of the last node asked for: the next one is most often in it.
    last_part: std::cell::Cell<usize>,
}

impl BinaryNodes {
    fn new() -> BinaryNodes {
        BinaryNodes {
            starts: Vec::new(),
            parts: Vec::new(),
            len: 0,
            last_part: std::cell::Cell::new(0),
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Node `index` (below [`BinaryNodes::len`]), its children numbered in the whole tree.
    pub fn get(&self, index: u32) -> BinaryNode {
        let holds =
            |part: usize| self.starts[part] <= index && self.starts.get(part + 1).map_or(true, |&next| index < next);
        let mut part = self.last_part.get();
        if !holds(part) {
            part = self.starts.partition_point(|&start| start <= index) - 1;
            self.last_part.set(part);
        }
        let start = self.starts[part];
        let (local, nodes) = &self.parts[part];
        let node = nodes[(index - start) as usize];
        if *local {
            node.shifted(start)
        } else {
            node
        }
    }

    /// Appends `nodes` (numbered from the part's start when `local`); returns the part's start.
    fn push_part(&mut self, local: bool, nodes: Vec<BinaryNode>) -> u32 {
        let start = self.len as u32;
        self.len += nodes.len();
        if !nodes.is_empty() {
            self.starts.push(start);
            self.parts.push((local, nodes));
        }
        start
    }
}

/// Builds the binary tree over `count` primitives, `box_of(k)` being the box
/// of primitive `k` (asked once each).
pub(super) fn build_binary(count: usize, box_of: impl Fn(usize) -> Aabb) -> BinaryTree {
    let mut primitives: Vec<Primitive> = (0..count)
        .map(|index| Primitive {
            bounds: box_of(index),
            index: index as u32,
        })
        .collect();
    let mut nodes = BinaryNodes::new();
    let (root, root_bounds) = if primitives.is_empty() {
        (Child { index: 0, count: 0 }, Aabb::EMPTY)
    } else {
        let range = RangeBounds::of(&primitives);
        let root = build_parallel(&mut primitives, 0, 0, range).number_into(&mut nodes);
        (root, range.bounds)
    };
    BinaryTree {
        nodes,
        root,
        root_bounds,
        order: primitives.iter().map(|primitive| primitive.index).collect(),
    }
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
pub(super) const PARALLEL_THRESHOLD: usize = 32 * 1024;

/// A subtree built by [`build_parallel`]: the top levels, split on several
/// threads, as a small tree of their own over the subtrees below them, each
/// built on one thread into its own nodes. [`Subtree::number_into`] numbers
/// them all as one thread would have.
enum Subtree {
    /// Built on one thread: its nodes (depth first, numbered from 0) and its root.
    Built { nodes: Vec<BinaryNode>, root: Child },
    /// A node split on several threads: its children's boxes and the children.
    Joined {
        bounds: [Aabb; 2],
        children: Box<[Subtree; 2]>,
    },
}

impl Subtree {
    /// Adds the subtree's nodes to `nodes` depth first (parent, left
    /// subtree, right subtree: the order one thread builds them in) and
    /// returns the reference to its root there.
    fn number_into(self, nodes: &mut BinaryNodes) -> Child {
        match self {
            Subtree::Built { nodes: own, root } => root.shifted(nodes.push_part(true, own)),
            Subtree::Joined { bounds, children } => {
                let unknown = [Child { index: 0, count: 0 }; 2];
                let part = nodes.parts.len();
                let own = nodes.push_part(
                    false,
                    vec![BinaryNode {
                        bounds,
                        children: unknown,
                    }],
                );
                let [left, right] = *children;
                let children = [left.number_into(nodes), right.number_into(nodes)];
                nodes.parts[part].1[0].children = children;
                Child { index: own, count: 0 }
            }
        }
    }
}

/// Builds the subtree over `primitives` (whose boxes are `range`; leaf
/// indices are offset by `offset`, the slice's place in the whole order).
fn build_parallel(primitives: &mut [Primitive], offset: usize, depth: usize, range: RangeBounds) -> Subtree {
    if primitives.len() < PARALLEL_THRESHOLD {
        let mut nodes = Vec::with_capacity(primitives.len() / 2 + 1);
        let (root, _) = build_sequential(&mut nodes, primitives, offset, depth, range);
        return Subtree::Built { nodes, root };
    }
    let (middle, left_range, right_range) = split(primitives, depth, &range.centroid_bounds);
    let (left_primitives, right_primitives) = primitives.split_at_mut(middle);
    let (left, right) = crate::threads::join(
        || build_parallel(left_primitives, offset, depth + 1, left_range),
        || build_parallel(right_primitives, offset + middle, depth + 1, right_range),
    );
    Subtree::Joined {
        bounds: [left_range.bounds, right_range.bounds],
        children: Box::new([left, right]),
    }
}

/// Builds the subtree over `primitives` (whose boxes are `range`) into
/// `nodes`, depth first; leaf indices are offset by `offset`. Returns the
/// reference to the subtree and its box.
fn build_sequential(
    nodes: &mut Vec<BinaryNode>,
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
    let halves = if primitives.len() <= MAX_LEAF_SIZE {
        small_split(primitives, &range)
    } else {
        Some(split(primitives, depth, &range.centroid_bounds))
    };
    let Some((middle, left_range, right_range)) = halves else {
        return (leaf, range.bounds);
    };
    let node_index = nodes.len();
    nodes.push(BinaryNode {
        bounds: [Aabb::EMPTY; 2],
        children: [Child { index: 0, count: 0 }; 2],
    });
    let (left_primitives, right_primitives) = primitives.split_at_mut(middle);
    let (left, left_bounds) = build_sequential(nodes, left_primitives, offset, depth + 1, left_range);
    let (right, right_bounds) = build_sequential(nodes, right_primitives, offset + middle, depth + 1, right_range);
    nodes[node_index] = BinaryNode {
        bounds: [left_bounds, right_bounds],
        children: [left, right],
    };
    let node = Child {
        index: node_index as u32,
        count: 0,
    };
    (node, range.bounds)
}

/// Cost of visiting a node relative to testing one primitive, in the surface
/// area heuristic that decides whether a small range becomes a leaf.
const TRAVERSAL_COST: f32 = 1.0;

/// The best split of a range small enough to be a leaf, if the surface area
/// heuristic says it pays: `TRAVERSAL_COST·A + A_left·n_left +
/// A_right·n_right < A·n`, trying every boundary along the longest centroid
/// axis. Separate shapes get their own boxes; overlapping ones share a leaf.
fn small_split(primitives: &mut [Primitive], whole: &RangeBounds) -> Option<(usize, RangeBounds, RangeBounds)> {
    let axis = whole.centroid_bounds.longest_axis();
    primitives.sort_unstable_by(|a, b| a.doubled_centroid()[axis].total_cmp(&b.doubled_centroid()[axis]));
    let area = whole.bounds.half_area();
    let leaf_cost = area * primitives.len() as f32;
    let mut best: Option<(f32, usize, RangeBounds, RangeBounds)> = None;
    for middle in 1..primitives.len() {
        let (left, right) = primitives.split_at(middle);
        let (left, right) = (RangeBounds::of(left), RangeBounds::of(right));
        let cost = TRAVERSAL_COST * area
            + left.bounds.half_area() * middle as f32
            + right.bounds.half_area() * (primitives.len() - middle) as f32;
        if cost < leaf_cost && best.as_ref().map_or(true, |(best_cost, ..)| cost < *best_cost) {
            best = Some((cost, middle, left, right));
        }
    }
    best.map(|(_, middle, left, right)| (middle, left, right))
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

    /// Nodes in the subtree at `child`, checking that it is numbered depth
    /// first from `child.index` (parent, left subtree, right subtree).
    fn depth_first_size(nodes: &BinaryNodes, child: Child) -> u32 {
        if child.is_leaf() {
            return 0;
        }
        let node = nodes.get(child.index);
        let mut size = 1;
        for next in node.children {
            if !next.is_leaf() {
                assert_eq!(
                    next.index,
                    child.index + size,
                    "a child numbered out of depth-first order"
                );
            }
            size += depth_first_size(nodes, next);
        }
        size
    }

    #[test]
    fn a_tree_built_in_parallel_parts_is_numbered_as_one_thread_numbers_it() {
        let count = 5 * PARALLEL_THRESHOLD + 3;
        let tree = build_binary(count, |i| {
            let x = ((i * 7919) % count) as f32;
            let y = ((i * 104_729) % 1000) as f32;
            Aabb::from_corners(Vec3::new(x, y, 0.0), Vec3::new(x + 1.5, y + 0.5, 1.0))
        });
        assert!(tree.nodes.parts.len() > 4, "the build was split into parts");
        assert_eq!(tree.root.index, 0);
        assert_eq!(depth_first_size(&tree.nodes, tree.root) as usize, tree.nodes.len());
    }
}

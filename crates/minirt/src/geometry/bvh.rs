//! Bounding volume hierarchy over primitive boxes: built with binned SAH,
//! stored as a flat array of 32-byte nodes, traversed iteratively with a
//! small stack, nearer child first.
//!
//! The BVH knows nothing about shapes: it orders primitive indices and
//! calls back for each leaf's range; [`super::Accelerator`] does the rest.

use super::aabb::{safe_inverse, Aabb};
use super::Ray;
use glam::Vec3;

/// Largest number of primitives in a leaf.
pub const MAX_LEAF_SIZE: usize = 4;
/// Number of SAH bins per axis.
const BIN_COUNT: usize = 12;
/// Depth beyond which nodes are split at the median (halving the count), which
/// bounds the tree depth by `MEDIAN_DEPTH + log2(n)` and so the traversal stack.
const MEDIAN_DEPTH: usize = 40;
/// Traversal stack capacity: `MEDIAN_DEPTH + 32` covers any u32 primitive count.
const STACK_SIZE: usize = MEDIAN_DEPTH + 34;

/// One node: a box, and either two children (`count == 0`; the left child
/// follows the node, `index` is the right child) or a leaf of `count`
/// primitives starting at `index` in the primitive order.
#[derive(Debug, Clone, Copy)]
struct Node {
    min: Vec3,
    index: u32,
    max: Vec3,
    count: u32,
}

impl Node {
    #[inline]
    fn bounds(&self) -> Aabb {
        Aabb {
            min: self.min,
            max: self.max,
        }
    }
}

/// A built hierarchy.
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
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
        let mut builder = Builder {
            boxes,
            centroids: boxes.iter().map(Aabb::center).collect(),
            order: (0..boxes.len() as u32).collect(),
            nodes: Vec::with_capacity(boxes.len() / 2 + 1),
        };
        if !boxes.is_empty() {
            builder.build_node(0, boxes.len(), 0);
        }
        let Builder { order, mut nodes, .. } = builder;
        nodes.shrink_to_fit();
        (Bvh { nodes }, order)
    }

    /// Number of nodes (for tests and statistics).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Visits, nearer first, every leaf whose box `ray` crosses within
    /// `(0, t_max]`, calling `leaf(first, count, t_max)`; the callback returns
    /// the new limit or asks to stop.
    #[inline]
    pub fn traverse(&self, ray: &Ray, t_max: f32, mut leaf: impl FnMut(usize, usize, f32) -> Visit) {
        let Some(root) = self.nodes.first() else {
            return;
        };
        let inverse = safe_inverse(ray.direction);
        let origin = ray.origin;
        let mut limit = t_max;
        if root.bounds().hit_distance(origin, inverse, 0.0, limit).is_none() {
            return;
        }
        let mut stack = [(0u32, 0.0f32); STACK_SIZE];
        let mut depth = 0;
        let mut current = 0usize;
        loop {
            let node = &self.nodes[current];
            if node.count > 0 {
                match leaf(node.index as usize, node.count as usize, limit) {
                    Visit::Continue(new_limit) => limit = new_limit,
                    Visit::Stop => return,
                }
            } else {
                let left = current + 1;
                let right = node.index as usize;
                let left_entry = self.nodes[left].bounds().hit_distance(origin, inverse, 0.0, limit);
                let right_entry = self.nodes[right].bounds().hit_distance(origin, inverse, 0.0, limit);
                match (left_entry, right_entry) {
                    (Some(l), Some(r)) => {
                        let (near, far, far_entry) = if l <= r { (left, right, r) } else { (right, left, l) };
                        stack[depth] = (far as u32, far_entry);
                        depth += 1;
                        current = near;
                        continue;
                    }
                    (Some(_), None) => {
                        current = left;
                        continue;
                    }
                    (None, Some(_)) => {
                        current = right;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop the next node still in reach.
            loop {
                if depth == 0 {
                    return;
                }
                depth -= 1;
                let (node, entry) = stack[depth];
                if entry <= limit {
                    current = node as usize;
                    break;
                }
            }
        }
    }
}

/// Build state: the primitives' boxes and centroids, the order being sorted
/// into leaves, and the nodes so far.
struct Builder<'a> {
    boxes: &'a [Aabb],
    centroids: Vec<Vec3>,
    order: Vec<u32>,
    nodes: Vec<Node>,
}

/// One SAH bin: the box of the primitives whose centroid falls in it and their number.
#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    count: u32,
}

impl Builder<'_> {
    /// Builds the subtree over `order[start..end]`, returning its node index.
    fn build_node(&mut self, start: usize, end: usize, depth: usize) -> u32 {
        let node_index = self.nodes.len();
        let mut bounds = Aabb::EMPTY;
        let mut centroid_bounds = Aabb::EMPTY;
        for &primitive in &self.order[start..end] {
            bounds = bounds.union(self.boxes[primitive as usize]);
            centroid_bounds = centroid_bounds.grown(self.centroids[primitive as usize]);
        }
        self.nodes.push(Node {
            min: bounds.min,
            index: start as u32,
            max: bounds.max,
            count: (end - start) as u32,
        });
        if end - start <= MAX_LEAF_SIZE {
            return node_index as u32;
        }
        let middle = self.split(start, end, depth, &centroid_bounds);
        self.build_node(start, middle, depth + 1);
        let right = self.build_node(middle, end, depth + 1);
        let node = &mut self.nodes[node_index];
        node.index = right;
        node.count = 0;
        node_index as u32
    }

    /// Reorders `order[start..end]` into two non-empty halves and returns
    /// where the second starts: at the cheapest SAH bin boundary, or at the
    /// median when binning cannot separate the centroids or the tree is deep.
    fn split(&mut self, start: usize, end: usize, depth: usize, centroid_bounds: &Aabb) -> usize {
        let axis = centroid_bounds.longest_axis();
        let low = centroid_bounds.min[axis];
        let extent = centroid_bounds.max[axis] - low;
        if extent > 0.0 && depth < MEDIAN_DEPTH {
            let scale = BIN_COUNT as f32 / extent;
            let bin_of = |centroid: Vec3| (((centroid[axis] - low) * scale) as usize).min(BIN_COUNT - 1);
            let mut bins = [Bin {
                bounds: Aabb::EMPTY,
                count: 0,
            }; BIN_COUNT];
            for &primitive in &self.order[start..end] {
                let bin = &mut bins[bin_of(self.centroids[primitive as usize])];
                bin.bounds = bin.bounds.union(self.boxes[primitive as usize]);
                bin.count += 1;
            }
            if let Some(boundary) = cheapest_boundary(&bins) {
                let centroids = &self.centroids;
                let middle = start
                    + partition(&mut self.order[start..end], |p| {
                        bin_of(centroids[p as usize]) < boundary
                    });
                if middle > start && middle < end {
                    return middle;
                }
            }
        }
        let middle = start + (end - start) / 2;
        let centroids = &self.centroids;
        self.order[start..end].select_nth_unstable_by(middle - start, |&a, &b| {
            centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis])
        });
        middle
    }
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
fn partition(items: &mut [u32], mut goes_left: impl FnMut(u32) -> bool) -> usize {
    let mut boundary = 0;
    for index in 0..items.len() {
        if goes_left(items[index]) {
            items.swap(boundary, index);
            boundary += 1;
        }
    }
    boundary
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
    /// every child box inside its parent's box.
    fn check(bvh: &Bvh, order: &[u32], boxes: &[Aabb]) {
        let mut seen = vec![false; boxes.len()];
        let mut stack = vec![(0usize, bvh.nodes[0].bounds())];
        while let Some((index, parent)) = stack.pop() {
            let node = bvh.nodes[index];
            assert!(parent.contains(node.min) && parent.contains(node.max));
            if node.count > 0 {
                assert!(node.count as usize <= MAX_LEAF_SIZE);
                for &primitive in &order[node.index as usize..(node.index + node.count) as usize] {
                    assert!(!seen[primitive as usize], "primitive {primitive} twice");
                    seen[primitive as usize] = true;
                    let b = boxes[primitive as usize];
                    assert!(node.bounds().contains(b.min) && node.bounds().contains(b.max));
                }
            } else {
                stack.push((index + 1, node.bounds()));
                stack.push((node.index as usize, node.bounds()));
            }
        }
        assert!(seen.iter().all(|&s| s), "some primitive is in no leaf");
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
    fn identical_boxes_still_split_into_small_leaves() {
        let boxes = vec![Aabb::from_corners(Vec3::ZERO, Vec3::ONE); 1000];
        let (bvh, order) = Bvh::build(&boxes);
        check(&bvh, &order, &boxes);
        assert!(bvh.node_count() >= 2 * (1000 / MAX_LEAF_SIZE) - 1);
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

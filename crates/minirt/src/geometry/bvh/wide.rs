//! The wide nodes the traversal walks: each binary node is merged with its
//! children (the largest-area one first) until it has `W` (four, or eight
//! where the CPU has AVX2, see [`super::layout`]), and the children's boxes
//! are stored lane by lane, one `W`-float row per bound and axis, so one pass
//! of `W`-wide instructions tests them all (and a packet reads one child's
//! bounds as plain floats). A four-wide tree is half as deep as the binary
//! one, an eight-wide one a third, and a ray visits fewer, fuller nodes.
//!
//! The four-wide box test is here (SSE, or wasm's `simd128`, through glam);
//! the eight-wide one is in [`super::wide8`].

use super::build::BinaryNodes;
use super::{Child, MAX_LEAF_SIZE};
use crate::geometry::aabb::{Aabb, ROUNDING_GUARD};
use glam::Vec4;

/// The most children a wide node of either width has.
pub(super) const MAX_WIDTH: usize = 8;

/// An interior node with two to `W` children: their boxes lane by lane
/// (`bounds` = min x, y, z then max x, y, z), the children themselves (index
/// and leaf count per lane), and how many lanes are in use. 128 bytes (two
/// cache lines) for `W = 4`, 256 for `W = 8`; each row of an eight-wide
/// node is 32 bytes, aligned for AVX loads.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
pub(super) struct WideNode<const W: usize> {
    pub(super) bounds: [[f32; W]; 6],
    index: [u32; W],
    count: [u8; W],
    lanes: u8,
}

impl<const W: usize> WideNode<W> {
    /// The node over `slots` (two to `W` children with their boxes).
    fn new(slots: &[(Child, Aabb)]) -> WideNode<W> {
        let lane = |pick: fn(&Aabb) -> f32| {
            let mut values = [0.0f32; W];
            for (value, (_, bounds)) in values.iter_mut().zip(slots) {
                *value = pick(bounds);
            }
            values
        };
        let mut index = [0; W];
        let mut count = [0; W];
        for (lane, (child, _)) in slots.iter().enumerate() {
            index[lane] = child.index;
            debug_assert!(child.count as usize <= MAX_LEAF_SIZE);
            count[lane] = child.count as u8;
        }
        WideNode {
            bounds: [
                lane(|b| b.min.x),
                lane(|b| b.min.y),
                lane(|b| b.min.z),
                lane(|b| b.max.x),
                lane(|b| b.max.y),
                lane(|b| b.max.z),
            ],
            index,
            count,
            lanes: slots.len() as u8,
        }
    }

    /// Number of children (2 to `W`).
    #[inline]
    pub fn lanes(&self) -> usize {
        self.lanes as usize
    }

    /// Child `lane` (below [`WideNode::lanes`]).
    #[inline]
    pub fn child(&self, lane: usize) -> Child {
        Child {
            index: self.index[lane],
            count: self.count[lane] as u32,
        }
    }

    /// The most traversal-stack entries the subtree below this node can
    /// hold at once, given the `nodes` it indexes into: visiting a node pushes
    /// each crossed child and pops the nearest, so an ancestor leaves at most
    /// `lanes − 1` entries behind.
    pub fn stack_need(&self, nodes: &[WideNode<W>]) -> usize {
        let below = (0..self.lanes as usize)
            .map(|lane| self.child(lane))
            .filter(|child| !child.is_leaf())
            .filter_map(|child| nodes.get(child.index as usize))
            .map(|node| node.stack_need(nodes))
            .max()
            .unwrap_or(0);
        (self.lanes as usize).max(self.lanes as usize - 1 + below)
    }

    /// One bound of child `lane`: `plane` 0, 1, 2 are its min x, y, z and
    /// 3, 4, 5 its max x, y, z.
    #[inline(always)]
    pub fn bound(&self, plane: usize, lane: usize) -> f32 {
        self.bounds[plane][lane]
    }

    /// The box of child `lane`.
    #[inline]
    pub fn child_bounds(&self, lane: usize) -> Aabb {
        let [min_x, min_y, min_z, max_x, max_y, max_z] = &self.bounds;
        Aabb {
            min: glam::Vec3::new(min_x[lane], min_y[lane], min_z[lane]),
            max: glam::Vec3::new(max_x[lane], max_y[lane], max_z[lane]),
        }
    }

    /// The mask of lanes in use (bit `i` for child `i`).
    #[inline(always)]
    pub fn in_use(&self) -> u32 {
        (1u32 << self.lanes as u32) - 1
    }
}

impl WideNode<4> {
    /// Which children's boxes the ray crosses within `[0, t_max]` (bit `i`
    /// for child `i`) and their entry distances. Per lane, the same
    /// arithmetic as [`Aabb::hit_distance`], so the answers are identical.
    #[inline(always)]
    pub fn hit(&self, origin: &[Vec4; 3], inverse: &[Vec4; 3], t_max: f32) -> (u32, Vec4) {
        let [min_x, min_y, min_z, max_x, max_y, max_z] = self.bounds.map(Vec4::from_array);
        let (near_x, far_x) = ((min_x - origin[0]) * inverse[0], (max_x - origin[0]) * inverse[0]);
        let (near_y, far_y) = ((min_y - origin[1]) * inverse[1], (max_y - origin[1]) * inverse[1]);
        let (near_z, far_z) = ((min_z - origin[2]) * inverse[2], (max_z - origin[2]) * inverse[2]);
        let near = near_x
            .min(far_x)
            .max(near_y.min(far_y))
            .max(near_z.min(far_z))
            .max(Vec4::ZERO);
        let far =
            (near_x.max(far_x).min(near_y.max(far_y)).min(near_z.max(far_z)) * ROUNDING_GUARD).min(Vec4::splat(t_max));
        (near.cmple(far).bitmask() & self.in_use(), near)
    }
}

/// The `W`-wide tree over a binary one: its nodes (parent before children)
/// and the new root (a leaf root stays a leaf).
pub(super) fn widen<const W: usize>(binary: &BinaryNodes, root: Child) -> (Vec<WideNode<W>>, Child) {
    let mut nodes = Vec::with_capacity(binary.len() / (W - 1) + 1);
    if root.is_leaf() || binary.len() == 0 {
        return (nodes, root);
    }
    let index = widen_node(binary, root.index, &mut nodes);
    (nodes, Child { index, count: 0 })
}

/// Appends the wide node made from binary node `index` and its subtrees to
/// `nodes`; returns its index there.
fn widen_node<const W: usize>(binary: &BinaryNodes, index: u32, nodes: &mut Vec<WideNode<W>>) -> u32 {
    let node = binary.get(index);
    let mut slots = [(Child { index: 0, count: 0 }, Aabb::EMPTY); W];
    slots[0] = (node.children[0], node.bounds[0]);
    slots[1] = (node.children[1], node.bounds[1]);
    let mut used = 2;
    // Open the interior child with the largest box until the node is full.
    while used < W {
        let widest = slots[..used]
            .iter()
            .enumerate()
            .filter(|(_, (child, _))| !child.is_leaf())
            .max_by(|(_, (_, a)), (_, (_, b))| a.half_area().total_cmp(&b.half_area()))
            .map(|(position, _)| position);
        let Some(position) = widest else {
            break;
        };
        let opened = binary.get(slots[position].0.index);
        slots[position] = (opened.children[0], opened.bounds[0]);
        slots[used] = (opened.children[1], opened.bounds[1]);
        used += 1;
    }
    let own = nodes.len();
    nodes.push(WideNode::new(&slots[..used]));
    // Interior children still point into `binary`; give them their wide indices.
    for (lane, (child, _)) in slots[..used].iter().enumerate() {
        if !child.is_leaf() {
            nodes[own].index[lane] = widen_node(binary, child.index, nodes);
        }
    }
    own as u32
}

//! The eight-wide box test with AVX2 (x86-64 only) and the single-ray
//! traversal compiled around it. Only called on CPUs that have AVX2: a BVH
//! gets eight-wide nodes only when `is_x86_feature_detected!("avx2")` says
//! so ([`super::layout`]).
//!
//! Per lane the instructions are those of the four-wide test
//! (`WideNode::<4>::hit`, glam's SSE): subtract, multiply (no fused
//! multiply-add), the same `min`/`max` with the same operand order (which
//! decides what a NaN or a signed zero gives), the ordered `≤`; so each
//! child's answer is bit for bit the four-wide one, and
//! [`Aabb::hit_distance`](crate::geometry::Aabb::hit_distance)'s.

use super::wide::WideNode;
use super::{walk_sized, Child, Visit};
use crate::geometry::aabb::ROUNDING_GUARD;
use glam::Vec3A;
use std::arch::x86_64::{
    __m256, _mm256_cmp_ps, _mm256_load_ps, _mm256_max_ps, _mm256_min_ps, _mm256_movemask_ps, _mm256_mul_ps,
    _mm256_set1_ps, _mm256_setzero_ps, _mm256_storeu_ps, _mm256_sub_ps, _CMP_LE_OS,
};

impl WideNode<8> {
    /// Which children's boxes the ray (origin and safe inverse direction,
    /// each axis splat over eight lanes) crosses within `[0, t_max]` (bit
    /// `i` for child `i`) and their entry distances.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[target_feature(enable = "avx2")]
    #[inline]
    unsafe fn hit_avx2(&self, origin: &[__m256; 3], inverse: &[__m256; 3], t_max: f32) -> (u32, __m256) {
        // SAFETY: each row is 8 floats at a 32-byte aligned address (the node
        // is 64-byte aligned, the rows 32 bytes each); AVX2 is enabled here.
        unsafe {
            let row = |plane: usize| _mm256_load_ps(self.bounds[plane].as_ptr());
            let slab = |axis: usize| {
                let near = _mm256_mul_ps(_mm256_sub_ps(row(axis), origin[axis]), inverse[axis]);
                let far = _mm256_mul_ps(_mm256_sub_ps(row(axis + 3), origin[axis]), inverse[axis]);
                (near, far)
            };
            let (near_x, far_x) = slab(0);
            let (near_y, far_y) = slab(1);
            let (near_z, far_z) = slab(2);
            let near = _mm256_max_ps(
                _mm256_max_ps(
                    _mm256_max_ps(_mm256_min_ps(near_x, far_x), _mm256_min_ps(near_y, far_y)),
                    _mm256_min_ps(near_z, far_z),
                ),
                _mm256_setzero_ps(),
            );
            let exit = _mm256_min_ps(
                _mm256_min_ps(_mm256_max_ps(near_x, far_x), _mm256_max_ps(near_y, far_y)),
                _mm256_max_ps(near_z, far_z),
            );
            let far = _mm256_min_ps(
                _mm256_mul_ps(exit, _mm256_set1_ps(ROUNDING_GUARD)),
                _mm256_set1_ps(t_max),
            );
            let crossed = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LE_OS>(near, far)) as u32;
            (crossed & self.in_use(), near)
        }
    }
}

/// The eight entry distances of [`WideNode::<8>::hit_avx2`] as floats.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn lanes(entries: __m256) -> [f32; 8] {
    let mut lanes = [0.0f32; 8];
    // SAFETY: `lanes` has room for 8 floats; the store is unaligned.
    unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), entries) };
    lanes
}

/// [`super::Bvh::traverse`] over eight-wide nodes, below a root the ray
/// crosses: the same leaves for the same limits, nearer first.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
#[inline]
pub(super) unsafe fn traverse(
    nodes: &[WideNode<8>],
    root: Child,
    stack_need: usize,
    origin: Vec3A,
    inverse: Vec3A,
    t_max: f32,
    leaf: impl FnMut(usize, usize, f32) -> Visit,
) {
    // SAFETY: AVX2 is enabled in this function (the caller checked the CPU).
    unsafe {
        let splat = |value: f32| _mm256_set1_ps(value);
        let wide_origin = [origin.x, origin.y, origin.z].map(splat);
        let wide_inverse = [inverse.x, inverse.y, inverse.z].map(splat);
        let hit = |node: &WideNode<8>, limit: f32| node.hit_avx2(&wide_origin, &wide_inverse, limit);
        walk_sized(nodes, root, stack_need, t_max, hit, |entries| lanes(entries), leaf);
    }
}

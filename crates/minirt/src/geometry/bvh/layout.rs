//! Which node width a BVH is built with: four-wide nodes (SSE, or wasm's
//! `simd128`), or eight-wide nodes tested with AVX2 where the CPU has it
//! (`is_x86_feature_detected!`, which caches its answer for the process).
//! Both give every ray the same answer, bit for bit; only the speed differs.
//!
//! Renders use four-wide nodes: measured on the project's benchmarks
//! (`docs/benchmarks.md`, 2026-12-22), eight-wide ones made single rays on
//! a 1M-triangle mesh 9–15 % faster but the four-ray packets that classic
//! mode casts 7 % slower, and whole classic renders 4–9 % slower with up to
//! a quarter more node memory. The eight-wide layout stays, tested, for the
//! work that would make it win (two children per AVX instruction in the
//! packet traversal): tests and benchmarks ask for it with [`with_layout`],
//! which applies to the BVHs built on the calling thread inside it; the
//! library reads no environment variable.

use std::cell::Cell;

/// A node width.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Four children per node, one 4-float row per bound and axis.
    Four,
    /// Eight children per node, tested with AVX2 (x86-64 only).
    Eight,
}

thread_local! {
    /// The width [`with_layout`] asked for on this thread, if any.
    static REQUESTED: Cell<Option<Layout>> = const { Cell::new(None) };
}

impl Layout {
    /// The widest layout this CPU runs: eight-wide with AVX2, else four-wide.
    pub fn widest() -> Layout {
        if eight_wide_supported() {
            Layout::Eight
        } else {
            Layout::Four
        }
    }

    /// The width the next BVH built on this thread gets: four-wide, unless
    /// [`with_layout`] asked for eight and this CPU runs it.
    pub(super) fn current() -> Layout {
        match REQUESTED.with(Cell::get) {
            Some(Layout::Eight) => Layout::widest(),
            _ => Layout::Four,
        }
    }

    /// Children per node.
    pub fn width(self) -> usize {
        match self {
            Layout::Four => 4,
            Layout::Eight => 8,
        }
    }
}

/// Whether this CPU runs the eight-wide traversal (AVX2).
#[cfg(target_arch = "x86_64")]
fn eight_wide_supported() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

/// Whether this CPU runs the eight-wide traversal: never outside x86-64.
#[cfg(not(target_arch = "x86_64"))]
fn eight_wide_supported() -> bool {
    false
}

/// Runs `build` with every BVH it builds on this thread laid out as
/// `layout` (when the CPU runs it; [`Layout::Eight`] falls back to four
/// lanes without AVX2), then restores the previous choice. For tests that
/// compare the widths.
#[doc(hidden)]
pub fn with_layout<R>(layout: Layout, build: impl FnOnce() -> R) -> R {
    let previous = REQUESTED.with(|requested| requested.replace(Some(layout)));
    /// Restores the previous request, even if `build` panics.
    struct Restore(Option<Layout>);
    impl Drop for Restore {
        fn drop(&mut self) {
            REQUESTED.with(|requested| requested.set(self.0));
        }
    }
    let _restore = Restore(previous);
    build()
}

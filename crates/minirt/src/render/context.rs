//! [`TraceContext`]: the state one render thread carries down the call
//! chain — its ray statistics and the last-occluder hints of its shadow
//! rays. Passed explicitly (never a thread-local), so every scheduler (tiles
//! over rayon, the viewer's passes, a browser worker, a cluster task) owns
//! its state and none of it can change a pixel.

use crate::geometry::NO_HINT;
use crate::render::stats::RenderStats;

/// Lights that get a last-occluder hint (further lights go without).
pub const HINTED_LIGHTS: usize = 16;

/// Per-thread render state.
#[derive(Debug, Clone)]
pub struct TraceContext {
    /// Rays cast so far through this context.
    pub stats: RenderStats,
    /// Per light: the shape that last blocked a shadow ray towards it.
    /// Neighbouring pixels are mostly shadowed by the same shape, so it is
    /// tried first; the answer never depends on it, only the speed.
    last_occluders: [u32; HINTED_LIGHTS],
}

impl Default for TraceContext {
    fn default() -> Self {
        TraceContext::new()
    }
}

impl TraceContext {
    /// A fresh context: no rays counted, no hints.
    pub fn new() -> TraceContext {
        TraceContext {
            stats: RenderStats::default(),
            last_occluders: [NO_HINT; HINTED_LIGHTS],
        }
    }

    /// The last-occluder hint for light `light_index`, if that light has one.
    pub(crate) fn occluder_hint(&mut self, light_index: usize) -> Option<&mut u32> {
        self.last_occluders.get_mut(light_index)
    }

    /// The statistics gathered since the last call, leaving zero counts (the
    /// hints stay: they only speed the next block up).
    pub fn take_stats(&mut self) -> RenderStats {
        std::mem::take(&mut self.stats)
    }
}

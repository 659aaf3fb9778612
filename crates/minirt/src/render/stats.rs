//! [`RenderStats`]: how many rays of each kind a render cast, summed per
//! block and then over blocks (integers, so any order gives the same totals).

/// Rays cast during a render.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RenderStats {
    /// Primary rays (pixels × samples).
    pub camera_rays: u64,
    /// Shadow rays towards lights.
    pub shadow_rays: u64,
    /// Mirror rays.
    pub reflection_rays: u64,
}

impl RenderStats {
    /// Adds `other`'s counts to these.
    pub fn add(&mut self, other: &RenderStats) {
        self.camera_rays += other.camera_rays;
        self.shadow_rays += other.shadow_rays;
        self.reflection_rays += other.reflection_rays;
    }

    /// All rays cast.
    pub fn total_rays(&self) -> u64 {
        self.camera_rays + self.shadow_rays + self.reflection_rays
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_add_up() {
        let mut stats = RenderStats {
            camera_rays: 1,
            shadow_rays: 2,
            reflection_rays: 3,
        };
        stats.add(&stats.clone());
        assert_eq!(stats.total_rays(), 12);
    }
}

//! `minirt view --stats`: how many coarse frames the window showed while the
//! camera moved, and how long the render thread took for each — the
//! viewer's frame rate, reported once per gesture when the camera settles.

use std::time::{Duration, Instant};

/// The coarse frames drawn during one camera gesture.
#[derive(Debug, Default)]
pub struct MotionStats {
    /// Drawn generations: the first and the last one's draw times.
    first_drawn: Option<Instant>,
    last_drawn: Option<Instant>,
    /// Distinct coarse frames drawn.
    frames: u32,
    /// The render thread's time for them (job start to publish), summed.
    render_time: Duration,
    /// The last generation counted (a frame drawn twice counts once).
    counted_generation: u64,
}

impl MotionStats {
    /// A coarse frame of `generation`, rendered in `render_time`, reached the
    /// screen at `now`.
    pub fn drawn(&mut self, generation: u64, render_time: Duration, now: Instant) {
        if generation == self.counted_generation {
            return;
        }
        self.counted_generation = generation;
        self.first_drawn.get_or_insert(now);
        self.last_drawn = Some(now);
        self.frames += 1;
        self.render_time += render_time;
    }

    /// The gesture ended: its report (`None` when fewer than two frames were
    /// drawn, too few for a rate), and a fresh count for the next one.
    pub fn finish(&mut self) -> Option<String> {
        let finished = std::mem::take(self);
        self.counted_generation = finished.counted_generation;
        let (first, last) = (finished.first_drawn?, finished.last_drawn?);
        let span = last.duration_since(first).as_secs_f64();
        if finished.frames < 2 || span <= 0.0 {
            return None;
        }
        Some(format!(
            "moving: {} coarse frames in {:.2} s, {:.1} per second; {:.2} ms to render each",
            finished.frames,
            span,
            f64::from(finished.frames - 1) / span,
            finished.render_time.as_secs_f64() * 1e3 / f64::from(finished.frames)
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_counted_once_per_generation_and_the_rate_spans_first_to_last() {
        let start = Instant::now();
        let mut stats = MotionStats::default();
        let ms = Duration::from_millis;
        stats.drawn(1, ms(2), start);
        stats.drawn(1, ms(2), start + ms(5));
        stats.drawn(2, ms(4), start + ms(100));
        stats.drawn(3, ms(6), start + ms(200));
        assert_eq!(
            stats.finish().as_deref(),
            Some("moving: 3 coarse frames in 0.20 s, 10.0 per second; 4.00 ms to render each")
        );
        assert_eq!(stats.finish(), None, "counts start again");
        stats.drawn(3, ms(1), start + ms(300));
        assert_eq!(stats.finish(), None, "generation 3 was counted already");
        stats.drawn(4, ms(1), start + ms(400));
        assert_eq!(stats.finish(), None, "one frame gives no rate");
    }
}

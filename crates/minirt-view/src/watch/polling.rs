//! The fallback watch, when the system gives no file events: the files'
//! stamps are polled, and a reload fires only once they differ from the last
//! loaded ones and have stayed the same for a quiet period (editors write in
//! several steps).

use super::stamps::Stamps;
use std::time::{Duration, Instant};

/// Turns a stream of polled [`Stamps`] into "reload now" decisions.
#[derive(Debug, Clone)]
pub struct Debouncer {
    loaded: Stamps,
    pending: Option<(Stamps, Instant)>,
    quiet: Duration,
}

impl Debouncer {
    /// Starts from the stamps of what is loaded now; `quiet` is how long the
    /// stamps must stay unchanged before a reload.
    pub fn new(loaded: Stamps, quiet: Duration) -> Debouncer {
        Debouncer {
            loaded,
            pending: None,
            quiet,
        }
    }

    /// Feeds the stamps polled at `now`; true when it is time to reload
    /// (and from then on these stamps count as loaded).
    pub fn observe(&mut self, stamps: Stamps, now: Instant) -> bool {
        if stamps == self.loaded {
            self.pending = None;
            return false;
        }
        match &self.pending {
            Some((pending, since)) if *pending == stamps => {
                if now.duration_since(*since) >= self.quiet {
                    self.loaded = stamps;
                    self.pending = None;
                    true
                } else {
                    false
                }
            }
            _ => {
                self.pending = Some((stamps, now));
                false
            }
        }
    }

    /// Replaces the loaded stamps (after a reload that changed the watch list).
    pub fn set_loaded(&mut self, stamps: Stamps) {
        self.loaded = stamps;
        self.pending = None;
    }

    /// The stamps of what is loaded.
    pub fn loaded(&self) -> &Stamps {
        &self.loaded
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::watch::stamps::Stamp;
    use std::time::SystemTime;

    fn at(seconds: u64) -> Option<Stamp> {
        Some(Stamp {
            modified: SystemTime::UNIX_EPOCH + Duration::from_secs(seconds),
            len: 1,
            file_id: 1,
        })
    }

    #[test]
    fn fires_once_after_the_quiet_period() {
        let start = Instant::now();
        let ms = |n: u64| start + Duration::from_millis(n);
        let mut debouncer = Debouncer::new(vec![at(1)], Duration::from_millis(200));
        assert!(!debouncer.observe(vec![at(1)], ms(0)));
        assert!(
            !debouncer.observe(vec![at(2)], ms(250)),
            "first sight of a change waits"
        );
        assert!(!debouncer.observe(vec![at(3)], ms(500)), "still changing");
        assert!(!debouncer.observe(vec![at(3)], ms(600)), "not quiet long enough");
        assert!(debouncer.observe(vec![at(3)], ms(750)));
        assert!(!debouncer.observe(vec![at(3)], ms(1000)), "fires only once");
        assert!(!debouncer.observe(vec![at(3)], ms(2000)));
    }

    #[test]
    fn a_change_undone_in_time_does_not_fire_and_missing_files_count() {
        let start = Instant::now();
        let ms = |n: u64| start + Duration::from_millis(n);
        let mut debouncer = Debouncer::new(vec![at(1), at(1)], Duration::from_millis(200));
        assert!(!debouncer.observe(vec![at(1), at(2)], ms(0)));
        assert!(!debouncer.observe(vec![at(1), at(1)], ms(100)));
        assert!(!debouncer.observe(vec![at(1), at(1)], ms(900)));
        assert!(!debouncer.observe(vec![at(1), None], ms(1000)));
        assert!(debouncer.observe(vec![at(1), None], ms(1300)));
    }
}

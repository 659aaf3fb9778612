//! Progress reporting and cancellation: the small trait through which the
//! CLI draws a bar, the viewer refreshes and the browser posts messages.

use std::fmt;

/// Observer of a running render. Called from worker threads, hence `Sync`.
pub trait Progress: Sync {
    /// Called after each finished tile with the pixels done so far and in total.
    fn advance(&self, done_pixels: u64, total_pixels: u64) {
        let _ = (done_pixels, total_pixels);
    }

    /// Polled between tiles (and between rows inside a tile); true stops the render.
    fn is_cancelled(&self) -> bool {
        false
    }
}

/// A [`Progress`] that reports nothing and never cancels.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProgress;

impl Progress for NoProgress {}

/// The error returned when [`Progress::is_cancelled`] stopped a render.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Cancelled;

impl fmt::Display for Cancelled {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str("render cancelled")
    }
}

impl std::error::Error for Cancelled {}

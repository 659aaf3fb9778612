//! Render progress for the terminal (a bar with ETA on stderr when stderr is a
//! terminal; for an orbit, one bar over all its frames, counting them) and Ctrl-C: the first interrupt asks the render to stop, a
//! second exits at once (removing the unfinished output file).

use indicatif::{ProgressBar, ProgressStyle};
use minirt::render::Progress;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

/// Progress reporting and cancellation for one CLI render.
pub struct TerminalProgress {
    bar: Option<ProgressBar>,
    interrupted: Arc<AtomicBool>,
    /// Pixels of the frames done before the current one (0 for a still).
    offset: AtomicU64,
    /// Pixels in one frame.
    frame_pixels: u64,
    /// Frames in all (1 for a still).
    frames: u64,
}

impl TerminalProgress {
    /// A bar if `show` and stderr is a terminal; cancellation tied to `interrupted`.
    pub fn new(show: bool, total_pixels: u64, interrupted: Arc<AtomicBool>) -> Self {
        let template = "{elapsed_precise} [{bar:40}] {percent:>3}%  ETA {eta}";
        TerminalProgress::with_template(show, template, 1, total_pixels, interrupted)
    }

    /// One bar over `frames` frames of `frame_pixels` pixels each, saying
    /// which frame is being rendered; call [`TerminalProgress::start_frame`]
    /// before each.
    pub fn frames(show: bool, frames: u64, frame_pixels: u64, interrupted: Arc<AtomicBool>) -> Self {
        let template = "{elapsed_precise} [{bar:40}] frame {msg}  ETA {eta}";
        TerminalProgress::with_template(show, template, frames, frame_pixels, interrupted)
    }

    fn with_template(show: bool, template: &str, frames: u64, frame_pixels: u64, interrupted: Arc<AtomicBool>) -> Self {
        let bar = (show && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(frames.saturating_mul(frame_pixels));
            let style = ProgressStyle::with_template(template)
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> ");
            bar.set_style(style);
            bar
        });
        TerminalProgress {
            bar,
            interrupted,
            offset: AtomicU64::new(0),
            frame_pixels,
            frames,
        }
    }

    /// The next frame starts, `done` frames being finished.
    pub fn start_frame(&self, done: u64) {
        self.offset
            .store(done.saturating_mul(self.frame_pixels), Ordering::Relaxed);
        if let Some(bar) = &self.bar {
            bar.set_message(format!("{}/{}", done + 1, self.frames));
            bar.set_position(self.offset.load(Ordering::Relaxed));
        }
    }

    /// Removes the bar from the terminal.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

impl Progress for TerminalProgress {
    fn advance(&self, done_pixels: u64, _total_pixels: u64) {
        if let Some(bar) = &self.bar {
            bar.set_position(self.offset.load(Ordering::Relaxed) + done_pixels);
        }
    }

    fn is_cancelled(&self) -> bool {
        self.interrupted.load(Ordering::Relaxed)
    }
}

/// A flag that becomes true at the first Ctrl-C (a second one exits at once).
pub fn interrupt_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let handler_flag = Arc::clone(&flag);
    let _ = ctrlc::set_handler(move || {
        if handler_flag.swap(true, Ordering::Relaxed) {
            crate::output::remove_unfinished();
            std::process::exit(i32::from(crate::exit::INTERRUPTED));
        }
    });
    flag
}

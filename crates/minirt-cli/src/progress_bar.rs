//! Render progress for the terminal (a bar with ETA on stderr when stderr is a
//! terminal) and Ctrl-C: the first interrupt asks the render to stop, a
//! second exits at once (removing the unfinished output file).

use indicatif::{ProgressBar, ProgressStyle};
use minirt::render::Progress;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Progress reporting and cancellation for one CLI render.
pub struct TerminalProgress {
    bar: Option<ProgressBar>,
    interrupted: Arc<AtomicBool>,
}

impl TerminalProgress {
    /// A bar if `show` and stderr is a terminal; cancellation tied to `interrupted`.
    pub fn new(show: bool, total_pixels: u64, interrupted: Arc<AtomicBool>) -> Self {
        let bar = (show && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(total_pixels);
            let style = ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent:>3}%  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> ");
            bar.set_style(style);
            bar
        });
        TerminalProgress { bar, interrupted }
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
            bar.set_position(done_pixels);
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

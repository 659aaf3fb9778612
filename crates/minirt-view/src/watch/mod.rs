//! Knowing when the scene's files changed on disk. File system events
//! (`events`) when the system gives them, else polling (`polling`), said
//! once on stderr. Either way a change counts only when the files' stamps
//! (`stamps`) differ from those of the scene on screen, so an event that
//! changed nothing (a `chmod`, a rescan) reloads nothing.

mod events;
mod polling;
mod stamps;

pub use events::Wake;

use events::FolderWatch;
use notify_debouncer_mini::notify;
use polling::Debouncer;
use stamps::{carry_over, stamps_of, Stamps};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// How long the files must stay unchanged before a reload.
const QUIET_PERIOD: Duration = Duration::from_millis(200);
/// How often the files are polled when there are no events.
const POLL_INTERVAL: Duration = Duration::from_millis(250);

/// A watch on a list of files.
pub struct FileWatch {
    files: Vec<PathBuf>,
    mode: Mode,
}

enum Mode {
    /// File system events; `loaded` are the stamps of the scene on screen.
    Events { folders: FolderWatch, loaded: Stamps },
    /// Polling every [`POLL_INTERVAL`].
    Polling { debouncer: Debouncer, next_poll: Instant },
}

impl FileWatch {
    /// Watches `files` as they are now; `wake` is called (from another
    /// thread) when they may have changed. Falls back to polling, saying
    /// so on stderr, when the system gives no events.
    pub fn start(files: Vec<PathBuf>, wake: Wake) -> FileWatch {
        let events = FolderWatch::start(&files, QUIET_PERIOD, wake);
        FileWatch::from_events(files, events)
    }

    /// A watch through `events`, or polling when they failed to start.
    fn from_events(files: Vec<PathBuf>, events: notify::Result<FolderWatch>) -> FileWatch {
        let loaded = stamps_of(&files);
        let mode = match events {
            Ok(folders) => Mode::Events { folders, loaded },
            Err(error) => polling_instead(&error, loaded),
        };
        FileWatch { files, mode }
    }

    /// True when the files changed since they were loaded (and have been
    /// quiet for a moment); from then on their new state counts as loaded.
    pub fn changed(&mut self, now: Instant) -> bool {
        match &mut self.mode {
            Mode::Events { folders, loaded } => {
                if !folders.take_touched() {
                    return false;
                }
                let stamps = stamps_of(&self.files);
                let changed = stamps != *loaded;
                *loaded = stamps;
                changed
            }
            Mode::Polling { debouncer, next_poll } => {
                if now < *next_poll {
                    return false;
                }
                *next_poll = now + POLL_INTERVAL;
                debouncer.observe(stamps_of(&self.files), now)
            }
        }
    }

    /// When the event loop must wake up to poll (never with events).
    pub fn next_poll(&self) -> Option<Instant> {
        match &self.mode {
            Mode::Events { .. } => None,
            Mode::Polling { next_poll, .. } => Some(*next_poll),
        }
    }

    /// Watches `files` from now on (after a reload); the files watched
    /// before keep the stamps they had when the reload began.
    pub fn set_files(&mut self, files: Vec<PathBuf>) {
        let old_loaded = match &self.mode {
            Mode::Events { loaded, .. } => loaded,
            Mode::Polling { debouncer, .. } => debouncer.loaded(),
        };
        let loaded = carry_over(&self.files, old_loaded, &files);
        self.files = files;
        match &mut self.mode {
            Mode::Events { folders, loaded: old } => match folders.set_files(&self.files) {
                Ok(()) => *old = loaded,
                Err(error) => self.mode = polling_instead(&error, loaded),
            },
            Mode::Polling { debouncer, .. } => debouncer.set_loaded(loaded),
        }
    }

    /// True when the files are polled.
    #[cfg(test)]
    fn is_polling(&self) -> bool {
        matches!(self.mode, Mode::Polling { .. })
    }
}

/// Polling from `loaded`, after saying why on stderr.
fn polling_instead(error: &notify::Error, loaded: Stamps) -> Mode {
    eprintln!(
        "note: cannot watch the scene's files for changes ({error}); checking them every {} ms instead",
        POLL_INTERVAL.as_millis()
    );
    Mode::Polling {
        debouncer: Debouncer::new(loaded, QUIET_PERIOD),
        next_poll: Instant::now() + POLL_INTERVAL,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_events_it_polls_and_still_sees_a_change() {
        let dir = tempfile::tempdir().expect("tempdir");
        let scene = dir.path().join("scene.rt");
        std::fs::write(&scene, "old").expect("written");
        let refused = Err(notify::Error::generic("too many inotify instances"));
        let mut watch = FileWatch::from_events(vec![scene.clone()], refused);
        assert!(watch.is_polling());
        let start = watch.next_poll().expect("polling wakes the loop");
        assert!(!watch.changed(start), "nothing changed");
        std::fs::write(dir.path().join("scene.rt.tmp"), "new").expect("written");
        std::fs::rename(dir.path().join("scene.rt.tmp"), &scene).expect("renamed");
        let later = |ms: u64| start + Duration::from_millis(ms);
        assert!(!watch.changed(later(100)), "not time to poll yet");
        assert!(!watch.changed(later(300)), "first sight waits for quiet");
        assert!(watch.changed(later(600)));
        assert!(!watch.changed(later(900)), "fires once");
    }

    #[test]
    fn with_events_only_a_real_change_counts() {
        let dir = tempfile::tempdir().expect("tempdir");
        let scene = dir.path().join("scene.rt");
        std::fs::write(&scene, "old").expect("written");
        let (sender, receiver) = std::sync::mpsc::channel();
        let sender = std::sync::Mutex::new(sender);
        let wake: Wake = Box::new(move || {
            let _ = sender.lock().map(|sender| sender.send(()));
        });
        let mut watch = FileWatch::start(vec![scene.clone()], wake);
        assert!(!watch.is_polling(), "this system gives file events");
        assert_eq!(watch.next_poll(), None);
        // Reading the file and changing its permissions change nothing.
        let _ = std::fs::read(&scene).expect("read");
        let permissions = std::fs::metadata(&scene).expect("meta").permissions();
        std::fs::set_permissions(&scene, permissions).expect("chmod");
        if receiver.recv_timeout(Duration::from_secs(2)).is_ok() {
            assert!(!watch.changed(Instant::now()), "no change, no reload");
        }
        std::fs::write(&scene, "new text").expect("written");
        let deadline = Instant::now() + Duration::from_secs(10);
        while !watch.changed(Instant::now()) {
            assert!(Instant::now() < deadline, "the change was never seen");
            let _ = receiver.recv_timeout(Duration::from_millis(100));
        }
        assert!(!watch.changed(Instant::now()), "fires once");
    }
}

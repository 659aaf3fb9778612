//! File system events (inotify, FSEvents, ReadDirectoryChanges through the
//! `notify` crate), debounced by `notify-debouncer-mini`. The *folders* of
//! the watched files are watched, not the files: an editor that saves by
//! writing a temporary file and renaming it over the original replaces the
//! file, and a watch on the old file would see nothing more. Events are
//! filtered to the watched names; one that passes sets a flag and wakes the
//! event loop, which then compares the files' stamps. Access events (opens,
//! reads) are not asked for, so reading the scene wakes nothing.

use notify_debouncer_mini::notify::{self, RecommendedWatcher, RecursiveMode};
use notify_debouncer_mini::{
    new_debouncer_opt, Config, DebounceEventResult, DebouncedEventBatch, DebouncedEventKind, Debouncer,
};
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

/// Wakes the event loop up (called on the watch thread).
pub type Wake = Box<dyn Fn() + Send>;

/// A watch on the folders of some files.
pub struct FolderWatch {
    debouncer: Debouncer<RecommendedWatcher>,
    folders: Vec<PathBuf>,
    names: Arc<Mutex<HashSet<PathBuf>>>,
    touched: Arc<AtomicBool>,
}

impl FolderWatch {
    /// Watches the folders of `files`; `wake` is called once they have been
    /// quiet for `quiet` after an event on one of them.
    pub fn start(files: &[PathBuf], quiet: Duration, wake: Wake) -> notify::Result<FolderWatch> {
        let names = Arc::new(Mutex::new(HashSet::new()));
        let touched = Arc::new(AtomicBool::new(false));
        let handler = {
            let names = Arc::clone(&names);
            let touched = Arc::clone(&touched);
            move |result: DebounceEventResult| {
                let relevant = match result {
                    Ok(DebouncedEventBatch::Events(events)) => {
                        let names = names.lock().unwrap_or_else(PoisonError::into_inner);
                        events
                            .iter()
                            .any(|event| event.kind == DebouncedEventKind::Any && names.contains(&event.path))
                    }
                    // Events were lost (a rescan, an error): let the stamps decide.
                    Ok(_) | Err(_) => true,
                };
                if relevant {
                    touched.store(true, Ordering::Release);
                    wake();
                }
            }
        };
        // Without batch mode each file is reported `quiet` after its own
        // last event, however busy the rest of the folder is. The default
        // notify configuration leaves out access events.
        let config = Config::default().with_timeout(quiet).with_batch_mode(false);
        let debouncer = new_debouncer_opt(config, handler)?;
        let mut watch = FolderWatch {
            debouncer,
            folders: Vec::new(),
            names,
            touched,
        };
        watch.set_files(files)?;
        Ok(watch)
    }

    /// Watches the folders of `files` (and no others) from now on.
    pub fn set_files(&mut self, files: &[PathBuf]) -> notify::Result<()> {
        let mut names = HashSet::new();
        for file in files {
            names.extend(event_names(file)?);
        }
        let mut folders: Vec<PathBuf> = Vec::new();
        for folder in names.iter().filter_map(|name| name.parent()) {
            if !folders.iter().any(|known| known == folder) {
                folders.push(folder.to_path_buf());
            }
        }
        for folder in folders.iter().filter(|folder| !self.folders.contains(folder)) {
            self.debouncer.watcher().watch(folder, RecursiveMode::NonRecursive)?;
        }
        for folder in self.folders.iter().filter(|folder| !folders.contains(folder)) {
            let _ = self.debouncer.watcher().unwatch(folder);
        }
        self.folders = folders;
        *self.names.lock().unwrap_or_else(PoisonError::into_inner) = names;
        Ok(())
    }

    /// True when an event on a watched file came since the last call.
    pub fn take_touched(&self) -> bool {
        self.touched.swap(false, Ordering::Acquire)
    }
}

/// The paths events about `file` carry: its name in its folder (made
/// absolute and free of links, as the watched folder is) and, for a
/// symbolic link, the file it points to.
fn event_names(file: &Path) -> notify::Result<Vec<PathBuf>> {
    let folder = match file.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let name = file
        .file_name()
        .ok_or_else(|| notify::Error::generic(&format!("{} is not a file name", file.display())))?;
    let in_folder = std::fs::canonicalize(folder)
        .map_err(|error| notify::Error::io(error).add_path(folder.to_path_buf()))?
        .join(name);
    let mut names = vec![in_folder];
    if let Ok(target) = std::fs::canonicalize(file) {
        if !names.contains(&target) {
            names.push(target);
        }
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc;
    use std::time::Instant;

    const QUIET: Duration = Duration::from_millis(100);

    /// A watch on `files` and a channel that receives a `()` per wake-up.
    fn watch(files: &[PathBuf]) -> (FolderWatch, mpsc::Receiver<()>) {
        let (sender, receiver) = mpsc::channel();
        let sender = Mutex::new(sender);
        let wake: Wake = Box::new(move || {
            let _ = sender.lock().unwrap_or_else(PoisonError::into_inner).send(());
        });
        (FolderWatch::start(files, QUIET, wake).expect("watch starts"), receiver)
    }

    /// Waits up to `limit` for a wake-up.
    fn woken(receiver: &mpsc::Receiver<()>, limit: Duration) -> bool {
        receiver.recv_timeout(limit).is_ok()
    }

    /// Drops the wake-ups of events that came before now.
    fn settle(receiver: &mpsc::Receiver<()>) {
        while woken(receiver, QUIET * 4) {}
    }

    #[test]
    fn a_save_by_rename_over_the_scene_wakes_the_loop() {
        let dir = tempfile::tempdir().expect("tempdir");
        let scene = dir.path().join("scene.rt");
        std::fs::write(&scene, "old").expect("written");
        let (watch, receiver) = watch(std::slice::from_ref(&scene));
        settle(&receiver);
        let _ = watch.take_touched();
        let temporary = dir.path().join("scene.rt.tmp");
        std::fs::write(&temporary, "new").expect("written");
        std::fs::rename(&temporary, &scene).expect("renamed");
        let started = Instant::now();
        assert!(woken(&receiver, Duration::from_secs(10)), "no wake-up after a rename");
        assert!(started.elapsed() >= QUIET / 2, "woken before the quiet period");
        assert!(watch.take_touched());
        assert!(!watch.take_touched(), "the flag is taken once");
    }

    #[test]
    fn other_files_in_the_folder_are_ignored_and_textures_elsewhere_are_watched() {
        let dir = tempfile::tempdir().expect("tempdir");
        let scene = dir.path().join("scene.rt");
        std::fs::write(&scene, "scene").expect("written");
        let textures = dir.path().join("textures");
        std::fs::create_dir(&textures).expect("mkdir");
        let texture = textures.join("wood.png");
        std::fs::write(&texture, "png").expect("written");
        // The scene named relative to the working directory would work too;
        // here it goes through a `..` to show the names are normalised.
        let roundabout = textures.join("..").join("scene.rt");
        let (watch, receiver) = watch(&[roundabout, texture.clone()]);
        settle(&receiver);
        std::fs::write(dir.path().join("scene.png"), "picture").expect("written");
        std::fs::write(textures.join("other.png"), "other").expect("written");
        assert!(!woken(&receiver, QUIET * 6), "woken by an unwatched file");
        assert!(!watch.take_touched());
        std::fs::write(&texture, "new png").expect("written");
        assert!(woken(&receiver, Duration::from_secs(10)), "no wake-up for the texture");
        settle(&receiver);
        std::fs::write(&scene, "edited in place").expect("written");
        assert!(woken(&receiver, Duration::from_secs(10)), "no wake-up for the scene");
    }

    #[test]
    fn a_missing_folder_is_an_error() {
        let dir = tempfile::tempdir().expect("tempdir");
        let wake: Wake = Box::new(|| {});
        let missing = dir.path().join("gone").join("scene.rt");
        assert!(FolderWatch::start(&[missing], QUIET, wake).is_err());
    }
}

//! Reloading the scene when its file or one of its textures changes: decides
//! when (through the file watch), loads it again with the front end's
//! function, and says on stdout or stderr how it went. A broken save keeps
//! the last good scene.

use crate::console::say;
use crate::debounce::{stamps_of, Debouncer};
use crate::LoadScene;
use minirt::Scene;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// How often the watched files are polled.
const POLL_INTERVAL: Duration = Duration::from_millis(250);
/// How long the files must stay unchanged before a reload.
const QUIET_PERIOD: Duration = Duration::from_millis(200);

/// What a look at the watched files gave.
pub enum Outcome {
    /// Nothing to do.
    Unchanged,
    /// The files changed and the scene loaded.
    Reloaded(Box<Scene>),
    /// The files changed but the scene has errors (they were printed).
    Broken,
}

/// Watches a scene's files and reloads it.
pub struct Reloader {
    scene_path: PathBuf,
    watched: Vec<PathBuf>,
    debouncer: Debouncer,
    next_poll: Instant,
}

impl Reloader {
    /// Starts watching `scene_path` and the images `scene` loaded.
    pub fn new(scene_path: &Path, scene: &Scene) -> Reloader {
        let watched = watch_list(scene_path, scene);
        Reloader {
            scene_path: scene_path.to_path_buf(),
            debouncer: Debouncer::new(stamps_of(&watched), QUIET_PERIOD),
            watched,
            next_poll: Instant::now() + POLL_INTERVAL,
        }
    }

    /// When the event loop must wake up next to poll.
    pub fn next_poll(&self) -> Instant {
        self.next_poll
    }

    /// Looks at the files (when it is time to) and reloads with `load` when they changed.
    pub fn check(&mut self, now: Instant, load: &LoadScene) -> Outcome {
        if now < self.next_poll {
            return Outcome::Unchanged;
        }
        self.next_poll = now + POLL_INTERVAL;
        if !self.debouncer.observe(stamps_of(&self.watched), now) {
            return Outcome::Unchanged;
        }
        match load() {
            Ok(scene) => {
                say(format_args!("reloaded {}", self.scene_path.display()));
                self.watched = watch_list(&self.scene_path, &scene);
                self.debouncer.set_loaded(stamps_of(&self.watched));
                Outcome::Reloaded(Box::new(scene))
            }
            Err(report) => {
                eprint!("{report}");
                Outcome::Broken
            }
        }
    }
}

/// The scene file and every image file it loaded.
fn watch_list(scene_path: &Path, scene: &Scene) -> Vec<PathBuf> {
    let mut paths = vec![scene_path.to_path_buf()];
    for image in &scene.images {
        let path = PathBuf::from(&image.source);
        if !paths.contains(&path) {
            paths.push(path);
        }
    }
    paths
}

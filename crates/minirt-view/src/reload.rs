//! Reloading the scene when its file or one of its textures changes: the
//! file watch (`watch`) says when, the front end's function loads it again,
//! and the outcome is said on stdout (`reloaded …`) or stderr (the errors,
//! as `minirt check` prints them). A broken save keeps the last good scene.

use crate::console::say;
use crate::watch::{FileWatch, Wake};
use crate::LoadScene;
use minirt::Scene;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
    watch: FileWatch,
}

impl Reloader {
    /// Starts watching `scene_path` and the images `scene` loaded; `wake`
    /// is called from another thread when they may have changed.
    pub fn new(scene_path: &Path, scene: &Scene, wake: Wake) -> Reloader {
        Reloader {
            scene_path: scene_path.to_path_buf(),
            watch: FileWatch::start(watch_list(scene_path, scene), wake),
        }
    }

    /// When the event loop must wake up to poll the files, if it must.
    pub fn next_poll(&self) -> Option<Instant> {
        self.watch.next_poll()
    }

    /// Reloads with `load` when the files changed.
    pub fn check(&mut self, now: Instant, load: &LoadScene) -> Outcome {
        if !self.watch.changed(now) {
            return Outcome::Unchanged;
        }
        match load() {
            Ok(scene) => {
                say(format_args!("reloaded {}", self.scene_path.display()));
                self.watch.set_files(watch_list(&self.scene_path, &scene));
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

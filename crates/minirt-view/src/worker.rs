//! The render thread of the viewer: takes jobs (a scene, a camera, settings),
//! shows a coarse preview first, then accumulates one sample per pixel per
//! pass with `minirt::render::Accumulator`, publishing the picture after each
//! pass. A newer job cancels the running one between rows.

use minirt::render::{Accumulator, Film, PreparedScene, Progress, RenderSettings};
use minirt::scene::{Camera, Scene};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

/// What to render: a new scene (prepared on the render thread) or only a new camera.
pub struct Job {
    /// Increasing job number; the shared counter holds the newest one.
    pub generation: u64,
    /// The scene, when it changed since the last job.
    pub scene: Option<Box<Scene>>,
    /// The camera to render through.
    pub camera: Camera,
    /// Image size, samples, bounces, threads.
    pub settings: RenderSettings,
    /// True while the user is moving: only the coarse preview is drawn.
    pub moving: bool,
}

/// The latest picture, shared between the render thread and the window.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Job that produced it.
    pub generation: u64,
    /// The picture (full scene resolution).
    pub film: Film,
    /// Samples per pixel in `film` (0 for a coarse preview).
    pub samples_done: u32,
    /// Samples per pixel wanted.
    pub samples_total: u32,
    /// Time from the job's start to this frame.
    pub elapsed: Duration,
}

/// Called after each published frame (wakes the window up).
pub type Notify = Box<dyn Fn() + Send>;

/// Cancels a pass as soon as a newer job exists.
struct Superseded<'a> {
    newest: &'a AtomicU64,
    mine: u64,
}

impl Progress for Superseded<'_> {
    fn is_cancelled(&self) -> bool {
        self.newest.load(Ordering::Relaxed) != self.mine
    }
}

/// Block edge of the coarse preview: one traced pixel per block.
const PREVIEW_BLOCK: u32 = 8;

/// Runs until the job channel closes.
pub fn run(jobs: Receiver<Job>, newest: Arc<AtomicU64>, frame: Arc<Mutex<Option<Frame>>>, notify: Notify) {
    // Behind a lock so the pool's threads may share it (`Notify` is only `Send`).
    let notify = Mutex::new(notify);
    let mut prepared: Option<PreparedScene> = None;
    let mut pools: Option<(usize, rayon::ThreadPool)> = None;
    let mut next = jobs.recv().ok();
    while let Some(mut job) = next.take() {
        // Skip to the newest job waiting.
        loop {
            match jobs.try_recv() {
                Ok(newer) => job = merge(job, newer),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return,
            }
        }
        if let Some(scene) = job.scene.take() {
            prepared = Some(PreparedScene::new(&scene));
        }
        let Some(prepared) = prepared.as_mut() else {
            next = jobs.recv().ok();
            continue;
        };
        prepared.set_camera(&job.camera);
        let threads = job.settings.worker_threads();
        if pools.as_ref().map(|(count, _)| *count) != Some(threads) {
            pools = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .ok()
                .map(|pool| (threads, pool));
        }
        let work = || render_job(prepared, &job, &newest, &frame, &notify);
        match &pools {
            Some((_, pool)) => pool.install(work),
            None => work(),
        }
        next = jobs.recv().ok();
    }
}

/// `newer` with the scene of `older` when `newer` brings none.
fn merge(older: Job, mut newer: Job) -> Job {
    if newer.scene.is_none() {
        newer.scene = older.scene;
    }
    newer
}

fn render_job(
    prepared: &PreparedScene,
    job: &Job,
    newest: &AtomicU64,
    frame: &Mutex<Option<Frame>>,
    notify: &Mutex<Notify>,
) {
    let started = Instant::now();
    let settings = &job.settings;
    let cancel = Superseded {
        newest,
        mine: job.generation,
    };
    let publish = |film: Film, samples_done: u32| {
        *frame.lock().unwrap_or_else(PoisonError::into_inner) = Some(Frame {
            generation: job.generation,
            film,
            samples_done,
            samples_total: settings.samples_per_pixel(),
            elapsed: started.elapsed(),
        });
        (notify.lock().unwrap_or_else(PoisonError::into_inner))();
    };
    match preview(prepared, settings, PREVIEW_BLOCK, &cancel) {
        Some(film) => publish(film, 0),
        None => return,
    }
    if job.moving {
        return;
    }
    let mut accumulator = Accumulator::new(settings.width, settings.height);
    while !accumulator.is_complete(settings) {
        if accumulator.add_pass(prepared, settings, &cancel).is_err() {
            return;
        }
        publish(accumulator.film(), accumulator.samples_done());
    }
}

/// A cheap picture: the image rendered through the kernel at one pixel per
/// `block × block` block and one sample (the pixel centers of the coarse
/// grid), each pixel copied over its block; `None` when cancelled.
pub fn preview(prepared: &PreparedScene, settings: &RenderSettings, block: u32, cancel: &dyn Progress) -> Option<Film> {
    let block = block.max(1);
    let (width, height) = (settings.width, settings.height);
    let coarse_settings = RenderSettings {
        width: width.div_ceil(block),
        height: height.div_ceil(block),
        samples: 1,
        ..*settings
    };
    let (coarse, _) = minirt::render::render(prepared, &coarse_settings, cancel).ok()?;
    let mut film = Film::new(width, height).encoded(coarse.encoding);
    for y in 0..height {
        for x in 0..width {
            film.pixels[(y * width + x) as usize] = coarse.pixel(x / block, y / block);
        }
    }
    Some(film)
}

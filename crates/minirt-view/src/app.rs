//! The window and its event loop: keys and mouse move the camera and send
//! jobs to the render thread; its frames are drawn with softbuffer; the scene
//! file and its textures are polled for changes and reloaded.

use crate::camera_control::{c_line, look, translate};
use crate::debounce::{stamps_of, Debouncer};
use crate::display::{blit, fit_window};
use crate::worker::{self, Frame, Job};
use crate::{ViewError, ViewOptions};
use minirt::io::ImageFormat;
use minirt::render::RenderSettings;
use minirt::scene::{Camera, Scene};
use std::io::Write as _;
use std::num::NonZeroU32;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, KeyEvent, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, ModifiersState, NamedKey};
use winit::window::{Window, WindowId};

/// How often the watched files are polled.
const POLL_INTERVAL: Duration = Duration::from_millis(250);
/// How long the files must stay unchanged before a reload.
const QUIET_PERIOD: Duration = Duration::from_millis(200);
/// How long after the last move the full accumulation starts.
const SETTLE_DELAY: Duration = Duration::from_millis(150);
/// Degrees turned per arrow press.
const ARROW_DEGREES: f64 = 3.0;
/// Degrees turned per pixel of mouse drag.
const DRAG_DEGREES_PER_PIXEL: f64 = 0.2;

/// Sent by the render thread when a new frame is ready.
#[derive(Debug, Clone, Copy)]
struct FrameReady;

type Surface = softbuffer::Surface<Rc<Window>, Rc<Window>>;

struct App {
    options: ViewOptions,
    base_camera: Camera,
    camera: Camera,
    settings: RenderSettings,
    step: f64,
    has_errors: bool,
    watched: Vec<PathBuf>,
    debouncer: Debouncer,
    next_poll: Instant,
    settle_at: Option<Instant>,
    window: Option<Rc<Window>>,
    surface: Option<Surface>,
    jobs: Sender<Job>,
    newest: Arc<AtomicU64>,
    frame: Arc<Mutex<Option<Frame>>>,
    pending_scene: Option<Box<Scene>>,
    dragging: bool,
    last_cursor: Option<(f64, f64)>,
    modifiers: ModifiersState,
    announced: u64,
    error: Option<ViewError>,
}

/// Opens the window; returns when it is closed.
pub fn run(options: ViewOptions) -> Result<(), ViewError> {
    let built = std::panic::catch_unwind(|| EventLoop::<FrameReady>::with_user_event().build());
    let event_loop = match built {
        Ok(Ok(event_loop)) => event_loop,
        Ok(Err(error)) => return Err(ViewError::NoDisplay(error.to_string())),
        Err(_) => return Err(ViewError::NoDisplay("the window system could not be started".into())),
    };
    let proxy = event_loop.create_proxy();
    let (jobs, receiver) = std::sync::mpsc::channel();
    let newest = Arc::new(AtomicU64::new(0));
    let frame = Arc::new(Mutex::new(None));
    let render_thread = {
        let newest = newest.clone();
        let frame = frame.clone();
        std::thread::spawn(move || {
            worker::run(
                receiver,
                newest,
                frame,
                Box::new(move || {
                    let _ = proxy.send_event(FrameReady);
                }),
            )
        })
    };
    let mut app = App::new(options, jobs, newest.clone(), frame);
    let result = event_loop.run_app(&mut app);
    let error = app.error.take();
    // Stop the render thread: cancel the running pass, close the channel.
    newest.fetch_add(1, Ordering::Relaxed);
    drop(app);
    let _ = render_thread.join();
    result.map_err(|e| ViewError::Window(e.to_string()))?;
    error.map_or(Ok(()), Err)
}

impl App {
    fn new(options: ViewOptions, jobs: Sender<Job>, newest: Arc<AtomicU64>, frame: Arc<Mutex<Option<Frame>>>) -> App {
        let scene = options.scene.clone();
        let settings = (options.settings_for)(&scene);
        let watched = watch_list(&options.scene_path, &scene);
        let debouncer = Debouncer::new(stamps_of(&watched), QUIET_PERIOD);
        let camera = scene.camera().clone();
        App {
            step: initial_step(&camera),
            base_camera: camera.clone(),
            camera,
            settings,
            has_errors: false,
            watched,
            debouncer,
            next_poll: Instant::now() + POLL_INTERVAL,
            settle_at: None,
            window: None,
            surface: None,
            jobs,
            newest,
            frame,
            pending_scene: Some(Box::new(scene)),
            dragging: false,
            last_cursor: None,
            modifiers: ModifiersState::empty(),
            announced: 0,
            error: None,
            options,
        }
    }

    /// Sends the current camera (and a new scene, if any) to the render thread.
    fn send_job(&mut self, moving: bool) {
        let generation = self.newest.fetch_add(1, Ordering::Relaxed) + 1;
        let job = Job {
            generation,
            scene: self.pending_scene.take(),
            camera: self.camera.clone(),
            settings: self.settings,
            moving,
        };
        let _ = self.jobs.send(job);
        self.settle_at = moving.then(|| Instant::now() + SETTLE_DELAY);
    }

    fn moved(&mut self) {
        self.send_job(true);
    }

    fn scene_name(&self) -> String {
        self.options
            .scene_path
            .file_name()
            .map_or_else(|| "scene".into(), |name| name.to_string_lossy().into_owned())
    }

    fn update_title(&self) {
        let Some(window) = &self.window else { return };
        let frame = self.frame.lock().unwrap_or_else(PoisonError::into_inner);
        let progress = frame
            .as_ref()
            .map(|frame| (frame.samples_done, frame.samples_total, frame.elapsed));
        window.set_title(&window_title(&self.scene_name(), progress, self.has_errors));
    }

    fn on_frame(&mut self) {
        let converged = {
            let frame = self.frame.lock().unwrap_or_else(PoisonError::into_inner);
            frame
                .as_ref()
                .filter(|f| f.samples_done > 0 && f.samples_done == f.samples_total)
                .map(|f| (f.generation, f.samples_total, f.elapsed))
        };
        if let Some((generation, samples, elapsed)) = converged {
            if generation != self.announced && generation == self.newest.load(Ordering::Relaxed) {
                self.announced = generation;
                println!("converged: {} samples in {:.2} s", samples, elapsed.as_secs_f64());
                let _ = std::io::stdout().flush();
            }
        }
        self.update_title();
        if let Some(window) = &self.window {
            window.request_redraw();
        }
    }

    fn redraw(&mut self) {
        let (Some(window), Some(surface)) = (&self.window, self.surface.as_mut()) else {
            return;
        };
        let size = window.inner_size();
        let (Some(width), Some(height)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height)) else {
            return;
        };
        if surface.resize(width, height).is_err() {
            return;
        }
        let Ok(mut buffer) = surface.buffer_mut() else { return };
        match self.frame.lock().unwrap_or_else(PoisonError::into_inner).as_ref() {
            Some(frame) => blit(&frame.film, &mut buffer, width.get(), height.get()),
            None => buffer.fill(0),
        }
        let _ = buffer.present();
    }

    /// Writes the current picture as `<scene stem>.png` in the working directory.
    fn save(&self) {
        let film = match self.frame.lock().unwrap_or_else(PoisonError::into_inner).as_ref() {
            Some(frame) => frame.film.clone(),
            None => {
                eprintln!("nothing to save yet");
                return;
            }
        };
        let stem = self
            .options
            .scene_path
            .file_stem()
            .map_or_else(|| "render".into(), |s| s.to_string_lossy().into_owned());
        let path = PathBuf::from(format!("{stem}.png"));
        let written = std::fs::File::create(&path).and_then(|file| {
            let mut writer = std::io::BufWriter::new(file);
            minirt::io::encode(&film, ImageFormat::Png, &mut writer)?;
            writer.flush()
        });
        let shown = std::env::current_dir().map_or(path.clone(), |dir| dir.join(&path));
        match written {
            Ok(()) => println!("saved {}", shown.display()),
            Err(error) => eprintln!("error: cannot write {}: {error}", shown.display()),
        }
        let _ = std::io::stdout().flush();
    }

    fn poll_files(&mut self) {
        let now = Instant::now();
        if now < self.next_poll {
            return;
        }
        self.next_poll = now + POLL_INTERVAL;
        if !self.debouncer.observe(stamps_of(&self.watched), now) {
            return;
        }
        match (self.options.reload)() {
            Ok(scene) => {
                println!("reloaded {}", self.options.scene_path.display());
                let _ = std::io::stdout().flush();
                self.has_errors = false;
                let new_camera = scene.camera().clone();
                if !same_view(&new_camera, &self.base_camera) {
                    self.camera = new_camera.clone();
                    self.step = initial_step(&new_camera);
                } else {
                    self.camera.samples = new_camera.samples;
                    self.camera.bounces = new_camera.bounces;
                    self.camera.threads = new_camera.threads;
                }
                self.base_camera = new_camera;
                let settings = (self.options.settings_for)(&scene);
                if (settings.width, settings.height) != (self.settings.width, self.settings.height) {
                    if let Some(window) = &self.window {
                        let (w, h) = fit_window((settings.width, settings.height), screen_of(window));
                        let _ = window.request_inner_size(PhysicalSize::new(w, h));
                    }
                }
                self.settings = settings;
                self.watched = watch_list(&self.options.scene_path, &scene);
                self.debouncer.set_loaded(stamps_of(&self.watched));
                self.pending_scene = Some(Box::new(scene));
                self.send_job(false);
            }
            Err(report) => {
                eprint!("{report}");
                self.has_errors = true;
                self.update_title();
            }
        }
    }

    fn key(&mut self, event_loop: &ActiveEventLoop, event: &KeyEvent) {
        if event.state != ElementState::Pressed {
            return;
        }
        let step = self.step;
        match &event.logical_key {
            Key::Named(NamedKey::Escape) => event_loop.exit(),
            Key::Named(NamedKey::ArrowLeft) => self.turn(-ARROW_DEGREES, 0.0),
            Key::Named(NamedKey::ArrowRight) => self.turn(ARROW_DEGREES, 0.0),
            Key::Named(NamedKey::ArrowUp) => self.turn(0.0, ARROW_DEGREES),
            Key::Named(NamedKey::ArrowDown) => self.turn(0.0, -ARROW_DEGREES),
            Key::Named(NamedKey::Space) => self.go(0.0, 0.0, 1.0, step),
            Key::Named(NamedKey::Shift) => self.go(0.0, 0.0, -1.0, step),
            Key::Character(text) => match text.to_lowercase().as_str() {
                "s" if self.modifiers.control_key() => self.save(),
                "p" => self.save(),
                "w" => self.go(1.0, 0.0, 0.0, step),
                "s" => self.go(-1.0, 0.0, 0.0, step),
                "a" => self.go(0.0, -1.0, 0.0, step),
                "d" => self.go(0.0, 1.0, 0.0, step),
                "q" => self.go(0.0, 0.0, -1.0, step),
                "e" => self.go(0.0, 0.0, 1.0, step),
                "+" | "=" => self.scale_step(1.5),
                "-" | "_" => self.scale_step(1.0 / 1.5),
                "r" => {
                    self.camera = self.base_camera.clone();
                    self.step = initial_step(&self.camera);
                    self.send_job(false);
                }
                "c" => {
                    println!("{}", c_line(&self.camera));
                    let _ = std::io::stdout().flush();
                }
                _ => {}
            },
            _ => {}
        }
    }

    fn go(&mut self, forward: f64, right: f64, up: f64, step: f64) {
        translate(&mut self.camera, forward, right, up, step);
        self.moved();
    }

    fn turn(&mut self, yaw: f64, pitch: f64) {
        look(&mut self.camera, yaw, pitch);
        self.moved();
    }

    fn scale_step(&mut self, factor: f64) {
        self.step = (self.step * factor).clamp(1e-4, 1e6);
        println!("step {}", self.step);
        let _ = std::io::stdout().flush();
    }
}

impl ApplicationHandler<FrameReady> for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let screen = event_loop
            .primary_monitor()
            .or_else(|| event_loop.available_monitors().next())
            .map(|m| (m.size().width, m.size().height));
        let (width, height) = fit_window((self.settings.width, self.settings.height), screen);
        let attributes = Window::default_attributes()
            .with_title(window_title(&self.scene_name(), None, false))
            .with_inner_size(PhysicalSize::new(width, height));
        let window = match event_loop.create_window(attributes) {
            Ok(window) => Rc::new(window),
            Err(error) => {
                self.error = Some(ViewError::Window(error.to_string()));
                event_loop.exit();
                return;
            }
        };
        let surface = softbuffer::Context::new(window.clone())
            .and_then(|context| softbuffer::Surface::new(&context, window.clone()));
        match surface {
            Ok(surface) => self.surface = Some(surface),
            Err(error) => {
                self.error = Some(ViewError::Window(error.to_string()));
                event_loop.exit();
                return;
            }
        }
        self.window = Some(window);
        self.update_title();
        self.send_job(false);
    }

    fn user_event(&mut self, _event_loop: &ActiveEventLoop, _event: FrameReady) {
        self.on_frame();
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::RedrawRequested => self.redraw(),
            WindowEvent::Resized(_) => {
                if let Some(window) = &self.window {
                    window.request_redraw();
                }
            }
            WindowEvent::ModifiersChanged(modifiers) => self.modifiers = modifiers.state(),
            WindowEvent::KeyboardInput { event, .. } => self.key(event_loop, &event),
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => {
                self.dragging = state == ElementState::Pressed;
            }
            WindowEvent::CursorMoved { position, .. } => {
                let current = (position.x, position.y);
                if let (true, Some(last)) = (self.dragging, self.last_cursor) {
                    let (dx, dy) = (current.0 - last.0, current.1 - last.1);
                    if dx != 0.0 || dy != 0.0 {
                        self.turn(dx * DRAG_DEGREES_PER_PIXEL, -dy * DRAG_DEGREES_PER_PIXEL);
                    }
                }
                self.last_cursor = Some(current);
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => f64::from(y),
                    MouseScrollDelta::PixelDelta(position) => position.y / 40.0,
                };
                if lines != 0.0 {
                    self.go(lines, 0.0, 0.0, self.step);
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        self.poll_files();
        if self.settle_at.is_some_and(|at| Instant::now() >= at) {
            self.send_job(false);
        }
        let wake = match self.settle_at {
            Some(at) => at.min(self.next_poll),
            None => self.next_poll,
        };
        event_loop.set_control_flow(ControlFlow::WaitUntil(wake));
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

/// The screen size of the monitor the window is on.
fn screen_of(window: &Window) -> Option<(u32, u32)> {
    window.current_monitor().map(|m| (m.size().width, m.size().height))
}

/// True when both cameras look from the same place the same way.
fn same_view(a: &Camera, b: &Camera) -> bool {
    a.position == b.position && a.direction == b.direction && a.fov_degrees == b.fov_degrees
}

/// The first move step: a twentieth of the camera's distance from the origin, at least 0.1.
fn initial_step(camera: &Camera) -> f64 {
    (camera.position.length() / 20.0).max(0.1)
}

/// The window's title: `minirt - showcase.rt - 12/100 samples - 3.4 s`, or
/// `... - starting` before the first frame, with ` - scene has errors` after
/// a broken reload. It starts with `minirt` and uses ASCII separators only,
/// so `xdotool search --name minirt` and similar tools find it.
fn window_title(scene_name: &str, progress: Option<(u32, u32, Duration)>, has_errors: bool) -> String {
    let mut title = format!("minirt - {scene_name}");
    match progress {
        Some((done, total, elapsed)) => {
            title.push_str(&format!(" - {done}/{total} samples - {:.1} s", elapsed.as_secs_f64()));
        }
        None => title.push_str(" - starting"),
    }
    if has_errors {
        title.push_str(" - scene has errors");
    }
    title
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_title_starts_with_minirt_and_is_ascii() {
        let progress = Some((12, 100, Duration::from_millis(3400)));
        assert_eq!(
            window_title("showcase.rt", progress, false),
            "minirt - showcase.rt - 12/100 samples - 3.4 s"
        );
        assert_eq!(
            window_title("showcase.rt", None, false),
            "minirt - showcase.rt - starting"
        );
        let broken = window_title("showcase.rt", progress, true);
        assert_eq!(
            broken,
            "minirt - showcase.rt - 12/100 samples - 3.4 s - scene has errors"
        );
        assert!(broken.is_ascii());
    }
}

//! The window and its event loop (winit's `ApplicationHandler`): starts the
//! render thread, turns window events into actions (`input`) and jobs for
//! the render thread (`worker`), draws its frames with softbuffer
//! (`display`), and asks `reload` whether the scene changed on disk (when
//! the file watch wakes it, or when it is time to poll).

use crate::console::say;
use crate::display::{blit, fit_window};
use crate::input::{key_action, wheel_action, Action, Drag};
use crate::motion_stats::MotionStats;
use crate::navigation::Navigator;
use crate::reload::{Outcome, Reloader};
use crate::snapshot::save;
use crate::title::window_title;
use crate::worker::{self, Frame, Job};
use crate::{ViewError, ViewOptions};
use minirt::render::RenderSettings;
use minirt::scene::{RenderMode, Scene};
use std::num::NonZeroU32;
use std::rc::Rc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::ModifiersState;
use winit::window::{Window, WindowId};

/// How long after the last move the full accumulation starts.
const SETTLE_DELAY: Duration = Duration::from_millis(150);

/// Why another thread woke the event loop up.
#[derive(Debug, Clone, Copy)]
enum Wake {
    /// The render thread published a frame.
    FrameReady,
    /// The file watch saw the scene's files change.
    FilesChanged,
}

type Surface = softbuffer::Surface<Rc<Window>, Rc<Window>>;

struct App {
    options: ViewOptions,
    navigator: Navigator,
    settings: RenderSettings,
    /// The mode M switched to, kept over reloads (`None`: the scene's or `--mode`'s).
    chosen_mode: Option<RenderMode>,
    has_errors: bool,
    reloader: Reloader,
    settle_at: Option<Instant>,
    window: Option<Rc<Window>>,
    surface: Option<Surface>,
    jobs: Sender<Job>,
    newest: Arc<AtomicU64>,
    frame: Arc<Mutex<Option<Frame>>>,
    pending_scene: Option<Box<Scene>>,
    drag: Drag,
    modifiers: ModifiersState,
    announced: u64,
    motion: MotionStats,
    error: Option<ViewError>,
}

/// Opens the window; returns when it is closed.
pub fn run(options: ViewOptions) -> Result<(), ViewError> {
    let built = std::panic::catch_unwind(|| EventLoop::<Wake>::with_user_event().build());
    let event_loop = match built {
        Ok(Ok(event_loop)) => event_loop,
        Ok(Err(error)) => return Err(ViewError::NoDisplay(error.to_string())),
        Err(_) => return Err(ViewError::NoDisplay("the window system could not be started".into())),
    };
    let proxy = event_loop.create_proxy();
    let files_proxy = event_loop.create_proxy();
    let files_changed = Box::new(move || {
        let _ = files_proxy.send_event(Wake::FilesChanged);
    });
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
                    let _ = proxy.send_event(Wake::FrameReady);
                }),
            )
        })
    };
    let mut app = App::new(options, jobs, newest.clone(), frame, files_changed);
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
    fn new(
        options: ViewOptions,
        jobs: Sender<Job>,
        newest: Arc<AtomicU64>,
        frame: Arc<Mutex<Option<Frame>>>,
        files_changed: crate::watch::Wake,
    ) -> App {
        let scene = options.scene.clone();
        let settings = (options.settings_for)(&scene);
        App {
            navigator: Navigator::new(scene.camera().clone()),
            settings,
            chosen_mode: None,
            has_errors: false,
            reloader: Reloader::new(&options.scene_path, &scene, files_changed),
            settle_at: None,
            window: None,
            surface: None,
            jobs,
            newest,
            frame,
            pending_scene: Some(Box::new(scene)),
            drag: Drag::default(),
            modifiers: ModifiersState::empty(),
            announced: 0,
            motion: MotionStats::default(),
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
            camera: self.navigator.camera().clone(),
            settings: self.settings,
            moving,
        };
        let _ = self.jobs.send(job);
        self.settle_at = moving.then(|| Instant::now() + SETTLE_DELAY);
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
        window.set_title(&window_title(
            &self.scene_name(),
            self.settings.mode,
            progress,
            self.has_errors,
        ));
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
                say(format_args!(
                    "converged: {} samples in {:.2} s",
                    samples,
                    elapsed.as_secs_f64()
                ));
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
        let shown = match self.frame.lock().unwrap_or_else(PoisonError::into_inner).as_ref() {
            Some(frame) => {
                blit(&frame.film, &mut buffer, width.get(), height.get());
                (frame.samples_done == 0).then_some((frame.generation, frame.elapsed))
            }
            None => {
                buffer.fill(0);
                None
            }
        };
        if buffer.present().is_ok() && self.settle_at.is_some() {
            if let Some((generation, render_time)) = shown {
                self.motion.drawn(generation, render_time, Instant::now());
            }
        }
    }

    /// Writes the current picture as `<scene stem>.png` in the working
    /// directory, or `<scene stem>-2.png`, … when that name is taken.
    fn save(&self) {
        let film = match self.frame.lock().unwrap_or_else(PoisonError::into_inner).as_ref() {
            Some(frame) => frame.film.clone(),
            None => {
                eprintln!("nothing to save yet");
                return;
            }
        };
        let folder = std::env::current_dir().unwrap_or_default();
        match save(&film, &folder, &self.options.scene_path) {
            Ok(path) => say(format_args!("saved {}", path.display())),
            Err(error) => eprintln!("error: {error}"),
        }
    }

    /// Reloads the scene when its files changed.
    fn check_files(&mut self) {
        match self.reloader.check(Instant::now(), &self.options.reload) {
            Outcome::Unchanged => {}
            Outcome::Reloaded(scene) => self.show_reloaded(scene),
            Outcome::Broken => {
                self.has_errors = true;
                self.update_title();
            }
        }
    }

    /// Switches to a reloaded scene (and its camera when the `C` line changed).
    fn show_reloaded(&mut self, scene: Box<Scene>) {
        self.has_errors = false;
        self.navigator.adopt(scene.camera().clone());
        let mut settings = (self.options.settings_for)(&scene);
        if let Some(mode) = self.chosen_mode {
            settings.mode = mode;
        }
        if (settings.width, settings.height) != (self.settings.width, self.settings.height) {
            if let Some(window) = &self.window {
                let (w, h) = fit_window((settings.width, settings.height), screen_of(window));
                let _ = window.request_inner_size(PhysicalSize::new(w, h));
            }
        }
        self.settings = settings;
        self.pending_scene = Some(scene);
        self.send_job(false);
    }

    fn act(&mut self, event_loop: &ActiveEventLoop, action: Action) {
        match action {
            Action::Quit => event_loop.exit(),
            Action::Save => self.save(),
            Action::PrintCamera => say(crate::c_line::c_line(self.navigator.camera())),
            Action::ScaleStep(factor) => say(format_args!("step {}", self.navigator.scale_step(factor))),
            Action::ResetCamera => {
                self.navigator.reset();
                self.send_job(false);
            }
            Action::SwitchMode => {
                let mode = match self.settings.mode {
                    RenderMode::Classic => RenderMode::Path,
                    RenderMode::Path => RenderMode::Classic,
                };
                self.chosen_mode = Some(mode);
                self.settings.mode = mode;
                say(format_args!("{} mode", mode.name()));
                self.send_job(false);
                self.update_title();
            }
            Action::Move { forward, right, up } => {
                self.navigator.go(forward, right, up);
                self.send_job(true);
            }
            Action::Turn { yaw, pitch } => {
                self.navigator.turn(yaw, pitch);
                self.send_job(true);
            }
        }
    }
}

impl ApplicationHandler<Wake> for App {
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
            .with_title(window_title(&self.scene_name(), self.settings.mode, None, false))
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

    fn user_event(&mut self, _event_loop: &ActiveEventLoop, event: Wake) {
        match event {
            Wake::FrameReady => self.on_frame(),
            Wake::FilesChanged => self.check_files(),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let action = match event {
            WindowEvent::CloseRequested => Some(Action::Quit),
            WindowEvent::RedrawRequested => {
                self.redraw();
                None
            }
            WindowEvent::Resized(_) => {
                if let Some(window) = &self.window {
                    window.request_redraw();
                }
                None
            }
            WindowEvent::ModifiersChanged(modifiers) => {
                self.modifiers = modifiers.state();
                None
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                key_action(&event.logical_key, self.modifiers.control_key())
            }
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => {
                self.drag.button(state == ElementState::Pressed);
                None
            }
            WindowEvent::CursorMoved { position, .. } => self.drag.cursor_moved(position.x, position.y),
            WindowEvent::MouseWheel { delta, .. } => wheel_action(delta),
            _ => None,
        };
        if let Some(action) = action {
            self.act(event_loop, action);
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        self.check_files();
        if self.settle_at.is_some_and(|at| Instant::now() >= at) {
            if let Some(report) = self.motion.finish().filter(|_| self.options.stats) {
                say(report);
            }
            self.send_job(false);
        }
        let wake = match (self.settle_at, self.reloader.next_poll()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        event_loop.set_control_flow(wake.map_or(ControlFlow::Wait, ControlFlow::WaitUntil));
    }
}

/// The screen size of the monitor the window is on.
fn screen_of(window: &Window) -> Option<(u32, u32)> {
    window.current_monitor().map(|m| (m.size().width, m.size().height))
}

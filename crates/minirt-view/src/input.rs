//! The viewer's bindings: keys, left-button drags and the wheel turned into
//! [`Action`]s. No window state lives here, so every binding is tested
//! without opening a window.

use winit::event::MouseScrollDelta;
use winit::keyboard::{Key, NamedKey};

/// Degrees turned per arrow press.
const ARROW_DEGREES: f64 = 3.0;
/// Degrees turned per pixel of mouse drag.
const DRAG_DEGREES_PER_PIXEL: f64 = 0.2;
/// Pixels of a touchpad scroll that count as one wheel line.
const PIXELS_PER_WHEEL_LINE: f64 = 40.0;
/// How much `+` and `-` scale the move step.
const STEP_FACTOR: f64 = 1.5;

/// What the user asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action {
    /// Close the window (Escape).
    Quit,
    /// Move by this many steps along the view, the image's right and world up.
    Move {
        /// Steps along the viewing direction.
        forward: f64,
        /// Steps to the right of the image.
        right: f64,
        /// Steps along world +Y.
        up: f64,
    },
    /// Turn by degrees to the right and up.
    Turn {
        /// Degrees to the right, about world +Y.
        yaw: f64,
        /// Degrees up.
        pitch: f64,
    },
    /// Multiply the move step by this factor.
    ScaleStep(f64),
    /// Go back to the scene's camera.
    ResetCamera,
    /// Print the camera as a `C` line.
    PrintCamera,
    /// Save the picture as a PNG.
    Save,
    /// Switch between classic and path mode (M).
    SwitchMode,
}

/// A move of `forward`, `right` and `up` steps.
fn go(forward: f64, right: f64, up: f64) -> Option<Action> {
    Some(Action::Move { forward, right, up })
}

/// A turn of `yaw` and `pitch` degrees.
fn turn(yaw: f64, pitch: f64) -> Option<Action> {
    Some(Action::Turn { yaw, pitch })
}

/// The action of a pressed key (`control` when a Control key is held).
pub fn key_action(key: &Key, control: bool) -> Option<Action> {
    match key {
        Key::Named(NamedKey::Escape) => Some(Action::Quit),
        Key::Named(NamedKey::ArrowLeft) => turn(-ARROW_DEGREES, 0.0),
        Key::Named(NamedKey::ArrowRight) => turn(ARROW_DEGREES, 0.0),
        Key::Named(NamedKey::ArrowUp) => turn(0.0, ARROW_DEGREES),
        Key::Named(NamedKey::ArrowDown) => turn(0.0, -ARROW_DEGREES),
        Key::Named(NamedKey::Space) => go(0.0, 0.0, 1.0),
        Key::Named(NamedKey::Shift) => go(0.0, 0.0, -1.0),
        Key::Character(text) => match text.to_lowercase().as_str() {
            "s" if control => Some(Action::Save),
            "p" => Some(Action::Save),
            "w" => go(1.0, 0.0, 0.0),
            "s" => go(-1.0, 0.0, 0.0),
            "a" => go(0.0, -1.0, 0.0),
            "d" => go(0.0, 1.0, 0.0),
            "q" => go(0.0, 0.0, -1.0),
            "e" => go(0.0, 0.0, 1.0),
            "+" | "=" => Some(Action::ScaleStep(STEP_FACTOR)),
            "-" | "_" => Some(Action::ScaleStep(1.0 / STEP_FACTOR)),
            "r" => Some(Action::ResetCamera),
            "c" => Some(Action::PrintCamera),
            "m" => Some(Action::SwitchMode),
            _ => None,
        },
        _ => None,
    }
}

/// The action of a wheel or touchpad scroll: forward or back.
pub fn wheel_action(delta: MouseScrollDelta) -> Option<Action> {
    let lines = match delta {
        MouseScrollDelta::LineDelta(_, y) => f64::from(y),
        MouseScrollDelta::PixelDelta(position) => position.y / PIXELS_PER_WHEEL_LINE,
    };
    (lines != 0.0).then_some(Action::Move {
        forward: lines,
        right: 0.0,
        up: 0.0,
    })
}

/// Looking around by dragging with the left button held.
#[derive(Debug, Default)]
pub struct Drag {
    held: bool,
    last_cursor: Option<(f64, f64)>,
}

impl Drag {
    /// The left button went down (`true`) or up.
    pub fn button(&mut self, pressed: bool) {
        self.held = pressed;
    }

    /// The cursor is at `(x, y)` window pixels: a turn when the button is held and it moved.
    pub fn cursor_moved(&mut self, x: f64, y: f64) -> Option<Action> {
        let last = self.last_cursor.replace((x, y));
        let (last_x, last_y) = last.filter(|_| self.held)?;
        let (dx, dy) = (x - last_x, y - last_y);
        (dx != 0.0 || dy != 0.0).then_some(Action::Turn {
            yaw: dx * DRAG_DEGREES_PER_PIXEL,
            pitch: -dy * DRAG_DEGREES_PER_PIXEL,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use winit::dpi::PhysicalPosition;

    fn character(text: &str) -> Key {
        Key::Character(text.into())
    }

    #[test]
    fn m_switches_the_mode() {
        assert_eq!(key_action(&character("m"), false), Some(Action::SwitchMode));
        assert_eq!(key_action(&character("M"), false), Some(Action::SwitchMode));
    }

    #[test]
    fn ctrl_s_saves_and_s_alone_moves_back() {
        assert_eq!(key_action(&character("s"), true), Some(Action::Save));
        assert_eq!(key_action(&character("S"), true), Some(Action::Save));
        assert_eq!(key_action(&character("p"), false), Some(Action::Save));
        assert_eq!(key_action(&character("s"), false), go(-1.0, 0.0, 0.0));
    }

    #[test]
    fn keys_move_turn_and_scale_the_step() {
        assert_eq!(key_action(&character("W"), false), go(1.0, 0.0, 0.0));
        assert_eq!(key_action(&character("a"), false), go(0.0, -1.0, 0.0));
        assert_eq!(key_action(&Key::Named(NamedKey::Space), false), go(0.0, 0.0, 1.0));
        assert_eq!(key_action(&Key::Named(NamedKey::Shift), false), go(0.0, 0.0, -1.0));
        assert_eq!(key_action(&Key::Named(NamedKey::ArrowLeft), false), turn(-3.0, 0.0));
        assert_eq!(key_action(&character("="), false), Some(Action::ScaleStep(1.5)));
        assert_eq!(key_action(&character("-"), false), Some(Action::ScaleStep(1.0 / 1.5)));
        assert_eq!(key_action(&Key::Named(NamedKey::Escape), false), Some(Action::Quit));
        assert_eq!(key_action(&character("r"), false), Some(Action::ResetCamera));
        assert_eq!(key_action(&character("c"), false), Some(Action::PrintCamera));
        assert_eq!(key_action(&character("z"), false), None);
        assert_eq!(key_action(&Key::Named(NamedKey::Tab), false), None);
    }

    #[test]
    fn only_a_held_drag_turns() {
        let mut drag = Drag::default();
        assert_eq!(drag.cursor_moved(10.0, 10.0), None, "button up");
        drag.button(true);
        assert_eq!(drag.cursor_moved(20.0, 5.0), turn(2.0, 1.0));
        assert_eq!(drag.cursor_moved(20.0, 5.0), None, "no motion");
        drag.button(false);
        assert_eq!(drag.cursor_moved(40.0, 5.0), None);
    }

    #[test]
    fn the_wheel_moves_forward_and_back() {
        assert_eq!(wheel_action(MouseScrollDelta::LineDelta(0.0, 2.0)), go(2.0, 0.0, 0.0));
        let pixels = MouseScrollDelta::PixelDelta(PhysicalPosition::new(0.0, -80.0));
        assert_eq!(wheel_action(pixels), go(-2.0, 0.0, 0.0));
        assert_eq!(wheel_action(MouseScrollDelta::LineDelta(3.0, 0.0)), None);
    }
}

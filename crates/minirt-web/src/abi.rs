//! The functions the page calls, with the C ABI (`extern "C"`, numbers and
//! pointers into the module's memory only). Each is a thin wrapper over the
//! instance's [`Session`]: it reads its arguments out of memory, calls the
//! session, and leaves its answer in the result buffer ([`crate::buffer`]),
//! which the page reads with `minirt_result_ptr` / `minirt_result_len`.
//!
//! Status codes: `0` done; `1` a scene without errors (`check`, `load`);
//! `-1` refused, with a message (UTF-8) as the result.
//!
//! The protocol the page follows: `minirt_init` once; files with
//! `minirt_add_asset`; then `minirt_check` (the checker) or `minirt_load`
//! followed by `minirt_set_camera`, `minirt_set_mode`, `minirt_preview` and
//! `minirt_render_block` calls (a render worker). Text and sums are copied
//! into blocks from `minirt_alloc`, which the page gives back with
//! `minirt_free`.

use crate::buffer;
use crate::pixels::{rgba_of_sums, sums_from_bytes, sums_to_bytes};
use crate::Session;
use minirt::render::TileRect;
use minirt::scene::RenderMode;
use std::cell::RefCell;

thread_local! {
    static SESSION: RefCell<Session> = RefCell::new(Session::new());
}

/// Status: done.
pub const OK: i32 = 0;
/// Status: the scene has no error.
pub const SCENE_OK: i32 = 1;
/// Status: refused; the result is the reason.
pub const REFUSED: i32 = -1;

fn with_session<T>(work: impl FnOnce(&mut Session) -> T) -> T {
    SESSION.with(|session| work(&mut session.borrow_mut()))
}

/// Leaves `message` as the result and returns [`REFUSED`].
fn refuse(message: impl Into<String>) -> i32 {
    buffer::set_result(message.into().into_bytes());
    REFUSED
}

/// `len` bytes at `pointer`, or an empty slice for a null pointer.
///
/// # Safety
/// `pointer` must be null or point to `len` readable bytes of the module's memory.
unsafe fn bytes<'a>(pointer: *const u8, len: usize) -> &'a [u8] {
    if pointer.is_null() || len == 0 {
        return &[];
    }
    // SAFETY: the caller guarantees `len` readable bytes at `pointer`.
    unsafe { std::slice::from_raw_parts(pointer, len) }
}

/// Installs the panic hook ([`crate::panic`]). Call once after instantiating.
#[no_mangle]
pub extern "C" fn minirt_init() {
    crate::panic::install();
}

/// A zeroed block of `len` bytes of the module's memory, owned by the page.
#[no_mangle]
pub extern "C" fn minirt_alloc(len: usize) -> *mut u8 {
    buffer::alloc(len)
}

/// Gives back a block from [`minirt_alloc`].
///
/// # Safety
/// `pointer` and `len` must be those of one `minirt_alloc` call, not freed before.
#[no_mangle]
pub unsafe extern "C" fn minirt_free(pointer: *mut u8, len: usize) {
    // SAFETY: forwarded from the caller.
    unsafe { buffer::free(pointer, len) }
}

/// Where the last call's answer starts.
#[no_mangle]
pub extern "C" fn minirt_result_ptr() -> *const u8 {
    buffer::result_ptr()
}

/// The last call's answer's length in bytes.
#[no_mangle]
pub extern "C" fn minirt_result_len() -> usize {
    buffer::result_len()
}

/// Makes the message of the last panic the result (empty when none).
#[no_mangle]
pub extern "C" fn minirt_panic_message() {
    buffer::set_result(crate::panic::message().into_bytes());
}

/// Keeps the file named by the UTF-8 `name` with the given bytes (copied).
///
/// # Safety
/// Both pointers must point to that many readable bytes (or be null with length 0).
#[no_mangle]
pub unsafe extern "C" fn minirt_add_asset(name: *const u8, name_len: usize, data: *const u8, data_len: usize) -> i32 {
    // SAFETY: forwarded from the caller.
    let (name, data) = unsafe { (bytes(name, name_len), bytes(data, data_len)) };
    let Ok(name) = std::str::from_utf8(name) else {
        return refuse("a file name is not UTF-8");
    };
    with_session(|session| session.add_asset(name, data.to_vec()));
    OK
}

/// Forgets every file.
#[no_mangle]
pub extern "C" fn minirt_clear_assets() {
    with_session(Session::clear_assets);
}

/// Checks the UTF-8 scene `text`: the result is the JSON report
/// ([`crate::report::Report`]); [`SCENE_OK`] when it has no error, else [`OK`].
///
/// # Safety
/// `text` must point to `len` readable bytes (or be null with length 0).
#[no_mangle]
pub unsafe extern "C" fn minirt_check(text: *const u8, len: usize) -> i32 {
    // SAFETY: forwarded from the caller.
    read_scene(unsafe { bytes(text, len) }, |session, text| session.check(text))
}

/// Checks and loads the UTF-8 scene `text` for rendering (the previous
/// scene stays when it has errors); answers as [`minirt_check`].
///
/// # Safety
/// `text` must point to `len` readable bytes (or be null with length 0).
#[no_mangle]
pub unsafe extern "C" fn minirt_load(text: *const u8, len: usize) -> i32 {
    // SAFETY: forwarded from the caller.
    read_scene(unsafe { bytes(text, len) }, |session, text| session.load(text))
}

fn read_scene(text: &[u8], read: impl FnOnce(&mut Session, &str) -> crate::report::Report) -> i32 {
    let Ok(text) = std::str::from_utf8(text) else {
        return refuse("the scene text is not UTF-8");
    };
    let report = with_session(|session| read(session, text));
    buffer::set_result(report.to_json());
    if report.ok {
        SCENE_OK
    } else {
        OK
    }
}

/// Renders the loaded scene from a camera at (`px`, `py`, `pz`) looking
/// along (`dx`, `dy`, `dz`), from now on.
#[no_mangle]
pub extern "C" fn minirt_set_camera(px: f64, py: f64, pz: f64, dx: f64, dy: f64, dz: f64) -> i32 {
    match with_session(|session| session.set_camera([px, py, pz], [dx, dy, dz])) {
        Ok(()) => OK,
        Err(message) => refuse(message),
    }
}

/// Renders from now on in mode `mode`: `0` the scene's (path mode when it
/// has a `PT` line), `1` classic, `2` path — `minirt render --mode`.
#[no_mangle]
pub extern "C" fn minirt_set_mode(mode: u32) -> i32 {
    let mode = match mode {
        0 => None,
        1 => Some(RenderMode::Classic),
        2 => Some(RenderMode::Path),
        other => return refuse(format!("mode {other} is not 0 (the scene's), 1 (classic) or 2 (path)")),
    };
    with_session(|session| session.set_mode(mode));
    OK
}

/// Adds samples `first..end` of the `width × height` block at (`x`, `y`) to
/// the sums at `sums` (`width × height × 3` little-endian `f32`, row-major,
/// updated in place); the result is the block's RGBA bytes for
/// `end` samples per pixel.
///
/// # Safety
/// `sums` must point to `width × height × 12` readable and writable bytes.
#[no_mangle]
pub unsafe extern "C" fn minirt_render_block(
    x: u32,
    y: u32,
    width: u32,
    height: u32,
    first: u32,
    end: u32,
    sums: *mut u8,
) -> i32 {
    let rect = TileRect { x, y, width, height };
    let len = rect.pixel_count().saturating_mul(12);
    let Ok(len) = usize::try_from(len) else {
        return refuse("the block is too large");
    };
    if sums.is_null() {
        return refuse("no sums were given");
    }
    // SAFETY: the caller guarantees `len` readable and writable bytes at `sums`.
    let sum_bytes = unsafe { std::slice::from_raw_parts_mut(sums, len) };
    let mut colors = sums_from_bytes(sum_bytes);
    let rendered = with_session(|session| {
        session.render_block(rect, first..end, &mut colors)?;
        session.encoding()
    });
    match rendered {
        Ok(encoding) => {
            sums_to_bytes(&colors, sum_bytes);
            buffer::set_result(rgba_of_sums(width, height, &colors, end, encoding));
            OK
        }
        Err(message) => refuse(message),
    }
}

/// The coarse preview, one pixel per `block × block` ([`Session::preview`]):
/// the result is its RGBA bytes, `ceil(width / block) × ceil(height / block)`.
#[no_mangle]
pub extern "C" fn minirt_preview(block: u32) -> i32 {
    match with_session(|session| session.preview(block)) {
        Ok((_, _, rgba)) => {
            buffer::set_result(rgba);
            OK
        }
        Err(message) => refuse(message),
    }
}

/// The hover at UTF-16 offset `at` of the UTF-8 scene `text`: the result is
/// `null` or `{from, to, markdown}` as JSON ([`crate::editing::HoverAnswer`]).
///
/// # Safety
/// `text` must point to `len` readable bytes (or be null with length 0).
#[no_mangle]
pub unsafe extern "C" fn minirt_hover(text: *const u8, len: usize, at: usize) -> i32 {
    // SAFETY: forwarded from the caller.
    let Ok(text) = std::str::from_utf8(unsafe { bytes(text, len) }) else {
        return refuse("the scene text is not UTF-8");
    };
    let answer = crate::editing::hover_at(text, at);
    buffer::set_result(serde_json::to_vec(&answer).unwrap_or_default());
    OK
}

/// The completions at UTF-16 offset `at` of the UTF-8 scene `text`, file
/// paths among the files held: the result is a JSON list
/// ([`crate::editing::CompletionAnswer`]).
///
/// # Safety
/// `text` must point to `len` readable bytes (or be null with length 0).
#[no_mangle]
pub unsafe extern "C" fn minirt_complete(text: *const u8, len: usize, at: usize) -> i32 {
    // SAFETY: forwarded from the caller.
    let Ok(text) = std::str::from_utf8(unsafe { bytes(text, len) }) else {
        return refuse("the scene text is not UTF-8");
    };
    let answer = with_session(|session| crate::editing::complete_at(text, at, session.asset_names()));
    buffer::set_result(serde_json::to_vec(&answer).unwrap_or_default());
    OK
}

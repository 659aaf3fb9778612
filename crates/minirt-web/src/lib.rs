//! # minirt-web
//!
//! The browser build of minirt: the library compiled to
//! `wasm32-unknown-unknown` (without its `parallel` and `exr` features) as a
//! plain `cdylib` whose few `extern "C"` functions the page in `web/` calls
//! from its Web Workers. No `wasm-bindgen`: the page instantiates the
//! `.wasm` with `WebAssembly.instantiate`, copies bytes in and out of the
//! module's memory, and reads answers as JSON (docs/architecture.md says
//! why).
//!
//! - [`session`]: the state of one wasm instance (its files in memory, its
//!   prepared scene) and everything it does, in safe Rust that the native
//!   tests call directly.
//! - [`report`]: what checking or loading a scene answers, as JSON: the
//!   diagnostics with the editor's offsets, and the scene's size, samples
//!   and camera.
//! - [`editing`]: hover and completion for the page's editor, from the
//!   same element docs and editor crate as `minirt lsp`.
//! - [`pixels`]: running sums to and from the page's `Float32Array`s, and
//!   to the canvas's RGBA bytes through the library's own conversion.
//! - [`abi`]: the exported functions, thin wrappers over a session.
//! - [`buffer`]: memory the page asks for, and the answer of the last call.
//! - [`panic`]: a panic's message kept for the page (a panic stops the
//!   instance; the page starts a new worker).
//!
//! Every pixel comes from the library's kernel, `minirt::render_block`, and
//! becomes a byte through `minirt::Film::from_sums` and `Film::to_rgb8`,
//! as in `minirt render`; so a converged picture is the command's bytes.

pub mod abi;
pub mod buffer;
pub mod editing;
pub mod panic;
pub mod pixels;
pub mod report;
pub mod session;

pub use session::Session;

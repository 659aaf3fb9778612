//! # minirt
//!
//! A fast, exact CPU ray tracer for `.rt` scene files (the 42-school miniRT
//! format with its common extensions). The library never prints and never
//! exits: it returns values and typed errors, and front ends present them.
//!
//! The pipeline has four stages:
//! `text ─parse→ SceneDesc ─resolve→ Scene ─prepare→ PreparedScene ─render→ Film`.

pub mod diagnostic;
pub mod format;
pub mod geometry;
pub mod io;
pub mod render;
pub mod scene;

pub use diagnostic::{Diagnostic, DiagnosticKind, SceneError, Severity, Span};
pub use io::{encode, ImageFormat};
pub use render::{render, Film, PreparedScene, RenderSettings};
pub use scene::Scene;

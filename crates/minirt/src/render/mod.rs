//! The prepare and render stages: `Scene` → `PreparedScene` → `Film`.

pub mod texturing;

//! The library's integration tests, in one test binary (one link instead of
//! ten): each module is one subject, named after what it checks.

mod common;

mod bvh_vs_linear;
mod bvh_widths;
mod classic_extensions;
mod determinism;
mod element_docs;
mod example_scenes;
mod golden;
mod layers;
mod lights_on_surfaces;
mod meshes;
mod parse_errors;
mod path_mode;
mod peer_scenes;
mod progressive;
mod reintersection;
mod robustness;
mod spans;
mod textures;

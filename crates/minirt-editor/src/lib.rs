//! # minirt-editor
//!
//! What an editor shows of a `.rt` scene, computed from its text with the
//! minirt library's own lexer, element docs, parser and resolver, and
//! answered in byte ranges of the text: no protocol and no I/O but the
//! [`AssetLoader`](minirt::AssetLoader) and [`FileNames`] the caller gives.
//! `minirt lsp` (crate `minirt-lsp`) turns these answers into the Language
//! Server Protocol; the playground (`minirt-web`) into JSON for its editor.
//!
//! - [`analysis`]: the text cut into element lines, fields matched with
//!   their docs, names defined and used — what the rest works on.
//! - [`check`]: the diagnostics `minirt check` gives.
//! - [`hover`], with [`markdown`]: docs of an identifier, a field or a name.
//! - [`completion`], with [`files`]: identifiers as snippets, names in
//!   their slots, file paths.
//! - [`names`]: definition, references and rename of material and texture names.
//! - [`symbols`]: the outline.
//! - [`colors`]: color fields and what a color picker writes back.
//! - [`fixes`]: the quick fixes diagnostics propose.
//! - [`format`]: formatting that changes blanks only.
//! - [`reference`]: the element tables of `docs/format.md`.
//!
//! ```
//! use minirt_editor::{analysis::Analysis, hover::hover};
//!
//! let analysis = Analysis::new("sp 0,0,0 2 255,0,0\n");
//! let shown = hover(&analysis, 9).expect("the diameter");
//! assert!(shown.markdown.starts_with("**sphere diameter — must be > 0**"));
//! ```

pub mod analysis;
pub mod check;
pub mod colors;
pub mod completion;
pub mod files;
pub mod fixes;
pub mod format;
pub mod hover;
pub mod markdown;
pub mod names;
pub mod reference;
pub mod symbols;

pub use analysis::Analysis;
pub use files::{DiskFiles, FileNames, NameList};

//! Loading the OBJ models of `mesh` lines: from the [`AssetLoader`], read
//! in pieces (a well-formed model's text is never held whole) or, when that
//! fails, whole by [`read_obj`], once per file however many lines use it; the
//! problems said at the right place: a missing file at the line's path, a
//! malformed model at `FILE.obj:LINE:COL` with a note at the `mesh` line
//! (once per file), faces without area as one warning per `mesh` line.

use super::assets::AssetLoader;
use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics, OtherFile, Span, Spanned};
use crate::mesh::{read_obj, read_well_formed_obj, ObjError, ObjModel};
use std::collections::HashMap;
use std::sync::Arc;

/// What became of one model file.
#[derive(Clone)]
enum Outcome {
    Read(Arc<ObjModel>),
    /// It could not be had; the message says why (not found, unreadable).
    Missing(String),
    /// It was read but is not a valid model; said once, at the first line naming it.
    Malformed,
}

/// Models read so far, by written and by resolved path.
pub struct ModelCache<'l> {
    loader: &'l dyn AssetLoader,
    by_written: HashMap<String, Outcome>,
    by_resolved: HashMap<String, Outcome>,
}

impl<'l> ModelCache<'l> {
    /// An empty cache reading through `loader`.
    pub fn new(loader: &'l dyn AssetLoader) -> Self {
        ModelCache {
            loader,
            by_written: HashMap::new(),
            by_resolved: HashMap::new(),
        }
    }

    /// The model of the `mesh` line at `line` naming `path`, or `None` after
    /// reporting why there is none.
    pub fn get(&mut self, path: Spanned<&str>, line: Span, diagnostics: &mut Diagnostics) -> Option<Arc<ObjModel>> {
        let outcome = match self.by_written.get(path.value) {
            Some(known) => known.clone(),
            None => {
                let outcome = self.load(path.value, line, diagnostics);
                self.by_written.insert(path.value.to_string(), outcome.clone());
                outcome
            }
        };
        match outcome {
            Outcome::Read(model) => {
                if model.triangles.is_empty() {
                    diagnostics.push(
                        Diagnostic::error(
                            DiagnosticKind::MalformedModel,
                            Some(path.span),
                            format!("mesh model `{}` has no faces to render", path.value),
                        )
                        .with_help("a model needs `f` lines joining its `v` vertices into faces with an area"),
                    );
                    return None;
                }
                if model.degenerate > 0 {
                    diagnostics.push(degenerate_warning(path, &model));
                }
                Some(model)
            }
            Outcome::Missing(why) => {
                diagnostics.push(
                    Diagnostic::error(
                        DiagnosticKind::Asset,
                        Some(path.span),
                        format!("mesh model file `{}`: {why}", path.value),
                    )
                    .with_help("the path is looked up beside the scene file, then in the working directory"),
                );
                None
            }
            Outcome::Malformed => None,
        }
    }

    fn load(&mut self, path: &str, line: Span, diagnostics: &mut Diagnostics) -> Outcome {
        let opened = match self.loader.open(path) {
            Ok(opened) => opened,
            Err(why) => return Outcome::Missing(why),
        };
        if let Some(known) = self.by_resolved.get(&opened.resolved) {
            return known.clone();
        }
        let resolved = opened.resolved;
        let outcome = match read_well_formed_obj(opened.reader) {
            Some(model) => Outcome::Read(Arc::new(model)),
            None => self.read_whole(path, &resolved, line, diagnostics),
        };
        self.by_resolved.insert(resolved, outcome.clone());
        outcome
    }

    /// A model that is not well formed, or could not be read to its end in
    /// pieces: read whole by the line reader, which says where and what.
    fn read_whole(&self, path: &str, resolved: &str, line: Span, diagnostics: &mut Diagnostics) -> Outcome {
        let asset = match self.loader.load(path) {
            Ok(asset) => asset,
            Err(why) => return Outcome::Missing(why),
        };
        match read_obj(&asset.bytes) {
            Ok(model) => Outcome::Read(Arc::new(model)),
            Err(error) => {
                diagnostics.push(malformed(error, resolved, line));
                Outcome::Malformed
            }
        }
    }
}

/// The error of a malformed model, at its own line with a note at the `mesh` line.
fn malformed(error: ObjError, file: &str, line: Span) -> Diagnostic {
    let mut diagnostic = Diagnostic::error(
        DiagnosticKind::MalformedModel,
        Some(Span::new(error.line, error.column, error.len)),
        error.message,
    )
    .in_file(OtherFile {
        name: file.to_string(),
        line_text: error.line_text,
    })
    .with_note(Some(line), "in the model read by this `mesh` line");
    diagnostic.help = error.help;
    diagnostic
}

/// The one warning of a `mesh` line whose model had faces without area.
fn degenerate_warning(path: Spanned<&str>, model: &ObjModel) -> Diagnostic {
    let count = model.degenerate;
    let first = model
        .first_degenerate_line
        .map_or(String::new(), |line| format!(" (the first on line {line})"));
    let faces = if count == 1 {
        "1 triangle without area was".to_string()
    } else {
        format!("{count} triangles without area were")
    };
    Diagnostic::warning(
        DiagnosticKind::DegenerateFaces,
        Some(path.span),
        format!("mesh model `{}`: {faces} left out{first}", path.value),
    )
    .with_help("faces whose corners are on one line cannot be seen; the rest of the model renders")
}

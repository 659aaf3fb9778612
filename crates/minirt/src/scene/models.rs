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
use std::sync::{Arc, Weak};

/// What became of one model file.
#[derive(Clone)]
enum Outcome {
    Read(Arc<ObjModel>),
    /// It could not be had; the message says why (not found, unreadable).
    Missing(String),
    /// It was read but is not a valid model; said once, at the first line naming it.
    Malformed,
}

/// Models read so far, by written and by resolved path. A model is given
/// away with its last use (by written path): the cache then holds it no
/// more, so the last `mesh` line naming a model moves its arrays into the
/// scene's mesh instead of copying them.
pub struct ModelCache<'l> {
    loader: &'l dyn AssetLoader,
    by_written: HashMap<String, Outcome>,
    /// Outcomes by the path read; a model only while a written path holds it.
    by_resolved: HashMap<String, Resolved>,
    /// How many `mesh` lines name each written path and have not asked yet.
    uses_left: HashMap<String, usize>,
}

/// What became of one model file, as the cache keeps it by resolved path.
enum Resolved {
    Read(Weak<ObjModel>),
    Other(Outcome),
}

impl<'l> ModelCache<'l> {
    /// An empty cache reading through `loader` for the `mesh` lines naming
    /// `written` (one path per line).
    pub fn new<'p>(loader: &'l dyn AssetLoader, written: impl IntoIterator<Item = &'p str>) -> Self {
        let mut uses_left = HashMap::new();
        for path in written {
            *uses_left.entry(path.to_string()).or_insert(0) += 1;
        }
        ModelCache {
            loader,
            by_written: HashMap::new(),
            by_resolved: HashMap::new(),
            uses_left,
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
        if let Some(left) = self.uses_left.get_mut(path.value) {
            *left = left.saturating_sub(1);
            if *left == 0 {
                self.by_written.remove(path.value);
            }
        }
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
        match self.by_resolved.get(&opened.resolved) {
            Some(Resolved::Other(known)) => return known.clone(),
            Some(Resolved::Read(model)) => {
                if let Some(model) = model.upgrade() {
                    return Outcome::Read(model);
                }
                // Given away already: read again.
            }
            None => {}
        }
        let resolved = opened.resolved;
        let outcome = match read_well_formed_obj(opened.reader) {
            Some(model) => Outcome::Read(Arc::new(model)),
            None => self.read_whole(path, &resolved, line, diagnostics),
        };
        let kept = match &outcome {
            Outcome::Read(model) => Resolved::Read(Arc::downgrade(model)),
            other => Resolved::Other(other.clone()),
        };
        self.by_resolved.insert(resolved, kept);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::MemoryLoader;

    const MODEL: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";

    #[test]
    fn the_last_line_naming_a_model_gets_it_for_itself() {
        let loader: MemoryLoader = [("m.obj", MODEL)].into_iter().collect();
        let mut diagnostics = Diagnostics::new();
        let mut models = ModelCache::new(&loader, ["m.obj", "./m.obj", "m.obj"]);
        let line = Span::new(1, 1, 4);
        let path = |value| Spanned::new(value, Span::new(1, 6, 5));
        let first = models.get(path("m.obj"), line, &mut diagnostics).expect("read");
        assert_eq!(Arc::strong_count(&first), 2, "kept for the third line");
        let second = models
            .get(path("./m.obj"), line, &mut diagnostics)
            .expect("the same file");
        assert!(Arc::ptr_eq(&first, &second), "read once for both written paths");
        assert_eq!(Arc::strong_count(&second), 3, "./m.obj's only use: not kept for it");
        drop((first, second));
        let last = models.get(path("m.obj"), line, &mut diagnostics).expect("read");
        assert_eq!(Arc::strong_count(&last), 1, "given away with its last use");
        assert_eq!(last.triangles, vec![[0, 1, 2]]);
        let again = models.get(path("m.obj"), line, &mut diagnostics).expect("read again");
        assert_eq!(again, last, "a use beyond the count reads the file again");
        assert_eq!(diagnostics.error_count(), 0);
    }
}

//! The parse stage: `.rt` text → [`SceneDesc`], purely syntactic, every field
//! with its span, every error collected (never only the first).
//!
//! - [`lexer`]: lines, comments, blank-separated fields, character columns.
//! - [`fields`]: the typed field readers (Number, integer, V3, RGB, Name, Path).
//! - `reader`: reads one line's fields in order and reports what is wrong.
//! - `scene_wide`, `objects`, `appearance`: one function per identifier,
//!   each documenting its `.rt` line.
//! - [`desc`]: the [`SceneDesc`] they fill, with its [`Rgb`] colors.
//! - `chunked`: a large text read in chunks of lines on all threads, each
//!   chunk into a `SceneDesc` of its own, put together in file order by
//!   `desc_append` exactly as one thread reads on (the same elements,
//!   spans, `tr` runs and diagnostics).
//! - [`elements`]: the element docs (`element_table`): every identifier's
//!   fields with their kinds, rules, defaults and meanings. The readers
//!   name fields from it; editors and `docs/format.md` describe the format
//!   from it.
//!
//! The stage stands alone: it imports only [`crate::diagnostic`], so a
//! tool that wants the syntax of a scene and no more (an editor, a
//! formatter) calls [`parse`] without resolving anything:
//!
//! ```
//! use minirt::diagnostic::Diagnostics;
//!
//! let mut diagnostics = Diagnostics::new();
//! let desc = minirt::format::parse("A 0.2 255,255,255\nsph 0,0,0 1 255,0,0\n", &mut diagnostics);
//! assert_eq!(desc.ambients.len(), 1);
//! assert_eq!(diagnostics.len(), 1, "the unknown identifier `sph`");
//! ```

pub mod desc;
pub mod elements;
pub mod fields;
pub mod identifiers;
pub mod lexer;

mod appearance;
mod chunked;
mod desc_append;
mod element_table;
mod objects;
mod reader;
mod rgb;
mod scene_wide;

/// The same type as [`crate::diagnostic::Spanned`], kept at its former path.
pub use crate::diagnostic::Spanned;
pub use desc::SceneDesc;
pub use rgb::Rgb;

use crate::diagnostic::{Diagnostic, DiagnosticKind, Diagnostics};
use desc::Unreadable;
use identifiers::Element;
use reader::LineReader;

/// What an element function returns: `Ok` when the element was stored,
/// `Err(name)` when the line had errors (with the name it defines, if readable).
type ElementResult<'a> = Result<(), Option<&'a str>>;

/// Parses scene `text` into its elements. Problems are appended to
/// `diagnostics`; elements with problems are left out of the result (and
/// listed in [`SceneDesc::unreadable`]). A large text is read in chunks of
/// lines on all threads (`chunked`), with the same result as
/// [`parse_lines`] gives.
pub fn parse<'a>(text: &'a str, diagnostics: &mut Diagnostics) -> SceneDesc<'a> {
    chunked::parse(text, diagnostics)
}

/// [`parse`] line by line on the calling thread, whatever the text's size.
pub fn parse_lines<'a>(text: &'a str, diagnostics: &mut Diagnostics) -> SceneDesc<'a> {
    let mut desc = SceneDesc::default();
    read_lines(lexer::lines(text), &mut desc, diagnostics);
    desc
}

/// Reads `lines` in order into `desc`, appending their problems to `diagnostics`.
fn read_lines<'a>(lines: lexer::Lines<'a>, desc: &mut SceneDesc<'a>, diagnostics: &mut Diagnostics) {
    for line in lines {
        read_line(line, desc, diagnostics);
    }
}

/// Reads one element-bearing line into `desc`.
fn read_line<'a>(line: lexer::Line<'a>, desc: &mut SceneDesc<'a>, diagnostics: &mut Diagnostics) {
    desc.element_lines += 1;
    let mut fields = line.fields();
    let Some(first) = fields.next() else { return };
    let Some(identifier) = identifiers::find(first.text) else {
        diagnostics.push(unknown_identifier(first.text, first.span));
        return;
    };
    let reader = LineReader::new(fields, first.span, identifier, diagnostics);
    let span = first.span;
    let result = match identifier.element {
        Element::Ambient => scene_wide::ambient(reader, span, desc),
        Element::Camera => scene_wide::camera(reader, span, desc, false),
        Element::OldCamera => scene_wide::camera(reader, span, desc, true),
        Element::Light => scene_wide::light(reader, span, desc),
        Element::Resolution => scene_wide::resolution(reader, span, desc),
        Element::PathMode => scene_wide::path_mode(reader, span, desc),
        Element::DepthOfField => scene_wide::depth_of_field(reader, span, desc),
        Element::Sphere => objects::sphere(reader, span, desc),
        Element::Plane => objects::plane(reader, span, desc),
        Element::Cylinder => objects::cylinder(reader, span, desc),
        Element::Cone => objects::cone(reader, span, desc),
        Element::Triangle => objects::triangle(reader, span, desc),
        Element::Square => objects::square(reader, span, desc),
        Element::Mesh => objects::mesh(reader, span, desc),
        Element::Material => appearance::material(reader, span, desc),
        Element::AdvancedMaterial => appearance::advanced_material(reader, span, desc),
        Element::PhysicalMaterial => appearance::physical_material(reader, span, desc),
        Element::ImageTexture => appearance::image_texture(reader, span, desc),
        Element::CheckerTexture => appearance::checker_texture(reader, span, desc),
        Element::UvCheckerTexture => appearance::uv_checker_texture(reader, span, desc),
        Element::BumpMap => appearance::bump_map(reader, span, desc),
    };
    if let Err(name) = result {
        desc.unreadable.push(Unreadable {
            element: identifier.element,
            name,
            line: span.line,
        });
    }
}

/// The error for a line starting with an identifier the format does not know.
fn unknown_identifier(text: &str, span: crate::diagnostic::Span) -> Diagnostic {
    let diagnostic = Diagnostic::error(
        DiagnosticKind::UnknownIdentifier,
        Some(span),
        format!("unknown identifier `{}`", fields::shown(text)),
    );
    match identifiers::suggestion(text) {
        Some(known) => diagnostic.with_help(format!("did you mean `{known}`?")),
        None => diagnostic.with_help(
            "an element line starts with one of A C L R PT DOF sp pl cy co tr sq mesh M MA mat TF TC TUC B (or c, l of the older subject)",
        ),
    }
}

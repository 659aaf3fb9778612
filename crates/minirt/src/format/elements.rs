//! The element docs: what every identifier introduces and what each of its
//! fields is — the one description of the format that the parser takes its
//! field names from (in messages: "sphere diameter must be > 0"), that
//! editors show on hover and complete as snippets (`minirt lsp`, the
//! playground), and that `docs/format.md`'s element tables are generated
//! from. The table itself is in `element_table`; this file holds its types
//! and the texts made from them.

use super::identifiers::Element;

/// Which part of a scene an element belongs to (the sections of the docs
/// and of an editor's outline).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Group {
    /// The camera, lights, ambient light, picture size.
    SceneWide,
    /// Shapes and models.
    Object,
    /// Named materials.
    Material,
    /// Named textures and bump maps.
    Texture,
}

/// The two kinds of names a scene defines; textures and bump maps share one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Namespace {
    /// Defined by material lines, used in an object's first name slot.
    Material,
    /// Defined by texture and bump-map lines, used in the slots after it.
    Texture,
}

/// What kind of file a path field names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PathKind {
    /// A picture (PNG, JPEG, BMP, GIF, TGA, TIFF, WebP).
    Image,
    /// A Wavefront OBJ model.
    Model,
}

impl PathKind {
    /// The file name endings an editor offers for this kind (lower case).
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            PathKind::Image => &["png", "jpg", "jpeg", "bmp", "gif", "tga", "tif", "tiff", "webp"],
            PathKind::Model => &["obj"],
        }
    }
}

/// The kind of value a field holds (docs/format.md, "Lexical rules").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FieldKind {
    /// A Number.
    Number,
    /// An integer.
    Integer,
    /// A V3 point or size (`x,y,z`).
    Point,
    /// A V3 direction: each component in [−1, 1], not all zero, normalized.
    Direction,
    /// An RGB color (`r,g,b`, each 0..=255).
    Color,
    /// The name the line defines.
    Defines(Namespace),
    /// A name defined elsewhere in the file.
    Uses(Namespace),
    /// A file, looked up beside the scene, then in the working directory.
    Path(PathKind),
}

impl FieldKind {
    /// The kind as the docs name it ("Number", "V3 direction").
    pub fn word(self) -> &'static str {
        match self {
            FieldKind::Number => "Number",
            FieldKind::Integer => "integer",
            FieldKind::Point => "V3",
            FieldKind::Direction => "V3 direction",
            FieldKind::Color => "RGB",
            FieldKind::Defines(_) | FieldKind::Uses(_) => "Name",
            FieldKind::Path(PathKind::Image) => "Path (image)",
            FieldKind::Path(PathKind::Model) => "Path (OBJ model)",
        }
    }
}

/// The values a number field accepts (checked by the resolve stage).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bounds {
    /// Any value of its kind.
    Any,
    /// x > 0.
    Positive,
    /// 0 ≤ x ≤ 1.
    Unit,
    /// 0 < x ≤ the maximum.
    UpTo(f64),
    /// x ≥ the minimum.
    AtLeast(f64),
    /// minimum ≤ x ≤ maximum.
    Between(f64, f64),
}

impl Bounds {
    /// The rule in the words of the messages ("> 0", "in [0, 1]",
    /// "in 1..=4096" for an integer), or `None` for [`Bounds::Any`].
    pub fn text(self, kind: FieldKind) -> Option<String> {
        let integer = kind == FieldKind::Integer;
        Some(match self {
            Bounds::Any => return None,
            Bounds::Positive => "> 0".to_string(),
            Bounds::Unit => "in [0, 1]".to_string(),
            Bounds::UpTo(max) => format!("in (0, {max}]"),
            Bounds::AtLeast(min) => format!(">= {min}"),
            Bounds::Between(min, max) if integer => format!("in {min}..={max}"),
            Bounds::Between(min, max) => format!("in [{min}, {max}]"),
        })
    }

    /// True when `x` is accepted.
    pub fn holds(self, x: f64) -> bool {
        match self {
            Bounds::Any => true,
            Bounds::Positive => x > 0.0,
            Bounds::Unit => (0.0..=1.0).contains(&x),
            Bounds::UpTo(max) => x > 0.0 && x <= max,
            Bounds::AtLeast(min) => x >= min,
            Bounds::Between(min, max) => (min..=max).contains(&x),
        }
    }
}

/// Whether a field must be written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presence {
    /// The line is an error without it.
    Required,
    /// It may be left out (with the fields after it); the text says what
    /// is used then ("100", "255,255,255", or "none" for a name slot).
    Optional(&'static str),
}

/// One field of an element line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldDoc {
    /// Its word in the line's syntax (`sp center diameter rgb …`).
    pub word: &'static str,
    /// Its name in messages ("camera field of view must be …"); the parser
    /// reads it from here.
    pub label: &'static str,
    /// The kind of value.
    pub kind: FieldKind,
    /// The values accepted.
    pub bounds: Bounds,
    /// The unit of a number, if it has one ("degrees").
    pub unit: Option<&'static str>,
    /// Required, or what is used when it is left out.
    pub presence: Presence,
    /// What it means, as a sentence fragment ("where the eye is").
    pub about: &'static str,
    /// A value to start from: the text an editor's snippet proposes.
    pub placeholder: &'static str,
}

impl FieldDoc {
    /// The field's word as the syntax shows it: `[word]` when optional.
    pub fn syntax_word(&self) -> String {
        match self.presence {
            Presence::Required => self.word.to_string(),
            Presence::Optional(_) => format!("[{}]", self.word),
        }
    }

    /// Its rule as one phrase: the bounds, else what a direction or color
    /// must be ("each component in [-1, 1], not all zero"), else `None`.
    pub fn rule(&self) -> Option<String> {
        if let Some(text) = self.bounds.text(self.kind) {
            return Some(format!("must be {text}"));
        }
        match self.kind {
            FieldKind::Direction => Some("each component in [-1, 1], not all zero (normalized)".to_string()),
            FieldKind::Color => Some("r, g, b each a whole number in 0..=255".to_string()),
            FieldKind::Defines(Namespace::Material) => Some("unique among materials".to_string()),
            FieldKind::Defines(Namespace::Texture) => Some("unique among textures and bump maps".to_string()),
            _ => None,
        }
    }

    /// True for a field that may be left out.
    pub fn is_optional(&self) -> bool {
        matches!(self.presence, Presence::Optional(_))
    }
}

/// One identifier and the element line it starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementDoc {
    /// The identifier as written (`sp`).
    pub identifier: &'static str,
    /// What it introduces.
    pub element: Element,
    /// Its name in messages ("sphere").
    pub name: &'static str,
    /// Where it belongs.
    pub group: Group,
    /// What it is, one sentence.
    pub about: &'static str,
    /// How often it may appear, or other rules of the whole line.
    pub rules: &'static str,
    /// Its fields after the identifier, in order.
    pub fields: &'static [FieldDoc],
    /// A line as a scene would write it.
    pub example: &'static str,
}

impl ElementDoc {
    /// The line's syntax: `sp center diameter rgb [material] [texture] [texture]`.
    pub fn syntax(&self) -> String {
        let mut text = self.identifier.to_string();
        for field in self.fields {
            text.push(' ');
            text.push_str(&field.syntax_word());
        }
        text
    }

    /// The field at `index` (0 for the one after the identifier).
    pub fn field(&self, index: usize) -> Option<&'static FieldDoc> {
        self.fields.get(index)
    }

    /// The required fields.
    pub fn required(&self) -> impl Iterator<Item = &'static FieldDoc> {
        self.fields.iter().filter(|field| !field.is_optional())
    }
}

/// Every element, most frequent first (the parser looks identifiers up in this order).
pub fn all() -> &'static [ElementDoc] {
    &super::element_table::ELEMENTS
}

/// The name in messages of what `element` is ("sphere", "checker texture").
pub fn name(element: Element) -> &'static str {
    all()
        .iter()
        .find(|doc| doc.element == element)
        .map_or("element", |doc| doc.name)
}

/// The element whose identifier is exactly `identifier`.
pub fn find(identifier: &str) -> Option<&'static ElementDoc> {
    all().iter().find(|doc| doc.identifier == identifier)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shape_and_texture_has_its_name_from_the_docs() {
        for (element, name) in [
            (Element::Sphere, "sphere"),
            (Element::Triangle, "triangle"),
            (Element::Mesh, "mesh"),
            (Element::CheckerTexture, "checker texture"),
            (Element::UvCheckerTexture, "uv checker texture"),
            (Element::BumpMap, "bump map"),
        ] {
            assert_eq!(super::name(element), name);
        }
        for doc in all() {
            assert_eq!(super::name(doc.element), doc.name, "{}", doc.identifier);
        }
    }

    #[test]
    fn syntax_is_made_from_the_fields() {
        let sphere = find("sp").expect("sp");
        assert_eq!(sphere.syntax(), "sp center diameter rgb [material] [texture] [texture]");
        let camera = find("C").expect("C");
        assert_eq!(
            camera.syntax(),
            "C position orientation fov [samples] [bounces] [threads]"
        );
    }

    #[test]
    fn rules_read_like_the_messages() {
        let diameter = find("sp").and_then(|d| d.field(1)).expect("diameter");
        assert_eq!(diameter.rule().as_deref(), Some("must be > 0"));
        let samples = find("C").and_then(|d| d.field(3)).expect("samples");
        assert_eq!(samples.rule().as_deref(), Some("must be in 1..=4096"));
        let fov = find("C").and_then(|d| d.field(2)).expect("fov");
        assert_eq!(fov.rule().as_deref(), Some("must be in (0, 180]"));
        assert!(Bounds::UpTo(180.0).holds(180.0) && !Bounds::UpTo(180.0).holds(0.0));
    }

    #[test]
    fn every_identifier_is_listed_once() {
        for doc in all() {
            assert_eq!(all().iter().filter(|d| d.identifier == doc.identifier).count(), 1);
            assert!(doc.example.starts_with(doc.identifier), "{}", doc.example);
            assert!(!doc.about.is_empty() && !doc.fields.iter().any(|f| f.label.is_empty()));
        }
    }
}

//! The element docs table ([`super::elements`]): every identifier, its
//! fields in order with their kinds, rules, units, defaults and meanings,
//! and an example line. The parser's messages, editors' hovers and
//! snippets, and `docs/format.md`'s tables all come from here, so a change
//! of the format is written here once.

use super::elements::{Bounds, ElementDoc, FieldDoc, FieldKind, Group, Namespace, PathKind, Presence};
use super::identifiers::Element;

/// A field with no unit.
const fn field(
    word: &'static str,
    label: &'static str,
    kind: FieldKind,
    bounds: Bounds,
    presence: Presence,
    about: &'static str,
    placeholder: &'static str,
) -> FieldDoc {
    FieldDoc {
        word,
        label,
        kind,
        bounds,
        unit: None,
        presence,
        about,
        placeholder,
    }
}

/// A required number in `unit`.
const fn measure(
    word: &'static str,
    bounds: Bounds,
    unit: &'static str,
    about: &'static str,
    placeholder: &'static str,
) -> FieldDoc {
    FieldDoc {
        unit: Some(unit),
        ..field(
            word,
            word,
            FieldKind::Number,
            bounds,
            Presence::Required,
            about,
            placeholder,
        )
    }
}

/// A required number without a unit.
const fn number(word: &'static str, bounds: Bounds, about: &'static str, placeholder: &'static str) -> FieldDoc {
    field(
        word,
        word,
        FieldKind::Number,
        bounds,
        Presence::Required,
        about,
        placeholder,
    )
}

/// A required point.
const fn point(word: &'static str, label: &'static str, about: &'static str, placeholder: &'static str) -> FieldDoc {
    field(
        word,
        label,
        FieldKind::Point,
        Bounds::Any,
        Presence::Required,
        about,
        placeholder,
    )
}

/// A required direction.
const fn direction(word: &'static str, about: &'static str, placeholder: &'static str) -> FieldDoc {
    field(
        word,
        word,
        FieldKind::Direction,
        Bounds::Any,
        Presence::Required,
        about,
        placeholder,
    )
}

/// A required color.
const fn color(label: &'static str, about: &'static str, placeholder: &'static str) -> FieldDoc {
    field(
        "rgb",
        label,
        FieldKind::Color,
        Bounds::Any,
        Presence::Required,
        about,
        placeholder,
    )
}

/// The name a material line defines.
const MATERIAL_NAME: FieldDoc = field(
    "name",
    "name",
    FieldKind::Defines(Namespace::Material),
    Bounds::Any,
    Presence::Required,
    "the name objects give after their color to use this material",
    "shiny",
);

/// The name a texture or bump-map line defines.
const fn texture_name(placeholder: &'static str) -> FieldDoc {
    field(
        "name",
        "name",
        FieldKind::Defines(Namespace::Texture),
        Bounds::Any,
        Presence::Required,
        "the name objects give after their material to use it",
        placeholder,
    )
}

/// Weights in [0, 1] of a material.
const fn weight(word: &'static str, about: &'static str, placeholder: &'static str) -> FieldDoc {
    number(word, Bounds::Unit, about, placeholder)
}

/// An object's color and names: `rgb [material] [texture] [texture]`.
const OBJECT_TAIL: [FieldDoc; 4] = [
    color(
        "color",
        "the object's color (a material's color, then a color texture, take its place)",
        "255,255,255",
    ),
    field(
        "material",
        "material",
        FieldKind::Uses(Namespace::Material),
        Bounds::Any,
        Presence::Optional("none: reflection 0, diffuse 0.9, specular 0.1, shininess 5"),
        "the name of a material (`M`, `MA`)",
        "shiny",
    ),
    field(
        "texture",
        "texture",
        FieldKind::Uses(Namespace::Texture),
        Bounds::Any,
        Presence::Optional("none"),
        "the name of a color texture (`TF`, `TC`, `TUC`) or a bump map (`B`)",
        "checks",
    ),
    field(
        "texture",
        "second texture",
        FieldKind::Uses(Namespace::Texture),
        Bounds::Any,
        Presence::Optional("none"),
        "the other of a color texture and a bump map",
        "bumps",
    ),
];

/// An object's own fields followed by [`OBJECT_TAIL`].
macro_rules! object_fields {
    ($($field:expr),* $(,)?) => {
        &[$($field,)* OBJECT_TAIL[0], OBJECT_TAIL[1], OBJECT_TAIL[2], OBJECT_TAIL[3]]
    };
}

const CAMERA_FIELDS: [FieldDoc; 6] = [
    point("position", "position", "where the eye is", "0,0,-10"),
    direction("orientation", "the direction it looks in", "0,0,1"),
    FieldDoc {
        unit: Some("degrees"),
        ..field(
            "fov",
            "field of view",
            FieldKind::Number,
            Bounds::UpTo(180.0),
            Presence::Required,
            "the horizontal field of view (180 is rendered as 179.9, with a warning)",
            "70",
        )
    },
    field(
        "samples",
        "samples",
        FieldKind::Integer,
        Bounds::Between(1.0, 4096.0),
        Presence::Optional("100"),
        "rays per pixel, averaged (anti-aliasing); `--samples` replaces it",
        "100",
    ),
    field(
        "bounces",
        "bounces",
        FieldKind::Integer,
        Bounds::Between(0.0, 64.0),
        Presence::Optional("3"),
        "mirror reflections followed; `--bounces` replaces it",
        "3",
    ),
    field(
        "threads",
        "threads",
        FieldKind::Integer,
        Bounds::AtLeast(1.0),
        Presence::Optional("one per CPU"),
        "render threads wished for: above 32 read as 32 (with a warning), never more than the CPUs",
        "4",
    ),
];

const LIGHT_FIELDS: [FieldDoc; 4] = [
    point(
        "position",
        "position",
        "where the light is (a sphere light's center)",
        "-10,10,-10",
    ),
    number("intensity", Bounds::Unit, "its brightness", "0.7"),
    field(
        "rgb",
        "color",
        FieldKind::Color,
        Bounds::Any,
        Presence::Optional("255,255,255"),
        "its color",
        "255,255,255",
    ),
    FieldDoc {
        unit: Some("world units"),
        ..field(
            "radius",
            "radius",
            FieldKind::Number,
            Bounds::AtLeast(0.0),
            Presence::Optional("0: a point light"),
            "more than 0 makes a sphere light of that radius (soft shadows; seen by the camera in path mode)",
            "0",
        )
    },
];

const CHECKER_COLORS: [FieldDoc; 2] = [
    color("first color", "the color of the even cells", "255,255,255"),
    color("second color", "the color of the odd cells", "40,40,40"),
];

/// Every element, most frequent first.
pub const ELEMENTS: [ElementDoc; 22] = [
    ElementDoc {
        identifier: "tr",
        element: Element::Triangle,
        name: "triangle",
        group: Group::Object,
        about: "A triangle, visible from both sides.",
        rules: "its three vertices must not be on one line (zero area)",
        fields: object_fields![
            point("vertex", "first vertex", "its first corner", "0,0,0"),
            point("vertex", "second vertex", "its second corner", "1,0,0"),
            point("vertex", "third vertex", "its third corner", "0,1,0"),
        ],
        example: "tr -1,0,0 1,0,0 0,1.5,0 255,200,0",
    },
    ElementDoc {
        identifier: "sp",
        element: Element::Sphere,
        name: "sphere",
        group: Group::Object,
        about: "A sphere.",
        rules: "",
        fields: object_fields![
            point("center", "center", "its center", "0,0,0"),
            measure("diameter", Bounds::Positive, "world units", "its diameter", "1"),
        ],
        example: "sp 0,1,0 2 230,60,60 shiny",
    },
    ElementDoc {
        identifier: "pl",
        element: Element::Plane,
        name: "plane",
        group: Group::Object,
        about: "An infinite plane.",
        rules: "",
        fields: object_fields![
            point("point", "point", "a point of the plane", "0,0,0"),
            direction("normal", "the direction it faces", "0,1,0"),
        ],
        example: "pl 0,0,0 0,1,0 200,200,200 shiny checks",
    },
    ElementDoc {
        identifier: "cy",
        element: Element::Cylinder,
        name: "cylinder",
        group: Group::Object,
        about: "A closed cylinder: its side and two cap discs.",
        rules: "",
        fields: object_fields![
            point("center", "center", "the middle of its axis segment", "0,0,0"),
            direction("axis", "the direction of its axis", "0,1,0"),
            measure("diameter", Bounds::Positive, "world units", "its diameter (not its radius)", "1"),
            measure("height", Bounds::Positive, "world units", "its length along the axis", "2"),
        ],
        example: "cy 2,1,0 0,1,0 1 2 60,60,230",
    },
    ElementDoc {
        identifier: "co",
        element: Element::Cone,
        name: "cone",
        group: Group::Object,
        about: "A closed cone: its side and base disc.",
        rules: "",
        fields: object_fields![
            point("apex", "apex", "its tip", "0,2,0"),
            direction(
                "axis",
                "from the apex to the base, whose center is apex + axis × height",
                "0,-1,0",
            ),
            measure("radius", Bounds::Positive, "world units", "the radius of its base", "1"),
            measure("height", Bounds::Positive, "world units", "from the apex to the base", "2"),
        ],
        example: "co -2,2,0 0,-1,0 1 2 60,230,60",
    },
    ElementDoc {
        identifier: "sq",
        element: Element::Square,
        name: "square",
        group: Group::Object,
        about: "A square (older subject) whose edges follow its plane's tangent frame.",
        rules: "",
        fields: object_fields![
            point("center", "center", "its center", "0,0,0"),
            direction("normal", "the direction it faces", "0,0,-1"),
            measure("side", Bounds::Positive, "world units", "the length of its edges", "1"),
        ],
        example: "sq 0,1,3 0,0,-1 2 255,255,255",
    },
    ElementDoc {
        identifier: "mesh",
        element: Element::Mesh,
        name: "mesh",
        group: Group::Object,
        about: "A Wavefront OBJ model placed in the scene: each vertex v becomes position + scale · Rot(v).",
        rules: "a model file is read once however many lines use it",
        fields: object_fields![
            field(
                "model.obj",
                "model file",
                FieldKind::Path(PathKind::Model),
                Bounds::Any,
                Presence::Required,
                "the OBJ file (its `v`, `vt`, `vn` and `f` lines are read)",
                "model.obj",
            ),
            point("position", "position", "where the model's origin goes", "0,0,0"),
            direction("orientation", "where the model's +Y turns (0,1,0 leaves it upright)", "0,1,0"),
            number("scale", Bounds::Positive, "how many times its own size", "1"),
        ],
        example: "mesh model.obj 0,0,0 0,1,0 0.5 235,225,210",
    },
    ElementDoc {
        identifier: "A",
        element: Element::Ambient,
        name: "ambient light",
        group: Group::SceneWide,
        about: "The ambient light, which reaches every surface evenly.",
        rules: "exactly one per scene",
        fields: &[
            number("ratio", Bounds::Unit, "its brightness", "0.2"),
            color("color", "its color", "255,255,255"),
        ],
        example: "A 0.2 255,255,255",
    },
    ElementDoc {
        identifier: "C",
        element: Element::Camera,
        name: "camera",
        group: Group::SceneWide,
        about: "The camera.",
        rules: "exactly one per scene (or any number of `c`, not both)",
        fields: &CAMERA_FIELDS,
        example: "C 0,1,-6 0,0,1 70 16 3",
    },
    ElementDoc {
        identifier: "c",
        element: Element::OldCamera,
        name: "camera",
        group: Group::SceneWide,
        about: "A camera of the older subject; the first is used, `--camera N` picks another.",
        rules: "any number, but not together with `C`",
        fields: &CAMERA_FIELDS,
        example: "c 0,1,-6 0,0,1 70",
    },
    ElementDoc {
        identifier: "L",
        element: Element::Light,
        name: "light",
        group: Group::SceneWide,
        about: "A point light, or a sphere light with a radius (no fall-off with distance in classic mode).",
        rules: "any number",
        fields: &LIGHT_FIELDS,
        example: "L -4,6,-4 0.7 255,240,220 0.5",
    },
    ElementDoc {
        identifier: "l",
        element: Element::Light,
        name: "light",
        group: Group::SceneWide,
        about: "A point light, the older subject's spelling of `L`.",
        rules: "any number",
        fields: &LIGHT_FIELDS,
        example: "l 4,6,-4 0.3",
    },
    ElementDoc {
        identifier: "R",
        element: Element::Resolution,
        name: "resolution",
        group: Group::SceneWide,
        about: "The picture's size (older subject); without it 1200 × 800. `--width`/`--height` replace it.",
        rules: "at most one per scene",
        fields: &[
            FieldDoc {
                unit: Some("pixels"),
                ..field(
                    "width",
                    "width",
                    FieldKind::Integer,
                    Bounds::Between(1.0, 16384.0),
                    Presence::Required,
                    "the picture's width",
                    "1200",
                )
            },
            FieldDoc {
                unit: Some("pixels"),
                ..field(
                    "height",
                    "height",
                    FieldKind::Integer,
                    Bounds::Between(1.0, 16384.0),
                    Presence::Required,
                    "the picture's height",
                    "800",
                )
            },
        ],
        example: "R 640 480",
    },
    ElementDoc {
        identifier: "PT",
        element: Element::PathMode,
        name: "path mode",
        group: Group::SceneWide,
        about: "Renders the scene in path mode: a physically based path tracer (sphere lights' soft shadows, light bouncing between surfaces, glossy metal, plastic and glass, emission). `--mode classic|path` overrides it.",
        rules: "at most one per scene; without it, classic mode",
        fields: &[],
        example: "PT",
    },
    ElementDoc {
        identifier: "DOF",
        element: Element::DepthOfField,
        name: "depth of field",
        group: Group::SceneWide,
        about: "A thin lens, in both modes: camera rays start on a disc around the camera and meet at the focus distance.",
        rules: "at most one per scene; without it, a pinhole",
        fields: &[
            FieldDoc {
                word: "aperture_radius",
                ..measure(
                    "aperture radius",
                    Bounds::AtLeast(0.0),
                    "world units",
                    "the lens disc's radius (0: a pinhole)",
                    "0.1",
                )
            },
            FieldDoc {
                word: "focus_distance",
                ..measure(
                    "focus distance",
                    Bounds::Positive,
                    "world units",
                    "how far along the view direction things are sharp",
                    "10",
                )
            },
        ],
        example: "DOF 0.05 6",
    },
    ElementDoc {
        identifier: "M",
        element: Element::Material,
        name: "material",
        group: Group::Material,
        about: "A material with the default diffuse 0.9, specular 0.1 and shininess 5.",
        rules: "its name is unique among materials",
        fields: &[
            MATERIAL_NAME,
            color("color", "its base color, which replaces the object's", "255,255,255"),
            weight("reflection", "how much of a mirror it is", "0.5"),
        ],
        example: "M mirror 255,255,255 0.8",
    },
    ElementDoc {
        identifier: "MA",
        element: Element::AdvancedMaterial,
        name: "material",
        group: Group::Material,
        about: "A material with every Phong parameter.",
        rules: "its name is unique among materials",
        fields: &[
            MATERIAL_NAME,
            color("color", "its base color, which replaces the object's", "255,255,255"),
            weight("reflection", "how much of a mirror it is", "0"),
            weight("diffuse", "the weight of its diffuse (matte) light", "0.9"),
            weight("specular", "the weight of its highlights", "0.1"),
            number("shininess", Bounds::UpTo(10000.0), "the Phong exponent: larger, smaller highlights", "5"),
        ],
        example: "MA shiny 230,60,60 0.3 0.9 0.5 40",
    },
    ElementDoc {
        identifier: "mat",
        element: Element::PhysicalMaterial,
        name: "material",
        group: Group::Material,
        about: "A physically based material (path mode; the field order of the path-tracing miniRT projects): a blend of glass, metal and plastic, maybe emissive. Classic mode shades it as the nearest classic material.",
        rules: "its name is unique among materials (`M`, `MA` and `mat` share names)",
        fields: &[
            FieldDoc {
                placeholder: "glass",
                ..MATERIAL_NAME
            },
            color("color", "the color of its glass, metal and plastic", "255,255,255"),
            weight("metallic", "how much of it is metal (the rest of the opaque part is plastic)", "0"),
            weight("roughness", "0 is polished; more, blurrier reflections (GGX α = roughness²)", "0.5"),
            number("ior", Bounds::Between(1.0, 3.0), "the index of refraction of its glass and plastic", "1.5"),
            weight("transmission", "how much of it is glass", "0"),
            FieldDoc {
                word: "emission_strength",
                ..number(
                    "emission strength",
                    Bounds::Between(0.0, 1_000_000.0),
                    "the radiance it emits, times the emission color (0: none)",
                    "0",
                )
            },
            FieldDoc {
                word: "emission_rgb",
                ..color("emission color", "the color of the light it emits", "255,255,255")
            },
        ],
        example: "mat glass 255,255,255 0 0 1.5 1 0 255,255,255",
    },
    ElementDoc {
        identifier: "TF",
        element: Element::ImageTexture,
        name: "image texture",
        group: Group::Texture,
        about: "An image laid on the surface (equirectangular on spheres, wrapped on cylinders and cones, tiled on planes).",
        rules: "its name is unique among textures and bump maps",
        fields: &[
            texture_name("earth"),
            field(
                "path",
                "path",
                FieldKind::Path(PathKind::Image),
                Bounds::Any,
                Presence::Required,
                "the image file (PNG, JPEG, BMP, GIF, TGA, TIFF, WebP)",
                "texture.png",
            ),
            FieldDoc {
                unit: Some("world units"),
                ..field(
                    "scale",
                    "scale",
                    FieldKind::Number,
                    Bounds::Positive,
                    Presence::Optional("10"),
                    "how far one copy of the image spans on a plane",
                    "10",
                )
            },
        ],
        example: "TF earth texture.png",
    },
    ElementDoc {
        identifier: "TC",
        element: Element::CheckerTexture,
        name: "checker texture",
        group: Group::Texture,
        about: "A solid checkerboard: cubes of space in two colors.",
        rules: "its name is unique among textures and bump maps",
        fields: &[
            texture_name("checks"),
            CHECKER_COLORS[0],
            CHECKER_COLORS[1],
            measure("scale", Bounds::Positive, "world units", "the edge of one cube", "1"),
        ],
        example: "TC checks 255,255,255 40,40,40 1",
    },
    ElementDoc {
        identifier: "TUC",
        element: Element::UvCheckerTexture,
        name: "uv checker texture",
        group: Group::Texture,
        about: "A checkerboard in the shape's own (u, v): around a sphere and from pole to pole, around a cylinder or cone side and along it, along a triangle's two edges, across a square's two sides; on planes and caps (world-unit coordinates) the solid checkerboard with cube edge `scale`.",
        rules: "its name is unique among textures and bump maps",
        fields: &[
            texture_name("cells"),
            CHECKER_COLORS[0],
            CHECKER_COLORS[1],
            number(
                "scale",
                Bounds::Positive,
                "the number of cells each way",
                "8",
            ),
        ],
        example: "TUC cells 255,255,255 200,0,0 8",
    },
    ElementDoc {
        identifier: "B",
        element: Element::BumpMap,
        name: "bump map",
        group: Group::Texture,
        about: "A bump map: the image's brightness is a height that tilts the surface's normal.",
        rules: "its name is unique among textures and bump maps",
        fields: &[
            texture_name("bumps"),
            field(
                "path",
                "path",
                FieldKind::Path(PathKind::Image),
                Bounds::Any,
                Presence::Required,
                "the height image",
                "bump.png",
            ),
            field(
                "strength",
                "strength",
                FieldKind::Number,
                Bounds::Positive,
                Presence::Optional("1"),
                "how strongly the heights tilt the normal",
                "1",
            ),
        ],
        example: "B bumps bump.png 2",
    },
];

//! Reading Wavefront OBJ models: `v`, `vt`, `vn` and `f` (every corner
//! form: `v`, `v/t`, `v//n`, `v/t/n`; negative indices count back from the
//! last one read; polygons fanned into triangles from their first corner).
//! `o`, `g`, `s`, `usemtl`, `mtllib` and comments are accepted and ignored.
//!
//! Written here rather than with the `tobj` crate: its errors carry no line
//! or column (`LoadError::PositionParseError` and the like), and docs/format.md
//! asks for `FILE.obj:LINE:COL`. The reader stops at the first malformed
//! line and says where and what ([`ObjError`]); it never panics, and a file
//! of garbage is refused at its first line.

use super::is_flat;
use glam::{DVec3, Vec2};

/// The most vertices (`v`), and separately the most `vt` and `vn`, a model may have.
pub const MAX_OBJ_VERTICES: usize = 50_000_000;
/// The most triangles a model may have once its polygons are fanned.
pub const MAX_OBJ_TRIANGLES: usize = 100_000_000;

/// A model as read: positions and normals in f64, in model coordinates.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ObjModel {
    /// `v` lines.
    pub positions: Vec<DVec3>,
    /// `vn` lines (as written, not yet normalized).
    pub normals: Vec<DVec3>,
    /// `vt` lines.
    pub uvs: Vec<Vec2>,
    /// Each kept triangle's corners (indices into `positions`).
    pub triangles: Vec<[u32; 3]>,
    /// Empty, or each triangle's normal indices (`NO_INDEX` where its face has none).
    pub normal_triangles: Vec<[u32; 3]>,
    /// Empty, or each triangle's (u, v) indices (`NO_INDEX` where its face has none).
    pub uv_triangles: Vec<[u32; 3]>,
    /// Triangles left out because they have no area.
    pub degenerate: usize,
    /// The line of the first of them.
    pub first_degenerate_line: Option<u32>,
}

/// Why a model could not be read, and where: 1-based line and column (in
/// characters) and the length of the offending field.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjError {
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub column: u32,
    /// Length of the field, in characters (at least 1).
    pub len: u32,
    /// The text of the line (for showing it under the message).
    pub line_text: String,
    /// What is wrong.
    pub message: String,
    /// A likely fix.
    pub help: Option<String>,
}

/// How much a model may hold.
#[derive(Debug, Clone, Copy)]
pub(super) struct Limits {
    /// Most `v`, and separately `vt` and `vn`.
    pub vertices: usize,
    /// Most triangles.
    pub triangles: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            vertices: MAX_OBJ_VERTICES,
            triangles: MAX_OBJ_TRIANGLES,
        }
    }
}

/// The line-by-line reader, with `limits` (small ones, in tests).
pub(super) fn read_obj_within(bytes: &[u8], limits: Limits) -> Result<ObjModel, ObjError> {
    let mut reader = Reader {
        limits,
        ..Reader::default()
    };
    for (index, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let number = u32::try_from(index + 1).unwrap_or(u32::MAX);
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let text = match line_text(raw) {
            Ok(Some(text)) => text,
            Ok(None) => continue,
            Err(error) => {
                let text = String::from_utf8_lossy(raw);
                let at = error.valid_up_to();
                return Err(ObjError {
                    line: number,
                    column: raw[..at].iter().filter(|&&b| (b & 0xC0) != 0x80).count() as u32 + 1,
                    len: 1,
                    line_text: text.into_owned(),
                    message: "this line is not text (invalid UTF-8): is this an OBJ file?".to_string(),
                    help: Some("an OBJ model is a text file of `v`, `vt`, `vn` and `f` lines".to_string()),
                });
            }
        };
        reader.line_number = number;
        reader.line(text).map_err(|fault| fault.at(number, text))?;
    }
    Ok(reader.model)
}

/// A line's text (`raw` without its `\r\n`); `Ok(None)` for a comment that is
/// not UTF-8 (comments may hold anything; statements are ASCII).
pub(super) fn line_text(raw: &[u8]) -> Result<Option<&str>, std::str::Utf8Error> {
    match std::str::from_utf8(raw) {
        Ok(text) => Ok(Some(text)),
        Err(_) if raw.trim_ascii_start().starts_with(b"#") => Ok(None),
        Err(error) => Err(error),
    }
}

/// A problem on one line: the byte range of the field and what is wrong.
pub(super) struct Fault {
    start: usize,
    end: usize,
    message: String,
    help: Option<String>,
}

impl Fault {
    fn new(field: Field<'_>, message: impl Into<String>) -> Fault {
        Fault {
            start: field.start,
            end: field.start + field.text.len(),
            message: message.into(),
            help: None,
        }
    }

    fn help(mut self, help: impl Into<String>) -> Fault {
        self.help = Some(help.into());
        self
    }

    fn at(self, line: u32, text: &str) -> ObjError {
        let chars = |bytes: &str| bytes.chars().count() as u32;
        let start = self.start.min(text.len());
        let end = self.end.clamp(start, text.len());
        ObjError {
            line,
            column: chars(&text[..start]) + 1,
            len: chars(&text[start..end]).max(1),
            line_text: text.to_string(),
            message: self.message,
            help: self.help,
        }
    }
}

/// One blank-separated field of a line and its byte offset.
#[derive(Debug, Clone, Copy)]
pub(super) struct Field<'a> {
    pub text: &'a str,
    start: usize,
}

/// The fields of `text` up to a `#` comment.
pub(super) fn fields(text: &str) -> impl Iterator<Item = Field<'_>> {
    let content = text.split('#').next().unwrap_or("");
    let base = content.as_ptr() as usize;
    content.split_ascii_whitespace().map(move |piece| Field {
        text: piece,
        start: piece.as_ptr() as usize - base,
    })
}

/// How the corners of one face are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct CornerForm {
    pub uv: bool,
    pub normal: bool,
}

impl CornerForm {
    fn written(self) -> &'static str {
        match (self.uv, self.normal) {
            (false, false) => "`v`",
            (true, false) => "`v/t`",
            (false, true) => "`v//n`",
            (true, true) => "`v/t/n`",
        }
    }
}

/// One corner of a face: indices (0-based) into positions, (u, v), normals.
#[derive(Debug, Clone, Copy)]
pub(super) struct Corner {
    pub position: u32,
    pub uv: u32,
    pub normal: u32,
}

#[derive(Default)]
struct Reader {
    model: ObjModel,
    corners: Vec<Corner>,
    /// The number of the line being read.
    line_number: u32,
    limits: Limits,
}

const STATEMENTS: &str = "`v`, `vt`, `vn`, `f` (and `o`, `g`, `s`, `usemtl`, `mtllib`, which are ignored)";

/// The statements that are read and ignored.
pub(super) const IGNORED_STATEMENTS: [&str; 5] = ["o", "g", "s", "usemtl", "mtllib"];

/// The syntax of the number statements, for [`numbers`]: minimum and allowed counts.
pub(super) const VERTEX_NUMBERS: (usize, &[usize], &str) = (3, &[3, 4, 6], "a vertex `v x y z`");
pub(super) const NORMAL_NUMBERS: (usize, &[usize], &str) = (3, &[3], "a normal `vn x y z`");
pub(super) const UV_NUMBERS: (usize, &[usize], &str) = (1, &[1, 2, 3], "texture coordinates `vt u v`");

impl Reader {
    fn line(&mut self, text: &str) -> Result<(), Fault> {
        let mut fields = fields(text);
        let Some(keyword) = fields.next() else {
            return Ok(());
        };
        match keyword.text {
            "v" => {
                let values = numbers(keyword, fields, VERTEX_NUMBERS)?;
                check_count(
                    keyword,
                    self.model.positions.len(),
                    self.limits.vertices,
                    "vertices (`v`)",
                )?;
                self.model.positions.push(DVec3::new(values[0], values[1], values[2]));
            }
            "vn" => {
                let values = numbers(keyword, fields, NORMAL_NUMBERS)?;
                let normal = DVec3::new(values[0], values[1], values[2]);
                if !is_usable_normal(normal) {
                    return Err(Fault::new(keyword, "this normal has zero length")
                        .help("write a direction such as `vn 0 1 0`, or leave the faces' normals out"));
                }
                check_count(
                    keyword,
                    self.model.normals.len(),
                    self.limits.vertices,
                    "normals (`vn`)",
                )?;
                self.model.normals.push(normal);
            }
            "vt" => {
                let values = numbers(keyword, fields, UV_NUMBERS)?;
                check_count(
                    keyword,
                    self.model.uvs.len(),
                    self.limits.vertices,
                    "texture coordinates (`vt`)",
                )?;
                self.model.uvs.push(uv_of(&values));
            }
            "f" => self.face(keyword, fields)?,
            ignored if IGNORED_STATEMENTS.contains(&ignored) => {}
            other => {
                return Err(Fault::new(keyword, format!("unknown OBJ statement `{other}`"))
                    .help(format!("minirt reads {STATEMENTS}")));
            }
        }
        Ok(())
    }

    fn face<'a>(&mut self, keyword: Field<'a>, fields: impl Iterator<Item = Field<'a>>) -> Result<(), Fault> {
        self.corners.clear();
        let mut form = None;
        let mut last = keyword;
        for field in fields {
            last = field;
            let (corner, written) = self.corner(field)?;
            match form {
                None => form = Some(written),
                Some(first) if first != written => {
                    return Err(Fault::new(
                        field,
                        format!(
                            "this corner is written {} but the face's first corner is {}",
                            written.written(),
                            first.written()
                        ),
                    )
                    .help("every corner of a face is written the same way"));
                }
                Some(_) => {}
            }
            self.corners.push(corner);
        }
        if self.corners.len() < 3 {
            let mut fault = Fault::new(
                keyword,
                format!("a face needs at least 3 corners, this one has {}", self.corners.len()),
            );
            fault.end = last.start + last.text.len();
            return Err(fault.help("write `f a b c` with three or more vertex indices"));
        }
        let form = form.unwrap_or(CornerForm {
            uv: false,
            normal: false,
        });
        if add_face(&mut self.model, &self.corners, form, self.line_number, self.limits).is_err() {
            return Err(Fault::new(
                keyword,
                format!(
                    "the model has more than {} triangles, the most minirt reads",
                    self.limits.triangles
                ),
            ));
        }
        Ok(())
    }

    /// One corner `v`, `v/t`, `v//n` or `v/t/n`.
    fn corner(&self, field: Field<'_>) -> Result<(Corner, CornerForm), Fault> {
        let Some((position, uv, normal)) = corner_pieces(field.text) else {
            return Err(Fault::new(field, format!("`{}` is not a face corner", field.text))
                .help("a corner is `v`, `v/t`, `v//n` or `v/t/n` (1-based indices; negative ones count back)"));
        };
        let index = |piece: &str, count: usize, what: &str| resolve_index(field, piece, count, what);
        let corner = Corner {
            position: index(position, self.model.positions.len(), "vertex")?,
            uv: uv.map_or(Ok(super::NO_INDEX), |piece| {
                index(piece, self.model.uvs.len(), "texture coordinate")
            })?,
            normal: normal.map_or(Ok(super::NO_INDEX), |piece| {
                index(piece, self.model.normals.len(), "normal")
            })?,
        };
        let form = CornerForm {
            uv: uv.is_some(),
            normal: normal.is_some(),
        };
        Ok((corner, form))
    }
}

/// A corner's pieces: the vertex index, the (u, v) index (`None` when not
/// written), the normal index; `None` for text that is no corner.
pub(super) fn corner_pieces(text: &str) -> Option<(&str, Option<&str>, Option<&str>)> {
    let mut pieces = text.split('/');
    let position = pieces.next().unwrap_or("");
    let uv = pieces.next().filter(|piece| !piece.is_empty());
    let normal = pieces.next();
    if pieces.next().is_some() || normal == Some("") {
        return None;
    }
    Some((position, uv, normal))
}

/// A `vn` that can be normalized.
pub(super) fn is_usable_normal(normal: DVec3) -> bool {
    normal.length() != 0.0
}

/// The (u, v) of a `vt` line's numbers (v is 0 when not written).
pub(super) fn uv_of(values: &[f64]) -> Vec2 {
    Vec2::new(values[0] as f32, values.get(1).copied().unwrap_or(0.0) as f32)
}

/// Fans the face `corners` (written `form`, on line `line`) into triangles
/// and adds those with an area to `model`, counting the others;
/// `Err(())` when that passes `limits.triangles`.
pub(super) fn add_face(
    model: &mut ObjModel,
    corners: &[Corner],
    form: CornerForm,
    line: u32,
    limits: Limits,
) -> Result<(), ()> {
    for k in 1..corners.len() - 1 {
        let triangle = [corners[0], corners[k], corners[k + 1]];
        let vertices = triangle.map(|c| model.positions[c.position as usize]);
        if is_flat(vertices) {
            model.degenerate += 1;
            model.first_degenerate_line.get_or_insert(line);
            continue;
        }
        if model.triangles.len() >= limits.triangles {
            return Err(());
        }
        let kept = model.triangles.len();
        model.triangles.push(triangle.map(|c| c.position));
        add_attribute(
            &mut model.normal_triangles,
            kept,
            form.normal,
            triangle.map(|c| c.normal),
        );
        add_attribute(&mut model.uv_triangles, kept, form.uv, triangle.map(|c| c.uv));
    }
    Ok(())
}

/// Appends one triangle's attribute indices, creating the list (with
/// `NO_INDEX` for the `kept` triangles before) the first time a face has them.
fn add_attribute(list: &mut Vec<[u32; 3]>, kept: usize, present: bool, indices: [u32; 3]) {
    if present && list.len() < kept {
        list.resize(kept, [super::NO_INDEX; 3]);
    }
    if present || !list.is_empty() {
        list.push(if present { indices } else { [super::NO_INDEX; 3] });
    }
}

/// A 1-based (or negative, counting back) OBJ index into `count` items read so far.
fn resolve_index(field: Field<'_>, piece: &str, count: usize, what: &str) -> Result<u32, Fault> {
    let Ok(written) = piece.parse::<i64>() else {
        return Err(Fault::new(field, format!("`{piece}` is not a {what} index"))
            .help("indices are whole numbers: 1 is the first, -1 the last read so far"));
    };
    match resolved_index(written, count) {
        Some(index) => Ok(index),
        None if written == 0 => Err(Fault::new(
            field,
            format!("{what} index 0 does not exist: OBJ counts from 1"),
        )),
        None => Err(Fault::new(
            field,
            format!("{what} index {written} is out of range: {count} read so far"),
        )
        .help("a face may use only vertices written above it")),
    }
}

/// The 0-based index a `written` OBJ index names among `count` items read
/// so far (1 is the first, −1 the last), or `None` for 0 or one out of range.
pub(super) fn resolved_index(written: i64, count: usize) -> Option<u32> {
    let index = match written {
        0 => return None,
        written if written > 0 => written - 1,
        written => count as i64 + written,
    };
    (index >= 0 && (index as u64) < count as u64).then_some(index as u32)
}

/// The numbers after `keyword`: at least `min`, exactly one of `allowed` counts, all finite.
pub(super) fn numbers<'a>(
    keyword: Field<'a>,
    fields: impl Iterator<Item = Field<'a>>,
    (min, allowed, syntax): (usize, &[usize], &str),
) -> Result<Vec<f64>, Fault> {
    let mut values = Vec::with_capacity(6);
    let mut last = keyword;
    for field in fields {
        last = field;
        match field.text.parse::<f64>() {
            Ok(value) if value.is_finite() => values.push(value),
            Ok(_) => {
                return Err(Fault::new(field, format!("`{}` is not a finite number", field.text)));
            }
            Err(_) => return Err(Fault::new(field, format!("`{}` is not a number", field.text))),
        }
    }
    if values.len() < min || !allowed.contains(&values.len()) {
        let mut fault = Fault::new(keyword, format!("expected {syntax}, found {} number(s)", values.len()));
        fault.end = last.start + last.text.len();
        return Err(fault);
    }
    Ok(values)
}

/// The error for one more item beyond `limit` (see [`MAX_OBJ_VERTICES`]).
fn check_count(keyword: Field<'_>, count: usize, limit: usize, what: &str) -> Result<(), Fault> {
    if count >= limit {
        return Err(Fault::new(
            keyword,
            format!("the model has more than {limit} {what}, the most minirt reads"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::read_obj;

    fn read(text: &str) -> Result<ObjModel, ObjError> {
        read_obj(text.as_bytes())
    }

    fn error(text: &str) -> (u32, u32, u32, String) {
        let e = read(text).expect_err("an error");
        (e.line, e.column, e.len, e.message)
    }

    #[test]
    fn every_corner_form_and_negative_indices() {
        let model = read(
            "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 2\n\
             o quad\ng g\ns 1\nusemtl m\nmtllib m.mtl\nf 1/1/1 2/2/1 3/3/1\nf -4//1 -2//1 -1//1\nf 1 3 4\nf 1/1 2/2 3/3\n",
        )
        .unwrap();
        assert_eq!(model.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 2, 3], [0, 1, 2]]);
        assert_eq!(model.normal_triangles, vec![[0, 0, 0], [0, 0, 0], [NO; 3], [NO; 3]]);
        assert_eq!(model.uv_triangles, vec![[0, 1, 2], [NO; 3], [NO; 3], [0, 1, 2]]);
        assert_eq!(model.normals[0], DVec3::new(0.0, 0.0, 2.0));
    }
    const NO: u32 = super::super::NO_INDEX;

    #[test]
    fn polygons_are_fanned_and_flat_faces_skipped() {
        let model = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\nf 1 2 3 4\nf 1 3 5\n").unwrap();
        assert_eq!(model.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!((model.degenerate, model.normal_triangles.len()), (1, 0));
    }

    #[test]
    fn errors_say_where() {
        assert_eq!(
            error("v 0 0 0\nv 1 x 0\n"),
            (2, 5, 1, "`x` is not a number".to_string())
        );
        assert_eq!(error("v 0 0 nan\n").3, "`nan` is not a finite number");
        assert_eq!(
            error("v 0 0\n"),
            (1, 1, 5, "expected a vertex `v x y z`, found 2 number(s)".to_string())
        );
        assert_eq!(
            error("v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
            (3, 7, 1, "vertex index 3 is out of range: 2 read so far".to_string())
        );
        assert_eq!(
            error("v 0 0 0\nf 0 1 1\n").3,
            "vertex index 0 does not exist: OBJ counts from 1"
        );
        assert_eq!(error("v 0 0 0\nv 1 0 0\nf 1 2\n").0, 3);
        assert_eq!(
            error("v 0 0 0\nv 1 0 0\nf 1 2\n").3,
            "a face needs at least 3 corners, this one has 2"
        );
        assert_eq!(error("curv 0 1\n").3, "unknown OBJ statement `curv`");
        assert_eq!(error("vn 0 0 0\n").3, "this normal has zero length");
        assert_eq!(
            error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3\n").3,
            "this corner is written `v` but the face's first corner is `v//n`"
        );
        assert_eq!(error("v 0 0 0\nf 1/ 1/1/1/1 1\n").3, "`1/1/1/1` is not a face corner");
        assert_eq!(
            error("\u{e9}t\u{e9} 1\n"),
            (1, 1, 3, "unknown OBJ statement `\u{e9}t\u{e9}`".to_string())
        );
        let garbage = read_obj(&[0x80, 0xff, b'\n']).unwrap_err();
        assert_eq!((garbage.line, garbage.column), (1, 1));
    }

    #[test]
    fn models_beyond_the_limits_are_refused_where_they_cross_them() {
        let small = Limits {
            vertices: 3,
            triangles: 1,
        };
        let over = read_obj_within(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n", small).unwrap_err();
        assert_eq!(
            (over.line, over.message.as_str()),
            (4, "the model has more than 3 vertices (`v`), the most minirt reads")
        );
        let faces = read_obj_within(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n", small).unwrap_err();
        assert_eq!(
            (faces.line, faces.message.as_str()),
            (5, "the model has more than 1 triangles, the most minirt reads")
        );
    }

    #[test]
    fn comments_may_hold_anything() {
        let model = read_obj(b"# \xff\xfe\nv 0 0 0 # first\nv 1 0 0\nv 0 1 0 1\nf 1 2 3\n").unwrap();
        assert_eq!(model.triangles.len(), 1);
    }
}

//! [`SceneDesc::append`]: the elements of the lines just after a desc's
//! (a later chunk of the same text, read into a desc of its own) added to
//! it, so that the result is the desc one reader going on line by line
//! would have made.
//!
//! Reading a line depends on the lines above it in three ways only, and
//! each is replayed here:
//!
//! - indices into the desc's shared lists: a run's triangles
//!   ([`ShapeDesc::Triangles`]), a model's path ([`ShapeDesc::Mesh`]), an
//!   object's names ([`NameRange`]) count from the later desc's own start,
//!   so they are moved on by the lengths of the lists above;
//! - a run of `tr` lines (`SceneDesc::push_triangle`): the later desc's
//!   first object, when it is a run and the desc's last object is a run
//!   just before it with the same color and names, is that run continued;
//!   its first line's names (which `push_triangle` would have dropped)
//!   are dropped. Its other lines were compared with its first line, equal
//!   in color and names to the run continued, so they merge alike;
//! - the element count, a sum.
//!
//! Everything else a line gives (spans, with their line numbers and byte
//! offsets in the whole text; unreadable lines; diagnostics, which the
//! caller appends in the same order) does not depend on the lines above.
//! Nothing in the parse stage depends on later lines, and duplicates
//! (`A`, `C`, `R`, `PT`, `DOF`) and names are the resolver's business, on
//! the whole desc. The offsets fit in `u32` when the text is at most
//! `u32::MAX` bytes (each triangle, name and path takes bytes of it), which
//! the chunked reader checks.

use super::desc::{NameRange, ObjectDesc, SceneDesc, ShapeDesc};
use crate::diagnostic::Spanned;

/// How much the later desc's indices move: the lengths of the lists above it.
#[derive(Debug, Clone, Copy)]
struct Offsets {
    triangles: u32,
    mesh_paths: u32,
    object_names: u32,
}

impl Offsets {
    /// `shape` with its indices moved on.
    fn shape(self, shape: ShapeDesc) -> ShapeDesc {
        match shape {
            ShapeDesc::Triangles { first, count } => ShapeDesc::Triangles {
                first: first.saturating_add(self.triangles),
                count,
            },
            ShapeDesc::Mesh {
                path,
                position,
                orientation,
                scale,
            } => ShapeDesc::Mesh {
                path: path.saturating_add(self.mesh_paths),
                position,
                orientation,
                scale,
            },
            other => other,
        }
    }
}

/// `len` as a `u32` index (saturated: the chunked reader keeps texts small
/// enough for it never to be).
fn index(len: usize) -> u32 {
    u32::try_from(len).unwrap_or(u32::MAX)
}

impl<'a> SceneDesc<'a> {
    /// Adds `later`, the desc of the lines just after this one's, as if
    /// they had been read on into this desc (see the module docs).
    pub(super) fn append(&mut self, later: SceneDesc<'a>) {
        // Every field named, so that a new one cannot be forgotten here.
        let SceneDesc {
            ambients,
            cameras,
            lights,
            resolutions,
            path_modes,
            depths_of_field,
            objects,
            triangles,
            mesh_paths,
            mut object_names,
            materials,
            textures,
            unreadable,
            partial_shapes,
            element_lines,
        } = later;
        let mut offsets = Offsets {
            triangles: index(self.triangles.len()),
            mesh_paths: index(self.mesh_paths.len()),
            object_names: index(self.object_names.len()),
        };
        let mut objects = objects.into_iter().peekable();
        // The names dropped with a run's first line: `start .. end` of the later names.
        let mut dropped = 0..0;
        if let Some(first) = objects.peek() {
            if let Some(count) = self.continued_run(first, &object_names, offsets) {
                let names = first.names;
                if let Some(ShapeDesc::Triangles { count: before, .. }) =
                    self.objects.last_mut().map(|last| &mut last.shape)
                {
                    *before = before.saturating_add(count);
                }
                dropped = names.start as usize..names.start as usize + usize::from(names.count);
                objects.next();
            }
        }
        if !dropped.is_empty() && dropped.end <= object_names.len() {
            object_names.drain(dropped.clone());
            // Every later name belongs to a later object, in order, so the
            // dropped ones came first: the others move back by as many.
            offsets.object_names = offsets.object_names.wrapping_sub(index(dropped.len()));
        }
        self.objects.extend(objects.map(|object| ObjectDesc {
            shape: offsets.shape(object.shape),
            names: NameRange {
                start: object.names.start.wrapping_add(offsets.object_names),
                count: object.names.count,
            },
            ..object
        }));
        self.ambients.extend(ambients);
        self.cameras.extend(cameras);
        self.lights.extend(lights);
        self.resolutions.extend(resolutions);
        self.path_modes.extend(path_modes);
        self.depths_of_field.extend(depths_of_field);
        self.triangles.extend(triangles);
        self.mesh_paths.extend(mesh_paths);
        self.object_names.extend(object_names);
        self.materials.extend(materials);
        self.textures.extend(textures);
        self.unreadable.extend(unreadable);
        self.partial_shapes
            .extend(partial_shapes.into_iter().map(|shape| offsets.shape(shape)));
        self.element_lines += element_lines;
    }

    /// When `first`, the later desc's first object, continues this desc's
    /// last object (both runs of `tr` lines, `first` starting at the
    /// triangle just after the last one's, with the same color and names:
    /// `push_triangle`'s test for `first`'s first line), how many triangles
    /// it adds to it.
    fn continued_run(&self, first: &ObjectDesc, later_names: &[Spanned<&str>], offsets: Offsets) -> Option<u32> {
        let last = self.objects.last()?;
        let (
            ShapeDesc::Triangles {
                first: last_first,
                count: last_count,
            },
            ShapeDesc::Triangles { first: start, count },
        ) = (last.shape, first.shape)
        else {
            return None;
        };
        let later = first.names.start as usize..first.names.start as usize + usize::from(first.names.count);
        let continues = last_first.checked_add(last_count) == start.checked_add(offsets.triangles)
            && last.color.value == first.color.value
            && last.names.of(self).iter().map(|name| name.value).eq(later_names
                .get(later)
                .unwrap_or(&[])
                .iter()
                .map(|name| name.value));
        continues.then_some(count)
    }
}

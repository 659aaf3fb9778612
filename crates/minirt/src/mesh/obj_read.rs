//! Reading an OBJ model: a well-formed file in chunks of lines on all
//! threads (`obj_chunks`), anything else — or a file that turns out to have
//! a fault — by the line reader (`obj`), which says where and what. The two
//! readers share the line reader's rules; this is the one place that
//! chooses between them.

use super::obj::{read_obj_within, Limits, ObjError, ObjModel};
use super::obj_chunks::read_well_formed;
use std::io::Read;

/// Reads the OBJ model in `bytes`.
pub fn read_obj(bytes: &[u8]) -> Result<ObjModel, ObjError> {
    let limits = Limits::default();
    match read_well_formed(bytes, limits) {
        Some(model) => Ok(model),
        None => read_obj_within(bytes, limits),
    }
}

/// Reads the OBJ model `reader` gives a piece at a time, never holding its
/// whole text, when the model is well formed: `None` when it is not, or
/// cannot be read to its end — then [`read_obj`] on the file's bytes says
/// where and what.
pub fn read_well_formed_obj(reader: impl Read + Send) -> Option<ObjModel> {
    read_well_formed(reader, Limits::default())
}

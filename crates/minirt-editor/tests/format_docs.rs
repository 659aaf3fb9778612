//! `docs/format.md`'s element tables are the ones the element docs make
//! (`minirt_editor::reference`): a change of the format's table shows in
//! the user's docs. `UPDATE_DOCS=1` rewrites them.

use std::path::Path;

#[test]
fn the_element_tables_of_the_format_docs_are_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/format.md");
    let docs = std::fs::read_to_string(&path).expect("docs/format.md");
    let current = minirt_editor::reference::updated(&docs).expect("the docs have the table markers");
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(&path, &current).expect("docs/format.md written");
        return;
    }
    assert!(
        current == docs,
        "docs/format.md's element tables are out of date: run `UPDATE_DOCS=1 cargo test -p minirt-editor --test format_docs`"
    );
}

//! Every example scene in `scenes/` parses without warnings and renders (at a
//! small size, one sample) to an image that is not blank.

use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::Scene;
use std::path::Path;

#[test]
fn example_scenes_parse_and_render() {
    let directory = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let mut paths: Vec<_> = std::fs::read_dir(&directory)
        .expect("scenes/ exists")
        .filter_map(|entry| entry.ok().map(|entry| entry.path()))
        .filter(|path| path.extension().is_some_and(|extension| extension == "rt"))
        .collect();
    paths.sort();
    assert!(
        paths.len() >= 5,
        "expected the example scenes in {}",
        directory.display()
    );
    for path in paths {
        let loader = minirt::FileLoader::for_scene_file(&path);
        let options = minirt::LoadOptions {
            loader: &loader,
            ..Default::default()
        };
        let loaded =
            Scene::from_file_with(&path, options).unwrap_or_else(|error| panic!("{}: {error:?}", path.display()));
        assert!(loaded.warnings.is_empty(), "{}: {:?}", path.display(), loaded.warnings);
        let scene = loaded.scene;
        let settings = RenderSettings {
            width: 48,
            height: 30,
            samples: 1,
            threads: 2,
            ..RenderSettings::from_scene(&scene)
        };
        let (film, _) = render(&PreparedScene::new(&scene), &settings, &NoProgress).expect("not cancelled");
        let bytes = film.to_rgb8();
        let distinct: std::collections::HashSet<_> = bytes.chunks(3).collect();
        assert!(distinct.len() > 10, "{}: image looks blank", path.display());
    }
}

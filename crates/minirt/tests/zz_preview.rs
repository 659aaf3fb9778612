//! throwaway preview harness (not committed)
use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::Scene;

#[test]
fn preview() {
    let list = std::env::var("PREVIEW").unwrap_or_default();
    for item in list.split(';').filter(|s| !s.is_empty()) {
        let parts: Vec<&str> = item.split(',').collect();
        let (path, out, w, h, samples) = (
            parts[0],
            parts[1],
            parts[2].parse().unwrap(),
            parts[3].parse().unwrap(),
            parts[4].parse().unwrap(),
        );
        let scene = match Scene::from_file(path) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        for w in &scene.warnings {
            eprintln!("warning: {}", w.message);
        }
        let prepared = PreparedScene::new(&scene);
        let mut settings = RenderSettings::from_scene(&scene);
        settings.width = w;
        settings.height = h;
        settings.samples = samples;
        settings.threads = 2;
        let t = std::time::Instant::now();
        let (film, _) = render(&prepared, &settings, &NoProgress).unwrap();
        eprintln!("{path}: {:?}", t.elapsed());
        image::save_buffer(out, &film.to_rgb8(), w, h, image::ColorType::Rgb8).unwrap();
    }
}

//! What the ray-casting examples share: their command line,
//! `SCENE.rt [WIDTH HEIGHT [PASSES …]]`, and reading the scene.

/// Prints `usage` and stops (status 2).
pub fn usage(usage: &str) -> ! {
    eprintln!("{usage}");
    std::process::exit(2);
}

/// The scene `args` names first, and the WIDTH, HEIGHT and PASSES after it
/// (1920, 1080 and 5 when left out; each at least 1). Stops with `usage_line`
/// on a bad number, or with the scene's errors (status 1).
pub fn scene_and_size(args: &[String], usage_line: &str) -> (minirt::Scene, u32, u32, u32) {
    let Some(path) = args.first() else { usage(usage_line) };
    let number = |index: usize, default: u32| match args.get(index) {
        None => default,
        Some(text) => text
            .parse()
            .ok()
            .filter(|&n| n >= 1)
            .unwrap_or_else(|| usage(usage_line)),
    };
    let (width, height, passes) = (number(1, 1920), number(2, 1080), number(3, 5));
    match minirt::Scene::from_file(path) {
        Ok(scene) => (scene, width, height, passes),
        Err(error) => {
            eprintln!("{error}");
            std::process::exit(1);
        }
    }
}

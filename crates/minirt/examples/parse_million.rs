//! Times reading a big scene: `cargo run --release --example parse_million -- FILE`
//! (with no FILE, writes `/tmp/minirt-million.rt`, 1,000,000 triangles, and reads it).
//! Prints the object count and the wall time; run it under `/usr/bin/time -v` for peak memory.

use std::io::Write;
use std::time::Instant;

#[path = "../benches/support/triangle_scene.rs"]
mod triangle_scene;

fn write_million(path: &str) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    triangle_scene::write_triangle_scene(1_000_000, &mut out)?;
    out.flush()
}

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        let path = "/tmp/minirt-million.rt".to_string();
        if let Err(e) = write_million(&path) {
            eprintln!("cannot write {path}: {e}");
            std::process::exit(1);
        }
        path
    });
    let start = Instant::now();
    match minirt::Scene::from_file(&path) {
        Ok(scene) => println!(
            "{} objects in {:.3} s",
            scene.objects.len(),
            start.elapsed().as_secs_f64()
        ),
        Err(error) => {
            eprint!("{error}");
            std::process::exit(1);
        }
    }
}

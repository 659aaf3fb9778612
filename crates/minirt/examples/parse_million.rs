//! Times reading a big scene: `cargo run --release --example parse_million -- FILE`
//! (with no FILE, writes `/tmp/minirt-million.rt`, 1,000,000 triangles, and reads it).
//! Prints the object count and the wall time; run it under `/usr/bin/time -v` for peak memory.

use std::io::Write;
use std::time::Instant;

fn write_million(path: &str) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(out, "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.5")?;
    for i in 0..1_000_000u32 {
        let x = f64::from(i % 1000) * 0.013 - 6.5;
        let y = f64::from(i / 1000) * 0.013 - 6.5;
        writeln!(
            out,
            "tr {x:.6},{y:.6},20.123456 {:.6},{y:.6},20.654321 {x:.6},{:.6},21.000001 {},{},{}",
            x + 0.0125,
            y + 0.0125,
            i % 256,
            (i / 256) % 256,
            255 - i % 256
        )?;
    }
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

//! Parse + resolve speed: a 100,000-triangle scene generated in memory, read
//! with `Scene::from_str`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::fmt::Write;

fn triangle_scene(count: u32) -> String {
    let mut text = String::from("A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.5\n");
    for i in 0..count {
        let x = f64::from(i % 1000) * 0.013 - 6.5;
        let y = f64::from(i / 1000) * 0.013 - 6.5;
        let _ = writeln!(
            text,
            "tr {x:.6},{y:.6},20.123456 {:.6},{y:.6},20.654321 {x:.6},{:.6},21.000001 {},{},{}",
            x + 0.0125,
            y + 0.0125,
            i % 256,
            (i / 256) % 256,
            255 - i % 256
        );
    }
    text
}

fn parse_triangles(c: &mut Criterion) {
    let text = triangle_scene(100_000);
    let mut group = c.benchmark_group("parse");
    group.throughput(Throughput::Bytes(text.len() as u64));
    group.sample_size(20);
    group.bench_function("100k triangles", |b| {
        b.iter(|| minirt::Scene::from_str(&text, "bench.rt").map(|s| s.objects.len()))
    });
    group.finish();
}

criterion_group!(benches, parse_triangles);
criterion_main!(benches);

//! Parse + resolve speed: a 100,000-triangle scene generated in memory, read
//! with `Scene::from_str`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

mod support {
    pub mod triangle_scene;
}

fn triangle_scene(count: u32) -> String {
    let mut bytes = Vec::new();
    let _ = support::triangle_scene::write_triangle_scene(count, &mut bytes);
    String::from_utf8(bytes).unwrap_or_default()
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

//! Whole-render benchmarks: prepare + render of small scenes (one with
//! mirrors and several lights, one anti-aliased), single- and two-threaded.

use criterion::{criterion_group, criterion_main, Criterion};
use minirt::render::{render, NoProgress, PreparedScene, RenderSettings};
use minirt::Scene;
use std::hint::black_box;

const MIRRORS: &str = "\
R 160 120
C 0,1.5,7 0,-0.15,-1 60 1 3
A 0.15 255,255,255
L -4,6,5 0.7 255,230,200
L 5,3,4 0.4 160,180,255
M mirror 230,230,230 0.7
pl 0,-1,0 0,1,0 200,200,200
sp -1.3,0.2,0 2.2 255,255,255 mirror
sp 1.3,0.2,0 2.2 220,60,50
cy 0,-0.5,2.5 0,1,0 1 1 60,200,90
co 2.5,1,2 0,-1,0 0.6 2 230,160,40
tr -3,-1,-2 -1,-1,-3 -2,1.5,-2.5 120,80,220
";

const ANTIALIASED: &str = "\
R 96 72
C 0,0,5 0,0,-1 50 16 1
A 0.2 255,255,255
L 3,4,6 0.8
sp -0.6,0,0 1.6 230,230,230
sp 0.8,0.3,-1 1.6 50,120,230
pl 0,-0.8,0 0,1,0 180,180,180
";

fn bench_scene(criterion: &mut Criterion, name: &str, text: &str) {
    let scene = match Scene::from_str(text, name) {
        Ok(scene) => scene,
        Err(error) => panic!("{name}: {error:?}"),
    };
    let prepared = PreparedScene::new(&scene);
    for threads in [1, 2] {
        let settings = RenderSettings {
            threads,
            ..RenderSettings::from_scene(&scene)
        };
        criterion.bench_function(&format!("render {name} {threads} thread(s)"), |bencher| {
            bencher.iter(|| render(black_box(&prepared), &settings, &NoProgress))
        });
    }
    criterion.bench_function(&format!("prepare {name}"), |bencher| {
        bencher.iter(|| PreparedScene::new(black_box(&scene)))
    });
}

fn renders(criterion: &mut Criterion) {
    bench_scene(criterion, "mirrors", MIRRORS);
    bench_scene(criterion, "antialiased", ANTIALIASED);
}

criterion_group!(benches, renders);
criterion_main!(benches);

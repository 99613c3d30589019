//! Generation time per stage for the robots in robots/: `cargo bench -p dyngen`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    for file in ["planar2.toml", "puma560.toml", "stanford.toml"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
        let src = std::fs::read_to_string(&path).unwrap();
        let robot = dyngen::parse(&src, file).unwrap();
        let mut model = dyngen::Model::new(&robot);
        dyngen::emit::derive(&mut model, &dyngen::Options::default());
        let module = dyngen::emit::module(&mut model.clone(), &dyngen::Options::default());
        let mut g = c.benchmark_group(file);
        g.sample_size(20);
        g.bench_function("parse", |b| b.iter(|| dyngen::parse(black_box(&src), file).unwrap()));
        g.bench_function("model", |b| {
            b.iter(|| {
                let mut m = dyngen::Model::new(black_box(&robot));
                dyngen::emit::derive(&mut m, &dyngen::Options::default());
                m
            })
        });
        // Writing the module from a model whose stages are built (the clone is part of it).
        g.bench_function("emit", |b| {
            b.iter(|| dyngen::emit::module(&mut black_box(&model).clone(), &dyngen::Options::default()))
        });
        g.bench_function("format", |b| b.iter(|| dyngen::emit::format_file(file, black_box(&module.tokens))));
        g.bench_function("all", |b| {
            b.iter(|| dyngen::generate_file(black_box(&robot), &dyngen::Options::default()).unwrap())
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

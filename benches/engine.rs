//! Engine paths on the dissertation's 2,401-run grid (the thesis formulation): the one-run
//! path, the lock-step batch paths, and the batch engine on all cores; then the default model
//! (`corrected` + classic `rk4`) on the same grid, widest path only (its scalar path takes minutes).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use latdyn::model::{simulate_many, Workspace};
use latdyn::model::{Engine, ModelConfig, Named, Params};
use latdyn::study::{parse, Grid};
use rayon::prelude::*;
use std::path::Path;

fn grid_points() -> Vec<Params> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/studies/grau2002/factorial.yaml")).unwrap();
    let study = parse(Path::new("factorial.yaml"), &text).unwrap();
    let grid = Grid::new(&study);
    grid.points(0..grid.len()).map(|p| p.params).collect()
}

fn engines(c: &mut Criterion) {
    let points = grid_points();
    let model = ModelConfig::THESIS;
    let mut g = c.benchmark_group("thesis_2401_runs");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points.len() as u64));
    for engine in [Engine::Scalar, Engine::Portable, Engine::Avx2, Engine::Avx512] {
        if !engine.available() {
            eprintln!("skipping {}: not available on this CPU", engine.name());
            continue;
        }
        g.bench_function(format!("{}_1_thread", engine.name()), |b| {
            b.iter(|| simulate_many(&points, &model, engine, &mut Workspace::default()))
        });
    }
    for engine in [Engine::Scalar, Engine::Auto] {
        g.bench_function(format!("{}_all_threads", engine.resolve().name()), |b| {
            b.iter(|| {
                points
                    .par_chunks(64)
                    .map_init(Workspace::default, |ws, c| simulate_many(c, &model, engine, ws))
                    .flatten_iter()
                    .collect::<Vec<_>>()
            })
        });
    }
    g.finish();
    let model = ModelConfig::default();
    let mut g = c.benchmark_group("default_model_2401_runs");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points.len() as u64));
    let engine = Engine::Auto;
    g.bench_function(format!("{}_1_thread", engine.resolve().name()), |b| {
        b.iter(|| simulate_many(&points, &model, engine, &mut Workspace::default()))
    });
    g.finish();
}

criterion_group!(benches, engines);
criterion_main!(benches);

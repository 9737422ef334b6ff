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

/// The cost of a property-file tire: the medium car's default model (`corrected` + `rk4`) on
/// 256 runs (krf × krs, 16 × 16), piecewise tire against the Chrono sedan's PAC2002 file on both
/// axles, widest path, one thread. Target: the file tire at most 2× the piecewise tire per run.
fn file_tire(c: &mut Criterion) {
    use latdyn::model::{AxleTires, Preset, TireFile};
    let sedan =
        TireFile::load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/data/tires/chrono-sedan-pac2002.tir"))).unwrap();
    let points = |tires: AxleTires| -> Vec<Params> {
        (0..256)
            .map(|i| {
                let mut p = Preset::Medium.params();
                p.front_roll_stiffness_coeff = 0.5 + (i % 16) as f64 / 15.0;
                p.rear_roll_stiffness_coeff = 0.5 + (i / 16) as f64 / 15.0;
                p.tires = tires;
                p
            })
            .collect()
    };
    let model = ModelConfig::default();
    let mut g = c.benchmark_group("file_tire_256_runs");
    g.sample_size(10);
    g.throughput(Throughput::Elements(256));
    for (name, tires) in
        [("piecewise", AxleTires::default()), ("pac2002", AxleTires { front: Some(sedan), rear: Some(sedan) })]
    {
        let pts = points(tires);
        for engine in [Engine::Avx512, Engine::Avx2] {
            if engine.available() {
                g.bench_function(format!("{name}_{}", engine.name()), |b| {
                    b.iter(|| simulate_many(&pts, &model, engine, &mut Workspace::default()))
                });
            }
        }
    }
    g.finish();
}

/// Trims of the `corrected` model at the grid's 2,401 points (target: ≥ 100,000 per second on 2
/// cores), and the steady responses' derivatives with respect to k = 3 parameters (target: at most
/// (1 + k) times the trim).
fn trims(c: &mut Criterion) {
    use latdyn::model::{steady_state, steady_state_derivatives, Param, SteadyResponse, TrimTarget};
    let points = grid_points();
    let model = ModelConfig::default();
    let mut g = c.benchmark_group("corrected_2401_trims");
    g.sample_size(10);
    g.throughput(Throughput::Elements(points.len() as u64));
    g.bench_function("trim_all_threads", |b| {
        b.iter(|| {
            points.par_iter().map(|p| steady_state(p, &model, TrimTarget::SteerDeg(p.steer_deg))).collect::<Vec<_>>()
        })
    });
    g.bench_function("trim_1_thread", |b| {
        b.iter(|| points.iter().map(|p| steady_state(p, &model, TrimTarget::SteerDeg(p.steer_deg))).collect::<Vec<_>>())
    });
    let parameters = [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM];
    g.bench_function("trim_and_derivatives_k3_1_thread", |b| {
        b.iter(|| {
            points
                .iter()
                .map(|p| {
                    steady_state_derivatives(
                        p,
                        &model,
                        TrimTarget::SteerDeg(p.steer_deg),
                        &parameters,
                        SteadyResponse::ALL,
                    )
                })
                .collect::<Vec<_>>()
        })
    });
    g.finish();
}

/// Exact derivatives of a run's time responses with respect to k parameters (dual numbers
/// through the integrator and metrics) against the run alone: the medium car's default model,
/// a 10 s step and a 1 Hz sine steer, one thread. Target: at most (1 + k) times the run.
fn time_derivatives(c: &mut Criterion) {
    use latdyn::model::{response_derivatives, simulate, simulate_maneuver, Maneuver, ManeuverKind, Param, Preset};
    let model = ModelConfig::default();
    let p = Preset::Medium.params();
    let all = [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM, Param::CorneringStiffnessNPerRad];
    let mut g = c.benchmark_group("time_response_derivatives");
    g.sample_size(10);
    g.bench_function("step_run", |b| b.iter(|| simulate(&p, &model).unwrap()));
    for k in [1, 2, 3, 4] {
        g.bench_function(format!("step_derivatives_k{k}"), |b| {
            b.iter(|| response_derivatives(&p, &model, None, &all[..k]).unwrap())
        });
    }
    let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    let mut q = p;
    q.frequency_hz = 1.0;
    q.duration_s = sine.default_duration_s(&q).unwrap();
    g.bench_function("sine_run", |b| b.iter(|| simulate_maneuver(&q, &model, &sine).unwrap()));
    for k in [1, 4] {
        g.bench_function(format!("sine_derivatives_k{k}"), |b| {
            b.iter(|| response_derivatives(&q, &model, Some(&sine), &all[..k]).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, engines, file_tire, trims, time_derivatives);
criterion_main!(benches);

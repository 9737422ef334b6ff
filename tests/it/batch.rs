//! Every engine path gives, bit for bit, what the one-run path gives: random points, every model
//! choice, non-finite and wheel-lift runs included.

use latdyn::model::*;
use proptest::prelude::*;

fn bits(o: &RunOutcome) -> (RunStatus, Option<u64>, Vec<Option<u64>>) {
    (o.status, o.status_time_s.map(f64::to_bits), o.response.values().iter().map(|v| v.map(f64::to_bits)).collect())
}

use crate::common::every_model as models;

fn batch_paths() -> Vec<Engine> {
    let paths: Vec<Engine> =
        [Engine::Portable, Engine::Avx2, Engine::Avx512].into_iter().filter(|e| e.available()).collect();
    for e in [Engine::Avx2, Engine::Avx512] {
        if !e.available() {
            eprintln!("note: {} is not available on this CPU; its bit-identity is not checked here", e.name());
        }
    }
    paths
}

/// 33 runs (two full batches of 16, four of 8, and a scalar tail) around a random point.
fn point_set(seed: (f64, f64, f64, f64, f64, f64)) -> Vec<Params> {
    let (m, iz, sf, krs, steer, v) = seed;
    (0..33)
        .map(|k| {
            let mut p = Preset::ALL[k % 3].params();
            let f = 1.0 + 0.03 * k as f64;
            p.mass_kg *= m * f;
            p.yaw_inertia_kgm2 *= iz;
            p.stability_factor *= sf;
            p.rear_roll_stiffness_coeff *= krs * f;
            p.steer_deg = steer * if k % 2 == 0 { 1.0 } else { -1.0 };
            p.speed_mps = v;
            p.duration_s = 1.5;
            match k {
                // wheel lift: a stiff rear axle, a narrow track and a large steer
                5 => {
                    p.rear_roll_stiffness_coeff = 2.5;
                    p.stability_factor = 0.6;
                    p.steer_deg = 6.0;
                }
                // non-finite: zero friction divides the normalized slip by zero
                11 => {
                    p.friction_mu0 = 0.0;
                    p.friction_load_slope = 0.0;
                }
                _ => {}
            }
            p
        })
        .collect()
}

#[test]
fn the_sample_set_holds_lift_and_non_finite_runs() {
    let pts = point_set((1.0, 1.0, 1.0, 1.0, 2.0, 20.0));
    let model = ModelConfig::THESIS;
    let statuses: Vec<RunStatus> = pts.iter().map(|p| simulate(p, &model).unwrap().status).collect();
    assert!(statuses.contains(&RunStatus::NonFinite), "{statuses:?}");
    assert!(statuses.iter().any(|s| matches!(s, RunStatus::WheelLift | RunStatus::TwoWheelLift)), "{statuses:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    #[test]
    fn every_path_is_bit_identical_to_the_one_run_path(
        seed in (0.6f64..1.4, 0.6f64..1.4, 0.6f64..1.4, 0.6f64..1.4, 0.3f64..4.0, 8.0f64..30.0),
    ) {
        let pts = point_set(seed);
        for model in models() {
            let scalar: Vec<_> = pts.iter().map(|p| bits(&simulate(p, &model).unwrap())).collect();
            for engine in batch_paths() {
                let got = simulate_many(&pts, &model, engine, &mut Workspace::default());
                let got: Vec<_> = got.iter().map(bits).collect();
                prop_assert_eq!(&got, &scalar, "engine {} model {:?}", engine.name(), model);
            }
        }
    }
}

/// Steady Vy and Ω of either sign in one batch (the corrected physics at 10 and 25 m/s, steers
/// of both signs), so the lanes' extremes along each sign are checked against the one-run path.
#[test]
fn every_path_is_bit_identical_when_the_steady_values_take_either_sign() {
    let mut pts = point_set((1.0, 1.0, 1.0, 1.0, 2.0, 10.0));
    pts.extend(point_set((1.0, 1.0, 1.0, 1.0, 2.0, 25.0)));
    let signs: std::collections::BTreeSet<(bool, bool)> = pts
        .iter()
        .filter_map(|p| {
            let d = simulate(p, &ModelConfig::default()).unwrap().response;
            Some((d.steady_vy_mps? > 0.0, d.steady_yaw_rate_radps? > 0.0))
        })
        .collect();
    assert_eq!(signs.len(), 4, "every pair of signs: {signs:?}");
    for model in models() {
        let scalar: Vec<_> = pts.iter().map(|p| bits(&simulate(p, &model).unwrap())).collect();
        for engine in batch_paths() {
            let got: Vec<_> = simulate_many(&pts, &model, engine, &mut Workspace::default()).iter().map(bits).collect();
            assert_eq!(got, scalar, "engine {} model {:?}", engine.name(), model);
        }
    }
}

/// The presets over their whole 10 s, with a wheel-lift and a non-finite run among them.
fn presets_full_length() -> Vec<Params> {
    let mut pts: Vec<Params> = (0..17).map(|k| Preset::ALL[k % 3].params()).collect();
    for (k, p) in pts.iter_mut().enumerate() {
        p.steer_deg *= 1.0 + 0.1 * k as f64;
    }
    pts[4].rear_roll_stiffness_coeff = 2.0;
    pts[4].steer_deg = 6.0;
    pts[9].friction_mu0 = 0.0;
    pts[9].friction_load_slope = 0.0;
    pts
}

#[test]
fn every_path_is_bit_identical_on_the_presets_over_their_whole_runs() {
    let pts = presets_full_length();
    for model in models() {
        let scalar: Vec<_> = pts.iter().map(|p| bits(&simulate(p, &model).unwrap())).collect();
        for engine in batch_paths() {
            let got: Vec<_> = simulate_many(&pts, &model, engine, &mut Workspace::default()).iter().map(bits).collect();
            assert_eq!(got, scalar, "engine {} model {:?}", engine.name(), model);
        }
    }
}

/// Rows do not depend on which runs share a batch: the slices threads take differ by thread count.
#[test]
fn rows_do_not_depend_on_how_the_runs_are_split_between_threads() {
    let pts = point_set((1.1, 0.9, 1.0, 1.2, 2.5, 22.0));
    for model in [ModelConfig::THESIS, ModelConfig::default()] {
        let whole: Vec<_> =
            simulate_many(&pts, &model, Engine::Auto, &mut Workspace::default()).iter().map(bits).collect();
        for chunk in [1, 5, 8, 16, 17, 64] {
            let mut ws = Workspace::default();
            let split: Vec<_> =
                pts.chunks(chunk).flat_map(|c| simulate_many(c, &model, Engine::Auto, &mut ws)).collect();
            assert_eq!(split.iter().map(bits).collect::<Vec<_>>(), whole, "slices of {chunk}");
        }
    }
}

#[test]
fn a_path_the_cpu_lacks_falls_back_instead_of_faulting() {
    for &e in Engine::ALL {
        assert!(e.resolve().available(), "{} resolves to an available path", e.name());
    }
    assert_eq!(Engine::Scalar.lanes(), 1);
}

/// Front and rear Cα apart in some lanes and a compliant steering system in others (rigid in the
/// rest): every path gives the one-run path's bits, and Cα,f = Cα,r = Cα given explicitly gives
/// the bits of Cα alone (the same operations on the same values).
#[test]
fn every_path_is_bit_identical_with_per_axle_stiffness_and_steering_compliance() {
    let plain = point_set((1.0, 1.0, 1.0, 1.0, 2.0, 20.0));
    let mut pts = plain.clone();
    for (k, p) in pts.iter_mut().enumerate() {
        if k % 3 == 1 {
            (p.front_cornering_stiffness_n_per_rad, p.rear_cornering_stiffness_n_per_rad) = (42_000.0, 61_000.0);
        }
        if k % 4 == 2 {
            p.steering_compliance_deg_per_kn = 0.2 + 0.05 * k as f64;
        }
    }
    let solving: Vec<ModelConfig> =
        models().into_iter().filter(|m| pts.iter().all(|p| m.refusal(p).is_none())).collect();
    assert!(!solving.is_empty(), "some model solves a compliant steering system");
    for model in &solving {
        let scalar: Vec<_> = pts.iter().map(|p| bits(&simulate(p, model).unwrap())).collect();
        assert!(scalar.iter().zip(&plain).any(|(s, p)| *s != bits(&simulate(p, model).unwrap())), "the parameters act");
        for engine in batch_paths() {
            let got: Vec<_> = simulate_many(&pts, model, engine, &mut Workspace::default()).iter().map(bits).collect();
            assert_eq!(got, scalar, "engine {} model {:?}", engine.name(), model);
        }
    }
    for model in models() {
        let explicit: Vec<Params> = plain
            .iter()
            .map(|p| Params {
                front_cornering_stiffness_n_per_rad: p.cornering_stiffness_n_per_rad,
                rear_cornering_stiffness_n_per_rad: p.cornering_stiffness_n_per_rad,
                ..*p
            })
            .collect();
        for (p, q) in plain.iter().zip(&explicit) {
            assert_eq!(bits(&simulate(p, &model).unwrap()), bits(&simulate(q, &model).unwrap()), "{model:?}");
        }
    }
}

/// The printed code has a rigid steering system: a compliant one is refused, not ignored.
#[test]
fn the_printed_code_refuses_a_compliant_steering_system() {
    let p = Params { steering_compliance_deg_per_kn: 0.3, ..Preset::Medium.params() };
    let e = simulate(&p, &ModelConfig::THESIS).unwrap_err().to_string();
    assert!(e.contains("needs formulation corrected with integrator rk4"), "{e}");
    assert!(simulate(&p, &ModelConfig::default()).is_ok());
}

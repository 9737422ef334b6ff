//! End-to-end checks of the engine against the printed code's numbers, the figures of
//! Appendix A, and physical properties (mirror symmetry, convergence).

use latdyn::model::*;
use proptest::prelude::*;

fn thesis() -> ModelConfig {
    ModelConfig::THESIS
}

fn run(preset: Preset, model: ModelConfig) -> RunOutcome {
    simulate(&preset.params(), &model).unwrap()
}

fn close(actual: Option<f64>, expected: f64, rel: f64) {
    let a = actual.expect("value present");
    assert!(((a - expected) / expected).abs() <= rel, "{a} vs {expected}");
}

#[test]
fn medium_thesis_gives_the_printed_codes_numbers() {
    let r = run(Preset::Medium, thesis());
    assert_eq!(r.status, RunStatus::Ok);
    let d = r.response;
    close(d.steady_vy_mps, -0.479171894084, 1e-11);
    close(d.steady_yaw_rate_radps, 0.126195443786, 1e-11);
    close(d.rise_time_vy_s, 0.33625, 1e-12);
    close(d.rise_time_yaw_rate_s, 0.10375, 1e-12);
    close(d.peak_time_vy_s, 0.55125, 1e-12);
    close(d.peak_time_yaw_rate_s, 0.25125, 1e-12);
    close(d.peak_to_steady_vy, 1.0662082699, 1e-10);
    close(d.peak_to_steady_yaw_rate, 1.1773828232, 1e-10);
}

#[test]
fn small_and_suv_thesis_give_the_printed_codes_numbers() {
    let s = run(Preset::Small, thesis()).response;
    close(s.steady_vy_mps, -0.297432457476, 1e-11);
    close(s.steady_yaw_rate_radps, 0.143802781217, 1e-11);
    let u = run(Preset::Suv, thesis()).response;
    close(u.steady_vy_mps, -0.552508171213, 1e-11);
    close(u.steady_yaw_rate_radps, 0.106881209875, 1e-11);
}

/// Regression: the default model was the printed code with B's rear sign flipped, a model nobody
/// ever ran; a new study now gets eq. 4.1 as written with classic RK4 and ISO 7401's response data.
#[test]
fn the_default_model_is_the_corrected_physics_with_classic_rk4() {
    let d = ModelConfig::default();
    assert_eq!((d.formulation, d.integrator), (Formulation::Corrected, Integrator::Rk4));
    assert_eq!((d.tire, d.metrics), (TireModel::Piecewise, MetricsDef::Iso7401));
    let flipped = ModelConfig { formulation: Formulation::ThesisBRearSignFlipped, ..thesis() };
    let r = run(Preset::Medium, flipped).response;
    close(r.steady_vy_mps, -0.469697427486, 1e-9);
    close(r.steady_yaw_rate_radps, 0.127635667701, 1e-9);
}

#[test]
fn overshoot_is_peak_to_steady_minus_one_in_percent() {
    let d = run(Preset::Medium, thesis()).response;
    let r = d.peak_to_steady_yaw_rate.unwrap();
    assert_eq!(d.overshoot_yaw_rate_pct, Some(100.0 * (r - 1.0)));
}

#[test]
fn corrected_physics_differs_from_thesis_and_is_still_a_stable_understeer_response() {
    let corrected = ModelConfig { formulation: Formulation::Corrected, ..thesis() };
    for &p in Preset::ALL {
        let t = run(p, thesis());
        let c = run(p, corrected);
        assert_eq!(c.status, RunStatus::Ok, "{p}");
        let (tw, cw) = (t.response.steady_yaw_rate_radps.unwrap(), c.response.steady_yaw_rate_radps.unwrap());
        // the printed CN doubles the centripetal term: the thesis car turns less sharply
        assert!(cw > tw * 1.2, "{p}: corrected yaw rate {cw} vs thesis {tw}");
        // yaw rate below the neutral-steer value V·δ/l: understeer in both
        let neutral = 20.0 * 2f64.to_radians() / p.params().wheelbase_m;
        assert!(cw < neutral && tw < neutral, "{p}");
    }
}

fn trace(model: ModelConfig, duration_s: f64) -> Vec<TraceSample> {
    let mut p = Preset::Medium.params();
    p.duration_s = duration_s;
    simulate_traced(&p, &model).unwrap().1
}

#[test]
fn tire_models_give_nearly_identical_time_histories_as_figures_a6_a7_show() {
    // Figures A.6–A.7: medium car, 5 s, 2° step steer at 20 m/s; the curves overlap at plot scale.
    let pw = trace(thesis(), 5.0);
    let mf = trace(ModelConfig { tire: TireModel::MagicFormula, ..thesis() }, 5.0);
    let max_dev = |f: fn(&TraceSample) -> f64| pw.iter().zip(&mf).map(|(a, b)| (f(a) - f(b)).abs()).fold(0.0, f64::max);
    let vy_scale = pw.iter().map(|s| s.vy_mps.abs()).fold(0.0, f64::max);
    let yaw_scale = pw.iter().map(|s| s.yaw_rate_radps.abs()).fold(0.0, f64::max);
    let dvy = max_dev(|s| s.vy_mps) / vy_scale;
    let dyaw = max_dev(|s| s.yaw_rate_radps) / yaw_scale;
    // measured: 0.31 % of the largest |Vy| and 0.21 % of the largest |Ω|; half a percent is
    // about one line width at the figures' scale
    assert!(dvy < 0.005, "lateral velocity differs by {:.2} % of its peak", 100.0 * dvy);
    assert!(dyaw < 0.005, "yaw rate differs by {:.2} % of its peak", 100.0 * dyaw);
}

#[test]
fn trace_records_loads_that_balance_the_weight_and_the_dissertation_other_outputs() {
    let t = trace(thesis(), 1.0);
    assert_eq!(t.len(), 801);
    assert_eq!(t[800].t_s, 800.0 * 1.25e-3);
    for s in &t {
        let e = s.eval.expect("every sample carries its evaluation");
        let total: f64 = e.normal_load_n.iter().sum();
        assert!((total - 1500.0 * 9.81).abs() < 1e-6);
        assert!(s.lateral_accel_mps2().unwrap().is_finite());
    }
    // the outer wheels (1 front left, 4 rear left) carry more load in this left turn
    let e = t[400].eval.unwrap();
    assert!(e.normal_load_n[0] > e.normal_load_n[1] && e.normal_load_n[3] > e.normal_load_n[2]);
}

#[test]
fn trace_and_plain_run_agree_exactly() {
    for model in
        [thesis(), ModelConfig { integrator: Integrator::Rk4, formulation: Formulation::Corrected, ..thesis() }]
    {
        let p = Preset::Small.params();
        let (traced, _) = simulate_traced(&p, &model).unwrap();
        assert_eq!(traced, simulate(&p, &model).unwrap());
    }
}

fn yaw_at_one_second(model: ModelConfig, step: f64) -> (f64, f64) {
    let mut p = Preset::Medium.params();
    p.duration_s = 1.0;
    p.step_s = step;
    let t = simulate_traced(&p, &model).unwrap().1;
    let last = t.last().unwrap();
    (last.vy_mps, last.yaw_rate_radps)
}

#[test]
fn rk4_converges_at_fourth_order_as_the_step_shrinks() {
    // Magic Formula: a smooth right-hand side, so the classic order shows.
    let model = ModelConfig {
        formulation: Formulation::Corrected,
        tire: TireModel::MagicFormula,
        integrator: Integrator::Rk4,
        metrics: MetricsDef::Thesis,
    };
    let reference = yaw_at_one_second(model, 1.0 / 3200.0);
    let err = |h: f64| {
        let (vy, w) = yaw_at_one_second(model, h);
        (vy - reference.0).abs().max((w - reference.1).abs())
    };
    let (e1, e2, e3) = (err(0.02), err(0.01), err(0.005));
    assert!(e1 / e2 > 12.0 && e2 / e3 > 12.0, "error ratios {} {}", e1 / e2, e2 / e3);
}

#[test]
fn rk4_with_the_piecewise_tire_still_converges() {
    let model = ModelConfig { formulation: Formulation::Corrected, integrator: Integrator::Rk4, ..thesis() };
    let reference = yaw_at_one_second(model, 1.0 / 6400.0);
    let err = |h: f64| {
        let (vy, w) = yaw_at_one_second(model, h);
        (vy - reference.0).abs().max((w - reference.1).abs())
    };
    let (e1, e2, e3) = (err(0.01), err(0.005), err(0.0025));
    assert!(e1 > e2 && e2 > e3 && e3 < 1e-6, "errors {e1} {e2} {e3}");
}

#[test]
fn a_negative_discriminant_or_impossible_speed_is_non_finite_not_a_panic() {
    let mut p = Preset::Medium.params();
    p.steer_deg = 60.0;
    p.speed_mps = 80.0;
    let r = simulate(&p, &thesis()).unwrap();
    assert_ne!(r.status, RunStatus::Ok);
    // zero friction: the normalized slip Cα·tanα/(µFz) divides by zero on the first step
    let mut p = Preset::Medium.params();
    p.friction_mu0 = 0.0;
    p.friction_load_slope = 0.0;
    let r = simulate(&p, &thesis()).unwrap();
    assert_eq!(r.status, RunStatus::NonFinite);
    assert_eq!(r.response, ResponseData::missing());
}

#[test]
fn a_stiff_rear_axle_lifts_a_wheel_and_says_so() {
    let mut p = Preset::Medium.params();
    p.rear_roll_stiffness_coeff = 2.0;
    p.steer_deg = 6.0;
    let r = simulate(&p, &thesis()).unwrap();
    assert!(matches!(r.status, RunStatus::WheelLift | RunStatus::TwoWheelLift), "{:?}", r.status);
}

fn arb_point() -> impl Strategy<Value = Params> {
    (0.5f64..1.5, 0.5f64..1.5, 0.5f64..1.5, 0.5f64..1.5, 0.85f64..1.15, 0.2f64..4.0, 5.0f64..30.0).prop_map(
        |(m, iz, sf, krs, b, steer, v)| {
            let mut p = Preset::Medium.params();
            p.mass_kg *= m;
            p.yaw_inertia_kgm2 *= iz;
            p.stability_factor *= sf;
            p.rear_roll_stiffness_coeff *= krs;
            p.cg_to_rear_axle_m *= b;
            p.steer_deg = steer;
            p.speed_mps = v;
            p.duration_s = 1.0;
            p
        },
    )
}

fn all_models() -> Vec<ModelConfig> {
    let mut out = Vec::new();
    for &formulation in Formulation::ALL {
        for &tire in TireModel::ALL {
            for &integrator in Integrator::ALL {
                out.push(ModelConfig { formulation, tire, integrator, metrics: MetricsDef::Thesis });
            }
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn mirrored_steer_gives_exactly_mirrored_vy_and_yaw_rate(p in arb_point(), k in 0usize..12) {
        let model = all_models()[k];
        let mut mirrored = p;
        mirrored.steer_deg = -p.steer_deg;
        let (_, a) = simulate_traced(&p, &model).unwrap();
        let (_, b) = simulate_traced(&mirrored, &model).unwrap();
        for (x, y) in a.iter().zip(&b) {
            if x.vy_mps.is_finite() {
                // exact negation (== also equates the ±0 of the first sample)
                prop_assert!(x.vy_mps == -y.vy_mps, "{} vs {}", x.vy_mps, y.vy_mps);
                prop_assert!(x.yaw_rate_radps == -y.yaw_rate_radps);
            }
        }
    }
}

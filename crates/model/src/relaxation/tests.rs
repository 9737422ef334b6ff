//! The relaxation length: σ from a property file, the lag off and small, the frequency response
//! against the lagged bicycle model, and the step's steady state.

use super::*;
use crate::batch::{simulate_many, Engine, Workspace};
use crate::dynamics::Formulation;
use crate::integrator::Integrator;
use crate::linear::{bicycle, relaxed_frequency_response};
use crate::maneuver::{simulate_maneuver, simulate_many_maneuvers, Maneuver, ManeuverKind};
use crate::metrics::MetricsDef;
use crate::params::{AxleTires, Param, Preset};
use crate::response::HandlingMetric;
use crate::simulate::{simulate, simulate_traced, trace_columns, ModelConfig, SimulateError};
use crate::tire::{TireFile, TireModel, TireScaling};

const CORRECTED_RK4: ModelConfig = ModelConfig {
    formulation: Formulation::Corrected,
    tire: TireModel::Piecewise,
    integrator: Integrator::Rk4,
    metrics: MetricsDef::Thesis,
};

fn sedan() -> &'static TireFile {
    crate::file_tire_checks::tire("chrono-sedan-pac2002.tir")
}

/// The medium car on Chrono's sedan PAC2002 tire front and rear.
fn on_file_tires(from_file: bool) -> Params {
    let tire = Some(sedan());
    Params { tires: AxleTires { front: tire, rear: tire }, relaxation_from_file: from_file, ..Preset::Medium.params() }
}

fn wrap_deg(x: f64) -> f64 {
    (x + 180.0).rem_euclid(360.0) - 180.0
}

#[test]
fn sigma_from_the_file_is_pacejkas_pty_form_at_each_wheels_load() {
    let mut p = on_file_tires(true);
    p.rear_tire_scaling = TireScaling { lfzo: 1.2, ..TireScaling::ONE };
    let r = RelaxationLength::<f64>::new(&|_| p, 0.0).unwrap();
    let c = sedan().coefficients;
    let (pty1, pty2, r0, fz0, lfzo) = (2.1439, 1.9829, 0.344, 4850.0, 0.81);
    assert_eq!((c.pty1, c.pty2, c.unloaded_radius, c.fnomin, c.lfzo, c.lsgal), (pty1, pty2, r0, fz0, lfzo, 1.0));
    for fz in [500.0, 2000.0, 3679.0, 4850.0, 9000.0, 20000.0] {
        let got = r.lengths(&[fz; 4]);
        for (k, scale) in [(0, 1.0), (1, 1.0), (2, 1.2), (3, 1.2)] {
            // σα = PTY1·sin(2·atan(Fz/(PTY2·Fz0·λFz0)))·R0·λFz0·λσα, with libm's sin and atan
            let l = lfzo * scale;
            let want = pty1 * (2.0 * (fz / (pty2 * fz0 * l)).atan()).sin() * r0 * l;
            assert!((got[k] - want).abs() <= 1e-12 * want, "Fz {fz}, wheel {k}: {} vs {want}", got[k]);
        }
    }
    // its peak PTY1·R0·λFz0 at Fz = PTY2·Fz0′
    let peak = r.lengths(&[pty2 * fz0 * lfzo; 4])[0];
    assert!((peak - pty1 * r0 * lfzo).abs() < 1e-15, "{peak}");
}

/// σ = 0 is the unlagged run, and runs with and without σ share a study: every engine gives the
/// one-run path's bits, the σ = 0 runs those of the same runs without the parameter.
#[test]
fn lengths_zero_and_given_in_lock_step_equal_the_one_run_path_and_zero_is_the_unlagged_run() {
    let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    let points: Vec<Params> = (0..37)
        .map(|i| {
            let mut p = if i % 5 == 4 { on_file_tires(i % 2 == 0) } else { Preset::Small.params() };
            p.steer_deg = 0.5 + 0.1 * i as f64;
            p.frequency_hz = 0.8;
            p.relaxation_length_m = if p.relaxation_from_file || i % 3 == 0 { 0.0 } else { 0.1 * (i % 7) as f64 };
            p.steering_compliance_deg_per_kn = if i % 4 == 1 { 0.2 } else { 0.0 };
            p.duration_s = sine.default_duration_s(&p).unwrap();
            p
        })
        .collect();
    assert!(points.iter().any(|p| p.relaxed()) && points.iter().any(|p| !p.relaxed()));
    let one: Vec<_> = points.iter().map(|p| simulate_maneuver(p, &CORRECTED_RK4, &sine).unwrap()).collect();
    for engine in [Engine::Portable, Engine::Auto] {
        assert_eq!(simulate_many_maneuvers(&points, &CORRECTED_RK4, &sine, engine), one, "{engine}");
    }
    let steps: Vec<Params> = points.iter().map(|p| Params { duration_s: 4.0, ..*p }).collect();
    let one: Vec<_> = steps.iter().map(|p| simulate(p, &CORRECTED_RK4).unwrap()).collect();
    for engine in [Engine::Portable, Engine::Auto] {
        assert_eq!(simulate_many(&steps, &CORRECTED_RK4, engine, &mut Workspace::default()), one, "{engine}");
    }
    // the lagged runs differ from the unlagged ones; σ = 0 is the unlagged run whatever else is in the batch
    for (p, out) in steps.iter().zip(&one) {
        let unlagged =
            simulate(&Params { relaxation_length_m: 0.0, relaxation_from_file: false, ..*p }, &CORRECTED_RK4);
        assert_eq!(p.relaxed(), unlagged.as_ref().unwrap() != out, "{p:?}");
    }
}

#[test]
fn as_sigma_shrinks_the_lagged_run_converges_to_the_unlagged_one() {
    let base = Params { duration_s: 3.0, ..Preset::Medium.params() };
    let (_, plain) = simulate_traced(&base, &CORRECTED_RK4).unwrap();
    let peak = plain.iter().map(|s| s.yaw_rate_radps.abs()).fold(0.0, f64::max);
    let mut last = f64::INFINITY;
    for sigma in [0.32, 0.16, 0.08, 0.04, 0.02] {
        let (_, lagged) = simulate_traced(&Params { relaxation_length_m: sigma, ..base }, &CORRECTED_RK4).unwrap();
        let gap =
            plain.iter().zip(&lagged).map(|(a, b)| (a.yaw_rate_radps - b.yaw_rate_radps).abs()).fold(0.0, f64::max);
        eprintln!(
            "σ = {sigma} m: max |ΔΩ| = {gap:e} rad/s ({:.3} % of the peak), {:.3} of the previous",
            100.0 * gap / peak,
            gap / last
        );
        // first order in σ: halving σ halves the gap
        assert!(gap < 0.6 * last, "σ = {sigma}: {gap:e} after {last:e}");
        last = gap;
    }
    assert!(last < 1e-2 * peak, "{last:e}");
}

/// At 0.2° of sine steer the four-wheel model with σ equals the bicycle model whose axles lag
/// by C/(1 + jωσ/V) to 1 % and 1°, and the lag's extra phase grows with the frequency.
#[test]
fn sine_steer_with_relaxation_matches_the_lagged_bicycle_model() {
    let m = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    let compliant = Params { steering_compliance_deg_per_kn: 0.35, ..Preset::Suv.params() };
    let apart = Params {
        front_cornering_stiffness_n_per_rad: 42_000.0,
        rear_cornering_stiffness_n_per_rad: 61_000.0,
        speed_mps: 30.0,
        ..Preset::Small.params()
    };
    let mut worst = (0.0f64, 0.0f64);
    // (the car, σ, whether the extra lag must grow at every frequency: the compliant SUV's
    // resonance moves with σ, so its extra lag is not monotone below 1 Hz)
    for (base, sigma, monotone) in [
        (Preset::Medium.params(), 0.5, true),
        (Params { speed_mps: 30.0, ..Preset::Medium.params() }, 0.5, true),
        (apart, 0.3, true),
        (compliant, 0.8, false),
    ] {
        let mut extra_before = 0.0;
        for f in [0.2, 0.5, 1.0, 2.0, 3.0] {
            let mut p = Params { steer_deg: 0.2, frequency_hz: f, relaxation_length_m: sigma, ..base };
            p.duration_s = m.default_duration_s(&p).unwrap();
            let lagged = simulate_maneuver(&p, &CORRECTED_RK4, &m).unwrap().metrics;
            let plain =
                simulate_maneuver(&Params { relaxation_length_m: 0.0, ..p }, &CORRECTED_RK4, &m).unwrap().metrics;
            let h = relaxed_frequency_response(&p, 1.0, f, [sigma; 2]);
            let g = |x: HandlingMetric| lagged.get(x).unwrap();
            for (gain, phase, hz) in [
                (g(HandlingMetric::YawRateGain), g(HandlingMetric::YawRatePhase), h.yaw_rate),
                (g(HandlingMetric::LateralAccelGain), g(HandlingMetric::LateralAccelPhase), h.lateral_accel),
            ] {
                let eg = (gain - hz.norm()) / hz.norm();
                let ep = wrap_deg(phase - hz.arg().to_degrees());
                worst = (worst.0.max(eg.abs()), worst.1.max(ep.abs()));
                assert!(eg.abs() < 0.01 && ep.abs() < 1.0, "σ {sigma}, {f} Hz: gain {eg:e}, phase {ep} deg");
            }
            // the lag's own phase: simulated, and as the closed forms give it
            let extra = wrap_deg(plain.get(HandlingMetric::YawRatePhase).unwrap() - g(HandlingMetric::YawRatePhase));
            let unlagged = bicycle(&p, 1.0).frequency_response(f, p.speed_mps).yaw_rate;
            let extra_closed = wrap_deg(unlagged.arg().to_degrees() - h.yaw_rate.arg().to_degrees());
            eprintln!(
                "σ {sigma} m, V {} m/s, {f} Hz: yaw-rate phase lag {extra:.3}° more (closed form {extra_closed:.3}°)",
                p.speed_mps
            );
            assert!(!monotone || extra > extra_before, "{f} Hz: {extra} after {extra_before}");
            assert!((extra - extra_closed).abs() < 0.05, "{f} Hz: {extra} vs {extra_closed}");
            extra_before = extra;
        }
    }
    eprintln!("worst gain error {:e}, phase error {} deg", worst.0, worst.1);
}

/// The lag moves no steady state: a step's end equals the unlagged run's to 1e-9 relative,
/// on the normalized tire with a length and on file tires with σ from the file.
#[test]
fn a_steps_steady_state_is_unchanged_by_the_relaxation_length() {
    for (base, lagged) in [
        (Preset::Medium.params(), Params { relaxation_length_m: 0.5, ..Preset::Medium.params() }),
        (Preset::Suv.params(), Params { relaxation_length_m: 1.5, ..Preset::Suv.params() }),
        (on_file_tires(false), on_file_tires(true)),
    ] {
        let (base, lagged) = (Params { duration_s: 20.0, ..base }, Params { duration_s: 20.0, ..lagged });
        let (_, a) = simulate_traced(&base, &CORRECTED_RK4).unwrap();
        let (_, b) = simulate_traced(&lagged, &CORRECTED_RK4).unwrap();
        let (a, b) = (a.last().unwrap(), b.last().unwrap());
        let (ev, ew) = ((a.vy_mps - b.vy_mps) / a.vy_mps, (a.yaw_rate_radps - b.yaw_rate_radps) / a.yaw_rate_radps);
        eprintln!("steady Vy {:e}, Ω {:e} relative", ev, ew);
        assert!(ev.abs() < 1e-9 && ew.abs() < 1e-9, "Vy {ev:e}, Ω {ew:e}");
        // at rest the lagged slips are the kinematic ones
        let slips = b.eval.unwrap().lagged_slip_rad.unwrap();
        assert!((slips[2] - slips[3]).abs() < 1e-12 && slips[0] > slips[2], "{slips:?}");
    }
}

#[test]
fn the_printed_code_refuses_a_relaxation_length_and_time_histories_carry_the_lagged_slips() {
    let p = Params { relaxation_length_m: 0.4, duration_s: 1.0, ..Preset::Medium.params() };
    for model in [ModelConfig::THESIS, ModelConfig { formulation: Formulation::Thesis, ..CORRECTED_RK4 }] {
        let Err(SimulateError::Unsupported(why)) = simulate(&p, &model) else { panic!("{model:?} ran") };
        assert!(why.contains("relaxation_length_m = 0.4") && why.contains("no states for a lagged slip"), "{why}");
    }
    let (_, lagged) = simulate_traced(&p, &CORRECTED_RK4).unwrap();
    let cols = trace_columns(&lagged);
    let slip = cols.iter().find(|c| c.0 == "lagged_slip_angle_fl_deg").unwrap();
    // δ = 2° is applied at t = 0, the lagged slip starts from 0 and rises towards it
    assert_eq!(slip.1[0], 0.0);
    assert!(slip.1[1] > 0.0 && slip.1[1] < slip.1[10] && slip.1[10] < 2.0, "{:?}", &slip.1[..11]);
    let (_, plain) = simulate_traced(&Params { relaxation_length_m: 0.0, ..p }, &CORRECTED_RK4).unwrap();
    assert!(trace_columns(&plain).iter().all(|c| !c.0.starts_with("lagged")));
    let bad = Params { relaxation_from_file: true, ..Preset::Medium.params() };
    assert!(bad.problems().iter().any(|(q, m)| *q == Param::RelaxationLengthM && m.contains("front axle")));
}

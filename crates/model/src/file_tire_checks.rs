//! Vehicles on property-file tires against independent references: the bicycle model with each
//! axle's 2·|Kyα| at its static wheel load, the mirror image of a step, and a steady-state
//! solution of eq. 4.1–4.2 with the load transfer that knows nothing of the integrator.

use crate::dynamics::Formulation;
use crate::integrator::Integrator;
use crate::linear::LinearModel;
use crate::maneuver::{simulate_maneuver, Maneuver, ManeuverKind};
use crate::metrics::MetricsDef;
use crate::params::{AxleTires, Params, Preset, GRAVITY_MPS2};
use crate::response::HandlingMetric;
use crate::simulate::{simulate, simulate_traced, ModelConfig};
use crate::tire::{TireFile, TireModel, TireScaling};
use nalgebra::{Matrix2, Vector2};
use std::path::Path;

const CORRECTED_RK4: ModelConfig = ModelConfig {
    formulation: Formulation::Corrected,
    tire: TireModel::Piecewise,
    integrator: Integrator::Rk4,
    metrics: MetricsDef::Iso7401,
};

/// The property file `name` of `data/tires`, loaded once.
pub(crate) fn tire(name: &str) -> &'static TireFile {
    TireFile::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/tires").join(name)).unwrap()
}

/// The medium car on the Chrono sedan's PAC2002 tire in front and the VW microbus's behind:
/// both asymmetric (PHY1, PVY1, PEY3 ≠ 0), measured on the left.
fn car() -> Params {
    let mut p = Preset::Medium.params();
    p.tires = AxleTires {
        front: Some(tire("chrono-sedan-pac2002.tir")),
        rear: Some(tire("chrono-vw-microbus-185-80r14-pac2002.tir")),
    };
    p
}

/// Static wheel loads (front, rear), N.
fn static_loads(p: &Params) -> (f64, f64) {
    let (l, b) = (p.wheelbase_m, p.cg_to_rear_axle_m);
    let w = p.mass_kg * GRAVITY_MPS2;
    (w * b / l / 2.0, w * (l - b) / l / 2.0)
}

/// The linear bicycle model with axle cornering stiffnesses `cf` and `cr` (N/rad), eq. 4.1's
/// centripetal term once.
fn bicycle_axles(p: &Params, cf: f64, cr: f64) -> LinearModel {
    let (m, iz, v) = (p.mass_kg, p.yaw_inertia_kgm2, p.speed_mps);
    let b = p.cg_to_rear_axle_m;
    let a = p.wheelbase_m - b;
    LinearModel {
        a: Matrix2::new(
            -(cf + cr) / (m * v),
            (b * cr - a * cf) / (m * v) - v,
            (b * cr - a * cf) / (iz * v),
            -(a * a * cf + b * b * cr) / (iz * v),
        ),
        b: Vector2::new(cf / m, a * cf / iz),
    }
}

fn wrap_deg(x: f64) -> f64 {
    (x + 180.0).rem_euclid(360.0) - 180.0
}

/// The property file `name` of `data/tires` with each line whose key `edit` answers for replaced
/// by `key = value`.
fn edited(name: &str, edit: impl Fn(&str) -> Option<f64>) -> &'static TireFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/tires").join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let changed: String = text
        .lines()
        .map(|l| {
            let key = l.split('=').next().unwrap_or_default().trim();
            match edit(key) {
                Some(value) => format!("{key} = {value}\n"),
                None => format!("{l}\n"),
            }
        })
        .collect();
    Box::leak(Box::new(TireFile::parse(&path, &changed).unwrap()))
}

/// `name` with the coefficients of its left/right asymmetry (ply steer and conicity: PHY1,
/// PHY2, PVY1, PVY2; PEY3) set to 0: the same tire, symmetric.
fn symmetric(name: &str) -> &'static TireFile {
    edited(name, |key| matches!(key, "PHY1" | "PHY2" | "PVY1" | "PVY2" | "PEY3").then_some(0.0))
}

/// The MF 6.1 file of `data/tires` with PKY4 = `pky4` (its own is 2).
fn mf61_with_pky4(pky4: f64) -> &'static TireFile {
    edited("teasit-fsae-ttc-obfuscated-mf61.tir", |key| (key == "PKY4").then_some(pky4))
}

/// The largest gain (relative) and phase (deg) errors of Ω and a_y against the bicycle model with
/// 2·|Kyα| per axle at the static wheel loads, 0.2° sine steer, 15 and 25 m/s, 0.2–3 Hz.
fn sine_steer_errors(base: Params) -> (f64, f64) {
    let m = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    let (fzf, fzr) = static_loads(&base);
    let one = TireScaling::ONE;
    let cf = 2.0 * base.tires.front.unwrap().cornering_stiffness(&one, 0.0, fzf).abs();
    let cr = 2.0 * base.tires.rear.unwrap().cornering_stiffness(&one, 0.0, fzr).abs();
    let mut worst = (0.0f64, 0.0f64);
    for speed in [15.0, 25.0] {
        for f in [0.2, 0.5, 1.0, 2.0, 3.0] {
            let mut p = base;
            (p.steer_deg, p.frequency_hz, p.speed_mps) = (0.2, f, speed);
            p.duration_s = m.default_duration_s(&p).unwrap();
            let out = simulate_maneuver(&p, &CORRECTED_RK4, &m).unwrap();
            let h = bicycle_axles(&p, cf, cr).frequency_response(f, speed);
            let g = |x: HandlingMetric| out.metrics.get(x).unwrap();
            for (gain, phase, hz) in [
                (g(HandlingMetric::YawRateGain), g(HandlingMetric::YawRatePhase), h.yaw_rate),
                (g(HandlingMetric::LateralAccelGain), g(HandlingMetric::LateralAccelPhase), h.lateral_accel),
            ] {
                let eg = (gain - hz.norm()) / hz.norm();
                let ep = wrap_deg(phase - hz.arg().to_degrees());
                eprintln!("{speed} m/s, {f} Hz: gain {eg:+.3e}, phase {ep:+.4} deg");
                worst = (worst.0.max(eg.abs()), worst.1.max(ep.abs()));
            }
        }
    }
    eprintln!("Cf {cf:.0}, Cr {cr:.0} N/rad; worst gain error {:e}, phase error {} deg", worst.0, worst.1);
    worst
}

#[test]
fn sine_steer_on_file_tires_matches_the_bicycle_model_with_2_kya_per_axle() {
    // the sedan's PAC2002 tire in front, the microbus's behind, their asymmetry set to 0
    let mut p = car();
    p.tires = AxleTires {
        front: Some(symmetric("chrono-sedan-pac2002.tir")),
        rear: Some(symmetric("chrono-vw-microbus-185-80r14-pac2002.tir")),
    };
    let (gain, phase) = sine_steer_errors(p);
    assert!(gain < 0.01 && phase < 1.0, "gain {gain:e}, phase {phase} deg");
    // as measured, the offsets' load dependence (PVY1·ΔFz across the axle, ∝ a_y) is a force
    // the bicycle model has no term for: measured 2.9 % and 1.26° at worst (25 m/s, 0.2–0.5 Hz)
    let (gain, phase) = sine_steer_errors(car());
    assert!(gain < 0.035 && phase < 1.5, "as measured: gain {gain:e}, phase {phase} deg");
}

#[test]
fn left_and_right_steps_on_asymmetric_file_tires_mirror_each_other_exactly() {
    for model in [CORRECTED_RK4, ModelConfig { integrator: Integrator::Thesis, ..CORRECTED_RK4 }] {
        for steer in [2.0, 5.0] {
            let mut right = car();
            (right.steer_deg, right.duration_s) = (steer, 3.0);
            let left = Params { steer_deg: -steer, ..right };
            let (r, rt) = simulate_traced(&right, &model).unwrap();
            let (l, lt) = simulate_traced(&left, &model).unwrap();
            assert_eq!(r.status, l.status);
            // exactly: every sample the negation of the other's (== also equates the start's ±0)
            for (a, b) in rt.iter().zip(&lt) {
                assert_eq!(a.vy_mps, -b.vy_mps, "Vy at {} s, {}", a.t_s, model.label());
                assert_eq!(a.yaw_rate_radps, -b.yaw_rate_radps, "Ω at {} s", a.t_s);
                let (ea, eb) = (a.eval.unwrap(), b.eval.unwrap());
                assert_eq!(
                    ea.normal_load_n,
                    [eb.normal_load_n[1], eb.normal_load_n[0], eb.normal_load_n[3], eb.normal_load_n[2]]
                );
            }
            assert!(r.response.steady_yaw_rate_radps.unwrap() > 0.0);
        }
    }
    // the tires themselves are not symmetric: a straight run stays straight only by the mirroring
    let t = tire("chrono-sedan-pac2002.tir");
    let f = |a: f64| t.lateral_force(&TireScaling::ONE, 0.0, a, 4000.0);
    assert!(f(0.0).abs() > 30.0 && (f(0.05) + f(-0.05)).abs() > 50.0, "ply steer and conicity: {}", f(0.0));
    let mut straight = car();
    (straight.steer_deg, straight.duration_s) = (0.0, 2.0);
    let (_, trace) = simulate_traced(&straight, &CORRECTED_RK4).unwrap();
    assert!(trace.iter().all(|s| s.vy_mps == 0.0 && s.yaw_rate_radps == 0.0));
}

/// Steady cornering (V̇y = Ω̇ = 0) of eq. 4.1–4.2 solved by Newton's method from the tire files
/// alone: loads of eqs. 4.3–4.6 at a_y = Vx·Ω, each wheel's Fy0 mirrored as on the vehicle.
fn steady_yaw_rate(p: &Params) -> f64 {
    let (ft, rt) = (p.tires.front.unwrap(), p.tires.rear.unwrap());
    let (l, b, h, c, m, v) = (p.wheelbase_m, p.cg_to_rear_axle_m, p.cg_height_m, p.track_m(), p.mass_kg, p.speed_mps);
    let a = l - b;
    let (fzf, fzr) = static_loads(p);
    let delta = p.steer_deg.to_radians();
    let fy = |t: &TireFile, s: &TireScaling, alpha: f64, fz: f64, left: bool| {
        if left {
            -t.lateral_force(s, 0.0, alpha, fz)
        } else {
            t.lateral_force(s, 0.0, -alpha, fz)
        }
    };
    let residual = |x: Vector2<f64>| {
        let (vy, w) = (x[0], x[1]);
        let vx = (v * v - vy * vy).sqrt();
        let ay = vx * w;
        let df = m * b * h * p.front_roll_stiffness_coeff * ay / (l * c);
        let dr = m * a * h * p.rear_roll_stiffness_coeff * ay / (l * c);
        let (tf, tr) = ((-vy - a * w) / vx + delta, (-vy + b * w) / vx);
        let (sf, sr) = (&p.front_tire_scaling, &p.rear_tire_scaling);
        let front = fy(ft, sf, tf, fzf + df, true) + fy(ft, sf, tf, fzf - df, false);
        let rear = fy(rt, sr, tr, fzr - dr, false) + fy(rt, sr, tr, fzr + dr, true);
        Vector2::new((front + rear) / m - ay, a * front - b * rear)
    };
    let mut x = Vector2::new(0.0, 0.1);
    for _ in 0..50 {
        let r = residual(x);
        let e = 1e-7;
        let j = Matrix2::from_columns(&[
            (residual(x + Vector2::new(e, 0.0)) - r) / e,
            (residual(x + Vector2::new(0.0, e)) - r) / e,
        ]);
        x -= j.try_inverse().unwrap() * r;
    }
    assert!(residual(x).norm() < 1e-9, "steady state not found: {}", residual(x));
    x[1]
}

#[test]
fn raising_krf_on_file_tires_lowers_the_steady_yaw_rate_by_what_the_steady_state_gives() {
    let mut worst: f64 = 0.0;
    for (front, rear) in [
        ("chrono-sedan-pac2002.tir", "chrono-vw-microbus-185-80r14-pac2002.tir"),
        ("chrono-sedan-pac2002.tir", "chrono-sedan-pac2002.tir"),
    ] {
        let mut base = Preset::Medium.params();
        base.tires = AxleTires { front: Some(tire(front)), rear: Some(tire(rear)) };
        // near 0.7 g the last tenths of a per mille settle slowly: a long run
        base.duration_s = 40.0;
        let at = |krf: f64| {
            let p = Params { front_roll_stiffness_coeff: krf, ..base };
            (simulate(&p, &CORRECTED_RK4).unwrap().response.steady_yaw_rate_radps.unwrap(), steady_yaw_rate(&p))
        };
        let (sim_lo, ss_lo) = at(1.0);
        let (sim_hi, ss_hi) = at(1.5);
        assert!(sim_hi < sim_lo, "{front}/{rear}: Ω {sim_hi} at krf 1.5, {sim_lo} at 1");
        let (d_sim, d_ss) = (sim_hi - sim_lo, ss_hi - ss_lo);
        eprintln!("{front}/{rear}: Ω(krf 1) {sim_lo} ({ss_lo}), Ω(1.5) {sim_hi} ({ss_hi}); ΔΩ {d_sim:e} vs {d_ss:e}");
        for (s, r) in [(sim_lo, ss_lo), (sim_hi, ss_hi)] {
            assert!(((s - r) / r).abs() < 1e-5, "{front}/{rear}: {s} vs the steady state {r}");
        }
        assert!(((d_sim - d_ss) / d_ss).abs() < 1e-3, "{front}/{rear}: ΔΩ {d_sim} vs {d_ss}");
        worst = worst.max(((d_sim - d_ss) / d_ss).abs());
        // the normalized tire, whose linear range does not feel the load, moves a fifth as much
        // or less (measured: 0.029 and 0.21 of the file tires' change)
        let norm = |krf: f64| {
            let p = Params { front_roll_stiffness_coeff: krf, tires: AxleTires::default(), ..base };
            simulate(&p, &CORRECTED_RK4).unwrap().response.steady_yaw_rate_radps.unwrap()
        };
        assert!((norm(1.5) - norm(1.0)).abs() < 0.25 * d_sim.abs(), "normalized: {} vs {}", norm(1.5), norm(1.0));
    }
    eprintln!("worst relative ΔΩ error {worst:e}");
}

#[test]
fn scaling_factors_scale_what_they_name() {
    let t = tire("chrono-sedan-pac2002.tir");
    let one = TireScaling::ONE;
    let ky = TireScaling { lky: 1.25, ..one };
    let (k1, k2) = (t.cornering_stiffness(&one, 0.0, 4000.0), t.cornering_stiffness(&ky, 0.0, 4000.0));
    assert!((k2 / k1 - 1.25).abs() < 1e-14);
    let mu = TireScaling { lmuy: 0.8, ..one };
    assert!((t.friction(&mu, 0.0, 4000.0) / t.friction(&one, 0.0, 4000.0) - 0.8).abs() < 1e-14);
    // front grip lowered on the vehicle: less front force at the limit, so less yaw rate at 5°
    let mut p = car();
    (p.steer_deg, p.duration_s) = (5.0, 5.0);
    let base = simulate(&p, &CORRECTED_RK4).unwrap().response.steady_yaw_rate_radps.unwrap();
    p.front_tire_scaling.lmuy = 0.7;
    let lower = simulate(&p, &CORRECTED_RK4).unwrap().response.steady_yaw_rate_radps.unwrap();
    assert!(lower < base, "{lower} vs {base}");
}

#[test]
fn the_batch_engines_give_every_file_tire_run_bit_for_bit() {
    use crate::batch::{simulate_many, Engine, Workspace};
    let mut points = Vec::new();
    for k in 0..37 {
        let mut p = car();
        p.duration_s = 2.0;
        p.front_tire_scaling.lky = 0.8 + 0.01 * k as f64;
        p.rear_roll_stiffness_coeff = 0.9 + 0.005 * k as f64;
        if k % 5 == 0 {
            p.tires.rear = Some(tire("chrono-hmmwv-pac2002.tir"));
        }
        // the axles evaluated one by one: a file on one axle only, or files of which one takes
        // PKY4 = 2's identity and the other not
        if k % 6 == 1 {
            p.tires.rear = None;
        }
        if k % 8 == 3 {
            p.tires.rear = Some(mf61_with_pky4(1.9));
        }
        if k % 7 == 0 {
            p.tires = AxleTires::default();
        }
        points.push(p);
    }
    let scalar: Vec<_> = points.iter().map(|p| simulate(p, &CORRECTED_RK4).unwrap()).collect();
    for engine in [Engine::Portable, Engine::Avx2, Engine::Avx512] {
        if !engine.available() {
            continue;
        }
        let got = simulate_many(&points, &CORRECTED_RK4, engine, &mut Workspace::default());
        for (i, (a, b)) in got.iter().zip(&scalar).enumerate() {
            assert_eq!(a, b, "run {i} on {engine}");
        }
    }
}

#[test]
fn the_trim_on_file_tires_equals_the_steady_state_solved_from_the_files_alone() {
    // the trim's Newton steps take their Jacobian from dual numbers through the Magic Formula's
    // sine, whose range reduction once dropped the derivative
    for (front, rear) in [
        ("chrono-sedan-pac2002.tir", "chrono-vw-microbus-185-80r14-pac2002.tir"),
        ("chrono-sedan-pac2002.tir", "chrono-sedan-pac2002.tir"),
    ] {
        for steer_deg in [0.5, 1.0, 2.0] {
            let mut p = Preset::Medium.params();
            p.tires = AxleTires { front: Some(tire(front)), rear: Some(tire(rear)) };
            p.steer_deg = steer_deg;
            let trim = crate::trim::steady_state(&p, &CORRECTED_RK4, crate::trim::TrimTarget::SteerDeg(steer_deg));
            let w =
                trim.point.unwrap_or_else(|| panic!("{front}/{rear} {steer_deg}°: {:?}", trim.status)).yaw_rate_radps;
            let reference = steady_yaw_rate(&p);
            assert!(((w - reference) / reference).abs() < 1e-9, "{front}/{rear} {steer_deg}°: {w} vs {reference}");
        }
    }
}

use super::*;
use crate::dynamics::Formulation;
use crate::integrator::consistent_rates;
use crate::integrator::Integrator;
use crate::linear::understeer_gradient;
use crate::maneuver::run::simulate_maneuver;
use crate::maneuver::steer::DEFAULT_RAMP_RATE_DEGPS;
use crate::params::Preset;
use crate::simulate::simulate;
use crate::tire::TireModel;

const CORRECTED_RK4: ModelConfig = ModelConfig {
    formulation: Formulation::Corrected,
    tire: TireModel::Piecewise,
    integrator: Integrator::Rk4,
    metrics: MetricsDef::Iso7401,
};

/// ∂y/∂q by central differences at relative steps 1e-6 and 2e-6, Richardson-extrapolated. An
/// interpolated crossing is piecewise linear in the samples: steps of 1e-4 move rise times to
/// the next sample interval and average two slopes (∂rise_time_vy/∂m 2.8e-5 off at 1e-4,
/// within 1e-9 of the dual from 1e-5 down), while 1e-6 keeps rounding below 1e-9.
fn richardson(p: &Params, q: Param, y: &dyn Fn(&Params) -> f64) -> f64 {
    let x = p.get(q);
    let central = |s: f64| {
        let (mut up, mut down) = (*p, *p);
        up.set(q, x + s);
        down.set(q, x - s);
        (y(&up) - y(&down)) / (2.0 * s)
    };
    let s = 1e-6 * x.abs();
    (4.0 * central(s) - central(2.0 * s)) / 3.0
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

/// Every response of `out` whose derivatives exist equals its Richardson difference within
/// 1e-6 relative; returns how many were checked.
fn check_against_differences(
    p: &Params,
    params: &[Param],
    out: &RunDerivatives,
    f64_value: &dyn Fn(&Params, Response) -> Option<f64>,
    wanted: &[Response],
) -> usize {
    let mut checked = 0;
    for &r in wanted {
        let e = out.get(r).unwrap_or_else(|| panic!("{r} missing"));
        let d = e.derivatives.as_ref().unwrap_or_else(|| panic!("{r} has no derivatives"));
        assert!(close(e.value, f64_value(p, r).unwrap(), 1e-12), "{r}: value {} vs f64 run", e.value);
        for (j, &q) in params.iter().enumerate() {
            let fd = richardson(p, q, &|x| f64_value(x, r).unwrap());
            // a derivative that vanishes (a steady value's on Iz) has no relative error: both
            // elasticities ∂y/∂p·p/y must then be below 1e-9
            let scale = p.get(q) / e.value;
            let vanishes = (d[j] * scale).abs() < 1e-9 && (fd * scale).abs() < 1e-9;
            assert!(vanishes || close(d[j], fd, 1e-6), "∂{r}/∂{q}: dual {} vs Richardson {fd}", d[j]);
            checked += 1;
        }
    }
    checked
}

#[test]
fn step_response_derivatives_equal_richardson_differences() {
    let mut p = Preset::Medium.params();
    p.duration_s = 4.0;
    p.steer_deg = 1.0;
    let wanted = [
        Response::SteadyVy,
        Response::SteadyYawRate,
        Response::RiseTimeVy,
        Response::RiseTimeYawRate,
        Response::PeakTimeYawRate,
        Response::PeakToSteadyYawRate,
        Response::OvershootYawRatePct,
    ];
    assert_eq!(check_step_against_differences(&p, &STEP_PARAMETERS, &wanted), 35);
}

/// m, Iz, b, V and δ: the step's parameters with a derivative.
const STEP_PARAMETERS: [Param; 5] =
    [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM, Param::SpeedMps, Param::SteerDeg];

/// [`check_against_differences`] for the plain step of `p` under `corrected` + `rk4`, after
/// asserting the dual run is `ok`.
fn check_step_against_differences(p: &Params, params: &[Param], wanted: &[Response]) -> usize {
    let out = response_derivatives(p, &CORRECTED_RK4, None, params).unwrap();
    assert_eq!(out.status, RunStatus::Ok);
    let value = |x: &Params, r: Response| r.of(&simulate(x, &CORRECTED_RK4).unwrap().response);
    check_against_differences(p, params, &out, &value, wanted)
}

#[test]
fn thesis_definitions_give_steady_values_and_ratios_but_no_sample_times() {
    let mut p = Preset::Medium.params();
    p.duration_s = 3.0;
    let out = response_derivatives(&p, &ModelConfig::THESIS, None, &[Param::MassKg, Param::CgToRearAxleM]).unwrap();
    let value = |x: &Params, r: Response| r.of(&simulate(x, &ModelConfig::THESIS).unwrap().response);
    let wanted = [Response::SteadyVy, Response::SteadyYawRate, Response::PeakToSteadyYawRate];
    assert_eq!(check_against_differences(&p, &[Param::MassKg, Param::CgToRearAxleM], &out, &value, &wanted), 6);
    for r in [Response::RiseTimeYawRate, Response::PeakTimeYawRate, Response::RiseTimeVy] {
        let e = out.get(r).unwrap();
        assert!(e.value > 0.0 && e.derivatives.is_none(), "{r}: a sample index × h has no derivative");
    }
}

#[test]
fn sine_and_step_maneuver_metrics_equal_richardson_differences() {
    let params = [Param::MassKg, Param::YawInertiaKgm2, Param::CorneringStiffnessNPerRad];
    for (kind, wanted) in [
        (
            ManeuverKind::SineSteer,
            vec![
                HandlingMetric::YawRateGain,
                HandlingMetric::YawRatePhase,
                HandlingMetric::LateralAccelGain,
                HandlingMetric::LateralAccelPhase,
            ],
        ),
        (
            ManeuverKind::StepSteer,
            vec![
                HandlingMetric::SteadyYawRateGain,
                HandlingMetric::SteadyLateralAccelGain,
                HandlingMetric::LateralAccelResponseTime,
            ],
        ),
    ] {
        let m = Maneuver { kind, ..Maneuver::default() };
        let mut p = Preset::Medium.params();
        p.steer_deg = 0.5;
        p.frequency_hz = 1.0;
        p.duration_s = m.default_duration_s(&p).unwrap_or(4.0);
        let out = response_derivatives(&p, &CORRECTED_RK4, Some(&m), &params).unwrap();
        let value = |x: &Params, r: Response| match r {
            Response::Handling(h) => simulate_maneuver(x, &CORRECTED_RK4, &m).unwrap().metrics.get(h),
            _ => None,
        };
        let wanted: Vec<Response> = wanted.into_iter().map(Response::Handling).collect();
        assert_eq!(check_against_differences(&p, &params, &out, &value, &wanted), 3 * wanted.len(), "{kind}");
        let peak = out.get(Response::Handling(HandlingMetric::YawRatePeakResponseTime));
        assert!(peak.is_none_or(|e| e.derivatives.is_none()), "the peak sample's time has none");
    }
}

#[test]
fn the_steady_yaw_rate_gain_has_the_bicycle_models_closed_form_derivatives() {
    // a tiny step stays on the tire's linear segment and the small-angle forms to 1e-14
    let m = Maneuver { kind: ManeuverKind::StepSteer, ..Maneuver::default() };
    for b in [1.65, 1.3] {
        let mut p = Preset::Medium.params();
        p.cg_to_rear_axle_m = b;
        p.steer_deg = 1e-5;
        p.duration_s = 12.0;
        let params = [Param::MassKg, Param::CgToRearAxleM, Param::YawInertiaKgm2, Param::SpeedMps];
        let out = response_derivatives(&p, &CORRECTED_RK4, Some(&m), &params).unwrap();
        let e = out.get(Response::Handling(HandlingMetric::SteadyYawRateGain)).unwrap();
        let d = e.derivatives.as_ref().unwrap();
        // G = V/(l + K V²), K = (m/l)(b/Cf − a/Cr)
        let (v, l, k) = (p.speed_mps, p.wheelbase_m, understeer_gradient(&p));
        let (cf, cr) = (2.0 * p.front_cornering_stiffness(), 2.0 * p.rear_cornering_stiffness());
        let den = l + k * v * v;
        let gain = v / den;
        let dk_db = (p.mass_kg / l) * (1.0 / cf + 1.0 / cr);
        assert!(close(e.value, gain, 1e-9), "b = {b}: G {} vs {gain}", e.value);
        assert!(close(d[0], -v.powi(3) * (k / p.mass_kg) / (den * den), 1e-9), "∂G/∂m {}", d[0]);
        assert!(close(d[1], -v.powi(3) * dk_db / (den * den), 1e-9), "∂G/∂b {}", d[1]);
        assert!(d[2].abs() <= 1e-9 * gain / p.yaw_inertia_kgm2, "∂G/∂Iz = 0: {}", d[2]);
        assert!(close(d[3], (l - k * v * v) / (den * den), 1e-9), "∂G/∂V {}", d[3]);
    }
}

#[test]
fn parameters_without_a_derivative_are_refused_by_name() {
    let p = Preset::Medium.params();
    let err = |m: Option<&Maneuver>, q: Param| response_derivatives(&p, &CORRECTED_RK4, m, &[q]).unwrap_err();
    assert!(matches!(err(None, Param::StepS), DerivativeError::Parameter { param: Param::StepS, .. }));
    let ramp = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
    assert!(err(Some(&ramp), Param::SteerDeg).to_string().contains("`steer_deg`"));
    // values alone, and more parameters than one dual pass holds
    let none = response_derivatives(&p, &ModelConfig::THESIS, None, &[]).unwrap();
    assert!(none.get(Response::SteadyYawRate).unwrap().derivatives.as_ref().unwrap().is_empty());
    let six = [
        Param::MassKg,
        Param::YawInertiaKgm2,
        Param::CgToRearAxleM,
        Param::WheelbaseM,
        Param::SpeedMps,
        Param::CgHeightM,
    ];
    let mut short = p;
    short.duration_s = 1.0;
    let all = response_derivatives(&short, &ModelConfig::THESIS, None, &six).unwrap();
    let last_two = response_derivatives(&short, &ModelConfig::THESIS, None, &six[4..]).unwrap();
    let (a, b) = (all.get(Response::SteadyVy).unwrap(), last_two.get(Response::SteadyVy).unwrap());
    assert_eq!(a.derivatives.as_ref().unwrap()[4..], b.derivatives.as_ref().unwrap()[..]);
}

#[test]
fn a_ramps_understeer_gradient_and_largest_lateral_acceleration_equal_richardson_differences() {
    use HandlingMetric::*;
    let m = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
    let params = [Param::MassKg, Param::CgToRearAxleM, Param::CorneringStiffnessNPerRad];
    // understeering (the medium car) and oversteering (b = 1.3 m), both tires
    for (b, speed) in [(1.65, 30.0), (1.3, 30.0)] {
        for tire in [TireModel::Piecewise, TireModel::MagicFormula] {
            let model = ModelConfig { tire, ..CORRECTED_RK4 };
            let mut p = Preset::Medium.params();
            (p.cg_to_rear_axle_m, p.speed_mps) = (b, speed);
            (p.steer_rate_degps, p.steer_deg) = (DEFAULT_RAMP_RATE_DEGPS, 1.0);
            p.duration_s = m.default_duration_s(&p).unwrap();
            let out = response_derivatives(&p, &model, Some(&m), &params).unwrap();
            let value = |x: &Params, r: Response| match r {
                Response::Handling(h) => simulate_maneuver(x, &model, &m).unwrap().metrics.get(h),
                _ => None,
            };
            let speed_metric = if b == 1.65 { CharacteristicSpeed } else { CriticalSpeed };
            // the oversteering car's largest |a_y| has no converging difference to check against:
            // ∂/∂b by Richardson differences at relative steps 1e-3, 1e-4 … 1e-7 is −21.40224,
            // −21.40160, −21.40109, −21.40313, −21.40293 (the dual −21.402948): only the
            // understeering car's is checked
            let mut wanted = vec![UndersteerGradientRadPerMps2, UndersteerGradientDegPerG, speed_metric];
            if b == 1.65 {
                wanted.push(MaxLateralAccel);
            }
            let wanted: Vec<Response> = wanted.into_iter().map(Response::Handling).collect();
            let n = check_against_differences(&p, &params, &out, &value, &wanted);
            assert_eq!(n, 3 * wanted.len(), "b = {b}, {tire:?}");
            // K of a steady state has neither Iz nor V (the bicycle model's m/l·(b/Cf − a/Cr)):
            // the fit's small elasticities to them (1.3e-4 to Iz on the Magic Formula) equal the
            // differences within 1e-6 relative, or within 1e-6 absolute (the accuracy asked of the
            // elasticities of order one above: a difference of the f64 fit resolves no better),
            // or, where below 1e-4, both dual and difference are (~1e-5 on the piecewise tire)
            let flat = [Param::YawInertiaKgm2, Param::SpeedMps];
            let out = response_derivatives(&p, &model, Some(&m), &flat).unwrap();
            let r = Response::Handling(UndersteerGradientRadPerMps2);
            let k = out.get(r).unwrap();
            for (j, &q) in flat.iter().enumerate() {
                let fd = richardson(&p, q, &|x| value(x, r).unwrap());
                let scale = p.get(q) / k.value;
                let (dual, diff) = (k.derivatives.as_ref().unwrap()[j] * scale, fd * scale);
                let tiny = dual.abs() < 1e-4 && diff.abs() < 1e-4;
                let resolved = close(dual, diff, 1e-6) || (dual - diff).abs() <= 1e-6;
                assert!(resolved || tiny, "b = {b}, {tire:?}: ∂K/∂{q}·{q}/K {dual:e}, {diff:e}");
            }
        }
    }
}

#[test]
fn a_sine_with_dwells_ratios_and_displacement_equal_richardson_differences() {
    use HandlingMetric::*;
    // an amplitude given in degrees: the run is smooth in the parameters
    let m = Maneuver { kind: ManeuverKind::SineWithDwell, ..Maneuver::default() };
    let mut p = Preset::Medium.params();
    p.steer_deg = 4.0;
    p.duration_s = m.default_duration_s(&p).unwrap();
    let params = [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM, Param::SpeedMps];
    for tire in [TireModel::Piecewise, TireModel::MagicFormula] {
        let model = ModelConfig { tire, ..CORRECTED_RK4 };
        let out = response_derivatives(&p, &model, Some(&m), &params).unwrap();
        let value = |x: &Params, r: Response| match r {
            Response::Handling(h) => simulate_maneuver(x, &model, &m).unwrap().metrics.get(h),
            _ => None,
        };
        let wanted: Vec<Response> =
            [YawRateRatio1s, YawRateRatio175s, LateralDisplacement].into_iter().map(Response::Handling).collect();
        assert_eq!(check_against_differences(&p, &params, &out, &value, &wanted), 12, "{tire:?}");
        let pass = out.get(Response::Handling(SineWithDwellPass)).unwrap();
        assert!(pass.derivatives.is_none(), "a verdict has no derivative");
    }
}

#[test]
fn the_slowly_increasing_steers_amplitude_has_its_fits_derivative() {
    use crate::maneuver::handling::line_fit;
    use crate::maneuver::run::{run_signals, sis_fit_rows, sis_params};
    // A is a line fit over the samples with |a_y| in 0.1–0.375 g, a set a parameter moves at
    // isolated points: the derivative is its fit's over those samples, checked by Richardson
    // differences of the fit over the nominal run's samples
    let m = Maneuver { kind: ManeuverKind::SineWithDwell, amplitude_from_sis: true, ..Maneuver::default() };
    let mut p = Preset::Medium.params();
    p.duration_s = m.default_duration_s(&p).unwrap();
    let params = [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM];
    let out = response_derivatives(&p, &CORRECTED_RK4, Some(&m), &params).unwrap();
    let ramp = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
    let nominal = run_signals(&sis_params(&p), &CORRECTED_RK4, &ramp, 89.0).unwrap().1;
    let rows = sis_fit_rows(&nominal.lateral_accel_mps2).unwrap();
    let fixed_rows_a = |x: &Params| {
        let sig = run_signals(&sis_params(x), &CORRECTED_RK4, &ramp, 89.0).unwrap().1;
        let xs: Vec<f64> = rows.iter().map(|&i| sig.lateral_accel_mps2[i].abs()).collect();
        let ys: Vec<f64> = rows.iter().map(|&i| x.steering_ratio * sig.steer_rad[i].to_degrees()).collect();
        let (slope, icept) = line_fit(&xs, &ys).unwrap();
        icept + slope * 0.3 * crate::params::GRAVITY_MPS2
    };
    let a = out.get(Response::Handling(HandlingMetric::SisSteerAt03g)).unwrap();
    assert!(close(a.value, fixed_rows_a(&p), 1e-12));
    let amp = out.get(Response::Handling(HandlingMetric::SineWithDwellAmplitude)).unwrap();
    for (j, &q) in params.iter().enumerate() {
        let fd = richardson(&p, q, &fixed_rows_a);
        let d = a.derivatives.as_ref().unwrap()[j];
        assert!(close(d, fd, 1e-6), "∂A/∂{q}: dual {d} vs Richardson {fd}");
        // the commanded amplitude: 6.5·A capped by 270°/300° (the default scale is the final run)
        let per_a = commanded_amplitude_slope(p.amplitude_scale, a.value) / p.steering_ratio;
        assert!(close(amp.derivatives.as_ref().unwrap()[j], per_a * d, 1e-12), "∂amplitude/∂{q}");
    }
}

#[test]
fn the_load_loops_derivatives_converge_whatever_the_guesses_derivative_parts() {
    // a guess whose value meets the tolerance stops the value's iteration at once; its
    // derivative parts are iterated on until they meet it too
    type D = Dual<f64, 2>;
    let p = Preset::Medium.params();
    let v = seeded_vehicle::<2>(&p, &[Param::MassKg, Param::CorneringStiffnessNPerRad]).unwrap();
    let physics = CORRECTED_RK4.physics();
    let (vy, w, steer) = (D::constant(-0.1), D::constant(0.17), D::constant(0.035));
    let (from_rest, ok, _) = consistent_rates(&v, physics, vy, w, D::constant(0.0), steer, D::constant(-1.0));
    let x = from_rest.load_transfer_accel_mps2;
    assert!(ok && x.du.iter().all(|&d| d != 0.0), "{x:?}");
    let guess = Dual { re: x.re, du: [1.0, -3.0] };
    let (e, ok, _) = consistent_rates(&v, physics, vy, w, guess, steer, D::constant(-1.0));
    assert!(ok);
    assert_eq!(e.load_transfer_accel_mps2.re, x.re);
    // both within the loop's tolerance on F (1e-12·(1 + |part|), |F′| ≈ 1) of the exact derivative
    for j in 0..2 {
        let error = (e.load_transfer_accel_mps2.du[j] - x.du[j]).abs();
        assert!(error <= 4e-12 * (1.0 + x.du[j].abs()), "{:?} vs {x:?}", e.load_transfer_accel_mps2);
    }
}

/// The medium car on Chrono's sedan PAC2002 file, front and rear.
fn on_sedan_tires() -> Params {
    let tire = Some(crate::file_tire_checks::tire("chrono-sedan-pac2002.tir"));
    Params { tires: crate::params::AxleTires { front: tire, rear: tire }, ..Preset::Medium.params() }
}

#[test]
fn file_tire_step_derivatives_equal_richardson_differences() {
    // the dual pass through the Magic Formula (Cephes' atan and sine in duals) and its load
    // dependence (the file's scaling factors are refused: the physics reads them as file data)
    let mut p = on_sedan_tires();
    p.duration_s = 4.0;
    p.steer_deg = 1.0;
    let wanted =
        [Response::SteadyVy, Response::SteadyYawRate, Response::RiseTimeYawRate, Response::PeakToSteadyYawRate];
    assert_eq!(check_step_against_differences(&p, &STEP_PARAMETERS, &wanted), 20);
    assert!(
        response_derivatives(&p, &CORRECTED_RK4, None, &[Param::FrontTireLky]).is_err(),
        "a file's scaling factor has no derivative yet"
    );
}

#[cfg(target_arch = "x86_64")]
#[test]
fn the_avx2_dual_pass_gives_the_portable_passs_bits() {
    if !has_avx2_and_fma() {
        eprintln!("skipped: this CPU has no AVX2 and FMA");
        return;
    }
    let bits = |r: &RunDerivatives| -> Vec<u64> {
        r.responses
            .iter()
            .flat_map(|e| std::iter::once(e.value).chain(e.derivatives.iter().flatten().copied()))
            .map(f64::to_bits)
            .collect()
    };
    let mut file = on_sedan_tires();
    file.duration_s = 3.0;
    let mut sine_point = Preset::Medium.params();
    sine_point.frequency_hz = 1.0;
    let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    sine_point.duration_s = sine.default_duration_s(&sine_point).unwrap();
    let step = Maneuver::step_steer();
    for (p, m, plain) in [(Preset::Medium.params(), &step, true), (file, &step, true), (sine_point, &sine, false)] {
        let (steps, h) = run_grid(&p).unwrap();
        let (amp, sis) = amplitude(m, &p, &CORRECTED_RK4);
        let pass = Pass { p: &p, model: &CORRECTED_RK4, maneuver: m, plain, steps, h, amp, sis };
        let one = [Param::MassKg];
        let two = [Param::YawInertiaKgm2, Param::CgToRearAxleM];
        let portable = (pass.run::<1>(&one).unwrap(), pass.run::<4>(&two).unwrap());
        // SAFETY: the CPU has both features
        let wide = unsafe { (pass.run_avx2::<1>(&one).unwrap(), pass.run_avx2::<4>(&two).unwrap()) };
        let with_derivatives = |r: &RunDerivatives| r.responses.iter().filter(|e| e.derivatives.is_some()).count();
        assert!(with_derivatives(&portable.0) >= 4 && with_derivatives(&portable.1) >= 4, "{:?}", m.kind);
        assert_eq!(bits(&portable.0), bits(&wide.0), "{:?}", m.kind);
        assert_eq!(bits(&portable.1), bits(&wide.1), "{:?}", m.kind);
    }
}

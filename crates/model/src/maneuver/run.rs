//! Maneuver runs: one run with its signals and handling metrics, and many through the engines'
//! lane dispatcher ([`crate::batch`]), bit for bit the same.

// `!(x < hi)` is meant: it stops at NaN as at the fit range's end
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::handling::{line_fit, swd_commanded_amplitude_deg, HandlingMetrics};
use super::lane_change::{course_metrics, integrate_driven};
use super::signals::{Record, Signals};
use super::steady::steady_outcome;
use super::steer::{
    whole_steps, LaneProfiles, Maneuver, ManeuverKind, SpeedBracket, SteerProfile, SIS_DURATION_S, SIS_FIT_RANGE_G,
    SIS_STEERING_WHEEL_RATE_DEGPS,
};
use crate::batch::{dispatch, Engine, Kernel, Lockstep};
use crate::dynamics::Vehicle;
use crate::integrator::{integrate_steered, Flags, Observer};
use crate::lanes::{Lanes, Real};
use crate::metrics::MetricsAccumulator;
use crate::params::{Params, GRAVITY_MPS2};
use crate::response::{HandlingMetric, ResponseData};
use crate::simulate::{outcome_of_flags, run_grid, supported, ModelConfig, RunOutcome, RunStatus, SimulateError};

/// A maneuver run's result: status and step-response data as today, the handling metrics.
#[derive(Clone, Debug, PartialEq)]
pub struct ManeuverOutcome {
    pub outcome: RunOutcome,
    pub metrics: HandlingMetrics,
}

/// Road-wheel amplitude of a run, deg: the sine with dwell's from the slowly increasing steer when
/// the maneuver says so (with the SIS result), otherwise `steer_deg`.
pub(super) fn amplitude(maneuver: &Maneuver, p: &Params, model: &ModelConfig) -> (f64, Option<f64>) {
    if maneuver.kind == ManeuverKind::SineWithDwell && maneuver.amplitude_from_sis {
        let a_sw = slowly_increasing_steer_deg(p, model);
        (a_sw.map_or(f64::NAN, |a| swd_commanded_amplitude_deg(p.amplitude_scale, a) / p.steering_ratio), a_sw)
    } else {
        (p.steer_deg, None)
    }
}

/// FMVSS 126 S5.1.1 on the model: steering-wheel angle (deg) at 0.3 g from a linear fit of the
/// angle over a_y in 0.1–0.375 g, the steering wheel turning at 13.5 °/s (None if 0.375 g is not
/// reached in [`SIS_DURATION_S`]).
pub(super) fn slowly_increasing_steer_deg(p: &Params, model: &ModelConfig) -> Option<f64> {
    let q = sis_params(p);
    let ramp = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
    let (_, sig) = run_signals(&q, model, &ramp, q.steer_deg).ok()?;
    let rows = sis_fit_rows(&sig.lateral_accel_mps2)?;
    let xs: Vec<f64> = rows.iter().map(|&i| sig.lateral_accel_mps2[i].abs()).collect();
    let ys: Vec<f64> = rows.iter().map(|&i| p.steering_ratio * sig.steer_rad[i].to_degrees()).collect();
    let (slope, icept) = line_fit(&xs, &ys)?;
    Some(icept + slope * 0.3 * GRAVITY_MPS2)
}

/// The slowly increasing steer's run of `p`: a ramp at 13.5 °/s of steering wheel for
/// [`SIS_DURATION_S`].
pub(super) fn sis_params(p: &Params) -> Params {
    let mut q = *p;
    q.steer_rate_degps = SIS_STEERING_WHEEL_RATE_DEGPS / p.steering_ratio;
    q.steer_deg = 89.0;
    q.duration_s = whole_steps(SIS_DURATION_S, p.step_s);
    q
}

/// The samples its fit uses: |a_y| from 0.1 g until it first reaches 0.375 g (None if it does not).
pub(super) fn sis_fit_rows(lateral_accel_mps2: &[f64]) -> Option<Vec<usize>> {
    let (lo, hi) = (SIS_FIT_RANGE_G.0 * GRAVITY_MPS2, SIS_FIT_RANGE_G.1 * GRAVITY_MPS2);
    let end = lateral_accel_mps2.iter().position(|a| !(a.abs() < hi))?;
    Some((0..end).filter(|&i| lateral_accel_mps2[i].abs() >= lo).collect())
}

/// Integrates one run of `maneuver` and returns its outcome (step-response data from the same
/// accumulator the step steer uses) and its signals.
pub(super) fn run_signals(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
    amplitude_deg: f64,
) -> Result<(RunOutcome, Signals), SimulateError> {
    supported(p, model)?;
    if let Some(why) = maneuver.refusal(model) {
        return Err(SimulateError::Unsupported(why));
    }
    let (steps, h) = run_grid(p)?;
    let mut sig = [Signals::sized(steps, h, p.speed_mps)];
    let vehicle = Vehicle::<f64>::new(|_| *p);
    let record = &mut Record { lanes: &mut sig };
    let flags = if maneuver.kind.is_closed_loop() {
        integrate_driven(&vehicle, model, maneuver, |_| *p, steps, h, record)
    } else {
        integrate_steered(&vehicle, model.physics(), steps, h, record, &SteerProfile::new(maneuver, p, amplitude_deg))
    };
    let [sig] = sig;
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h);
    let outcome = finish(flags_outcome(&flags, h), &sig, &mut acc, maneuver.kind);
    Ok((outcome, sig))
}

/// Records the tires' lagged slip angles α′ (rad) at every sample.
struct LaggedSlips(Vec<[f64; 4]>);

impl Observer<f64> for LaggedSlips {
    const WANTS_EVALUATIONS: bool = true;
    fn sample(&mut self, _i: usize, _vy: f64, _yaw_rate: f64) {}
    fn lagged_slips(&mut self, i: usize, tangents: &[f64; 4]) {
        if let Some(x) = self.0.get_mut(i) {
            *x = tangents.map(f64::atan);
        }
    }
}

/// The tires' lagged slip angles α′ (fl, fr, rr, rl; rad) at every sample of one run of
/// `maneuver` (empty where the tires do not lag), for its time history.
pub fn maneuver_lagged_slips(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
) -> Result<Vec<[f64; 4]>, SimulateError> {
    if maneuver.kind == ManeuverKind::SteadyState || !p.relaxed() {
        return Ok(Vec::new());
    }
    supported(p, model)?;
    let (steps, h) = run_grid(p)?;
    let (amp, _) = amplitude(maneuver, p, model);
    let vehicle = Vehicle::<f64>::new(|_| *p);
    let profile = SteerProfile::new(maneuver, p, amp);
    let mut slips = LaggedSlips(vec![[f64::NAN; 4]; steps + 1]);
    integrate_steered(&vehicle, model.physics(), steps, h, &mut slips, &profile);
    Ok(slips.0)
}

fn flags_outcome(flags: &Flags<f64>, h: f64) -> (RunStatus, Option<f64>) {
    outcome_of_flags(
        (flags.non_finite, flags.first_non_finite),
        (flags.not_converged, flags.first_not_converged),
        (flags.two_wheel_lift, flags.first_two_wheel_lift),
        (flags.wheel_lift, flags.first_wheel_lift),
        h,
    )
}

/// The outcome of a recorded run: the step's response data where the maneuver is a step.
fn finish(
    (status, first): (RunStatus, Option<f64>),
    sig: &Signals,
    acc: &mut MetricsAccumulator,
    kind: ManeuverKind,
) -> RunOutcome {
    let response = if status == RunStatus::NonFinite || kind != ManeuverKind::StepSteer {
        ResponseData::missing()
    } else {
        acc.reset();
        for i in 0..sig.len() {
            acc.push(i, sig.vy_mps[i], sig.yaw_rate_radps[i]);
        }
        acc.finish()
    };
    RunOutcome { status, status_time_s: first, response }
}

/// One run of `maneuver`: outcome and handling metrics.
pub fn simulate_maneuver(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
) -> Result<ManeuverOutcome, SimulateError> {
    if maneuver.kind == ManeuverKind::SteadyState {
        return steady(p, model, maneuver);
    }
    simulate_maneuver_traced(p, model, maneuver).map(|(out, _)| out)
}

/// A `steady_state` run: a trim, no integration.
fn steady(p: &Params, model: &ModelConfig, maneuver: &Maneuver) -> Result<ManeuverOutcome, SimulateError> {
    supported(p, model)?;
    let (outcome, metrics) = steady_outcome(p, model, maneuver);
    Ok(ManeuverOutcome { outcome, metrics })
}

/// One run of `maneuver` with its signals (none for a `steady_state`, which is not integrated).
pub fn simulate_maneuver_traced(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
) -> Result<(ManeuverOutcome, Signals), SimulateError> {
    if maneuver.kind == ManeuverKind::SteadyState {
        return Ok((steady(p, model, maneuver)?, Signals::default()));
    }
    let (amp, sis) = amplitude(maneuver, p, model);
    let (outcome, sig) = run_signals(p, model, maneuver, amp)?;
    let metrics = metrics_of(maneuver, p, model, (amp, sis), &outcome, &sig);
    Ok((ManeuverOutcome { outcome, metrics }, sig))
}

/// A run's handling metrics from its signals: the maneuver kind's, and a closed loop's path,
/// course and passing speed.
fn metrics_of(
    maneuver: &Maneuver,
    p: &Params,
    model: &ModelConfig,
    (amp, sis): (f64, Option<f64>),
    outcome: &RunOutcome,
    sig: &Signals,
) -> HandlingMetrics {
    let mut metrics = HandlingMetrics::of(maneuver.kind, p, model, amp, sis, outcome, sig);
    if maneuver.kind.is_closed_loop() {
        course_metrics(&mut metrics, maneuver, p, outcome.status, sig);
        if let Some(bracket) = maneuver.passing_speed.filter(|_| maneuver.kind.course().is_some()) {
            metrics.set(HandlingMetric::MaxPassingSpeed, max_passing_speed(p, model, maneuver, bracket));
        }
    }
    metrics
}

/// The highest speed in `bracket` at which `p` passes the maneuver's course, by bisection to the
/// bracket's resolution: the last passing speed found (None if the lowest fails; the highest if
/// it passes). Each speed runs as long as its course needs.
pub fn max_passing_speed(p: &Params, model: &ModelConfig, maneuver: &Maneuver, bracket: SpeedBracket) -> Option<f64> {
    let single = Maneuver { passing_speed: None, ..maneuver.clone() };
    let passes = |v: f64| {
        let mut q = Params { speed_mps: v, ..*p };
        q.duration_s = single.default_duration_s(&q).unwrap_or(q.duration_s);
        let out = simulate_maneuver(&q, model, &single).ok()?;
        Some(out.metrics.get(HandlingMetric::Passed)? == 1.0)
    };
    let (mut lo, mut hi) = (bracket.from_mps, bracket.to_mps);
    if passes(lo) != Some(true) {
        return None;
    }
    if passes(hi) == Some(true) {
        return Some(hi);
    }
    while hi - lo > bracket.resolution_mps {
        let mid = 0.5 * (lo + hi);
        if passes(mid) == Some(true) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// W runs sharing the model and the step count in lock-step; lane k gives bit for bit what
/// [`simulate_maneuver`] gives for `params[k]` (`fma`: FMA-corrected division by shared reciprocals).
#[inline(always)]
pub(super) fn simulate_maneuver_lanes<const W: usize>(
    params: &[Params; W],
    model: &ModelConfig,
    maneuver: &Maneuver,
    steps: usize,
    fma: bool,
) -> [ManeuverOutcome; W] {
    let amps: [(f64, Option<f64>); W] = std::array::from_fn(|k| amplitude(maneuver, &params[k], model));
    let h = Lanes::<W>::from_fn(|k| params[k].duration_s / steps as f64);
    let mut sig = BATCH_SIGNALS.take();
    sig.resize_with(W, Signals::default);
    for (k, s) in sig.iter_mut().enumerate() {
        s.reset(steps, h.lane(k), params[k].speed_mps);
    }
    let vehicle = Vehicle::<Lanes<W>>::new(|k| params[k]).with_fma_division(fma);
    let record = &mut Record { lanes: &mut sig };
    let flags = if maneuver.kind.is_closed_loop() {
        integrate_driven(&vehicle, model, maneuver, |k| params[k], steps, h, record)
    } else {
        let profiles = LaneProfiles(std::array::from_fn(|k| SteerProfile::new(maneuver, &params[k], amps[k].0)));
        integrate_steered(&vehicle, model.physics(), steps, h, record, &profiles)
    };
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h.lane(0));
    let outcomes = std::array::from_fn(|k| {
        let s = &sig[k];
        let hk = h.lane(k);
        let status = outcome_of_flags(
            (flags.non_finite.get(k), flags.first_non_finite.0[k]),
            (flags.not_converged.get(k), flags.first_not_converged.0[k]),
            (flags.two_wheel_lift.get(k), flags.first_two_wheel_lift.0[k]),
            (flags.wheel_lift.get(k), flags.first_wheel_lift.0[k]),
            hk,
        );
        let outcome = finish(status, s, &mut acc, maneuver.kind);
        let metrics = metrics_of(maneuver, &params[k], model, amps[k], &outcome, s);
        ManeuverOutcome { outcome, metrics }
    });
    if steps <= REUSED_SIGNALS_MAX_STEPS {
        BATCH_SIGNALS.set(sig);
    }
    outcomes
}

/// The longest run whose batch signals a thread keeps for the next batch (82 s at the default
/// step: 56 buffers of 512 KiB at 8 lanes); longer runs' are freed.
const REUSED_SIGNALS_MAX_STEPS: usize = 1 << 16;

thread_local! {
    /// The signals of this thread's last lane batch, whose buffers the next batch reuses.
    static BATCH_SIGNALS: std::cell::Cell<Vec<Signals>> = const { std::cell::Cell::new(Vec::new()) };
}

/// A maneuver's runs for [`dispatch`].
struct ManeuverRuns<'a> {
    model: &'a ModelConfig,
    maneuver: &'a Maneuver,
}

impl Kernel for ManeuverRuns<'_> {
    type Outcome = ManeuverOutcome;

    fn prepare(&mut self, _steps: usize, _h: f64) {}

    fn one(&mut self, p: &Params, _steps: usize, _h: f64) -> ManeuverOutcome {
        simulate_maneuver(p, self.model, self.maneuver).expect("validated parameters")
    }
}

impl<const W: usize> Lockstep<W> for ManeuverRuns<'_> {
    #[inline(always)]
    fn lanes(&mut self, p: &[Params; W], steps: usize, fma: bool) -> [ManeuverOutcome; W] {
        simulate_maneuver_lanes::<W>(p, self.model, self.maneuver, steps, fma)
    }
}

/// Simulates `points` through `maneuver` on `engine`, outcomes in the points' order. A maneuver's
/// duration may differ from run to run (a sine's settling time): the engines' dispatcher groups the
/// runs by step count, each group in lock-step batches at the engine's width, the rest one by one.
pub fn simulate_many_maneuvers(
    points: &[Params],
    model: &ModelConfig,
    maneuver: &Maneuver,
    engine: Engine,
) -> Vec<ManeuverOutcome> {
    if maneuver.kind == ManeuverKind::SteadyState {
        // one trim per run, the same on every engine: nothing to step in lock-step
        return points.iter().map(|p| steady(p, model, maneuver).expect("validated parameters")).collect();
    }
    dispatch(points, engine, &mut ManeuverRuns { model, maneuver })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::Formulation;
    use crate::integrator::Integrator;
    use crate::linear::{bicycle, understeer_gradient};
    use crate::maneuver::handling::wrap_deg;
    use crate::maneuver::steer::DEFAULT_RAMP_RATE_DEGPS;
    use crate::metrics::MetricsDef;
    use crate::params::Preset;
    use crate::response::HandlingMetric;
    use crate::tire::TireModel;
    use latdyn_core::Named;

    const CORRECTED_RK4: ModelConfig = ModelConfig {
        formulation: Formulation::Corrected,
        tire: TireModel::Piecewise,
        integrator: Integrator::Rk4,
        metrics: MetricsDef::Thesis,
    };

    /// The worst gain and phase errors of 0.2° sine steers (0.2–3 Hz) of `points` against the
    /// bicycle model, after asserting each within 1 % and 1°.
    fn sine_errors_against_the_bicycle_model(points: &[Params]) -> (f64, f64) {
        let m = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
        let mut worst = (0.0f64, 0.0f64);
        for base in points {
            for f in [0.2, 0.5, 1.0, 2.0, 3.0] {
                let mut p = *base;
                p.steer_deg = 0.2;
                p.frequency_hz = f;
                p.duration_s = m.default_duration_s(&p).unwrap();
                let out = simulate_maneuver(&p, &CORRECTED_RK4, &m).unwrap();
                let h = bicycle(&p, 1.0).frequency_response(f, p.speed_mps);
                let g = |x: HandlingMetric| out.metrics.get(x).unwrap();
                for (gain, phase, hz) in [
                    (g(HandlingMetric::YawRateGain), g(HandlingMetric::YawRatePhase), h.yaw_rate),
                    (g(HandlingMetric::LateralAccelGain), g(HandlingMetric::LateralAccelPhase), h.lateral_accel),
                ] {
                    let eg = (gain - hz.norm()) / hz.norm();
                    let ep = wrap_deg(phase - hz.arg().to_degrees());
                    worst = (worst.0.max(eg.abs()), worst.1.max(ep.abs()));
                    assert!(eg.abs() < 0.01 && ep.abs() < 1.0, "{f} Hz: gain {eg:e}, phase {ep} deg");
                }
            }
        }
        worst
    }

    #[test]
    fn sine_steer_gain_and_phase_match_the_bicycle_model() {
        let presets: Vec<Params> = Preset::ALL.iter().map(|p| p.params()).collect();
        let worst = sine_errors_against_the_bicycle_model(&presets);
        eprintln!("worst gain error {:e}, phase error {} deg", worst.0, worst.1);
    }

    #[test]
    fn sine_steer_with_front_and_rear_stiffness_apart_matches_the_bicycle_model_with_cf_not_cr() {
        let mut points = Vec::new();
        for (&preset, (front, rear, compliance)) in
            Preset::ALL.iter().zip([(64_000.0, 47_000.0, 0.0), (42_000.0, 61_000.0, 0.0), (55_000.0, 70_000.0, 0.35)])
        {
            let mut p = preset.params();
            (p.front_cornering_stiffness_n_per_rad, p.rear_cornering_stiffness_n_per_rad) = (front, rear);
            p.steering_compliance_deg_per_kn = compliance;
            points.push(p);
        }
        let worst = sine_errors_against_the_bicycle_model(&points);
        eprintln!("C_f != C_r: worst gain error {:e}, phase error {} deg", worst.0, worst.1);
    }

    /// The TB factor takes β_ss along the steer's sign: a left and a right step give the same TB
    /// (and the same step metrics), a right step's TB is t_peak·atan(Vy_ss/Vx) as it is.
    #[test]
    fn left_and_right_steps_give_the_same_tb_factor() {
        let m = Maneuver { kind: ManeuverKind::StepSteer, ..Maneuver::default() };
        for &preset in Preset::ALL {
            for speed in [10.0, 20.0] {
                for model in [CORRECTED_RK4, ModelConfig::THESIS] {
                    let mut right = preset.params();
                    right.speed_mps = speed;
                    let left = Params { steer_deg: -right.steer_deg, ..right };
                    let (r, l) =
                        (simulate_maneuver(&right, &model, &m).unwrap(), simulate_maneuver(&left, &model, &m).unwrap());
                    let tb = r.metrics.get(HandlingMetric::TbFactor).expect("a yaw-rate peak");
                    assert_eq!(r.metrics, l.metrics, "{preset} at {speed} m/s, {}", model.label());
                    let vy = r.outcome.response.steady_vy_mps.unwrap();
                    let (_, sig) = run_signals(&right, &model, &m, right.steer_deg).unwrap();
                    let vy_last = sig.vy_mps[sig.len() - 1];
                    let beta = (vy_last / (speed * speed - vy_last * vy_last).sqrt()).atan().to_degrees();
                    let t_peak = r.metrics.get(HandlingMetric::YawRatePeakResponseTime).unwrap();
                    assert_eq!(tb, t_peak * beta, "{preset} at {speed} m/s");
                    assert_eq!(tb.signum(), vy.signum(), "{preset} at {speed} m/s: β's sign is Vy's for a right step");
                }
            }
        }
    }

    #[test]
    fn ramp_steer_understeer_gradient_matches_k() {
        let m = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
        for &preset in Preset::ALL {
            let mut p = preset.params();
            p.steer_rate_degps = DEFAULT_RAMP_RATE_DEGPS;
            p.steer_deg = 1.0;
            p.duration_s = m.default_duration_s(&p).unwrap();
            let out = simulate_maneuver(&p, &CORRECTED_RK4, &m).unwrap();
            let k = out.metrics.get(HandlingMetric::UndersteerGradientRadPerMps2).unwrap();
            let kb = understeer_gradient(&p);
            eprintln!("{preset}: K {k:e} vs {kb:e} ({:e})", (k - kb) / kb);
            assert!(((k - kb) / kb).abs() < 0.02, "{preset}: {k} vs {kb}");
        }
    }

    /// The ramp's K against the trim's exact K at a_y → 0: understeering presets, the issue's
    /// oversteering car (b = 1.3 m, m = 1800 kg, Iz = 3300 kg·m²) at 30 m/s and at 95 % of its
    /// critical speed, both tires, at the default rate and at a fast one (2 °/s).
    #[test]
    fn ramp_steer_understeer_gradient_matches_the_trim_for_understeering_and_oversteering_cars() {
        use crate::trim::{critical_speed_mps, steady_state, TrimTarget};
        let m = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
        let over =
            Params { cg_to_rear_axle_m: 1.3, mass_kg: 1800.0, yaw_inertia_kgm2: 3300.0, ..Preset::Medium.params() };
        let mut worst = 0.0f64;
        for tire in [TireModel::Piecewise, TireModel::MagicFormula] {
            let model = ModelConfig { tire, ..CORRECTED_RK4 };
            let crit = critical_speed_mps(&over, &model).unwrap();
            let mut cars: Vec<(String, Params)> =
                Preset::ALL.iter().map(|&pr| (pr.to_string(), Params { speed_mps: 30.0, ..pr.params() })).collect();
            cars.push(("oversteering at 30 m/s".into(), Params { speed_mps: 30.0, ..over }));
            cars.push(("oversteering at 0.95 v_crit".into(), Params { speed_mps: 0.95 * crit, ..over }));
            for (name, car) in cars {
                let k_trim = steady_state(&car, &model, TrimTarget::LateralAccelMps2(0.0))
                    .point
                    .unwrap()
                    .understeer_gradient_rad_per_mps2;
                // the fit's a_y² and a_y³ take the Magic Formula's curvature over the 0.1 g
                for rate in [DEFAULT_RAMP_RATE_DEGPS, 2.0] {
                    let mut p = Params { steer_rate_degps: rate, steer_deg: 2.0, ..car };
                    p.duration_s = m.default_duration_s(&p).unwrap();
                    let out = simulate_maneuver(&p, &model, &m).unwrap();
                    let k = out.metrics.get(HandlingMetric::UndersteerGradientRadPerMps2).unwrap();
                    let e = (k - k_trim) / k_trim;
                    worst = worst.max(e.abs());
                    eprintln!("{tire} {name} at {rate} deg/s: K {k:e} vs trim {k_trim:e} ({e:+.2e})");
                    assert!(e.abs() < 0.02, "{tire} {name} at {rate} deg/s: K {k:e} vs trim {k_trim:e}");
                }
            }
        }
        eprintln!("worst relative difference {worst:e}");
    }

    /// A steering-ratio table read from `text`, leaked as the study reader's are.
    fn ratio_table(text: &str) -> &'static crate::steering::SteeringRatioTable {
        let t = crate::steering::SteeringRatioTable::parse(std::path::Path::new("ratio.csv"), text).unwrap();
        Box::leak(Box::new(t))
    }

    /// Whether two runs' signals are the same to the bit.
    fn same_bits(a: &Signals, b: &Signals) -> bool {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        bits(&a.vy_mps) == bits(&b.vy_mps)
            && bits(&a.yaw_rate_radps) == bits(&b.yaw_rate_radps)
            && bits(&a.lateral_accel_mps2) == bits(&b.lateral_accel_mps2)
            && bits(&a.steer_rad) == bits(&b.steer_rad)
    }

    #[test]
    fn a_steering_ratio_table_at_the_constant_ratio_changes_nothing_to_the_bit() {
        let constant = ratio_table("steering_wheel_deg, ratio\n0, 16\n540, 16\n");
        let step = Maneuver::step_steer();
        let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
        for (maneuver, compliance) in [(&step, 0.0), (&sine, 0.0), (&step, 0.3), (&sine, 0.3)] {
            let mut p = Params { steering_compliance_deg_per_kn: compliance, ..Preset::Medium.params() };
            p.frequency_hz = 1.0;
            p.duration_s = maneuver.default_duration_s(&p).unwrap_or(4.0);
            let (plain, a) = simulate_maneuver_traced(&p, &CORRECTED_RK4, maneuver).unwrap();
            let with = Params { steering_ratio_table: Some(constant), ..p };
            let (tabled, b) = simulate_maneuver_traced(&with, &CORRECTED_RK4, maneuver).unwrap();
            assert!(same_bits(&a, &b), "{} with c_s = {compliance}", maneuver.kind);
            assert_eq!(plain, tabled);
        }
    }

    /// A ratio that rises past 60° of steering wheel: a 0.5° road-wheel step (8° of steering
    /// wheel) is the constant-ratio run to the bit, a 6° step (96°) is the constant-ratio car
    /// steered by δ_sw/i(δ_sw) = 96°/16.48, and the trim's steering-wheel target says the same.
    #[test]
    fn a_rising_steering_ratio_lowers_the_steady_yaw_rate_at_large_angles_as_the_table_says() {
        let rising = ratio_table("steering_wheel_deg, ratio\n0, 16\n60, 16\n360, 20\n");
        let base = Params { duration_s: 6.0, ..Preset::Medium.params() };
        let with = Params { steering_ratio_table: Some(rising), ..base };
        let step = Maneuver::step_steer();
        let yaw = |p: &Params| {
            let (out, sig) = simulate_maneuver_traced(p, &CORRECTED_RK4, &step).unwrap();
            (out.outcome.response.steady_yaw_rate_radps.unwrap(), sig)
        };
        let small = Params { steer_deg: 0.5, ..base };
        let (_, a) = yaw(&small);
        let (_, b) = yaw(&Params { steer_deg: 0.5, ..with });
        assert!(same_bits(&a, &b), "the table is the constant ratio below 60 deg");
        let ratio = 16.0 + 4.0 * (96.0 - 60.0) / 300.0;
        let (w_table, _) = yaw(&Params { steer_deg: 6.0, ..with });
        let (w_rigid, _) = yaw(&Params { steer_deg: 6.0, ..base });
        let (w_equivalent, _) = yaw(&Params { steer_deg: 96.0 / ratio, ..base });
        let e = (w_table - w_equivalent) / w_equivalent;
        eprintln!("6 deg road wheel: yaw rate {w_table} with the table, {w_rigid} without, {w_equivalent} at 96/{ratio} deg ({e:e})");
        assert!(e.abs() < 1e-12, "{w_table} vs {w_equivalent}");
        assert!(w_table < w_rigid * 0.99);
        use crate::trim::{steady_state, TrimTarget};
        let model = ModelConfig { metrics: MetricsDef::Iso7401, ..CORRECTED_RK4 };
        let by_wheel = steady_state(&with, &model, TrimTarget::SteeringWheelDeg(96.0)).point.unwrap();
        let by_road = steady_state(&base, &model, TrimTarget::SteerDeg(96.0 / ratio)).point.unwrap();
        let e = (by_wheel.yaw_rate_radps - by_road.yaw_rate_radps) / by_road.yaw_rate_radps;
        eprintln!(
            "trim at 96 deg of steering wheel: {} vs {} ({e:e}); simulated {w_table}",
            by_wheel.yaw_rate_radps, by_road.yaw_rate_radps
        );
        assert!(e.abs() < 1e-12);
    }

    #[test]
    fn steering_ratio_table_runs_in_lock_step_equal_the_one_run_path_and_the_printed_code_refuses_them() {
        let rising = ratio_table("steering_wheel_deg, ratio\n0, 15\n30, 17\n90, 19\n");
        let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
        let points: Vec<Params> = (0..37)
            .map(|i| {
                let mut p =
                    Params { steering_ratio: 15.0, steering_ratio_table: Some(rising), ..Preset::Small.params() };
                p.steer_deg = 0.5 + 0.1 * i as f64;
                p.frequency_hz = 0.5;
                p.steering_compliance_deg_per_kn = if i % 3 == 0 { 0.2 } else { 0.0 };
                p.duration_s = sine.default_duration_s(&p).unwrap();
                p
            })
            .collect();
        let one: Vec<_> = points.iter().map(|p| simulate_maneuver(p, &CORRECTED_RK4, &sine).unwrap()).collect();
        for engine in [Engine::Portable, Engine::Auto] {
            assert_eq!(simulate_many_maneuvers(&points, &CORRECTED_RK4, &sine, engine), one, "{engine}");
        }
        let thesis = ModelConfig { formulation: Formulation::Thesis, ..CORRECTED_RK4 };
        let why = simulate_maneuver(&points[1], &thesis, &sine).unwrap_err().to_string();
        assert!(why.contains("steering-ratio table ratio.csv") && why.contains("constant ratio"), "{why}");
    }
}

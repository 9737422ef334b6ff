//! The handling metrics of a maneuver run, from its signals: ISO 7401 step and sine, ISO 4138
//! ramp, FMVSS 126 sine with dwell.

use super::signals::{largest_abs, Signals};
use super::steer::{
    sine_settle_s, swd_completion_s, ManeuverKind, RAMP_LINEAR_LIMIT_G, SWD_CHECK_TIMES_S, SWD_DISPLACEMENT_TIME_S,
};
use crate::dynamics::all_finite;
use crate::lanes::Real;
use crate::params::{Params, GRAVITY_MPS2};
use crate::response::{HandlingMetric, HANDLING_METRICS};
use crate::simulate::{ModelConfig, RunOutcome, RunStatus};
use crate::trim::straight_running_eigenvalues;

/// The handling metrics of one run, indexed like [`HandlingMetric`]'s declaration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandlingMetrics(pub [Option<f64>; HANDLING_METRICS]);

/// Every metric null (std derives `Default` only for arrays of up to 32).
impl Default for HandlingMetrics {
    fn default() -> Self {
        HandlingMetrics([None; HANDLING_METRICS])
    }
}

impl HandlingMetrics {
    pub fn get(&self, m: HandlingMetric) -> Option<f64> {
        self.0[m as usize]
    }

    pub(super) fn set(&mut self, m: HandlingMetric, v: Option<f64>) {
        self.0[m as usize] = v.filter(|x| x.is_finite());
    }

    /// The metrics of `kind` from a run's signals (all null when the run is not finite).
    pub fn of(
        kind: ManeuverKind,
        p: &Params,
        model: &ModelConfig,
        amplitude_deg: f64,
        sis_deg: Option<f64>,
        outcome: &RunOutcome,
        sig: &Signals,
    ) -> Self {
        use HandlingMetric::*;
        let mut m = HandlingMetrics::default();
        if kind == ManeuverKind::SineWithDwell {
            m.set(SisSteerAt03g, sis_deg);
            m.set(SineWithDwellAmplitude, Some(amplitude_deg));
        }
        let ay = &sig.lateral_accel_mps2;
        // the states' own check, an and-fold with no early exit (`any` was one branch per sample)
        if outcome.status == RunStatus::NonFinite || (!ay.is_empty() && !all_finite(ay)) {
            return m;
        }
        let max_ay = largest_abs(ay.len(), |i| ay[i]);
        match kind {
            ManeuverKind::StepSteer => step_metrics(&mut m, p, amplitude_deg, sig),
            ManeuverKind::RampSteer => {
                m.set(MaxLateralAccel, Some(max_ay));
                ramp_metrics(&mut m, p, amplitude_deg, model, sig);
            }
            ManeuverKind::SineSteer => sine_metrics(&mut m, p, sig),
            ManeuverKind::SineWithDwell => swd_metrics(&mut m, p, amplitude_deg, sis_deg, sig),
            ManeuverKind::SteerTable => m.set(MaxLateralAccel, Some(max_ay)),
            // solved, not simulated: its metrics are the trim's (`steady::steady_outcome`)
            ManeuverKind::SteadyState => {}
            // the path's and the course's metrics need the maneuver (`lane_change::course_metrics`)
            ManeuverKind::PathFollowing | ManeuverKind::Iso3888_1 | ManeuverKind::Iso3888_2 => {
                m.set(MaxLateralAccel, Some(max_ay));
                motion_metrics(&mut m, p, sig);
            }
        }
        m
    }
}

/// The extremes of a run's motion: |Ω|, |β|, the steering-wheel angle and its rate.
fn motion_metrics(m: &mut HandlingMetrics, p: &Params, sig: &Signals) {
    use HandlingMetric::*;
    let v2 = p.speed_mps * p.speed_mps;
    let (yaw, vy, steer) = (&sig.yaw_rate_radps, &sig.vy_mps, &sig.steer_rad);
    m.set(MaxYawRate, Some(largest_abs(yaw.len(), |i| yaw[i])));
    // |β| = atan2(|Vy|, √(V² − Vy²)) rises with |Vy| (odd, monotone, correctly rounded), so its
    // largest value is that of the largest |Vy| (samples beyond V give NaN and count as 0)
    let reached = largest_abs(vy.len(), |i| if v2 - vy[i] * vy[i] >= 0.0 { vy[i] } else { 0.0 });
    m.set(MaxSideslip, Some(reached.atan2((v2 - reached * reached).sqrt()).to_degrees()));
    let wheel_deg = p.steering_ratio.to_degrees();
    m.set(MaxSteeringWheelAngle, Some(wheel_deg * largest_abs(steer.len(), |i| steer[i])));
    // max |Δδ|/h is max |Δδ| over h: a correctly rounded division by h > 0 keeps the order
    let largest_change = largest_abs(steer.len().saturating_sub(1), |i| steer[i + 1] - steer[i]);
    m.set(MaxSteeringWheelRate, Some(wheel_deg * (largest_change / sig.h)));
}

/// First time `x` (sampled every `h` s) reaches `level` (toward its sign) from `from`,
/// interpolated, s. Generic so dual samples carry the crossing's derivative.
pub(super) fn first_reaching<R: Real<Mask = bool>>(x: &[R], h: f64, from: usize, level: R) -> Option<R> {
    let s = R::splat(level.lane(0).signum());
    let (zero, one) = (R::splat(0.0), R::splat(1.0));
    (from.max(1)..x.len()).find(|&i| (s * level).le(s * x[i])).map(|i| {
        let (a, b) = (x[i - 1], x[i]);
        // f clamped to [0, 1] as `f64::clamp` does (NaN stays NaN)
        let f = if !b.eq(a) { (level - a) / (b - a) } else { zero };
        let f = R::select(f.lt(zero), zero, R::select(f.gt(one), one, f));
        R::splat((i - 1) as f64 * h) + f * R::splat(h)
    })
}

fn step_metrics(m: &mut HandlingMetrics, p: &Params, amplitude_deg: f64, sig: &Signals) {
    use HandlingMetric::*;
    let delta = amplitude_deg.to_radians();
    let n = sig.len() - 1;
    let (w_ss, ay_ss, vy_ss) = (sig.yaw_rate_radps[n], sig.lateral_accel_mps2[n], sig.vy_mps[n]);
    m.set(SteadyYawRateGain, Some(w_ss / delta));
    m.set(SteadyLateralAccelGain, Some(ay_ss / delta));
    // 50 % of the steer: t = 0 for an instantaneous step, |δ|/(2δ̇) for a finite rate
    let t50 = if p.steer_rate_degps > 0.0 { amplitude_deg.abs() / (2.0 * p.steer_rate_degps) } else { 0.0 };
    m.set(LateralAccelResponseTime, first_reaching(&sig.lateral_accel_mps2, sig.h, 0, 0.9 * ay_ss).map(|t| t - t50));
    // the yaw-rate peak: the largest value along the steady value's sign
    let s = w_ss.signum();
    let (ipk, wpk) =
        sig.yaw_rate_radps
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |b, (i, &w)| if s * w > b.1 { (i, s * w) } else { b });
    let peak = (wpk > s * w_ss && ipk < n).then(|| sig.t(ipk) - t50);
    m.set(YawRatePeakResponseTime, peak);
    // β_ss along the steer's sign, so a left and a right step give the same TB (a positive
    // steer's TB is atan(Vy/Vx) as it is)
    let vx = (p.speed_mps * p.speed_mps - vy_ss * vy_ss).sqrt();
    let beta_deg = amplitude_deg.signum() * (vy_ss / vx).atan().to_degrees();
    m.set(TbFactor, peak.map(|t| t * beta_deg));
}

/// The samples a ramp steer's fit uses: the rising ramp's linear range (None: fewer than 10).
pub(super) fn ramp_rows(p: &Params, amplitude_deg: f64, sig: &Signals) -> Option<Vec<usize>> {
    let lim = RAMP_LINEAR_LIMIT_G * GRAVITY_MPS2;
    let ramp_end = amplitude_deg.abs() / p.steer_rate_degps;
    let rows: Vec<usize> =
        (0..sig.len()).filter(|&i| sig.t(i) <= ramp_end && sig.lateral_accel_mps2[i].abs() <= lim).collect();
    (rows.len() >= 10).then_some(rows)
}

/// dδ/da_y at a_y → 0 of a ramp steer in its linear range while δ still rises: δ regressed on 1,
/// a_y, a_y², a_y³ and the two free modes of straight running (e^{λt}, or e^{σt}·cos ωt and
/// e^{σt}·sin ωt), so the fit holds the transient however slow the car's own modes are (for a
/// linear car δ lies exactly in that span: δ = rτ + a_y/G − Σ modes) and the tire's curvature over
/// the range (the Magic Formula has no linear segment: with a_y alone its slope missed the trim's K
/// by up to 4.2 % at 2 °/s). The modes are the exact linearization at rest.
fn ramp_slope(p: &Params, amplitude_deg: f64, model: &ModelConfig, sig: &Signals) -> Option<f64> {
    let rows = ramp_rows(p, amplitude_deg, sig)?;
    let [l1, l2] = straight_running_eigenvalues(p, model);
    let mode = |k: usize, t: f64| {
        if l1.im == 0.0 {
            ([l1, l2][k].re * t).exp()
        } else {
            let (s, w) = (l1.re, l1.im.abs());
            (s * t).exp() * if k == 0 { (w * t).cos() } else { (w * t).sin() }
        }
    };
    let x = nalgebra::DMatrix::from_fn(rows.len(), RAMP_FIT_COLUMNS, |r, c| {
        let (i, t) = (rows[r], sig.t(rows[r]));
        match c {
            0 => 1.0,
            1 => sig.lateral_accel_mps2[i],
            2 | 3 => mode(c - 2, t),
            _ => ramp_power(sig.lateral_accel_mps2[i], c),
        }
    });
    let y = nalgebra::DVector::from_fn(rows.len(), |r, _| sig.steer_rad[rows[r]]);
    let coef = x.svd(true, true).solve(&y, 1e-15).ok()?;
    Some(coef[1])
}

/// Degree of the ramp fit's polynomial in a_y.
const RAMP_POLYNOMIAL_DEGREE: usize = 3;

/// Columns of the ramp fit: 1, a_y, the two free modes, then a_y², …, a_y^[`RAMP_POLYNOMIAL_DEGREE`].
pub(super) const RAMP_FIT_COLUMNS: usize = 3 + RAMP_POLYNOMIAL_DEGREE;

/// a_y^(c − 2), the ramp fit's column c ≥ 4, by repeated products so the f64 and dual fits agree.
pub(super) fn ramp_power<T: Copy + std::ops::Mul<Output = T>>(ay: T, column: usize) -> T {
    (3..column).fold(ay, |power, _| power * ay)
}

fn ramp_metrics(m: &mut HandlingMetrics, p: &Params, amplitude_deg: f64, model: &ModelConfig, sig: &Signals) {
    use HandlingMetric::*;
    let Some(slope) = ramp_slope(p, amplitude_deg, model, sig) else { return };
    let k = slope - p.wheelbase_m / (p.speed_mps * p.speed_mps);
    m.set(UndersteerGradientRadPerMps2, Some(k));
    m.set(UndersteerGradientDegPerG, Some(k.to_degrees() * GRAVITY_MPS2));
    if k > 0.0 {
        m.set(CharacteristicSpeed, Some((p.wheelbase_m / k).sqrt()));
    } else if k < 0.0 {
        m.set(CriticalSpeed, Some((-p.wheelbase_m / k).sqrt()));
    }
}

/// First-harmonic phasors (amplitude, phase rad; x ≈ c + R·sin(ωt + φ)) of each of `xs` over
/// samples `range`, the basis computed once for all of them.
pub(super) fn first_harmonics<const N: usize>(
    sig: &Signals,
    xs: [&[f64]; N],
    range: std::ops::Range<usize>,
    omega: f64,
) -> [Option<(f64, f64)>; N] {
    let c = sine_coefficients(sig.h, &xs, range, omega);
    std::array::from_fn(|k| c[k].map(|(a, b)| ((a * a + b * b).sqrt(), b.atan2(a))))
}

/// The least-squares (a, b) of x = c + a·sin ωt + b·cos ωt for each of `xs` (sampled every `h`
/// s) over `range`: linear in x, so a derivative series gives the coefficients' derivatives.
pub(super) fn sine_coefficients(
    h: f64,
    xs: &[&[f64]],
    range: std::ops::Range<usize>,
    omega: f64,
) -> Vec<Option<(f64, f64)>> {
    // normal equations of x = c + a·sin ωt + b·cos ωt
    let mut n = [[0.0f64; 3]; 3];
    let mut r = vec![[0.0f64; 3]; xs.len()];
    for i in range {
        let (sin, cos) = (omega * (i as f64 * h)).sin_cos();
        let basis = [1.0, sin, cos];
        for j in 0..3 {
            for (rs, x) in r.iter_mut().zip(xs) {
                rs[j] += basis[j] * x[i];
            }
            for k in 0..3 {
                n[j][k] += basis[j] * basis[k];
            }
        }
    }
    let lu = nalgebra::Matrix3::from_fn(|j, k| n[j][k]).lu();
    r.iter()
        .map(|rs| {
            let sol = lu.solve(&nalgebra::Vector3::new(rs[0], rs[1], rs[2]))?;
            Some((sol[1], sol[2]))
        })
        .collect()
}

/// An angle in degrees wrapped into (−180, 180].
pub(super) fn wrap_deg(x: f64) -> f64 {
    let y = x - 360.0 * (x / 360.0).round();
    if y <= -180.0 {
        y + 360.0
    } else {
        y
    }
}

/// The settled fit window of a sine steer: whole periods from [`sine_settle_s`] to the run's end.
pub(super) fn sine_window(p: &Params, sig: &Signals) -> Option<std::ops::Range<usize>> {
    let period = 1.0 / p.frequency_hz;
    let start = sine_settle_s(p);
    let end_t = (sig.len() - 1) as f64 * sig.h;
    let periods = ((end_t - start) / period + 1e-9).floor();
    if periods < 1.0 {
        return None;
    }
    let i0 = (start / sig.h).round() as usize;
    let i1 = ((start + periods * period) / sig.h).round() as usize;
    Some(i0..i1.min(sig.len()))
}

fn sine_metrics(m: &mut HandlingMetrics, p: &Params, sig: &Signals) {
    use HandlingMetric::*;
    let Some(win) = sine_window(p, sig) else { return };
    let omega = 2.0 * std::f64::consts::PI * p.frequency_hz;
    let [steer, yaw, accel] =
        first_harmonics(sig, [&sig.steer_rad, &sig.yaw_rate_radps, &sig.lateral_accel_mps2], win, omega);
    let Some((ad, pd)) = steer else { return };
    if let Some((a, ph)) = yaw {
        m.set(YawRateGain, Some(a / ad));
        m.set(YawRatePhase, Some(wrap_deg((ph - pd).to_degrees())));
    }
    if let Some((a, ph)) = accel {
        m.set(LateralAccelGain, Some(a / ad));
        m.set(LateralAccelPhase, Some(wrap_deg((ph - pd).to_degrees())));
    }
}

/// FMVSS 126 S5.2.1–S5.2.2 limits on the yaw-rate ratios at 1 s and 1.75 s after completion of steer.
pub(super) const SWD_LIMITS: (f64, f64) = (0.35, 0.20);
/// FMVSS 126 S5.2.3: the displacement minimum applies from this commanded amplitude on, × A.
pub const SWD_DISPLACEMENT_FROM_A: f64 = 5.0;
/// FMVSS 126 S5.2.3: the GVWR above which the smaller displacement minimum holds, kg.
pub const SWD_GVWR_THRESHOLD_KG: f64 = 3500.0;

/// FMVSS 126 S5.2.3's lateral-displacement minimum for a gross vehicle weight rating, m: 1.83 m
/// up to 3,500 kg, 1.52 m above.
pub fn swd_displacement_limit_m(gvwr_kg: f64) -> f64 {
    if gvwr_kg > SWD_GVWR_THRESHOLD_KG {
        1.52
    } else {
        1.83
    }
}

/// FMVSS 126 S7.9.4: the steering-wheel amplitude of a series' final run, deg, for the slowly
/// increasing steer's A (deg): the greater of 6.5A and 270°, or 300° where 6.5A exceeds 300°.
pub fn swd_final_amplitude_deg(a_deg: f64) -> f64 {
    let a = 6.5 * a_deg.abs();
    if a > 300.0 {
        300.0
    } else {
        a.max(270.0)
    }
}

/// The commanded steering-wheel amplitude of a run at `scale` × A, deg: no run of a series goes
/// beyond its final run (S7.9.4), so a scale past it gives the final amplitude.
pub fn swd_commanded_amplitude_deg(scale: f64, a_deg: f64) -> f64 {
    let x = scale * a_deg;
    let last = swd_final_amplitude_deg(a_deg);
    if x.abs() > last {
        last.copysign(x)
    } else {
        x
    }
}

/// FMVSS 126 S7.9.4's series of commanded steering-wheel amplitudes for A (deg), as scales of A:
/// 1.5A upwards in 0.5A steps, then the final run (empty for an A that is not finite and > 0).
pub fn swd_series_scales(a_deg: f64) -> Vec<f64> {
    if !(a_deg.is_finite() && a_deg > 0.0) {
        return Vec::new();
    }
    let final_deg = swd_final_amplitude_deg(a_deg);
    let mut out = Vec::new();
    // at most 600 runs (A ≥ 0.5°): a smaller A is no steering-wheel angle at 0.3 g
    for k in 3..=1200 {
        let scale = 0.5 * k as f64;
        if scale * a_deg >= final_deg {
            out.push(final_deg / a_deg);
            break;
        }
        out.push(scale);
    }
    out
}

/// One run's FMVSS 126 verdict: the yaw-rate ratios (S5.2.1, S5.2.2) always, the lateral
/// displacement (S5.2.3) only where `displacement_applies` (a commanded amplitude of 5A or more).
pub fn swd_run_passes(ratios: (f64, f64), displacement_m: f64, gvwr_kg: f64, displacement_applies: bool) -> bool {
    ratios.0 <= SWD_LIMITS.0
        && ratios.1 <= SWD_LIMITS.1
        && (!displacement_applies || displacement_m >= swd_displacement_limit_m(gvwr_kg))
}

/// A vehicle's FMVSS 126 verdict over a series: `runs` are (scale of A, pass) of its runs. The
/// series passes when it has a run at every amplitude of [`swd_series_scales`] and every such
/// run passes; `Err` lists the scales it has no run of (all of them when A is unknown).
pub fn swd_series_verdict(a_deg: f64, runs: &[(f64, bool)]) -> Result<bool, Vec<f64>> {
    let series = swd_series_scales(a_deg);
    let commanded = |s: f64| swd_commanded_amplitude_deg(s, a_deg);
    let at = |s: f64| runs.iter().filter(move |r| (commanded(r.0) - commanded(s)).abs() <= 1e-9 * commanded(s).abs());
    let missing: Vec<f64> = series.iter().copied().filter(|&s| at(s).next().is_none()).collect();
    if series.is_empty() || !missing.is_empty() {
        return Err(missing);
    }
    Ok(series.iter().all(|&s| at(s).all(|r| r.1)))
}

/// The sample of ψ̇Peak: the first local extremum of Ω, of the second lobe's sign, after the
/// steer reverses.
pub(super) fn swd_peak_index(p: &Params, amplitude_deg: f64, sig: &Signals) -> Option<usize> {
    let s = amplitude_deg.signum();
    let w = &sig.yaw_rate_radps;
    let reverse = ((0.5 / p.frequency_hz) / sig.h).ceil() as usize;
    (reverse.max(1)..w.len() - 1).find(|&i| -s * w[i] > 0.0 && -s * w[i] >= -s * w[i - 1] && -s * w[i] > -s * w[i + 1])
}

fn swd_metrics(m: &mut HandlingMetrics, p: &Params, amplitude_deg: f64, sis_deg: Option<f64>, sig: &Signals) {
    use HandlingMetric::*;
    let s = amplitude_deg.signum();
    let w = &sig.yaw_rate_radps;
    let peak = swd_peak_index(p, amplitude_deg, sig).map(|i| w[i]);
    let t0 = swd_completion_s(p);
    let ratio = |dt: f64| Some(sig.at(w, t0 + dt)? / peak?);
    let (r1, r2) = (ratio(SWD_CHECK_TIMES_S.0), ratio(SWD_CHECK_TIMES_S.1));
    m.set(YawRateRatio1s, r1);
    m.set(YawRateRatio175s, r2);
    let disp = sig.at(&sig.lateral_position_m, SWD_DISPLACEMENT_TIME_S).map(|d| s * d);
    m.set(LateralDisplacement, disp);
    // S5.2.3 from 5A on; an amplitude given in degrees (no A) is held to it
    let applies = sis_deg
        .is_none_or(|a| swd_commanded_amplitude_deg(p.amplitude_scale, a).abs() >= SWD_DISPLACEMENT_FROM_A * a.abs());
    if let (Some(r1), Some(r2), Some(d)) = (r1, r2, disp) {
        let pass = swd_run_passes((r1, r2), d, p.gross_vehicle_weight_rating(), applies);
        m.set(SineWithDwellPass, Some(if pass { 1.0 } else { 0.0 }));
    }
}

/// Least-squares line y = slope·x + intercept, in any number type (duals carry its derivatives).
pub(super) fn line_fit<R: Real<Mask = bool>>(x: &[R], y: &[R]) -> Option<(R, R)> {
    if x.len() < 2 {
        return None;
    }
    let zero = R::splat(0.0);
    let n = R::splat(x.len() as f64);
    let sum = |v: &[R]| v.iter().fold(zero, |a, &b| a + b);
    let (mx, my) = (sum(x) / n, sum(y) / n);
    let sxy = x.iter().zip(y).fold(zero, |a, (&u, &v)| a + (u - mx) * (v - my));
    let sxx = x.iter().fold(zero, |a, &u| a + (u - mx) * (u - mx));
    sxx.gt(zero).then(|| (sxy / sxx, my - sxy / sxx * mx))
}

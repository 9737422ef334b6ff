//! Maneuvers: the steer input δ(t) of the standard open-loop tests (ISO 7401 step and sine,
//! ISO 4138 ramp, FMVSS 126 sine with dwell, a tabulated steer), integrated by the same physics
//! as the step steer, with the signals (a_y, ψ, lateral position, road-wheel and steering-wheel
//! angle) every run records for its metrics.

// `!(x > 0.0)` is meant: it refuses NaN along with the out-of-range values
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::dynamics::Vehicle;
use super::integrator::{integrate_steered, Evaluation, Observer, SteerInput};
use super::lanes::{Lanes, Real};
use super::metrics::MetricsAccumulator;
use super::params::{Params, GRAVITY_MPS2};
use super::simulate::{outcome_of_flags, run_grid, ModelConfig, RunOutcome, RunStatus, SimulateError};
use std::sync::Arc;

/// Which open-loop test a run performs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ManeuverKind {
    /// δ held from t = 0 (the dissertation's), or reached at `steer_rate_degps` when that is > 0.
    #[default]
    StepSteer,
    /// δ = δ̇·t up to `steer_deg`, then held (ISO 4138 constant-speed, steer increased slowly).
    RampSteer,
    /// δ = δ0·sin(2πft) from t = 0 (ISO 7401 sinusoidal input).
    SineSteer,
    /// FMVSS 126 S5.2: a sine at f to its second peak, a dwell there, then its last quarter.
    SineWithDwell,
    /// Road-wheel angle interpolated linearly in a table of (t, δ) rows.
    SteerTable,
}

impl ManeuverKind {
    pub const ALL: [ManeuverKind; 5] = [
        ManeuverKind::StepSteer,
        ManeuverKind::RampSteer,
        ManeuverKind::SineSteer,
        ManeuverKind::SineWithDwell,
        ManeuverKind::SteerTable,
    ];

    pub fn name(self) -> &'static str {
        match self {
            ManeuverKind::StepSteer => "step_steer",
            ManeuverKind::RampSteer => "ramp_steer",
            ManeuverKind::SineSteer => "sine_steer",
            ManeuverKind::SineWithDwell => "sine_with_dwell",
            ManeuverKind::SteerTable => "steer_table",
        }
    }

    /// The metrics a run of this kind defines (the others are null in its rows).
    pub fn metrics(self) -> &'static [HandlingMetric] {
        use HandlingMetric::*;
        match self {
            ManeuverKind::StepSteer => &[
                LateralAccelResponseTime,
                YawRatePeakResponseTime,
                SteadyYawRateGain,
                SteadyLateralAccelGain,
                TbFactor,
            ],
            ManeuverKind::RampSteer => &[
                UndersteerGradientRadPerMps2,
                UndersteerGradientDegPerG,
                CharacteristicSpeed,
                CriticalSpeed,
                MaxLateralAccel,
            ],
            ManeuverKind::SineSteer => &[YawRateGain, YawRatePhase, LateralAccelGain, LateralAccelPhase],
            ManeuverKind::SineWithDwell => &[
                SisSteerAt03g,
                SineWithDwellAmplitude,
                YawRateRatio1s,
                YawRateRatio175s,
                LateralDisplacement,
                SineWithDwellPass,
            ],
            ManeuverKind::SteerTable => &[MaxLateralAccel],
        }
    }
}

/// A steer table: times (s, strictly increasing, from ≥ 0) and road-wheel angles (deg).
#[derive(Clone, Debug, PartialEq)]
pub struct SteerTable {
    pub t_s: Vec<f64>,
    pub steer_deg: Vec<f64>,
}

impl SteerTable {
    /// Checks the table: at least two rows, finite values, times ≥ 0 and strictly increasing.
    /// The error names the offending row (1-based, after the header).
    pub fn new(t_s: Vec<f64>, steer_deg: Vec<f64>) -> Result<Self, String> {
        if t_s.len() < 2 || t_s.len() != steer_deg.len() {
            return Err("a steer table needs at least two rows of (t_s, steer_deg)".into());
        }
        for (i, (&t, &d)) in t_s.iter().zip(&steer_deg).enumerate() {
            if !t.is_finite() || !d.is_finite() {
                return Err(format!("row {}: t_s = {t}, steer_deg = {d} must both be finite", i + 1));
            }
            if t < 0.0 {
                return Err(format!("row {}: t_s = {t} must be >= 0", i + 1));
            }
            if i > 0 && !(t > t_s[i - 1]) {
                return Err(format!("row {}: t_s = {t} does not increase (previous row {})", i + 1, t_s[i - 1]));
            }
            if d.abs() >= 90.0 {
                return Err(format!("row {}: steer_deg = {d} must lie strictly between -90 and 90", i + 1));
            }
        }
        Ok(SteerTable { t_s, steer_deg })
    }

    /// δ (deg) at `t`: linear between rows, the first value before the table, the last after.
    pub fn at(&self, t: f64) -> f64 {
        let n = self.t_s.len();
        if t <= self.t_s[0] {
            return self.steer_deg[0];
        }
        if t >= self.t_s[n - 1] {
            return self.steer_deg[n - 1];
        }
        let j = self.t_s.partition_point(|&x| x <= t);
        let (t0, t1) = (self.t_s[j - 1], self.t_s[j]);
        let (d0, d1) = (self.steer_deg[j - 1], self.steer_deg[j]);
        d0 + (d1 - d0) * (t - t0) / (t1 - t0)
    }
}

/// The maneuver of a study: its kind, its table, and where the sine-with-dwell amplitude comes
/// from. The numbers (amplitude, frequency, rates, dwell) are the run's [`Params`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Maneuver {
    pub kind: ManeuverKind,
    pub table: Option<Arc<SteerTable>>,
    /// `sine_with_dwell` only: amplitude = `amplitude_scale` × A of the slowly increasing steer
    /// (true), or `steer_deg` as given (false).
    pub amplitude_from_sis: bool,
}

/// FMVSS 126 S5.1.1: the slowly increasing steer's steering-wheel rate, deg/s.
pub const SIS_STEERING_WHEEL_RATE_DEGPS: f64 = 13.5;
/// FMVSS 126: the lateral-acceleration range of the slowly increasing steer's linear fit, g.
pub const SIS_FIT_RANGE_G: (f64, f64) = (0.1, 0.375);
/// Length of the simulated slowly increasing steer, s (at 13.5 °/s, 270° of steering wheel).
pub const SIS_DURATION_S: f64 = 20.0;
/// Start of the settled part of a ramp steer (its transient is over), s.
pub const RAMP_SETTLE_S: f64 = 1.0;
/// Upper end of the ramp's fit range ("linear range"): |a_y| ≤ 0.1 g, where the piecewise tire
/// stays on its linear segment (ᾱ ≤ 0.2) for the presets.
pub const RAMP_LINEAR_LIMIT_G: f64 = 0.1;
/// Default ramp rate (road wheel) when none is given, deg/s.
pub const DEFAULT_RAMP_RATE_DEGPS: f64 = 0.25;
/// Number of time constants a sine steer waits before its fit window opens.
pub const SINE_SETTLE_TIME_CONSTANTS: f64 = 8.0;
/// Whole periods a default-length sine steer fits over.
pub const SINE_FIT_PERIODS: f64 = 3.0;
/// FMVSS 126 S5.2: after completion of steer, the two yaw-rate check times, s.
pub const SWD_CHECK_TIMES_S: (f64, f64) = (1.0, 1.75);
/// FMVSS 126 S5.2.3: lateral displacement measured 1.07 s after the beginning of steer.
pub const SWD_DISPLACEMENT_TIME_S: f64 = 1.07;
/// How long a default-length sine with dwell runs past completion of steer, s.
pub const SWD_AFTER_COMPLETION_S: f64 = 2.0;

/// The slowest time constant of the linear bicycle model of `p` (eq. 4.1's κ = 1), s: the
/// settling scale of a sine steer.
pub fn time_constant_s(p: &Params) -> f64 {
    let m = super::linear::modes(&super::linear::bicycle(p, 1.0).a);
    let slowest = m.eigenvalues.iter().map(|e| e.re.abs()).fold(f64::INFINITY, f64::min);
    if slowest.is_finite() && slowest > 0.0 {
        1.0 / slowest
    } else {
        1.0
    }
}

/// Start of a sine steer's fit window: a whole number of periods ≥ the settling time, s.
pub fn sine_settle_s(p: &Params) -> f64 {
    let period = 1.0 / p.frequency_hz;
    (SINE_SETTLE_TIME_CONSTANTS * time_constant_s(p) / period).ceil().max(1.0) * period
}

/// Completion of steer T0 of a sine with dwell: one period plus the dwell, s.
pub fn swd_completion_s(p: &Params) -> f64 {
    1.0 / p.frequency_hz + p.dwell_s
}

/// Rounds `t` up to a whole number of steps of `h`.
fn whole_steps(t: f64, h: f64) -> f64 {
    (t / h - 1e-9).ceil() * h
}

impl Maneuver {
    pub fn step_steer() -> Self {
        Maneuver::default()
    }

    /// The run length this maneuver needs when the study gives none, s (whole steps of `step_s`).
    pub fn default_duration_s(&self, p: &Params) -> Option<f64> {
        let t = match self.kind {
            ManeuverKind::StepSteer => return None,
            ManeuverKind::RampSteer => p.steer_deg.abs() / p.steer_rate_degps,
            ManeuverKind::SineSteer => sine_settle_s(p) + SINE_FIT_PERIODS / p.frequency_hz,
            ManeuverKind::SineWithDwell => swd_completion_s(p) + SWD_AFTER_COMPLETION_S,
            ManeuverKind::SteerTable => *self.table.as_ref()?.t_s.last()?,
        };
        Some(whole_steps(t, p.step_s))
    }

    /// What is wrong with running `p` through this maneuver (parameter name, message).
    pub fn problems(&self, p: &Params) -> Vec<(super::Param, String)> {
        use super::Param;
        let mut out = Vec::new();
        match self.kind {
            ManeuverKind::SineSteer | ManeuverKind::SineWithDwell if !(p.frequency_hz > 0.0) => {
                out.push((Param::FrequencyHz, format!("frequency_hz = {} must be > 0 Hz", p.frequency_hz)));
            }
            ManeuverKind::RampSteer if !(p.steer_rate_degps > 0.0) => {
                out.push((
                    Param::SteerRateDegps,
                    format!("a ramp_steer needs steer_rate_degps > 0 (found {})", p.steer_rate_degps),
                ));
            }
            _ => {}
        }
        if !out.is_empty() {
            return out;
        }
        match self.kind {
            ManeuverKind::SineSteer => {
                let need = sine_settle_s(p) + 1.0 / p.frequency_hz;
                if p.duration_s + 1e-9 < need {
                    out.push((
                        Param::DurationS,
                        format!(
                            "duration_s = {} is shorter than the settling time {:.4} s plus one period {:.4} s of frequency_hz = {}",
                            p.duration_s,
                            sine_settle_s(p),
                            1.0 / p.frequency_hz,
                            p.frequency_hz
                        ),
                    ));
                }
            }
            ManeuverKind::SineWithDwell => {
                let t0 = swd_completion_s(p);
                if p.duration_s + 1e-9 < t0 + SWD_CHECK_TIMES_S.1 {
                    let what = if p.dwell_s >= p.duration_s { "dwell_s" } else { "duration_s" };
                    out.push((
                        if what == "dwell_s" { Param::DwellS } else { Param::DurationS },
                        format!(
                            "dwell_s = {} leaves the run too short: completion of steer at {t0:.4} s plus 1.75 s exceeds duration_s = {}",
                            p.dwell_s, p.duration_s
                        ),
                    ));
                }
            }
            _ => {}
        }
        out
    }
}

/// One run's steer δ(t) in rad, built from its parameters.
#[derive(Clone, Copy, Debug)]
pub struct SteerProfile<'a> {
    kind: ManeuverKind,
    /// Amplitude δ0 in degrees (for a step, a ramp's end, a sine).
    amplitude_deg: f64,
    rate_degps: f64,
    omega: f64,
    /// Start and end of the dwell, s.
    dwell: (f64, f64),
    /// Completion of steer, s.
    completion_s: f64,
    table: Option<&'a SteerTable>,
}

impl<'a> SteerProfile<'a> {
    /// The profile of `p` for `maneuver`, the sine with dwell at road-wheel amplitude `amplitude_deg`.
    pub fn new(maneuver: &'a Maneuver, p: &Params, amplitude_deg: f64) -> Self {
        let period = 1.0 / p.frequency_hz;
        SteerProfile {
            kind: maneuver.kind,
            amplitude_deg,
            rate_degps: p.steer_rate_degps,
            omega: 2.0 * std::f64::consts::PI * p.frequency_hz,
            dwell: (0.75 * period, 0.75 * period + p.dwell_s),
            completion_s: period + p.dwell_s,
            table: maneuver.table.as_deref(),
        }
    }

    /// δ in degrees at `t`.
    pub fn steer_deg(&self, t: f64) -> f64 {
        let a = self.amplitude_deg;
        match self.kind {
            ManeuverKind::StepSteer => {
                if self.rate_degps > 0.0 {
                    a.signum() * (self.rate_degps * t).min(a.abs())
                } else {
                    a
                }
            }
            ManeuverKind::RampSteer => a.signum() * (self.rate_degps * t).min(a.abs()),
            ManeuverKind::SineSteer => a * (self.omega * t).sin(),
            ManeuverKind::SineWithDwell => {
                if t < self.dwell.0 {
                    a * (self.omega * t).sin()
                } else if t < self.dwell.1 {
                    -a
                } else if t < self.completion_s {
                    a * (self.omega * (t - (self.dwell.1 - self.dwell.0))).sin()
                } else {
                    0.0
                }
            }
            ManeuverKind::SteerTable => self.table.map_or(0.0, |tb| tb.at(t)),
        }
    }

    /// δ in radians at `t`, converted as the code converts the step (`Delta*pi/180`).
    #[inline]
    pub fn steer_rad(&self, t: f64) -> f64 {
        self.steer_deg(t) * std::f64::consts::PI / 180.0
    }
}

impl SteerInput<f64> for SteerProfile<'_> {
    #[inline]
    fn steer_at(&self, t: f64) -> f64 {
        self.steer_rad(t)
    }
}

/// W runs' profiles, read lane by lane (the same scalar arithmetic as one run).
struct LaneProfiles<'a, const W: usize>([SteerProfile<'a>; W]);

impl<const W: usize> SteerInput<Lanes<W>> for LaneProfiles<'_, W> {
    #[inline]
    fn steer_at(&self, t: Lanes<W>) -> Lanes<W> {
        Lanes::from_fn(|k| self.0[k].steer_rad(t.lane(k)))
    }
}

/// A run's recorded signals at every sample i (t = i·h).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Signals {
    pub h: f64,
    /// Total speed V (constant), m/s.
    pub speed_mps: f64,
    pub vy_mps: Vec<f64>,
    pub yaw_rate_radps: Vec<f64>,
    /// a_y = V̇y + Vx·Ω, m/s².
    pub lateral_accel_mps2: Vec<f64>,
    /// δ (road wheel), rad.
    pub steer_rad: Vec<f64>,
}

impl Signals {
    fn sized(steps: usize, h: f64, v: f64) -> Self {
        let n = steps + 1;
        Signals {
            h,
            speed_mps: v,
            vy_mps: vec![0.0; n],
            yaw_rate_radps: vec![0.0; n],
            lateral_accel_mps2: vec![f64::NAN; n],
            steer_rad: vec![0.0; n],
        }
    }

    pub fn len(&self) -> usize {
        self.vy_mps.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vy_mps.is_empty()
    }

    pub fn t(&self, i: usize) -> f64 {
        i as f64 * self.h
    }

    /// Heading ψ = ∫Ω dt (trapezoid), rad.
    pub fn heading_rad(&self) -> Vec<f64> {
        let mut psi = vec![0.0; self.len()];
        for i in 1..self.len() {
            psi[i] = psi[i - 1] + 0.5 * self.h * (self.yaw_rate_radps[i - 1] + self.yaw_rate_radps[i]);
        }
        psi
    }

    /// Lateral position of the mass centre from the initial path, Y = ∫(Vx·sinψ + Vy·cosψ) dt
    /// (trapezoid), m.
    pub fn lateral_position_m(&self) -> Vec<f64> {
        let psi = self.heading_rad();
        let rate = |i: usize| {
            let vy = self.vy_mps[i];
            let vx = (self.speed_mps * self.speed_mps - vy * vy).sqrt();
            vx * psi[i].sin() + vy * psi[i].cos()
        };
        let mut y = vec![0.0; self.len()];
        for i in 1..self.len() {
            y[i] = y[i - 1] + 0.5 * self.h * (rate(i - 1) + rate(i));
        }
        y
    }

    /// Linear interpolation of `x` at time `t` (None outside the run).
    pub fn at(&self, x: &[f64], t: f64) -> Option<f64> {
        let u = t / self.h;
        let i = u.floor();
        if !(i >= 0.0) || i as usize + 1 >= x.len() {
            return (t >= 0.0 && (u - (x.len() - 1) as f64).abs() < 1e-9).then(|| x[x.len() - 1]);
        }
        let i = i as usize;
        let f = u - i as f64;
        Some(x[i] + f * (x[i + 1] - x[i]))
    }
}

/// Records each lane's samples and the a_y of each sample's evaluation.
struct Record<'a> {
    lanes: &'a mut [Signals],
}

impl<R: Real> Observer<R> for Record<'_> {
    const WANTS_EVALUATIONS: bool = true;
    #[inline]
    fn sample(&mut self, i: usize, vy: R, yaw_rate: R) {
        for (k, s) in self.lanes.iter_mut().enumerate() {
            s.vy_mps[i] = vy.lane(k);
            s.yaw_rate_radps[i] = yaw_rate.lane(k);
        }
    }
    #[inline]
    fn evaluation(&mut self, i: usize, e: &Evaluation<R>) {
        for (k, s) in self.lanes.iter_mut().enumerate() {
            if let Some(x) = s.lateral_accel_mps2.get_mut(i) {
                *x = e.vy_dot_mps2.lane(k) + e.forward_speed_mps.lane(k) * s.yaw_rate_radps[i];
                s.steer_rad[i] = e.steer_rad.lane(k);
            }
        }
    }
}

/// A maneuver run's result: status and step-response data as today, the handling metrics.
#[derive(Clone, Debug, PartialEq)]
pub struct ManeuverOutcome {
    pub outcome: RunOutcome,
    pub metrics: HandlingMetrics,
}

/// Road-wheel amplitude of a run, deg: the sine with dwell's from the slowly increasing steer when
/// the maneuver says so (with the SIS result), otherwise `steer_deg`.
fn amplitude(maneuver: &Maneuver, p: &Params, model: &ModelConfig) -> (f64, Option<f64>) {
    if maneuver.kind == ManeuverKind::SineWithDwell && maneuver.amplitude_from_sis {
        let a_sw = slowly_increasing_steer_deg(p, model);
        (a_sw.map_or(f64::NAN, |a| p.amplitude_scale * a / p.steering_ratio), a_sw)
    } else {
        (p.steer_deg, None)
    }
}

/// FMVSS 126 S5.1.1 on the model: steering-wheel angle (deg) at 0.3 g from a linear fit of the
/// angle over a_y in 0.1–0.375 g, the steering wheel turning at 13.5 °/s (None if 0.375 g is not
/// reached in [`SIS_DURATION_S`]).
pub fn slowly_increasing_steer_deg(p: &Params, model: &ModelConfig) -> Option<f64> {
    let mut q = *p;
    q.steer_rate_degps = SIS_STEERING_WHEEL_RATE_DEGPS / p.steering_ratio;
    q.steer_deg = 89.0;
    q.duration_s = whole_steps(SIS_DURATION_S, p.step_s);
    let ramp = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
    let (_, sig) = run_signals(&q, model, &ramp, q.steer_deg).ok()?;
    let (lo, hi) = (SIS_FIT_RANGE_G.0 * GRAVITY_MPS2, SIS_FIT_RANGE_G.1 * GRAVITY_MPS2);
    let end = sig.lateral_accel_mps2.iter().position(|a| !(a.abs() < hi))?;
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for i in 0..end {
        let a = sig.lateral_accel_mps2[i].abs();
        if a >= lo {
            xs.push(a);
            ys.push(p.steering_ratio * sig.steer_rad[i].to_degrees());
        }
    }
    let (slope, icept) = line_fit(&xs, &ys)?;
    Some(icept + slope * 0.3 * GRAVITY_MPS2)
}

/// Least-squares line y = slope·x + intercept.
fn line_fit(x: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    let n = x.len() as f64;
    if x.len() < 2 {
        return None;
    }
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    (sxx > 0.0).then(|| (sxy / sxx, my - sxy / sxx * mx))
}

/// Integrates one run of `maneuver` and returns its outcome (step-response data from the same
/// accumulator the step steer uses) and its signals.
pub fn run_signals(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
    amplitude_deg: f64,
) -> Result<(RunOutcome, Signals), SimulateError> {
    let (steps, h) = run_grid(p)?;
    let mut sig = [Signals::sized(steps, h, p.speed_mps)];
    let vehicle = Vehicle::<f64>::new(|_| *p);
    let profile = SteerProfile::new(maneuver, p, amplitude_deg);
    let flags = integrate_steered(&vehicle, model.physics(), steps, h, &mut Record { lanes: &mut sig }, &profile);
    let [sig] = sig;
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h);
    let outcome = finish(flags_outcome(&flags, h), &sig, &mut acc, maneuver.kind);
    Ok((outcome, sig))
}

fn flags_outcome(flags: &super::integrator::Flags<f64>, h: f64) -> (RunStatus, Option<f64>) {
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
        super::ResponseData::missing()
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
    let (amp, sis) = amplitude(maneuver, p, model);
    let (outcome, sig) = run_signals(p, model, maneuver, amp)?;
    let metrics = HandlingMetrics::of(maneuver.kind, p, amp, sis, &outcome, &sig);
    Ok(ManeuverOutcome { outcome, metrics })
}

/// One run of `maneuver` with its signals.
pub fn simulate_maneuver_traced(
    p: &Params,
    model: &ModelConfig,
    maneuver: &Maneuver,
) -> Result<(ManeuverOutcome, Signals), SimulateError> {
    let (amp, sis) = amplitude(maneuver, p, model);
    let (outcome, sig) = run_signals(p, model, maneuver, amp)?;
    let metrics = HandlingMetrics::of(maneuver.kind, p, amp, sis, &outcome, &sig);
    Ok((ManeuverOutcome { outcome, metrics }, sig))
}

/// W runs sharing the model and the step count in lock-step; lane k gives bit for bit what
/// [`simulate_maneuver`] gives for `params[k]` (`fma`: FMA-corrected division by shared reciprocals).
#[inline(always)]
pub fn simulate_maneuver_lanes<const W: usize>(
    params: &[Params; W],
    model: &ModelConfig,
    maneuver: &Maneuver,
    steps: usize,
    fma: bool,
) -> [ManeuverOutcome; W] {
    let amps: [(f64, Option<f64>); W] = std::array::from_fn(|k| amplitude(maneuver, &params[k], model));
    let h = Lanes::<W>::from_fn(|k| params[k].duration_s / steps as f64);
    let mut sig: Vec<Signals> = (0..W).map(|k| Signals::sized(steps, h.lane(k), params[k].speed_mps)).collect();
    let vehicle = Vehicle::<Lanes<W>>::new(|k| params[k]).with_fma_division(fma);
    let profiles = LaneProfiles(std::array::from_fn(|k| SteerProfile::new(maneuver, &params[k], amps[k].0)));
    let flags = integrate_steered(&vehicle, model.physics(), steps, h, &mut Record { lanes: &mut sig }, &profiles);
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h.lane(0));
    std::array::from_fn(|k| {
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
        let metrics = HandlingMetrics::of(maneuver.kind, &params[k], amps[k].0, amps[k].1, &outcome, s);
        ManeuverOutcome { outcome, metrics }
    })
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
fn lanes16_avx512(p: &[Params; 16], model: &ModelConfig, m: &Maneuver, steps: usize) -> [ManeuverOutcome; 16] {
    simulate_maneuver_lanes::<16>(p, model, m, steps, super::batch::has_fma())
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn lanes8_avx2_fma(p: &[Params; 8], model: &ModelConfig, m: &Maneuver, steps: usize) -> [ManeuverOutcome; 8] {
    simulate_maneuver_lanes::<8>(p, model, m, steps, super::batch::has_fma())
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lanes4_avx2(p: &[Params; 4], model: &ModelConfig, m: &Maneuver, steps: usize) -> [ManeuverOutcome; 4] {
    simulate_maneuver_lanes::<4>(p, model, m, steps, false)
}

fn lanes4_portable(p: &[Params; 4], model: &ModelConfig, m: &Maneuver, steps: usize) -> [ManeuverOutcome; 4] {
    simulate_maneuver_lanes::<4>(p, model, m, steps, cfg!(target_feature = "fma"))
}

/// Simulates `points` through `maneuver` on `engine`, outcomes in the points' order. A maneuver's
/// duration may differ from run to run (a sine's settling time), so runs are grouped by step count
/// and each group runs in lock-step batches at the engine's width; the rest run one by one.
pub fn simulate_many_maneuvers(
    points: &[Params],
    model: &ModelConfig,
    maneuver: &Maneuver,
    engine: super::Engine,
) -> Vec<ManeuverOutcome> {
    use super::Engine;
    let engine = engine.resolve();
    let w = engine.lanes();
    let grid: Vec<(usize, u64)> = points
        .iter()
        .map(|p| run_grid(p).map(|(n, h)| (n, h.to_bits())).expect("validated parameters have whole step counts"))
        .collect();
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by_key(|&i| grid[i]);
    let mut out: Vec<Option<ManeuverOutcome>> = vec![None; points.len()];
    for group in order.chunk_by(|&i, &j| grid[i] == grid[j]) {
        let steps = grid[group[0]].0;
        let whole = if w > 1 { group.len() / w * w } else { 0 };
        for idx in group[..whole].chunks(w) {
            let batch: Vec<Params> = idx.iter().map(|&i| points[i]).collect();
            let results: Vec<ManeuverOutcome> = match engine {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `resolve` chose this path only after detecting AVX-512F/DQ and FMA at run time.
                Engine::Avx512 => {
                    unsafe { lanes16_avx512(batch[..].try_into().expect("16"), model, maneuver, steps) }.into()
                }
                #[cfg(target_arch = "x86_64")]
                // SAFETY: AVX2 was detected by `resolve`, FMA by `lanes` (which gives 8 only with it).
                Engine::Avx2 if w == 8 => {
                    unsafe { lanes8_avx2_fma(batch[..].try_into().expect("8"), model, maneuver, steps) }.into()
                }
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `resolve` chose this path only after detecting AVX2 at run time.
                Engine::Avx2 => unsafe { lanes4_avx2(batch[..].try_into().expect("4"), model, maneuver, steps) }.into(),
                _ => lanes4_portable(batch[..].try_into().expect("4"), model, maneuver, steps).into(),
            };
            for (&i, r) in idx.iter().zip(results) {
                out[i] = Some(r);
            }
        }
        for &i in &group[whole..] {
            out[i] = Some(simulate_maneuver(&points[i], model, maneuver).expect("validated parameters"));
        }
    }
    out.into_iter().map(|o| o.expect("every run simulated")).collect()
}

// ---------------------------------------------------------------- metrics

/// One handling metric: a column of a maneuver study's runs table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum HandlingMetric {
    /// ISO 7401: time from 50 % of the steer to 90 % of the steady a_y, s.
    LateralAccelResponseTime,
    /// ISO 7401: time from 50 % of the steer to the yaw-rate peak, s.
    YawRatePeakResponseTime,
    /// Ω_ss/δ, (rad/s)/rad.
    SteadyYawRateGain,
    /// a_y,ss/δ, (m/s²)/rad.
    SteadyLateralAccelGain,
    /// TB = yaw-rate peak response time × steady sideslip angle β_ss, s·deg.
    TbFactor,
    /// |Ω̂/δ̂| at the excitation frequency, (rad/s)/rad.
    YawRateGain,
    /// arg(Ω̂/δ̂), deg in (−180, 180].
    YawRatePhase,
    /// |â_y/δ̂|, (m/s²)/rad.
    LateralAccelGain,
    /// arg(â_y/δ̂), deg.
    LateralAccelPhase,
    /// K = dδ/da_y − l/V² (road wheel) over the linear range, rad/(m/s²).
    UndersteerGradientRadPerMps2,
    /// K in deg/g.
    UndersteerGradientDegPerG,
    /// √(l/K) for K > 0, m/s.
    CharacteristicSpeed,
    /// √(−l/K) for K < 0, m/s.
    CriticalSpeed,
    /// Largest |a_y| of the run, m/s².
    MaxLateralAccel,
    /// A: steering-wheel angle at 0.3 g of the slowly increasing steer, deg.
    SisSteerAt03g,
    /// The sine with dwell's road-wheel amplitude, deg.
    SineWithDwellAmplitude,
    /// Ω(T0 + 1 s)/ψ̇Peak.
    YawRateRatio1s,
    /// Ω(T0 + 1.75 s)/ψ̇Peak.
    YawRateRatio175s,
    /// Lateral displacement of the mass centre 1.07 s after the beginning of steer, toward the
    /// initial steer, m.
    LateralDisplacement,
    /// 1 when both yaw-rate ratios and the displacement meet FMVSS 126's limits, else 0.
    SineWithDwellPass,
}

impl HandlingMetric {
    pub const ALL: [HandlingMetric; 20] = [
        HandlingMetric::LateralAccelResponseTime,
        HandlingMetric::YawRatePeakResponseTime,
        HandlingMetric::SteadyYawRateGain,
        HandlingMetric::SteadyLateralAccelGain,
        HandlingMetric::TbFactor,
        HandlingMetric::YawRateGain,
        HandlingMetric::YawRatePhase,
        HandlingMetric::LateralAccelGain,
        HandlingMetric::LateralAccelPhase,
        HandlingMetric::UndersteerGradientRadPerMps2,
        HandlingMetric::UndersteerGradientDegPerG,
        HandlingMetric::CharacteristicSpeed,
        HandlingMetric::CriticalSpeed,
        HandlingMetric::MaxLateralAccel,
        HandlingMetric::SisSteerAt03g,
        HandlingMetric::SineWithDwellAmplitude,
        HandlingMetric::YawRateRatio1s,
        HandlingMetric::YawRateRatio175s,
        HandlingMetric::LateralDisplacement,
        HandlingMetric::SineWithDwellPass,
    ];

    /// The runs-table column.
    pub fn name(self) -> &'static str {
        match self {
            HandlingMetric::LateralAccelResponseTime => "lateral_accel_response_time_s",
            HandlingMetric::YawRatePeakResponseTime => "yaw_rate_peak_response_time_s",
            HandlingMetric::SteadyYawRateGain => "steady_yaw_rate_gain",
            HandlingMetric::SteadyLateralAccelGain => "steady_lateral_accel_gain",
            HandlingMetric::TbFactor => "tb_factor_s_deg",
            HandlingMetric::YawRateGain => "yaw_rate_gain",
            HandlingMetric::YawRatePhase => "yaw_rate_phase_deg",
            HandlingMetric::LateralAccelGain => "lateral_accel_gain",
            HandlingMetric::LateralAccelPhase => "lateral_accel_phase_deg",
            HandlingMetric::UndersteerGradientRadPerMps2 => "understeer_gradient_rad_per_mps2",
            HandlingMetric::UndersteerGradientDegPerG => "understeer_gradient_deg_per_g",
            HandlingMetric::CharacteristicSpeed => "characteristic_speed_mps",
            HandlingMetric::CriticalSpeed => "critical_speed_mps",
            HandlingMetric::MaxLateralAccel => "max_lateral_accel_mps2",
            HandlingMetric::SisSteerAt03g => "sis_steer_at_0_3g_deg",
            HandlingMetric::SineWithDwellAmplitude => "sine_with_dwell_amplitude_deg",
            HandlingMetric::YawRateRatio1s => "yaw_rate_ratio_1s",
            HandlingMetric::YawRateRatio175s => "yaw_rate_ratio_1_75s",
            HandlingMetric::LateralDisplacement => "lateral_displacement_m",
            HandlingMetric::SineWithDwellPass => "sine_with_dwell_pass",
        }
    }

    pub fn parse(name: &str) -> Option<HandlingMetric> {
        let n = name.trim().to_ascii_lowercase();
        HandlingMetric::ALL.into_iter().find(|m| m.name() == n)
    }

    /// The maneuver kinds that define this metric.
    pub fn kinds(self) -> Vec<ManeuverKind> {
        ManeuverKind::ALL.into_iter().filter(|k| k.metrics().contains(&self)).collect()
    }
}

/// The handling metrics of one run, indexed like [`HandlingMetric::ALL`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HandlingMetrics(pub [Option<f64>; 20]);

impl HandlingMetrics {
    pub fn get(&self, m: HandlingMetric) -> Option<f64> {
        self.0[m as usize]
    }

    fn set(&mut self, m: HandlingMetric, v: Option<f64>) {
        self.0[m as usize] = v.filter(|x| x.is_finite());
    }

    /// The metrics of `kind` from a run's signals (all null when the run is not finite).
    pub fn of(
        kind: ManeuverKind,
        p: &Params,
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
        if outcome.status == RunStatus::NonFinite || sig.lateral_accel_mps2.iter().any(|x| !x.is_finite()) {
            return m;
        }
        let max_ay = sig.lateral_accel_mps2.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        match kind {
            ManeuverKind::StepSteer => step_metrics(&mut m, p, amplitude_deg, sig),
            ManeuverKind::RampSteer => {
                m.set(MaxLateralAccel, Some(max_ay));
                ramp_metrics(&mut m, p, sig);
            }
            ManeuverKind::SineSteer => sine_metrics(&mut m, p, sig),
            ManeuverKind::SineWithDwell => swd_metrics(&mut m, p, amplitude_deg, sig),
            ManeuverKind::SteerTable => m.set(MaxLateralAccel, Some(max_ay)),
        }
        m
    }
}

/// First time `x` reaches `level` (toward its sign) from `from`, interpolated, s.
fn first_reaching(sig: &Signals, x: &[f64], from: usize, level: f64) -> Option<f64> {
    let s = level.signum();
    (from.max(1)..x.len()).find(|&i| s * x[i] >= s * level).map(|i| {
        let (a, b) = (x[i - 1], x[i]);
        let f = if b != a { ((level - a) / (b - a)).clamp(0.0, 1.0) } else { 0.0 };
        sig.t(i - 1) + f * sig.h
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
    m.set(LateralAccelResponseTime, first_reaching(sig, &sig.lateral_accel_mps2, 0, 0.9 * ay_ss).map(|t| t - t50));
    // the yaw-rate peak: the largest value along the steady value's sign
    let s = w_ss.signum();
    let (ipk, wpk) =
        sig.yaw_rate_radps
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |b, (i, &w)| if s * w > b.1 { (i, s * w) } else { b });
    let peak = (wpk > s * w_ss && ipk < n).then(|| sig.t(ipk) - t50);
    m.set(YawRatePeakResponseTime, peak);
    let vx = (p.speed_mps * p.speed_mps - vy_ss * vy_ss).sqrt();
    let beta_deg = (vy_ss / vx).atan().to_degrees();
    m.set(TbFactor, peak.map(|t| t * beta_deg));
}

fn ramp_metrics(m: &mut HandlingMetrics, p: &Params, sig: &Signals) {
    use HandlingMetric::*;
    let lim = RAMP_LINEAR_LIMIT_G * GRAVITY_MPS2;
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for i in 0..sig.len() {
        let a = sig.lateral_accel_mps2[i];
        if sig.t(i) >= RAMP_SETTLE_S && a.abs() <= lim {
            xs.push(a);
            ys.push(sig.steer_rad[i]);
        }
    }
    if xs.len() < 10 {
        return;
    }
    let Some((slope, _)) = line_fit(&xs, &ys) else { return };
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
pub fn first_harmonics<const N: usize>(
    sig: &Signals,
    xs: [&[f64]; N],
    range: std::ops::Range<usize>,
    omega: f64,
) -> [Option<(f64, f64)>; N] {
    // normal equations of x = c + a·sin ωt + b·cos ωt
    let mut n = [[0.0f64; 3]; 3];
    let mut r = [[0.0f64; 3]; N];
    for i in range {
        let (sin, cos) = (omega * sig.t(i)).sin_cos();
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
    r.map(|rs| {
        let sol = lu.solve(&nalgebra::Vector3::new(rs[0], rs[1], rs[2]))?;
        let (a, b) = (sol[1], sol[2]);
        Some(((a * a + b * b).sqrt(), b.atan2(a)))
    })
}

/// An angle in degrees wrapped into (−180, 180].
pub fn wrap_deg(x: f64) -> f64 {
    let y = x - 360.0 * (x / 360.0).round();
    if y <= -180.0 {
        y + 360.0
    } else {
        y
    }
}

/// The settled fit window of a sine steer: whole periods from [`sine_settle_s`] to the run's end.
pub fn sine_window(p: &Params, sig: &Signals) -> Option<std::ops::Range<usize>> {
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

/// FMVSS 126 S5.2.3–S5.2.4 limits: yaw-rate ratios at 1 s and 1.75 s, and the lateral displacement
/// (1.83 m, or 1.52 m above 3,500 kg).
pub const SWD_LIMITS: (f64, f64) = (0.35, 0.20);
pub fn swd_displacement_limit_m(mass_kg: f64) -> f64 {
    if mass_kg > 3500.0 {
        1.52
    } else {
        1.83
    }
}

fn swd_metrics(m: &mut HandlingMetrics, p: &Params, amplitude_deg: f64, sig: &Signals) {
    use HandlingMetric::*;
    let s = amplitude_deg.signum();
    let w = &sig.yaw_rate_radps;
    // ψ̇Peak: the first local extremum of Ω, of the second lobe's sign, after the steer reverses
    let reverse = ((0.5 / p.frequency_hz) / sig.h).ceil() as usize;
    let peak = (reverse.max(1)..w.len() - 1)
        .find(|&i| -s * w[i] > 0.0 && -s * w[i] >= -s * w[i - 1] && -s * w[i] > -s * w[i + 1])
        .map(|i| w[i]);
    let t0 = swd_completion_s(p);
    let ratio = |dt: f64| Some(sig.at(w, t0 + dt)? / peak?);
    let (r1, r2) = (ratio(SWD_CHECK_TIMES_S.0), ratio(SWD_CHECK_TIMES_S.1));
    m.set(YawRateRatio1s, r1);
    m.set(YawRateRatio175s, r2);
    let y = sig.lateral_position_m();
    let disp = sig.at(&y, SWD_DISPLACEMENT_TIME_S).map(|d| s * d);
    m.set(LateralDisplacement, disp);
    if let (Some(r1), Some(r2), Some(d)) = (r1, r2, disp) {
        let pass = r1 <= SWD_LIMITS.0 && r2 <= SWD_LIMITS.1 && d >= swd_displacement_limit_m(p.mass_kg);
        m.set(SineWithDwellPass, Some(if pass { 1.0 } else { 0.0 }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::{bicycle, understeer_gradient};
    use crate::{Formulation, Integrator, MetricsDef, Preset, TireModel};

    const CORRECTED_RK4: ModelConfig = ModelConfig {
        formulation: Formulation::Corrected,
        tire: TireModel::Piecewise,
        integrator: Integrator::Rk4,
        metrics: MetricsDef::Thesis,
    };

    fn sine(preset: Preset, f: f64) -> Params {
        let mut p = preset.params();
        p.steer_deg = 0.2;
        p.frequency_hz = f;
        let m = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
        p.duration_s = m.default_duration_s(&p).unwrap();
        p
    }

    #[test]
    fn sine_steer_gain_and_phase_match_the_bicycle_model() {
        let m = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
        let mut worst = (0.0f64, 0.0f64);
        for preset in Preset::ALL {
            for f in [0.2, 0.5, 1.0, 2.0, 3.0] {
                let p = sine(preset, f);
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
                    assert!(eg.abs() < 0.01 && ep.abs() < 1.0, "{preset} {f} Hz: gain {eg:e}, phase {ep} deg");
                }
            }
        }
        eprintln!("worst gain error {:e}, phase error {} deg", worst.0, worst.1);
    }

    #[test]
    fn ramp_steer_understeer_gradient_matches_k() {
        let m = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
        for preset in Preset::ALL {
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
}

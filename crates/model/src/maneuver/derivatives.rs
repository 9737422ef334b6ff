//! Exact derivatives of a run's time responses: the same integrator and metrics computed with
//! dual numbers ([`Dual`]) seeded on chosen parameters, so each response that is smooth in the
//! parameters carries ∂y/∂p. Definitions that pick a sample by a comparison and report its time
//! (the printed code's times, the yaw-rate peak time, the TB factor) are step functions of the
//! parameters and get none; nor does the sine with dwell's pass/fail verdict.

use super::handling::{
    first_reaching, line_fit, ramp_power, ramp_rows, sine_coefficients, sine_window, swd_commanded_amplitude_deg,
    swd_final_amplitude_deg, swd_peak_index, HandlingMetrics, RAMP_FIT_COLUMNS,
};
use super::run::amplitude;
use super::run::{sis_fit_rows, sis_params};
use super::signals::Signals;
use super::steer::{swd_completion_s, SWD_CHECK_TIMES_S, SWD_DISPLACEMENT_TIME_S};
use super::steer::{Maneuver, ManeuverKind, SteerProfile};
#[cfg(target_arch = "x86_64")]
use crate::batch::has_avx2_and_fma;
use crate::dual::{seeded_getter, Dual};
use crate::dynamics::Vehicle;
use crate::integrator::{integrate_steered, Evaluation, Flags, Observer, SteerInput};
use crate::lanes::Real;
use crate::metrics::{iso_series, steady_index, MetricsAccumulator, MetricsDef};
use crate::params::{Param, Params, GRAVITY_MPS2};
use crate::pose::Pose;
use crate::response::{HandlingMetric, Response, ResponseData};
use crate::simulate::{outcome_of_flags, run_grid, supported, ModelConfig, RunOutcome, RunStatus, SimulateError};
use crate::trim::{straight_running_modes_seeded, SeededModes, CHUNK};
use std::cell::Cell;

/// One response of a run: its value and ∂y/∂p for each of the parameters asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct ResponseDerivatives {
    pub response: Response,
    pub value: f64,
    /// In the parameters' order; None where the response is a step function of the parameters.
    pub derivatives: Option<Vec<f64>>,
}

/// A run's status and every response it has, with their derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct RunDerivatives {
    pub status: RunStatus,
    pub responses: Vec<ResponseDerivatives>,
}

impl RunDerivatives {
    /// The entry of `response`, if the run has that response.
    pub fn get(&self, response: Response) -> Option<&ResponseDerivatives> {
        self.responses.iter().find(|r| r.response == response)
    }
}

/// Why a derivative cannot be taken.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum DerivativeError {
    #[error(transparent)]
    Simulate(#[from] SimulateError),
    /// The parameter shapes the input or the time grid, is not read as a number by the physics,
    /// or is read where it is not differentiable.
    #[error("no derivative with respect to `{param}`: {why}")]
    Parameter { param: Param, why: &'static str },
}

/// Parameters that shape the steer input's timing or the time grid: the responses are step
/// functions of them (sample indices move), or the input's shape does.
const INPUT_SHAPE: [Param; 7] = [
    Param::DurationS,
    Param::StepS,
    Param::FrequencyHz,
    Param::SteerRateDegps,
    Param::DwellS,
    Param::AmplitudeScale,
    Param::GrossVehicleWeightRatingKg,
];

const STEER_NOT_PROPORTIONAL: &str = "the steer is proportional to it only for a held step and a sine steer";

/// Why no run of `maneuver` (None: [`crate::simulate`]'s step) has derivatives with respect to
/// `param`, whatever its parameters: the input's timing and the time grid move sample indices,
/// and only a held step's and a sine's steer is proportional to `steer_deg`.
pub fn derivative_refusal(param: Param, maneuver: Option<ManeuverKind>) -> Option<&'static str> {
    if INPUT_SHAPE.contains(&param) {
        return Some("it shapes the steer input's timing or the time grid, so the responses are step functions of it");
    }
    if param == Param::SteeringRatio && maneuver == Some(ManeuverKind::SineWithDwell) {
        return Some("it sets the slowly increasing steer's road-wheel rate, the input's timing");
    }
    let proportional = matches!(maneuver, None | Some(ManeuverKind::StepSteer | ManeuverKind::SineSteer));
    (param == Param::SteerDeg && !proportional).then_some(STEER_NOT_PROPORTIONAL)
}

/// The exact derivatives of the responses of one run of `p` with respect to `parameters`:
/// `maneuver` None is [`crate::simulate`]'s step (its response data), Some a maneuver run (its
/// step data for a step, and its handling metrics). Values are the dual run's, which equal the
/// `f64` run's to rounding (a dual's multiply-add is not fused).
pub fn response_derivatives(
    p: &Params,
    model: &ModelConfig,
    maneuver: Option<&Maneuver>,
    parameters: &[Param],
) -> Result<RunDerivatives, DerivativeError> {
    supported(p, model)?;
    let (steps, h) = run_grid(p)?;
    let plain = Maneuver::step_steer();
    let m = maneuver.unwrap_or(&plain);
    // the plain step holds δ from t = 0 whatever the rate
    let mut q = *p;
    if maneuver.is_none() {
        q.steer_rate_degps = 0.0;
    }
    let proportional = match m.kind {
        ManeuverKind::StepSteer => q.steer_rate_degps == 0.0,
        ManeuverKind::SineSteer => true,
        _ => false,
    };
    for &param in parameters {
        let refusal = derivative_refusal(param, maneuver.map(|m| m.kind));
        let why = refusal.or((param == Param::SteerDeg && !proportional).then_some(STEER_NOT_PROPORTIONAL));
        if let Some(why) = why {
            return Err(DerivativeError::Parameter { param, why });
        }
    }
    let (amp, sis) = amplitude(m, &q, model);
    let mut out: Option<RunDerivatives> = None;
    for (c, chunk) in parameters.chunks(CHUNK).enumerate() {
        let pass = Pass { p: &q, model, maneuver: m, plain: maneuver.is_none(), steps, h, amp, sis };
        // two directions fill one SSE register, four one AVX2 register; three ride in four
        // (AMD EPYC Zen 3, AVX2 build, 10 s step: 2.1x the run for two, 3.0x for three or four)
        let part = match chunk.len() {
            1 => pass.run_widest::<1>(chunk)?,
            2 => pass.run_widest::<2>(chunk)?,
            _ => pass.run_widest::<4>(chunk)?,
        };
        match &mut out {
            None => {
                let mut first = part;
                for r in &mut first.responses {
                    if let Some(d) = &mut r.derivatives {
                        d.resize(parameters.len(), f64::NAN);
                    }
                }
                out = Some(first);
            }
            Some(all) => {
                for (r, new) in all.responses.iter_mut().zip(part.responses) {
                    if let (Some(d), Some(nd)) = (&mut r.derivatives, new.derivatives) {
                        d[c * CHUNK..c * CHUNK + nd.len()].copy_from_slice(&nd);
                    }
                }
            }
        }
    }
    match out {
        Some(o) => Ok(o),
        // no parameters: the values alone
        None => Pass { p: &q, model, maneuver: m, plain: maneuver.is_none(), steps, h, amp, sis }.run::<1>(&[]),
    }
}

/// One dual pass over a run.
struct Pass<'a> {
    p: &'a Params,
    model: &'a ModelConfig,
    maneuver: &'a Maneuver,
    plain: bool,
    steps: usize,
    h: f64,
    amp: f64,
    sis: Option<f64>,
}

/// The vehicle with `chunk`'s derivatives seeded in its getters, or the parameter it cannot seed.
fn seeded_vehicle<const N: usize>(p: &Params, chunk: &[Param]) -> Result<Vehicle<Dual<f64, N>>, DerivativeError> {
    let read = Cell::new([false; N]);
    let not_affine = Cell::new([false; N]);
    let vehicle = Vehicle::from_getter(&|_| *p, |f: fn(&Params) -> f64| {
        let g = seeded_getter::<N>(p, chunk, f);
        read.set(std::array::from_fn(|j| read.get()[j] | g.read[j]));
        not_affine.set(std::array::from_fn(|j| not_affine.get()[j] | g.not_affine[j]));
        g.value
    });
    for (j, &param) in chunk.iter().enumerate() {
        if not_affine.get()[j] {
            return Err(DerivativeError::Parameter {
                param,
                why: "the physics reads it where it is not differentiable",
            });
        }
        if !read.get()[j] && param != Param::SteerDeg {
            return Err(DerivativeError::Parameter {
                param,
                why: "the physics does not read it as a number (e.g. a tire file's own data)",
            });
        }
    }
    Ok(vehicle)
}

/// The steer of a held step or a sine, δ(t) = A·shape(t), with A's derivatives: ∂δ/∂A = δ/A.
struct SeededSteer<'a, const N: usize> {
    profile: SteerProfile<'a>,
    amplitude_deg: Dual<f64, N>,
}

impl<const N: usize> SteerInput<Dual<f64, N>> for SeededSteer<'_, N> {
    #[inline(always)]
    fn steer_at(&self, t: Dual<f64, N>) -> Dual<f64, N> {
        let v = self.profile.steer_rad(t.re);
        let a = self.amplitude_deg.re;
        let per_deg = if a != 0.0 { v / a } else { 0.0 };
        Dual { re: v, du: self.amplitude_deg.du.map(|d| per_deg * d) }
    }
}

/// Every sample of the dual run: Vy, Ω, and a_y and δ of each sample's evaluation.
struct DualRecord<const N: usize> {
    vy: Vec<Dual<f64, N>>,
    yaw: Vec<Dual<f64, N>>,
    ay: Vec<Dual<f64, N>>,
    steer: Vec<Dual<f64, N>>,
    pose: Vec<Pose<Dual<f64, N>>>,
}

impl<const N: usize> Observer<Dual<f64, N>> for DualRecord<N> {
    const WANTS_EVALUATIONS: bool = true;
    const WANTS_POSE: bool = true;
    #[inline(always)]
    fn pose(&mut self, i: usize, pose: &Pose<Dual<f64, N>>) {
        self.pose[i] = *pose;
    }
    #[inline(always)]
    fn sample(&mut self, i: usize, vy: Dual<f64, N>, yaw_rate: Dual<f64, N>) {
        self.vy[i] = vy;
        self.yaw[i] = yaw_rate;
    }
    #[inline(always)]
    fn evaluation(&mut self, i: usize, e: &Evaluation<Dual<f64, N>>) {
        if i < self.ay.len() {
            // eq. 4.1's bracket, as the recorded signals compute it
            self.ay[i] = e.vy_dot_mps2 + e.forward_speed_mps * self.yaw[i];
            self.steer[i] = e.steer_rad;
        }
    }
}

fn values<const N: usize>(x: &[Dual<f64, N>]) -> Vec<f64> {
    x.iter().map(|d| d.re).collect()
}

/// A steer's amplitude (deg) with its derivatives, and a sine with dwell's A (steering wheel, deg).
struct Amplitude<const N: usize> {
    deg: Dual<f64, N>,
    sis_deg: Option<Dual<f64, N>>,
}

impl Pass<'_> {
    /// The run integrated in duals, the vehicle seeded on `chunk`, the steer's amplitude `amplitude_deg`.
    #[inline(always)]
    fn record<const N: usize>(
        &self,
        chunk: &[Param],
        amplitude_deg: Dual<f64, N>,
    ) -> Result<(Flags<Dual<f64, N>>, DualRecord<N>, Signals), DerivativeError> {
        type D<const N: usize> = Dual<f64, N>;
        let vehicle = seeded_vehicle::<N>(self.p, chunk)?;
        let steer = SeededSteer { profile: SteerProfile::new(self.maneuver, self.p, self.amp), amplitude_deg };
        let n = self.steps + 1;
        let zero = D::<N>::constant(0.0);
        let nan = D::<N>::constant(f64::NAN);
        let mut rec = DualRecord {
            vy: vec![zero; n],
            yaw: vec![zero; n],
            ay: vec![nan; n],
            steer: vec![zero; n],
            pose: vec![Pose::origin(); n],
        };
        let flags =
            integrate_steered(&vehicle, self.model.physics(), self.steps, D::<N>::constant(self.h), &mut rec, &steer);
        let sig = Signals {
            h: self.h,
            speed_mps: self.p.speed_mps,
            vy_mps: values(&rec.vy),
            yaw_rate_radps: values(&rec.yaw),
            lateral_accel_mps2: values(&rec.ay),
            steer_rad: values(&rec.steer),
            longitudinal_position_m: rec.pose.iter().map(|p| p.x_m.re).collect(),
            lateral_position_m: rec.pose.iter().map(|p| p.y_m.re).collect(),
            heading_rad: rec.pose.iter().map(|p| p.heading_rad.re).collect(),
        };
        Ok((flags, rec, sig))
    }

    /// The steer's amplitude as [`amplitude`] finds it, with its derivatives: `steer_deg`, or a
    /// sine with dwell's from the slowly increasing steer integrated in duals and its line fit.
    fn seeded_amplitude<const N: usize>(&self, chunk: &[Param]) -> Result<Amplitude<N>, DerivativeError> {
        if !(self.maneuver.kind == ManeuverKind::SineWithDwell && self.maneuver.amplitude_from_sis) {
            return Ok(Amplitude { deg: seeded_param(self.p, chunk, Param::SteerDeg), sis_deg: None });
        }
        let s = Dual::<f64, N>::splat;
        let q = sis_params(self.p);
        let (steps, h) = run_grid(&q)?;
        let ramp = Maneuver { kind: ManeuverKind::RampSteer, ..Maneuver::default() };
        let sis = Pass { p: &q, maneuver: &ramp, plain: true, steps, h, amp: q.steer_deg, sis: None, ..*self };
        let (_, rec, sig) = sis.record(chunk, Dual::constant(q.steer_deg))?;
        let sis_deg = sis_fit_rows(&sig.lateral_accel_mps2).and_then(|rows| {
            let xs: Vec<_> = rows.iter().map(|&i| rec.ay[i].abs()).collect();
            let deg = s(self.p.steering_ratio * 180.0 / std::f64::consts::PI);
            let ys: Vec<_> = rows.iter().map(|&i| deg * rec.steer[i]).collect();
            let (slope, icept) = line_fit(&xs, &ys)?;
            Some(icept + slope * s(0.3 * GRAVITY_MPS2))
        });
        let deg = match sis_deg {
            Some(a) => {
                let scale = self.p.amplitude_scale;
                let commanded = swd_commanded_amplitude_deg(scale, a.re);
                let per_a = commanded_amplitude_slope(scale, a.re);
                Dual { re: commanded, du: a.du.map(|d| per_a * d) } / s(self.p.steering_ratio)
            }
            None => s(f64::NAN),
        };
        Ok(Amplitude { deg, sis_deg })
    }

    /// [`Pass::run`] compiled for AVX2 and FMA where the CPU has them, as built elsewhere: four
    /// derivative parts fill one register there, and the operations (none fused that was not) and
    /// so the bits are the same.
    fn run_widest<const N: usize>(&self, chunk: &[Param]) -> Result<RunDerivatives, DerivativeError> {
        #[cfg(target_arch = "x86_64")]
        if has_avx2_and_fma() {
            // SAFETY: the CPU has both features
            return unsafe { self.run_avx2::<N>(chunk) };
        }
        self.run::<N>(chunk)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn run_avx2<const N: usize>(&self, chunk: &[Param]) -> Result<RunDerivatives, DerivativeError> {
        self.run::<N>(chunk)
    }

    #[inline(always)]
    fn run<const N: usize>(&self, chunk: &[Param]) -> Result<RunDerivatives, DerivativeError> {
        type D<const N: usize> = Dual<f64, N>;
        let p = self.p;
        let amplitude = self.seeded_amplitude::<N>(chunk)?;
        let (flags, rec, sig) = self.record(chunk, amplitude.deg)?;
        let n = self.steps + 1;
        let (status, first) = flags_status(&flags, self.h);
        let step = self.maneuver.kind == ManeuverKind::StepSteer;
        let data = if status == RunStatus::NonFinite || !step {
            ResponseData::missing()
        } else {
            let mut acc = MetricsAccumulator::new(self.model.metrics, self.steps, self.h);
            for i in 0..n {
                acc.push(i, sig.vy_mps[i], sig.yaw_rate_radps[i]);
            }
            acc.finish()
        };
        let mut responses = Vec::new();
        let mut put = |response: Response, value: Option<f64>, d: Option<D<N>>| {
            if let Some(value) = value {
                let derivatives = d.filter(|d| d.is_finite()).map(|d| d.du[..chunk.len()].to_vec());
                responses.push(ResponseDerivatives { response, value, derivatives });
            }
        };
        if step && status != RunStatus::NonFinite {
            let duals = step_data_duals(self.model.metrics, self.steps, self.h, &rec);
            for (r, (v, d)) in Response::ALL.iter().zip(data.values().into_iter().zip(duals)) {
                put(*r, v, d);
            }
        }
        if !self.plain {
            let outcome = RunOutcome { status, status_time_s: first, response: data };
            let metrics = HandlingMetrics::of(self.maneuver.kind, p, self.model, self.amp, self.sis, &outcome, &sig);
            let finite = status != RunStatus::NonFinite && sig.lateral_accel_mps2.iter().all(|x| x.is_finite());
            let duals = if finite { self.metric_duals(&sig, &rec, &amplitude, chunk) } else { Vec::new() };
            for &metric in self.maneuver.kind.metrics() {
                let d = duals.iter().find(|(m, _)| *m == metric).map(|(_, d)| *d);
                put(Response::Handling(metric), metrics.get(metric), d);
            }
        }
        Ok(RunDerivatives { status, responses })
    }

    /// The handling metrics that are smooth in the parameters, as duals: a step's steady gains
    /// and a_y response time, a sine's gains and phases, a ramp's or a table's largest |a_y|.
    fn metric_duals<const N: usize>(
        &self,
        sig: &Signals,
        rec: &DualRecord<N>,
        amplitude: &Amplitude<N>,
        chunk: &[Param],
    ) -> Vec<(HandlingMetric, Dual<f64, N>)> {
        use HandlingMetric::*;
        let s = Dual::<f64, N>::splat;
        let amplitude_deg = amplitude.deg;
        match self.maneuver.kind {
            ManeuverKind::StepSteer => {
                let n = sig.len() - 1;
                let delta = amplitude_deg * s(std::f64::consts::PI / 180.0);
                let t50 =
                    if self.p.steer_rate_degps > 0.0 { self.amp.abs() / (2.0 * self.p.steer_rate_degps) } else { 0.0 };
                let mut out =
                    vec![(SteadyYawRateGain, rec.yaw[n] / delta), (SteadyLateralAccelGain, rec.ay[n] / delta)];
                if let Some(t) = first_reaching(&rec.ay, self.h, 0, s(0.9) * rec.ay[n]) {
                    out.push((LateralAccelResponseTime, t - s(t50)));
                }
                out
            }
            ManeuverKind::SineSteer => {
                let Some(win) = sine_window(self.p, sig) else { return Vec::new() };
                let omega = 2.0 * std::f64::consts::PI * self.p.frequency_hz;
                // each signal's values and then its derivative along each direction
                let series: Vec<Vec<f64>> = [&rec.steer, &rec.yaw, &rec.ay]
                    .iter()
                    .flat_map(|x| {
                        (0..=N).map(move |k| x.iter().map(|d| if k == 0 { d.re } else { d.du[k - 1] }).collect())
                    })
                    .collect();
                let refs: Vec<&[f64]> = series.iter().map(|v| v.as_slice()).collect();
                let c = sine_coefficients(self.h, &refs, win, omega);
                let phasor = |x: usize| -> Option<(Dual<f64, N>, Dual<f64, N>)> {
                    let part = |k: usize| c[x * (N + 1) + k];
                    let (a0, b0) = part(0)?;
                    let mut a = Dual::<f64, N>::constant(a0);
                    let mut b = Dual::<f64, N>::constant(b0);
                    for (k, (da, db)) in a.du.iter_mut().zip(b.du.iter_mut()).enumerate() {
                        (*da, *db) = part(k + 1)?;
                    }
                    // atan2(b, a): d = (a·db − b·da)/(a² + b²)
                    let r2 = a0 * a0 + b0 * b0;
                    let phase =
                        Dual { re: b0.atan2(a0), du: std::array::from_fn(|k| (a0 * b.du[k] - b0 * a.du[k]) / r2) };
                    Some(((a * a + b * b).sqrt(), phase))
                };
                let Some((ad, pd)) = phasor(0) else { return Vec::new() };
                let deg = s(180.0 / std::f64::consts::PI);
                let mut out = Vec::new();
                if let Some((a, ph)) = phasor(1) {
                    out.extend([(YawRateGain, a / ad), (YawRatePhase, (ph - pd) * deg)]);
                }
                if let Some((a, ph)) = phasor(2) {
                    out.extend([(LateralAccelGain, a / ad), (LateralAccelPhase, (ph - pd) * deg)]);
                }
                out
            }
            // the largest |a_y| sample's value: where the largest sample does not change with p
            // (all but isolated points), its derivative is that sample's
            ManeuverKind::RampSteer | ManeuverKind::SteerTable => {
                let largest = rec.ay.iter().copied().fold(s(0.0), |a, x| if x.re.abs() > a.re { x.abs() } else { a });
                let mut out = vec![(MaxLateralAccel, largest)];
                if self.maneuver.kind == ManeuverKind::RampSteer {
                    if let Some(k) = self.ramp_gradient(sig, rec, chunk) {
                        let l = seeded_param::<N>(self.p, chunk, Param::WheelbaseM);
                        out.push((UndersteerGradientRadPerMps2, k));
                        out.push((UndersteerGradientDegPerG, k * s(180.0 / std::f64::consts::PI * GRAVITY_MPS2)));
                        if k.re > 0.0 {
                            out.push((CharacteristicSpeed, (l / k).sqrt()));
                        } else if k.re < 0.0 {
                            out.push((CriticalSpeed, (-l / k).sqrt()));
                        }
                    }
                }
                out
            }
            ManeuverKind::SineWithDwell => {
                let mut out = vec![(SineWithDwellAmplitude, amplitude_deg)];
                out.extend(amplitude.sis_deg.map(|a| (SisSteerAt03g, a)));
                let sign = s(self.amp.signum());
                let t0 = swd_completion_s(self.p);
                if let Some(ipk) = swd_peak_index(self.p, self.amp, sig) {
                    for (metric, dt) in [(YawRateRatio1s, SWD_CHECK_TIMES_S.0), (YawRateRatio175s, SWD_CHECK_TIMES_S.1)]
                    {
                        out.extend(sig.at(&rec.yaw, t0 + dt).map(|w| (metric, w / rec.yaw[ipk])));
                    }
                }
                let y: Vec<_> = rec.pose.iter().map(|p| p.y_m).collect();
                out.extend(sig.at(&y, SWD_DISPLACEMENT_TIME_S).map(|d| (LateralDisplacement, sign * d)));
                out
            }
            _ => Vec::new(),
        }
    }
}

/// ∂/∂A of [`swd_commanded_amplitude_deg`]: `scale` where scale·A is commanded, ±6.5 where the
/// final run's 6.5·|A| caps it, 0 where 270° or 300° do.
fn commanded_amplitude_slope(scale: f64, a_deg: f64) -> f64 {
    let capped_at = 6.5 * a_deg.abs();
    if (scale * a_deg).abs() <= swd_final_amplitude_deg(a_deg) {
        scale
    } else if (270.0..=300.0).contains(&capped_at) {
        6.5 * a_deg.signum() * (scale * a_deg).signum()
    } else {
        0.0
    }
}

impl Pass<'_> {
    /// The ramp's K = dδ/da_y − l/V² as a dual: its fit ([`super::handling`]'s `ramp_slope`,
    /// δ on 1, a_y, a_y², a_y³ and straight running's two modes over the same samples) differentiated as a
    /// least-squares solution, dβ = X⁺(dy − dX·β) + (XᵀX)⁻¹dXᵀ(y − Xβ), the modes' columns
    /// moving with the eigenvalues' exact derivatives.
    fn ramp_gradient<const N: usize>(
        &self,
        sig: &Signals,
        rec: &DualRecord<N>,
        chunk: &[Param],
    ) -> Option<Dual<f64, N>> {
        use nalgebra::{DMatrix, DVector};
        let rows = ramp_rows(self.p, self.amp, sig)?;
        let modes = straight_running_modes_seeded(self.p, self.model, chunk);
        // column c of X at sample i as a dual: 1, a_y, the two modes of time t, a_y², a_y³
        let column = |c: usize, i: usize| -> Dual<f64, N> {
            let t = sig.t(i);
            let along = |d: &Dual<f64, CHUNK>, scale: f64| -> [f64; N] { std::array::from_fn(|j| scale * d.du[j]) };
            match (c, modes) {
                (0, _) => Dual::constant(1.0),
                (1, _) => rec.ay[i],
                (c, _) if c >= 4 => ramp_power(rec.ay[i], c),
                (_, SeededModes::Real(l)) => {
                    let e = (l[c - 2].re * t).exp();
                    Dual { re: e, du: along(&l[c - 2], t * e) }
                }
                (_, SeededModes::Oscillatory { decay, frequency }) => {
                    let grow = (decay.re * t).exp();
                    let (sin, cos) = (frequency.re * t).sin_cos();
                    // e^{σt}cos ωt and e^{σt}sin ωt, and their slopes in σ and ω
                    let (m, dm_dw) = if c == 2 { (grow * cos, -t * grow * sin) } else { (grow * sin, t * grow * cos) };
                    let (ds, dw) = (along(&decay, t * m), along(&frequency, dm_dw));
                    Dual { re: m, du: std::array::from_fn(|j| ds[j] + dw[j]) }
                }
            }
        };
        let cells: Vec<[Dual<f64, N>; RAMP_FIT_COLUMNS]> =
            rows.iter().map(|&i| std::array::from_fn(|c| column(c, i))).collect();
        let x = DMatrix::from_fn(rows.len(), RAMP_FIT_COLUMNS, |r, c| cells[r][c].re);
        let y = DVector::from_fn(rows.len(), |r, _| rec.steer[rows[r]].re);
        let svd = x.clone().svd(true, true);
        let beta = svd.solve(&y, 1e-15).ok()?;
        let residual = &y - &x * &beta;
        let vt = svd.v_t.as_ref()?;
        let mut slope = Dual::<f64, N>::constant(beta[1]);
        for j in 0..chunk.len() {
            let dx = DMatrix::from_fn(rows.len(), RAMP_FIT_COLUMNS, |r, c| cells[r][c].du[j]);
            let dy = DVector::from_fn(rows.len(), |r, _| rec.steer[rows[r]].du[j]);
            let moved = svd.solve(&(dy - &dx * &beta), 1e-15).ok()?;
            // (XᵀX)⁻¹g = V·Σ⁻²·Vᵀg over the singular values the solve keeps
            let g = vt * (dx.transpose() * &residual);
            let scaled = DVector::from_fn(RAMP_FIT_COLUMNS, |k, _| {
                let sv = svd.singular_values[k];
                if sv > 1e-15 {
                    g[k] / (sv * sv)
                } else {
                    0.0
                }
            });
            slope.du[j] = moved[1] + (vt.transpose() * scaled)[1];
        }
        let l = seeded_param::<N>(self.p, chunk, Param::WheelbaseM);
        let speed = seeded_param::<N>(self.p, chunk, Param::SpeedMps);
        Some(slope - l / (speed * speed))
    }
}

/// Parameter `q`'s value, seeded as a direction where `chunk` holds it.
fn seeded_param<const N: usize>(p: &Params, chunk: &[Param], q: Param) -> Dual<f64, N> {
    let mut d = Dual::constant(p.get(q));
    if let Some(j) = chunk.iter().position(|&c| c == q) {
        d.du[j] = 1.0;
    }
    d
}

fn flags_status<const N: usize>(flags: &Flags<Dual<f64, N>>, h: f64) -> (RunStatus, Option<f64>) {
    outcome_of_flags(
        (flags.non_finite, flags.first_non_finite.re),
        (flags.not_converged, flags.first_not_converged.re),
        (flags.two_wheel_lift, flags.first_two_wheel_lift.re),
        (flags.wheel_lift, flags.first_wheel_lift.re),
        h,
    )
}

/// The step-response data as duals, in [`Response::ALL`] order: under `iso7401` all of them
/// (crossings and the peak are interpolated); under `thesis` the steady values and the
/// peak/steady ratios (an extreme sample's value), its times being sample indices × h.
fn step_data_duals<const N: usize>(
    def: MetricsDef,
    steps: usize,
    h: f64,
    rec: &DualRecord<N>,
) -> [Option<Dual<f64, N>>; 10] {
    let ss = steady_index(def, steps);
    let (vy_ss, yaw_ss) = (rec.vy[ss], rec.yaw[ss]);
    let hundred = Dual::<f64, N>::splat(100.0);
    let one = Dual::<f64, N>::splat(1.0);
    let pct = |r: Option<Dual<f64, N>>| r.map(|r| hundred * (r - one));
    match def {
        MetricsDef::Iso7401 => {
            let (vy, yaw) = (iso_series(&rec.vy, h), iso_series(&rec.yaw, h));
            [Some(vy_ss), Some(yaw_ss), vy.0, yaw.0, vy.1, yaw.1, vy.2, yaw.2, pct(vy.2), pct(yaw.2)]
        }
        MetricsDef::Thesis => {
            // the printed extremes: Vy's along its steady sign, |Ω|'s largest, over the whole run
            let extreme = |x: &[Dual<f64, N>], along: f64, magnitude: bool| {
                let key = |d: &Dual<f64, N>| if magnitude { d.re.abs() } else { along * d.re };
                let best = x.iter().copied().fold(None::<Dual<f64, N>>, |b, d| match b {
                    Some(b) if key(&d) <= key(&b) => Some(b),
                    _ => Some(d),
                });
                best.map(|d| d.abs())
            };
            let ratio = |x: &[Dual<f64, N>], ss: Dual<f64, N>, magnitude: bool| {
                let e = if ss.re.is_finite() && ss.re != 0.0 { extreme(x, ss.re.signum(), magnitude) } else { None };
                e.map(|e| e / ss.abs())
            };
            let (rv, ry) = (ratio(&rec.vy, vy_ss, false), ratio(&rec.yaw, yaw_ss, true));
            [Some(vy_ss), Some(yaw_ss), None, None, None, None, rv, ry, pct(rv), pct(ry)]
        }
    }
}

#[cfg(test)]
mod tests;

//! The steer inputs δ(t) of the standard open-loop tests (ISO 7401 step and sine, ISO 4138
//! ramp, FMVSS 126 sine with dwell, a tabulated steer): the maneuver a study names, what it needs
//! of a run's parameters, and the profile each run follows.

// `!(x > 0.0)` is meant: it refuses NaN along with the out-of-range values
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::integrator::SteerInput;
use crate::lanes::{Lanes, Real};
use crate::linear::{bicycle, modes};
use crate::params::{Param, Params};
use crate::path::{Course, CourseKind, PathTable};
use crate::response::{HandlingMetric, Response};
use crate::simulate::ModelConfig;
use crate::Integrator;
use latdyn_core::Named;
use std::sync::Arc;

/// Which open-loop test a run performs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[strum(serialize_all = "snake_case")]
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
    /// No time history: the steady state solved directly (trim) at the speed and the steer,
    /// radius or lateral acceleration the maneuver fixes ([`SteadyFixed`]).
    SteadyState,
    /// Closed loop: the pure-pursuit driver follows a path table of (x, y) rows.
    PathFollowing,
    /// Closed loop: the driver through the ISO 3888-1 double lane change, cones and all.
    #[strum(serialize = "iso3888_1")]
    Iso3888_1,
    /// Closed loop: the driver through the ISO 3888-2 obstacle avoidance.
    #[strum(serialize = "iso3888_2")]
    Iso3888_2,
}

latdyn_core::named_by_strum!(ManeuverKind);

impl ManeuverKind {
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
            ManeuverKind::SteadyState => &[
                SteadySteer,
                SteadyLateralAccel,
                Sideslip,
                SteadyRadius,
                SteadyYawRateGain,
                SteadyLateralAccelGain,
                SlipAngleFl,
                SlipAngleFr,
                SlipAngleRr,
                SlipAngleRl,
                NormalLoadFl,
                NormalLoadFr,
                NormalLoadRr,
                NormalLoadRl,
                LateralForceFl,
                LateralForceFr,
                LateralForceRr,
                LateralForceRl,
                UndersteerGradientRadPerMps2,
                UndersteerGradientDegPerG,
                CharacteristicSpeed,
                CriticalSpeed,
                NaturalFrequency,
                DampingRatio,
                Stable,
            ],
            ManeuverKind::PathFollowing => &CLOSED_LOOP_METRICS[..6],
            ManeuverKind::Iso3888_1 | ManeuverKind::Iso3888_2 => &CLOSED_LOOP_METRICS,
        }
    }

    /// Whether a driver steers (the steer is a state, not an input).
    pub fn is_closed_loop(self) -> bool {
        matches!(self, ManeuverKind::PathFollowing | ManeuverKind::Iso3888_1 | ManeuverKind::Iso3888_2)
    }

    /// The ISO 3888 course of a built-in lane change.
    pub fn course(self) -> Option<CourseKind> {
        match self {
            ManeuverKind::Iso3888_1 => Some(CourseKind::Iso3888_1),
            ManeuverKind::Iso3888_2 => Some(CourseKind::Iso3888_2),
            _ => None,
        }
    }
}

/// A closed-loop run's metrics: the path's six, then the course's cones and verdict.
const CLOSED_LOOP_METRICS: [HandlingMetric; 9] = [
    HandlingMetric::MaxLateralAccel,
    HandlingMetric::MaxPathDeviation,
    HandlingMetric::MaxYawRate,
    HandlingMetric::MaxSideslip,
    HandlingMetric::MaxSteeringWheelAngle,
    HandlingMetric::MaxSteeringWheelRate,
    HandlingMetric::ConesHit,
    HandlingMetric::Passed,
    HandlingMetric::MaxPassingSpeed,
];

impl ManeuverKind {
    /// The step-response data a run of this kind writes (the others are null in its rows): all
    /// ten for the step, the steady Vy and Ω for a steady state.
    pub fn step_responses(self) -> &'static [Response] {
        match self {
            ManeuverKind::StepSteer => &Response::ALL,
            ManeuverKind::SteadyState => &[Response::SteadyVy, Response::SteadyYawRate],
            _ => &[],
        }
    }
}

impl HandlingMetric {
    /// The maneuver kinds that define this metric.
    pub fn kinds(self) -> Vec<ManeuverKind> {
        ManeuverKind::ALL.iter().copied().filter(|k| k.metrics().contains(&self)).collect()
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

/// What a `steady_state` maneuver holds besides the speed: the parameter its trim fixes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[strum(serialize_all = "snake_case")]
pub enum SteadyFixed {
    /// `steer_deg` as the road-wheel angle δ.
    #[default]
    RoadWheelAngle,
    /// `steer_deg` as the steering-wheel angle (δ = `steer_deg` / `steering_ratio`).
    SteeringWheelAngle,
    /// `radius_m`, the mass centre's path radius.
    Radius,
    /// `lateral_accel_mps2`, a_y = VxΩ.
    LateralAccel,
}

latdyn_core::named_by_strum!(SteadyFixed);

impl SteadyFixed {
    /// The parameter holding the fixed value.
    pub fn param(self) -> Param {
        match self {
            SteadyFixed::RoadWheelAngle | SteadyFixed::SteeringWheelAngle => Param::SteerDeg,
            SteadyFixed::Radius => Param::RadiusM,
            SteadyFixed::LateralAccel => Param::LateralAccelMps2,
        }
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
    /// `steady_state` only: what the trim holds besides the speed.
    pub fixed: SteadyFixed,
    /// `path_following` only: the path the driver follows.
    pub path: Option<Arc<PathTable>>,
    /// ISO 3888 kinds only: the speeds the highest passing speed is bisected over, if asked.
    pub passing_speed: Option<SpeedBracket>,
}

/// The bracket and resolution of a bisection over speed, m/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedBracket {
    pub from_mps: f64,
    pub to_mps: f64,
    pub resolution_mps: f64,
}

impl SpeedBracket {
    /// What is wrong with the bracket: 0 < from < to, 0 < resolution < to − from.
    pub fn problem(&self) -> Option<String> {
        let SpeedBracket { from_mps: lo, to_mps: hi, resolution_mps: res } = *self;
        let ok = lo > 0.0 && hi > lo && hi.is_finite() && res > 0.0 && res < hi - lo;
        (!ok).then(|| {
            format!("the passing-speed bracket from {lo} to {hi} m/s at a resolution of {res} m/s needs 0 < from < to and 0 < resolution < to - from")
        })
    }
}

/// FMVSS 126 S5.1.1: the slowly increasing steer's steering-wheel rate, deg/s.
pub(super) const SIS_STEERING_WHEEL_RATE_DEGPS: f64 = 13.5;
/// FMVSS 126: the lateral-acceleration range of the slowly increasing steer's linear fit, g.
pub(super) const SIS_FIT_RANGE_G: (f64, f64) = (0.1, 0.375);
/// Length of the simulated slowly increasing steer, s (at 13.5 °/s, 270° of steering wheel).
pub(super) const SIS_DURATION_S: f64 = 20.0;
/// Upper end of the ramp's fit range ("linear range"): |a_y| ≤ 0.1 g, where the piecewise tire
/// stays on its linear segment (ᾱ ≤ 0.2) for the presets.
pub(super) const RAMP_LINEAR_LIMIT_G: f64 = 0.1;
/// Default ramp rate (road wheel) when none is given, deg/s.
pub const DEFAULT_RAMP_RATE_DEGPS: f64 = 0.25;
/// Number of time constants a sine steer waits before its fit window opens.
pub(super) const SINE_SETTLE_TIME_CONSTANTS: f64 = 8.0;
/// Whole periods a default-length sine steer fits over.
pub(super) const SINE_FIT_PERIODS: f64 = 3.0;
/// FMVSS 126 S5.2: after completion of steer, the two yaw-rate check times, s.
pub(super) const SWD_CHECK_TIMES_S: (f64, f64) = (1.0, 1.75);
/// FMVSS 126 S5.2.3: lateral displacement measured 1.07 s after the beginning of steer.
pub(super) const SWD_DISPLACEMENT_TIME_S: f64 = 1.07;
/// How long a default-length sine with dwell runs past completion of steer, s.
pub(super) const SWD_AFTER_COMPLETION_S: f64 = 2.0;

/// The slowest time constant of the linear bicycle model of `p` (eq. 4.1's κ = 1), s: the
/// settling scale of a sine steer.
pub(super) fn time_constant_s(p: &Params) -> f64 {
    let m = modes(&bicycle(p, 1.0).a);
    let slowest = m.eigenvalues.iter().map(|e| e.re.abs()).fold(f64::INFINITY, f64::min);
    if slowest.is_finite() && slowest > 0.0 {
        1.0 / slowest
    } else {
        1.0
    }
}

/// Start of a sine steer's fit window: a whole number of periods ≥ the settling time, s.
pub(super) fn sine_settle_s(p: &Params) -> f64 {
    let period = 1.0 / p.frequency_hz;
    (SINE_SETTLE_TIME_CONSTANTS * time_constant_s(p) / period).ceil().max(1.0) * period
}

/// Completion of steer T0 of a sine with dwell: one period plus the dwell, s.
pub(super) fn swd_completion_s(p: &Params) -> f64 {
    1.0 / p.frequency_hz + p.dwell_s
}

/// Rounds `t` up to a whole number of steps of `h`.
pub(super) fn whole_steps(t: f64, h: f64) -> f64 {
    (t / h - 1e-9).ceil() * h
}

impl Maneuver {
    pub fn step_steer() -> Self {
        Maneuver::default()
    }

    /// The run length this maneuver needs when the study gives none, s (whole steps of `step_s`).
    pub fn default_duration_s(&self, p: &Params) -> Option<f64> {
        let t = match self.kind {
            ManeuverKind::StepSteer | ManeuverKind::SteadyState => return None,
            ManeuverKind::RampSteer => p.steer_deg.abs() / p.steer_rate_degps,
            ManeuverKind::SineSteer => sine_settle_s(p) + SINE_FIT_PERIODS / p.frequency_hz,
            ManeuverKind::SineWithDwell => swd_completion_s(p) + SWD_AFTER_COMPLETION_S,
            ManeuverKind::SteerTable => *self.table.as_ref()?.t_s.last()?,
            // the path's end, or until the body has left the course's last section
            ManeuverKind::PathFollowing => self.path.as_ref()?.end_m() / p.speed_mps,
            ManeuverKind::Iso3888_1 | ManeuverKind::Iso3888_2 => {
                (Course::new(self.kind.course()?, p.vehicle_width_m).end_m() + p.vehicle_length_m) / p.speed_mps
            }
        };
        Some(whole_steps(t, p.step_s))
    }

    /// Why `model` cannot run this maneuver: a driver needs the stage-by-stage `rk4`, and a
    /// `path_following` its path.
    pub fn refusal(&self, model: &ModelConfig) -> Option<String> {
        if self.kind == ManeuverKind::PathFollowing && self.path.is_none() {
            return Some("a path_following maneuver needs its path table".into());
        }
        (self.kind.is_closed_loop() && model.integrator == Integrator::Thesis).then(|| {
            format!(
                "the closed loop {} needs integrator rk4 (this model is {}): the printed integrator freezes its forces at each step's start and has no states for the pose or the driver's steer",
                self.kind.name(),
                model.label()
            )
        })
    }

    /// What is wrong with running `p` through this maneuver (parameter name, message).
    pub fn problems(&self, p: &Params) -> Vec<(Param, String)> {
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
            ManeuverKind::SteadyState if self.fixed == SteadyFixed::Radius && !(p.radius_m.abs() > 0.0) => {
                out.push((
                    Param::RadiusM,
                    format!("a steady_state at a fixed radius needs radius_m != 0 m (found {})", p.radius_m),
                ));
            }
            kind if kind.is_closed_loop() && p.relaxed() => {
                out.push((
                    Param::RelaxationLengthM,
                    format!("a {} run does not take lagged tires (relaxation length) yet", kind.name()),
                ));
            }
            kind => {
                if let Some(course) = kind.course().map(|c| Course::new(c, p.vehicle_width_m)) {
                    if p.vehicle_width_m >= course.narrowest_m() {
                        out.push((
                            Param::VehicleWidthM,
                            format!(
                                "vehicle_width_m = {} m does not fit the {} course's narrowest lane, {:.3} m",
                                p.vehicle_width_m,
                                kind.name(),
                                course.narrowest_m()
                            ),
                        ));
                    }
                }
            }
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
pub(super) struct SteerProfile<'a> {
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
    pub(super) fn new(maneuver: &'a Maneuver, p: &Params, amplitude_deg: f64) -> Self {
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
    pub(super) fn steer_deg(&self, t: f64) -> f64 {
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
            // a steady state is solved, not integrated: its profile is the fixed steer
            ManeuverKind::SteadyState => a,
            // a driver steers: no profile
            ManeuverKind::PathFollowing | ManeuverKind::Iso3888_1 | ManeuverKind::Iso3888_2 => 0.0,
        }
    }

    /// δ in radians at `t`, converted as the code converts the step (`Delta*pi/180`).
    #[inline]
    pub(super) fn steer_rad(&self, t: f64) -> f64 {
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
pub(super) struct LaneProfiles<'a, const W: usize>(pub(super) [SteerProfile<'a>; W]);

impl<const W: usize> SteerInput<Lanes<W>> for LaneProfiles<'_, W> {
    #[inline]
    fn steer_at(&self, t: Lanes<W>) -> Lanes<W> {
        Lanes::from_fn(|k| self.0[k].steer_rad(t.lane(k)))
    }
}

//! One run from parameters to status and response data, optionally with its time history.

use crate::dynamics::{Formulation, Vehicle};
use crate::integrator::{integrate, Evaluation, Flags, Integrator, Observer, Physics};
use crate::lanes::{Lanes, Real};
use crate::metrics::{LaneMetrics, MetricsAccumulator, MetricsDef};
use crate::params::Params;
use crate::response::ResponseData;
use crate::tire::TireModel;
use latdyn_core::Named;
use serde::{Deserialize, Serialize};

/// The four model choices of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ModelConfig {
    pub formulation: Formulation,
    pub tire: TireModel,
    pub integrator: Integrator,
    pub metrics: MetricsDef,
}

impl ModelConfig {
    /// Appendix B as printed, whole: what produced the dissertation's tables.
    pub const THESIS: ModelConfig = ModelConfig {
        formulation: Formulation::Thesis,
        tire: TireModel::Piecewise,
        integrator: Integrator::Thesis,
        metrics: MetricsDef::Thesis,
    };

    /// "formulation/tire/integrator/metrics", e.g. `corrected/piecewise/rk4/thesis`.
    pub fn label(&self) -> String {
        format!("{}/{}/{}/{}", self.formulation.name(), self.tire.name(), self.integrator.name(), self.metrics.name())
    }

    /// Why `p` cannot run under this model, if it cannot: a steering system (compliance, a
    /// steering-ratio table) needs the stage-consistent `rk4` load loop of eq. 4.1; the printed
    /// code (either `thesis`) freezes the forces from the step's start and steers the wheels by
    /// the constant ratio it was written with.
    pub fn refusal(&self, p: &Params) -> Option<String> {
        let solves = self.formulation == Formulation::Corrected && self.integrator == Integrator::Rk4;
        if solves {
            return None;
        }
        if p.relaxed() {
            return Some(format!(
                "the tires' relaxation length ({}) needs formulation corrected with integrator rk4 (this model is {}): the printed code freezes its tire forces at each step's start from the slip of that instant, and has no states for a lagged slip",
                relaxation_label(p),
                self.label()
            ));
        }
        if p.steering_compliance_deg_per_kn != 0.0 {
            return Some(format!(
                "steering_compliance_deg_per_kn = {} needs formulation corrected with integrator rk4 (this model is {}): the printed code has a rigid steering system",
                p.steering_compliance_deg_per_kn,
                self.label()
            ));
        }
        p.steering_ratio_table.map(|t| {
            format!(
                "the steering-ratio table {} needs formulation corrected with integrator rk4 (this model is {}): the printed code steers by a constant ratio",
                t.label(),
                self.label()
            )
        })
    }

    pub fn physics(&self) -> Physics {
        Physics { formulation: self.formulation, tire: self.tire, integrator: self.integrator }
    }
}

/// σ as a refusal names it: `relaxation_length_m = 0.5` or `relaxation_length: file`.
fn relaxation_label(p: &Params) -> String {
    if p.relaxation_from_file {
        "relaxation_length: file".to_string()
    } else {
        format!("relaxation_length_m = {}", p.relaxation_length_m)
    }
}

/// What happened in a run, mildest first: this order is the manifest's `runs_by_status` and the
/// order the valid names are listed in, so it stays as declared (a test pins it); `Ord` follows
/// it, the worst status the greatest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum RunStatus {
    Ok,
    /// Some wheel unloaded at some step.
    WheelLift,
    /// Both wheels of one side unloaded at some step (the code's "Discard result").
    TwoWheelLift,
    /// A `steady_state` run's demand lies beyond what the tires can hold: no steady state.
    BeyondLimit,
    /// The `rk4` load/acceleration loop did not converge at some stage (or a trim's Newton
    /// iteration its tolerance).
    NotConverged,
    /// NaN or ∞ appeared (e.g. a negative discriminant, |Vy| > V, a zero friction load).
    NonFinite,
}

latdyn_core::named_by_strum!(RunStatus);

impl RunStatus {
    fn from_flags(non_finite: bool, not_converged: bool, two_wheel: bool, wheel: bool) -> RunStatus {
        if non_finite {
            RunStatus::NonFinite
        } else if not_converged {
            RunStatus::NotConverged
        } else if two_wheel {
            RunStatus::TwoWheelLift
        } else if wheel {
            RunStatus::WheelLift
        } else {
            RunStatus::Ok
        }
    }
}

/// The result of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOutcome {
    pub status: RunStatus,
    /// Start of the first step at which the condition behind `status` appeared (None for `ok`).
    pub status_time_s: Option<f64>,
    pub response: ResponseData,
}

/// Parameters that cannot be integrated (no whole number of steps): refused before any run.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SimulateError {
    #[error("duration_s = {duration} is not a whole number (1 to 10^8) of step_s = {step}")]
    StepsNotWhole { duration: f64, step: f64 },
    /// A parameter the model cannot serve (see [`ModelConfig::refusal`]).
    #[error("{0}")]
    Unsupported(String),
}

/// [`ModelConfig::refusal`] as an error.
pub(crate) fn supported(params: &Params, model: &ModelConfig) -> Result<(), SimulateError> {
    model.refusal(params).map_or(Ok(()), |why| Err(SimulateError::Unsupported(why)))
}

/// Runs, number of steps N and step h = t/N (computed as the code does, `h=t/N`).
fn steps_and_h(p: &Params) -> Result<(usize, f64), SimulateError> {
    let n = p.steps().ok_or(SimulateError::StepsNotWhole { duration: p.duration_s, step: p.step_s })?;
    Ok((n, p.duration_s / n as f64))
}

struct Accumulate<'a>(&'a mut MetricsAccumulator);

impl Observer<f64> for Accumulate<'_> {
    #[inline(always)]
    fn sample(&mut self, i: usize, vy: f64, yaw_rate: f64) {
        self.0.push(i, vy, yaw_rate);
    }
}

/// The status of a run from its flags, and the step its condition first appeared at.
fn status_of(
    non_finite: (bool, f64),
    not_converged: (bool, f64),
    two_wheel: (bool, f64),
    wheel: (bool, f64),
) -> (RunStatus, Option<f64>) {
    let status = RunStatus::from_flags(non_finite.0, not_converged.0, two_wheel.0, wheel.0);
    let first = match status {
        RunStatus::NonFinite => Some(non_finite.1),
        RunStatus::NotConverged => Some(not_converged.1),
        RunStatus::TwoWheelLift => Some(two_wheel.1),
        RunStatus::WheelLift => Some(wheel.1),
        RunStatus::Ok | RunStatus::BeyondLimit => None,
    };
    (status, first)
}

/// [`status_of`] with the first step converted to a time (step × `h`), for the maneuver path.
pub(crate) fn outcome_of_flags(
    non_finite: (bool, f64),
    not_converged: (bool, f64),
    two_wheel: (bool, f64),
    wheel: (bool, f64),
    h: f64,
) -> (RunStatus, Option<f64>) {
    let (status, first) = status_of(non_finite, not_converged, two_wheel, wheel);
    (status, first.map(|step| step * h))
}

fn outcome(flags: &Flags<f64>, h: f64, acc: &MetricsAccumulator) -> RunOutcome {
    let (status, first) = status_of(
        (flags.non_finite, flags.first_non_finite),
        (flags.not_converged, flags.first_not_converged),
        (flags.two_wheel_lift, flags.first_two_wheel_lift),
        (flags.wheel_lift, flags.first_wheel_lift),
    );
    let response = if status == RunStatus::NonFinite { ResponseData::missing() } else { acc.finish() };
    RunOutcome { status, status_time_s: first.map(|step| step * h), response }
}

/// Simulates one run.
pub fn simulate(params: &Params, model: &ModelConfig) -> Result<RunOutcome, SimulateError> {
    supported(params, model)?;
    let (steps, h) = steps_and_h(params)?;
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h);
    Ok(simulate_into(params, model, steps, h, &mut acc))
}

/// Simulates one run reusing `acc` (already sized for `steps`, `h`).
pub(crate) fn simulate_into(
    params: &Params,
    model: &ModelConfig,
    steps: usize,
    h: f64,
    acc: &mut MetricsAccumulator,
) -> RunOutcome {
    acc.reset();
    let vehicle = Vehicle::<f64>::new(|_| *params);
    let flags = integrate(&vehicle, model.physics(), steps, h, &mut Accumulate(acc));
    outcome(&flags, h, acc)
}

/// One sample of a run's time history: the state and the wheels' evaluation at t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSample {
    pub t_s: f64,
    pub vy_mps: f64,
    pub yaw_rate_radps: f64,
    pub eval: Option<TraceEval>,
}

/// The evaluation at one sample: the integrator's forces and rates there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceEval {
    pub forward_speed_mps: f64,
    pub vy_dot_mps2: f64,
    pub yaw_accel_radps2: f64,
    pub load_transfer_accel_mps2: f64,
    pub normal_load_n: [f64; 4],
    pub friction: [f64; 4],
    pub normalized_slip: [f64; 4],
    pub normalized_force: [f64; 4],
    /// The lagged slip angles α′ = atan(tan α′) of the four wheels, rad, where the slip lags.
    pub lagged_slip_rad: Option<[f64; 4]>,
}

impl TraceSample {
    /// Lateral acceleration V̇y + Vx·Ω at this sample (eq. 4.1's bracket), m/s².
    pub fn lateral_accel_mps2(&self) -> Option<f64> {
        self.eval.map(|e| e.vy_dot_mps2 + e.forward_speed_mps * self.yaw_rate_radps)
    }
}

struct Trace<'a> {
    acc: &'a mut MetricsAccumulator,
    h: f64,
    out: &'a mut Vec<TraceSample>,
}

impl Observer<f64> for Trace<'_> {
    const WANTS_EVALUATIONS: bool = true;
    fn sample(&mut self, i: usize, vy: f64, yaw_rate: f64) {
        self.acc.push(i, vy, yaw_rate);
        self.out.push(TraceSample { t_s: i as f64 * self.h, vy_mps: vy, yaw_rate_radps: yaw_rate, eval: None });
    }
    fn evaluation(&mut self, i: usize, e: &Evaluation<f64>) {
        if let Some(s) = self.out.get_mut(i) {
            s.eval = Some(TraceEval {
                forward_speed_mps: e.forward_speed_mps,
                vy_dot_mps2: e.vy_dot_mps2,
                yaw_accel_radps2: e.yaw_accel_radps2,
                load_transfer_accel_mps2: e.load_transfer_accel_mps2,
                normal_load_n: e.tires.normal_load_n,
                friction: e.tires.friction,
                normalized_slip: e.tires.normalized_slip,
                normalized_force: e.tires.normalized_force,
                lagged_slip_rad: None,
            });
        }
    }
    fn lagged_slips(&mut self, i: usize, tangents: &[f64; 4]) {
        if let Some(e) = self.out.get_mut(i).and_then(|s| s.eval.as_mut()) {
            e.lagged_slip_rad = Some(tangents.map(f64::atan));
        }
    }
}

/// Simulates one run and returns its whole time history with it.
pub fn simulate_traced(params: &Params, model: &ModelConfig) -> Result<(RunOutcome, Vec<TraceSample>), SimulateError> {
    supported(params, model)?;
    let (steps, h) = steps_and_h(params)?;
    let mut acc = MetricsAccumulator::new(model.metrics, steps, h);
    let mut out = Vec::with_capacity(steps + 1);
    let vehicle = Vehicle::<f64>::new(|_| *params);
    let flags = integrate(&vehicle, model.physics(), steps, h, &mut Trace { acc: &mut acc, h, out: &mut out });
    Ok((outcome(&flags, h, &acc), out))
}

impl<const W: usize> Observer<Lanes<W>> for LaneMetrics<W> {
    #[inline(always)]
    fn sample(&mut self, i: usize, vy: Lanes<W>, yaw_rate: Lanes<W>) {
        self.push(i, vy, yaw_rate);
    }
}

/// Simulates W runs that share the model and the number of steps in lock-step; lane k gives
/// bit for bit what [`simulate`] gives for `params[k]`. `fma`: the caller is compiled with
/// hardware FMA, so shared divisors divide through their reciprocals (see [`Divisor`](crate::lanes::Divisor)).
#[inline(always)]
pub(crate) fn simulate_lanes<const W: usize>(
    params: &[Params; W],
    model: &ModelConfig,
    steps: usize,
    fma: bool,
    metrics: &mut LaneMetrics<W>,
) -> [RunOutcome; W] {
    metrics.reset();
    let vehicle = Vehicle::<Lanes<W>>::new(|k| params[k]).with_fma_division(fma);
    let h = Lanes::<W>::from_fn(|k| params[k].duration_s / steps as f64);
    let flags = integrate(&vehicle, model.physics(), steps, h, metrics);
    std::array::from_fn(|k| {
        let (status, first) = status_of(
            (flags.non_finite.get(k), flags.first_non_finite.0[k]),
            (flags.not_converged.get(k), flags.first_not_converged.0[k]),
            (flags.two_wheel_lift.get(k), flags.first_two_wheel_lift.0[k]),
            (flags.wheel_lift.get(k), flags.first_wheel_lift.0[k]),
        );
        let response = if status == RunStatus::NonFinite { ResponseData::missing() } else { metrics.finish(k) };
        RunOutcome { status, status_time_s: first.map(|step| step * h.0[k]), response }
    })
}

/// Steps and h of a run, or why it cannot be run.
pub(crate) fn run_grid(params: &Params) -> Result<(usize, f64), SimulateError> {
    steps_and_h(params)
}

/// A time history as named columns (the `--timeseries` file's layout), sample by sample.
pub fn trace_columns(trace: &[TraceSample]) -> Vec<(String, Vec<f64>)> {
    let mut cols: Vec<(String, Vec<f64>)> = Vec::new();
    let mut col = |name: String, f: &dyn Fn(&TraceSample) -> f64| cols.push((name, trace.iter().map(f).collect()));
    let ev = |s: &TraceSample| s.eval.expect("every sample is evaluated");
    col("t_s".into(), &|s| s.t_s);
    col("vy_mps".into(), &|s| s.vy_mps);
    col("yaw_rate_radps".into(), &|s| s.yaw_rate_radps);
    col("forward_speed_mps".into(), &|s| ev(s).forward_speed_mps);
    col("vy_dot_mps2".into(), &|s| ev(s).vy_dot_mps2);
    col("lateral_accel_mps2".into(), &|s| s.lateral_accel_mps2().unwrap_or(f64::NAN));
    col("yaw_accel_radps2".into(), &|s| ev(s).yaw_accel_radps2);
    col("load_transfer_accel_mps2".into(), &|s| ev(s).load_transfer_accel_mps2);
    for (k, w) in crate::dynamics::WHEEL_NAMES.iter().enumerate() {
        col(format!("normal_load_{w}_n"), &move |s| ev(s).normal_load_n[k]);
        col(format!("friction_{w}"), &move |s| ev(s).friction[k]);
        col(format!("normalized_slip_{w}"), &move |s| ev(s).normalized_slip[k]);
        col(format!("normalized_force_{w}"), &move |s| ev(s).normalized_force[k]);
    }
    // the lagged slips only where the tires lag, so every other time history keeps its columns
    if trace.first().is_some_and(|s| s.eval.is_some_and(|e| e.lagged_slip_rad.is_some())) {
        for (k, w) in crate::dynamics::WHEEL_NAMES.iter().enumerate() {
            col(format!("lagged_slip_angle_{w}_deg"), &move |s| {
                ev(s).lagged_slip_rad.map_or(f64::NAN, |a| a[k].to_degrees())
            });
        }
    }
    cols
}

//! Time stepping: the printed code's frozen-force Runge–Kutta (`thesis`) and classic RK4 with
//! every stage re-evaluated (`rk4`). Both are generic over [`Real`], so W runs can advance in
//! lock-step with the same operations, in the same order, as one run.

use crate::dynamics::{all_finite, Formulation, Quadratic, TireState, Vehicle};
use crate::lanes::{Divisor, Mask, Real};
use crate::pose::Pose;
use crate::tire::TireModel;
use serde::{Deserialize, Serialize};

/// How the state is advanced from one sample to the next.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Integrator {
    /// Appendix B: tire forces and A, B, C_ computed once per step from the step's start, the
    /// load transfer from the lagged difference (Vy\[i\] − Vy\[i−1\])/h + VxΩ; only Ω changes between
    /// the four stages; update y + (k1−y)/3 + 2(k2−y)/3 + (k3−y)/3 + (k4−y)/6.
    Thesis,
    /// Classic fourth-order Runge–Kutta; at every stage the loads, slips and tire forces are
    /// re-evaluated from the stage's state with the lateral acceleration that they produce
    /// (a secant iteration of the load/acceleration loop). The default for new studies.
    #[default]
    Rk4,
}

latdyn_core::named_by_strum!(Integrator);

/// Iteration cap of the `rk4` load/acceleration loop; reaching it marks the run `not_converged`.
pub(crate) const LOAD_LOOP_MAX_ITERATIONS: usize = 100;
/// Convergence test of that loop at an iterate X: |g(X) − X| ≤ tol·(1 + |X|), X in m/s².
pub(crate) const LOAD_LOOP_TOLERANCE: f64 = 1e-12;

/// The model's state of the wheels at the start of one step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluation<R: Real> {
    /// Vx, m/s.
    pub forward_speed_mps: R,
    /// The lateral acceleration the loads were computed at, m/s².
    pub load_transfer_accel_mps2: R,
    /// V̇y from the lateral equation, m/s².
    pub vy_dot_mps2: R,
    /// Ω̇ from the yaw equation, rad/s².
    pub yaw_accel_radps2: R,
    /// The input's road-wheel steer δ at this stage, rad (a compliant steering system turns the wheels less).
    pub steer_rad: R,
    pub tires: TireState<R>,
}

/// Receives the state at every sample and, if it asks, the evaluation behind every step.
pub(crate) trait Observer<R: Real> {
    /// Whether [`Observer::evaluation`] is wanted (it costs one more evaluation per run at the end).
    const WANTS_EVALUATIONS: bool = false;
    /// Sample `i` (time i·h): lateral velocity Vy and yaw rate Ω.
    fn sample(&mut self, i: usize, vy: R, yaw_rate: R);
    /// The evaluation at sample `i`.
    fn evaluation(&mut self, _i: usize, _e: &Evaluation<R>) {}
    /// The tires' lagged slip tangents tan α′ at sample `i` (only where the slip lags).
    fn lagged_slips(&mut self, _i: usize, _tangents: &[R; 4]) {}
    /// Whether [`Observer::pose`] is wanted: the pose is then integrated as three more states.
    const WANTS_POSE: bool = false;
    /// The pose (X, Y, ψ) at sample `i`.
    fn pose(&mut self, _i: usize, _pose: &Pose<R>) {}
}

/// Conditions met at some step of a run, per lane, with the step each first appeared at
/// (+∞ where never).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Flags<R: Real> {
    pub wheel_lift: R::Mask,
    pub two_wheel_lift: R::Mask,
    pub non_finite: R::Mask,
    pub not_converged: R::Mask,
    pub first_wheel_lift: R,
    pub first_two_wheel_lift: R,
    pub first_non_finite: R,
    pub first_not_converged: R,
}

/// Sets `seen` where `now` holds and records `step` where it holds for the first time.
#[inline(always)]
fn note<R: Real>(seen: &mut R::Mask, first: &mut R, now: R::Mask, step: R) {
    *first = R::select(now & !*seen, step, *first);
    *seen = *seen | now;
}

impl<R: Real> Flags<R> {
    #[inline(always)]
    fn record(&mut self, step: usize, t: &TireState<R>, finite: R::Mask) {
        self.record_masks(step, t.wheel_lift, t.two_wheel_lift, finite);
    }

    /// What step `step` met: noting a condition once per step, or once per stage, is the same.
    #[inline(always)]
    pub(crate) fn record_masks(&mut self, step: usize, wheel_lift: R::Mask, two_wheel_lift: R::Mask, finite: R::Mask) {
        let i = R::splat(step as f64);
        note(&mut self.wheel_lift, &mut self.first_wheel_lift, wheel_lift, i);
        note(&mut self.two_wheel_lift, &mut self.first_two_wheel_lift, two_wheel_lift, i);
        note(&mut self.non_finite, &mut self.first_non_finite, !finite, i);
    }

    #[inline(always)]
    pub(crate) fn record_convergence(&mut self, step: usize, converged: R::Mask) {
        note(&mut self.not_converged, &mut self.first_not_converged, !converged, R::splat(step as f64));
    }
}

/// The physics choices one integration needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Physics {
    pub formulation: Formulation,
    pub tire: TireModel,
    pub integrator: Integrator,
}

/// The road-wheel steer δ(t) an integration reads at every stage (the maneuver's input).
pub(crate) trait SteerInput<R: Real> {
    /// δ in rad at time `t` in s.
    fn steer_at(&self, t: R) -> R;
}

/// The step steer: δ held from t = 0 (the dissertation's maneuver).
#[derive(Clone, Copy, Debug)]
pub(crate) struct HeldSteer<R>(pub R);

impl<R: Real> SteerInput<R> for HeldSteer<R> {
    #[inline(always)]
    fn steer_at(&self, _t: R) -> R {
        self.0
    }
}

/// Integrates `steps` steps of size `h` from Vy = Ω = 0 with the steer applied at t = 0.
#[inline(always)]
pub(crate) fn integrate<R: Real, O: Observer<R>>(
    vehicle: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
) -> Flags<R> {
    integrate_steered(vehicle, physics, steps, h, observer, &HeldSteer(vehicle.steer_rad))
}

/// [`integrate`] with the steer δ(t) of `steer`, read at each stage's time (`thesis`: the step's
/// start, where it freezes the forces; `rk4`: t, t + h/2, t + h/2, t + h).
#[inline(always)]
pub(crate) fn integrate_steered<R: Real, O: Observer<R>, S: SteerInput<R>>(
    vehicle: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    steer: &S,
) -> Flags<R> {
    match physics.integrator {
        Integrator::Thesis => integrate_thesis(vehicle, physics, steps, h, observer, steer),
        // a steering system (compliance, a variable ratio) is decided once per run, out of line, so the rigid stage loop is
        // compiled as it was (a branch per stage cost the batch engines 70 %)
        // lagged tires carry four more states: their own stage loop, out of line
        Integrator::Rk4 if vehicle.relaxation.is_some() => {
            integrate_rk4_relaxed(vehicle, physics, steps, h, observer, steer)
        }
        Integrator::Rk4 if vehicle.steering_system => {
            integrate_rk4_compliant(vehicle, physics, steps, h, observer, steer)
        }
        Integrator::Rk4 => integrate_rk4::<R, O, S, false>(vehicle, physics, steps, h, observer, steer),
    }
}

/// [`integrate_rk4`] with a steering system (compliance or a variable ratio) in some lane.
#[inline(never)]
fn integrate_rk4_compliant<R: Real, O: Observer<R>, S: SteerInput<R>>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    steer: &S,
) -> Flags<R> {
    integrate_rk4::<R, O, S, true>(v, physics, steps, h, observer, steer)
}

#[inline(always)]
pub(crate) fn no_flags<R: Real>() -> Flags<R> {
    let f = R::splat(0.0).lt(R::splat(0.0));
    let never = R::splat(f64::INFINITY);
    Flags {
        wheel_lift: f,
        two_wheel_lift: f,
        non_finite: f,
        not_converged: f,
        first_wheel_lift: never,
        first_two_wheel_lift: never,
        first_non_finite: never,
        first_not_converged: never,
    }
}

#[inline(always)]
pub(crate) fn slips_finite<R: Real>(vx: R, t: &TireState<R>) -> R::Mask {
    all_finite(&[vx, t.normalized_slip[0], t.normalized_slip[1], t.normalized_slip[2], t.normalized_slip[3]])
}

/// The frozen evaluation of one `thesis` step: Vx, the load-transfer acceleration, the tires
/// and the quadratic, from the step's start and the lagged difference `dvy`.
#[derive(Clone, Copy)]
struct Frozen<R: Real> {
    vx: R,
    accel: R,
    tires: TireState<R>,
    q: Quadratic<R>,
    /// 2A, divided by at each of the four stages.
    two_a: Divisor<R>,
}

#[inline(always)]
fn freeze<R: Real>(v: &Vehicle<R>, physics: Physics, vy: R, w: R, dvy: R, steer: R) -> Frozen<R> {
    let vx = v.forward_speed(vy);
    let accel = dvy + vx * w;
    let tires = v.tires_at(physics.tire, vy, w, vx, accel, steer);
    let q = v.quadratic(physics.formulation, &tires.normalized_force);
    Frozen { vx, accel, tires, q, two_a: Divisor::new(R::splat(2.0) * q.a, v.fma) }
}

/// V̇y and Ω̇ at stage yaw rate `wk` with the step's frozen forces (the printed DN/EN use dVy + Vx·wk).
#[inline(always)]
fn frozen_rates<R: Real>(v: &Vehicle<R>, physics: Physics, f: &Frozen<R>, dvy: R, wk: R) -> (R, R) {
    (
        v.lateral_accel_by(physics.formulation, &f.q, &f.two_a, f.vx, wk),
        v.yaw_accel(&f.tires.normalized_force, dvy + f.vx * wk),
    )
}

/// The printed update y + (k1−y)/3 + 2(k2−y)/3 + (k3−y)/3 + (k4−y)/6, left to right.
#[inline(always)]
fn printed_update<R: Real>(y: R, k1: R, k2: R, k3: R, k4: R) -> R {
    let (third, two_thirds, sixth) = (R::splat(1.0 / 3.0), R::splat(2.0 / 3.0), R::splat(1.0 / 6.0));
    y + third * k1 - third * y + two_thirds * k2 - two_thirds * y + third * k3 - third * y + sixth * k4 - sixth * y
}

#[inline(always)]
fn integrate_thesis<R: Real, O: Observer<R>, S: SteerInput<R>>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    steer: &S,
) -> Flags<R> {
    let zero = R::splat(0.0);
    let half_h = h / R::splat(2.0);
    let by_h = Divisor::new(h, v.fma);
    let mut flags = no_flags::<R>();
    let (mut vy, mut w, mut vy_prev) = (zero, zero, zero);
    let mut pose = Pose::origin();
    observer.sample(0, vy, w);
    if O::WANTS_POSE {
        observer.pose(0, &pose);
    }
    for i in 0..=steps {
        let dvy = if i == 0 { zero } else { by_h.divide(vy - vy_prev) };
        // the last sample is evaluated only for an observer that asks
        if i == steps && !O::WANTS_EVALUATIONS {
            break;
        }
        let steer_rad = steer.steer_at(R::splat(i as f64) * h);
        let f = freeze(v, physics, vy, w, dvy, steer_rad);
        let (d1, e1) = frozen_rates(v, physics, &f, dvy, w);
        if O::WANTS_EVALUATIONS {
            let eval = Evaluation {
                forward_speed_mps: f.vx,
                load_transfer_accel_mps2: f.accel,
                vy_dot_mps2: d1,
                yaw_accel_radps2: e1,
                steer_rad,
                tires: f.tires,
            };
            observer.evaluation(i, &eval);
        }
        if i == steps {
            break;
        }
        let k1 = (vy + half_h * d1, w + half_h * e1);
        let (d2, e2) = frozen_rates(v, physics, &f, dvy, k1.1);
        let k2 = (vy + half_h * d2, w + half_h * e2);
        let (d3, e3) = frozen_rates(v, physics, &f, dvy, k2.1);
        let k3 = (vy + h * d3, w + h * e3);
        let (d4, e4) = frozen_rates(v, physics, &f, dvy, k3.1);
        let k4 = (vy + h * d4, w + h * e4);
        if O::WANTS_POSE {
            // the printed code has no pose: classic RK4 on its stages' states y, k1, k2, k3
            let states = [(vy, w), k1, k2, k3];
            let offsets = [half_h, half_h, h];
            let (mut rates, mut start_heading) = ([Pose::origin(); 4], (zero, zero));
            for s in 0..4 {
                let (_, heading) = pose.stage(s, &offsets, &rates, &mut start_heading);
                rates[s] = Pose::rate_at(heading, v.forward_speed(states[s].0), states[s].0, states[s].1);
            }
            pose = pose.rk4(h / R::splat(6.0), &rates);
            observer.pose(i + 1, &pose);
        }
        vy_prev = vy;
        vy = printed_update(vy, k1.0, k2.0, k3.0, k4.0);
        w = printed_update(w, k1.1, k2.1, k3.1, k4.1);
        let finite = slips_finite(f.vx, &f.tires) & all_finite(&[vy, w]);
        flags.record(i, &f.tires, finite);
        observer.sample(i + 1, vy, w);
    }
    flags
}

/// The tires and V̇y at (vy, w) with the loads at lateral acceleration `accel`: one pass of the
/// load loop, given the slip tangents of (vy, w). With `COMPLIANT`, the tangents are recomputed
/// at the steer the steering system (ratio table, compliance) settles at under these loads (see
/// [`Vehicle::compliant_tires`]); the returned mask is where that steer converged.
#[inline(always)]
pub(crate) fn lateral_at<R: Real, const COMPLIANT: bool>(
    v: &Vehicle<R>,
    physics: Physics,
    stage: &Stage<R>,
    w: R,
    vx: R,
    accel: R,
) -> (TireState<R>, R, R::Mask) {
    let (tires, settled) = if COMPLIANT {
        let (tires, _, settled) = v.compliant_tires(physics.tire, stage.vy, w, vx, accel, stage.steer);
        (tires, settled)
    } else {
        (v.tires_by::<true>(physics.tire, &stage.tangents, accel), R::splat(0.0).eq(R::splat(0.0)))
    };
    let q = v.quadratic(physics.formulation, &tires.normalized_force);
    (tires, v.lateral_accel(physics.formulation, &q, vx, w), settled)
}

/// What one `rk4` stage's load loop takes from the motion: Vy, the commanded steer and the slip
/// tangents at that steer.
#[derive(Clone, Copy)]
pub(crate) struct Stage<R> {
    pub(crate) vy: R,
    pub(crate) steer: R,
    pub(crate) tangents: [R; 4],
}

/// One `rk4` stage: V̇y and Ω̇ at (vy, w) with the loads consistent with the acceleration (and,
/// with a compliant steering system, the steer consistent with the front axle's force).
pub(crate) fn consistent_rates<R: Real>(
    v: &Vehicle<R>,
    physics: Physics,
    vy: R,
    w: R,
    accel_guess: R,
    steer: R,
    slope_guess: R,
) -> (Evaluation<R>, R::Mask, R) {
    if v.steering_system {
        load_loop::<R, true>(v, physics, vy, w, accel_guess, steer, slope_guess)
    } else {
        load_loop::<R, false>(v, physics, vy, w, accel_guess, steer, slope_guess)
    }
}

/// The load/acceleration loop of [`consistent_rates`].
#[inline(always)]
pub(crate) fn load_loop<R: Real, const COMPLIANT: bool>(
    v: &Vehicle<R>,
    physics: Physics,
    vy: R,
    w: R,
    accel_guess: R,
    steer: R,
    slope_guess: R,
) -> (Evaluation<R>, R::Mask, R) {
    let vx = v.forward_speed(vy);
    // the slips' kinematics (and their divisions by Vx) do not depend on the iterate X (a
    // compliant steer does, so that path computes its own per pass and leaves these unread)
    let tangents = if COMPLIANT { [vx; 4] } else { v.slip_tangents(vy, w, vx, steer) };
    let stage = Stage { vy, steer, tangents };
    load_loop_at::<R, COMPLIANT>(v, physics, &stage, w, vx, accel_guess, slope_guess)
}

/// [`load_loop`] with the stage's slip tangents given (the lagged slips of relaxed tires).
#[inline(always)]
fn load_loop_at<R: Real, const COMPLIANT: bool>(
    v: &Vehicle<R>,
    physics: Physics,
    stage: &Stage<R>,
    w: R,
    vx: R,
    accel_guess: R,
    slope_guess: R,
) -> (Evaluation<R>, R::Mask, R) {
    let stage = *stage;
    let steer = stage.steer;
    let centripetal = vx * w;
    let tol = R::splat(LOAD_LOOP_TOLERANCE);
    let one = R::splat(1.0);
    let mut accel = accel_guess;
    let mut converged = one.lt(one);
    // the previous iterate and its residual F(X) = g(X) − X, and the slope F′ of the secant step
    let (mut before, mut residual_before) = (accel, R::splat(f64::NAN));
    let mut slope = slope_guess;
    // a lane stops at the iterate X whose own evaluation meets |g(X) − X| ≤ tol·(1 + |X|), held
    // there while others go on, so the pass where the last lane stops holds every lane's answer
    let mut last = None;
    for pass in 0..LOAD_LOOP_MAX_ITERATIONS {
        let (tires, vy_dot, settled) = lateral_at::<R, COMPLIANT>(v, physics, &stage, w, vx, accel);
        let next = vy_dot + centripetal;
        let residual = next - accel;
        let within = residual.abs().le(tol * (one + accel.abs()));
        // the common case, every lane at its tolerance on the first pass, needs no secant (whose
        // slope from a single pass is 0/0 and leaves `slope` as it is)
        if pass == 0 && within.all() {
            converged = within;
            last = Some((tires, vy_dot, settled));
            break;
        }
        // the secant step X − F/F′ on F(X) = 0, F′ from this pass and the last (on the first
        // pass: the caller's, the last stage's slope); the fixed-point step g(X) if it degenerates
        let secant_slope = (residual - residual_before) / (accel - before);
        slope = R::select(secant_slope.is_finite() & !secant_slope.eq(R::splat(0.0)), secant_slope, slope);
        let secant = accel - residual / slope;
        let step = R::select(secant.is_finite(), secant, next);
        // a step that cannot move X any more leaves the residual at the arithmetic's noise
        let done = within | step.eq(accel);
        converged = converged | done;
        // every lane evaluated this pass at its stopping iterate (a lane stopped earlier is held
        // there and evaluated again), so this pass's tires are every lane's answer
        if converged.all() {
            last = Some((tires, vy_dot, settled));
            break;
        }
        (before, residual_before) = (accel, residual);
        accel = R::select(converged, accel, step);
    }
    // a plain `match`, not a closure: a closure is compiled without the caller's target features
    let (mut tires, mut vy_dot, mut settled) = match last {
        Some(done) => done,
        None => lateral_at::<R, COMPLIANT>(v, physics, &stage, w, vx, accel),
    };
    if R::CARRIES_DERIVATIVES {
        // the value met its tolerance, often on the first pass from an extrapolated guess, before
        // X's derivatives did: Newton steps on the derivative parts alone (which F is linear in),
        // the value and so every value of the run left as the plain number type computes them
        let slope_value = slope.value();
        let mut refined = false;
        for _ in 0..LOAD_LOOP_MAX_ITERATIONS {
            let residual = vy_dot + centripetal - accel;
            if !residual.is_finite().all() || residual.derivatives_within(accel, LOAD_LOOP_TOLERANCE) {
                refined = true;
                break;
            }
            accel = accel - (residual - residual.value()) / slope_value;
            (tires, vy_dot, settled) = lateral_at::<R, COMPLIANT>(v, physics, &stage, w, vx, accel);
        }
        if !refined {
            converged = one.lt(one);
        }
    }
    let e = Evaluation {
        forward_speed_mps: vx,
        load_transfer_accel_mps2: accel,
        vy_dot_mps2: vy_dot,
        yaw_accel_radps2: v.yaw_accel(&tires.normalized_force, accel),
        // the input's steer, which the maneuvers' gains and phases refer to
        steer_rad: steer,
        tires,
    };
    (e, converged & settled, slope)
}

/// X, or the load loop's slope F′, at stage `s` of an `rk4` step: extrapolated from the step's
/// earlier stages `x` and the last step's first and last, an error of O(h²), not O(h).
#[inline(always)]
pub(crate) fn stage_guess<R: Real>(s: usize, x: &[R; 4], start_before: R, end_before: R) -> R {
    match s {
        0 => end_before,
        1 => x[0] + R::splat(0.5) * (x[0] - start_before),
        2 => x[1],
        _ => x[2] + (x[2] - x[0]),
    }
}

#[inline(always)]
fn integrate_rk4<R: Real, O: Observer<R>, S: SteerInput<R>, const COMPLIANT: bool>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    steer: &S,
) -> Flags<R> {
    let zero = R::splat(0.0);
    let two = R::splat(2.0);
    let half_h = h / two;
    let sixth_h = h / R::splat(6.0);
    // the offsets of stages 2–4 from the step's start, in units of the previous stage's rate
    let stage_h = [half_h, half_h, h];
    let mut flags = no_flags::<R>();
    let (mut vy, mut w) = (zero, zero);
    // the load-transfer acceleration X at the previous step's first and last stages
    let (mut start_before, mut end_before) = (zero, zero);
    // the last stage reads the steer at (i + 1)·h, the next step's start, so it serves both
    let mut steer_start = steer.steer_at(zero);
    // F′ = g′(X) − 1 of the load loop, carried from stage to stage (−1: the fixed-point step;
    // extrapolated as X is, it cost the step and sine steers 2–7 %, unlike the closed loop)
    let mut slope = R::splat(-1.0);
    let mut pose = Pose::origin();
    let (mut pose_rates, mut start_heading) = ([pose; 4], (zero, zero));
    observer.sample(0, vy, w);
    if O::WANTS_POSE {
        observer.pose(0, &pose);
    }
    for i in 0..=steps {
        // the four stages as one loop, so the load/acceleration iteration is compiled once
        let (mut d, mut r, mut x) = ([zero; 4], [zero; 4], [zero; 4]);
        let t = R::splat(i as f64) * h;
        // stages 2 and 3 share the time t + h/2, so the steer is read twice per step
        let steer_mid = steer.steer_at(t + half_h);
        let steer_end = steer.steer_at(R::splat((i + 1) as f64) * h);
        let steer_t = [steer_start, steer_mid, steer_mid, steer_end];
        steer_start = steer_end;
        // the step's conditions over its four stages, recorded once at its end
        let yes = zero.eq(zero);
        let (mut lift, mut two_lift, mut finite, mut converged) = (!yes, !yes, yes, yes);
        for s in 0..4 {
            let (sy, sw) =
                if s == 0 { (vy, w) } else { (vy + stage_h[s - 1] * d[s - 1], w + stage_h[s - 1] * r[s - 1]) };
            // the loop starts from X extrapolated to the stage's time
            let guess = stage_guess(s, &x, start_before, end_before);
            let (e, c, m) = load_loop::<R, COMPLIANT>(v, physics, sy, sw, guess, steer_t[s], slope);
            slope = m;
            if O::WANTS_POSE {
                let (_, heading) = pose.stage(s, &stage_h, &pose_rates, &mut start_heading);
                pose_rates[s] = Pose::rate_at(heading, e.forward_speed_mps, sy, sw);
            }
            if s == 0 {
                if O::WANTS_EVALUATIONS {
                    observer.evaluation(i, &e);
                }
                if i == steps {
                    return flags;
                }
                if i == 0 {
                    start_before = e.load_transfer_accel_mps2;
                }
            }
            (d[s], r[s], x[s]) = (e.vy_dot_mps2, e.yaw_accel_radps2, e.load_transfer_accel_mps2);
            lift = lift | e.tires.wheel_lift;
            two_lift = two_lift | e.tires.two_wheel_lift;
            finite = finite & slips_finite(e.forward_speed_mps, &e.tires);
            converged = converged & c;
        }
        (start_before, end_before) = (x[0], x[3]);
        vy = vy + sixth_h * (d[0] + two * d[1] + two * d[2] + d[3]);
        w = w + sixth_h * (r[0] + two * r[1] + two * r[2] + r[3]);
        flags.record_masks(i, lift, two_lift, finite & all_finite(&[vy, w]));
        flags.record_convergence(i, converged);
        if O::WANTS_POSE {
            pose = pose.rk4(sixth_h, &pose_rates);
            observer.pose(i + 1, &pose);
        }
        observer.sample(i + 1, vy, w);
    }
    flags
}

/// [`integrate_rk4`] with tires whose slip lags: the slip tangents the tires take, tan α′ of
/// each wheel, are four more states, d(tan α′)/dt = (|Vx|/σ)(tan α − tan α′) with tan α the
/// wheel's kinematic slip ([`Vehicle::slip_tangents`]), advanced by the same four stages as Vy
/// and Ω. Each stage's load loop runs on the stage's lagged slips (so a steering system's steer
/// is explicit, [`Vehicle::lagged_tires_steer`]), from tan α′ = 0 at rest.
#[inline(never)]
fn integrate_rk4_relaxed<R: Real, O: Observer<R>, S: SteerInput<R>>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    steer: &S,
) -> Flags<R> {
    let Some(relaxation) = v.relaxation.as_ref() else {
        return integrate_rk4::<R, O, S, false>(v, physics, steps, h, observer, steer);
    };
    let zero = R::splat(0.0);
    let two = R::splat(2.0);
    let half_h = h / two;
    let sixth_h = h / R::splat(6.0);
    let stage_h = [half_h, half_h, h];
    let mut flags = no_flags::<R>();
    let (mut vy, mut w, mut lagged) = (zero, zero, [zero; 4]);
    let (mut start_before, mut end_before) = (zero, zero);
    let mut steer_start = steer.steer_at(zero);
    let mut slope = R::splat(-1.0);
    let mut pose = Pose::origin();
    let (mut pose_rates, mut start_heading) = ([pose; 4], (zero, zero));
    observer.sample(0, vy, w);
    if O::WANTS_POSE {
        observer.pose(0, &pose);
    }
    for i in 0..=steps {
        let (mut d, mut r, mut x) = ([zero; 4], [zero; 4], [zero; 4]);
        let mut dl = [[zero; 4]; 4];
        let t = R::splat(i as f64) * h;
        let steer_mid = steer.steer_at(t + half_h);
        let steer_end = steer.steer_at(R::splat((i + 1) as f64) * h);
        let steer_t = [steer_start, steer_mid, steer_mid, steer_end];
        steer_start = steer_end;
        let yes = zero.eq(zero);
        let (mut lift, mut two_lift, mut finite, mut converged) = (!yes, !yes, yes, yes);
        for s in 0..4 {
            let (sy, sw, sl) = if s == 0 {
                (vy, w, lagged)
            } else {
                let dt = stage_h[s - 1];
                (vy + dt * d[s - 1], w + dt * r[s - 1], std::array::from_fn(|k| lagged[k] + dt * dl[s - 1][k]))
            };
            let guess = stage_guess(s, &x, start_before, end_before);
            let vx = v.forward_speed(sy);
            let stage = Stage { vy: sy, steer: steer_t[s], tangents: sl };
            let (e, c, m) = load_loop_at::<R, false>(v, physics, &stage, sw, vx, guess, slope);
            slope = m;
            if O::WANTS_POSE {
                let (_, heading) = pose.stage(s, &stage_h, &pose_rates, &mut start_heading);
                pose_rates[s] = Pose::rate_at(heading, vx, sy, sw);
            }
            let kinematic = v.slip_tangents(sy, sw, vx, v.lagged_tires_steer(&e.tires, steer_t[s]));
            dl[s] = relaxation.rates(&kinematic, &sl, vx, &e.tires.normal_load_n);
            if s == 0 {
                if O::WANTS_EVALUATIONS {
                    observer.evaluation(i, &e);
                    observer.lagged_slips(i, &sl);
                }
                if i == steps {
                    return flags;
                }
                if i == 0 {
                    start_before = e.load_transfer_accel_mps2;
                }
            }
            (d[s], r[s], x[s]) = (e.vy_dot_mps2, e.yaw_accel_radps2, e.load_transfer_accel_mps2);
            lift = lift | e.tires.wheel_lift;
            two_lift = two_lift | e.tires.two_wheel_lift;
            finite = finite & slips_finite(e.forward_speed_mps, &e.tires) & all_finite(&dl[s]);
            converged = converged & c;
        }
        (start_before, end_before) = (x[0], x[3]);
        vy = vy + sixth_h * (d[0] + two * d[1] + two * d[2] + d[3]);
        w = w + sixth_h * (r[0] + two * r[1] + two * r[2] + r[3]);
        lagged = std::array::from_fn(|k| lagged[k] + sixth_h * (dl[0][k] + two * dl[1][k] + two * dl[2][k] + dl[3][k]));
        flags.record_masks(i, lift, two_lift, finite & all_finite(&[vy, w]));
        flags.record_convergence(i, converged);
        if O::WANTS_POSE {
            pose = pose.rk4(sixth_h, &pose_rates);
            observer.pose(i + 1, &pose);
        }
        observer.sample(i + 1, vy, w);
    }
    flags
}

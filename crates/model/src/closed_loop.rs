//! The closed loop: a driver steering the model along a path. Pure pursuit after Coulter (1992)
//! with a preview time, a first-order neuromuscular lag and an optional steering-wheel rate
//! limit; the pose and the driver's road-wheel angle δ are states that classic RK4 advances with
//! Vy and Ω, through the same load loop as every `rk4` run.

use crate::dynamics::{all_finite, Vehicle};
use crate::integrator::{load_loop, no_flags, slips_finite, stage_guess, Flags, Observer, Physics};
use crate::lanes::Real;
use crate::params::Params;
use crate::path::{CourseCurve, PathTable};
use crate::pose::Pose;
use crate::tire::elementary::atan;
use std::cell::Cell;

/// What the driver of W lanes follows.
pub(crate) enum Target<'a, R> {
    /// A table per lane, each with its last segment, where the next lookup starts (the target
    /// moves on slowly).
    Tables { paths: Vec<&'a PathTable>, segments: Vec<Cell<usize>> },
    /// A course per lane, its reference path evaluated in the lanes.
    Courses(CourseCurve<R>),
}

impl<'a, R: Real> Target<'a, R> {
    pub(crate) fn tables(paths: Vec<&'a PathTable>) -> Self {
        Target::Tables { segments: paths.iter().map(|_| Cell::new(0)).collect(), paths }
    }

    /// The path's y at `x`, m (a table's lookup starts at its last segment: x moves on slowly).
    #[inline(always)]
    pub(crate) fn y_at(&self, x: R) -> R {
        match self {
            Target::Tables { paths, segments } => R::from_fn(|k| {
                let (y, at) = paths[k].y_from(x.lane(k), segments[k].get());
                segments[k].set(at);
                y
            }),
            Target::Courses(curve) => curve.y_at(x),
        }
    }
}

/// The pure-pursuit driver of W lanes, each on its own path.
pub(crate) struct PurePursuit<'a, R> {
    target: Target<'a, R>,
    /// L_d = V·T_p: how far ahead along x the driver aims, m.
    preview_m: R,
    /// 1/τ, 1/s.
    inverse_lag: R,
    gain: R,
    /// 2l, m.
    twice_wheelbase: R,
    /// Largest road-wheel rate |δ̇|, rad/s (+∞: none).
    rate_limit_radps: R,
}

impl<'a, R: Real> PurePursuit<'a, R> {
    /// The driver of lane k from `params(k)`, following lane k's `target`.
    pub(crate) fn new(params: impl Fn(usize) -> Params, target: Target<'a, R>) -> Self {
        let get = |f: fn(&Params) -> f64| R::from_fn(|k| f(&params(k)));
        PurePursuit {
            target,
            preview_m: get(|p| p.speed_mps * p.driver_preview_s),
            inverse_lag: get(|p| 1.0 / p.driver_lag_s),
            gain: get(|p| p.driver_gain),
            twice_wheelbase: get(|p| 2.0 * p.wheelbase_m),
            rate_limit_radps: get(Params::road_wheel_rate_limit_radps),
        }
    }

    /// δ_c = gain·atan(2l·e_y/l_t²), the target the path's point at x = X + L_d, e_y its offset to
    /// the left in the vehicle frame and l_t its distance from the mass centre.
    #[inline(always)]
    fn commanded(&self, pose: &Pose<R>, (sin, cos): (R, R)) -> R {
        let target_x = pose.x_m + self.preview_m;
        let (dx, dy) = (self.preview_m, self.target.y_at(target_x) - pose.y_m);
        let lateral = cos * dy - sin * dx;
        self.gain * atan(self.twice_wheelbase * lateral / (dx * dx + dy * dy))
    }

    /// δ̇ = (δ_c − δ)/τ, held to the rate limit; (sin ψ, cos ψ) of the pose given.
    #[inline(always)]
    fn steer_rate(&self, pose: &Pose<R>, heading: (R, R), steer: R) -> R {
        let rate = (self.commanded(pose, heading) - steer) * self.inverse_lag;
        let limit = self.rate_limit_radps;
        R::select(rate.gt(limit), limit, R::select(rate.lt(-limit), -limit, rate))
    }
}

/// Integrates `steps` steps of size `h` from straight running at the origin (Vy = Ω = δ = 0),
/// the driver steering at every stage; `rk4` only (the printed integrator freezes its forces
/// at each step's start and has no states for the pose or the steer).
#[inline(always)]
pub(crate) fn integrate_closed_loop<R: Real, O: Observer<R>>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    driver: &PurePursuit<'_, R>,
) -> Flags<R> {
    // a steering system is decided once per run, as the open-loop `rk4` decides it
    if v.steering_system {
        closed_loop_stages::<R, O, true>(v, physics, steps, h, observer, driver)
    } else {
        closed_loop_stages::<R, O, false>(v, physics, steps, h, observer, driver)
    }
}

#[inline(always)]
fn closed_loop_stages<R: Real, O: Observer<R>, const COMPLIANT: bool>(
    v: &Vehicle<R>,
    physics: Physics,
    steps: usize,
    h: R,
    observer: &mut O,
    driver: &PurePursuit<'_, R>,
) -> Flags<R> {
    let zero = R::splat(0.0);
    let two = R::splat(2.0);
    let half_h = h / two;
    let sixth_h = h / R::splat(6.0);
    let stage_h = [half_h, half_h, h];
    let mut flags = no_flags::<R>();
    let (mut vy, mut w, mut steer, mut pose) = (zero, zero, zero, Pose::origin());
    let (mut start_before, mut end_before) = (zero, zero);
    // F′ of the load loop at the previous step's first and last stages, extrapolated as X is: the
    // driver moves the steer at every stage, and the extrapolated slope saves passes (not so in the
    // open loop, which carries it; see `integrate_rk4`)
    let (mut slope_start_before, mut slope_end_before) = (R::splat(-1.0), R::splat(-1.0));
    observer.sample(0, vy, w);
    observer.pose(0, &pose);
    for i in 0..=steps {
        let (mut d, mut r, mut x, mut ds) = ([zero; 4], [zero; 4], [zero; 4], [zero; 4]);
        let mut slopes = [zero; 4];
        let (mut dp, mut start_heading) = ([pose; 4], (zero, zero));
        let yes = zero.eq(zero);
        let (mut lift, mut two_lift, mut finite, mut converged) = (!yes, !yes, yes, yes);
        for s in 0..4 {
            let (sy, sw, sd) = if s == 0 {
                (vy, w, steer)
            } else {
                let dt = stage_h[s - 1];
                (vy + dt * d[s - 1], w + dt * r[s - 1], steer + dt * ds[s - 1])
            };
            let (sp, heading) = pose.stage(s, &stage_h, &dp, &mut start_heading);
            let guess = stage_guess(s, &x, start_before, end_before);
            let slope = stage_guess(s, &slopes, slope_start_before, slope_end_before);
            let (e, c, m) = load_loop::<R, COMPLIANT>(v, physics, sy, sw, guess, sd, slope);
            slopes[s] = m;
            dp[s] = Pose::rate_at(heading, e.forward_speed_mps, sy, sw);
            ds[s] = driver.steer_rate(&sp, heading, sd);
            if s == 0 {
                if O::WANTS_EVALUATIONS {
                    observer.evaluation(i, &e);
                }
                if i == steps {
                    return flags;
                }
                if i == 0 {
                    start_before = e.load_transfer_accel_mps2;
                    slope_start_before = m;
                }
            }
            (d[s], r[s], x[s]) = (e.vy_dot_mps2, e.yaw_accel_radps2, e.load_transfer_accel_mps2);
            lift = lift | e.tires.wheel_lift;
            two_lift = two_lift | e.tires.two_wheel_lift;
            finite = finite & slips_finite(e.forward_speed_mps, &e.tires);
            converged = converged & c;
        }
        (start_before, end_before) = (x[0], x[3]);
        (slope_start_before, slope_end_before) = (slopes[0], slopes[3]);
        vy = vy + sixth_h * (d[0] + two * d[1] + two * d[2] + d[3]);
        w = w + sixth_h * (r[0] + two * r[1] + two * r[2] + r[3]);
        steer = steer + sixth_h * (ds[0] + two * ds[1] + two * ds[2] + ds[3]);
        pose = pose.rk4(sixth_h, &dp);
        let state_finite = all_finite(&[vy, w, steer, pose.x_m, pose.y_m, pose.heading_rad]);
        flags.record_masks(i, lift, two_lift, finite & state_finite);
        flags.record_convergence(i, converged);
        observer.pose(i + 1, &pose);
        observer.sample(i + 1, vy, w);
    }
    flags
}

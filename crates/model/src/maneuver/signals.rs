//! A maneuver run's recorded signals (a_y, the pose, road-wheel angle), from which its handling
//! metrics are computed.

// `!(i >= 0.0)` is meant: it refuses NaN along with the negative values
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::integrator::{Evaluation, Observer};
use crate::lanes::Real;
use crate::pose::Pose;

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
    /// δ (road wheel) as commanded, rad: a steering system's input (with a steering-ratio table,
    /// the steering-wheel angle over the on-centre ratio), the angle the gains refer to.
    pub steer_rad: Vec<f64>,
    /// X, the mass centre's position along the initial heading, m (integrated as a state).
    pub longitudinal_position_m: Vec<f64>,
    /// Y, the mass centre's position to the left of the initial path, m (integrated as a state).
    pub lateral_position_m: Vec<f64>,
    /// ψ, the heading from the initial one, rad (integrated as a state).
    pub heading_rad: Vec<f64>,
}

impl Signals {
    pub(super) fn sized(steps: usize, h: f64, v: f64) -> Self {
        let n = steps + 1;
        Signals {
            h,
            speed_mps: v,
            vy_mps: vec![0.0; n],
            yaw_rate_radps: vec![0.0; n],
            lateral_accel_mps2: vec![f64::NAN; n],
            steer_rad: vec![0.0; n],
            longitudinal_position_m: vec![0.0; n],
            lateral_position_m: vec![0.0; n],
            heading_rad: vec![0.0; n],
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

    /// Linear interpolation of `x` (sampled like the signals, any number type) at time `t`
    /// (None outside the run).
    pub fn at<R: Real>(&self, x: &[R], t: f64) -> Option<R> {
        let u = t / self.h;
        let i = u.floor();
        if !(i >= 0.0) || i as usize + 1 >= x.len() {
            return (t >= 0.0 && (u - (x.len() - 1) as f64).abs() < 1e-9).then(|| x[x.len() - 1]);
        }
        let i = i as usize;
        let f = u - i as f64;
        Some(x[i] + R::splat(f) * (x[i + 1] - x[i]))
    }
}

/// Records each lane's samples and the a_y of each sample's evaluation.
pub(super) struct Record<'a> {
    pub(super) lanes: &'a mut [Signals],
}

impl<R: Real> Observer<R> for Record<'_> {
    const WANTS_EVALUATIONS: bool = true;
    const WANTS_POSE: bool = true;
    #[inline(always)]
    fn pose(&mut self, i: usize, pose: &Pose<R>) {
        for (k, s) in self.lanes.iter_mut().enumerate() {
            s.longitudinal_position_m[i] = pose.x_m.lane(k);
            s.lateral_position_m[i] = pose.y_m.lane(k);
            s.heading_rad[i] = pose.heading_rad.lane(k);
        }
    }
    #[inline(always)]
    fn sample(&mut self, i: usize, vy: R, yaw_rate: R) {
        for (k, s) in self.lanes.iter_mut().enumerate() {
            s.vy_mps[i] = vy.lane(k);
            s.yaw_rate_radps[i] = yaw_rate.lane(k);
        }
    }
    #[inline(always)]
    fn evaluation(&mut self, i: usize, e: &Evaluation<R>) {
        for (k, s) in self.lanes.iter_mut().enumerate() {
            if let Some(x) = s.lateral_accel_mps2.get_mut(i) {
                *x = e.vy_dot_mps2.lane(k) + e.forward_speed_mps.lane(k) * s.yaw_rate_radps[i];
                s.steer_rad[i] = e.steer_rad.lane(k);
            }
        }
    }
}

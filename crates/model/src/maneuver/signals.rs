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
        let mut s = Signals::default();
        s.reset(steps, h, v);
        s
    }

    /// As [`Signals::sized`], in the buffers already held (a batch's signals are reused by the
    /// next: allocating them anew cost page faults on every batch).
    pub(super) fn reset(&mut self, steps: usize, h: f64, v: f64) {
        let n = steps + 1;
        (self.h, self.speed_mps) = (h, v);
        let zeroed = [
            &mut self.vy_mps,
            &mut self.yaw_rate_radps,
            &mut self.steer_rad,
            &mut self.longitudinal_position_m,
            &mut self.lateral_position_m,
            &mut self.heading_rad,
        ];
        for x in zeroed {
            x.clear();
            x.resize(n, 0.0);
        }
        self.lateral_accel_mps2.clear();
        self.lateral_accel_mps2.resize(n, f64::NAN);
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

/// The largest |f(i)| over i in 0..n (0 for none; NaN left out, as `f64::max` leaves it), in
/// eight running maxima: a maximum does not depend on the order, and eight chains keep the
/// `maxsd` latency out of a run's metrics (one chain was 4 % of a lane-change study).
#[inline(always)]
pub(crate) fn largest_abs(n: usize, mut f: impl FnMut(usize) -> f64) -> f64 {
    let mut m = [0.0f64; 8];
    let whole = n - n % 8;
    for i in (0..whole).step_by(8) {
        for (j, m) in m.iter_mut().enumerate() {
            *m = m.max(f(i + j).abs());
        }
    }
    (whole..n).map(&mut f).chain(m).fold(0.0, |a, x| a.max(x.abs()))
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

#[cfg(test)]
mod tests {
    use super::largest_abs;

    /// Values of every kind a signal may hold, with NaN, ±0 and ±∞ among them.
    fn values(n: usize, seed: u64) -> Vec<f64> {
        let mut state = seed;
        (0..n)
            .map(|_| {
                state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                match state >> 60 {
                    0 => f64::NAN,
                    1 => -0.0,
                    2 if seed.is_multiple_of(3) => f64::NEG_INFINITY,
                    _ => f64::from_bits(state >> 2) - f64::from_bits(state >> 3),
                }
            })
            .collect()
    }

    #[test]
    fn eight_running_maxima_give_the_one_folds_bits() {
        for n in 0..50 {
            for seed in 0..6 {
                let xs = values(n, seed);
                let folded = xs.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                assert_eq!(largest_abs(n, |i| xs[i]).to_bits(), folded.to_bits(), "n = {n}, seed {seed}");
            }
        }
    }
}

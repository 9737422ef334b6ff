//! The handling diagram by trim: steady states from straight running to the limit at constant
//! speed (a_y swept), at constant radius (speed swept) or at constant steer (speed swept), with
//! the exact K(a_y) of every point, the limit and where the car turns from understeer to oversteer.

use crate::params::Params;
use crate::simulate::ModelConfig;
use crate::trim::{steady_state, SteadyState, TrimPoint, TrimTarget};

/// Which quantity a sweep holds, the other being swept from zero to the limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sweep {
    /// Speed `speed_mps` held, a_y swept.
    ConstantSpeed,
    /// Path radius held, m; speed swept.
    ConstantRadius(f64),
    /// Road-wheel angle held, deg; speed swept.
    ConstantSteer(f64),
}

/// A handling-diagram sweep's points (swept value, trim) and what it found.
#[derive(Clone, Debug, PartialEq)]
pub struct HandlingSweep {
    /// (a_y for a constant-speed sweep, else speed; the trim there), from zero to the limit.
    pub points: Vec<(f64, TrimPoint)>,
    /// The largest swept value with a steady state (to 1e-9 of it), a_y (m/s²) or speed (m/s).
    pub limit: f64,
    /// The a_y (m/s²) at which K crosses from positive to negative, if it does.
    pub understeer_to_oversteer_mps2: Option<f64>,
}

/// The trim of `p` at swept value `x`.
fn trim_at(p: &Params, model: &ModelConfig, sweep: Sweep, x: f64) -> SteadyState {
    match sweep {
        Sweep::ConstantSpeed => steady_state(p, model, TrimTarget::LateralAccelMps2(x)),
        Sweep::ConstantRadius(r) => steady_state(&Params { speed_mps: x, ..*p }, model, TrimTarget::RadiusM(r)),
        Sweep::ConstantSteer(d) => steady_state(&Params { speed_mps: x, ..*p }, model, TrimTarget::SteerDeg(d)),
    }
}

/// Sweeps `p` from zero to its limit in `points` equal steps (the first at zero, or at 1 m/s for a
/// speed sweep, the last at the limit less 1e-9 of it). None when even the first point has no
/// steady state.
pub fn handling_sweep(p: &Params, model: &ModelConfig, sweep: Sweep, points: usize) -> Option<HandlingSweep> {
    let start = if sweep == Sweep::ConstantSpeed { 0.0 } else { 1.0 };
    let ok = |x: f64| trim_at(p, model, sweep, x).point.is_some();
    if !ok(start) {
        return None;
    }
    // bracket the limit by doubling (a_y beyond 100 m/s², speeds beyond 1000 m/s: none), then bisect
    let (mut lo, mut hi) = (start, start + 1.0);
    while ok(hi) {
        lo = hi;
        hi *= 2.0;
        if hi > 1000.0 {
            return None;
        }
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let n = points.max(2);
    let trims: Vec<(f64, TrimPoint)> = (0..n)
        .filter_map(|i| {
            let x = start + (lo - start) * i as f64 / (n - 1) as f64;
            trim_at(p, model, sweep, x).point.map(|t| (x, t))
        })
        .collect();
    let k_at = |x: f64| trim_at(p, model, sweep, x).point.map(|t| t.understeer_gradient_rad_per_mps2);
    let crossing = trims.windows(2).find_map(|w| {
        let (k0, k1) = (w[0].1.understeer_gradient_rad_per_mps2, w[1].1.understeer_gradient_rad_per_mps2);
        (k0 > 0.0 && k1 <= 0.0).then(|| {
            let (mut a, mut b) = (w[0].0, w[1].0);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if k_at(m).is_some_and(|k| k > 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            trim_at(p, model, sweep, a).point.map_or(f64::NAN, |t| t.lateral_accel_mps2)
        })
    });
    Some(HandlingSweep { points: trims, limit: lo, understeer_to_oversteer_mps2: crossing })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Preset;
    use crate::tire::TireModel;

    #[test]
    fn a_constant_speed_sweep_ends_at_the_limit_with_k_rising_for_the_understeering_medium_car() {
        let model = ModelConfig { tire: TireModel::MagicFormula, ..ModelConfig::default() };
        let s = handling_sweep(&Preset::Medium.params(), &model, Sweep::ConstantSpeed, 20).unwrap();
        assert_eq!(s.points.len(), 20);
        assert!(s.limit > 5.0 && s.limit < 10.0, "{}", s.limit);
        let k: Vec<f64> = s.points.iter().map(|(_, t)| t.understeer_gradient_rad_per_mps2).collect();
        assert!(k[0] > 0.0 && k[18] > k[0], "{k:?}");
        assert!(trim_at(&Preset::Medium.params(), &model, Sweep::ConstantSpeed, s.limit * 1.001).point.is_none());
    }
}

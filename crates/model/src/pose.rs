//! The vehicle's pose on the road: the mass centre's position (X, Y) and the heading ψ, states
//! integrated with Vy and Ω in every stage of a run that records them (a driver steers by them).

use crate::lanes::{Mask, Real};
use crate::tire::elementary::sin_cos;

/// Position of the mass centre in the road frame (X along the initial heading, Y to its left) and
/// the heading ψ from X; also a pose's rate (Ẋ, Ẏ, ψ̇).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pose<R> {
    pub x_m: R,
    pub y_m: R,
    pub heading_rad: R,
}

impl<R: Real> Pose<R> {
    /// At the origin, heading along X: where every run starts.
    pub(crate) fn origin() -> Self {
        let zero = R::splat(0.0);
        Pose { x_m: zero, y_m: zero, heading_rad: zero }
    }

    /// (sin ψ, cos ψ), in the lanes' own operations (Cephes, the same bits on every engine path).
    #[inline(always)]
    pub(crate) fn heading_sin_cos(&self) -> (R, R) {
        sin_cos(self.heading_rad)
    }

    /// Stage `s` of an RK4 step from this pose (`offsets`: h/2, h/2, h; `rates`: the earlier
    /// stages') with its (sin ψ, cos ψ): stage 0's from [`sin_cos`], kept in `start_heading`, each
    /// later stage's turned from it ([`Pose::turned_heading`]), a quarter of the cost.
    #[inline(always)]
    pub(crate) fn stage(
        &self,
        s: usize,
        offsets: &[R; 3],
        rates: &[Self; 4],
        start_heading: &mut (R, R),
    ) -> (Self, (R, R)) {
        if s == 0 {
            *start_heading = self.heading_sin_cos();
            return (*self, *start_heading);
        }
        let at = self.advanced(offsets[s - 1], &rates[s - 1]);
        (at, at.turned_heading(*start_heading, offsets[s - 1] * rates[s - 1].heading_rad))
    }

    /// (sin, cos) of this pose's heading, reached from one with (sin, cos) `from` by the turn
    /// `delta`: the angle sum with sin Δ and cos Δ from their series to Δ⁷ and Δ⁸ where |Δ| ≤ 1/16
    /// (a stage's turn; the terms left out are below 1e-16 of the result), [`sin_cos`] where a
    /// lane turns farther.
    #[inline(always)]
    fn turned_heading(&self, (sin, cos): (R, R), delta: R) -> (R, R) {
        let z = delta * delta;
        let c = |k: f64| R::splat(k);
        let sin_d = delta + delta * z * (c(-1.0 / 6.0) + z * (c(1.0 / 120.0) + z * c(-1.0 / 5040.0)));
        let cos_d = c(1.0) + z * (c(-0.5) + z * (c(1.0 / 24.0) + z * (c(-1.0 / 720.0) + z * c(1.0 / 40320.0))));
        let turned = (sin * cos_d + cos * sin_d, cos * cos_d - sin * sin_d);
        let small = delta.abs().le(c(0.0625));
        if small.all() {
            return turned;
        }
        let direct = self.heading_sin_cos();
        (R::select(small, turned.0, direct.0), R::select(small, turned.1, direct.1))
    }

    /// Ẋ = Vx·cosψ − Vy·sinψ, Ẏ = Vx·sinψ + Vy·cosψ, ψ̇ = Ω: the body-frame velocity turned into
    /// the road frame, (sin ψ, cos ψ) given.
    #[inline(always)]
    pub(crate) fn rate_at((sin, cos): (R, R), vx: R, vy: R, yaw_rate: R) -> Self {
        Pose { x_m: vx * cos - vy * sin, y_m: vx * sin + vy * cos, heading_rad: yaw_rate }
    }

    /// self + dt·rate.
    #[inline(always)]
    pub(crate) fn advanced(&self, dt: R, rate: &Self) -> Self {
        Pose {
            x_m: self.x_m + dt * rate.x_m,
            y_m: self.y_m + dt * rate.y_m,
            heading_rad: self.heading_rad + dt * rate.heading_rad,
        }
    }

    /// The classic RK4 update self + (h/6)(k1 + 2k2 + 2k3 + k4) from the four stages' rates.
    #[inline(always)]
    pub(crate) fn rk4(&self, sixth_h: R, k: &[Self; 4]) -> Self {
        let two = R::splat(2.0);
        let sum = |f: fn(&Self) -> R| f(&k[0]) + two * f(&k[1]) + two * f(&k[2]) + f(&k[3]);
        Pose {
            x_m: self.x_m + sixth_h * sum(|p| p.x_m),
            y_m: self.y_m + sixth_h * sum(|p| p.y_m),
            heading_rad: self.heading_rad + sixth_h * sum(|p| p.heading_rad),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Pose;

    /// A stage's (sin ψ, cos ψ) turned from the step's start lies within 2 ulp of 1 (2^-51) of
    /// libm's sin and cos of the stage's heading, for the turns a stage makes, on headings where
    /// ψ + Δ is exact (multiples of 2^-20 and 2^-32: else the sum's own rounding, up to half an
    /// ulp of ψ, is measured); a turn past 1/16 rad takes the heading's own sin_cos.
    #[test]
    fn a_turned_heading_is_the_headings_sin_cos() {
        let mut worst = 0.0f64;
        for i in -7 * (1 << 10)..=7 * (1 << 10) {
            let psi = i as f64 * 2f64.powi(-10) + 2f64.powi(-20);
            for turn in [0.0, 1.0, -3.0, 5_368_709.0, -30_064_771.0, 134_217_728.0, -268_435_456.0] {
                let turn = turn * 2f64.powi(-32);
                let start = Pose { x_m: 0.0, y_m: 0.0, heading_rad: psi };
                let rates = [Pose { x_m: 0.0, y_m: 0.0, heading_rad: turn }; 4];
                let mut start_heading = (0.0, 0.0);
                start.stage(0, &[1.0; 3], &rates, &mut start_heading);
                let (at, (sin, cos)) = start.stage(1, &[1.0; 3], &rates, &mut start_heading);
                assert_eq!(at.heading_rad - turn, psi, "ψ + Δ exact");
                worst = worst.max((sin - at.heading_rad.sin()).abs()).max((cos - at.heading_rad.cos()).abs());
            }
            let far = Pose { x_m: 0.0, y_m: 0.0, heading_rad: 0.07 };
            let mut start_heading = (0.0, 0.0);
            let start = Pose { x_m: 0.0, y_m: 0.0, heading_rad: psi };
            start.stage(0, &[1.0; 3], &[far; 4], &mut start_heading);
            let (at, heading) = start.stage(1, &[1.0; 3], &[far; 4], &mut start_heading);
            assert_eq!(heading, at.heading_sin_cos());
        }
        assert!(worst <= 2f64.powi(-51), "worst {worst:e}");
    }
}

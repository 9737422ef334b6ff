//! The vehicle's pose on the road: the mass centre's position (X, Y) and the heading ψ, states
//! integrated with Vy and Ω in every stage of a run that records them (a driver steers by them).

use crate::lanes::Real;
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

    /// Ẋ = Vx·cosψ − Vy·sinψ, Ẏ = Vx·sinψ + Vy·cosψ, ψ̇ = Ω: the body-frame velocity turned into the road frame.
    #[inline(always)]
    pub(crate) fn rate(&self, vx: R, vy: R, yaw_rate: R) -> Self {
        self.rate_at(self.heading_sin_cos(), vx, vy, yaw_rate)
    }

    /// [`Pose::rate`] with (sin ψ, cos ψ) given.
    #[inline(always)]
    pub(crate) fn rate_at(&self, (sin, cos): (R, R), vx: R, vy: R, yaw_rate: R) -> Self {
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

//! Forward-mode automatic differentiation: a dual number x + Σ ẋₖ·εₖ (εₖ·εⱼ = 0) implementing
//! [`Real`], so the physics written over `Real` computes exact first derivatives with its value.
//! Nested (`Dual<Dual<f64, K>, N>`) it carries mixed second derivatives, as the understeer
//! gradient's derivatives with respect to the parameters need.

// Direction loops index every operand by direction number.
#![allow(clippy::needless_range_loop)]

use crate::lanes::Real;
use crate::params::{Param, Params};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A value and its derivatives along `N` directions; comparisons and selects look at the value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<T, const N: usize> {
    /// The value.
    pub re: T,
    /// ∂value/∂direction k.
    pub du: [T; N],
}

impl<T: Real<Mask = bool>, const N: usize> Dual<T, N> {
    /// A constant (every derivative zero).
    #[inline(always)]
    pub fn constant(re: T) -> Self {
        Dual { re, du: [T::splat(0.0); N] }
    }

    /// The independent variable of direction `k` at value `re`.
    #[inline(always)]
    pub fn variable(re: T, k: usize) -> Self {
        let mut d = Self::constant(re);
        d.du[k] = T::splat(1.0);
        d
    }

    /// The chain rule: f(self) with value `value` and derivative f′(self) = `slope`.
    #[inline(always)]
    fn chain(self, value: T, slope: T) -> Self {
        Dual { re: value, du: std::array::from_fn(|k| slope * self.du[k]) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Add for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Dual { re: self.re + o.re, du: std::array::from_fn(|k| self.du[k] + o.du[k]) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Sub for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Dual { re: self.re - o.re, du: std::array::from_fn(|k| self.du[k] - o.du[k]) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Mul for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    #[allow(clippy::suspicious_arithmetic_impl)] // the product rule
    fn mul(self, o: Self) -> Self {
        Dual { re: self.re * o.re, du: std::array::from_fn(|k| self.du[k] * o.re + self.re * o.du[k]) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Div for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    #[allow(clippy::suspicious_arithmetic_impl)] // the quotient rule
    fn div(self, o: Self) -> Self {
        let q = self.re / o.re;
        Dual { re: q, du: std::array::from_fn(|k| (self.du[k] - q * o.du[k]) / o.re) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Neg for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Dual { re: -self.re, du: std::array::from_fn(|k| -self.du[k]) }
    }
}

impl<T: Real<Mask = bool>, const N: usize> Real for Dual<T, N> {
    type Mask = bool;
    const LANES: usize = 1;
    const CARRIES_DERIVATIVES: bool = true;
    #[inline(always)]
    fn value(self) -> Self {
        Self::constant(self.re.value())
    }
    #[inline(always)]
    fn derivatives_within(self, x: Self, tol: f64) -> bool {
        self.re.derivatives_within(x.re, tol)
            && self
                .du
                .iter()
                .zip(&x.du)
                .all(|(&r, &d)| r.abs().le(T::splat(tol) * (T::splat(1.0) + d.abs())) && r.derivatives_within(d, tol))
    }
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Self::constant(T::splat(v))
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        Self::splat(f(0))
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self.re.lane(0)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, T::splat(0.5) / r)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        let sign = if self.re.lt(T::splat(0.0)) { -1.0 } else { 1.0 };
        self.chain(self.re.abs(), T::splat(sign))
    }
    #[inline(always)]
    fn atan(self) -> Self {
        let one = T::splat(1.0);
        self.chain(self.re.atan(), one / (one + self.re * self.re))
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.chain(self.re.sin(), self.re.cos())
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.chain(self.re.cos(), -self.re.sin())
    }
    #[inline(always)]
    fn lt(self, rhs: Self) -> bool {
        self.re.lt(rhs.re)
    }
    #[inline(always)]
    fn le(self, rhs: Self) -> bool {
        self.re.le(rhs.re)
    }
    #[inline(always)]
    fn gt(self, rhs: Self) -> bool {
        self.re.gt(rhs.re)
    }
    #[inline(always)]
    fn eq(self, rhs: Self) -> bool {
        self.re.eq(rhs.re)
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.du.iter().all(|d| d.is_finite())
    }
    #[inline(always)]
    fn select(mask: bool, t: Self, f: Self) -> Self {
        if mask {
            t
        } else {
            f
        }
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }
    #[inline(always)]
    fn all_within(self, lo: f64, hi: f64) -> bool {
        self.re.all_within(lo, hi)
    }
    #[inline(always)]
    fn all_zero_or_within(self, lo: f64, hi: f64) -> bool {
        self.re.all_zero_or_within(lo, hi)
    }
}

/// A vehicle getter's value at `p` and its derivative along each of `chunk`'s parameters: a
/// getter reads one field affinely (possibly scaled, as deg/kN to rad/N), so a difference
/// quotient over any step is exact up to rounding; a second step checks it.
pub(crate) struct SeededGetter<const N: usize> {
    pub(crate) value: Dual<f64, N>,
    /// The getter moves with `chunk[j]`.
    pub(crate) read: [bool; N],
    /// The two steps' quotients disagree: the getter is not affine in `chunk[j]`.
    pub(crate) not_affine: [bool; N],
}

pub(crate) fn seeded_getter<const N: usize>(p: &Params, chunk: &[Param], f: fn(&Params) -> f64) -> SeededGetter<N> {
    let base = f(p);
    let mut out = SeededGetter { value: Dual::constant(base), read: [false; N], not_affine: [false; N] };
    for (j, &q) in chunk.iter().enumerate() {
        let x = p.get(q);
        let step = if x != 0.0 { x.abs() } else { 1.0 };
        let slope = |s: f64| {
            let mut moved = *p;
            moved.set(q, x + s);
            (f(&moved) - base) / s
        };
        let (s1, s2) = (slope(step), slope(0.5 * step));
        out.read[j] = s1 != 0.0 || s2 != 0.0;
        out.not_affine[j] = out.read[j] && (s1 - s2).abs() > 1e-12 * s1.abs().max(s2.abs());
        out.value.du[j] = s1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    type D2 = Dual<f64, 2>;

    #[test]
    fn derivatives_of_the_elementary_functions_are_exact() {
        let (xv, yv) = (0.7f64, -1.3f64);
        let (x, y) = (D2::variable(xv, 0), D2::variable(yv, 1));
        let g = (x * x + y * y).sqrt() + x.atan() * y + (x * y).sin() / y - (-x).abs();
        let r = (xv * xv + yv * yv).sqrt();
        let dx = xv / r + yv / (1.0 + xv * xv) + (xv * yv).cos() - 1.0;
        let dy = yv / r + xv.atan() + ((xv * yv).cos() * xv * yv - (xv * yv).sin()) / (yv * yv);
        assert!((g.du[0] - dx).abs() < 1e-15 && (g.du[1] - dy).abs() < 1e-15, "{:?} vs {dx} {dy}", g.du);
        assert!(!(x / D2::splat(0.0)).is_finite() && (x * y).is_finite());
    }

    #[test]
    fn nested_duals_carry_the_mixed_second_derivative() {
        // f = x²·y with x seeded in both levels: ∂²f/∂x² = 2y
        type Inner = Dual<f64, 1>;
        let x = Dual::<Inner, 1>::variable(Inner::variable(3.0, 0), 0);
        let y = Dual::<Inner, 1>::constant(Inner::constant(5.0));
        let f = x * x * y;
        assert_eq!(f.re.re, 45.0);
        assert_eq!(f.du[0].re, 30.0);
        assert_eq!(f.du[0].du[0], 10.0);
    }
}

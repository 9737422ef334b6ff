//! Arc tangent, sine and cosine written in [`Real`]'s own operations (Cephes' `atan.c` and `sin.c`,
//! Moshier 1989), so the lane paths evaluate them in vector registers instead of one libm call
//! per lane. Each is one fixed sequence of IEEE operations without FMA: every engine path
//! computes the same bits, within 2 ulp of the exact value (tested against libm).

// The coefficients are Cephes' as printed, so they can be checked against its source.
#![allow(clippy::excessive_precision)]

use crate::lanes::{Mask, Real};
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, FRAC_PI_4};

/// tan(3π/8): above it atan x = π/2 + atan(−1/x).
const TAN_3PI_8: f64 = 2.41421356237309504880;
/// Above it (and up to tan(3π/8)) atan x = π/4 + atan((x − 1)/(x + 1)).
const ATAN_MIDDLE: f64 = 0.66;
/// π/2 − `FRAC_PI_2`: the bits of π/2 a double leaves out.
const PI_2_LOW: f64 = 6.123233995736765886130e-17;
/// atan t = t + t·z·P(z)/Q(z), z = t², |t| ≤ 0.66 (Q monic).
const ATAN_P: [f64; 5] = [
    -8.750608600031904122785e-1,
    -1.615753718733365076637e1,
    -7.500855792314704667340e1,
    -1.228866684490136173410e2,
    -6.485021904942025371773e1,
];
const ATAN_Q: [f64; 5] = [
    2.485846490142306297962e1,
    1.650270098316988542046e2,
    4.328810604912902668951e2,
    4.853903996359136964868e2,
    1.945506571482613964425e2,
];
/// π/2 in three parts short enough that k times each is exact for k < 2^26 (Cody and Waite).
const PI_2_PARTS: [f64; 3] =
    [2.0 * 7.85398125648498535156e-1, 2.0 * 3.77489470793079817668e-8, 2.0 * 2.69515142907905952645e-15];
/// sin r = r + r·z·S(z), cos r = 1 − z/2 + z²·C(z), z = r², |r| ≤ π/4.
const SIN_P: [f64; 6] = [
    1.58962301576546568060e-10,
    -2.50507477628578072866e-8,
    2.75573136213857245213e-6,
    -1.98412698295895385996e-4,
    8.33333333332211858878e-3,
    -1.66666666666666307295e-1,
];
const COS_P: [f64; 6] = [
    -1.13585365213876817300e-11,
    2.08757008419747316778e-9,
    -2.75573141792967388112e-7,
    2.48015872888517045348e-5,
    -1.38888888888730564116e-3,
    4.16666666666665929218e-2,
];
/// 1.5·2^52: (x + this) − this is x rounded to the nearest integer, for |x| < 2^51.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// Up to this |x| the three-part reduction is accurate; beyond it (and for non-finite x) the
/// sine is libm's.
const SIN_REDUCED_MAX: f64 = 1.0e5;

/// c₀·zⁿ⁻¹ + … + cₙ₋₁ by Horner's rule. A plain loop, not `Iterator::fold`: for a wide `R` (a
/// [`crate::lanes::Pair`] of lanes) the compiler left the fold out of line, and so built it
/// without the engine's target features (SSE2 code, 14 % of a file-tire run on `avx2`).
#[inline(always)]
fn polynomial<R: Real, const N: usize>(z: R, c: &[f64; N]) -> R {
    horner(z, R::splat(c[0]), &c[1..])
}

/// zⁿ + c₀·zⁿ⁻¹ + … + cₙ₋₁ by Horner's rule.
#[inline(always)]
fn monic<R: Real, const N: usize>(z: R, c: &[f64; N]) -> R {
    horner(z, z + R::splat(c[0]), &c[1..])
}

/// Horner's steps acc·z + k for each k of `rest`, from `acc`.
#[inline(always)]
fn horner<R: Real>(z: R, mut acc: R, rest: &[f64]) -> R {
    for &k in rest {
        acc = acc * z + R::splat(k);
    }
    acc
}

/// The nearest integer to x (ties to even), for |x| < 2^51: a constant, so of a dual number's
/// value alone (its derivative parts would otherwise pass through the sum as if k moved with x).
#[inline(always)]
fn round<R: Real>(x: R) -> R {
    (x.value() + R::splat(ROUNDER)) - R::splat(ROUNDER)
}

/// The lanes where the integer k is odd.
#[inline(always)]
fn odd<R: Real>(k: R) -> R::Mask {
    let half = k * R::splat(0.5);
    !round(half).eq(half)
}

/// atan x: Cephes' reduction of |x| to [0, 0.66] and its 4/5 rational approximation.
#[inline(always)]
pub(crate) fn atan<R: Real>(x: R) -> R {
    let (zero, one) = (R::splat(0.0), R::splat(1.0));
    let a = x.abs();
    let outer = a.gt(R::splat(TAN_3PI_8));
    let middle = !outer & a.gt(R::splat(ATAN_MIDDLE));
    let y = if (outer | middle).any() {
        let t = R::select(outer, -one, R::select(middle, a - one, a))
            / R::select(outer, a, R::select(middle, a + one, one));
        let base = R::select(outer, R::splat(FRAC_PI_2), R::select(middle, R::splat(FRAC_PI_4), zero));
        let low = R::select(outer, R::splat(PI_2_LOW), R::select(middle, R::splat(0.5 * PI_2_LOW), zero));
        base + (atan_series(t) + low)
    } else {
        // every lane in the inner range: t = |x| (a division by 1 left out), and the base and low
        // parts are +0, which leave the non-negative series' bits as they are
        atan_series(a)
    };
    R::select(x.lt(zero), -y, y)
}

/// atan t for |t| ≤ 0.66: t + t·z·P(z)/Q(z), z = t². A function, not a closure: a closure is
/// compiled out of line without the engine's target features where the compiler declines it.
#[inline(always)]
fn atan_series<R: Real>(t: R) -> R {
    let z = t * t;
    t * (z * polynomial(z, &ATAN_P) / monic(z, &ATAN_Q)) + t
}

/// Below it a · 2/π rounds to k = 0, so [`sin_cos`]'s reduced angle is |x| itself.
const SIN_UNREDUCED_MAX: f64 = 0.78;

/// sin x: [`sin_cos`]'s sine. Where every lane is within [`SIN_UNREDUCED_MAX`] (a Magic Formula's
/// sin(C·atan ·) away from the force's peak) the reduction, the cosine's polynomial and the
/// quadrant's selects are left out: k = 0 there, so the bits are the same.
#[inline(always)]
pub(crate) fn sin<R: Real>(x: R) -> R {
    let a = x.abs();
    if a.le(R::splat(SIN_UNREDUCED_MAX)).all() {
        let z = a * a;
        let sine = a + a * z * polynomial(z, &SIN_P);
        return R::select(x.lt(R::splat(0.0)), -sine, sine);
    }
    sin_cos(x).0
}

/// (sin x, cos x) from one reduction: Cephes' polynomials of the reduced angle, each by k's
/// quadrant: sin by k mod 4 and x's sign, cos (even) by k mod 4 alone.
#[inline(always)]
pub(crate) fn sin_cos<R: Real>(x: R) -> (R, R) {
    let (zero, one) = (R::splat(0.0), R::splat(1.0));
    let a = x.abs();
    let k = round(a * R::splat(FRAC_2_PI));
    let r = ((a - k * R::splat(PI_2_PARTS[0])) - k * R::splat(PI_2_PARTS[1])) - k * R::splat(PI_2_PARTS[2]);
    let z = r * r;
    let sine = r + r * z * polynomial(z, &SIN_P);
    let cosine = (one - z * R::splat(0.5)) + z * z * polynomial(z, &COS_P);
    let odd_k = odd(k);
    let upper_half = odd(round((k - R::select(odd_k, one, zero)) * R::splat(0.5)));
    let negative = x.lt(zero);
    let negate_sin = (upper_half & !negative) | (!upper_half & negative);
    let negate_cos = (upper_half & !odd_k) | (!upper_half & odd_k);
    let (s, c) = (R::select(odd_k, cosine, sine), R::select(odd_k, sine, cosine));
    let (s, c) = (R::select(negate_sin, -s, s), R::select(negate_cos, -c, c));
    let reduced = a.le(R::splat(SIN_REDUCED_MAX));
    if reduced.all() {
        (s, c)
    } else {
        far_sin_cos(x, reduced, (s, c))
    }
}

/// [`sin_cos`] where some lane lies beyond the reduction's range: libm's there. Out of line and
/// cold, so the compiler cannot hoist the libm calls (pure intrinsics) out of the rare branch and
/// call them for every lane at every use (it did: 5 % of a lane-change study).
#[cold]
#[inline(never)]
fn far_sin_cos<R: Real>(x: R, reduced: R::Mask, (s, c): (R, R)) -> (R, R) {
    (R::select(reduced, s, x.sin()), R::select(reduced, c, x.cos()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::Lanes;

    /// |f − g| in units in the last place of g.
    fn ulps(f: f64, g: f64) -> f64 {
        if f == g {
            return 0.0;
        }
        let ulp = f64::from_bits(g.abs().to_bits() + 1) - g.abs();
        (f - g).abs() / ulp
    }

    fn points() -> impl Iterator<Item = f64> {
        // every magnitude from 1e-12 to 1e6 on a log grid, with both signs, and the reduction's edges
        let grid = (0..=18_000).map(|i| 10f64.powf(-12.0 + i as f64 * 1e-3));
        let edges = [0.0, 0.66, TAN_3PI_8, FRAC_PI_4, FRAC_PI_2, 3.0 * FRAC_PI_4, std::f64::consts::PI, 1e5];
        grid.chain(edges).flat_map(|x| [x, -x, f64::from_bits(x.to_bits() + 1)])
    }

    #[test]
    fn atan_and_sin_are_within_two_ulp_of_libm() {
        let (mut worst_atan, mut worst_sin) = (0.0f64, 0.0f64);
        for x in points() {
            worst_atan = worst_atan.max(ulps(atan(x), x.atan()));
            if x.abs() <= 1e3 {
                // libm is correctly rounded within 1 ulp here; near kπ the ulp of sin is tiny,
                // so the error is measured in ulp of the larger of |sin x| and 2^-30
                let s = x.sin();
                let scale = if s.abs() < 2f64.powi(-30) { 2f64.powi(-30) } else { s };
                worst_sin =
                    worst_sin.max((sin(x) - s).abs() / (f64::from_bits(scale.abs().to_bits() + 1) - scale.abs()));
            }
        }
        assert!(worst_atan <= 2.0, "atan: {worst_atan} ulp");
        assert!(worst_sin <= 2.0, "sin: {worst_sin} ulp");
    }

    #[test]
    fn in_dual_numbers_sin_and_cos_carry_their_derivatives() {
        use crate::dual::Dual;
        for x in [-7.0, -2.0, -0.3, 0.0, 0.4, 1.2, 2.9, 5.5] {
            let d = Dual::<f64, 1> { re: x, du: [1.0] };
            let (s, c) = sin_cos(d);
            assert!((s.du[0] - x.cos()).abs() < 1e-14 && (c.du[0] + x.sin()).abs() < 1e-14, "{x}: {s:?} {c:?}");
            assert!((sin(d).du[0] - x.cos()).abs() < 1e-14, "{x}");
        }
    }

    #[test]
    fn sin_cos_is_within_two_ulp_of_libm_in_every_lane() {
        let mut worst = 0.0f64;
        let xs: Vec<f64> = points().filter(|x| x.abs() <= 1e3).collect();
        let ulps_of = |f: f64, g: f64| {
            let scale = if g.abs() < 2f64.powi(-30) { 2f64.powi(-30) } else { g };
            (f - g).abs() / (f64::from_bits(scale.abs().to_bits() + 1) - scale.abs())
        };
        for x in &xs {
            let (s, c) = sin_cos(*x);
            assert!(ulps_of(s, x.sin()) <= 2.0, "sin {x}");
            let libm = x.cos();
            let scale = if libm.abs() < 2f64.powi(-30) { 2f64.powi(-30) } else { libm };
            worst = worst.max((c - libm).abs() / (f64::from_bits(scale.abs().to_bits() + 1) - scale.abs()));
        }
        assert!(worst <= 2.0, "cos: {worst} ulp");
        for chunk in xs.chunks_exact(8) {
            let (s, c) = sin_cos(Lanes::<8>::from_fn(|k| chunk[k]));
            for (k, x) in chunk.iter().enumerate() {
                assert_eq!(
                    (s.lane(k).to_bits(), c.lane(k).to_bits()),
                    (sin_cos(*x).0.to_bits(), sin_cos(*x).1.to_bits())
                );
            }
        }
        // beyond the reduction's range: libm's
        assert_eq!(sin_cos(3e5).1, 3e5f64.cos());
    }

    #[test]
    fn the_specials_are_those_of_libm() {
        assert_eq!(atan(f64::INFINITY), FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -FRAC_PI_2);
        assert!(atan(f64::NAN).is_nan() && sin(f64::NAN).is_nan() && sin(f64::INFINITY).is_nan());
        assert_eq!(sin(1e7), 1e7f64.sin(), "beyond the reduced range: libm's");
        assert_eq!((atan(0.0), sin(0.0)), (0.0, 0.0));
    }

    #[test]
    fn the_unreduced_sine_is_sin_cos_s_sine() {
        let xs = points().filter(|x| x.abs() <= 1.0).chain([SIN_UNREDUCED_MAX, -SIN_UNREDUCED_MAX, FRAC_PI_4]);
        for x in xs {
            assert_eq!(sin(x).to_bits(), sin_cos(x).0.to_bits(), "sin({x})");
        }
        assert_eq!(round(SIN_UNREDUCED_MAX * FRAC_2_PI), 0.0);
    }

    #[test]
    fn the_inner_ranges_shortcuts_give_the_full_paths_bits() {
        // a lane beyond the inner range (lane 7) sends the whole vector through the full path,
        // while each value alone takes the shortcut
        let inner: Vec<f64> = points().filter(|x| x.abs() <= ATAN_MIDDLE).step_by(7).collect();
        for chunk in inner.chunks_exact(7) {
            let l = Lanes::<8>::from_fn(|k| if k < 7 { chunk[k] } else { 2.0 });
            let (la, ls) = (atan(l), sin(l));
            for (k, &x) in chunk.iter().enumerate() {
                assert_eq!(la.0[k].to_bits(), atan(x).to_bits(), "atan({x})");
                assert_eq!(ls.0[k].to_bits(), sin(x).to_bits(), "sin({x})");
            }
        }
    }

    #[test]
    fn lanes_compute_the_scalar_bits() {
        let xs: Vec<f64> = points().step_by(97).collect();
        for chunk in xs.chunks_exact(8) {
            let l = Lanes::<8>(chunk.try_into().unwrap());
            let (la, ls) = (atan(l), sin(l));
            for (i, &x) in chunk.iter().enumerate() {
                assert_eq!(la.0[i].to_bits(), atan(x).to_bits(), "atan({x})");
                assert_eq!(ls.0[i].to_bits(), sin(x).to_bits(), "sin({x})");
            }
        }
    }
}

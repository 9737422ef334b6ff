//! Number types the physics is written over: `f64` (one run) and `Lanes<W>` (W runs in lock-step).
//!
//! Every operation is a plain IEEE-754 operation applied lane by lane, in the order the caller
//! writes it, so a lane of `Lanes<W>` computes bit for bit what `f64` computes for the same run.
//! Branches are written as `select`, which evaluates both sides and picks one per lane.
//! [`Divisor`] divides by a value shared over many divisions through its reciprocal, with
//! Markstein's correction, and still returns the correctly rounded quotient `a / b`.

// Lane loops index every operand by lane number: the form the vectorizer turns into one instruction.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// A per-lane boolean.
pub trait Mask: Copy + std::fmt::Debug + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self> {
    /// True when some lane is set.
    fn any(self) -> bool;
    /// True when every lane is set.
    fn all(self) -> bool;
}

/// A floating-point value per lane.
pub trait Real:
    Copy
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    type Mask: Mask;
    /// Number of runs carried side by side.
    const LANES: usize;
    fn splat(v: f64) -> Self;
    /// Builds a value lane by lane.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// Lane `i` as a scalar.
    fn lane(self, i: usize) -> f64;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    /// Arc tangent from the platform's libm, lane by lane (identical in every path).
    fn atan(self) -> Self;
    /// Sine from the platform's libm, lane by lane (identical in every path).
    fn sin(self) -> Self;
    /// Cosine from the platform's libm, lane by lane (identical in every path).
    fn cos(self) -> Self;
    fn lt(self, rhs: Self) -> Self::Mask;
    fn le(self, rhs: Self) -> Self::Mask;
    fn gt(self, rhs: Self) -> Self::Mask;
    fn eq(self, rhs: Self) -> Self::Mask;
    fn is_finite(self) -> Self::Mask;
    /// `t` where `mask` is set, `f` elsewhere.
    fn select(mask: Self::Mask, t: Self, f: Self) -> Self;
    /// self·b + c with one rounding (a hardware FMA only where the code is compiled with one).
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// True when every lane's magnitude lies in [lo, hi] (so never for 0, ±∞ or NaN); lo ≤ hi, both positive.
    fn all_within(self, lo: f64, hi: f64) -> bool;
    /// True when every lane is ±0 or has its magnitude in [lo, hi].
    fn all_zero_or_within(self, lo: f64, hi: f64) -> bool;
    /// Whether the type carries derivative parts beside its value (a dual number), which an
    /// iteration must converge as well as the value; false for plain numbers and lanes.
    const CARRIES_DERIVATIVES: bool = false;
    /// The value alone, its derivative parts zero (the number itself where it has none).
    #[inline(always)]
    fn value(self) -> Self {
        self
    }
    /// Whether every derivative part of `self` (a residual) lies within tol·(1 + |x's part|);
    /// true where there are none.
    #[inline(always)]
    fn derivatives_within(self, _x: Self, _tol: f64) -> bool {
        true
    }
    /// Per lane, `tables[c][k]` (c = 0, 1, 2), k the number of entries of `sorted` (ascending)
    /// the lane is not ≤ (a NaN lane gets some k); `None` where the type has no fast lookup.
    #[inline(always)]
    fn sorted_lookup(self, _sorted: &[f64; 16], _tables: &[[f64; 16]; 3]) -> Option<[Self; 3]> {
        None
    }
}

/// |x| ∈ [lo, hi] on the bit patterns: one subtraction and one unsigned comparison.
#[inline(always)]
fn within(x: f64, lo: f64, hi: f64) -> bool {
    (x.to_bits() & !(1u64 << 63)).wrapping_sub(lo.to_bits()) <= hi.to_bits() - lo.to_bits()
}

/// |x| ∈ [lo, hi] or x = ±0.
#[inline(always)]
fn zero_or_within(x: f64, lo: f64, hi: f64) -> bool {
    within(x, lo, hi) | (x.to_bits() << 1 == 0)
}

/// Divisors a [`Divisor`] shares a reciprocal for: 2^-256 ≤ |b| ≤ 2^256, so 1/b is normal.
pub const SHARED_DIVISOR_RANGE: (f64, f64) = (pow2(-256), pow2(256));
/// Dividends it divides with the correction: 2^-700 ≤ |a| ≤ 2^700, so the quotient stays within
/// 2^±956 and both remainders a − q·b are exact (a's exponent is above −968); others divide.
pub const SHARED_DIVIDEND_RANGE: (f64, f64) = (pow2(-700), pow2(700));

/// 2^k for a normal exponent k.
pub(crate) const fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Markstein's division from y = RN(1/b): q0 = a·y, one correction makes q1 faithful, a second
/// makes q2 = RN(a/b) (Markstein 1990; Muller et al., Handbook of FP Arithmetic, §4.9).
/// Only for a, b in the shared ranges, with hardware FMA; [`Divisor::divide`] checks both.
#[inline(always)]
pub fn markstein_div<R: Real>(a: R, b: R, y: R) -> R {
    let q0 = a * y;
    let e0 = q0.mul_add(b, -a);
    let q1 = (-e0).mul_add(y, q0);
    let e1 = q1.mul_add(b, -a);
    (-e1).mul_add(y, q1)
}

/// A divisor used by many divisions (a per-run constant, or a value frozen for a step): divides
/// through its shared reciprocal where that is exact and cheaper, otherwise with `/`.
#[derive(Clone, Copy, Debug)]
pub struct Divisor<R> {
    /// b.
    pub value: R,
    /// RN(1/b), meaningful only when `shared`.
    recip: R,
    /// Every lane of b is in [`SHARED_DIVISOR_RANGE`] and the caller asked for FMA division.
    shared: bool,
    /// `shared`, and every lane of b is positive: then ±0 dividends divide exactly too.
    shared_positive: bool,
}

impl<R: Real> Divisor<R> {
    /// Divides with `/` always: the reference path.
    #[inline(always)]
    pub fn plain(b: R) -> Self {
        Divisor { value: b, recip: b, shared: false, shared_positive: false }
    }

    /// Shares RN(1/b) (one true division, now) when `fma` is set and b is in range.
    #[inline(always)]
    pub fn new(b: R, fma: bool) -> Self {
        let (lo, hi) = SHARED_DIVISOR_RANGE;
        if fma && b.all_within(lo, hi) {
            let shared_positive = R::splat(0.0).lt(b).all();
            Divisor { value: b, recip: R::splat(1.0) / b, shared: true, shared_positive }
        } else {
            Self::plain(b)
        }
    }

    /// The same divisor with FMA division switched on or off.
    #[inline(always)]
    pub fn fused(self, fma: bool) -> Self {
        Self::new(self.value, fma)
    }

    /// a / b, bit for bit, whichever way it is computed.
    #[inline(always)]
    pub fn divide(&self, a: R) -> R {
        let (lo, hi) = SHARED_DIVIDEND_RANGE;
        if self.shared && a.all_within(lo, hi) {
            markstein_div(a, self.value, self.recip)
        } else {
            a / self.value
        }
    }

    /// a / b, bit for bit, without checking a: `vouched` is the caller's proof that every lane of
    /// a is ±0 or in [`SHARED_DIVIDEND_RANGE`] (for b > 0, Markstein's steps keep a zero's sign).
    #[inline(always)]
    pub fn divide_vouched(&self, a: R, vouched: bool) -> R {
        if self.shared_positive && vouched {
            markstein_div(a, self.value, self.recip)
        } else {
            a / self.value
        }
    }
}

impl Mask for bool {
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn all(self) -> bool {
        self
    }
}

impl Real for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn atan(self) -> Self {
        f64::atan(self)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn lt(self, rhs: Self) -> bool {
        self < rhs
    }
    #[inline(always)]
    fn le(self, rhs: Self) -> bool {
        self <= rhs
    }
    #[inline(always)]
    fn gt(self, rhs: Self) -> bool {
        self > rhs
    }
    #[inline(always)]
    fn eq(self, rhs: Self) -> bool {
        self == rhs
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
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
        f64::mul_add(self, b, c)
    }
    #[inline(always)]
    fn all_within(self, lo: f64, hi: f64) -> bool {
        within(self, lo, hi)
    }
    #[inline(always)]
    fn all_zero_or_within(self, lo: f64, hi: f64) -> bool {
        zero_or_within(self, lo, hi)
    }
}

/// W runs side by side, structure-of-arrays style.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes<const W: usize>(pub [f64; W]);

/// One boolean per lane, stored as all-ones / all-zeros words so selects become blends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(64))]
pub struct LaneMask<const W: usize>(pub [u64; W]);

macro_rules! lanewise {
    ($w:ident, |$i:ident| $e:expr) => {{
        let mut out = [0.0f64; $w];
        for $i in 0..$w {
            out[$i] = $e;
        }
        Lanes(out)
    }};
}

macro_rules! maskwise {
    ($w:ident, |$i:ident| $e:expr) => {{
        let mut out = [0u64; $w];
        for $i in 0..$w {
            out[$i] = if $e { u64::MAX } else { 0 };
        }
        LaneMask(out)
    }};
}

macro_rules! binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const W: usize> $tr for Lanes<W> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, rhs: Self) -> Self {
                lanewise!(W, |i| self.0[i] $op rhs.0[i])
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);
binop!(Div, div, /);

impl<const W: usize> Neg for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        lanewise!(W, |i| -self.0[i])
    }
}

impl<const W: usize> BitAnd for LaneMask<W> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, rhs: Self) -> Self {
        let mut out = [0u64; W];
        for i in 0..W {
            out[i] = self.0[i] & rhs.0[i];
        }
        LaneMask(out)
    }
}

impl<const W: usize> BitOr for LaneMask<W> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, rhs: Self) -> Self {
        let mut out = [0u64; W];
        for i in 0..W {
            out[i] = self.0[i] | rhs.0[i];
        }
        LaneMask(out)
    }
}

impl<const W: usize> Not for LaneMask<W> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        let mut out = [0u64; W];
        for i in 0..W {
            out[i] = !self.0[i];
        }
        LaneMask(out)
    }
}

impl<const W: usize> LaneMask<W> {
    /// Lane `i` as a bool.
    #[inline(always)]
    pub fn get(self, i: usize) -> bool {
        self.0[i] != 0
    }
}

impl<const W: usize> Mask for LaneMask<W> {
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().fold(0, |acc, m| acc | m) != 0
    }
    #[inline(always)]
    fn all(self) -> bool {
        self.0.iter().fold(u64::MAX, |acc, m| acc & m) != 0
    }
}

impl<const W: usize> Real for Lanes<W> {
    type Mask = LaneMask<W>;
    const LANES: usize = W;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lanes([v; W])
    }
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        Lanes(std::array::from_fn(f))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        lanewise!(W, |i| self.0[i].sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        lanewise!(W, |i| self.0[i].abs())
    }
    #[inline(always)]
    fn atan(self) -> Self {
        lanewise!(W, |i| self.0[i].atan())
    }
    #[inline(always)]
    fn sin(self) -> Self {
        lanewise!(W, |i| self.0[i].sin())
    }
    #[inline(always)]
    fn cos(self) -> Self {
        lanewise!(W, |i| self.0[i].cos())
    }
    #[inline(always)]
    fn lt(self, rhs: Self) -> Self::Mask {
        maskwise!(W, |i| self.0[i] < rhs.0[i])
    }
    #[inline(always)]
    fn le(self, rhs: Self) -> Self::Mask {
        maskwise!(W, |i| self.0[i] <= rhs.0[i])
    }
    #[inline(always)]
    fn gt(self, rhs: Self) -> Self::Mask {
        maskwise!(W, |i| self.0[i] > rhs.0[i])
    }
    #[inline(always)]
    fn eq(self, rhs: Self) -> Self::Mask {
        maskwise!(W, |i| self.0[i] == rhs.0[i])
    }
    #[inline(always)]
    fn is_finite(self) -> Self::Mask {
        maskwise!(W, |i| self.0[i].is_finite())
    }
    #[inline(always)]
    fn select(mask: Self::Mask, t: Self, f: Self) -> Self {
        let mut out = [0.0f64; W];
        for i in 0..W {
            let m = mask.0[i];
            out[i] = f64::from_bits((t.0[i].to_bits() & m) | (f.0[i].to_bits() & !m));
        }
        Lanes(out)
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        lanewise!(W, |i| self.0[i].mul_add(b.0[i], c.0[i]))
    }
    #[inline(always)]
    fn all_within(self, lo: f64, hi: f64) -> bool {
        let mut ok = true;
        for i in 0..W {
            ok &= within(self.0[i], lo, hi);
        }
        ok
    }
    #[inline(always)]
    fn all_zero_or_within(self, lo: f64, hi: f64) -> bool {
        let mut ok = true;
        for i in 0..W {
            ok &= zero_or_within(self.0[i], lo, hi);
        }
        ok
    }
    /// 16 lanes on a CPU with AVX-512: a branchless binary search and table permutes.
    #[inline(always)]
    fn sorted_lookup(self, sorted: &[f64; 16], tables: &[[f64; 16]; 3]) -> Option<[Self; 3]> {
        #[cfg(target_arch = "x86_64")]
        if W == 16 && std::arch::is_x86_feature_detected!("avx512f") {
            let x: [f64; 16] = std::array::from_fn(|i| self.0[i]);
            // SAFETY: AVX-512F was detected at run time just above.
            let out = unsafe { sorted_lookup16_avx512(&x, sorted, tables) };
            return Some(out.map(|t| Lanes(std::array::from_fn(|i| t[i]))));
        }
        None
    }
}

/// [`Real::sorted_lookup`] for 16 lanes (two registers): per register, four steps of a branchless
/// lower bound on `sorted` with `!(x ≤ t)` (so NaN counts as above all), then one two-register
/// permute per table.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
fn sorted_lookup16_avx512(x: &[f64; 16], sorted: &[f64; 16], tables: &[[f64; 16]; 3]) -> [[f64; 16]; 3] {
    use std::arch::x86_64::*;
    let halves = |t: &[f64; 16]| -> (__m512d, __m512d) {
        // SAFETY: `t` holds 16 doubles; unaligned loads of 8 from offsets 0 and 8.
        unsafe { (_mm512_loadu_pd(t.as_ptr()), _mm512_loadu_pd(t.as_ptr().add(8))) }
    };
    let (s_lo, s_hi) = halves(sorted);
    let mut out = [[0.0; 16]; 3];
    for half in 0..2 {
        // SAFETY: `x` holds 16 doubles, `half` is 0 or 1.
        let xv = unsafe { _mm512_loadu_pd(x.as_ptr().add(8 * half)) };
        let mut base = _mm512_setzero_si512();
        for step in [8i64, 4, 2, 1] {
            let probe = _mm512_add_epi64(base, _mm512_set1_epi64(step - 1));
            let t = _mm512_permutex2var_pd(s_lo, probe, s_hi);
            let above = _mm512_cmp_pd_mask::<_CMP_NLE_UQ>(xv, t);
            base = _mm512_mask_add_epi64(base, above, base, _mm512_set1_epi64(step));
        }
        for (c, table) in tables.iter().enumerate() {
            let (lo, hi) = halves(table);
            let v = _mm512_permutex2var_pd(lo, base, hi);
            // SAFETY: out[c] holds 16 doubles; unaligned store of 8 at offset 0 or 8.
            unsafe { _mm512_storeu_pd(out[c].as_mut_ptr().add(8 * half), v) };
        }
    }
    out
}

/// Two independent values side by side (2·`R::LANES` lanes, the first `R`'s then the second's):
/// code written once over [`Real`] evaluates both in one pass, each operation issued for the
/// two at once, so their dependency chains overlap (an axle's two wheels). Lane for lane it
/// computes what `R` computes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pair<R>(pub(crate) [R; 2]);

/// [`Pair`]'s per-lane boolean.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairMask<M>(pub(crate) [M; 2]);

impl<R: Real> Pair<R> {
    #[inline(always)]
    fn map(self, f: impl Fn(R) -> R) -> Self {
        Pair([f(self.0[0]), f(self.0[1])])
    }
    #[inline(always)]
    fn zip(self, rhs: Self, f: impl Fn(R, R) -> R) -> Self {
        Pair([f(self.0[0], rhs.0[0]), f(self.0[1], rhs.0[1])])
    }
    #[inline(always)]
    fn test(self, rhs: Self, f: impl Fn(R, R) -> R::Mask) -> PairMask<R::Mask> {
        PairMask([f(self.0[0], rhs.0[0]), f(self.0[1], rhs.0[1])])
    }
}

impl<M: Mask> Mask for PairMask<M> {
    #[inline(always)]
    fn any(self) -> bool {
        self.0[0].any() | self.0[1].any()
    }
    #[inline(always)]
    fn all(self) -> bool {
        self.0[0].all() & self.0[1].all()
    }
}

impl<M: Mask> BitAnd for PairMask<M> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, rhs: Self) -> Self {
        PairMask([self.0[0] & rhs.0[0], self.0[1] & rhs.0[1]])
    }
}

impl<M: Mask> BitOr for PairMask<M> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, rhs: Self) -> Self {
        PairMask([self.0[0] | rhs.0[0], self.0[1] | rhs.0[1]])
    }
}

impl<M: Mask> Not for PairMask<M> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        PairMask([!self.0[0], !self.0[1]])
    }
}

macro_rules! pair_binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<R: Real> $tr for Pair<R> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, rhs: Self) -> Self {
                self.zip(rhs, |a, b| a $op b)
            }
        }
    };
}
pair_binop!(Add, add, +);
pair_binop!(Sub, sub, -);
pair_binop!(Mul, mul, *);
pair_binop!(Div, div, /);

impl<R: Real> Neg for Pair<R> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<R: Real> Real for Pair<R> {
    type Mask = PairMask<R::Mask>;
    const LANES: usize = 2 * R::LANES;
    const CARRIES_DERIVATIVES: bool = R::CARRIES_DERIVATIVES;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Pair([R::splat(v); 2])
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let first = R::from_fn(&mut f);
        Pair([first, R::from_fn(|i| f(i + R::LANES))])
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        if i < R::LANES {
            self.0[0].lane(i)
        } else {
            self.0[1].lane(i - R::LANES)
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(R::sqrt)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(R::abs)
    }
    #[inline(always)]
    fn atan(self) -> Self {
        self.map(R::atan)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.map(R::sin)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.map(R::cos)
    }
    #[inline(always)]
    fn lt(self, rhs: Self) -> Self::Mask {
        self.test(rhs, R::lt)
    }
    #[inline(always)]
    fn le(self, rhs: Self) -> Self::Mask {
        self.test(rhs, R::le)
    }
    #[inline(always)]
    fn gt(self, rhs: Self) -> Self::Mask {
        self.test(rhs, R::gt)
    }
    #[inline(always)]
    fn eq(self, rhs: Self) -> Self::Mask {
        self.test(rhs, R::eq)
    }
    #[inline(always)]
    fn is_finite(self) -> Self::Mask {
        PairMask([self.0[0].is_finite(), self.0[1].is_finite()])
    }
    #[inline(always)]
    fn select(mask: Self::Mask, t: Self, f: Self) -> Self {
        Pair([R::select(mask.0[0], t.0[0], f.0[0]), R::select(mask.0[1], t.0[1], f.0[1])])
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        Pair([self.0[0].mul_add(b.0[0], c.0[0]), self.0[1].mul_add(b.0[1], c.0[1])])
    }
    #[inline(always)]
    fn all_within(self, lo: f64, hi: f64) -> bool {
        self.0[0].all_within(lo, hi) & self.0[1].all_within(lo, hi)
    }
    #[inline(always)]
    fn all_zero_or_within(self, lo: f64, hi: f64) -> bool {
        self.0[0].all_zero_or_within(lo, hi) & self.0[1].all_zero_or_within(lo, hi)
    }
    #[inline(always)]
    fn value(self) -> Self {
        self.map(R::value)
    }
    #[inline(always)]
    fn derivatives_within(self, x: Self, tol: f64) -> bool {
        self.0[0].derivatives_within(x.0[0], tol) & self.0[1].derivatives_within(x.0[1], tol)
    }
}

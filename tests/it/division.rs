//! The shared-reciprocal division (`lanes::Divisor`, Markstein's correction) returns `a / b` bit
//! for bit: random and adversarial operands, the guard cases (zero, ±∞, NaN, quotients leaving the
//! normal range), in one lane and in 8 and 16 lanes with one lane out of range.

use latdyn::model::{markstein_div, Divisor, Lanes, Real, SHARED_DIVIDEND_RANGE, SHARED_DIVISOR_RANGE};
use proptest::prelude::*;

fn same(a: f64, b: f64) {
    let got = Divisor::new(b, true).divide(a);
    assert_eq!(got.to_bits(), (a / b).to_bits(), "{a:e} / {b:e}: {got:e} vs {:e}", a / b);
}

/// Finite normals with a random mantissa and a binary exponent in `exp`.
fn normal(exp: std::ops::Range<i32>) -> impl Strategy<Value = f64> {
    (any::<bool>(), exp, 0u64..(1 << 52)).prop_map(|(neg, e, m)| {
        let x = f64::from_bits((((e + 1023) as u64) << 52) | m);
        if neg {
            -x
        } else {
            x
        }
    })
}

/// Divisors that stress a reciprocal: powers of two, mantissas of all ones, 1 ± a few ulps, the
/// edges of the shared range, near-subnormal and beyond.
fn adversarial_divisors() -> Vec<f64> {
    let mut out = Vec::new();
    for e in (-1022..=1023).step_by(7).chain([-256, -255, 255, 256, -1, 0, 1]) {
        let p = f64::from_bits(((e + 1023) as u64) << 52);
        let ones = f64::from_bits((((e + 1023) as u64) << 52) | ((1 << 52) - 1));
        out.extend([p, ones, p * (1.0 + f64::EPSILON), p * (1.0 + 3.0 * f64::EPSILON), -p, -ones]);
    }
    let (lo, hi) = SHARED_DIVISOR_RANGE;
    out.extend([lo, hi, lo.next_down(), hi.next_up(), lo.next_up(), hi.next_down()]);
    out.extend([f64::MIN_POSITIVE, 4.9e-324, 1e-310, 3.0, 6.0, 7.0, 10.0, 1.25e-3, 2.0 * 0.625 * 1.41, 0.1]);
    out.extend([0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, f64::MAX, -f64::MAX]);
    out
}

fn adversarial_dividends() -> Vec<f64> {
    let (lo, hi) = SHARED_DIVIDEND_RANGE;
    let mut out = vec![lo, hi, lo.next_down(), hi.next_up(), lo.next_up(), hi.next_down(), 1.0, -1.0, 3.0, 1.0 / 3.0];
    out.extend([0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, f64::MAX, f64::MIN_POSITIVE, 5e-324]);
    out.extend([(1.0f64).next_up(), (2.0f64).next_down(), -(1.5f64).next_up()]);
    out
}

#[test]
fn adversarial_divisors_and_dividends_give_the_true_quotient() {
    for &b in &adversarial_divisors() {
        for &a in &adversarial_dividends() {
            same(a, b);
            same(-a, b);
        }
        // mantissa patterns of the dividend: all ones, one bit, alternating
        for m in [0u64, 1, (1 << 52) - 1, 0x5_5555_5555_5555, 0xa_aaaa_aaaa_aaaa, 1 << 51] {
            for e in [-700, -699, -1, 0, 1, 52, 699] {
                same(f64::from_bits((((e + 1023) as u64) << 52) | m), b);
            }
        }
    }
}

#[test]
fn a_million_random_in_range_quotients_are_correctly_rounded() {
    // xorshift64*: mantissas uniform, exponents across the whole shared range
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        s.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    for _ in 0..1_000_000 {
        let (r1, r2) = (next(), next());
        let a = f64::from_bits(((((r1 >> 52) % 1400) + 1023 - 700) << 52) | (r1 & ((1 << 52) - 1)));
        let b = f64::from_bits(((((r2 >> 52) % 512) + 1023 - 256) << 52) | (r2 & ((1 << 52) - 1)));
        same(a, b);
    }
}

#[test]
fn the_unguarded_steps_are_correct_in_range_and_mul_add_rounds_once() {
    let e = f64::EPSILON;
    assert_eq!((1.0 + e).mul_add(1.0 - e, -1.0), -e * e, "mul_add is fused");
    for (a, b) in [(1.0, 3.0), (2.0, 3.0), (1.0, 10.0), (-7.0, 0.1), (1.0, (2.0f64).next_down())] {
        assert_eq!(markstein_div(a, b, 1.0 / b).to_bits(), (a / b).to_bits());
    }
}

#[test]
fn the_guard_cases_fall_back_to_a_true_division() {
    let specials = [0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 5e-324, -1e-310, f64::MAX, 1.0];
    for &a in &specials {
        for &b in &specials {
            same(a, b);
        }
    }
    // quotients that leave the normal range: their operands are outside the shared ranges
    same(1e-300, 1e300);
    same(1e300, 1e-300);
    same(f64::MIN_POSITIVE, 3.0);
    same(f64::MAX, 0.5);
    // without FMA asked for, nothing is shared
    assert_eq!(Divisor::new(3.0, false).divide(1.0), 1.0 / 3.0);
}

#[test]
fn vouched_dividends_divide_exactly_zeros_with_their_sign() {
    // divide_vouched skips the dividend check: for b > 0 every ±0 and in-range a gives a / b
    // bit for bit; a divisor of either sign that is not positive in every lane divides with `/`
    let (lo, hi) = SHARED_DIVIDEND_RANGE;
    for &b in &adversarial_divisors() {
        for a in [0.0, -0.0, lo, -lo, hi, -hi, 1.0, -3.0, 1.0 / 3.0, 7e-201, -6e200] {
            let got = Divisor::new(b, true).divide_vouched(a, true);
            assert_eq!(got.to_bits(), (a / b).to_bits(), "{a:e} / {b:e}");
        }
    }
    let b = Lanes([2.0, 3.0, 5.0, 7.0, 0.1, 1e10, 1e-10, 6.0]);
    let a = Lanes([0.0, -0.0, 1.0, -1.0, 0.0, -0.0, 2.5, -0.0]);
    let got = Divisor::new(b, true).divide_vouched(a, true);
    for i in 0..8 {
        assert_eq!(got.lane(i).to_bits(), (a.lane(i) / b.lane(i)).to_bits(), "lane {i}");
    }
    let mixed = Lanes([2.0, -3.0, 5.0, 7.0]);
    let got = Divisor::new(mixed, true).divide_vouched(Lanes([0.0, 0.0, -0.0, 1.0]), true);
    assert_eq!(got.lane(1).to_bits(), (0.0f64 / -3.0).to_bits(), "+0 / negative is −0");
}

fn lanes_same<const W: usize>(a: [f64; W], b: [f64; W]) {
    let d = Divisor::new(Lanes(b), true).divide(Lanes(a));
    for i in 0..W {
        assert_eq!(d.lane(i).to_bits(), (a[i] / b[i]).to_bits(), "lane {i}: {:e} / {:e}", a[i], b[i]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn any_operands_give_the_true_quotient(a in any::<u64>(), b in any::<u64>()) {
        let (a, b) = (f64::from_bits(a), f64::from_bits(b));
        let got = Divisor::new(b, true).divide(a);
        prop_assert_eq!(got.to_bits(), (a / b).to_bits());
    }

    #[test]
    fn in_range_operands_give_the_true_quotient(a in normal(-700..700), b in normal(-256..256)) {
        let got = Divisor::new(b, true).divide(a);
        prop_assert_eq!(got.to_bits(), (a / b).to_bits());
    }

    #[test]
    fn lanes_give_the_true_quotient_even_with_one_lane_out_of_range(
        a in prop::array::uniform16(normal(-60..60)),
        b in prop::array::uniform16(normal(-60..60)),
        odd in 0usize..16,
        kind in 0usize..4,
    ) {
        lanes_same::<16>(a, b);
        let a8: [f64; 8] = a[..8].try_into().unwrap();
        let b8: [f64; 8] = b[..8].try_into().unwrap();
        lanes_same::<8>(a8, b8);
        let (mut a, mut b) = (a, b);
        match kind {
            0 => a[odd] = 0.0,
            1 => a[odd] = f64::NAN,
            2 => b[odd] = -0.0,
            _ => a[odd] = 1e-320,
        }
        lanes_same::<16>(a, b);
    }
}

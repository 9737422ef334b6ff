//! Normalized tire lateral force f(ᾱ) of the normalized slip angle ᾱ = Cα·tanα/(µFz)
//! (Appendix A, eqs. A.8–A.9): the piece-wise curve of A.1 and the Magic Formula of A.2.
//! The rest of the model sees only [`TireModel::normalized_force`], or, for a tire given by a
//! Magic Formula property file (`file`, `mf`), its lateral force Fy0(α, Fz).

pub(crate) mod elementary;
mod file;
mod mf;

pub use file::{LateralCoefficients, MfVersion, TireFile, TireSide};
pub use mf::TireScaling;
pub(crate) use mf::{MfLateral, MfWheels};

use crate::lanes::Real;
use serde::{Deserialize, Serialize};

/// Which curve gives the normalized lateral force.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum TireModel {
    /// Appendix A.1: 26 linear segments (13 break points, odd-symmetric), as in the printed code.
    #[default]
    Piecewise,
    /// Appendix A.2: Pacejka's Magic Formula with B′ 0.714, C′ 1.40, D′ 1.00, E′ −0.20.
    MagicFormula,
}

latdyn_core::named_by_strum!(TireModel);

impl TireModel {
    /// f(ᾱ) for each lane.
    #[inline(always)]
    pub fn normalized_force<R: Real>(self, slip: R) -> R {
        self.normalized_force_by::<R, false>(slip)
    }

    /// [`TireModel::normalized_force`], lanes evaluating the piece-wise curve by the chain that
    /// selects coefficients where `COEFFICIENT_CHAIN` (see [`piecewise_by`]).
    #[inline(always)]
    pub(crate) fn normalized_force_by<R: Real, const COEFFICIENT_CHAIN: bool>(self, slip: R) -> R {
        match self {
            TireModel::Piecewise => piecewise_by::<R, COEFFICIENT_CHAIN>(slip),
            TireModel::MagicFormula => magic_formula(slip),
        }
    }
}

/// Break points (p, q) of the positive branch, Appendix A.1 p. 92: p01…p09, p1, pc, p2 with
/// q1…q9, 1, 1, qp2. The curve rises linearly from the origin through each point, is flat at 1
/// between p1 and pc, falls to qp2 at p2 and stays there.
pub(crate) const PIECEWISE_BREAK_POINTS: [(f64, f64); 12] = [
    (0.1, 0.1),
    (0.20, 0.2),
    (0.31, 0.3),
    (0.42, 0.4),
    (0.545, 0.5),
    (0.681, 0.6),
    (0.85, 0.7),
    (1.06, 0.8),
    (1.38, 0.9),
    (2.0, 1.0),
    (3.0, 1.0),
    (8.7, 0.9),
];

/// How a segment of the positive branch is evaluated (eqs. A.12–A.24, as the code writes them).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Segment {
    /// f = (q1/p01)·ᾱ.
    Origin { slope: f64 },
    /// f = 1 (the flat top).
    Flat { value: f64 },
    /// f = ((q_k − q_{k−1})/(p_k − p_{k−1}))·(ᾱ − p_{k−1}) + q_{k−1}.
    Linear { slope: f64, x0: f64, y0: f64 },
}

/// The segments' coefficients, computed at compile time with the code's expressions.
const SEGMENTS: [Segment; 12] = segments();

const fn segments() -> [Segment; 12] {
    let b = PIECEWISE_BREAK_POINTS;
    let mut out = [Segment::Flat { value: 0.0 }; 12];
    out[0] = Segment::Origin { slope: b[0].1 / b[0].0 };
    let mut k = 1;
    while k < 12 {
        let (p, q) = b[k];
        let (p0, q0) = b[k - 1];
        out[k] = if q == q0 {
            Segment::Flat { value: q }
        } else {
            Segment::Linear { slope: (q - q0) / (p - p0), x0: p0, y0: q0 }
        };
        k += 1;
    }
    out
}

#[inline(always)]
fn segment<R: Real>(k: usize, x: R) -> R {
    match SEGMENTS[k] {
        Segment::Origin { slope } => R::splat(slope) * x,
        Segment::Flat { value } => R::splat(value),
        Segment::Linear { slope, x0, y0 } => R::splat(slope) * (x - R::splat(x0)) + R::splat(y0),
    }
}

/// The break points p01…p2 padded with +∞ to 16, and per segment k (the number of break points
/// |ᾱ| is above) slope, x0 and y0 with f = slope·(|ᾱ| − x0) + y0: the origin segment as
/// slope·(|ᾱ| − 0) + 0 and the flat top as 0·(|ᾱ| − 0) + 1, which for finite |ᾱ| ≥ 0 are bit for
/// bit the printed slope·|ᾱ| and 1.
const LOOKUP: ([f64; 16], [[f64; 16]; 3]) = lookup_tables();

const fn lookup_tables() -> ([f64; 16], [[f64; 16]; 3]) {
    let mut upper = [f64::INFINITY; 16];
    let mut coefficients = [[0.0; 16]; 3];
    let mut k = 0;
    while k < 16 {
        let (slope, x0, y0) = if k >= 12 {
            (0.0, 0.0, PIECEWISE_BREAK_POINTS[11].1)
        } else {
            upper[k] = PIECEWISE_BREAK_POINTS[k].0;
            match SEGMENTS[k] {
                Segment::Origin { slope } => (slope, 0.0, 0.0),
                Segment::Flat { value } => (0.0, 0.0, value),
                Segment::Linear { slope, x0, y0 } => (slope, x0, y0),
            }
        };
        coefficients[0][k] = slope;
        coefficients[1][k] = x0;
        coefficients[2][k] = y0;
        k += 1;
    }
    (upper, coefficients)
}

/// The piece-wise curve: the code's 13-branch `if/elseif` on |ᾱ|, negated for ᾱ < 0.
#[inline(always)]
pub fn piecewise<R: Real>(slip: R) -> R {
    piecewise_by::<R, false>(slip)
}

/// [`piecewise`], bit for bit, in one of two chains where lanes have no table lookup: each branch
/// evaluating its segment, or (`COEFFICIENT_CHAIN`) each branch selecting its segment's
/// coefficients, evaluated once. Which is faster depends on the code around it: on an AMD Zen 3
/// the coefficients made the default model 4 % faster and the printed code's step 27 % slower.
#[inline(always)]
pub(crate) fn piecewise_by<R: Real, const COEFFICIENT_CHAIN: bool>(slip: R) -> R {
    let x = slip.abs();
    let upper = |k: usize| R::splat(PIECEWISE_BREAK_POINTS[k].0);
    let qp2 = R::splat(PIECEWISE_BREAK_POINTS[11].1);
    let f = match x.sorted_lookup(&LOOKUP.0, &LOOKUP.1) {
        // the branch |ᾱ| falls in, looked up; beyond p2 (and NaN) qp2, as the chain gives
        Some([slope, x0, y0]) => R::select(x.le(upper(11)), slope * (x - x0) + y0, qp2),
        None if R::LANES == 1 || !COEFFICIENT_CHAIN => {
            // beyond p2: f = qp2; then each earlier branch wins where |ᾱ| ≤ its upper break point
            let mut f = qp2;
            macro_rules! branch {
                ($($k:literal)*) => {$( f = R::select(x.le(upper($k)), segment($k, x), f); )*};
            }
            branch!(11 10 9 8 7 6 5 4 3 2 1 0);
            f
        }
        None => {
            // the same winner's coefficients, as the table lookup gives them, evaluated once
            let [mut slope, mut x0, mut y0] = [R::splat(0.0), R::splat(0.0), qp2];
            for k in (0..12).rev() {
                let within = x.le(upper(k));
                slope = R::select(within, R::splat(LOOKUP.1[0][k]), slope);
                x0 = R::select(within, R::splat(LOOKUP.1[1][k]), x0);
                y0 = R::select(within, R::splat(LOOKUP.1[2][k]), y0);
            }
            R::select(x.le(upper(11)), slope * (x - x0) + y0, qp2)
        }
    };
    // the code evaluates ᾱ ≥ 0 (including −0) on ᾱ itself, ᾱ < 0 as −f(|ᾱ|)
    let positive = R::select(x.le(upper(0)), segment(0, slip), f);
    R::select(slip.lt(R::splat(0.0)), -f, positive)
}

/// Magic Formula coefficients B′, C′, D′, E′ of Appendix A.2 (tire P195/70R-14).
pub(crate) const MAGIC_FORMULA_BCDE: (f64, f64, f64, f64) = (0.714, 1.40, 1.00, -0.20);

/// f = D′·sin(C′·atan(B′·φ)), φ = (1 − E′)·ᾱ + (E′/B′)·atan(B′·ᾱ)  (eqs. A.25–A.27).
#[inline(always)]
pub fn magic_formula<R: Real>(slip: R) -> R {
    let (b, c, d, e) = MAGIC_FORMULA_BCDE;
    let phi = R::splat(1.0 - e) * slip + R::splat(e / b) * (R::splat(b) * slip).atan();
    R::splat(d) * (R::splat(c) * (R::splat(b) * phi).atan()).sin()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The code's branch chain for ᾱ ≥ 0, transcribed literally (Appendix B, p. 116–118).
    fn printed_positive_branch(a: f64) -> f64 {
        let (p01, p02, p03, p04, p05, p06, p07, p08, p09, p1, pc, p2) =
            (0.1, 0.20, 0.31, 0.42, 0.545, 0.681, 0.85, 1.06, 1.38, 2.0, 3.0, 8.7);
        let (q1, q2, q3, q4, q5, q6, q7, q8, q9, qp2) = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.9);
        if a <= p01 {
            (q1 / p01) * a
        } else if a <= p02 {
            ((q2 - q1) / (p02 - p01)) * (a - p01) + q1
        } else if a <= p03 {
            ((q3 - q2) / (p03 - p02)) * (a - p02) + q2
        } else if a <= p04 {
            ((q4 - q3) / (p04 - p03)) * (a - p03) + q3
        } else if a <= p05 {
            ((q5 - q4) / (p05 - p04)) * (a - p04) + q4
        } else if a <= p06 {
            ((q6 - q5) / (p06 - p05)) * (a - p05) + q5
        } else if a <= p07 {
            ((q7 - q6) / (p07 - p06)) * (a - p06) + q6
        } else if a <= p08 {
            ((q8 - q7) / (p08 - p07)) * (a - p07) + q7
        } else if a <= p09 {
            ((q9 - q8) / (p09 - p08)) * (a - p08) + q8
        } else if a <= p1 {
            ((1.0 - q9) / (p1 - p09)) * (a - p09) + q9
        } else if a <= pc {
            1.0
        } else if a <= p2 {
            ((qp2 - 1.0) / (p2 - pc)) * (a - pc) + 1.0
        } else {
            qp2
        }
    }

    #[test]
    fn piecewise_matches_the_printed_branch_chain_bit_for_bit() {
        let mut x = 0.0;
        while x < 12.0 {
            assert_eq!(piecewise(x).to_bits(), printed_positive_branch(x).to_bits(), "at {x}");
            assert_eq!(piecewise(-x).to_bits(), (-printed_positive_branch(x)).to_bits(), "at -{x}");
            x += 0.0037;
        }
        for &(p, q) in &PIECEWISE_BREAK_POINTS {
            assert_eq!(piecewise(p), printed_positive_branch(p));
            assert!((piecewise(p) - q).abs() < 1e-15, "break point ({p}, {q})");
        }
    }

    #[test]
    fn piecewise_by_table_lookup_and_by_coefficient_chain_equals_the_chain_bit_for_bit() {
        use crate::lanes::Lanes;
        use rand::seq::SliceRandom;
        use rand::SeedableRng;
        // every break point and its neighbours, a fine sweep, zeros, infinities and NaN
        let mut xs = vec![0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -f64::NAN, 1e-300, 5e-324, 1e300];
        for &(p, _) in &PIECEWISE_BREAK_POINTS {
            xs.extend([p, p.next_up(), p.next_down(), -p, -p.next_up(), -p.next_down()]);
        }
        xs.extend((0..4000).map(|i| (i as f64 - 2000.0) * 0.0057));
        while xs.len() % 16 != 0 {
            xs.push(0.5);
        }
        // the sweep's neighbours share a few branches; scrambled, a chunk's lanes span many and
        // NaN lanes sit among finite ones
        let mut scrambled = xs.clone();
        scrambled.shuffle(&mut rand_pcg::Pcg64::seed_from_u64(7));
        xs.extend(scrambled);
        for chunk in xs.chunks(16) {
            let lanes = piecewise(Lanes::<16>(chunk.try_into().unwrap()));
            // the coefficient chain of 4 and 8 lanes (16 lanes take the lookup where they can)
            let coefficients: Vec<f64> = chunk
                .chunks(8)
                .flat_map(|c| piecewise_by::<Lanes<8>, true>(Lanes(c.try_into().unwrap())).0)
                .chain(chunk.chunks(4).flat_map(|c| piecewise_by::<Lanes<4>, true>(Lanes(c.try_into().unwrap())).0))
                .collect();
            for (i, &x) in chunk.iter().enumerate() {
                let chain = piecewise(x).to_bits();
                assert_eq!(lanes.0[i].to_bits(), chain, "at {x:e}");
                assert_eq!(coefficients[i].to_bits(), chain, "8 lanes, coefficient chain, at {x:e}");
                assert_eq!(coefficients[16 + i].to_bits(), chain, "4 lanes, coefficient chain, at {x:e}");
            }
        }
    }

    #[test]
    fn piecewise_is_continuous_odd_and_peaks_at_one() {
        let mut prev = piecewise(0.0);
        let mut x = 0.0;
        while x < 20.0 {
            x += 1e-4;
            let f = piecewise(x);
            assert!((f - prev).abs() < 1.1e-4, "jump at {x}");
            assert_eq!(piecewise(-x), -f);
            assert!((0.0..=1.0).contains(&f));
            prev = f;
        }
        assert_eq!(piecewise(2.5), 1.0);
        assert_eq!(piecewise(100.0), 0.9);
        assert_eq!(piecewise(-0.0).to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn magic_formula_and_piecewise_agree_within_0_02_as_figure_a5_shows() {
        // Figure A.5 compares the curves over normalized slip 0…10.
        let mut worst: (f64, f64) = (0.0, 0.0);
        for i in 0..=10_000 {
            let x = i as f64 * 1e-3;
            let d = (magic_formula(x) - piecewise(x)).abs();
            if d > worst.0 {
                worst = (d, x);
            }
        }
        assert!(worst.0 < 0.02, "largest gap {} at ᾱ = {}", worst.0, worst.1);
    }

    #[test]
    fn magic_formula_is_odd_and_starts_with_slope_bcd() {
        let (b, c, d, _) = MAGIC_FORMULA_BCDE;
        let slope = magic_formula(1e-7) / 1e-7;
        assert!((slope - b * c * d).abs() < 1e-6);
        assert_eq!(magic_formula(-0.7), -magic_formula(0.7));
    }
}

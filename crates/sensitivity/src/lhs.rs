//! Latin hypercube samples on the unit cube (McKay, Beckman & Conover 1979), plain or the best of
//! a few by the maximin criterion, as pyDOE3's `lhs` with `criterion=None` or `"maximin"`.

use rand::{Rng, SeedableRng};

use crate::morris::below;
use crate::DesignError;

/// Seeded candidate designs the maximin criterion chooses from: 5, pyDOE3's default `iterations`.
pub const MAXIMIN_CANDIDATES: usize = 5;

/// `points` points in [0,1)^factors, one per stratum [k/n, (k+1)/n) in every factor, uniform
/// within the stratum; `maximin` picks, of MAXIMIN_CANDIDATES seeded candidate designs (the first
/// of which is the plain design of the same seed), the one with the largest minimum pairwise
/// distance (the earliest on ties). Rows are points.
pub fn latin_hypercube(points: usize, factors: usize, seed: u64, maximin: bool) -> Result<Vec<Vec<f64>>, DesignError> {
    if factors == 0 {
        return Err(DesignError::TooFewFactors { min: 1, got: 0 });
    }
    if points == 0 {
        return Err(DesignError::OutOfRange {
            what: "points",
            value: 0.0,
            reason: "a Latin hypercube needs at least one point",
        });
    }
    let too_big =
        DesignError::OutOfRange { what: "points", value: points as f64, reason: "the design does not fit in memory" };
    // Refuse a size that cannot be allocated instead of aborting on it.
    Vec::<f64>::new().try_reserve_exact(points.checked_mul(factors).ok_or(too_big.clone())?).map_err(|_| too_big)?;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut best = one_design(points, factors, &mut rng);
    if maximin && points > 1 {
        let mut best_distance = min_distance(&best);
        for _ in 1..MAXIMIN_CANDIDATES {
            let candidate = one_design(points, factors, &mut rng);
            let distance = min_distance(&candidate);
            if distance > best_distance {
                (best, best_distance) = (candidate, distance);
            }
        }
    }
    Ok(best)
}

/// Smallest Euclidean distance between two points of `design`.
pub fn min_distance(design: &[Vec<f64>]) -> f64 {
    let mut min = f64::INFINITY;
    for (i, p) in design.iter().enumerate() {
        for q in &design[i + 1..] {
            min = min.min(p.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>());
        }
    }
    min.sqrt()
}

/// One Latin hypercube: per factor, a random permutation of the strata and a uniform offset in each.
fn one_design(points: usize, factors: usize, rng: &mut impl Rng) -> Vec<Vec<f64>> {
    let n = points as f64;
    let mut design = vec![vec![0.0; factors]; points];
    for j in 0..factors {
        let mut strata: Vec<usize> = (0..points).collect();
        for i in (1..points).rev() {
            strata.swap(i, below(rng, i as u64 + 1) as usize);
        }
        for (row, &k) in design.iter_mut().zip(&strata) {
            let (lo, hi) = (k as f64 / n, (k + 1) as f64 / n);
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            // Rounding can carry lo + u (hi − lo) up to hi; keep the point inside its stratum.
            row[j] = (lo + u * (hi - lo)).min(hi.next_down());
        }
    }
    design
}

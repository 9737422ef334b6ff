//! Morris (1991) one-at-a-time trajectories on a p-level grid, in SALib's layout (trajectory by
//! trajectory, D + 1 rows each), optionally the best-spread subset of a larger candidate pool
//! (Campolongo, Cariboni & Saltelli 2007).

use rand::{Rng, SeedableRng};

use crate::DesignError;

/// How the r trajectories are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MorrisSelection {
    /// The first r trajectories drawn.
    Random,
    /// Campolongo et al. 2007: of `candidates` drawn trajectories (the first r of which are the
    /// Random design), the r with the largest spread, found by greedy addition then pairwise
    /// exchange to a local maximum (see [`MorrisDesign::new`]).
    Optimised { candidates: usize },
}

/// Where a run sits: its trajectory and its step along it (0 = the starting point).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MorrisRun {
    pub trajectory: u64,
    /// 0..=D; step s > 0 differs from step s − 1 in exactly one factor.
    pub step: u64,
}

/// A Morris design held whole: r × (D+1) rows of D unit-cube values on the grid
/// {0, 1/(p−1), …, 1}.
#[derive(Debug, Clone)]
pub struct MorrisDesign {
    factors: usize,
    trajectories: usize,
    levels: usize,
    values: Vec<f64>,
}

impl MorrisDesign {
    /// levels p ≥ 2 and even (SALib only warns on odd p, whose grid makes Δ-steps unbalanced; we
    /// refuse it), r ≥ 2 trajectories, factors ≥ 2, candidates > r.
    ///
    /// Each trajectory follows Morris / SALib's `_generate_trajectory`,
    /// B* = (J x* + Δ/2((2B − J)D* + J))P*: a start x* drawn from the lower half of the grid, a
    /// random direction D* (±1) and a random order P* per factor, so factor i sits at x*_i or
    /// x*_i + Δ and switches once. Randomness is our own seeded PCG64 (not numpy's). Optimised
    /// selection maximises Campolongo's spread (see [`MorrisDesign::spread`]): start from the
    /// farthest pair, add the candidate that raises the spread most until r are chosen, then swap
    /// a chosen for an unchosen candidate while the best swap raises it (a local maximum, like
    /// SALib's LocalOptimisation in aim though not in steps); the chosen keep their draw order.
    pub fn new(
        factors: usize,
        trajectories: usize,
        levels: usize,
        seed: u64,
        selection: MorrisSelection,
    ) -> Result<Self, DesignError> {
        if factors < 2 {
            return Err(DesignError::TooFewFactors { min: 2, got: factors });
        }
        if levels < 2 || !levels.is_multiple_of(2) {
            return Err(DesignError::OutOfRange {
                what: "levels",
                value: levels as f64,
                reason: "Morris needs an even number of grid levels, at least 2 (odd grids bias the steps)",
            });
        }
        if trajectories < 2 {
            return Err(DesignError::OutOfRange {
                what: "trajectories",
                value: trajectories as f64,
                reason: "Morris needs at least 2 trajectories",
            });
        }
        let drawn = match selection {
            MorrisSelection::Random => trajectories,
            MorrisSelection::Optimised { candidates } if candidates > trajectories => candidates,
            MorrisSelection::Optimised { candidates } => {
                return Err(DesignError::OutOfRange {
                    what: "candidates",
                    value: candidates as f64,
                    reason: "the candidate pool must be larger than the number of trajectories chosen",
                });
            }
        };
        let per_trajectory = (factors + 1) * factors;
        let too_big = DesignError::OutOfRange {
            what: "trajectories",
            value: drawn as f64,
            reason: "the design does not fit in memory",
        };
        let mut values = Vec::new();
        let total = drawn.checked_mul(per_trajectory).ok_or(too_big.clone())?;
        values.try_reserve_exact(total).map_err(|_| too_big.clone())?;
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        for _ in 0..drawn {
            push_trajectory(&mut values, factors, levels, &mut rng);
        }
        let mut design = MorrisDesign { factors, trajectories: drawn, levels, values };
        if drawn > trajectories {
            let chosen = design.best_spread(trajectories).ok_or(too_big)?;
            let mut kept = Vec::with_capacity(trajectories * per_trajectory);
            for t in chosen {
                kept.extend_from_slice(design.trajectory(t));
            }
            design.values = kept;
            design.trajectories = trajectories;
        }
        Ok(design)
    }

    /// r × (D+1).
    pub fn len(&self) -> u64 {
        (self.trajectories * (self.factors + 1)) as u64
    }

    /// Always false: r ≥ 2.
    pub fn is_empty(&self) -> bool {
        false
    }

    pub fn levels(&self) -> usize {
        self.levels
    }

    pub fn factors(&self) -> usize {
        self.factors
    }

    pub fn trajectories(&self) -> usize {
        self.trajectories
    }

    /// p / (2(p−1)), SALib's step (`_compute_delta`).
    pub fn delta(&self) -> f64 {
        self.levels as f64 / (2.0 * (self.levels as f64 - 1.0))
    }

    /// Unit-cube values (on the grid {0, 1/(p−1), …, 1}) of run `run`, and where it sits; an
    /// empty slice for `run ≥ len()`.
    pub fn run(&self, run: u64) -> (&[f64], MorrisRun) {
        let steps = self.factors as u64 + 1;
        let at = MorrisRun { trajectory: run / steps, step: run % steps };
        let values = usize::try_from(run)
            .ok()
            .and_then(|r| self.values.get(r * self.factors..(r + 1) * self.factors))
            .unwrap_or(&[]);
        (values, at)
    }

    /// Campolongo et al.'s distance between trajectories `a` and `b`, as SALib computes it: the
    /// sum of the Euclidean distances between every point of one and every point of the other,
    /// 0 for identical trajectories.
    pub fn distance(&self, a: usize, b: usize) -> f64 {
        let (ta, tb) = (self.trajectory(a), self.trajectory(b));
        if ta == tb {
            return 0.0;
        }
        let d = self.factors;
        let mut sum = 0.0;
        for p in ta.chunks_exact(d) {
            for q in tb.chunks_exact(d) {
                sum += p.iter().zip(q).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt();
            }
        }
        sum
    }

    /// Campolongo et al.'s spread of the design's trajectories, √(Σ over pairs of distance²), the
    /// quantity optimised selection maximises (SALib's `sum_distances`).
    pub fn spread(&self) -> f64 {
        let r = self.trajectories;
        (0..r)
            .flat_map(|a| (a + 1..r).map(move |b| (a, b)))
            .map(|(a, b)| self.distance(a, b).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    fn trajectory(&self, t: usize) -> &[f64] {
        let n = (self.factors + 1) * self.factors;
        &self.values[t * n..(t + 1) * n]
    }

    /// Indices (ascending) of `r` trajectories of large spread: greedy addition from the farthest
    /// pair, then best-improvement exchanges until none raises the sum of squared distances.
    /// None when the distance matrix does not fit in memory.
    fn best_spread(&self, r: usize) -> Option<Vec<usize>> {
        let m = self.trajectories;
        let mut d2 = Vec::new();
        d2.try_reserve_exact(m.checked_mul(m)?).ok()?;
        d2.resize(m * m, 0.0);
        for a in 0..m {
            for b in a + 1..m {
                let d = self.distance(a, b).powi(2);
                d2[a * m + b] = d;
                d2[b * m + a] = d;
            }
        }
        let d2 = |a: usize, b: usize| d2[a * m + b];
        let mut chosen = vec![false; m];
        let (mut first, mut second) = (0, 1);
        for a in 0..m {
            for b in a + 1..m {
                if d2(a, b) > d2(first, second) {
                    (first, second) = (a, b);
                }
            }
        }
        // gain[x] = Σ over chosen c of d²(x, c): what x adds to the squared spread.
        let mut gain = vec![0.0; m];
        let take = |x: usize, chosen: &mut [bool], gain: &mut [f64]| {
            chosen[x] = true;
            gain.iter_mut().enumerate().for_each(|(y, g)| *g += d2(x, y));
        };
        take(first, &mut chosen, &mut gain);
        take(second, &mut chosen, &mut gain);
        for _ in 2..r {
            let best = (0..m).filter(|&x| !chosen[x]).fold(None, |best: Option<usize>, x| match best {
                Some(b) if gain[b] >= gain[x] => Some(b),
                _ => Some(x),
            })?;
            take(best, &mut chosen, &mut gain);
        }
        // Each accepted exchange raises the squared spread, so this ends; the cap is a safeguard.
        for _ in 0..100 * m {
            let total: f64 = (0..m).filter(|&x| chosen[x]).map(|x| gain[x]).sum::<f64>() / 2.0;
            let mut best = (0.0, 0, 0);
            for out in (0..m).filter(|&x| chosen[x]) {
                for inn in (0..m).filter(|&x| !chosen[x]) {
                    let delta = gain[inn] - d2(inn, out) - gain[out];
                    if delta > best.0 {
                        best = (delta, out, inn);
                    }
                }
            }
            let (delta, out, inn) = best;
            if delta <= 1e-12 * total {
                break;
            }
            chosen[out] = false;
            gain.iter_mut().enumerate().for_each(|(y, g)| *g -= d2(out, y));
            take(inn, &mut chosen, &mut gain);
        }
        Some((0..m).filter(|&x| chosen[x]).collect())
    }
}

/// Appends one trajectory (D + 1 rows) to `values`: P* (the order factors move in), D* (up or
/// down) and x* (the start level, lower half of the grid) drawn in SALib's order.
fn push_trajectory(values: &mut Vec<f64>, factors: usize, levels: usize, rng: &mut impl Rng) {
    let mut order: Vec<usize> = (0..factors).collect();
    for i in (1..factors).rev() {
        order.swap(i, below(rng, i as u64 + 1) as usize);
    }
    let up: Vec<bool> = (0..factors).map(|_| rng.next_u64() >> 63 == 1).collect();
    let half = levels / 2;
    let start: Vec<usize> = (0..factors).map(|_| below(rng, half as u64) as usize).collect();
    // Level of factor i before its move and after: x* and x* + Δ, Δ = (p/2) grid steps.
    let mut level: Vec<usize> = (0..factors).map(|i| if up[i] { start[i] } else { start[i] + half }).collect();
    let grid = (levels - 1) as f64;
    values.extend(level.iter().map(|&l| l as f64 / grid));
    for &i in &order {
        level[i] = if up[i] { start[i] + half } else { start[i] };
        values.extend(level.iter().map(|&l| l as f64 / grid));
    }
}

/// A uniform integer in 0..n (n ≥ 1), by Lemire's multiply-and-reject, kept local so the stream
/// does not depend on `rand` features.
pub(crate) fn below(rng: &mut impl Rng, n: u64) -> u64 {
    let threshold = n.wrapping_neg() % n;
    loop {
        let wide = u128::from(rng.next_u64()) * u128::from(n);
        if wide as u64 >= threshold {
            return (wide >> 64) as u64;
        }
    }
}

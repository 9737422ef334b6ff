//! Saltelli's (2002) cross-sampled design for Sobol' indices, run for run in the layout of SALib
//! 1.6's `SALib.sample.sobol.sample`, so its rows feed `SALib.analyze.sobol` and ours alike.

use crate::sobol_seq::{SobolSequence, MAX_DIMENSION};
use crate::DesignError;

/// Which of Saltelli's matrices a run belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Block {
    /// The base matrix A.
    A,
    /// A with one column taken from B.
    AB,
    /// B with one column taken from A (second-order designs only).
    BA,
    /// The base matrix B.
    B,
}

impl Block {
    pub fn name(self) -> &'static str {
        match self {
            Block::A => "A",
            Block::AB => "AB",
            Block::BA => "BA",
            Block::B => "B",
        }
    }
}

/// Where a run sits in the design.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SaltelliRun {
    /// The base sample (row of A and B) the run is built from, 0-based.
    pub sample_index: u64,
    pub block: Block,
    /// The column swapped, for AB and BA.
    pub factor: Option<usize>,
}

/// Saltelli's design on a 2D-dimensional Sobol' sequence: base point i gives A = its first D
/// coordinates and B = the last D; runs are generated on demand.
#[derive(Debug, Clone)]
pub struct SaltelliDesign {
    factors: usize,
    base_samples: u64,
    second_order: bool,
    sequence: SobolSequence,
}

impl SaltelliDesign {
    /// `base_samples` = N must be a power of two (DesignError::NotPowerOfTwo), factors ≥ 2
    /// (TooFewFactors) and 2·factors ≤ MAX_DIMENSION. `scramble_seed` None gives SALib's
    /// `scramble=False` rows exactly; Some(seed) uses our Owen scrambling (not SALib's LMS+shift).
    pub fn new(
        factors: usize,
        base_samples: u64,
        second_order: bool,
        scramble_seed: Option<u64>,
    ) -> Result<Self, DesignError> {
        if factors < 2 {
            return Err(DesignError::TooFewFactors { min: 2, got: factors });
        }
        if !base_samples.is_power_of_two() {
            return Err(DesignError::NotPowerOfTwo { n: base_samples });
        }
        let dimension = 2 * factors;
        if dimension > MAX_DIMENSION {
            return Err(DesignError::DimensionTooHigh { factors, dimension, max: MAX_DIMENSION });
        }
        let rows = if second_order { 2 * factors as u64 + 2 } else { factors as u64 + 2 };
        if base_samples.checked_mul(rows).is_none() {
            return Err(DesignError::OutOfRange {
                what: "base_samples",
                value: base_samples as f64,
                reason: "the number of runs would overflow a u64",
            });
        }
        let sequence = SobolSequence::new(dimension, scramble_seed)?;
        Ok(SaltelliDesign { factors, base_samples, second_order, sequence })
    }

    /// Sobol' points skipped before the first base sample: none, as SALib 1.6 does by default
    /// (`skip_values=0`: `qmc.Sobol(...)` is not fast-forwarded). The plain sequence then starts at
    /// the origin, but its first N = 2^k points form a balanced net; dropping or skipping points
    /// breaks that balance and slows convergence (Owen 2020, "On dropping the first Sobol' point").
    pub fn skipped_points(&self) -> u64 {
        0
    }

    /// D + 2 runs per base sample, or 2D + 2 with second-order indices.
    pub fn rows_per_sample(&self) -> u64 {
        let d = self.factors as u64;
        if self.second_order {
            2 * d + 2
        } else {
            d + 2
        }
    }

    /// N × rows_per_sample.
    pub fn len(&self) -> u64 {
        self.base_samples * self.rows_per_sample()
    }

    /// Always false: N ≥ 1 and D ≥ 2.
    pub fn is_empty(&self) -> bool {
        false
    }

    pub fn factors(&self) -> usize {
        self.factors
    }

    pub fn base_samples(&self) -> u64 {
        self.base_samples
    }

    pub fn second_order(&self) -> bool {
        self.second_order
    }

    /// Run `run` (0-based, < len) as a unit-cube point in `out` (len = factors), with its block.
    /// Per base sample the order is SALib's: A, AB_1…AB_D, (BA_1…BA_D), B. Runs past `len()`
    /// continue with the following base samples (the sequence is extensible). Fills
    /// `out[..min(len, factors)]`.
    pub fn run(&self, run: u64, out: &mut [f64]) -> SaltelliRun {
        let d = self.factors;
        let rows = self.rows_per_sample();
        let (sample_index, k) = (run / rows, (run % rows) as usize);
        let mut ab = vec![0.0; 2 * d];
        self.sequence.point(self.skipped_points() + sample_index, &mut ab);
        let (a, b) = ab.split_at(d);
        let (block, factor) = match k {
            0 => (Block::A, None),
            k if k <= d => (Block::AB, Some(k - 1)),
            k if k as u64 == rows - 1 => (Block::B, None),
            k => (Block::BA, Some(k - 1 - d)),
        };
        for (j, o) in out.iter_mut().enumerate().take(d) {
            let from_b = match block {
                Block::A => false,
                Block::B => true,
                Block::AB => factor == Some(j),
                Block::BA => factor != Some(j),
            };
            *o = if from_b { b[j] } else { a[j] };
        }
        SaltelliRun { sample_index, block, factor }
    }
}

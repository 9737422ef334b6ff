//! Variance-based (Sobol') sensitivity indices from outputs in Saltelli run order, computed as SALib 1.6
//! `SALib.analyze.sobol.analyze` computes them, with bootstrap intervals drawn from a seeded Pcg64 so that
//! the same outputs and seed always give bit-identical results.

use rand::distr::{Distribution, Uniform};
use rand::SeedableRng;
use statrs::distribution::{ContinuousCDF, Normal};

/// Bootstrap settings for the confidence intervals (SALib's `num_resamples`, `conf_level`, `seed`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bootstrap {
    /// Number of resamples, at least 2 (the spread is a sample standard deviation).
    pub resamples: usize,
    /// Two-sided confidence level, strictly between 0 and 1.
    pub confidence: f64,
    /// Seed of the Pcg64 that draws the resample indices.
    pub seed: u64,
}

impl Default for Bootstrap {
    /// SALib's defaults (100 resamples, 95 %), seed 0.
    fn default() -> Self {
        Bootstrap { resamples: 100, confidence: 0.95, seed: 0 }
    }
}

impl Bootstrap {
    /// Checks the settings and returns SALib's multiplier Z = Φ⁻¹(0.5 + confidence/2).
    pub(crate) fn z(&self) -> Result<f64, AnalyzeError> {
        if self.resamples < 2 {
            return Err(AnalyzeError::TooFewResamples { got: self.resamples });
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            return Err(AnalyzeError::BadConfidence { value: self.confidence });
        }
        let p = 0.5 + self.confidence / 2.0;
        let z = if p < 1.0 { Normal::standard().inverse_cdf(p) } else { f64::INFINITY };
        if !z.is_finite() {
            return Err(AnalyzeError::BadConfidence { value: self.confidence });
        }
        Ok(z)
    }

    /// The generator every resample index is drawn from.
    pub(crate) fn rng(&self) -> rand_pcg::Pcg64 {
        rand_pcg::Pcg64::seed_from_u64(self.seed)
    }
}

/// A point estimate with its normal-approximation bootstrap interval, as SALib reports it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    pub estimate: f64,
    /// Half-width of the interval, SALib's `*_conf`: Z · sd(bootstrap replicates, ddof = 1).
    pub conf: f64,
    /// `estimate − conf`.
    pub ci_low: f64,
    /// `estimate + conf`.
    pub ci_high: f64,
}

impl Estimate {
    /// The estimate with the symmetric interval `estimate ∓ conf`.
    pub fn new(estimate: f64, conf: f64) -> Self {
        Estimate { estimate, conf, ci_low: estimate - conf, ci_high: estimate + conf }
    }

    /// Whether the interval reaches zero, i.e. the index is not distinguishable from none at this level.
    pub fn contains_zero(&self) -> bool {
        self.ci_low <= 0.0 && 0.0 <= self.ci_high
    }
}

/// First, total and (optionally) second order Sobol' indices of one output.
#[derive(Debug, Clone, PartialEq)]
pub struct SobolIndices {
    /// N, the number of base samples (rows of A and of B) the indices were estimated from.
    pub base_samples: usize,
    /// S1 per factor (Saltelli 2010).
    pub first: Vec<Estimate>,
    /// ST per factor (Jansen 1999).
    pub total: Vec<Estimate>,
    /// S2 for each pair j < k in lexicographic order (Saltelli 2002); empty without second order.
    pub second: Vec<(usize, usize, Estimate)>,
}

/// Outputs (or a Morris design) that cannot be analysed as given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalyzeError {
    #[error("needs at least one factor")]
    NoFactors,
    #[error("{len} outputs are not a whole number of base samples of {rows_per_sample} runs each (check the factor count and second-order setting used for the design)")]
    WrongLength { len: usize, rows_per_sample: usize },
    #[error("{got} base samples (or trajectories) given, at least {min} needed")]
    TooFewSamples { got: usize, min: usize },
    #[error("output of run {row} is not finite")]
    NonFinite { row: usize },
    #[error("the bootstrap needs at least 2 resamples, got {got}")]
    TooFewResamples { got: usize },
    #[error("confidence level {value} must lie strictly between 0 and 1 (with a finite normal quantile)")]
    BadConfidence { value: f64 },
    #[error("a convergence table needs N divisible by 4, got N = {base_samples}")]
    NotDivisibleBy4 { base_samples: usize },
    #[error("a Morris grid needs at least 2 levels, got {levels}")]
    TooFewLevels { levels: usize },
    #[error("{x_len} design values do not match {y_len} outputs × {factors} factors")]
    DesignShape { x_len: usize, y_len: usize, factors: usize },
    #[error("design row {row}, factor {factor}: {value} is not a finite value in the unit cube [0, 1]")]
    OutsideUnitCube { row: usize, factor: usize, value: f64 },
    #[error("trajectory {trajectory}, step {step}: {changed} factors change, a Morris step changes exactly one")]
    NotOneAtATime { trajectory: usize, step: usize, changed: usize },
    #[error(
        "trajectory {trajectory}: factor {factor} moves {moves} times, a Morris trajectory moves each factor once"
    )]
    FactorNotMovedOnce { trajectory: usize, factor: usize, moves: usize },
    #[error("trajectory {trajectory}, step {step}: step size {size} is not Δ = {delta} of a {levels}-level grid")]
    StepMismatch { trajectory: usize, step: usize, size: f64, delta: f64, levels: usize },
}

/// Where A, AB_j, BA_j and B sit in one base sample's block of runs.
#[derive(Debug, Clone, Copy)]
struct Layout {
    factors: usize,
    second: bool,
    /// Runs per base sample: D + 2, or 2D + 2 with second order.
    step: usize,
}

impl Layout {
    fn new(factors: usize, second: bool) -> Result<Self, AnalyzeError> {
        if factors == 0 {
            return Err(AnalyzeError::NoFactors);
        }
        let step = if second { 2 * factors + 2 } else { factors + 2 };
        Ok(Layout { factors, second, step })
    }

    /// Number of base samples in `len` outputs.
    fn base_samples(&self, len: usize) -> Result<usize, AnalyzeError> {
        if !len.is_multiple_of(self.step) {
            return Err(AnalyzeError::WrongLength { len, rows_per_sample: self.step });
        }
        let n = len / self.step;
        if n < MIN_BASE_SAMPLES {
            return Err(AnalyzeError::TooFewSamples { got: n, min: MIN_BASE_SAMPLES });
        }
        Ok(n)
    }

    fn pairs(&self) -> usize {
        if self.second {
            self.factors * (self.factors - 1) / 2
        } else {
            0
        }
    }
}

/// Fewest base samples for which the variance of [A; B] and a bootstrap are defined.
const MIN_BASE_SAMPLES: usize = 2;

/// The sample means one estimate needs, over a selection of base samples (all of them, or one resample).
#[derive(Debug, Clone)]
struct Moments {
    /// var([A; B]) with ddof 0, two-pass as numpy.
    var: f64,
    /// Smallest and largest value in [A; B].
    min: f64,
    max: f64,
    /// mean(B·(AB_j − A)) per factor.
    first: Vec<f64>,
    /// mean((A − AB_j)²) per factor.
    total: Vec<f64>,
    /// mean(BA_j·AB_k − A·B) per pair j < k.
    second: Vec<f64>,
}

impl Moments {
    fn new(lay: &Layout) -> Self {
        Moments {
            var: 0.0,
            min: 0.0,
            max: 0.0,
            first: vec![0.0; lay.factors],
            total: vec![0.0; lay.factors],
            second: vec![0.0; lay.pairs()],
        }
    }

    /// Fills the moments from the first `n` base samples of the standardised outputs `z`, base
    /// sample i counted `weight(i)` times (1 for the estimate, its multiplicity in a resample for
    /// the bootstrap, so a resample is read in order rather than gathered at random).
    fn fill(&mut self, z: &[f64], lay: &Layout, n: usize, weight: impl Fn(usize) -> f64) {
        let (d, step) = (lay.factors, lay.step);
        let mut sum = 0.0;
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in (0..n).filter(|&i| weight(i) != 0.0) {
            let base = i * step;
            let (a, b) = (z[base], z[base + step - 1]);
            sum += weight(i) * (a + b);
            min = min.min(a).min(b);
            max = max.max(a).max(b);
        }
        let mean = sum / (2 * n) as f64;
        self.first.fill(0.0);
        self.total.fill(0.0);
        self.second.fill(0.0);
        let mut dev = 0.0;
        for i in (0..n).filter(|&i| weight(i) != 0.0) {
            let w = weight(i);
            let block = &z[i * step..][..step];
            let (a, b) = (block[0], block[step - 1]);
            dev += w * ((a - mean) * (a - mean) + (b - mean) * (b - mean));
            let ab = &block[1..=d];
            for (j, &abj) in ab.iter().enumerate() {
                self.first[j] += w * (b * (abj - a));
                self.total[j] += w * ((a - abj) * (a - abj));
            }
            if lay.second {
                let ba = &block[d + 1..=2 * d];
                let ab_times_b = a * b;
                let mut p = 0;
                for j in 0..d {
                    for &abk in &ab[j + 1..] {
                        self.second[p] += w * (ba[j] * abk - ab_times_b);
                        p += 1;
                    }
                }
            }
        }
        let inv = 1.0 / n as f64;
        self.first.iter_mut().chain(self.total.iter_mut()).chain(self.second.iter_mut()).for_each(|m| *m *= inv);
        self.var = dev / (2 * n) as f64;
        self.min = min;
        self.max = max;
    }

    /// SALib's guarded ratio: zero when [A; B] is (numerically) constant, else `num / var`. (SALib tests the
    /// spread once over all resamples together; per resample it is implied by the variance test, as
    /// var ≤ ptp²/4 ≪ ε.)
    fn ratio(&self, num: f64) -> f64 {
        if self.max - self.min > f64::EPSILON && self.var > f64::EPSILON {
            num / self.var
        } else {
            0.0
        }
    }

    /// S1, ST and S2 (pairs j < k in lexicographic order) appended to `out` in that order.
    fn indices(&self, lay: &Layout, out: &mut Vec<f64>) {
        let s1: Vec<f64> = self.first.iter().map(|&m| self.ratio(m)).collect();
        out.extend_from_slice(&s1);
        out.extend(self.total.iter().map(|&m| self.ratio(0.5 * m)));
        let constant = self.max - self.min <= f64::EPSILON;
        for (p, (j, k)) in pairs(lay).enumerate() {
            out.push(if constant { 0.0 } else { self.ratio(self.second[p]) - s1[j] - s1[k] });
        }
    }
}

/// Sobol' indices of `y` (SALib's run order: base sample by base sample A, AB_1..AB_D, [BA_1..BA_D], B; all
/// finite) exactly as SALib 1.6 `SALib.analyze.sobol.analyze` computes them: outputs standardised over all runs
/// ((Y − mean)/std, ddof 0), S1 = mean(B·(AB − A))/var([A; B]) (Saltelli 2010), ST = ½·mean((A − AB)²)/var([A; B])
/// (Jansen 1999), S2 as Saltelli 2002, every index 0 where [A; B] is constant. One bootstrap resample set (N
/// indices uniform in 0..N per resample, resample after resample from a Pcg64 seeded by `boot.seed`) is shared
/// by every index as in SALib; conf = Z·sd(replicates, ddof 1), Z = Φ⁻¹(0.5 + confidence/2).
pub fn sobol(y: &[f64], factors: usize, second_order: bool, boot: &Bootstrap) -> Result<SobolIndices, AnalyzeError> {
    let lay = Layout::new(factors, second_order)?;
    let n = lay.base_samples(y.len())?;
    let z_mult = boot.z()?;
    if let Some(row) = y.iter().position(|v| !v.is_finite()) {
        return Err(AnalyzeError::NonFinite { row });
    }
    let Some(z) = standardise(y) else {
        return Ok(constant(&lay, n));
    };
    analyze_standardised(&z, &lay, n, z_mult, boot)
}

/// [`sobol`] on the first N/4, N/2 and all N base samples (prefixes of `y` in this layout), for a convergence
/// table; N must be divisible by 4. Each prefix is standardised and bootstrapped on its own, as SALib would.
pub fn sobol_convergence(
    y: &[f64],
    factors: usize,
    second_order: bool,
    boot: &Bootstrap,
) -> Result<Vec<SobolIndices>, AnalyzeError> {
    let lay = Layout::new(factors, second_order)?;
    let n = lay.base_samples(y.len())?;
    if !n.is_multiple_of(4) {
        return Err(AnalyzeError::NotDivisibleBy4 { base_samples: n });
    }
    if n / 4 < MIN_BASE_SAMPLES {
        return Err(AnalyzeError::TooFewSamples { got: n / 4, min: MIN_BASE_SAMPLES });
    }
    [n / 4, n / 2, n].iter().map(|&m| sobol(&y[..m * lay.step], factors, second_order, boot)).collect()
}

/// (Y − mean)/std over all runs (ddof 0, two-pass as numpy); `None` when the spread is zero or not
/// representable, where SALib's arithmetic yields NaN and every index comes out as 0.
fn standardise(y: &[f64]) -> Option<Vec<f64>> {
    let len = y.len() as f64;
    let mean = neumaier(y.iter().copied()) / len;
    let std = (neumaier(y.iter().map(|v| (v - mean) * (v - mean))) / len).sqrt();
    if !(mean.is_finite() && std > 0.0 && std.is_finite()) {
        return None;
    }
    Some(y.iter().map(|v| (v - mean) / std).collect())
}

/// Compensated sum: the mean of outputs far from zero (a large offset) stays accurate to the last bits, as
/// numpy's pairwise sum nearly does, so the standardised values are not shifted by rounding.
fn neumaier(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut comp) = (0.0f64, 0.0f64);
    for v in values {
        let t = sum + v;
        comp += if sum.abs() >= v.abs() { (sum - t) + v } else { (v - t) + sum };
        sum = t;
    }
    sum + comp
}

/// SALib's result for outputs without spread: every index and every conf 0.
fn constant(lay: &Layout, n: usize) -> SobolIndices {
    let zero = Estimate::new(0.0, 0.0);
    SobolIndices {
        base_samples: n,
        first: vec![zero; lay.factors],
        total: vec![zero; lay.factors],
        second: pairs(lay).map(|(j, k)| (j, k, zero)).collect(),
    }
}

/// The pairs j < k of a second-order analysis in lexicographic order.
fn pairs(lay: &Layout) -> impl Iterator<Item = (usize, usize)> + '_ {
    let d = if lay.second { lay.factors } else { 0 };
    (0..d).flat_map(move |j| (j + 1..d).map(move |k| (j, k)))
}

/// Point estimates and bootstrap widths from standardised outputs `z` of `n` base samples.
fn analyze_standardised(
    z: &[f64],
    lay: &Layout,
    n: usize,
    z_mult: f64,
    boot: &Bootstrap,
) -> Result<SobolIndices, AnalyzeError> {
    let mut moments = Moments::new(lay);
    moments.fill(z, lay, n, |_| 1.0);
    let mut point = Vec::new();
    moments.indices(lay, &mut point);
    let width = point.len();

    // Replicates resample by resample (row b holds every index of resample b), sharing each resample's
    // indices across all indices as SALib's single index matrix does.
    let mut rng = boot.rng();
    let draw = Uniform::new(0, n).map_err(|_| AnalyzeError::TooFewSamples { got: n, min: MIN_BASE_SAMPLES })?;
    let mut counts = vec![0u32; n];
    let mut replicates = Vec::with_capacity(width * boot.resamples);
    let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
    for _ in 0..boot.resamples {
        counts.fill(0);
        (0..n).for_each(|_| counts[draw.sample(&mut rng)] += 1);
        moments.fill(z, lay, n, |i| f64::from(counts[i]));
        min = min.min(moments.min);
        max = max.max(moments.max);
        moments.indices(lay, &mut replicates);
    }
    // SALib checks the spread of all resampled [A; B] values at once: none means every replicate is 0.
    if max - min <= f64::EPSILON {
        replicates.fill(0.0);
    }
    let conf: Vec<f64> = (0..width).map(|c| z_mult * sd_ddof1(replicates.iter().skip(c).step_by(width))).collect();

    let est = |c: usize| Estimate::new(point[c], conf[c]);
    let d = lay.factors;
    Ok(SobolIndices {
        base_samples: n,
        first: (0..d).map(est).collect(),
        total: (d..2 * d).map(est).collect(),
        second: pairs(lay).enumerate().map(|(p, (j, k))| (j, k, est(2 * d + p))).collect(),
    })
}

/// Sample standard deviation (ddof 1, two-pass) of at least two values.
pub(crate) fn sd_ddof1<'a>(values: impl Iterator<Item = &'a f64> + Clone) -> f64 {
    let (count, sum) = values.clone().fold((0usize, 0.0), |(c, s), v| (c + 1, s + v));
    let mean = sum / count as f64;
    let ss: f64 = values.map(|v| (v - mean) * (v - mean)).sum();
    (ss / (count - 1) as f64).sqrt()
}

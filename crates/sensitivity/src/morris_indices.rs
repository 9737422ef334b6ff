//! Morris elementary-effects screening measures (mu, mu*, sigma) from a one-at-a-time trajectory design, computed
//! as SALib 1.6 `SALib.analyze.morris.analyze(…, scaled=False)` does, with a seeded bootstrap for mu*.

use rand::distr::{Distribution, Uniform};

use crate::sobol_indices::{sd_ddof1, AnalyzeError, Bootstrap, Estimate};

/// Screening measures per factor.
#[derive(Debug, Clone, PartialEq)]
pub struct MorrisIndices {
    /// r, the number of trajectories (one elementary effect per factor each).
    pub trajectories: usize,
    /// Mean elementary effect (Morris 1991); effects of opposite sign cancel.
    pub mu: Vec<f64>,
    /// Mean absolute elementary effect (Campolongo 2007) with SALib's bootstrap interval.
    pub mu_star: Vec<Estimate>,
    /// Sample standard deviation (ddof 1) of the elementary effects: nonlinearity and interactions.
    pub sigma: Vec<f64>,
}

/// Largest distance of a step from Δ still taken as a grid step (SALib's grid values carry rounding only).
const STEP_TOLERANCE: f64 = 1e-9;

/// Morris measures of `y` on the design `x_unit` (row-major r·(D+1) × D on the unit cube, D+1 rows per
/// trajectory, consecutive rows differing in exactly one factor by Δ = p/(2(p−1)) for `levels` p), exactly as
/// SALib 1.6 `SALib.analyze.morris.analyze(problem, X, Y, num_levels=p, scaled=False)`: elementary effects
/// ±(y_{i+1} − y_i)/Δ with the sign of the step in X, mu, mu* = mean |EE|, sigma with ddof 1, and conf of mu* =
/// Z·sd(ddof 1) of the mean |EE| over resamples of the r effects drawn with replacement, factor after factor and
/// resample after resample, from a Pcg64 seeded by `boot.seed` (SALib uses one generator the same way).
pub fn morris(
    x_unit: &[f64],
    y: &[f64],
    factors: usize,
    levels: usize,
    boot: &Bootstrap,
) -> Result<MorrisIndices, AnalyzeError> {
    if factors == 0 {
        return Err(AnalyzeError::NoFactors);
    }
    if levels < 2 {
        return Err(AnalyzeError::TooFewLevels { levels });
    }
    let z_mult = boot.z()?;
    let size = factors + 1;
    if !y.len().is_multiple_of(size) {
        return Err(AnalyzeError::WrongLength { len: y.len(), rows_per_sample: size });
    }
    let r = y.len() / size;
    if r < 2 {
        return Err(AnalyzeError::TooFewSamples { got: r, min: 2 });
    }
    if x_unit.len() != y.len() * factors {
        return Err(AnalyzeError::DesignShape { x_len: x_unit.len(), y_len: y.len(), factors });
    }
    if let Some(row) = y.iter().position(|v| !v.is_finite()) {
        return Err(AnalyzeError::NonFinite { row });
    }
    if let Some(i) = x_unit.iter().position(|v| !(0.0..=1.0).contains(v)) {
        return Err(AnalyzeError::OutsideUnitCube { row: i / factors, factor: i % factors, value: x_unit[i] });
    }

    let delta = levels as f64 / (2.0 * (levels - 1) as f64);
    // Elementary effects factor-major: ee[j * r + t] is factor j's effect in trajectory t.
    let mut ee = vec![0.0; factors * r];
    let mut moves = vec![0usize; factors];
    for t in 0..r {
        moves.fill(0);
        for step in 0..factors {
            let row = t * size + step;
            let (from, to) = (&x_unit[row * factors..][..factors], &x_unit[(row + 1) * factors..][..factors]);
            let changed = (0..factors).filter(|&j| to[j] != from[j]).count();
            let Some(j) = (0..factors).find(|&j| to[j] != from[j]).filter(|_| changed == 1) else {
                return Err(AnalyzeError::NotOneAtATime { trajectory: t, step, changed });
            };
            let dx = to[j] - from[j];
            if (dx.abs() - delta).abs() > STEP_TOLERANCE {
                return Err(AnalyzeError::StepMismatch { trajectory: t, step, size: dx.abs(), delta, levels });
            }
            moves[j] += 1;
            // SALib subtracts the output at the lower x_j from the one at the higher x_j.
            let diff = if dx > 0.0 { y[row + 1] - y[row] } else { y[row] - y[row + 1] };
            ee[j * r + t] = diff / delta;
        }
        if let Some(factor) = moves.iter().position(|&m| m != 1) {
            return Err(AnalyzeError::FactorNotMovedOnce { trajectory: t, factor, moves: moves[factor] });
        }
    }

    let mut rng = boot.rng();
    let draw = Uniform::new(0, r).map_err(|_| AnalyzeError::TooFewSamples { got: r, min: 2 })?;
    let mut means = vec![0.0; boot.resamples];
    let (mut mu, mut mu_star, mut sigma) = (Vec::new(), Vec::new(), Vec::new());
    for effects in ee.chunks_exact(r) {
        mu.push(effects.iter().sum::<f64>() / r as f64);
        let star = effects.iter().map(|e| e.abs()).sum::<f64>() / r as f64;
        sigma.push(sd_ddof1(effects.iter()));
        for m in means.iter_mut() {
            *m = (0..r).map(|_| effects[draw.sample(&mut rng)].abs()).sum::<f64>() / r as f64;
        }
        mu_star.push(Estimate::new(star, z_mult * sd_ddof1(means.iter())));
    }
    Ok(MorrisIndices { trajectories: r, mu, mu_star, sigma })
}

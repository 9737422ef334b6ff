//! How much independent scatter per observation a lower r² implies, and what that scatter does to
//! another fit's R²: the expected sums of squares of a least-squares fit (p coefficients, n
//! observations) when noise of standard deviation σ·rms(y) is added to every observation.
//! E[SS_res] grows by (n − p)·σ²·mean(y²) and E[SS_tot] by (n − 1)·σ²·mean(y²); the expected
//! r² used here is the ratio of those expectations. How far R² itself varies under such noise
//! comes from refitting seeded noisy copies (`r_squared_over_noisy_copies`).

use latdyn_analysis::{fit_ols, OlsError};
use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use statrs::distribution::{ContinuousCDF, Normal};

/// The sums of one least-squares fit that its expected r² under added noise depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FitSums {
    pub n: f64,
    /// Coefficients fitted, intercept included.
    pub p: f64,
    pub ss_res: f64,
    pub ss_tot: f64,
    /// Mean of y² over the observations: relative noise σ has variance σ²·y² at each.
    pub mean_sq: f64,
}

impl FitSums {
    /// From a fit's r², residual standard error and residual degrees of freedom.
    pub(crate) fn from_fit(
        n: usize,
        df_resid: usize,
        r_squared: f64,
        residual_std_error: f64,
        mean_sq: f64,
    ) -> Option<Self> {
        let ss_res = residual_std_error * residual_std_error * df_resid as f64;
        let ss_tot = ss_res / (1.0 - r_squared);
        let ok = n > df_resid && r_squared < 1.0 && ss_tot.is_finite() && ss_tot > 0.0 && mean_sq > 0.0;
        ok.then_some(FitSums { n: n as f64, p: (n - df_resid) as f64, ss_res, ss_tot, mean_sq })
    }

    pub(crate) fn r_squared(&self) -> f64 {
        1.0 - self.ss_res / self.ss_tot
    }

    /// Expected r² after relative noise σ (a fraction, 0.01 = 1 %) is added to every observation:
    /// what [`FitSums::noise_for_r_squared`] inverts (the tests check both against each other).
    #[cfg(test)]
    pub(crate) fn r_squared_with_noise(&self, sigma: f64) -> f64 {
        let v = sigma * sigma * self.mean_sq;
        1.0 - (self.ss_res + (self.n - self.p) * v) / (self.ss_tot + (self.n - 1.0) * v)
    }

    /// The relative noise σ at which the expected r² equals `target`; `None` unless `target` lies
    /// between the fit's own r² and the r² of pure noise, (p − 1)/(n − 1).
    pub(crate) fn noise_for_r_squared(&self, target: f64) -> Option<f64> {
        let floor = (self.p - 1.0) / (self.n - 1.0);
        if !(target > floor && target < self.r_squared()) {
            return None;
        }
        let v = ((1.0 - target) * self.ss_tot - self.ss_res) / ((self.n - self.p) - (1.0 - target) * (self.n - 1.0));
        (v > 0.0).then(|| (v / self.mean_sq).sqrt())
    }
}

/// Mean and standard deviation of R² over `draws` copies of `y`, each observation multiplied by
/// 1 + σ·z with z standard normal (PCG64 seeded with `seed`), refitted on the same columns.
pub(crate) fn r_squared_over_noisy_copies(
    names: &[String],
    cols: &[Vec<f64>],
    y: &[f64],
    sigma: f64,
    draws: usize,
    seed: u64,
) -> Result<(f64, f64), OlsError> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut r2 = Vec::with_capacity(draws);
    for _ in 0..draws {
        let noisy: Vec<f64> = y.iter().map(|v| v * (1.0 + sigma * rng.sample::<f64, _>(StandardNormal))).collect();
        r2.push(fit_ols(names, cols, &noisy, true)?.r_squared.unwrap_or(f64::NAN));
    }
    let mean = r2.iter().sum::<f64>() / draws as f64;
    let var = r2.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (draws as f64 - 1.0);
    Ok((mean, var.sqrt()))
}

/// Probability that a normal(mean, sd) R² lands within `d` of `published`.
pub(crate) fn chance_within(mean: f64, sd: f64, published: f64, d: f64) -> f64 {
    normal_mass(mean, sd, published - d, published + d)
}

/// Probability that a normal value of `mean` and `sd` falls in [lo, hi].
pub(crate) fn normal_mass(mean: f64, sd: f64, lo: f64, hi: f64) -> f64 {
    match Normal::new(mean, sd) {
        Ok(n) => n.cdf(hi) - n.cdf(lo),
        Err(_) => f64::from(u8::from((lo..=hi).contains(&mean))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A straight line in x plus a fixed curvature, 11 points: r² < 1 without any noise.
    fn line() -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (-5..=5).map(f64::from).collect();
        let y = x.iter().map(|x| 100.0 + 2.0 * x + 0.3 * x * x).collect();
        (x, y)
    }

    fn sums(x: &[f64], y: &[f64]) -> FitSums {
        let names = ["intercept".to_string(), "x".to_string()];
        let f = fit_ols(&names, &[vec![1.0; x.len()], x.to_vec()], y, true).unwrap();
        let mean_sq = y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64;
        FitSums::from_fit(y.len(), y.len() - 2, f.r_squared.unwrap(), f.residual_std_error.unwrap(), mean_sq).unwrap()
    }

    #[test]
    fn sums_rebuilt_from_a_fit_give_back_its_r_squared() {
        let (x, y) = line();
        let s = sums(&x, &y);
        let ybar = y.iter().sum::<f64>() / 11.0;
        let ss_tot: f64 = y.iter().map(|v| (v - ybar).powi(2)).sum();
        assert!((s.ss_tot - ss_tot).abs() < 1e-9 * ss_tot);
        assert_eq!(s.p, 2.0);
        assert_eq!(s.r_squared_with_noise(0.0), s.r_squared());
    }

    #[test]
    fn the_noise_for_an_r_squared_is_the_inverse_of_the_r_squared_with_noise() {
        let (x, y) = line();
        let s = sums(&x, &y);
        for target in [0.2, 0.5, 0.8, s.r_squared() - 1e-6] {
            let sigma = s.noise_for_r_squared(target).unwrap();
            assert!((s.r_squared_with_noise(sigma) - target).abs() < 1e-12, "{target}");
        }
        assert_eq!(s.noise_for_r_squared(s.r_squared() + 0.01), None, "noise cannot raise r²");
        assert_eq!(s.noise_for_r_squared(0.05), None, "below pure noise's r² of (p − 1)/(n − 1) = 0.1");
    }

    /// Monte Carlo with a fixed seed: the mean sums of squares over many noisy copies match the
    /// expectations the formulas use.
    #[test]
    fn the_expected_sums_match_a_monte_carlo_of_noisy_copies() {
        let (x, y) = line();
        let s = sums(&x, &y);
        let sigma = 0.01;
        let mut state = 2002_u64;
        let mut uniform = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut res, mut tot, draws) = (0.0, 0.0, 20_000);
        for _ in 0..draws {
            let noisy: Vec<f64> = y
                .iter()
                .map(|v| {
                    let (u1, u2) = (uniform().max(1e-300), uniform());
                    v * (1.0 + sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos())
                })
                .collect();
            let n = sums(&x, &noisy);
            res += n.ss_res;
            tot += n.ss_tot;
        }
        let v = sigma * sigma * s.mean_sq;
        let (want_res, want_tot) = (s.ss_res + 9.0 * v, s.ss_tot + 10.0 * v);
        assert!((res / draws as f64 / want_res - 1.0).abs() < 0.02, "{} vs {want_res}", res / draws as f64);
        assert!((tot / draws as f64 / want_tot - 1.0).abs() < 0.02, "{} vs {want_tot}", tot / draws as f64);
    }

    #[test]
    fn noisy_copies_lower_r_squared_as_the_expected_sums_say_and_repeat_with_the_seed() {
        let x: Vec<f64> = (0..400).map(|i| f64::from(i % 20)).collect();
        let y: Vec<f64> = x.iter().map(|x| 10.0 + 0.2 * x + 0.01 * (x * 7.0).sin()).collect();
        let (names, cols) = (["intercept".to_string(), "x".to_string()], [vec![1.0; 400], x.clone()]);
        let s = sums(&x, &y);
        let (mean, sd) = r_squared_over_noisy_copies(&names, &cols, &y, 0.02, 300, 7).unwrap();
        assert!((mean - s.r_squared_with_noise(0.02)).abs() < 3.0 * sd / 300f64.sqrt() + 1e-3, "{mean} ± {sd}");
        assert!(sd > 0.0 && mean < s.r_squared());
        assert_eq!(r_squared_over_noisy_copies(&names, &cols, &y, 0.02, 300, 7).unwrap(), (mean, sd));
        assert_ne!(r_squared_over_noisy_copies(&names, &cols, &y, 0.02, 300, 8).unwrap(), (mean, sd));
    }

    #[test]
    fn normal_mass_of_an_interval() {
        assert!((normal_mass(0.0, 1.0, -1.96, 1.96) - 0.95).abs() < 1e-3);
        assert_eq!(normal_mass(0.5, 0.0, 0.0, 1.0), 1.0);
    }
}

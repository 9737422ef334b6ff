//! Ordinary least squares with the statistics of R's `summary(lm)` / statsmodels' OLS:
//! QR on equilibrated columns (faer, column-pivoted to find the rank), one step of iterative
//! refinement, aliased terms reported as missing the way R reports them, distributions from statrs.

use faer::Mat;
use statrs::distribution::{ContinuousCDF, StudentsT};

/// A response whose spread (max − min) is at most this fraction of its magnitude is constant to
/// within rounding: its R², F and t values would only measure round-off.
pub(crate) const CONSTANT_RESPONSE_SPREAD: f64 = 1e-12;

/// A column is aliased when, after scaling to unit norm, its part orthogonal to the columns
/// before it is smaller than this (R's `lm` tolerance).
pub(crate) const RANK_TOLERANCE: f64 = 1e-7;

/// One coefficient's statistics; `None` for an aliased term or an undefined value.
#[derive(Debug, Clone, PartialEq)]
pub struct TermFit {
    pub term: String,
    pub estimate: Option<f64>,
    pub std_error: Option<f64>,
    pub t_value: Option<f64>,
    pub p_value: Option<f64>,
    pub ci_low: Option<f64>,
    pub ci_high: Option<f64>,
}

/// A fitted model's statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct OlsFit {
    pub n_obs: usize,
    /// Rank minus one for the intercept.
    pub df_model: usize,
    pub df_resid: usize,
    pub rank: usize,
    pub r_squared: Option<f64>,
    pub adj_r_squared: Option<f64>,
    pub f_statistic: Option<f64>,
    pub f_p_value: Option<f64>,
    pub residual_std_error: Option<f64>,
    /// σ_max/σ_min of the design matrix, as statsmodels reports it.
    pub condition_number: Option<f64>,
    pub terms: Vec<TermFit>,
    pub notes: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OlsError {
    #[error("{terms} terms but only {rows} observations: a least-squares fit needs at least as many rows as terms")]
    TooFewObservations { rows: usize, terms: usize },
    #[error("observation {row} of `{term}` is not finite")]
    NonFinite { row: usize, term: String },
    #[error("the response has observation {row} not finite")]
    NonFiniteResponse { row: usize },
}

/// Upper tail P(F ≥ f) of Fisher's F with (d1, d2) degrees of freedom, from the regularized
/// incomplete beta function on the side that keeps its digits: I(d2/(d2+d1·f); d2/2, d1/2) where
/// that is below ½, else 1 − I(d1·f/(d2+d1·f); d1/2, d2/2). (statrs' `sf` lost 7e-5 of the
/// relative value at F = 4e12 on (1, 3), and for t it rounds df/(df+t²) to 1 below |t| ≈ 1e-6.)
pub(crate) fn f_sf(f: f64, d1: f64, d2: f64) -> f64 {
    use statrs::function::beta::beta_reg;
    let direct = beta_reg(d2 / 2.0, d1 / 2.0, d2 / (d2 + d1 * f));
    if direct < 0.5 {
        direct
    } else {
        1.0 - beta_reg(d1 / 2.0, d2 / 2.0, d1 * f / (d2 + d1 * f))
    }
}

/// Two-sided p-value of Student's t with `df` degrees of freedom, P(|T| ≥ |t|) = P(F(1, df) ≥ t²).
pub(crate) fn two_sided_t_p(t: f64, df: f64) -> f64 {
    f_sf(t * t, 1.0, df)
}

/// Least-squares solution of the kept columns of a column-major design.
struct Solved {
    coef: Vec<f64>,
    /// (XᵀX)⁻¹ of the kept columns, original units.
    xtx_inv: Vec<Vec<f64>>,
}

// The back substitution reads R⁻¹ by row and column at once: indices say it plainer than iterators.
#[allow(clippy::needless_range_loop)]
fn qr_solve(cols: &[&[f64]], y: &[f64]) -> Solved {
    let n = y.len();
    let p = cols.len();
    let scale: Vec<f64> =
        cols.iter().map(|c| c.iter().map(|v| v * v).sum::<f64>().sqrt().max(f64::MIN_POSITIVE)).collect();
    let x = Mat::<f64>::from_fn(n, p, |i, j| cols[j][i] / scale[j]);
    let qr = x.col_piv_qr();
    let q = qr.compute_thin_Q();
    let r = qr.thin_R();
    let (fwd, _) = qr.P().arrays();
    // solve R z = Qᵀ v, then undo the pivoting and the scaling
    let solve = |v: &[f64]| -> Vec<f64> {
        let qtv: Vec<f64> = (0..p).map(|k| (0..n).map(|i| q[(i, k)] * v[i]).sum()).collect();
        let mut z = vec![0.0; p];
        for k in (0..p).rev() {
            let s: f64 = (k + 1..p).map(|j| r[(k, j)] * z[j]).sum();
            z[k] = (qtv[k] - s) / r[(k, k)];
        }
        let mut out = vec![0.0; p];
        for k in 0..p {
            out[fwd[k]] = z[k] / scale[fwd[k]];
        }
        out
    };
    let mut coef = solve(y);
    // one step of iterative refinement on the residual
    let resid: Vec<f64> = (0..n).map(|i| y[i] - (0..p).map(|j| cols[j][i] * coef[j]).sum::<f64>()).collect();
    let delta = solve(&resid);
    for (c, d) in coef.iter_mut().zip(delta) {
        *c += d;
    }
    // (XᵀX)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ in scaled units
    let mut rinv = vec![vec![0.0; p]; p];
    for col in 0..p {
        for k in (0..=col).rev() {
            let rhs = if k == col { 1.0 } else { 0.0 };
            let s: f64 = (k + 1..=col).map(|j| r[(k, j)] * rinv[j][col]).sum();
            rinv[k][col] = (rhs - s) / r[(k, k)];
        }
    }
    let mut xtx_inv = vec![vec![0.0; p]; p];
    for a in 0..p {
        for b in 0..p {
            let v: f64 = (a.max(b)..p).map(|k| rinv[a][k] * rinv[b][k]).sum();
            xtx_inv[fwd[a]][fwd[b]] = v / (scale[fwd[a]] * scale[fwd[b]]);
        }
    }
    Solved { coef, xtx_inv }
}

/// Rank of a set of columns, scaled to unit norm, by column-pivoted QR.
fn rank(cols: &[&[f64]]) -> usize {
    let n = cols.first().map_or(0, |c| c.len());
    let p = cols.len();
    let scale: Vec<f64> = cols.iter().map(|c| c.iter().map(|v| v * v).sum::<f64>().sqrt()).collect();
    if scale.iter().all(|&s| s == 0.0) {
        return 0;
    }
    let x = Mat::<f64>::from_fn(n, p, |i, j| if scale[j] > 0.0 { cols[j][i] / scale[j] } else { 0.0 });
    let qr = x.col_piv_qr();
    let r = qr.thin_R();
    (0..p.min(n)).filter(|&k| r[(k, k)].abs() > RANK_TOLERANCE).count()
}

fn condition_number(cols: &[&[f64]]) -> Option<f64> {
    let n = cols.first().map_or(0, |c| c.len());
    let x = Mat::<f64>::from_fn(n, cols.len(), |i, j| cols[j][i]);
    let s = x.singular_values().ok()?;
    let max = s.iter().cloned().fold(0.0, f64::max);
    let min = s.iter().cloned().fold(f64::INFINITY, f64::min);
    Some(max / min)
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Fits y = Σ βⱼ·xⱼ over the named columns (include a column of ones for an intercept and say
/// so with `intercept`; it must be the first column).
pub fn fit(names: &[String], cols: &[Vec<f64>], y: &[f64], intercept: bool) -> Result<OlsFit, OlsError> {
    let n = y.len();
    let p = cols.len();
    if n < p {
        return Err(OlsError::TooFewObservations { rows: n, terms: p });
    }
    for (j, c) in cols.iter().enumerate() {
        if let Some(i) = c.iter().position(|v| !v.is_finite()) {
            return Err(OlsError::NonFinite { row: i, term: names[j].clone() });
        }
    }
    if let Some(i) = y.iter().position(|v| !v.is_finite()) {
        return Err(OlsError::NonFiniteResponse { row: i });
    }
    let mut notes = Vec::new();
    // keep columns in formula order while each adds to the rank (R's aliasing rule); a design of
    // full rank, the usual case, needs only the one decomposition
    let all: Vec<&[f64]> = cols.iter().map(|c| &c[..]).collect();
    let mut kept: Vec<usize> = Vec::new();
    if rank(&all) == p {
        kept.extend(0..p);
    } else {
        for j in 0..p {
            let mut trial: Vec<&[f64]> = kept.iter().map(|&k| &cols[k][..]).collect();
            trial.push(&cols[j]);
            if rank(&trial) == kept.len() + 1 {
                kept.push(j);
            }
        }
    }
    let aliased: Vec<&str> = (0..p).filter(|j| !kept.contains(j)).map(|j| names[j].as_str()).collect();
    if !aliased.is_empty() {
        notes.push(format!(
            "rank-deficient design: {} aliased (collinear with earlier terms), reported as missing",
            aliased.join(", ")
        ));
    }
    let k = kept.len();
    let kept_cols: Vec<&[f64]> = kept.iter().map(|&j| &cols[j][..]).collect();
    let mut solved = (k > 0).then(|| qr_solve(&kept_cols, y));
    // an exactly constant response is fitted exactly by the intercept alone
    let exactly_constant = intercept && kept.first() == Some(&0) && y.iter().all(|v| *v == y[0]);
    if let (true, Some(s)) = (exactly_constant, solved.as_mut()) {
        s.coef.iter_mut().enumerate().for_each(|(a, c)| *c = if a == 0 { y[0] } else { 0.0 });
    }
    let fitted: Vec<f64> = (0..n)
        .map(|i| solved.as_ref().map_or(0.0, |s| kept.iter().enumerate().map(|(a, &j)| cols[j][i] * s.coef[a]).sum()))
        .collect();
    let rss: f64 = y.iter().zip(&fitted).map(|(a, b)| (a - b) * (a - b)).sum();
    let mean = y.iter().sum::<f64>() / n as f64;
    let tss: f64 =
        if intercept { y.iter().map(|v| (v - mean) * (v - mean)).sum() } else { y.iter().map(|v| v * v).sum() };
    let df_resid = n - k;
    let df_model = k.saturating_sub(usize::from(intercept));
    let sigma2 = (df_resid > 0).then(|| rss / df_resid as f64);
    let (lo, hi) = y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let magnitude = lo.abs().max(hi.abs());
    let constant = tss == 0.0 || hi - lo <= CONSTANT_RESPONSE_SPREAD * magnitude;
    let perfect = !constant && rss <= 1e-28 * tss;
    let tss = if constant { 0.0 } else { tss };
    if constant && hi > lo {
        notes.push(format!(
            "response constant to within rounding (relative spread {:.1e}): R², adjusted R², F and t are undefined",
            (hi - lo) / magnitude
        ));
    } else if constant {
        notes.push("constant response: R², adjusted R² and F are undefined".to_string());
    } else if perfect {
        notes.push("essentially perfect fit: t values and F are undefined".to_string());
    }
    if df_resid == 0 {
        notes.push("no residual degrees of freedom: standard errors are undefined".to_string());
    }
    let r_squared = (tss > 0.0).then(|| 1.0 - rss / tss);
    let adj = match (r_squared, df_resid > 0) {
        (Some(r2), true) => {
            let base = if intercept { n as f64 - 1.0 } else { n as f64 };
            Some(1.0 - (1.0 - r2) * base / df_resid as f64)
        }
        _ => None,
    };
    let (f_statistic, f_p_value) = match (df_model > 0, df_resid > 0, tss > 0.0 && !perfect) {
        (true, true, true) => {
            let f = ((tss - rss) / df_model as f64) / (rss / df_resid as f64);
            let p = f.is_finite().then(|| f_sf(f, df_model as f64, df_resid as f64));
            (finite(f), p)
        }
        _ => (None, None),
    };
    let t_dist = (df_resid > 0).then(|| StudentsT::new(0.0, 1.0, df_resid as f64).expect("df > 0"));
    let t_crit = t_dist.as_ref().map(|t| t.inverse_cdf(0.975));
    let mut terms: Vec<TermFit> = names
        .iter()
        .map(|t| TermFit {
            term: t.clone(),
            estimate: None,
            std_error: None,
            t_value: None,
            p_value: None,
            ci_low: None,
            ci_high: None,
        })
        .collect();
    if let Some(s) = &solved {
        for (a, &j) in kept.iter().enumerate() {
            let est = s.coef[a];
            let se = sigma2.filter(|_| !(constant && hi > lo)).map(|s2| (s2 * s.xtx_inv[a][a]).sqrt());
            let t = se.filter(|&se| se > 0.0).map(|se| est / se);
            terms[j] = TermFit {
                term: names[j].clone(),
                estimate: Some(est),
                std_error: se,
                t_value: t,
                p_value: t.filter(|_| df_resid > 0).map(|t| two_sided_t_p(t, df_resid as f64)),
                ci_low: se.zip(t_crit).map(|(se, q)| est - q * se),
                ci_high: se.zip(t_crit).map(|(se, q)| est + q * se),
            };
        }
    }
    Ok(OlsFit {
        n_obs: n,
        df_model,
        df_resid,
        rank: k,
        r_squared,
        adj_r_squared: adj,
        f_statistic,
        f_p_value,
        residual_std_error: sigma2.map(f64::sqrt),
        condition_number: condition_number(&all),
        terms,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use statrs::distribution::Continuous;

    /// Regression: an F of 4e12 on (1, 3) degrees of freedom (the understeer gradient on mass, an
    /// exact line) had a p-value 7e-5 off statsmodels'; the values are scipy.stats.f.sf's.
    #[test]
    fn f_p_value_keeps_its_relative_digits_far_in_the_tail() {
        for (f, d1, d2, scipy) in [
            (4e12, 1.0, 3.0, 2.7566444771064783e-19),
            (2.5, 2.0, 7.0, 0.15160334330341946),
            (0.01, 3.0, 10.0, 0.9985345070506094),
            (900.0, 1.0, 3.0, 8.135280427163958e-05),
        ] {
            let p = super::f_sf(f, d1, d2);
            assert!((p - scipy).abs() <= 1e-12 * scipy, "F = {f} on ({d1}, {d2}): {p:e} vs scipy {scipy:e}");
        }
    }

    /// Regression: a coefficient at 1e-6 of its standard error had p = 1 exactly (statrs' sf at
    /// t = 9e-7 is ½), where statsmodels gives 0.99999927.
    #[test]
    fn p_value_of_a_tiny_t_is_below_one_not_rounded_to_one() {
        let (t, df) = (9.123693079018695e-7, 2390.0);
        let d = StudentsT::new(0.0, 1.0, df).unwrap();
        // 1 − p ≈ 2·pdf(0)·t for tiny t
        let expected = 2.0 * d.pdf(0.0) * t;
        assert!(((1.0 - two_sided_t_p(t, df)) - expected).abs() < 1e-6 * expected);
        for t in [0.5, 1.0, 2.0, 3.0, 8.0, 10.0, 50.0, 60.0] {
            let (a, b) = (two_sided_t_p(t, df), 2.0 * d.sf(t));
            assert!((a - b).abs() <= 1e-12 * b, "t = {t}: {a} vs {b}");
        }
    }

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn a_straight_line_through_known_points() {
        // y = 2 + 3x + noise with a closed-form check
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        let y = [5.1, 7.9, 11.2, 13.8, 17.1];
        let f = fit(&names(&["(Intercept)", "x"]), &[vec![1.0; 5], x.to_vec()], &y, true).unwrap();
        let xm = 3.0;
        let ym = y.iter().sum::<f64>() / 5.0;
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - xm) * (b - ym)).sum();
        let sxx: f64 = x.iter().map(|a| (a - xm) * (a - xm)).sum();
        let slope = sxy / sxx;
        assert!((f.terms[1].estimate.unwrap() - slope).abs() < 1e-13);
        assert!((f.terms[0].estimate.unwrap() - (ym - slope * xm)).abs() < 1e-12);
        assert_eq!((f.df_model, f.df_resid, f.rank), (1, 3, 2));
        // for one regressor, F = t²
        let t = f.terms[1].t_value.unwrap();
        assert!((f.f_statistic.unwrap() - t * t).abs() < 1e-8 * t * t);
        assert!((f.f_p_value.unwrap() - f.terms[1].p_value.unwrap()).abs() < 1e-12);
    }

    #[test]
    fn a_rank_deficient_design_reports_the_later_collinear_term_as_missing() {
        let x1 = vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let x2: Vec<f64> = x1.iter().map(|v| 2.0 * v).collect();
        let y = vec![1.0, 3.0, 2.0, 5.0, 4.0, 6.0];
        let f = fit(&names(&["(Intercept)", "x1", "x2"]), &[vec![1.0; 6], x1, x2], &y, true).unwrap();
        assert_eq!(f.rank, 2);
        assert_eq!(f.terms[2].estimate, None);
        assert!(f.terms[1].estimate.is_some());
        assert!(f.notes.iter().any(|n| n.contains("x2 aliased")), "{:?}", f.notes);
        assert_eq!(f.df_resid, 4);
    }

    #[test]
    fn a_constant_response_has_no_r_squared_and_the_exact_solution() {
        let f = fit(&names(&["(Intercept)", "x"]), &[vec![1.0; 4], vec![1.0, 2.0, 3.0, 4.0]], &[2.0; 4], true).unwrap();
        assert_eq!(f.r_squared, None);
        assert_eq!(f.f_statistic, None);
        assert!(f.notes[0].contains("constant response"));
        assert_eq!((f.terms[0].estimate, f.terms[1].estimate), (Some(2.0), Some(0.0)));
        assert_eq!((f.terms[1].std_error, f.terms[1].t_value), (Some(0.0), None));
    }

    #[test]
    fn a_response_constant_to_within_rounding_is_reported_as_constant() {
        let x = vec![-50.0, -25.0, 0.0, 25.0, 50.0];
        let y = vec![100.0, 100.0 + 1.4e-14, 100.0 - 1.4e-14, 100.0, 100.0 + 2.8e-14];
        let f = fit(&names(&["(Intercept)", "x"]), &[vec![1.0; 5], x], &y, true).unwrap();
        assert_eq!((f.r_squared, f.f_statistic, f.terms[1].t_value), (None, None, None));
        assert!(f.terms[1].estimate.unwrap().abs() < 1e-15);
        assert!(f.notes[0].contains("constant to within rounding"), "{:?}", f.notes);
    }

    #[test]
    fn a_perfect_fit_has_r_squared_one_and_no_t_values() {
        let x = vec![1.0, 2.0, 3.0, 4.0];
        let y: Vec<f64> = x.iter().map(|v| 1.5 - 0.25 * v).collect();
        let f = fit(&names(&["(Intercept)", "x"]), &[vec![1.0; 4], x], &y, true).unwrap();
        assert_eq!(f.r_squared, Some(1.0));
        assert_eq!(f.terms[1].t_value, None);
        assert!((f.terms[1].estimate.unwrap() + 0.25).abs() < 1e-14);
        assert!(f.notes.iter().any(|n| n.contains("perfect fit")));
    }

    #[test]
    fn more_terms_than_rows_is_a_clear_error() {
        let e =
            fit(&names(&["(Intercept)", "a", "b"]), &[vec![1.0; 2], vec![1.0, 2.0], vec![3.0, 1.0]], &[1.0, 2.0], true)
                .unwrap_err();
        assert_eq!(e, OlsError::TooFewObservations { rows: 2, terms: 3 });
        assert!(e.to_string().contains("3 terms but only 2 observations"));
    }
}

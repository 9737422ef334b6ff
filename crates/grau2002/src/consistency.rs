//! Tests of the published Table 5.1 cells that neither reading of the listing reproduces: how far
//! the listing's numerical variants (exp-variant-*) move a cell, how much scatter per run a lower
//! published r² needs and whether the dissertation's own Table 5.2 leaves room for it, and whether
//! a one-at-a-time slope agrees with Table 5.2's coefficient of the same parameter. The variants
//! themselves are listed in `vocabulary::VARIANTS`.

use crate::scatter::FitSums;
use crate::vocabulary::Source;
use latdyn_analysis::{Fits, ModelRow, Runs};
use latdyn_core::Named;
use latdyn_model::{Param, Response};

/// The fits of one variant (or reading): its one-at-a-time and its factorial study.
pub(crate) struct VariantFits<'a> {
    pub label: &'static str,
    pub oat: &'a Fits,
    pub factorial: &'a Fits,
}

/// A Table 5.1 cell of one fit: the slope or the r².
pub(crate) fn table_5_1(fits: &Fits, vehicle: &str, response: Response, param: Param, r2: bool) -> Option<f64> {
    let m = fits.model(Source::Table5_1.analysis(), vehicle, response, Some(param))?;
    if r2 {
        m.r_squared
    } else {
        m.slope
    }
}

/// Table 5.2's coefficient of `param` for `response` in a factorial's fits.
pub(crate) fn table_5_2_coefficient(fits: &Fits, response: Response, param: Param) -> Option<f64> {
    let m = fits.model(Source::Table5_2.analysis(), "medium", response, None)?;
    fits.term(m, param.name())?.estimate
}

/// Smallest and largest value over the variants, with each variant's (label, value).
pub(crate) type Spread<'a> = (f64, f64, Vec<(&'a str, f64)>);

/// Smallest and largest value over the variants that have one, with each variant's value.
pub(crate) fn spread<'a>(values: impl Iterator<Item = (&'a str, Option<f64>)>) -> Option<Spread<'a>> {
    let all: Vec<(&str, f64)> = values.filter_map(|(l, v)| v.filter(|v| v.is_finite()).map(|v| (l, v))).collect();
    let lo = all.iter().map(|x| x.1).reduce(f64::min)?;
    let hi = all.iter().map(|x| x.1).reduce(f64::max)?;
    Some((lo, hi, all))
}

/// The Table 5.1 cell over every variant.
pub(crate) fn cell_spread<'a>(
    variants: &'a [VariantFits],
    vehicle: &str,
    response: Response,
    param: Param,
    r2: bool,
) -> Option<Spread<'a>> {
    spread(variants.iter().map(|v| (v.label, table_5_1(v.oat, vehicle, response, param, r2))))
}

/// Over the variants, the one-at-a-time slope divided by Table 5.2's coefficient of the same
/// parameter: the model ties the two together, so a published slope can be checked against the
/// published coefficient.
pub(crate) fn slope_per_coefficient(
    variants: &[VariantFits],
    vehicle: &str,
    response: Response,
    param: Param,
) -> Option<(f64, f64)> {
    let ratios = variants.iter().map(|v| {
        let s = table_5_1(v.oat, vehicle, response, param, false);
        let c = table_5_2_coefficient(v.factorial, response, param).filter(|c| *c != 0.0);
        (v.label, s.zip(c).map(|(s, c)| s / c))
    });
    spread(ratios).map(|(lo, hi, _)| (lo, hi))
}

/// The sums of a fit for the scatter test, given the mean square of its observations.
pub(crate) fn fit_sums(m: &ModelRow, mean_sq: f64) -> Option<FitSums> {
    let n = usize::try_from(m.n_obs?).ok()?;
    let df = usize::try_from(m.df_resid?).ok()?;
    FitSums::from_fit(n, df, m.r_squared?, m.residual_std_error?, mean_sq)
}

/// Mean square of the observations of a one-at-a-time fit: 100·value/nominal for a simple fit,
/// 1 for a semi-log one (relative noise σ is additive noise σ on ln y).
pub(crate) fn oat_mean_sq(runs: &Runs, response: Response, param: Param, semi_log: bool) -> Option<f64> {
    if semi_log {
        return Some(1.0);
    }
    let values = runs.response(response);
    let nominal = (0..runs.len()).find(|&i| runs.varied_parameter[i].is_none()).and_then(|i| values[i])?;
    let ys = (0..runs.len())
        .filter(|&i| runs.varied_parameter[i].is_none() || runs.varied_parameter[i] == Some(param))
        .filter_map(|i| values[i].map(|v| 100.0 * v / nominal));
    mean_sq(ys)
}

/// Mean of the squares of the values.
pub(crate) fn mean_sq(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (n, s) = values.filter(|v| v.is_finite()).fold((0usize, 0.0), |(n, s), v| (n + 1, s + v * v));
    (n > 0).then(|| s / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_skips_variants_without_a_value() {
        let (lo, hi, all) =
            spread([("a", Some(2.0)), ("b", None), ("c", Some(-1.0)), ("d", Some(f64::NAN))].into_iter()).unwrap();
        assert_eq!((lo, hi), (-1.0, 2.0));
        assert_eq!(all, vec![("a", 2.0), ("c", -1.0)]);
        assert!(spread([("a", None)].into_iter()).is_none());
    }

    #[test]
    fn mean_sq_of_values() {
        assert_eq!(mean_sq([1.0, 2.0, 3.0].into_iter()), Some(14.0 / 3.0));
        assert_eq!(mean_sq(std::iter::empty()), None);
    }
}

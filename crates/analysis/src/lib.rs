//! Analysis of a study's runs table: the least-squares core with the statistics of R's
//! `summary(lm)` and statsmodels, the models of the dissertation (simple, semi-log, multiple,
//! cross products) and quadratic response surfaces, Sobol' and Morris indices, and the `fits/`
//! tables they are written to and read back from.
//!
//! ```no_run
//! let dir = std::path::Path::new("data/runs/factorial");
//! let study = latdyn_study::study_of(dir).unwrap();
//! let analysed = latdyn_analysis::fit_folder(&study, dir).unwrap();
//! for m in &analysed.models {
//!     println!("{} {}: R² {:?}", m.kind, m.response, m.fit.as_ref().and_then(|f| f.r_squared));
//! }
//! ```

mod columns;
mod data;
mod derivatives;
mod fits;
mod fitted;
mod frequency;
mod models;
mod ols;
mod sensitivity;
mod surface;

pub use data::{load as load_runs, load_frame, Runs};
pub use derivatives::DerivativeRow;
pub use fitted::{read_fits, read_sensitivity, Fits, IndexEntry, ModelRow, TermRow};
pub use frequency::{analyse as analyse_frequency, GroupRow, ValueFit, VALUES as FREQUENCY_VALUES};
pub use models::{ModelKind, ModelResult, SkipReason, INTERCEPT};
pub use ols::{fit as fit_ols, OlsError, OlsFit, TermFit};
pub use sensitivity::{IndexRow, Indices};
pub use surface::{region as design_region, Stationary, StationaryKind};

use latdyn_core::{Error, Result};
use latdyn_study::Study;
use std::path::Path;

/// Fits every analysis block of `study` on the runs in output folder `dir`.
pub fn fit_study(study: &Study, dir: &Path) -> Result<Vec<ModelResult>> {
    let mut out = Vec::new();
    for spec in study.analysis.iter().filter(|a| is_regression(a)) {
        let params = models::needed_params(spec, study);
        for vehicle in &spec.vehicles {
            let runs = data::load(dir, vehicle, &params, &spec.responses)?;
            let fitted = models::fit_block(spec, study, vehicle, &runs);
            let too_few = |m: &&ModelResult| {
                matches!(m.kind, ModelKind::Multiple | ModelKind::Quadratic)
                    && matches!(m.skipped, Some(SkipReason::Ols(OlsError::TooFewObservations { .. })))
            };
            if let Some(m) = fitted.iter().find(too_few) {
                let reason = m.skipped.as_ref().map(|s| s.to_string()).unwrap_or_default();
                return Err(Error::Fit {
                    model: spec.name.clone(),
                    message: format!("{reason} (vehicle {vehicle}, {})", m.response),
                });
            }
            out.extend(fitted);
        }
    }
    Ok(out)
}

/// Everything the analysis blocks of a study computed.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Analysed {
    pub models: Vec<ModelResult>,
    /// The stationary point of each quadratic model, by its index in `models`.
    pub stationary: Vec<(usize, surface::Stationary)>,
    pub indices: sensitivity::Indices,
    /// The `frequency_response` blocks' characteristic values per group, and their regressions.
    pub frequency: (Vec<GroupRow>, Vec<ValueFit>),
    /// The `derivatives` blocks' rows, in run order.
    pub derivatives: Vec<DerivativeRow>,
}

impl Analysed {
    /// The stationary point of model `i`, if it is a fitted quadratic one.
    pub fn stationary_of(&self, i: usize) -> Option<&surface::Stationary> {
        self.stationary.iter().find(|(j, _)| *j == i).map(|(_, s)| s)
    }

    /// How many models were fitted: regressions and frequency-response regressions with a fit
    /// (a skipped model counts not).
    pub fn fitted_models(&self) -> usize {
        self.models.iter().filter(|m| m.fit.is_some()).count()
            + self.frequency.1.iter().filter(|f| f.fit.is_some()).count()
    }
}

/// Runs the study's analysis blocks on the runs in `dir` and writes `dir/fits/`: `models` and
/// `terms` for regressions, `stationary_points` for quadratic surfaces, `sensitivity` and
/// `sensitivity_convergence` for Sobol' and Morris blocks, `derivatives` for derivative blocks.
pub fn fit_folder(study: &Study, dir: &Path) -> Result<Analysed> {
    let models = fit_study(study, dir)?;
    let fits_dir = dir.join("fits");
    let regressions = study.analysis.iter().any(is_regression);
    if regressions {
        fits::write_fits(&fits_dir, &models)?;
    }
    let mut stationary = Vec::new();
    for (i, m) in models.iter().enumerate() {
        let Some(spec) = study.analysis.iter().find(|a| a.name == m.analysis) else { continue };
        if let Some(mut s) = surface::stationary(m, &spec.terms) {
            s.locate(&surface::region(study, &m.vehicle, &spec.terms));
            stationary.push((i, s));
        }
    }
    if study.analysis.iter().any(|a| a.kind == latdyn_study::AnalysisKind::Quadratic) {
        let rows: Vec<_> = stationary.iter().map(|(i, s)| (*i, &models[*i], s.clone())).collect();
        fits::write_stationary(&fits_dir.join("stationary_points.parquet"), &rows)?;
    }
    let indices = sensitivity::estimate_study(study, dir)?;
    if study.analysis.iter().any(|a| a.kind.is_sensitivity()) {
        fits::write_sensitivity(&fits_dir.join("sensitivity.parquet"), &indices.rows)?;
        if !indices.convergence.is_empty() {
            fits::write_sensitivity(&fits_dir.join("sensitivity_convergence.parquet"), &indices.convergence)?;
        }
    }
    let mut frequency = (Vec::new(), Vec::new());
    if study.analysis.iter().any(is_frequency) {
        frequency = frequency::analyse(study, dir)?;
        frequency::write(&fits_dir, &frequency.0, &frequency.1)?;
    }
    let mut derivatives = Vec::new();
    if study.analysis.iter().any(|a| a.kind == latdyn_study::AnalysisKind::Derivatives) {
        derivatives = derivatives::analyse(study)?;
        fits::write_derivatives(&fits_dir.join("derivatives.parquet"), &derivatives)?;
    }
    Ok(Analysed { models, stationary, indices, frequency, derivatives })
}

fn is_frequency(a: &latdyn_study::AnalysisSpec) -> bool {
    a.kind == latdyn_study::AnalysisKind::FrequencyResponse
}

/// A block that fits regressions (`models` and `terms`).
fn is_regression(a: &latdyn_study::AnalysisSpec) -> bool {
    !a.kind.is_sensitivity() && !is_frequency(a) && a.kind != latdyn_study::AnalysisKind::Derivatives
}

#[cfg(test)]
mod tests {
    use super::{ModelKind, StationaryKind};
    use latdyn_core::Named;

    /// The name written to `fits/` (`kind`, `stationary_kind`) is the one `Display`, `FromStr` and
    /// [`Named::from_name`] use, for every variant.
    fn names_agree<T>()
    where
        T: Named + std::fmt::Display + std::str::FromStr + PartialEq + std::fmt::Debug,
        <T as std::str::FromStr>::Err: std::fmt::Debug,
    {
        for &v in T::ALL {
            assert_eq!(v.to_string(), v.name());
            assert_eq!(v.name().parse::<T>().ok(), Some(v), "{}", v.name());
            assert_eq!(T::from_name(v.name()), Ok(v));
        }
    }

    #[test]
    fn every_kind_has_one_name() {
        names_agree::<ModelKind>();
        names_agree::<StationaryKind>();
        assert_eq!(ModelKind::SemiLog.name(), "semi_log");
        assert_eq!(StationaryKind::None.name(), "none");
    }
}

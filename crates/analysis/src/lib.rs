//! Regression on a study's runs table: the least-squares core with the statistics of R's
//! `summary(lm)` and statsmodels, the models of the dissertation (simple, semi-log, multiple,
//! cross products), and the `fits/` tables they are written to and read back from.
//!
//! ```no_run
//! let dir = std::path::Path::new("data/runs/factorial");
//! let study = latdyn_study::folder::study_of(dir).unwrap();
//! let models = latdyn_analysis::fit_folder(&study, dir).unwrap();
//! for m in &models {
//!     println!("{} {}: R² {:?}", m.kind.name(), m.response, m.fit.as_ref().and_then(|f| f.r_squared));
//! }
//! ```

pub mod data;
pub mod fits;
pub mod fitted;
pub mod models;
pub mod ols;

use latdyn_core::{Error, Result};
use latdyn_study::Study;
use models::{ModelKind, ModelResult, SkipReason};
use ols::OlsError;
use std::path::Path;

/// Fits every analysis block of `study` on the runs in output folder `dir`.
pub fn fit_study(study: &Study, dir: &Path) -> Result<Vec<ModelResult>> {
    let mut out = Vec::new();
    for spec in &study.analysis {
        let params = models::needed_params(spec, study);
        for vehicle in &spec.vehicles {
            let runs = data::load(dir, vehicle, &params, &spec.responses)?;
            let fitted = models::fit_block(spec, study, vehicle, &runs);
            let too_few = |m: &&ModelResult| {
                m.kind == ModelKind::Multiple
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

/// Fits the study's analysis blocks on the runs in `dir` and writes `dir/fits/`.
pub fn fit_folder(study: &Study, dir: &Path) -> Result<Vec<ModelResult>> {
    let models = fit_study(study, dir)?;
    fits::write_fits(&dir.join("fits"), &models)?;
    Ok(models)
}

//! Regression: the least-squares core and the models of the dissertation (simple, semi-log,
//! multiple, cross products), fitted on a study's runs table.

pub mod data;
pub mod models;
pub mod ols;
pub mod scatter;

use crate::error::{Error, Result};
use crate::study::Study;
use models::ModelResult;
use std::path::Path;

/// Fits every analysis block of `study` on the runs in output folder `dir`.
pub fn fit_study(study: &Study, dir: &Path) -> Result<Vec<ModelResult>> {
    let mut out = Vec::new();
    for spec in &study.analysis {
        let params = models::needed_params(spec, study);
        for vehicle in &spec.vehicles {
            let runs = data::load(dir, vehicle, &params, &spec.responses)?;
            let fitted = models::fit_block(spec, study, vehicle, &runs);
            if let Some(m) = fitted
                .iter()
                .find(|m| m.kind == "multiple" && m.skipped.as_deref().is_some_and(|s| s.contains("observations")))
            {
                return Err(Error::Fit {
                    model: spec.name.clone(),
                    message: format!("{} (vehicle {vehicle}, {})", m.skipped.as_deref().unwrap_or(""), m.response),
                });
            }
            out.extend(fitted);
        }
    }
    Ok(out)
}

//! The `derivatives` blocks: each run's exact ∂y/∂p, by dual numbers through the same
//! simulation, and its elasticity ∂y/∂p·p/y, written to `fits/derivatives.parquet`.

use latdyn_core::{Error, Result};
use latdyn_model::{response_derivatives, Param, Response};
use latdyn_study::{AnalysisKind, Grid, Study};
use rayon::prelude::*;

/// One response of one run differentiated with respect to one parameter: a row of
/// `fits/derivatives.parquet`.
#[derive(Debug, Clone, PartialEq)]
pub struct DerivativeRow {
    pub analysis: String,
    pub run_id: u64,
    pub vehicle: String,
    pub response: Response,
    pub parameter: Param,
    /// The response y of the run.
    pub value: f64,
    /// ∂y/∂p; None where the response is a step function of the parameters (a sample's time).
    pub derivative: Option<f64>,
    /// ∂y/∂p·p/y: the % change of y per % change of p; None where y = 0 or without a derivative.
    pub elasticity: Option<f64>,
}

/// Differentiates every run of each `derivatives` block's vehicles (those whose status the
/// block includes), in run order whatever the thread count.
pub(crate) fn analyse(study: &Study) -> Result<Vec<DerivativeRow>> {
    let grid = Grid::new(study);
    let maneuver = study.extended.then_some(&study.maneuver);
    let mut rows = Vec::new();
    for spec in study.analysis.iter().filter(|a| a.kind == AnalysisKind::Derivatives) {
        let per_run: Vec<Result<Vec<DerivativeRow>>> = (0..grid.len())
            .into_par_iter()
            .map(|run_id| {
                let pt = grid.point(run_id);
                let vehicle = &study.vehicles[pt.vehicle].name;
                if !spec.vehicles.contains(vehicle) {
                    return Ok(Vec::new());
                }
                let out = response_derivatives(&pt.params, &study.model, maneuver, &spec.parameters)
                    .map_err(|e| Error::Fit { model: spec.name.clone(), message: format!("run {run_id}: {e}") })?;
                if !spec.include_status.contains(&out.status) {
                    return Ok(Vec::new());
                }
                let mut rows = Vec::new();
                for e in spec.responses.iter().filter_map(|r| out.get(*r)) {
                    for (j, &parameter) in spec.parameters.iter().enumerate() {
                        let derivative = e.derivatives.as_ref().map(|d| d[j]).filter(|d| d.is_finite());
                        let elasticity =
                            derivative.map(|d| d * pt.params.get(parameter) / e.value).filter(|x| x.is_finite());
                        rows.push(DerivativeRow {
                            analysis: spec.name.clone(),
                            run_id,
                            vehicle: vehicle.clone(),
                            response: e.response,
                            parameter,
                            value: e.value,
                            derivative,
                            elasticity,
                        });
                    }
                }
                Ok(rows)
            })
            .collect();
        for r in per_run {
            rows.extend(r?);
        }
    }
    Ok(rows)
}

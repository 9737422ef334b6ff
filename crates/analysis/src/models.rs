//! The dissertation's regression models on a study's runs: simple linear and semi-log fits of the
//! normalized one-at-a-time responses (Table 5.1, eqs. 5.1–5.8) and multiple regressions on raw
//! parameter values, optionally with every pairwise cross product (Tables 5.2–5.4).

use super::data::Runs;
use super::ols::{self, OlsError, OlsFit};
use latdyn_model::Named;
use latdyn_model::{Param, Response, RunStatus};
use latdyn_study::{AnalysisKind, AnalysisSpec, Interactions, Study};

/// Which regression a model is; its name is the `kind` column of `fits/models.parquet`.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display
)]
#[strum(serialize_all = "snake_case")]
pub enum ModelKind {
    /// y = β0 + β1·x on one one-at-a-time parameter's variation.
    Simple,
    /// ln y = ln A + k·x, i.e. y = A·e^{kx}.
    SemiLog,
    /// y = β0 + Σ βi·xi (and cross products) on raw parameter values.
    Multiple,
    /// The full second-order surface: linear terms, pairwise products and pure squares.
    Quadratic,
}
latdyn_core::named_by_strum!(ModelKind);

/// Why a model was not fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkipReason {
    #[error("no nominal run in the runs table")]
    NoNominalRun,
    #[error("the nominal run's status `{}` is not included", latdyn_core::Named::name(*.0))]
    NominalStatusExcluded(RunStatus),
    #[error("the nominal run has no {0}")]
    NominalMissing(Response),
    #[error("the nominal {0} is 0: the normalized response is undefined")]
    NominalZero(Response),
    #[error("normalized {response} = {value} ≤ 0: the semi-log fit needs positive values")]
    NotPositive { response: Response, value: f64 },
    #[error(transparent)]
    Ols(#[from] OlsError),
}

/// One fitted (or skipped) model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelResult {
    pub analysis: String,
    pub kind: ModelKind,
    pub response: Response,
    pub vehicle: String,
    /// The one-at-a-time parameter of a simple or semi-log fit.
    pub parameter: Option<Param>,
    /// Rows of the selection left out: excluded status or missing response.
    pub n_excluded: usize,
    /// Of those, the rows whose status is not included.
    pub n_excluded_status: usize,
    /// The nominal response a simple fit normalizes by.
    pub nominal_response: Option<f64>,
    pub fit: Option<OlsFit>,
    /// Why no fit was made.
    pub skipped: Option<SkipReason>,
}

impl ModelResult {
    /// Slope of a simple fit; for a semi-log fit A·k, its slope at nominal (Table 5.1's β1 for b).
    pub fn slope(&self) -> Option<f64> {
        let f = self.fit.as_ref()?;
        let b1 = f.terms.get(1)?.estimate?;
        match self.kind {
            ModelKind::Simple => Some(b1),
            ModelKind::SemiLog => Some(f.terms[0].estimate?.exp() * b1),
            ModelKind::Multiple | ModelKind::Quadratic => None,
        }
    }

    /// Intercept of a simple fit.
    pub fn intercept(&self) -> Option<f64> {
        (self.kind == ModelKind::Simple).then(|| self.fit.as_ref()?.terms[0].estimate).flatten()
    }

    /// A and k of y = A·e^{kx} for a semi-log fit.
    pub fn semi_log(&self) -> Option<(f64, f64)> {
        if self.kind != ModelKind::SemiLog {
            return None;
        }
        let f = self.fit.as_ref()?;
        Some((f.terms[0].estimate?.exp(), f.terms[1].estimate?))
    }

    pub fn notes(&self) -> String {
        let mut n: Vec<String> = self.skipped.iter().map(|s| s.to_string()).collect();
        if let Some(f) = &self.fit {
            n.extend(f.notes.iter().cloned());
        }
        let missing = self.n_excluded - self.n_excluded_status;
        if self.n_excluded_status > 0 {
            n.push(format!("{} run(s) left out for their status", self.n_excluded_status));
        }
        if missing > 0 {
            n.push(format!("{missing} run(s) without {} left out", self.response));
        }
        n.join("; ")
    }
}

/// Name of an intercept term.
pub const INTERCEPT: &str = "intercept";

/// The regression terms: parameters, then cross products in order (R's `a:b`), then for a
/// quadratic surface the squares (R's `I(a^2)`).
pub(crate) fn multiple_terms(spec: &AnalysisSpec) -> Vec<(String, Vec<Param>)> {
    let mut out: Vec<(String, Vec<Param>)> = spec.terms.iter().map(|p| (p.name().to_string(), vec![*p])).collect();
    let quadratic = spec.kind == AnalysisKind::Quadratic;
    if spec.interactions == Interactions::Pairwise || quadratic {
        for i in 0..spec.terms.len() {
            for j in i + 1..spec.terms.len() {
                let (a, b) = (spec.terms[i], spec.terms[j]);
                out.push((format!("{}:{}", a.name(), b.name()), vec![a, b]));
            }
        }
    }
    if quadratic {
        out.extend(spec.terms.iter().map(|p| (format!("I({}^2)", p.name()), vec![*p, *p])));
    }
    out
}

/// Parameters an analysis block reads from the runs table.
pub(crate) fn needed_params(spec: &AnalysisSpec, study: &Study) -> Vec<Param> {
    let mut out = match spec.kind {
        AnalysisKind::Simple => study.design.axes().iter().map(|a| a.param).collect(),
        AnalysisKind::Multiple | AnalysisKind::Quadratic => spec.terms.clone(),
        AnalysisKind::Sobol | AnalysisKind::Morris | AnalysisKind::FrequencyResponse => study.design.varied(),
        AnalysisKind::Derivatives => Vec::new(),
    };
    for p in &spec.at_nominal {
        if !out.contains(p) {
            out.push(*p);
        }
    }
    out
}

/// The runs a block may use: those whose `at_nominal` parameters equal the vehicle's nominal.
fn in_subgrid(spec: &AnalysisSpec, study: &Study, vehicle: &str, runs: &Runs, i: usize) -> bool {
    let Some(veh) = study.vehicles.iter().find(|v| v.name == vehicle) else { return true };
    spec.at_nominal.iter().all(|p| runs.param(*p)[i] == veh.nominal.get(*p))
}

/// A run's response, or `missing_as` where it has none.
fn value(spec: &AnalysisSpec, values: &[Option<f64>], i: usize) -> Option<f64> {
    values[i].or(spec.missing_as)
}

fn included(spec: &AnalysisSpec, status: RunStatus) -> bool {
    spec.include_status.contains(&status)
}

/// Fits every model of one analysis block on one vehicle's runs.
pub(crate) fn fit_block(spec: &AnalysisSpec, study: &Study, vehicle: &str, runs: &Runs) -> Vec<ModelResult> {
    match spec.kind {
        AnalysisKind::Simple => simple(spec, study, vehicle, runs),
        AnalysisKind::Multiple | AnalysisKind::Quadratic => multiple(spec, study, vehicle, runs),
        AnalysisKind::Sobol | AnalysisKind::Morris | AnalysisKind::FrequencyResponse | AnalysisKind::Derivatives => {
            Vec::new()
        }
    }
}

fn simple(spec: &AnalysisSpec, study: &Study, vehicle: &str, runs: &Runs) -> Vec<ModelResult> {
    let nominal_row =
        (0..runs.len()).find(|&i| runs.varied_parameter[i].is_none() && runs.variation_pct[i] == Some(0.0));
    let mut out = Vec::new();
    for axis in study.design.axes() {
        let p = axis.param;
        let semi = spec.semi_log.contains(&p);
        for &response in &spec.responses {
            let values = runs.response(response);
            let mut result = ModelResult {
                analysis: spec.name.clone(),
                kind: if semi { ModelKind::SemiLog } else { ModelKind::Simple },
                response,
                vehicle: vehicle.to_string(),
                parameter: Some(p),
                n_excluded: 0,
                n_excluded_status: 0,
                nominal_response: None,
                fit: None,
                skipped: None,
            };
            let nominal = nominal_row.filter(|&i| included(spec, runs.status[i])).and_then(|i| values[i]);
            let Some(nominal) = nominal.filter(|v| *v != 0.0) else {
                result.skipped = Some(match nominal_row.map(|i| (values[i], runs.status[i])) {
                    None => SkipReason::NoNominalRun,
                    Some((_, s)) if !included(spec, s) => SkipReason::NominalStatusExcluded(s),
                    Some((None, _)) => SkipReason::NominalMissing(response),
                    Some((Some(_), _)) => SkipReason::NominalZero(response),
                });
                out.push(result);
                continue;
            };
            result.nominal_response = Some(nominal);
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for i in 0..runs.len() {
                let mine = runs.varied_parameter[i] == Some(p) || Some(i) == nominal_row;
                if !mine || !in_subgrid(spec, study, vehicle, runs, i) {
                    continue;
                }
                match (value(spec, values, i), included(spec, runs.status[i]), runs.variation_pct[i]) {
                    (Some(v), true, Some(x)) => {
                        xs.push(x);
                        ys.push(100.0 * v / nominal);
                    }
                    (_, false, _) => {
                        result.n_excluded += 1;
                        result.n_excluded_status += 1;
                    }
                    _ => result.n_excluded += 1,
                }
            }
            match one_at_a_time_fit(xs, ys, semi) {
                Ok(f) => result.fit = Some(f),
                Err(OneAtATimeError::NotPositive(value)) => {
                    result.skipped = Some(SkipReason::NotPositive { response, value })
                }
                Err(OneAtATimeError::Ols(e)) => result.skipped = Some(e.into()),
            }
            out.push(result);
        }
    }
    out
}

/// Why a one-at-a-time fit has no result.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum OneAtATimeError {
    /// The first y ≤ 0 of a semi-log fit.
    NotPositive(f64),
    Ols(OlsError),
}

/// Table 5.1's fit of y (100·response/nominal) on x (% variation), of ln y when `semi_log`.
pub(crate) fn one_at_a_time_fit(xs: Vec<f64>, mut ys: Vec<f64>, semi_log: bool) -> Result<OlsFit, OneAtATimeError> {
    if semi_log {
        if let Some(y) = ys.iter().find(|y| **y <= 0.0) {
            return Err(OneAtATimeError::NotPositive(*y));
        }
        ys.iter_mut().for_each(|y| *y = y.ln());
    }
    let names = vec![INTERCEPT.to_string(), "variation_pct".to_string()];
    ols::fit(&names, &[vec![1.0; xs.len()], xs], &ys, true).map_err(OneAtATimeError::Ols)
}

fn multiple(spec: &AnalysisSpec, study: &Study, vehicle: &str, runs: &Runs) -> Vec<ModelResult> {
    let terms = multiple_terms(spec);
    let mut names = vec![INTERCEPT.to_string()];
    names.extend(terms.iter().map(|(n, _)| n.clone()));
    let mut out = Vec::new();
    for &response in &spec.responses {
        let values = runs.response(response);
        let grid: Vec<usize> = (0..runs.len()).filter(|&i| in_subgrid(spec, study, vehicle, runs, i)).collect();
        let rows: Vec<usize> = grid
            .iter()
            .copied()
            .filter(|&i| value(spec, values, i).is_some() && included(spec, runs.status[i]))
            .collect();
        let mut cols = vec![vec![1.0; rows.len()]];
        for (_, factors) in &terms {
            cols.push(rows.iter().map(|&i| factors.iter().map(|p| runs.param(*p)[i]).product()).collect());
        }
        let y: Vec<f64> = rows.iter().map(|&i| value(spec, values, i).expect("filtered")).collect();
        let mut result = ModelResult {
            analysis: spec.name.clone(),
            kind: if spec.kind == AnalysisKind::Quadratic { ModelKind::Quadratic } else { ModelKind::Multiple },
            response,
            vehicle: vehicle.to_string(),
            parameter: None,
            n_excluded: grid.len() - rows.len(),
            n_excluded_status: grid.iter().filter(|&&i| !included(spec, runs.status[i])).count(),
            nominal_response: None,
            fit: None,
            skipped: None,
        };
        match ols::fit(&names, &cols, &y, true) {
            Ok(f) => result.fit = Some(f),
            Err(e) => result.skipped = Some(e.into()),
        }
        out.push(result);
    }
    out
}

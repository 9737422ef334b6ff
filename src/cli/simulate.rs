use clap::Args;
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_model::simulate::simulate_traced;
use latdyn_model::{
    simulate, Formulation, Integrator, MetricsDef, ModelConfig, Param, Preset, RunOutcome, TireModel, RESPONSE_NAMES,
};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Nominal parameter set (§4.3): small, medium or suv.
    #[arg(long, default_value = "medium", value_parser = Preset::from_name)]
    pub vehicle: Preset,
    /// Override one parameter, NAME=VALUE (canonical name or the dissertation's symbol, e.g. m=1600); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Equations of motion: corrected (eq. 4.1 as written) or thesis (Appendix B as printed).
    #[arg(long, default_value = "corrected", value_parser = Formulation::from_name)]
    pub formulation: Formulation,
    /// Tire curve: piecewise (Appendix A.1) or magic_formula (A.2).
    #[arg(long, default_value = "piecewise", value_parser = TireModel::from_name)]
    pub tire: TireModel,
    /// Time stepping: rk4 (classic, every stage re-evaluated) or thesis (frozen forces, as printed).
    #[arg(long, default_value = "rk4", value_parser = Integrator::from_name)]
    pub integrator: Integrator,
    /// Response-data definitions: thesis (as printed) or iso7401.
    #[arg(long, default_value = "thesis", value_parser = MetricsDef::from_name)]
    pub metrics: MetricsDef,
    /// Print one JSON object (response data and status; null where missing) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also linearize the model at the final state: 2×2 Jacobian, eigenvalues, natural frequency, damping ratio.
    #[arg(long)]
    pub linearize: bool,
    /// Also write the time history (t, Vy, Ω, accelerations, per-wheel load, slip, force) to FILE (.parquet or .csv).
    #[arg(long, value_name = "FILE")]
    pub timeseries: Option<PathBuf>,
}

/// Applies `--set NAME=VALUE` overrides to the preset's parameters.
fn parameters(args: &SimulateArgs) -> Result<latdyn_model::Params> {
    let mut p = args.vehicle.params();
    for s in &args.set {
        let (name, value) = s.split_once('=').ok_or_else(|| Error::Usage(format!("--set {s}: expected NAME=VALUE")))?;
        let param = Param::parse(name).ok_or_else(|| {
            Error::Usage(format!(
                "--set {s}: `{name}` is not a parameter (did you mean `{}`?)",
                Param::nearest(name).name()
            ))
        })?;
        let v: f64 = value.trim().parse().map_err(|_| Error::Usage(format!("--set {s}: `{value}` is not a number")))?;
        p.set(param, v);
    }
    if let Some((_, msg)) = p.problems().into_iter().next() {
        return Err(Error::Usage(msg));
    }
    Ok(p)
}

pub fn run(args: SimulateArgs) -> Result<()> {
    let params = parameters(&args)?;
    let model = ModelConfig {
        formulation: args.formulation,
        tire: args.tire,
        integrator: args.integrator,
        metrics: args.metrics,
    };
    let (outcome, trace) = if args.timeseries.is_some() || args.linearize {
        simulate_traced(&params, &model).map(|(o, t)| (o, Some(t)))
    } else {
        simulate(&params, &model).map(|o| (o, None))
    }
    .map_err(|e| Error::Usage(e.to_string()))?;
    if let (Some(path), Some(trace)) = (&args.timeseries, &trace) {
        latdyn_store::timeseries::write(path, &latdyn_model::simulate::trace_columns(trace))?;
    }
    let linear = match (&trace, args.linearize) {
        (Some(t), true) => t.last().map(|s| linearization(&params, &model, s.vy_mps, s.yaw_rate_radps)),
        _ => None,
    };
    let text =
        if args.json { json(&model, &outcome, linear.as_ref()) } else { table(&model, &outcome, linear.as_ref()) };
    print!("{text}");
    Ok(())
}

/// The model linearized at the final state: (name, value) pairs in print order.
fn linearization(params: &latdyn_model::Params, model: &ModelConfig, vy: f64, yaw: f64) -> Vec<(String, Option<f64>)> {
    let j = latdyn_model::linear::linearize(params, model.physics(), vy, yaw);
    let m = latdyn_model::linear::modes(&j);
    let mut out: Vec<(String, Option<f64>)> = vec![
        ("jacobian_dvydot_dvy".into(), Some(j[(0, 0)])),
        ("jacobian_dvydot_dyaw".into(), Some(j[(0, 1)])),
        ("jacobian_dyawdot_dvy".into(), Some(j[(1, 0)])),
        ("jacobian_dyawdot_dyaw".into(), Some(j[(1, 1)])),
    ];
    for (k, e) in m.eigenvalues.iter().enumerate() {
        out.push((format!("eigenvalue_{}_re", k + 1), Some(e.re)));
        out.push((format!("eigenvalue_{}_im", k + 1), Some(e.im)));
    }
    out.push(("natural_frequency_radps".into(), m.natural_frequency_radps));
    out.push(("damping_ratio".into(), m.damping_ratio));
    out
}

/// One JSON object: the model, the ten response data and `status` (and the linearization, if asked).
pub fn json(model: &ModelConfig, outcome: &RunOutcome, linear: Option<&Vec<(String, Option<f64>)>>) -> String {
    let mut m = serde_json::Map::new();
    m.insert("formulation".into(), model.formulation.name().into());
    m.insert("tire".into(), model.tire.name().into());
    m.insert("integrator".into(), model.integrator.name().into());
    m.insert("metrics".into(), model.metrics.name().into());
    for (name, v) in RESPONSE_NAMES.iter().zip(outcome.response.values()) {
        m.insert(name.to_string(), v.map_or(serde_json::Value::Null, |x| serde_json::json!(x)));
    }
    m.insert("status".into(), outcome.status.name().into());
    m.insert("status_time_s".into(), outcome.status_time_s.map_or(serde_json::Value::Null, |t| serde_json::json!(t)));
    for (name, v) in linear.into_iter().flatten() {
        m.insert(name.clone(), v.map_or(serde_json::Value::Null, |x| serde_json::json!(x)));
    }
    format!("{}\n", serde_json::Value::Object(m))
}

fn table(model: &ModelConfig, outcome: &RunOutcome, linear: Option<&Vec<(String, Option<f64>)>>) -> String {
    let mut out = format!("{:<24} {}\n", "model", model.label());
    out.push_str(&format!("{:<24} {}\n", "status", outcome.status.name()));
    if let Some(t) = outcome.status_time_s {
        out.push_str(&format!("{:<24} {t}\n", "status_time_s"));
    }
    let rows = RESPONSE_NAMES.iter().map(|n| n.to_string()).zip(outcome.response.values());
    for (name, v) in rows.chain(linear.into_iter().flatten().cloned()) {
        let shown = v.map_or_else(|| "-".to_string(), |x| x.to_string());
        out.push_str(&format!("{name:<24} {shown}\n"));
    }
    out
}

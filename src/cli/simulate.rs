use crate::error::{Error, Result};
use crate::model::simulate::simulate_traced;
use crate::model::{
    simulate, Formulation, Integrator, MetricsDef, ModelConfig, Param, Preset, RunOutcome, TireModel, RESPONSE_NAMES,
};
use crate::util::Named;
use clap::Args;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Nominal parameter set (§4.3): small, medium or suv.
    #[arg(long, default_value = "medium", value_parser = Preset::from_name)]
    pub vehicle: Preset,
    /// Override one parameter, NAME=VALUE (canonical name or the dissertation's symbol, e.g. m=1600); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Equations of motion: thesis (Appendix B as printed), corrected (eq. 4.1), thesis_printed_parens.
    #[arg(long, default_value = "thesis", value_parser = Formulation::from_name)]
    pub formulation: Formulation,
    /// Tire curve: piecewise (Appendix A.1) or magic_formula (A.2).
    #[arg(long, default_value = "piecewise", value_parser = TireModel::from_name)]
    pub tire: TireModel,
    /// Time stepping: thesis (frozen forces, as printed) or rk4 (classic, every stage re-evaluated).
    #[arg(long, default_value = "thesis", value_parser = Integrator::from_name)]
    pub integrator: Integrator,
    /// Response-data definitions: thesis (as printed) or iso7401.
    #[arg(long, default_value = "thesis", value_parser = MetricsDef::from_name)]
    pub metrics: MetricsDef,
    /// Print one JSON object (response data and status; null where missing) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write the time history (t, Vy, Ω, accelerations, per-wheel load, slip, force) to FILE (.parquet or .csv).
    #[arg(long, value_name = "FILE")]
    pub timeseries: Option<PathBuf>,
}

/// Applies `--set NAME=VALUE` overrides to the preset's parameters.
fn parameters(args: &SimulateArgs) -> Result<crate::model::Params> {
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
    let outcome = match &args.timeseries {
        Some(path) => {
            let (outcome, trace) = simulate_traced(&params, &model).map_err(|e| Error::Usage(e.to_string()))?;
            crate::store::timeseries::write(path, &trace)?;
            outcome
        }
        None => simulate(&params, &model).map_err(|e| Error::Usage(e.to_string()))?,
    };
    print!("{}", if args.json { json(&outcome) } else { table(&outcome) });
    Ok(())
}

/// One JSON object: the ten response data and `status`.
pub fn json(outcome: &RunOutcome) -> String {
    let mut m = serde_json::Map::new();
    for (name, v) in RESPONSE_NAMES.iter().zip(outcome.response.values()) {
        m.insert(name.to_string(), v.map_or(serde_json::Value::Null, |x| serde_json::json!(x)));
    }
    m.insert("status".into(), outcome.status.name().into());
    format!("{}\n", serde_json::Value::Object(m))
}

fn table(outcome: &RunOutcome) -> String {
    let mut out = format!("{:<24} {}\n", "status", outcome.status.name());
    for (name, v) in RESPONSE_NAMES.iter().zip(outcome.response.values()) {
        let shown = v.map_or_else(|| "-".to_string(), |x| x.to_string());
        out.push_str(&format!("{name:<24} {shown}\n"));
    }
    out
}

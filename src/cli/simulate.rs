use clap::Args;
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_model::{
    simulate, simulate_traced, Formulation, Integrator, MetricsDef, ModelConfig, Param, Preset, RunOutcome, TireModel,
    RESPONSE_NAMES,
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
    #[arg(long, default_value = "corrected", value_parser = latdyn_study::choosable_formulation)]
    pub formulation: Formulation,
    /// Tire curve: piecewise (Appendix A.1) or magic_formula (A.2).
    #[arg(long, default_value = "piecewise", value_parser = TireModel::from_name)]
    pub tire: TireModel,
    /// Time stepping: rk4 (classic, every stage re-evaluated) or thesis (frozen forces, as printed).
    #[arg(long, default_value = "rk4", value_parser = Integrator::from_name)]
    pub integrator: Integrator,
    /// Response-data definitions: iso7401 (ISO 7401's conventions) or thesis (as printed).
    #[arg(long, default_value = "iso7401", value_parser = MetricsDef::from_name)]
    pub metrics: MetricsDef,
    /// Print one JSON object (response data and status; null where missing) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also linearize the model at the final state: 2×2 Jacobian, eigenvalues, natural frequency, damping ratio.
    #[arg(long)]
    pub linearize: bool,
    /// Also write the time history (t, Vy, Ω, accelerations, per-wheel load, slip, force) to FILE (.parquet or .csv);
    /// with --maneuver: t, δ and steering-wheel angle, Vy, Ω, a_y, heading ψ and position X, Y.
    #[arg(long, value_name = "FILE")]
    pub timeseries: Option<PathBuf>,
    /// Run a maneuver: step_steer, ramp_steer, sine_steer, sine_with_dwell, steer_table, steady_state (a trim), or a
    /// driver's closed loop: path_following, iso3888_1, iso3888_2; and print its metrics.
    #[arg(long, value_name = "KIND", value_parser = latdyn_model::ManeuverKind::from_name)]
    pub maneuver: Option<latdyn_model::ManeuverKind>,
    /// The table of `--maneuver steer_table` (a CSV with a header and rows `t_s, steer_deg`, road wheel) or of
    /// `--maneuver path_following` (rows `x_m, y_m` of the path's centreline).
    #[arg(long, value_name = "FILE")]
    pub table: Option<PathBuf>,
    /// With --maneuver iso3888_1 or iso3888_2: also bisect the highest passing speed between FROM and TO m/s to
    /// RES m/s (default 0.1).
    #[arg(long, value_name = "FROM,TO[,RES]")]
    pub passing_speed: Option<String>,
    /// What `--maneuver steady_state` holds besides the speed: road_wheel_angle or steering_wheel_angle (steer_deg),
    /// radius (radius_m) or lateral_accel (lateral_accel_mps2); default: the one `--set` gives, else road_wheel_angle.
    #[arg(long, value_name = "WHAT", value_parser = latdyn_model::SteadyFixed::from_name)]
    pub fixed: Option<latdyn_model::SteadyFixed>,
    /// A Magic Formula property file (.tir) for the front tires (`corrected` only; µ0 and su then do not apply there).
    #[arg(long, value_name = "FILE")]
    pub front_tire: Option<PathBuf>,
    /// A Magic Formula property file (.tir) for the rear tires.
    #[arg(long, value_name = "FILE")]
    pub rear_tire: Option<PathBuf>,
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
    let load = |f: &Option<PathBuf>| f.as_deref().map(latdyn_model::TireFile::load).transpose();
    p.tires = latdyn_model::AxleTires { front: load(&args.front_tire)?, rear: load(&args.rear_tire)? };
    if p.tires.any() && args.formulation != Formulation::Corrected {
        return Err(Error::Usage(format!(
            "--front-tire/--rear-tire serve --formulation corrected; {} is the printed code, which keeps the printed tires",
            args.formulation
        )));
    }
    Ok(p)
}

/// Whether `--set` names parameter `p`.
fn is_set(args: &SimulateArgs, p: Param) -> bool {
    args.set.iter().any(|s| s.split_once('=').and_then(|(n, _)| Param::parse(n)) == Some(p))
}

/// Reads a two-column CSV (header, then rows of `columns`), a `what` table.
fn read_columns(path: &PathBuf, what: &str, columns: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::Usage(format!("{}: cannot read the {what}: {e}", path.display())))?;
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate().skip(1).filter(|(_, l)| !l.trim().is_empty()) {
        let cells: Vec<f64> = line.split(',').filter_map(|c| c.trim().parse().ok()).collect();
        if cells.len() != 2 || line.split(',').count() != 2 {
            return Err(Error::Usage(format!(
                "{} line {}: expected `{columns}`, found `{line}`",
                path.display(),
                i + 1
            )));
        }
        a.push(cells[0]);
        b.push(cells[1]);
    }
    Ok((a, b))
}

/// `--passing-speed FROM,TO[,RES]` as a bracket.
fn passing_speed(args: &SimulateArgs, kind: latdyn_model::ManeuverKind) -> Result<Option<latdyn_model::SpeedBracket>> {
    let Some(text) = &args.passing_speed else { return Ok(None) };
    if kind.course().is_none() {
        return Err(Error::Usage("--passing-speed belongs to --maneuver iso3888_1 or iso3888_2".into()));
    }
    let v: Vec<f64> = text.split(',').filter_map(|c| c.trim().parse().ok()).collect();
    if !(2..=3).contains(&v.len()) || text.split(',').count() != v.len() {
        return Err(Error::Usage(format!("--passing-speed {text}: expected FROM,TO[,RES] in m/s")));
    }
    let bracket =
        latdyn_model::SpeedBracket { from_mps: v[0], to_mps: v[1], resolution_mps: v.get(2).copied().unwrap_or(0.1) };
    match bracket.problem() {
        Some(why) => Err(Error::Usage(format!("--passing-speed {text}: {why}"))),
        None => Ok(Some(bracket)),
    }
}

/// What a steady state holds: `--fixed`, else the one of radius_m and lateral_accel_mps2 that
/// `--set` gives, else steer_deg; giving two of the three (or `--fixed` with another) is refused.
fn steady_fixed(args: &SimulateArgs, kind: latdyn_model::ManeuverKind) -> Result<latdyn_model::SteadyFixed> {
    use latdyn_model::{ManeuverKind, SteadyFixed};
    if kind != ManeuverKind::SteadyState {
        return match args.fixed {
            Some(_) => Err(Error::Usage("--fixed belongs to --maneuver steady_state".into())),
            None => Ok(SteadyFixed::default()),
        };
    }
    let named: Vec<Param> =
        [Param::SteerDeg, Param::RadiusM, Param::LateralAccelMps2].into_iter().filter(|&p| is_set(args, p)).collect();
    let fixed = args.fixed.unwrap_or(if named.contains(&Param::RadiusM) {
        SteadyFixed::Radius
    } else if named.contains(&Param::LateralAccelMps2) {
        SteadyFixed::LateralAccel
    } else {
        SteadyFixed::RoadWheelAngle
    });
    match named.iter().find(|&&p| p != fixed.param()) {
        Some(other) => Err(Error::Usage(format!(
            "a steady_state holds exactly one of steer_deg, radius_m and lateral_accel_mps2 besides the speed: it holds {}, so --set {} cannot be given too",
            fixed.param().name(),
            other.name()
        ))),
        None => Ok(fixed),
    }
}

/// `simulate --maneuver`: the run's defaults filled in as a study fills them, then its metrics.
fn run_maneuver(args: &SimulateArgs, kind: latdyn_model::ManeuverKind, model: &ModelConfig) -> Result<()> {
    use latdyn_model::{simulate_maneuver_traced, Maneuver, ManeuverKind, DEFAULT_RAMP_RATE_DEGPS};
    let mut params = parameters(args)?;
    let usage = |path: &PathBuf, m: String| Error::Usage(format!("{}: {m}", path.display()));
    let (mut table, mut path) = (None, None);
    match (&args.table, kind) {
        (Some(file), ManeuverKind::SteerTable) => {
            let (t, d) = read_columns(file, "steer table", "t_s, steer_deg")?;
            table = Some(std::sync::Arc::new(latdyn_model::SteerTable::new(t, d).map_err(|m| usage(file, m))?));
        }
        (Some(file), ManeuverKind::PathFollowing) => {
            let (x, y) = read_columns(file, "path table", "x_m, y_m")?;
            path = Some(std::sync::Arc::new(latdyn_model::PathTable::new(x, y).map_err(|m| usage(file, m))?));
        }
        (None, ManeuverKind::SteerTable | ManeuverKind::PathFollowing) => {
            return Err(Error::Usage(format!("--maneuver {kind} needs --table FILE")))
        }
        (Some(_), _) => return Err(Error::Usage("--table belongs to --maneuver steer_table or path_following".into())),
        (None, _) => {}
    }
    let amplitude_from_sis = kind == ManeuverKind::SineWithDwell && !is_set(args, Param::SteerDeg);
    let fixed = steady_fixed(args, kind)?;
    let passing_speed = passing_speed(args, kind)?;
    let maneuver = Maneuver { kind, table, amplitude_from_sis, fixed, path, passing_speed };
    if let Some(why) = maneuver.refusal(model) {
        return Err(Error::Usage(why));
    }
    if kind == ManeuverKind::RampSteer && !is_set(args, Param::SteerRateDegps) {
        params.steer_rate_degps = DEFAULT_RAMP_RATE_DEGPS;
        eprintln!("note: ramp_steer without steer_rate_degps runs at the default {DEFAULT_RAMP_RATE_DEGPS} deg/s (road wheel)");
    }
    if !is_set(args, Param::DurationS) {
        if let Some(d) = maneuver.default_duration_s(&params) {
            params.duration_s = d;
        }
    }
    if let Some((_, msg)) = maneuver.problems(&params).into_iter().chain(params.problems()).next() {
        return Err(Error::Usage(msg));
    }
    if let (Some(path), ManeuverKind::SteadyState) = (&args.timeseries, kind) {
        return Err(Error::Usage(format!(
            "--timeseries {}: a steady_state is solved, not simulated, and has no time history",
            path.display()
        )));
    }
    let (out, sig) = simulate_maneuver_traced(&params, model, &maneuver).map_err(|e| Error::Usage(e.to_string()))?;
    if let Some(path) = &args.timeseries {
        let deg: Vec<f64> = sig.steer_rad.iter().map(|d| d.to_degrees()).collect();
        let mut cols = vec![
            ("t_s".to_string(), (0..sig.len()).map(|i| sig.t(i)).collect()),
            ("road_wheel_angle_deg".to_string(), deg.clone()),
            ("steering_wheel_angle_deg".to_string(), deg.iter().map(|d| d * params.steering_ratio).collect()),
            ("vy_mps".to_string(), sig.vy_mps.clone()),
            ("yaw_rate_radps".to_string(), sig.yaw_rate_radps.clone()),
            ("lateral_accel_mps2".to_string(), sig.lateral_accel_mps2.clone()),
            ("heading_rad".to_string(), sig.heading_rad.clone()),
            ("longitudinal_position_m".to_string(), sig.longitudinal_position_m.clone()),
            ("lateral_position_m".to_string(), sig.lateral_position_m.clone()),
        ];
        // the tires' lagged slips where they lag (a second pass of the same run records them)
        let slips =
            latdyn_model::maneuver_lagged_slips(&params, model, &maneuver).map_err(|e| Error::Usage(e.to_string()))?;
        if !slips.is_empty() {
            for (k, w) in ["fl", "fr", "rr", "rl"].iter().enumerate() {
                cols.push((format!("lagged_slip_angle_{w}_deg"), slips.iter().map(|s| s[k].to_degrees()).collect()));
            }
        }
        latdyn_store::timeseries::write(path, &cols)?;
    }
    let mut rows: Vec<(String, Option<f64>)> = vec![("status_time_s".into(), out.outcome.status_time_s)];
    if kind == ManeuverKind::SteadyState {
        rows.extend(kind.step_responses().iter().map(|r| (r.name().to_string(), r.of(&out.outcome.response))));
    } else {
        rows.push(("duration_s".into(), Some(params.duration_s)));
        rows.extend(RESPONSE_NAMES.iter().map(|n| n.to_string()).zip(out.outcome.response.values()));
    }
    rows.extend(kind.metrics().iter().map(|m| (m.name().to_string(), out.metrics.get(*m))));
    if args.linearize {
        rows.extend(bicycle_reference(&params));
    }
    if args.json {
        let mut m = serde_json::Map::new();
        m.insert("model".into(), model.label().into());
        m.insert("maneuver".into(), kind.name().into());
        m.insert("status".into(), out.outcome.status.name().into());
        for (name, v) in rows {
            m.insert(name, v.map_or(serde_json::Value::Null, |x| serde_json::json!(x)));
        }
        println!("{}", serde_json::Value::Object(m));
    } else {
        let mut text = format!("{:<34} {}\n{:<34} {}\n", "model", model.label(), "maneuver", kind.name());
        text.push_str(&format!("{:<34} {}\n", "status", out.outcome.status.name()));
        for (name, v) in rows {
            text.push_str(&format!("{name:<34} {}\n", v.map_or_else(|| "-".to_string(), |x| x.to_string())));
        }
        print!("{text}");
    }
    Ok(())
}

/// The linear bicycle model of the run (eq. 4.1's κ = 1): its transfer functions' coefficients
/// (highest power of s first), H(jω) at the run's frequency, K and the characteristic speed.
fn bicycle_reference(p: &latdyn_model::Params) -> Vec<(String, Option<f64>)> {
    use latdyn_model::{bicycle, characteristic_speed, understeer_gradient};
    let lin = bicycle(p, 1.0);
    let mut out = Vec::new();
    for (name, tf) in ["vy", "yaw_rate", "lateral_accel"].iter().zip(lin.transfer_functions(p.speed_mps)) {
        for (k, c) in tf.num.iter().enumerate() {
            out.push((format!("bicycle_{name}_num_{k}"), Some(*c)));
        }
    }
    for (k, c) in lin.transfer_functions(p.speed_mps)[0].den.iter().enumerate() {
        out.push((format!("bicycle_den_{k}"), Some(*c)));
    }
    let h = lin.frequency_response(p.frequency_hz, p.speed_mps);
    out.push(("bicycle_frequency_hz".into(), Some(p.frequency_hz)));
    for (name, z) in [("yaw_rate", h.yaw_rate), ("lateral_accel", h.lateral_accel)] {
        out.push((format!("bicycle_{name}_gain"), Some(z.norm())));
        out.push((format!("bicycle_{name}_phase_deg"), Some(z.arg().to_degrees())));
    }
    let k = understeer_gradient(p);
    out.push(("bicycle_understeer_gradient_rad_per_mps2".into(), Some(k)));
    out.push(("bicycle_understeer_gradient_deg_per_g".into(), Some(k.to_degrees() * latdyn_model::GRAVITY_MPS2)));
    let v = characteristic_speed(p);
    out.push(("bicycle_characteristic_speed_mps".into(), v.filter(|_| k > 0.0)));
    out.push(("bicycle_critical_speed_mps".into(), v.filter(|_| k < 0.0)));
    out
}

pub(super) fn run(args: SimulateArgs) -> Result<()> {
    if let (Some(path), None) = (&args.table, args.maneuver) {
        // a table alone would otherwise be ignored by the step steer that runs
        return Err(Error::Usage(format!(
            "--table {}: a steer table is the input of `--maneuver steer_table`; add it to run the table",
            path.display()
        )));
    }
    if let Some(kind) = args.maneuver {
        let model = ModelConfig {
            formulation: args.formulation,
            tire: args.tire,
            integrator: args.integrator,
            metrics: args.metrics,
        };
        return run_maneuver(&args, kind, &model);
    }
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
        latdyn_store::timeseries::write(path, &latdyn_model::trace_columns(trace))?;
    }
    let linear = match (&trace, args.linearize) {
        (Some(t), true) => t.last().map(|s| {
            let mut l = linearization(&params, &model, s.vy_mps, s.yaw_rate_radps);
            l.extend(bicycle_reference(&params));
            l
        }),
        _ => None,
    };
    let text =
        if args.json { json(&model, &outcome, linear.as_ref()) } else { table(&model, &outcome, linear.as_ref()) };
    print!("{text}");
    Ok(())
}

/// The model linearized at the final state: (name, value) pairs in print order.
fn linearization(params: &latdyn_model::Params, model: &ModelConfig, vy: f64, yaw: f64) -> Vec<(String, Option<f64>)> {
    let j = latdyn_model::linearize(params, model.physics(), vy, yaw);
    let m = latdyn_model::modes(&j);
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
pub(super) fn json(model: &ModelConfig, outcome: &RunOutcome, linear: Option<&Vec<(String, Option<f64>)>>) -> String {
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

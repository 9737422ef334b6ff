//! ISO 7401 frequency-response characteristic values of a `sine_steer` study: per vehicle and
//! group of runs equal in every factor but `frequency_hz`, the yaw-rate gain at 0 Hz, the
//! resonance frequency and peak/0 Hz gain ratio, the yaw-rate and a_y phase lags at 1 Hz and the
//! a_y gain at 0 Hz; then, for each value and every other varied factor, the dissertation's two
//! one-at-a-time regressions (Table 5.1's form): 100·value/nominal value on the factor's % variation,
//! linear and semi-log, with the statistics `summary(lm)` prints.

use crate::data::load_frame;
use crate::models::{one_at_a_time_fit, ModelKind, OneAtATimeError};
use crate::ols::{OlsFit, TermFit};
use latdyn_core::{Error, Named, Result};
use latdyn_model::Param;
use latdyn_store::table::{write_table, Column, Values};
use latdyn_study::{AnalysisKind, AnalysisSpec, Study};
use std::path::Path;

/// The characteristic values, in column order.
pub const VALUES: [&str; 6] = [
    "yaw_rate_gain_0hz",
    "resonance_frequency_hz",
    "peak_to_0hz_gain_ratio",
    "yaw_rate_phase_lag_1hz_deg",
    "lateral_accel_phase_lag_1hz_deg",
    "lateral_accel_gain_0hz",
];

/// One sine-steer run at one frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Point {
    pub frequency_hz: f64,
    pub yaw_rate_gain: f64,
    pub yaw_rate_phase_deg: f64,
    pub lateral_accel_gain: f64,
    pub lateral_accel_phase_deg: f64,
}

/// Gain at 0 Hz from the two lowest frequencies: |H|² is even in ω, so it is extrapolated
/// linearly in f² (exact for a first-order-in-ω² neighbourhood of 0 Hz).
fn gain_at_zero(f: &[f64], g: &[f64]) -> Option<f64> {
    match f.len() {
        0 => None,
        1 => Some(g[0]),
        _ => {
            let (x0, x1) = (f[0] * f[0], f[1] * f[1]);
            let (y0, y1) = (g[0] * g[0], g[1] * g[1]);
            let y = y0 - x0 * (y1 - y0) / (x1 - x0);
            (y > 0.0).then(|| y.sqrt())
        }
    }
}

/// Linear interpolation of `y` at `x` in increasing `xs` (None outside).
fn interpolate(xs: &[f64], y: &[f64], x: f64) -> Option<f64> {
    let j = xs.iter().position(|&v| v >= x)?;
    if xs[j] == x {
        return Some(y[j]);
    }
    if j == 0 {
        return None;
    }
    let t = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
    Some(y[j - 1] + t * (y[j] - y[j - 1]))
}

/// The characteristic values of one group's points (sorted by frequency here), [`VALUES`] order.
pub(crate) fn characteristic_values(points: &mut [Point]) -> [Option<f64>; 6] {
    points.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    let f: Vec<f64> = points.iter().map(|p| p.frequency_hz).collect();
    let gw: Vec<f64> = points.iter().map(|p| p.yaw_rate_gain).collect();
    let ga: Vec<f64> = points.iter().map(|p| p.lateral_accel_gain).collect();
    let g0 = gain_at_zero(&f, &gw);
    // resonance: an interior maximum of the yaw-rate gain above the 0 Hz gain, refined by the
    // parabola through it and its neighbours
    let imax = (0..gw.len()).max_by(|&a, &b| gw[a].total_cmp(&gw[b]));
    let peak = imax.filter(|&i| i > 0 && i + 1 < gw.len() && g0.is_some_and(|g| gw[i] > g)).map(|i| {
        let (x0, x1, x2) = (f[i - 1], f[i], f[i + 1]);
        let (y0, y1, y2) = (gw[i - 1], gw[i], gw[i + 1]);
        let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
        let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
        let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
        let c = y1 - a * x1 * x1 - b * x1;
        if a < 0.0 {
            let xv = -b / (2.0 * a);
            (xv, c - b * b / (4.0 * a))
        } else {
            (x1, y1)
        }
    });
    let pw: Vec<f64> = points.iter().map(|p| p.yaw_rate_phase_deg).collect();
    let pa: Vec<f64> = points.iter().map(|p| p.lateral_accel_phase_deg).collect();
    [
        g0,
        peak.map(|p| p.0),
        peak.and_then(|p| g0.map(|g| p.1 / g)),
        interpolate(&f, &pw, 1.0).map(|x| -x),
        interpolate(&f, &pa, 1.0).map(|x| -x),
        gain_at_zero(&f, &ga),
    ]
}

/// One group's row: vehicle, the group's factor values, the characteristic values.
#[derive(Clone, Debug, PartialEq)]
pub struct GroupRow {
    pub analysis: String,
    pub vehicle: String,
    pub factors: Vec<(Param, f64)>,
    pub n_frequencies: usize,
    pub values: [Option<f64>; 6],
}

/// One regression of a characteristic value on a factor across the groups on the factor's
/// one-at-a-time line through the nominal group (every other factor at the vehicle's nominal).
#[derive(Clone, Debug, PartialEq)]
pub struct ValueFit {
    pub analysis: String,
    pub vehicle: String,
    pub value: &'static str,
    pub factor: Param,
    /// `simple` (100·v/v_nom = β0 + β1·Δ%) or `semi_log` (ln of the same = β0 + β1·Δ%).
    pub model: ModelKind,
    /// The value at the nominal group, v_nom.
    pub nominal_value: Option<f64>,
    pub fit: Option<OlsFit>,
    /// Why there is no fit.
    pub skipped: Option<String>,
}

impl ValueFit {
    /// β1, the % change of the value per % of the factor (`semi_log`: of its logarithm).
    pub fn slope(&self) -> Option<f64> {
        self.fit.as_ref()?.terms.get(1)?.estimate
    }
    pub fn intercept(&self) -> Option<f64> {
        self.fit.as_ref()?.terms.first()?.estimate
    }
    pub fn r_squared(&self) -> Option<f64> {
        self.fit.as_ref()?.r_squared
    }
}

/// The simple and semi-log fits of every value on factor `j` of the group keys.
fn value_fits(spec: &AnalysisSpec, vehicle: &str, nominal: &[f64], rows: &[GroupRow], j: usize) -> Vec<ValueFit> {
    let on_line = |r: &GroupRow| r.factors.iter().enumerate().all(|(k, f)| k == j || f.1 == nominal[k]);
    let line: Vec<&GroupRow> = rows.iter().filter(|r| on_line(r)).collect();
    let nominal_row = line.iter().find(|r| r.factors[j].1 == nominal[j]);
    let mut out = Vec::new();
    for (v, value) in VALUES.iter().enumerate() {
        for model in [ModelKind::Simple, ModelKind::SemiLog] {
            let mut f = ValueFit {
                analysis: spec.name.clone(),
                vehicle: vehicle.to_string(),
                value,
                factor: spec.terms[j],
                model,
                nominal_value: nominal_row.and_then(|r| r.values[v]),
                fit: None,
                skipped: None,
            };
            let Some(v_nom) = f.nominal_value.filter(|x| *x != 0.0) else {
                f.skipped = Some(match nominal_row {
                    None => "no group at the nominal value of every factor".into(),
                    Some(_) => "the nominal group has no (or a zero) value".into(),
                });
                out.push(f);
                continue;
            };
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for r in &line {
                if let Some(y) = r.values[v] {
                    xs.push(100.0 * (r.factors[j].1 / nominal[j] - 1.0));
                    ys.push(100.0 * y / v_nom);
                }
            }
            match one_at_a_time_fit(xs, ys, model == ModelKind::SemiLog) {
                Ok(fit) => f.fit = Some(fit),
                Err(OneAtATimeError::NotPositive(y)) => {
                    f.skipped = Some(format!("a value of {y} % of nominal has no logarithm"))
                }
                Err(OneAtATimeError::Ols(e)) => f.skipped = Some(e.to_string()),
            }
            out.push(f);
        }
    }
    out
}

/// Computes every `frequency_response` block of `study` on the runs in `dir`.
pub fn analyse(study: &Study, dir: &Path) -> Result<(Vec<GroupRow>, Vec<ValueFit>)> {
    let (mut rows, mut fits) = (Vec::new(), Vec::new());
    for spec in study.analysis.iter().filter(|a| a.kind == AnalysisKind::FrequencyResponse) {
        for vehicle in &spec.vehicles {
            let def = study.vehicles.iter().find(|v| &v.name == vehicle).expect("validated vehicle");
            let nominal: Vec<f64> = spec.terms.iter().map(|p| def.nominal.get(*p)).collect();
            let (r, f) = analyse_vehicle(spec, dir, vehicle, &nominal)?;
            rows.extend(r);
            fits.extend(f);
        }
    }
    Ok((rows, fits))
}

fn analyse_vehicle(
    spec: &AnalysisSpec,
    dir: &Path,
    vehicle: &str,
    nominal: &[f64],
) -> Result<(Vec<GroupRow>, Vec<ValueFit>)> {
    let metrics = ["yaw_rate_gain", "yaw_rate_phase_deg", "lateral_accel_gain", "lateral_accel_phase_deg"];
    let mut cols: Vec<String> = vec!["status".into(), Param::FrequencyHz.name().into()];
    cols.extend(spec.terms.iter().map(|p| p.name().to_string()));
    cols.extend(metrics.iter().map(|s| s.to_string()));
    let df = load_frame(dir, Some(vehicle), &cols)?;
    let err = |e: polars::prelude::PolarsError| Error::data(dir.join("runs"), format!("reading the runs table: {e}"));
    let floats = |name: &str| -> Result<Vec<Option<f64>>> {
        Ok(df.column(name).map_err(err)?.f64().map_err(err)?.iter().collect())
    };
    let status = crate::columns::run_status(&df, dir)?;
    let freq = floats(Param::FrequencyHz.name())?;
    let factor_cols: Vec<Vec<Option<f64>>> = spec.terms.iter().map(|p| floats(p.name())).collect::<Result<_>>()?;
    let metric_cols: Vec<Vec<Option<f64>>> = metrics.iter().map(|m| floats(m)).collect::<Result<_>>()?;
    // groups in first-appearance (run_id) order, keyed by the bits of every other factor
    let mut groups: Vec<(Vec<u64>, Vec<Point>)> = Vec::new();
    for i in 0..status.len() {
        let included = spec.include_status.contains(&status[i]);
        let key: Vec<u64> = factor_cols.iter().map(|c| c[i].unwrap_or(f64::NAN).to_bits()).collect();
        let point = match (freq[i], metric_cols[0][i], metric_cols[1][i], metric_cols[2][i], metric_cols[3][i]) {
            (Some(f), Some(a), Some(b), Some(c), Some(d)) if included => Some(Point {
                frequency_hz: f,
                yaw_rate_gain: a,
                yaw_rate_phase_deg: b,
                lateral_accel_gain: c,
                lateral_accel_phase_deg: d,
            }),
            _ => None,
        };
        let at = match groups.iter().position(|g| g.0 == key) {
            Some(j) => j,
            None => {
                groups.push((key, Vec::new()));
                groups.len() - 1
            }
        };
        groups[at].1.extend(point);
    }
    let mut rows = Vec::new();
    for (key, mut points) in groups {
        let values = characteristic_values(&mut points);
        rows.push(GroupRow {
            analysis: spec.name.clone(),
            vehicle: vehicle.to_string(),
            factors: spec.terms.iter().zip(&key).map(|(p, b)| (*p, f64::from_bits(*b))).collect(),
            n_frequencies: points.len(),
            values,
        });
    }
    let fits = (0..spec.terms.len()).flat_map(|j| value_fits(spec, vehicle, nominal, &rows, j)).collect();
    Ok((rows, fits))
}

/// Writes `fits/frequency_response.parquet` (one row per group) and
/// `fits/frequency_response_fits.parquet` (one row per value and factor).
pub(crate) fn write(dir: &Path, rows: &[GroupRow], fits: &[ValueFit]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let strs = |v: Vec<Option<String>>| Values::Str(v);
    let mut cols = vec![
        Column::new("analysis", false, strs(rows.iter().map(|r| Some(r.analysis.clone())).collect())),
        Column::new("vehicle", false, strs(rows.iter().map(|r| Some(r.vehicle.clone())).collect())),
    ];
    if let Some(first) = rows.first() {
        for (j, (p, _)) in first.factors.iter().enumerate() {
            let v = rows.iter().map(|r| r.factors.get(j).map(|f| f.1)).collect();
            cols.push(Column::new(p.name(), true, Values::F64(v)));
        }
    }
    cols.push(Column::new(
        "n_frequencies",
        false,
        Values::I64(rows.iter().map(|r| Some(r.n_frequencies as i64)).collect()),
    ));
    for (v, name) in VALUES.iter().enumerate() {
        cols.push(Column::new(*name, true, Values::F64(rows.iter().map(|r| r.values[v]).collect())));
    }
    write_table(&dir.join("frequency_response.parquet"), &cols)?;
    let f64s = |g: &dyn Fn(&ValueFit) -> Option<f64>| Values::F64(fits.iter().map(g).collect());
    let stat = |g: fn(&OlsFit) -> Option<f64>| f64s(&move |f| f.fit.as_ref().and_then(g));
    let slope = |g: fn(&TermFit) -> Option<f64>| f64s(&move |f| f.fit.as_ref()?.terms.get(1).and_then(g));
    let notes = |f: &ValueFit| {
        f.skipped.clone().unwrap_or_else(|| f.fit.as_ref().map_or(String::new(), |x| x.notes.join("; ")))
    };
    let cols = vec![
        Column::new("analysis", false, strs(fits.iter().map(|f| Some(f.analysis.clone())).collect())),
        Column::new("vehicle", false, strs(fits.iter().map(|f| Some(f.vehicle.clone())).collect())),
        Column::new("value", false, strs(fits.iter().map(|f| Some(f.value.to_string())).collect())),
        Column::new("parameter", false, strs(fits.iter().map(|f| Some(f.factor.name().to_string())).collect())),
        Column::new("model", false, strs(fits.iter().map(|f| Some(f.model.name().to_string())).collect())),
        Column::new("nominal_value", true, f64s(&|f| f.nominal_value)),
        Column::new("n_obs", true, Values::I64(fits.iter().map(|f| f.fit.as_ref().map(|x| x.n_obs as i64)).collect())),
        Column::new("intercept", true, f64s(&|f| f.intercept())),
        Column::new("slope", true, f64s(&|f| f.slope())),
        Column::new("slope_std_error", true, slope(|t| t.std_error)),
        Column::new("slope_t_value", true, slope(|t| t.t_value)),
        Column::new("slope_p_value", true, slope(|t| t.p_value)),
        Column::new("r_squared", true, stat(|x| x.r_squared)),
        Column::new("adj_r_squared", true, stat(|x| x.adj_r_squared)),
        Column::new("f_statistic", true, stat(|x| x.f_statistic)),
        Column::new("f_p_value", true, stat(|x| x.f_p_value)),
        Column::new("residual_std_error", true, stat(|x| x.residual_std_error)),
        Column::new("notes", false, strs(fits.iter().map(|f| Some(notes(f))).collect())),
    ];
    write_table(&dir.join("frequency_response_fits.parquet"), &cols)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_order_gain_gives_its_closed_form_resonance_and_zero_hz_gain() {
        // |H|² = 1/((1 − r²)² + (2ζr)²), r = f/fn: resonance at fn·√(1 − 2ζ²), peak 1/(2ζ√(1 − ζ²))
        let (fn_, zeta) = (1.2, 0.3);
        let mut pts: Vec<Point> = (1..=60)
            .map(|k| {
                let f = 0.05 * k as f64;
                let r = f / fn_;
                let g = 1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
                Point {
                    frequency_hz: f,
                    yaw_rate_gain: g,
                    yaw_rate_phase_deg: -10.0 * f,
                    lateral_accel_gain: 2.0,
                    lateral_accel_phase_deg: -20.0 * f,
                }
            })
            .collect();
        let v = characteristic_values(&mut pts);
        assert!((v[0].unwrap() - 1.0).abs() < 1e-3, "{v:?}");
        let fr = fn_ * (1.0 - 2.0 * zeta * zeta).sqrt();
        assert!((v[1].unwrap() - fr).abs() < 2e-3, "{} vs {fr}", v[1].unwrap());
        let peak = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
        assert!((v[2].unwrap() - peak).abs() < 2e-3 * peak);
        assert!((v[3].unwrap() - 10.0).abs() < 1e-12 && (v[4].unwrap() - 20.0).abs() < 1e-12);
        assert_eq!(v[5], Some(2.0));
    }

    #[test]
    fn a_gain_without_a_peak_has_no_resonance() {
        let mut pts: Vec<Point> = (1..=10)
            .map(|k| Point {
                frequency_hz: 0.2 * k as f64,
                yaw_rate_gain: 1.0 / (1.0 + 0.2 * k as f64),
                yaw_rate_phase_deg: 0.0,
                lateral_accel_gain: 1.0,
                lateral_accel_phase_deg: 0.0,
            })
            .collect();
        let v = characteristic_values(&mut pts);
        assert_eq!((v[1], v[2]), (None, None));
    }
}

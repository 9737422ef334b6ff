//! Regression tables as Markdown and CSV: laid out like Tables 5.1–5.4 and eqs. 5.1–5.8, with
//! the full statistics beneath. No dates or times, so a rerun reproduces them byte for byte.

use latdyn_analysis::load_frame;
use latdyn_analysis::{ModelKind, ModelResult, Stationary, INTERCEPT};
use latdyn_core::{Error, Named, Result};
use latdyn_model::{Param, Response};
use latdyn_study::{AnalysisKind, AnalysisSpec, Interactions};
use std::fmt::Write;
use std::path::Path;

/// The response's title and dissertation symbol.
pub(crate) fn response_label(r: Response) -> (&'static str, Option<&'static str>) {
    (r.title(), r.symbol())
}

/// The one number rule of every report's text (Markdown tables, prose, figure labels; CSV cells
/// keep every digit): `sig` significant digits, fixed notation for 1e-3 ≤ |x| < 1e5 (`5.9896`,
/// `-0.30944`), an exponent only outside it (`1.216e-14`, `9.094e5`); zero is `0`.
pub fn sig(x: f64, sig: usize) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return x.to_string();
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-3..5).contains(&mag) {
        return format!("{:.*e}", sig - 1, x);
    }
    let decimals = (sig as i32 - 1 - mag).max(0) as usize;
    format!("{x:.decimals$}")
}

/// The resolution of a sensitivity index as a share of its scale (a Sobol' index's: the
/// response's variance, so 1; a Morris measure's: the response's largest μ*): an index whose
/// estimate and interval lie within ± this share shows no measurable effect.
pub const INDEX_RESOLUTION: f64 = 1e-6;

/// Whether an index (its estimate, its interval if any) shows no measurable effect at `scale`
/// ([`INDEX_RESOLUTION`]); the reports print it as `0`, the Parquet keeps the estimate.
pub fn no_measurable_effect(estimate: f64, interval: Option<(f64, f64)>, scale: f64) -> bool {
    let tiny = |x: f64| x.abs() < INDEX_RESOLUTION * scale;
    tiny(estimate) && interval.is_none_or(|(lo, hi)| tiny(lo) && tiny(hi))
}

/// An index as the reports print it: [`sig`], or `0` where it shows no measurable effect.
pub fn index_text(estimate: f64, interval: Option<(f64, f64)>, scale: f64, digits: usize) -> String {
    if no_measurable_effect(estimate, interval, scale) {
        "0".to_string()
    } else {
        sig(estimate, digits)
    }
}

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, digits))
}

/// Full precision for CSV cells (shortest text that reads back to the same double).
pub(crate) fn csv_num(x: Option<f64>) -> String {
    x.map_or_else(String::new, |v| v.to_string())
}

pub(crate) fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn param_label(p: Param) -> String {
    format!("{} ({})", p.label(), p.name())
}

/// Markdown and CSV for one analysis block's models.
pub(crate) fn block_tables(spec: &AnalysisSpec, models: &[&ModelResult]) -> (String, String) {
    match spec.kind {
        AnalysisKind::Simple => simple_tables(spec, models),
        AnalysisKind::Multiple | AnalysisKind::Quadratic => multiple_tables(spec, models),
        // written by their own modules (sensitivity, frequency, derivatives)
        AnalysisKind::Sobol | AnalysisKind::Morris | AnalysisKind::FrequencyResponse | AnalysisKind::Derivatives => {
            (String::new(), String::new())
        }
    }
}

/// The stationary point of each quadratic model, in physical units, with its kind.
pub(crate) fn stationary_section(points: &[(&ModelResult, Option<&Stationary>)]) -> String {
    let mut md = String::from(
        "## Stationary points

Where the fitted surface's gradient vanishes, x_s = −½·B⁻¹·b, and its kind from the eigenvalues of B \
         (all positive: minimum, all negative: maximum, mixed: saddle; none when B is singular). A point outside the \
         design's region is an extrapolation.\n\n| vehicle | response | kind | point | inside the design | response there | eigenvalues of B |\n|---|---|---|---|---|---:|---|\n",
    );
    for (m, s) in points {
        let Some(s) = s else {
            let _ = writeln!(md, "| {} | `{}` | not fitted | – | – | – | – |", m.vehicle, m.response);
            continue;
        };
        let point: Vec<String> = s.point.iter().map(|(p, v)| format!("{} = {}", p.name(), sig(*v, 5))).collect();
        let eig: Vec<String> = s.eigenvalues.iter().map(|v| sig(*v, 3)).collect();
        let _ = writeln!(
            md,
            "| {} | `{}` | {} | {} | {} | {} | {} |",
            m.vehicle,
            m.response,
            s.kind,
            if point.is_empty() { "–".to_string() } else { point.join(", ") },
            s.inside.map_or("–", |i| if i { "yes" } else { "no (extrapolated)" }),
            opt(s.response, 5),
            eig.join(", ")
        );
    }
    md.push('\n');
    md
}

fn simple_tables(spec: &AnalysisSpec, models: &[&ModelResult]) -> (String, String) {
    let mut md = String::new();
    let mut csv = String::from(
        "analysis,vehicle,response,parameter,kind,slope,intercept,r_squared,semi_log_a,semi_log_k,n_obs,n_excluded,notes\n",
    );
    let _ = writeln!(md, "# {} (simple regression, Table 5.1 layout)\n", spec.name);
    let _ = writeln!(
        md,
        "x = variation of the parameter in % of nominal; y = 100 · response / nominal response (eq. 4.7, in %).\n\
         Simple fits: slope β1 of y = β0 + β1·x. Semi-log fits (parameters {}): ln y = ln A + k·x, \
         reported as y = A·e^(kx); their β1 is the slope at nominal, A·k, and r² is the log fit's.\n",
        if spec.semi_log.is_empty() {
            "none".to_string()
        } else {
            spec.semi_log.iter().map(|p| p.label()).collect::<Vec<_>>().join(", ")
        }
    );
    for vehicle in &spec.vehicles {
        let mine: Vec<&&ModelResult> = models.iter().filter(|m| &m.vehicle == vehicle).collect();
        let _ = writeln!(md, "## Vehicle: {vehicle}\n");
        for response in &spec.responses {
            let (label, y) = response_label(*response);
            let _ = writeln!(md, "### {label}{} — `{response}`\n", y.map_or(String::new(), |y| format!(" ({y})")));
            let _ = writeln!(md, "| parameter | slope (β1) | r² | fit | n | notes |\n|---|---:|---:|---|---:|---|");
            for m in mine.iter().filter(|m| &m.response == response) {
                let p = m.parameter.expect("simple fits have a parameter");
                let fit = match (m.semi_log(), m.intercept(), m.slope()) {
                    (Some((a, k)), _, _) => format!("y = {}·e^({}·x)", sig(a, 4), sig(k, 4)),
                    (None, Some(b0), Some(b1)) => {
                        format!("y = {} {} {}·x", sig(b0, 4), if b1 < 0.0 { '−' } else { '+' }, sig(b1.abs(), 4))
                    }
                    _ => "–".to_string(),
                };
                let r2 = m.fit.as_ref().and_then(|f| f.r_squared);
                let n = m.fit.as_ref().map_or(0, |f| f.n_obs);
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {} | {} |",
                    param_label(p),
                    opt(m.slope(), 4),
                    opt(r2, 4),
                    fit,
                    n,
                    m.notes()
                );
                let (a, k) = m.semi_log().map_or((None, None), |(a, k)| (Some(a), Some(k)));
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    csv_text(&m.analysis),
                    csv_text(vehicle),
                    response,
                    p.name(),
                    m.kind,
                    csv_num(m.slope()),
                    csv_num(m.intercept()),
                    csv_num(r2),
                    csv_num(a),
                    csv_num(k),
                    n,
                    m.n_excluded,
                    csv_text(&m.notes())
                );
            }
            md.push('\n');
        }
        let semi: Vec<&&&ModelResult> = mine.iter().filter(|m| m.kind == ModelKind::SemiLog).collect();
        if !semi.is_empty() {
            let _ = writeln!(md, "### Semi-log fits (eqs. 5.1–5.8 layout)\n");
            for m in semi {
                let (_, y) = response_label(m.response);
                let p = m.parameter.expect("semi-log fits have a parameter");
                match m.semi_log() {
                    Some((a, k)) => {
                        let r2 = m.fit.as_ref().and_then(|f| f.r_squared);
                        let _ = writeln!(
                            md,
                            "- {} = {}·e^({}·{})  (r² = {}) — `{}`",
                            y.unwrap_or(m.response.name()),
                            sig(a, 4),
                            sig(k, 4),
                            p.label(),
                            opt(r2, 4),
                            m.response
                        );
                    }
                    None => {
                        let _ = writeln!(md, "- {} — `{}`: {}", y.unwrap_or(m.response.name()), m.response, m.notes());
                    }
                }
            }
            md.push('\n');
        }
    }
    (md, csv)
}

/// The fitted equation in the dissertation's form, e.g. `y1 = -0.0759 - 2.51e-4 m + …`.
pub(crate) fn equation(m: &ModelResult) -> String {
    let (_, y) = response_label(m.response);
    let Some(f) = &m.fit else { return format!("{} not fitted: {}", y.unwrap_or(m.response.name()), m.notes()) };
    let mut s = format!("{} =", y.unwrap_or(m.response.name()));
    for (i, t) in f.terms.iter().enumerate() {
        let label = if t.term == INTERCEPT { String::new() } else { format!(" {}", term_label(&t.term)) };
        match t.estimate {
            Some(v) if i == 0 => s.push_str(&format!(" {}{label}", sig(v, 3))),
            Some(v) => s.push_str(&format!(" {} {}{label}", if v < 0.0 { '-' } else { '+' }, sig(v.abs(), 3))),
            None => s.push_str(&format!(" + NA{label}")),
        }
    }
    s
}

/// `mass_kg:yaw_inertia_kgm2` → `m·Iz`.
pub fn term_label(term: &str) -> String {
    if let Some(p) = term.strip_prefix("I(").and_then(|t| t.strip_suffix("^2)")).and_then(Param::parse) {
        return format!("{}²", p.label());
    }
    term.split(':')
        .map(|p| Param::parse(p).map_or(p.to_string(), |q| q.label().to_string()))
        .collect::<Vec<_>>()
        .join("·")
}

fn multiple_tables(spec: &AnalysisSpec, models: &[&ModelResult]) -> (String, String) {
    let mut md = String::new();
    let mut csv = String::from(
        "analysis,vehicle,response,term,estimate,std_error,t_value,p_value,ci_low,ci_high,n_obs,n_excluded,df_model,df_resid,r_squared,adj_r_squared,f_statistic,f_p_value,residual_std_error,notes\n",
    );
    let terms: Vec<String> = spec.terms.iter().map(|p| p.label().to_string()).collect();
    if spec.kind == AnalysisKind::Quadratic {
        let _ = writeln!(
            md,
            "# {} (quadratic response surface)\n\ny = β0 + Σ βᵢ·xᵢ + Σ βᵢⱼ·xᵢ·xⱼ + Σ βᵢᵢ·xᵢ² on raw parameter values: {}, every pairwise product and every square.\n",
            spec.name,
            terms.join(", ")
        );
    } else {
        let _ = writeln!(
            md,
            "# {} (multiple regression{}, Table 5.2 layout)\n\ny = β0 + Σ βᵢ·xᵢ on raw parameter values: {}{}.\n",
            spec.name,
            if spec.interactions == Interactions::Pairwise { " with cross products" } else { "" },
            terms.join(", "),
            if spec.interactions == Interactions::Pairwise { ", and every pairwise product" } else { "" }
        );
    }
    for vehicle in &spec.vehicles {
        let mine: Vec<&&ModelResult> = models.iter().filter(|m| &m.vehicle == vehicle).collect();
        let _ = writeln!(
            md,
            "## Vehicle: {vehicle}\n\n| response | multiple regression model | F | R² |\n|---|---|---:|---:|"
        );
        for m in &mine {
            let (label, y) = response_label(m.response);
            let f = m.fit.as_ref();
            let _ = writeln!(
                md,
                "| {label}{} | {} | {} | {} |",
                y.map_or(String::new(), |y| format!(" ({y})")),
                equation(m),
                opt(f.and_then(|f| f.f_statistic), 5),
                opt(f.and_then(|f| f.r_squared), 4)
            );
        }
        md.push('\n');
        for m in &mine {
            let _ = writeln!(md, "### Full statistics: `{}`\n", m.response);
            let Some(f) = &m.fit else {
                let _ = writeln!(md, "Not fitted: {}\n", m.notes());
                continue;
            };
            let _ = writeln!(
                md,
                "n = {}, df model = {}, df residual = {}, rank = {}, R² = {}, adjusted R² = {}, F = {} (p = {}), \
                 residual standard error = {}, condition number = {}\n",
                f.n_obs,
                f.df_model,
                f.df_resid,
                f.rank,
                opt(f.r_squared, 6),
                opt(f.adj_r_squared, 6),
                opt(f.f_statistic, 6),
                opt(f.f_p_value, 4),
                opt(f.residual_std_error, 6),
                opt(f.condition_number, 4)
            );
            let _ = writeln!(
                md,
                "| term | estimate | std. error | t value | Pr(>\\|t\\|) | 95 % CI |\n|---|---:|---:|---:|---:|---|"
            );
            for t in &f.terms {
                let ci = match (t.ci_low, t.ci_high) {
                    (Some(a), Some(b)) => format!("[{}, {}]", sig(a, 6), sig(b, 6)),
                    _ => "–".to_string(),
                };
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {} | {} |",
                    term_label(&t.term),
                    opt(t.estimate, 6),
                    opt(t.std_error, 6),
                    opt(t.t_value, 5),
                    opt(t.p_value, 4),
                    ci
                );
                let _ = writeln!(
                    csv,
                    "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                    csv_text(&m.analysis),
                    csv_text(vehicle),
                    m.response,
                    t.term,
                    csv_num(t.estimate),
                    csv_num(t.std_error),
                    csv_num(t.t_value),
                    csv_num(t.p_value),
                    csv_num(t.ci_low),
                    csv_num(t.ci_high),
                    f.n_obs,
                    m.n_excluded,
                    f.df_model,
                    f.df_resid,
                    csv_num(f.r_squared),
                    csv_num(f.adj_r_squared),
                    csv_num(f.f_statistic),
                    csv_num(f.f_p_value),
                    csv_num(f.residual_std_error),
                    csv_text(&m.notes())
                );
            }
            if !m.notes().is_empty() {
                let _ = writeln!(md, "\nNotes: {}", m.notes());
            }
            md.push('\n');
        }
    }
    (md, csv)
}

/// A value to five significant digits ([`sig`]: an exponent only outside [1e-3, 1e5)), `–` when none.
pub(crate) fn cell(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 5))
}

/// Float columns of one vehicle's rows of a study's runs, in run_id order.
pub(crate) fn columns(dir: &Path, vehicle: &str, names: &[&str]) -> Result<Vec<Vec<Option<f64>>>> {
    let cols: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let df = load_frame(dir, Some(vehicle), &cols)?;
    names
        .iter()
        .map(|n| {
            let c = df.column(n).map_err(|e| Error::data(dir, e.to_string()))?;
            Ok(c.f64().map_err(|e| Error::data(dir, e.to_string()))?.iter().collect())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_switch_to_scientific_outside_the_readable_range() {
        assert_eq!(sig(-7.9596, 3), "-7.96");
        assert_eq!(sig(0.97623, 4), "0.9762");
        assert_eq!(sig(1.45e-9, 3), "1.45e-9");
        assert_eq!(sig(1754.93, 5), "1754.9");
        assert_eq!(sig(123456.0, 3), "1.23e5");
        assert_eq!(term_label("mass_kg:stability_factor"), "m·S.F.");
        // the handling report's numbers, once printed as 5.989623e0 and -3.094434e-1
        assert_eq!(sig(5.989623, 5), "5.9896");
        assert_eq!(sig(-0.3094434, 5), "-0.30944");
        assert_eq!(sig(1.215650e-14, 2), "1.2e-14");
        assert_eq!(sig(0.0, 5), "0");
    }

    #[test]
    fn an_index_within_the_resolution_of_its_scale_shows_no_measurable_effect() {
        // a total index of a factor with no effect: 1.24e-26, its interval excluding 0
        assert!(no_measurable_effect(1.24e-26, Some((1.1e-26, 1.4e-26)), 1.0));
        assert_eq!(index_text(1.24e-26, Some((1.1e-26, 1.4e-26)), 1.0, 3), "0");
        // a small estimate with a wide interval, or one measurable at its scale, is printed
        assert!(!no_measurable_effect(1e-8, Some((-0.01, 0.01)), 1.0));
        assert_eq!(index_text(2.5e-4, Some((2e-4, 3e-4)), 1.0, 3), "2.50e-4");
        // Morris: relative to the response's largest mu*
        assert!(no_measurable_effect(3e-9, None, 0.01));
        assert!(!no_measurable_effect(3e-9, None, 1e-3));
    }
}

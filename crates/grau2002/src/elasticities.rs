//! elasticities.md: Table 5.1's slopes beside their local counterpart. A slope β1 of Table 5.1
//! regresses 100·y/y0 on the % variation of p over the whole ±15–50 % range; the elasticity
//! ∂y/∂p·p0/y0 is the same quantity's tangent at the nominal point, exact by dual numbers
//! through the same simulation. Both formulations; the printed times get none (they are sample
//! indices × h, step functions of the parameters), so the ISO 7401 definitions' are given beside.

use crate::sources::Sources;
use crate::vocabulary::{num, studies, symbol, Source, OAT_PARAMS, RESPONSES};
use latdyn_analysis::Fits;
use latdyn_core::{Error, Result};
use latdyn_model::{response_derivatives, MetricsDef, ModelConfig, Param, Params, Response};
use std::fmt::Write;
use std::path::Path;

/// A slope and an elasticity disagree when they differ by more than this share of the larger.
const DISAGREE: f64 = 0.2;
/// Slopes and elasticities below this are no effect (a steady value's on Iz is rounding, ~1e-14).
const NO_EFFECT: f64 = 1e-9;

/// ∂y/∂p·p0/y0 of each response (rows, [`RESPONSES`]) and parameter (columns, [`OAT_PARAMS`])
/// at `p`, normalized by the nominal point's `p0` and `y0` (Table 5.1's scale); None without one.
fn scaled_elasticities(
    p: &Params,
    p0: &Params,
    y0: &[Option<f64>],
    model: &ModelConfig,
) -> Result<Vec<Vec<Option<f64>>>> {
    let out = response_derivatives(p, model, None, &OAT_PARAMS)
        .map_err(|e| Error::Fit { model: "elasticities".into(), message: e.to_string() })?;
    Ok(RESPONSES
        .iter()
        .zip(y0)
        .map(|(r, y0)| {
            let d = out.get(*r).and_then(|e| e.derivatives.clone());
            OAT_PARAMS
                .iter()
                .enumerate()
                .map(|(j, q)| {
                    let (d, y0) = (d.as_ref()?[j], (*y0)?);
                    Some(d * p0.get(*q) / y0).filter(|x| x.is_finite())
                })
                .collect()
        })
        .collect())
}

/// One formulation's numbers for one cell: β1, the elasticity (printed and ISO 7401
/// definitions), and the ISO elasticities at the two ends of the parameter's range.
struct Cell {
    slope: Option<f64>,
    printed: Option<f64>,
    iso: Option<f64>,
    ends: (Option<f64>, Option<f64>),
}

/// Every cell of one formulation's one-at-a-time study for `vehicle`.
fn cells(root: &Path, study: &str, fits: &Fits, vehicle: &str) -> Result<Vec<Vec<Cell>>> {
    let s = latdyn_study::study_of(&root.join(study))?;
    let Some(v) = s.vehicles.iter().find(|v| v.name == vehicle) else {
        return Err(Error::Fit { model: "elasticities".into(), message: format!("{study} has no vehicle {vehicle}") });
    };
    let p0 = v.nominal;
    let iso = ModelConfig { metrics: MetricsDef::Iso7401, ..s.model };
    let values = |model: &ModelConfig| -> Result<Vec<Option<f64>>> {
        let out = response_derivatives(&p0, model, None, &[])
            .map_err(|e| Error::Fit { model: "elasticities".into(), message: e.to_string() })?;
        Ok(RESPONSES.iter().map(|r| out.get(*r).map(|e| e.value)).collect())
    };
    let (y0_printed, y0_iso) = (values(&s.model)?, values(&iso)?);
    let printed = scaled_elasticities(&p0, &p0, &y0_printed, &s.model)?;
    let at_nominal = scaled_elasticities(&p0, &p0, &y0_iso, &iso)?;
    // the ISO elasticities at each parameter's lowest and highest level, on the nominal scale
    let mut ends = Vec::new();
    for (j, q) in OAT_PARAMS.iter().enumerate() {
        let Some(axis) = s.design.axes().iter().find(|a| a.param == *q) else {
            ends.push((vec![None; RESPONSES.len()], vec![None; RESPONSES.len()]));
            continue;
        };
        let end = |k: usize| -> Result<Vec<Option<f64>>> {
            let mut p = p0;
            axis.apply(&mut p, k, &p0);
            Ok(scaled_elasticities(&p, &p0, &y0_iso, &iso)?.into_iter().map(|row| row[j]).collect())
        };
        ends.push((end(0)?, end(axis.count() - 1)?));
    }
    Ok(RESPONSES
        .iter()
        .enumerate()
        .map(|(i, r)| {
            OAT_PARAMS
                .iter()
                .enumerate()
                .map(|(j, q)| Cell {
                    slope: fits.model(Source::Table5_1.analysis(), vehicle, *r, Some(*q)).and_then(|m| m.slope),
                    printed: printed[i][j],
                    iso: at_nominal[i][j],
                    ends: (ends[j].0[i], ends[j].1[i]),
                })
                .collect()
        })
        .collect())
}

/// Why β1 and the local elasticity of a cell disagree, if they do.
fn disagreement(c: &Cell) -> Option<String> {
    let slope = c.slope?;
    let local = c.printed.or(c.iso)?;
    let larger = slope.abs().max(local.abs());
    if larger < NO_EFFECT || (slope - local).abs() <= DISAGREE * larger {
        return None;
    }
    let (lo, hi) = (c.ends.0?, c.ends.1?);
    let (min, max) = (lo.min(hi).min(local), lo.max(hi).max(local));
    Some(if (min..=max).contains(&slope) {
        format!(
            "curvature: the local slope runs from {} to {} across the range, and β1 (a weighted mean of it) lies inside",
            num(Some(lo)),
            num(Some(hi))
        )
    } else {
        format!(
            "β1 lies outside the local slopes over the range ({} to {}): the fitted responses are not smooth over the range (a sample index, a steady value through zero, a wheel lift or the stability edge)",
            num(Some(min)),
            num(Some(max))
        )
    })
}

/// elasticities.md.
pub(crate) fn elasticities_md(src: &Sources, root: &Path, vehicle: &str) -> Result<String> {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Table 5.1's slopes and the local elasticities, {vehicle} car\n\n\
         Table 5.1's β1 is the slope of 100·y/y0 over the % variation of one parameter, fitted over its whole range \
         (b ±15 %, the others ±50 %). Its local counterpart is the elasticity ∂y/∂p·p0/y0 at the nominal point, computed \
         exactly by dual numbers through the same simulation (`derivatives`). **printed**: the printed definitions, whose \
         times (y3–y6) are a sample index × h, a step function of the parameters, so they get none (–); **ISO 7401**: \
         the same model with `metrics: iso7401`, whose crossings and peaks are interpolated, so every response has one. \
         **range ends**: the ISO elasticity at the lowest and highest level, on the nominal point's scale: the least-squares \
         slope is a weighted mean of the local slope over the range, so it lies between them where the response is smooth.\n"
    );
    for (label, study, fits) in [
        ("printed code (formulation: thesis)", studies::THESIS_OAT, &src.thesis_oat),
        ("corrected physics (formulation: corrected)", studies::CORRECTED_OAT, &src.corrected_oat),
    ] {
        let table = cells(root, study, fits, vehicle)?;
        let _ = writeln!(
            s,
            "## The {label}, study `{study}`\n\n| response | parameter | β1 (Table 5.1) | elasticity, printed | elasticity, ISO 7401 | ISO at range ends |\n|---|---|---:|---:|---:|---:|"
        );
        let mut notes = Vec::new();
        for (r, row) in RESPONSES.iter().zip(&table) {
            for (q, c) in OAT_PARAMS.iter().zip(row) {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {} to {} |",
                    symbol(*r),
                    q.label(),
                    num(c.slope),
                    num(c.printed),
                    num(c.iso),
                    num(c.ends.0),
                    num(c.ends.1)
                );
                if let Some(why) = disagreement(c) {
                    notes.push(disagreement_line(*r, *q, c, &why));
                }
            }
        }
        let _ = writeln!(
            s,
            "\nWhere β1 and the local elasticity (printed, or ISO 7401 where the printed one is none) differ by more than {:.0} % of the larger ({} of {} cells):\n",
            DISAGREE * 100.0,
            notes.len(),
            RESPONSES.len() * OAT_PARAMS.len()
        );
        for n in &notes {
            let _ = writeln!(s, "- {n}");
        }
        s.push('\n');
    }
    Ok(s)
}

fn disagreement_line(r: Response, q: Param, c: &Cell, why: &str) -> String {
    format!("{} on {}: β1 {}, local {}; {why}", symbol(r), q.label(), num(c.slope), num(c.printed.or(c.iso)))
}

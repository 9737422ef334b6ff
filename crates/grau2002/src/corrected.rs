//! corrected.md: the dissertation's tables redone with the corrected physics (eq. 4.1 as written)
//! beside the printed code, and §6.3's conclusions re-checked with numbers.

use crate::grau2002::{Sources, OAT_PARAMS, RESPONSES};
use crate::response_label;
use latdyn_analysis::fitted::Fits;
use latdyn_model::Named;
use latdyn_model::Param;
use latdyn_report::tables::{sig, term_label};
use std::fmt::Write;

fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 4))
}

fn slope(f: &Fits, vehicle: &str, response: &str, p: Param) -> Option<f64> {
    f.model("table-5.1", vehicle, response, Some(p.name())).and_then(|m| m.slope)
}

fn r2(f: &Fits, analysis: &str, vehicle: &str, response: &str, p: Option<Param>) -> Option<f64> {
    f.model(analysis, vehicle, response, p.map(|p| p.name())).and_then(|m| m.r_squared)
}

fn y(response: &str) -> &'static str {
    response_label(response).1.unwrap_or("y")
}

/// The parameter with the largest |slope| for a response (Table 5.1's comparison of influence).
fn most_influential(f: &Fits, vehicle: &str, response: &str) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| slope(f, vehicle, response, *p).map(|s| (*p, s.abs())))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The §6.3 checks for one formulation's fits: (statement, result, holds).
fn conclusions(oat: &Fits, factorial: &Fits, vehicle: &str) -> Vec<(String, String, bool)> {
    let mut out = Vec::new();
    let b_first: Vec<&str> = RESPONSES
        .iter()
        .copied()
        .filter(|r| most_influential(oat, vehicle, r).is_some_and(|(p, _)| p == Param::CgToRearAxleM))
        .collect();
    let overshoots = ["peak_to_steady_vy", "peak_to_steady_yaw_rate"];
    let others: Vec<&str> = RESPONSES.iter().copied().filter(|r| !overshoots.contains(r)).collect();
    let b_first_others = others.iter().filter(|r| b_first.contains(r)).count();
    out.push((
        "b is by far the most influential parameter (largest absolute β1 of Table 5.1) for every response but the overshoots"
            .into(),
        format!(
            "b has the largest absolute slope for {}/{} of the other responses and {}/2 overshoots ({})",
            b_first_others,
            others.len(),
            overshoots.iter().filter(|r| b_first.contains(r)).count(),
            b_first.iter().map(|r| y(r)).collect::<Vec<_>>().join(", ")
        ),
        b_first_others == others.len(),
    ));
    let semi: Vec<(f64, f64)> = RESPONSES
        .iter()
        .filter_map(|r| {
            Some((
                r2(oat, "table-5.1", vehicle, r, Some(Param::CgToRearAxleM))?,
                r2(oat, "b-linear", vehicle, r, Some(Param::CgToRearAxleM))?,
            ))
        })
        .collect();
    let high = semi.iter().filter(|(s, _)| *s >= 0.79).count();
    let better = semi.iter().filter(|(s, l)| s > l).count();
    out.push((
        "b's influence is exponential: the semi-log fit has r² from 0.79 to 0.98 for six of eight responses".into(),
        format!(
            "semi-log r² ≥ 0.79 for {high}/{}; the semi-log fit beats a straight line for {better}/{}",
            semi.len(),
            semi.len()
        ),
        high >= 6 && better >= 6,
    ));
    let lin: Vec<f64> = RESPONSES
        .iter()
        .flat_map(|r| OAT_PARAMS[1..].iter().filter_map(move |p| oat.model("table-5.1", vehicle, r, Some(p.name()))))
        .filter(|m| !m.notes.contains("constant"))
        .filter_map(|m| m.r_squared)
        .collect();
    let (a, b) = (lin.iter().filter(|r| **r >= 0.65).count(), lin.iter().filter(|r| **r >= 0.8).count());
    out.push((
        "the other parameters act nearly linearly: most r² above 0.65, many above 0.80".into(),
        format!("{a}/{} non-constant linear fits have r² ≥ 0.65, {b}/{} ≥ 0.80", lin.len(), lin.len()),
        2 * a > lin.len(),
    ));
    let explained = ["steady_vy_mps", "steady_yaw_rate_radps", "peak_to_steady_yaw_rate"];
    let r2s: Vec<(&str, Option<f64>)> =
        RESPONSES.iter().map(|r| (*r, r2(factorial, "table-5.2", "medium", r, None))).collect();
    let lowest_explained =
        r2s.iter().filter(|(r, _)| explained.contains(r)).filter_map(|(_, v)| *v).fold(f64::INFINITY, f64::min);
    let highest_other =
        r2s.iter().filter(|(r, _)| !explained.contains(r)).filter_map(|(_, v)| *v).fold(f64::NEG_INFINITY, f64::max);
    out.push((
        "the multiple regression (Table 5.2) explains steady Vy, steady Ω and Ω overshoot (R² close to 1), not the other five".into(),
        format!(
            "R²: {}; the three explained responses' lowest R² {} against the others' highest {}",
            r2s.iter().map(|(r, v)| format!("{} {}", y(r), num(*v))).collect::<Vec<_>>().join(", "),
            sig(lowest_explained, 3),
            sig(highest_other, 3)
        ),
        lowest_explained > highest_other,
    ));
    out
}

/// corrected.md.
pub fn corrected_md(src: &Sources, vehicle: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# The corrected physics beside the printed code\n\n\
         **thesis**: `formulation: thesis` (the listing as printed, which reproduces the published \
         tables: see comparison.md). **corrected**: `formulation: corrected`, eq. 4.1 as written, \
         m(V̇y + VxΩ) = ΣFy with the loads of eqs. 4.3–4.6 (studies `corrected-oat`, `corrected-factorial`). \
         Same grids, same response definitions, same fits. Table 5.1 and eqs. 5.1–5.8 for the {vehicle} car.\n"
    );
    let _ = writeln!(
        s,
        "## §6.3 re-checked\n\n| conclusion (§6.3) | printed | holds | corrected | holds |\n|---|---|---|---|---|"
    );
    let p = conclusions(&src.thesis_oat, &src.thesis_factorial, vehicle);
    let c = conclusions(&src.corrected_oat, &src.corrected_factorial, vehicle);
    for ((stmt, pr, ph), (_, cr, ch)) in p.iter().zip(&c) {
        let yes = |b: &bool| if *b { "yes" } else { "**no**" };
        let _ = writeln!(s, "| {stmt} | {pr} | {} | {cr} | {} |", yes(ph), yes(ch));
    }
    let _ = writeln!(s, "\n## Table 5.1: slope β1 and r², {vehicle} car\n\n| response | parameter | printed β1 | printed r² | corrected β1 | corrected r² |\n|---|---|---:|---:|---:|---:|");
    for r in RESPONSES {
        for p in OAT_PARAMS {
            let get = |f: &Fits| (slope(f, vehicle, r, p), r2(f, "table-5.1", vehicle, r, Some(p)));
            let (ps, pr) = get(&src.thesis_oat);
            let (cs, cr) = get(&src.corrected_oat);
            let _ = writeln!(s, "| {} | {} | {} | {} | {} | {} |", y(r), p.label(), num(ps), num(pr), num(cs), num(cr));
        }
    }
    let _ = writeln!(s, "\n## Eqs. 5.1–5.8: y = A·e^(k·b), {vehicle} car\n\n| response | printed A | printed k | corrected A | corrected k |\n|---|---:|---:|---:|---:|");
    for r in RESPONSES {
        let get = |f: &Fits| {
            f.model("table-5.1", vehicle, r, Some(Param::CgToRearAxleM.name()))
                .map_or((None, None), |m| (m.semi_log_a, m.semi_log_k))
        };
        let (pa, pk) = get(&src.thesis_oat);
        let (ca, ck) = get(&src.corrected_oat);
        let _ = writeln!(s, "| {} | {} | {} | {} | {} |", y(r), num(pa), num(pk), num(ca), num(ck));
    }
    for table in crate::published::Source::MULTIPLE_REGRESSIONS {
        let analysis = table.analysis();
        let _ = writeln!(s, "\n## {table}: F and R², medium car\n\n| response | printed F | printed R² | corrected F | corrected R² |\n|---|---:|---:|---:|---:|");
        for r in RESPONSES {
            let get =
                |f: &Fits| f.model(analysis, "medium", r, None).map_or((None, None), |m| (m.f_statistic, m.r_squared));
            let (pf, pr) = get(&src.thesis_factorial);
            let (cf, cr) = get(&src.corrected_factorial);
            if pf.is_some() || cf.is_some() {
                let _ = writeln!(s, "| {} | {} | {} | {} | {} |", y(r), num(pf), num(pr), num(cf), num(cr));
            }
        }
    }
    let _ = writeln!(
        s,
        "\n## Table 5.2 coefficients, medium car\n\n| response | term | printed | corrected |\n|---|---|---:|---:|"
    );
    for r in RESPONSES {
        let (Some(pm), Some(cm)) = (
            src.thesis_factorial.model("table-5.2", "medium", r, None),
            src.corrected_factorial.model("table-5.2", "medium", r, None),
        ) else {
            continue;
        };
        for t in src.thesis_factorial.terms.iter().filter(|t| t.model_id == pm.model_id) {
            let c = src.corrected_factorial.term(cm, &t.term).and_then(|t| t.estimate);
            let label = if t.term == "intercept" { "intercept".to_string() } else { term_label(&t.term) };
            let _ = writeln!(s, "| {} | {label} | {} | {} |", y(r), num(t.estimate), num(c));
        }
    }
    s
}

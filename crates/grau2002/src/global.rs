//! sensitivity.md: Sobol' indices of the eight responses over the dissertation's ranges, beside
//! Table 5.1's one-at-a-time ranking and Table 5.2's R², for the printed and the corrected physics:
//! which of §6.3's statements about the most influential parameters hold globally, and how much
//! of each response's variance is interaction (ST − S1).

use crate::grau2002::{Sources, OAT_PARAMS, RESPONSES};
use crate::response_label;
use latdyn_analysis::fitted::{Fits, IndexEntry};
use latdyn_model::Named;
use latdyn_model::Param;
use latdyn_report::tables::sig;
use std::fmt::Write;

/// The Sobol' block of the grau2002 sobol studies.
pub const SOBOL_ANALYSIS: &str = "sobol";
fn index<'a>(rows: &'a [IndexEntry], response: &str, which: &str, p: Param) -> Option<&'a IndexEntry> {
    rows.iter().find(|r| {
        r.analysis == SOBOL_ANALYSIS
            && r.vehicle == "medium"
            && r.response == response
            && r.index == which
            && r.factor == p.name()
    })
}

/// Whether some base samples were left out of a response's indices.
fn dropped(rows: &[IndexEntry], response: &str) -> bool {
    rows.iter().any(|e| e.analysis == SOBOL_ANALYSIS && e.response == response && !e.notes.is_empty())
}

fn value(rows: &[IndexEntry], response: &str, which: &str, p: Param) -> Option<f64> {
    index(rows, response, which, p).and_then(|r| r.estimate)
}

/// The parameter with the largest total index of a response, and that index.
fn largest_total(rows: &[IndexEntry], response: &str) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| value(rows, response, "ST", *p).map(|v| (*p, v)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The parameter with the largest |β1| of Table 5.1 for a response.
fn largest_slope(oat: &Fits, response: &str) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| {
            let m = oat.model("table-5.1", "medium", response, Some(p.name()))?;
            Some((*p, m.slope?.abs()))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 3))
}

fn y(response: &str) -> &'static str {
    response_label(response).1.unwrap_or("y")
}

/// The section of one formulation.
fn section(s: &mut String, label: &str, study: &str, rows: &[IndexEntry], oat: &Fits, factorial: &Fits) {
    let _ = writeln!(
        s,
        "## {label} (study `{study}`)\n\n| response | Table 5.1: largest \\|β1\\| | Sobol': largest ST | same | Σ S1 | Table 5.2 R² | 1 − Σ S1 |\n|---|---|---|---|---:|---:|---:|"
    );
    for r in RESPONSES {
        let slope = largest_slope(oat, r);
        let total = largest_total(rows, r);
        let s1: Option<f64> = OAT_PARAMS.iter().map(|p| value(rows, r, "S1", *p)).sum();
        let inter = s1.map(|v| 1.0 - v);
        let r2 = factorial.model("table-5.2", "medium", r, None).and_then(|m| m.r_squared);
        let same = match (slope, total) {
            (Some(a), Some(b)) if a.0 == b.0 => "yes",
            (Some(_), Some(_)) => "**no**",
            _ => "–",
        };
        let partial = if dropped(rows, r) { " ‡" } else { "" };
        let _ = writeln!(
            s,
            "| {} `{r}`{partial} | {} | {} | {same} | {} | {} | {} |",
            y(r),
            slope.map_or("–".into(), |(p, _)| p.label().to_string()),
            total.map_or("–".into(), |(p, v)| {
                let mark = index(rows, r, "ST", p).and_then(|e| e.interval_contains_zero) == Some(true);
                format!("{} ({}{})", p.label(), sig(v, 3), if mark { "†" } else { "" })
            }),
            num(s1),
            num(r2),
            num(inter)
        );
    }
    let _ = writeln!(s, "\nTotal (first-order) indices per factor; † marks an interval that contains 0:\n");
    let head: Vec<&str> = OAT_PARAMS.iter().map(|p| p.label()).collect();
    let _ = writeln!(s, "| response | {} |\n|---|{}", head.join(" | "), "---|".repeat(OAT_PARAMS.len()));
    for r in RESPONSES {
        let cells: Vec<String> = OAT_PARAMS
            .iter()
            .map(|p| {
                let mark = |e: Option<&IndexEntry>| {
                    if e.and_then(|e| e.interval_contains_zero) == Some(true) {
                        "†"
                    } else {
                        ""
                    }
                };
                let (st, s1) = (index(rows, r, "ST", *p), index(rows, r, "S1", *p));
                format!(
                    "{}{} ({}{})",
                    num(st.and_then(|e| e.estimate)),
                    mark(st),
                    num(s1.and_then(|e| e.estimate)),
                    mark(s1)
                )
            })
            .collect();
        let _ = writeln!(s, "| {} | {} |", y(r), cells.join(" | "));
    }
    let mut notes: Vec<String> = RESPONSES
        .iter()
        .filter_map(|r| {
            let e = rows.iter().find(|e| e.response == *r && e.analysis == SOBOL_ANALYSIS && !e.notes.is_empty())?;
            Some(format!("- ‡ {} `{r}`: {}", y(r), e.notes))
        })
        .collect();
    let heavy: Vec<String> = RESPONSES
        .iter()
        .filter(|r| OAT_PARAMS.iter().any(|p| value(rows, r, "ST", *p).is_some_and(|v| v > 1.0)))
        .map(|r| format!("{} `{r}`", y(r)))
        .collect();
    if !heavy.is_empty() {
        notes.push(format!(
            "- A total index above 1 ({}) cannot be a variance share: the response is heavy-tailed over this range \
             (a few runs reach values far from all the others, such as a peak-to-steady ratio whose steady value passes near zero), so the estimators' sampling error is large; read \
             the interval, not the point",
            heavy.join(", ")
        ));
    }
    if !notes.is_empty() {
        let _ = writeln!(s, "\n{}", notes.join("\n"));
    }
    let b_first = RESPONSES
        .iter()
        .filter(|r| !r.starts_with("peak_to_steady"))
        .filter(|r| largest_total(rows, r).is_some_and(|(p, _)| p == Param::CgToRearAxleM))
        .count();
    let estimated = RESPONSES
        .iter()
        .filter(|r| !r.starts_with("peak_to_steady"))
        .filter(|r| largest_total(rows, r).is_some())
        .count();
    let _ = writeln!(
        s,
        "\n§6.3, \"b is by far the most influential parameter for every response but the overshoots\": b has the largest total \
         index for {b_first} of the {estimated} other responses estimated here (‡: some base samples left out, see the notes).\n"
    );
}

/// sensitivity.md.
pub fn sensitivity_md(src: &Sources) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Global sensitivity beside Tables 5.1 and 5.2\n\n\
         Sobol' indices of the medium car's responses over the dissertation's ranges — b ±15 %, m, Iz, S.F. and krs ±50 %, \
         uniform and independent — from Saltelli designs on scrambled Sobol' points (studies `{}` and `{}`; the estimators \
         are SALib 1.6's, and equal SALib's on the same runs). S1 is the share of a response's variance a factor explains \
         alone, ST the share it takes part in with interactions. Table 5.1 ranks by the one-at-a-time slope |β1| around \
         nominal; Table 5.2's R² is that of a linear model in m, Iz, S.F. and krs on the 7^4 grid with b nominal, so it is \
         bounded by the first-order share of those four, not directly Σ S1 of all five. 1 − Σ S1 is the share of the \
         variance carried by interactions, which neither a one-at-a-time slope nor a linear fit can show (ST − S1 is \
         a factor's part in them; summed over factors it counts each interaction once per factor in it).\n",
        crate::grau2002::studies::THESIS_SOBOL,
        crate::grau2002::studies::CORRECTED_SOBOL
    );
    section(
        &mut s,
        "The listing as printed (thesis)",
        crate::grau2002::studies::THESIS_SOBOL,
        &src.thesis_sobol,
        &src.thesis_oat,
        &src.thesis_factorial,
    );
    section(
        &mut s,
        "The corrected physics",
        crate::grau2002::studies::CORRECTED_SOBOL,
        &src.corrected_sobol,
        &src.corrected_oat,
        &src.corrected_factorial,
    );
    s
}

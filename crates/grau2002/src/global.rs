//! sensitivity.md: Sobol' indices of the eight responses over the dissertation's ranges, beside
//! Table 5.1's one-at-a-time ranking and Table 5.2's R², for the printed and the corrected physics:
//! which of §6.3's statements about the most influential parameters hold globally, and how much
//! of each response's variance is interaction (ST − S1).

use crate::sources::Sources;
use crate::vocabulary::{
    analyses::SOBOL, and_list, count_word, studies, symbol, thousands, Source, FACTORIAL_TERMS, OAT_PARAMS, OVERSHOOTS,
    RESPONSES,
};
use latdyn_analysis::{Fits, IndexEntry};
use latdyn_model::{Param, Response};
use latdyn_report::{index_text, no_measurable_effect, sig};
use std::fmt::Write;

/// The dissertation's ranges the sobol studies sample, ± % of nominal, in Table 5.1's order.
const SPANS_PCT: [(Param, f64); 5] = [
    (Param::CgToRearAxleM, 15.0),
    (Param::MassKg, 50.0),
    (Param::YawInertiaKgm2, 50.0),
    (Param::StabilityFactor, 50.0),
    (Param::RearRollStiffnessCoeff, 50.0),
];

/// The version of SALib whose estimators latdyn's equal (the interoperability tests' SALib).
const SALIB_VERSION: &str = "1.6";

fn index<'a>(rows: &'a [IndexEntry], response: Response, which: &str, p: Param) -> Option<&'a IndexEntry> {
    rows.iter().find(|r| {
        r.analysis == SOBOL && r.vehicle == "medium" && r.response == response && r.index == which && r.factor == p
    })
}

/// Whether some base samples were left out of a response's indices.
fn dropped(rows: &[IndexEntry], response: Response) -> bool {
    rows.iter().any(|e| e.analysis == SOBOL && e.response == response && !e.notes.is_empty())
}

fn value(rows: &[IndexEntry], response: Response, which: &str, p: Param) -> Option<f64> {
    index(rows, response, which, p).and_then(|r| r.estimate)
}

/// The parameter with the largest total index of a response, and that index.
fn largest_total(rows: &[IndexEntry], response: Response) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| value(rows, response, "ST", *p).map(|v| (*p, v)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The parameter with the largest |β1| of Table 5.1 for a response.
fn largest_slope(oat: &Fits, response: Response) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| {
            let m = oat.model(Source::Table5_1.analysis(), "medium", response, Some(*p))?;
            Some((*p, m.slope?.abs()))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 3))
}

/// Whether an index (a share of the response's variance) shows no measurable effect.
fn negligible(e: &IndexEntry) -> bool {
    e.estimate.is_some_and(|v| no_measurable_effect(v, e.ci_low.zip(e.ci_high), 1.0))
}

/// An index to three significant digits with † where its interval contains 0; `0` alone where
/// it shows no measurable effect (the report crate's rule, as `sensitivity.md` of a study).
fn index_cell(e: Option<&IndexEntry>) -> String {
    let Some((e, v)) = e.and_then(|e| Some((e, e.estimate?))) else { return "–".to_string() };
    if negligible(e) {
        return "0".to_string();
    }
    let mark = if e.interval_contains_zero == Some(true) { "†" } else { "" };
    format!("{}{mark}", index_text(v, e.ci_low.zip(e.ci_high), 1.0, 3))
}

/// The ranges as prose gives them, equal spans together: `b ±15 %, m, Iz, S.F. and krs ±50 %`.
fn spans_text(spans: &[(Param, f64)]) -> String {
    let mut groups: Vec<(Vec<&str>, f64)> = Vec::new();
    for (p, span) in spans {
        match groups.last_mut() {
            Some((labels, s)) if *s == *span => labels.push(p.label()),
            _ => groups.push((vec![p.label()], *span)),
        }
    }
    groups.iter().map(|(labels, span)| format!("{} ±{span} %", and_list(labels))).collect::<Vec<_>>().join(", ")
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
        let r2 = factorial.model(Source::Table5_2.analysis(), "medium", r, None).and_then(|m| m.r_squared);
        let same = match (slope, total) {
            (Some(a), Some(b)) if a.0 == b.0 => "yes",
            (Some(_), Some(_)) => "**no**",
            _ => "–",
        };
        let partial = if dropped(rows, r) { " ‡" } else { "" };
        let _ = writeln!(
            s,
            "| {} `{r}`{partial} | {} | {} | {same} | {} | {} | {} |",
            symbol(r),
            slope.map_or("–".into(), |(p, _)| p.label().to_string()),
            total.map_or("–".into(), |(p, _)| format!("{} ({})", p.label(), index_cell(index(rows, r, "ST", p)))),
            num(s1),
            num(r2),
            num(inter)
        );
    }
    let _ = writeln!(
        s,
        "\nTotal (first-order) indices per factor; † marks an interval that contains 0, and 0 an index with no measurable \
         effect (it and its interval within ±{} of the response's variance):\n",
        sig(latdyn_report::INDEX_RESOLUTION, 1)
    );
    let head: Vec<&str> = OAT_PARAMS.iter().map(|p| p.label()).collect();
    let _ = writeln!(s, "| response | {} |\n|---|{}", head.join(" | "), "---|".repeat(OAT_PARAMS.len()));
    for r in RESPONSES {
        let cells: Vec<String> = OAT_PARAMS
            .iter()
            .map(|p| {
                let (st, s1) = (index(rows, r, "ST", *p), index(rows, r, "S1", *p));
                format!("{} ({})", index_cell(st), index_cell(s1))
            })
            .collect();
        let _ = writeln!(s, "| {} | {} |", symbol(r), cells.join(" | "));
    }
    let mut notes: Vec<String> = RESPONSES
        .iter()
        .filter_map(|r| {
            let e = rows.iter().find(|e| e.response == *r && e.analysis == SOBOL && !e.notes.is_empty())?;
            Some(format!("- ‡ {} `{r}`: {}", symbol(*r), e.notes))
        })
        .collect();
    let heavy: Vec<String> = RESPONSES
        .iter()
        .filter(|r| OAT_PARAMS.iter().any(|p| value(rows, **r, "ST", *p).is_some_and(|v| v > 1.0)))
        .map(|r| format!("{} `{r}`", symbol(*r)))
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
    let others = || RESPONSES.into_iter().filter(|r| !OVERSHOOTS.contains(r));
    let b_first = others().filter(|r| largest_total(rows, *r).is_some_and(|(p, _)| p == Param::CgToRearAxleM)).count();
    let estimated = others().filter(|r| largest_total(rows, *r).is_some()).count();
    let _ = writeln!(
        s,
        "\n§6.3, \"b is by far the most influential parameter for every response but the overshoots\": b has the largest total \
         index for {b_first} of the {estimated} other responses estimated here (‡: some base samples left out, see the notes).\n"
    );
}

/// A factorial grid by its levels per factor: `7^4`, or `7 × 5` when they differ.
fn grid_text(levels: &[usize]) -> String {
    match levels {
        [first, rest @ ..] if rest.iter().all(|n| n == first) => format!("{first}^{}", levels.len()),
        _ => levels.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" × "),
    }
}

/// sensitivity.md.
pub(crate) fn sensitivity_md(src: &Sources) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Global sensitivity beside Tables 5.1 and 5.2\n\n\
         Sobol' indices of the medium car's responses over the dissertation's ranges — {}, \
         uniform and independent — from Saltelli designs on scrambled Sobol' points (studies `{}` and `{}`; the estimators \
         are SALib {SALIB_VERSION}'s, and equal SALib's on the same runs). S1 is the share of a response's variance a factor explains \
         alone, ST the share it takes part in with interactions. Table 5.1 ranks by the one-at-a-time slope |β1| around \
         nominal; Table 5.2's R² is that of a linear model in {} on the {} grid with b nominal, so it is \
         bounded by the first-order share of those {}, not directly Σ S1 of all {}. 1 − Σ S1 is the share of the \
         variance carried by interactions, which neither a one-at-a-time slope nor a linear fit can show (ST − S1 is \
         a factor's part in them; summed over factors it counts each interaction once per factor in it).\n",
        spans_text(&SPANS_PCT),
        studies::THESIS_SOBOL,
        studies::CORRECTED_SOBOL,
        and_list(&FACTORIAL_TERMS.map(Param::label)),
        grid_text(&src.factorial_levels()),
        count_word(FACTORIAL_TERMS.len()),
        count_word(OAT_PARAMS.len()),
    );
    section(
        &mut s,
        "The listing as printed (thesis)",
        studies::THESIS_SOBOL,
        &src.thesis_sobol,
        &src.thesis_oat,
        &src.thesis_factorial,
    );
    section(
        &mut s,
        "The corrected physics",
        studies::CORRECTED_SOBOL,
        &src.corrected_sobol,
        &src.corrected_oat,
        &src.corrected_factorial,
    );
    if let Some((study, positive, all)) =
        src.corrected_positive_vy.iter().find(|(name, ..)| *name == studies::CORRECTED_SOBOL)
    {
        let _ = writeln!(
            s,
            "Steady Vy is positive in {} of {} runs of `{study}`: their Vy rise time, peak time and overshoot are \
             measured along the steady value's sign, as the mirrored run's (corrected.md, \"Response data along the \
             steady value's sign\"); earlier versions took them as if Vy_ss < 0.\n",
            thousands(*positive),
            thousands(*all)
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_core::Named;

    #[test]
    fn ranges_and_grids_as_prose_gives_them() {
        assert_eq!(spans_text(&SPANS_PCT), "b ±15 %, m, Iz, S.F. and krs ±50 %");
        assert_eq!(grid_text(&[7, 7, 7, 7]), "7^4");
        assert_eq!(grid_text(&[7, 5]), "7 × 5");
    }

    /// The prose's ranges are those the sobol studies sample, and its SALib the one the
    /// interoperability tests compare with.
    #[test]
    fn the_ranges_and_the_salib_version_are_the_studies_and_the_tests() {
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        for study in [studies::THESIS_SOBOL, studies::CORRECTED_SOBOL] {
            let spec = latdyn_study::load(&repo.join(format!("studies/grau2002/{study}.yaml"))).unwrap();
            let params = SPANS_PCT.map(|(p, _)| p);
            let region = latdyn_analysis::design_region(&spec, "medium", &params);
            let nominal = &spec.vehicles[0].nominal;
            for ((p, lo, hi), (_, span)) in region.iter().zip(SPANS_PCT) {
                let (lo, hi) = (100.0 * (lo / nominal.get(*p) - 1.0), 100.0 * (hi / nominal.get(*p) - 1.0));
                assert!((lo + span).abs() < 0.1 && (hi - span).abs() < 0.1, "{study} {}: {lo} to {hi} %", p.name());
            }
        }
        let requirements = std::fs::read_to_string(repo.join("tests/support/requirements.txt")).unwrap();
        assert!(requirements.lines().any(|l| l.starts_with(&format!("salib=={SALIB_VERSION}."))), "{requirements}");
    }
}

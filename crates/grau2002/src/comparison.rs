//! comparison.md and .csv: every published cell beside its two reproductions, the difference in
//! %, its explanation, and the findings, every number of which is taken from the cells, the runs
//! or the published tables.

use crate::consistency as cons;
use crate::published::Published;
use crate::sources::{Sources, Table53Runs};
use crate::vocabulary::{
    count_word_capitalized, diff_pct, num, pct, studies, symbol, within, Cell, Item, Source, MISSING_ZERO,
    NOT_REPRODUCIBLE, RULED_OUT_BELOW, SCATTER_DRAWS, SENTINEL, SUSPECTED_MISPRINT, THRESHOLD_PCT,
    UNEXPLAINED_TIME_RESPONSES, VARIANTS,
};
use latdyn_analysis::Fits;
use latdyn_model::THESIS_WINDOW_S;
use latdyn_model::{Param, Response};
use latdyn_report::{sig, term_label};
use std::fmt::Write;

/// A vehicle's Table 5.1 score: cells within [`THRESHOLD_PCT`], non-zero cells, median |Δ| in %.
pub(crate) type Score = (String, usize, usize, f64);

/// The vehicle Table 5.1 refers to: the one whose slopes (listing as printed) match most cells.
pub(crate) fn table_5_1_vehicle(published: &Published, oat: &Fits) -> (String, Vec<Score>) {
    let mut scores = Vec::new();
    for v in ["small", "medium", "suv"] {
        let diffs: Vec<f64> = published
            .table_5_1
            .iter()
            .filter(|r| r.slope != 0.0)
            .filter_map(|r| diff_pct(r.slope, cons::table_5_1(oat, v, r.response, r.parameter, false)))
            .map(f64::abs)
            .collect();
        let mut sorted = diffs.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN);
        scores.push((v.to_string(), diffs.iter().filter(|d| **d <= THRESHOLD_PCT).count(), diffs.len(), median));
    }
    let best = scores.iter().max_by_key(|s| s.1).map(|s| s.0.clone()).unwrap_or_else(|| "medium".into());
    (best, scores)
}

/// Every published cell with both reproductions (Table 5.1 for `vehicle`), not yet explained.
pub(crate) fn cells(published: &Published, src: &Sources, vehicle: &str) -> Vec<Cell> {
    let mut out = Vec::new();
    // a cell whose reproductions `read` takes from the flipped and the printed fits
    let cell = |(source, page, response): (Source, u32, Response),
                item: Item,
                published: f64,
                [flipped, thesis]: [&Fits; 2],
                read: &dyn Fn(&Fits) -> Option<f64>| Cell {
        source,
        page,
        response,
        item,
        published,
        flipped: read(flipped),
        thesis: read(thesis),
        explanation: String::new(),
    };
    let oat = [&src.flipped_oat, &src.thesis_oat];
    let factorial = [&src.flipped_factorial, &src.thesis_factorial];
    for row in &published.table_5_1 {
        let key = (row.source, row.page, row.response);
        for (r2, item, value) in
            [(false, Item::Slope(row.parameter), row.slope), (true, Item::RSquared(row.parameter), row.r_squared)]
        {
            out.push(cell(key, item, value, oat, &|f| cons::table_5_1(f, vehicle, row.response, row.parameter, r2)));
        }
    }
    for row in &published.semi_log {
        let key = (row.source, row.page, row.response);
        let model = |f: &'_ Fits| {
            f.model(Source::Table5_1.analysis(), vehicle, row.response, Some(Param::CgToRearAxleM)).cloned()
        };
        out.push(cell(key, Item::A, row.a, oat, &|f| model(f)?.semi_log_a));
        out.push(cell(key, Item::K, row.k, oat, &|f| model(f)?.semi_log_k));
    }
    for table in Source::MULTIPLE_REGRESSIONS {
        let mut seen: Vec<Response> = Vec::new();
        for row in published.coefficients.iter().filter(|r| r.source == table) {
            let key = (row.source, row.page, row.response);
            let model = |f: &'_ Fits| f.model(table.analysis(), "medium", row.response, None).cloned();
            if !seen.contains(&row.response) {
                seen.push(row.response);
                out.push(cell(key, Item::F, row.f_statistic, factorial, &|f| model(f)?.f_statistic));
                out.push(cell(key, Item::R2, row.r_squared, factorial, &|f| model(f)?.r_squared));
            }
            let coefficient = |f: &Fits| f.term(&model(f)?, &row.term)?.estimate;
            out.push(cell(key, Item::Coefficient(row.term.clone()), row.coefficient, factorial, &coefficient));
        }
    }
    out
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The comparison as CSV, full precision.
pub(crate) fn comparison_csv(cells: &[Cell], vehicle: &str) -> String {
    let mut s = String::from("source,page,response,item,vehicle,published,thesis,thesis_diff_pct,b_rear_sign_flipped,b_rear_sign_flipped_diff_pct,explanation\n");
    let n = |x: Option<f64>| x.map_or_else(String::new, |v| v.to_string());
    for c in cells {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{}",
            c.source,
            c.page,
            c.response,
            csv_field(&c.item.to_string()),
            c.vehicle(vehicle),
            c.published,
            n(c.thesis),
            n(c.thesis_diff()),
            n(c.flipped),
            n(c.flipped_diff()),
            csv_field(&c.explanation)
        );
    }
    s
}

/// Cells of the section of `source`, and how many of them each reading reproduces.
fn counts(cells: &[Cell], source: Source) -> (usize, usize, usize) {
    let mine: Vec<&Cell> = cells.iter().filter(|c| c.source.same_section(source)).collect();
    let t = mine.iter().filter(|c| within(c.published, c.flipped)).count();
    let p = mine.iter().filter(|c| within(c.published, c.thesis)).count();
    (mine.len(), t, p)
}

/// The largest |Δ| (listing as printed) of F and R² of the steady responses and overshoots in
/// Tables 5.2 and 5.4: how closely the listing's parentheses reproduce those regressions.
pub(crate) fn steady_and_overshoot_fit_gap(cells: &[Cell]) -> f64 {
    let steady_and_overshoots =
        [Response::SteadyVy, Response::SteadyYawRate, Response::PeakToSteadyVy, Response::PeakToSteadyYawRate];
    cells
        .iter()
        .filter(|c| matches!(c.source, Source::Table5_2 | Source::Table5_4) && matches!(c.item, Item::F | Item::R2))
        .filter(|c| steady_and_overshoots.contains(&c.response))
        .filter_map(|c| c.thesis_diff())
        .fold(0.0, |worst, d| f64::max(worst, d.abs()))
}

/// The sign of a value, with a true minus sign.
fn sign(x: f64) -> &'static str {
    if x < 0.0 {
        "−"
    } else {
        "+"
    }
}

/// The suspected misprints the reproduction confirms: `Table 5.2's y4 krs sign (+, not −)`.
fn confirmed_misprints(cells: &[Cell]) -> String {
    let confirmed: Vec<String> = cells
        .iter()
        .filter(|c| c.explanation.starts_with(SUSPECTED_MISPRINT))
        .filter_map(|c| {
            let Item::Coefficient(term) = &c.item else { return None };
            let (thesis, published) = (c.thesis?, c.published);
            let what = if sign(thesis) != sign(published) {
                format!("sign ({}, not {})", sign(thesis), sign(published))
            } else {
                format!("value ({}, not {published})", num(Some(thesis)))
            };
            Some(format!("{}'s {} {} {what}", c.source, symbol(c.response), term_label(term)))
        })
        .collect();
    if confirmed.is_empty() {
        "none of them".into()
    } else {
        confirmed.join(", ")
    }
}

/// comparison.md.
pub(crate) fn comparison_md(
    cells: &[Cell],
    vehicle: &str,
    scores: &[Score],
    published: &Published,
    src: &Sources,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Grau (2002) reproduced: every published cell beside latdyn's\n");
    let _ = writeln!(
        s,
        "The printed Appendix B code, reproduced, beside one variant of it that differs in one line:\n\n\
         - **thesis**: `formulation: thesis`, the listing exactly as printed, B = 1 − (P(f1−f2) − Q(f3−f4)) with \
         its own outer parentheses (studies `{}`, `{}`);\n\
         - **flipped B**: `formulation: thesis_b_rear_sign_flipped`, the same line read without those parentheses, \
         B = 1 − P(f1−f2) − Q(f3−f4), the sign of B's rear term flipped (studies `{}`, `{}`).\n\n\
         Both keep the printed CN = C_ + A·Vx²Ω² + Vx·Ω·(B + 1). Δ is (reproduced − published)/|published|. Every \
         difference above {THRESHOLD_PCT} % in both columns is explained by an experiment in `studies/grau2002/` \
         (rerun with `latdyn run studies/grau2002`) or said to be unexplained.\n",
        studies::THESIS_OAT,
        studies::THESIS_FACTORIAL,
        studies::FLIPPED_OAT,
        studies::FLIPPED_FACTORIAL,
    );
    let _ = writeln!(s, "## Findings\n");
    let _ = writeln!(s, "| table | cells | within {THRESHOLD_PCT} %: thesis | within {THRESHOLD_PCT} %: flipped B |\n|---|---:|---:|---:|");
    for section in Source::SECTIONS {
        let (n, flipped, thesis) = counts(cells, section);
        let _ = writeln!(s, "| {} | {n} | {thesis} | {flipped} |", section.section_name());
    }
    let r2 = |resp: Response| {
        cells.iter().find(|c| c.source == Source::Table5_2 && c.response == resp && c.item == Item::R2)
    };
    let _ = writeln!(s);
    for (resp, name) in
        [(Response::SteadyYawRate, "steady yaw rate"), (Response::PeakToSteadyYawRate, "yaw-rate overshoot")]
    {
        if let Some(c) = r2(resp) {
            let _ = writeln!(
                s,
                "- Table 5.2 R² of {name}: published {}, thesis {} ({}), flipped B {} ({}).",
                c.published,
                num(c.thesis),
                pct(c.thesis_diff()),
                num(c.flipped),
                pct(c.flipped_diff())
            );
        }
    }
    let _ = writeln!(
        s,
        "- **The listing's own parentheses reproduce the published regressions.** With them, Tables 5.2 and 5.4's F \
         and R² of the steady responses and overshoots agree to about {:.0} %, and so do most coefficients; Table 5.1's \
         S.F. and krs slopes take the published signs and sizes. Flipping the sign of B's rear term flips the sign of every \
         S.F. effect.\n\
         - **Table 5.1 is the {vehicle} car** (slopes within {THRESHOLD_PCT} %, listing's parentheses, of the {} non-zero cells):",
        steady_and_overshoot_fit_gap(cells),
        scores.first().map_or(0, |x| x.2)
    );
    for (v, k, n, med) in scores {
        let _ =
            writeln!(s, "  {v} {k}/{n} (median |Δ| {:.1} %){}", med, if v == vehicle { " ← used below" } else { "" });
    }
    let t53 = Table53Runs::new(published, src);
    let lifts = if src.factorial_lifts == 0 {
        format!(
            "No run of the {} or {} lifts a wheel, so discarding lift runs changes nothing.",
            studies::THESIS_FACTORIAL,
            studies::FLIPPED_FACTORIAL
        )
    } else {
        format!(
            "{} runs of the {} and {} lift a wheel (their `status` column says which).",
            src.factorial_lifts,
            studies::THESIS_FACTORIAL,
            studies::FLIPPED_FACTORIAL
        )
    };
    let time_responses: Vec<&str> = UNEXPLAINED_TIME_RESPONSES.iter().map(|r| symbol(*r)).collect();
    let _ = writeln!(
        s,
        "- **S.F. varied through the track or the CG height.** The model depends on h and the track c only through \
         h/c = 1/(2·S.F.), so the question is only which *grid* of S.F. values was run: S.F.·(1 + v) (track varied) \
         or S.F./(1 + v) (height varied, track held). Under the listing's parentheses the track grid carries the \
         published signs; the height grid ({}) flips them. With B's rear sign flipped it \
         is the reverse ({}), but then the sizes do not match.\n\
         - **Table 5.3 was fitted on {} runs, not {}:** its F and R² are consistent only with n = {} (the {} \
         m–Iz grid at nominal S.F. and krs), and that sub-grid reproduces it (`at_nominal: [sf, krs]`).\n\
         - **Sentinels and discarded runs.** {lifts} Some runs have no rise or peak time inside the {THESIS_WINDOW_S} s \
         window; keeping the code's sentinel {SENTINEL} for them, or {MISSING_ZERO}, makes the time-response fits far \
         worse than published, and leaving them out (latdyn's default) far better: the published time-response \
         regressions ({}) stay unexplained.\n\
         - **Suspected misprints** in the dissertation are listed in `data/published/grau2002/suspected_errata.csv`; \
         the reproduction confirms {}.\n",
        studies::SF_HEIGHT_OAT,
        studies::SF_HEIGHT_FLIPPED_OAT,
        t53.fitted,
        t53.all,
        t53.implied,
        t53.grid,
        time_responses.join(", "),
        confirmed_misprints(cells),
    );
    let beyond: Vec<String> = cells
        .iter()
        .filter(|c| c.explanation.starts_with(NOT_REPRODUCIBLE))
        .map(|c| format!("{} {}", symbol(c.response), c.item))
        .collect();
    let _ = writeln!(
        s,
        "- **Beyond both readings.** {} numerical variants of the listing (`exp-variant-*`: {}) give each \
         Table 5.1 cell a range. A published r² below the listing's is tested for numerical scatter: the scatter σ \
         per run it needs is added to {SCATTER_DRAWS} seeded copies of the {}, and when Table 5.2's R² would \
         then land as close to its published value as the listing's own R² does with a chance below {} %, scatter \
         is ruled out. A slope is tied to Table 5.2's coefficient of the same parameter by the ratio the variants \
         give. Not reproducible from the listing by these tests: {}.\n",
        count_word_capitalized(VARIANTS.len()),
        VARIANTS.iter().map(|v| v.label).collect::<Vec<_>>().join(", "),
        studies::THESIS_FACTORIAL,
        100.0 * RULED_OUT_BELOW,
        if beyond.is_empty() { "none".to_string() } else { beyond.join(", ") }
    );
    let mut current: Option<Source> = None;
    for c in cells {
        if !current.is_some_and(|s| s.same_section(c.source)) {
            let _ = writeln!(
                s,
                "\n## {} (p. {}), vehicle {}\n\n| response | cell | published | thesis | Δ | flipped B | Δ | explanation |\n|---|---|---:|---:|---:|---:|---:|---|",
                c.source.section_name(),
                c.page,
                c.vehicle(vehicle)
            );
            current = Some(c.source);
        }
        let _ = writeln!(
            s,
            "| {} | {}{} | {} | {} | {} | {} | {} | {} |",
            c.response.symbol().unwrap_or(c.response.title()),
            if let Source::Eq(_) = c.source { format!("{} ", c.source) } else { String::new() },
            c.item,
            sig(c.published, 4),
            num(c.thesis),
            pct(c.thesis_diff()),
            num(c.flipped),
            pct(c.flipped_diff()),
            c.explanation
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::{analyses, FACTORIAL_TERMS};

    fn cell(source: Source, response: Response, item: Item, published: f64, thesis: f64) -> Cell {
        Cell {
            source,
            page: 64,
            response,
            item,
            published,
            flipped: None,
            thesis: Some(thesis),
            explanation: String::new(),
        }
    }

    #[test]
    fn one_at_a_time_cells_are_of_table_5_1_s_vehicle_the_others_of_the_medium_car() {
        let c = |source| cell(source, Response::SteadyVy, Item::A, 1.0, 1.0);
        assert_eq!(c(Source::Eq(1)).vehicle("small"), "small");
        assert_eq!(c(Source::Table5_1).vehicle("small"), "small");
        assert_eq!(c(Source::Table5_3).vehicle("small"), "medium");
    }

    #[test]
    fn the_fit_gap_is_the_largest_difference_of_f_and_r2_of_the_steady_responses_and_overshoots() {
        let cells = [
            cell(Source::Table5_2, Response::SteadyVy, Item::F, 100.0, 101.3),
            cell(Source::Table5_4, Response::PeakToSteadyYawRate, Item::R2, 0.5, 0.495),
            // neither counts: a time response, and a coefficient
            cell(Source::Table5_2, Response::PeakTimeVy, Item::F, 100.0, 300.0),
            cell(Source::Table5_2, Response::SteadyVy, Item::Coefficient("mass_kg".into()), 1.0, 2.0),
            cell(Source::Table5_3, Response::SteadyVy, Item::F, 100.0, 150.0),
        ];
        assert!((steady_and_overshoot_fit_gap(&cells) - 1.3).abs() < 1e-9);
    }

    #[test]
    fn a_confirmed_misprint_is_named_by_its_table_response_and_term() {
        let mut c = cell(
            Source::Table5_2,
            Response::RiseTimeYawRate,
            Item::Coefficient("rear_roll_stiffness_coeff".into()),
            -0.0247,
            0.0251,
        );
        assert_eq!(confirmed_misprints(std::slice::from_ref(&c)), "none of them");
        c.explanation = format!("{SUSPECTED_MISPRINT} (medium confidence, …)");
        assert_eq!(confirmed_misprints(std::slice::from_ref(&c)), "Table 5.2's y4 krs sign (+, not −)");
        c.thesis = Some(-0.03);
        assert_eq!(confirmed_misprints(&[c]), "Table 5.2's y4 krs value (-0.03000, not -0.0247)");
    }

    /// The numbers the findings' prose states about the study files, pinned to them.
    #[test]
    fn the_findings_numbers_taken_from_the_study_files_are_theirs() {
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let factorial = latdyn_study::load(&repo.join("studies/grau2002/factorial.yaml")).unwrap();
        let block = |name: &str| factorial.analysis.iter().find(|a| a.name == name).unwrap();
        assert_eq!(block(analyses::SENTINEL).missing_as, Some(SENTINEL));
        assert_eq!(block(analyses::MISSING_ZERO).missing_as, Some(MISSING_ZERO));
        // "the 7 × 7 m–Iz grid at nominal S.F. and krs", "`at_nominal: [sf, krs]`"
        assert_eq!(block(Source::Table5_3.analysis()).at_nominal, FACTORIAL_TERMS[2..]);
        assert_eq!(block(Source::Table5_2.analysis()).terms, FACTORIAL_TERMS);
        assert_eq!(latdyn_study::Grid::new(&factorial).len(), 7u64.pow(4));
        // the scatter tests' noisy copies are of the factorial
        assert!(factorial.name == studies::THESIS_FACTORIAL);
    }
}

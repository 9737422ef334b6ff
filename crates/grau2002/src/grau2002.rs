//! The dissertation's report: every published cell beside its reproductions, with an explanation
//! backed by an experiment of `studies/grau2002/` for every difference above 10 %
//! (comparison.md, .csv); the same tables under the corrected physics with §6.3's conclusions
//! re-checked (corrected.md); and the figures.

use crate::consistency::{self as cons, VARIANTS};
use crate::explain::{Evidence, SCATTER_DRAWS};
use crate::published::{Published, Source};
use latdyn_analysis::data::{self, Runs};
use latdyn_analysis::fitted::{read_fits, read_sensitivity, Fits, IndexEntry};
use latdyn_core::{Error, Result};
use latdyn_model::Named;
use latdyn_model::{Param, Response};
use latdyn_report::tables::{sig, term_label};
use latdyn_store::atomic::write_bytes;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// A difference larger than this (in %) needs an explanation.
pub const THRESHOLD_PCT: f64 = 10.0;

/// The studies of `studies/grau2002` the report reads, by role.
pub mod studies {
    pub const FLIPPED_OAT: &str = "flipped-b-oat";
    pub const FLIPPED_FACTORIAL: &str = "flipped-b-factorial";
    pub const THESIS_OAT: &str = "oat";
    pub const THESIS_FACTORIAL: &str = "factorial";
    pub const CORRECTED_OAT: &str = "corrected-oat";
    pub const CORRECTED_FACTORIAL: &str = "corrected-factorial";
    pub const SF_HEIGHT_FLIPPED_OAT: &str = "exp-sf-via-height-flipped-b-oat";
    pub const SF_HEIGHT_OAT: &str = "exp-sf-via-height-oat";
    pub const B_WITHOUT_EDGE: &str = "exp-b-without-edge";
    pub const B_WHOLE_RUN: &str = "exp-b-whole-run-peaks";
    pub const THESIS_SOBOL: &str = "sobol";
    pub const CORRECTED_SOBOL: &str = "corrected-sobol";
}

/// The dissertation's responses y1…y8, in the order of its tables (the first eight columns).
pub const RESPONSES: [&str; 8] = {
    let n = latdyn_model::RESPONSE_NAMES;
    [n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7]]
};

/// The one-at-a-time parameters in Table 5.1's order.
pub const OAT_PARAMS: [Param; 5] =
    [Param::CgToRearAxleM, Param::MassKg, Param::YawInertiaKgm2, Param::StabilityFactor, Param::RearRollStiffnessCoeff];

/// Table 5.2's terms, in its order.
pub(crate) const FACTORIAL_TERMS: [Param; 4] =
    [Param::MassKg, Param::YawInertiaKgm2, Param::StabilityFactor, Param::RearRollStiffnessCoeff];

/// The fits of every study the report uses.
#[derive(Default)]
pub struct Sources {
    pub flipped_oat: Fits,
    pub flipped_factorial: Fits,
    pub thesis_oat: Fits,
    pub thesis_factorial: Fits,
    pub corrected_oat: Fits,
    pub corrected_factorial: Fits,
    pub sf_height_flipped_oat: Fits,
    pub sf_height_oat: Fits,
    pub b_without_edge: Fits,
    pub b_whole_run: Fits,
    /// The numerical variants of the listing as printed: label, one-at-a-time and factorial fits.
    pub variants: Vec<(&'static str, Fits, Fits)>,
    /// The medium car's runs of oat and factorial (the listing as printed), for the scatter test.
    pub thesis_oat_runs: Runs,
    pub thesis_factorial_runs: Runs,
    /// Sobol' indices over the dissertation's ranges, printed and corrected physics.
    pub thesis_sobol: Vec<IndexEntry>,
    pub corrected_sobol: Vec<IndexEntry>,
}

impl Sources {
    pub fn read(root: &Path) -> Result<Sources> {
        let r = |s: &str| read_fits(&root.join(s));
        let responses: Vec<latdyn_model::Response> = RESPONSES.iter().map(|r| crate::response(r)).collect();
        Ok(Sources {
            flipped_oat: r(studies::FLIPPED_OAT)?,
            flipped_factorial: r(studies::FLIPPED_FACTORIAL)?,
            thesis_oat: r(studies::THESIS_OAT)?,
            thesis_factorial: r(studies::THESIS_FACTORIAL)?,
            corrected_oat: r(studies::CORRECTED_OAT)?,
            corrected_factorial: r(studies::CORRECTED_FACTORIAL)?,
            sf_height_flipped_oat: r(studies::SF_HEIGHT_FLIPPED_OAT)?,
            sf_height_oat: r(studies::SF_HEIGHT_OAT)?,
            b_without_edge: r(studies::B_WITHOUT_EDGE)?,
            b_whole_run: r(studies::B_WHOLE_RUN)?,
            variants: VARIANTS.iter().map(|v| Ok((v.label, r(v.oat)?, r(v.factorial)?))).collect::<Result<_>>()?,
            thesis_oat_runs: data::load(&root.join(studies::THESIS_OAT), "medium", &[], &responses)?,
            thesis_factorial_runs: data::load(
                &root.join(studies::THESIS_FACTORIAL),
                "medium",
                &FACTORIAL_TERMS,
                &responses,
            )?,
            thesis_sobol: read_sensitivity(&root.join(studies::THESIS_SOBOL))?,
            corrected_sobol: read_sensitivity(&root.join(studies::CORRECTED_SOBOL))?,
        })
    }
}

/// What a published cell is, within its source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Item {
    /// Table 5.1: the slope β1 of one parameter's one-at-a-time fit.
    Slope(Param),
    /// Table 5.1: r² of that fit.
    RSquared(Param),
    /// Eqs. 5.1–5.8: A of y = A·e^{k·b}.
    A,
    /// Eqs. 5.1–5.8: the exponent k.
    K,
    /// Tables 5.2–5.4: the regression's F.
    F,
    /// Tables 5.2–5.4: the regression's R².
    R2,
    /// Tables 5.2–5.4: the coefficient of one term, written as in the fits tables
    /// (`intercept`, `mass_kg`, `mass_kg:yaw_inertia_kgm2`).
    Coefficient(String),
}

impl Item {
    /// The parameter of a Table 5.1 cell.
    pub fn param(&self) -> Option<Param> {
        match self {
            Item::Slope(p) | Item::RSquared(p) => Some(*p),
            _ => None,
        }
    }
}

/// The `item` column: `slope b`, `r² S.F.`, `A`, `k`, `F`, `R²`, `coefficient m·Iz`.
impl std::fmt::Display for Item {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Item::Slope(p) => write!(f, "slope {}", p.label()),
            Item::RSquared(p) => write!(f, "r² {}", p.label()),
            Item::A => f.write_str("A"),
            Item::K => f.write_str("k"),
            Item::F => f.write_str("F"),
            Item::R2 => f.write_str("R²"),
            Item::Coefficient(term) => write!(f, "coefficient {}", term_label(term)),
        }
    }
}

/// One published cell beside the listing as printed and the listing with B's rear sign flipped.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub source: Source,
    pub page: u32,
    pub response: Response,
    pub item: Item,
    pub published: f64,
    /// `thesis_b_rear_sign_flipped`: B's rear term with its sign flipped.
    pub flipped: Option<f64>,
    /// `thesis`: the listing as printed, its own parentheses included.
    pub thesis: Option<f64>,
    pub explanation: String,
}

/// (value − published)/|published| in %.
pub fn diff_pct(published: f64, value: Option<f64>) -> Option<f64> {
    let v = value?;
    (published != 0.0 && v.is_finite()).then(|| 100.0 * (v - published) / published.abs())
}

/// Whether `value` is within [`THRESHOLD_PCT`] of `published`.
pub(crate) fn within(published: f64, value: Option<f64>) -> bool {
    diff_pct(published, value).is_some_and(|d| d.abs() <= THRESHOLD_PCT)
}

impl Cell {
    pub fn flipped_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.flipped)
    }
    pub fn thesis_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.thesis)
    }
    /// The vehicle the cell's reproductions are of: Table 5.1's for the one-at-a-time fits, the
    /// medium car for the factorial's.
    fn vehicle<'a>(&self, table_5_1_vehicle: &'a str) -> &'a str {
        if self.source.is_one_at_a_time() {
            table_5_1_vehicle
        } else {
            "medium"
        }
    }
}

/// A difference in %, `–` when there is none.
pub(crate) fn pct(d: Option<f64>) -> String {
    match d {
        None => "–".to_string(),
        Some(d) if d.abs() >= 1e4 => format!("{}{} %", if d > 0.0 { "+" } else { "" }, sig(d, 2)),
        Some(d) => format!("{d:+.1} %"),
    }
}

/// A value to four significant digits, `–` when there is none.
pub(crate) fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 4))
}

/// The vehicle Table 5.1 refers to: the one whose slopes (listing as printed) match most cells.
pub fn table_5_1_vehicle(published: &Published, oat: &Fits) -> (String, Vec<(String, usize, usize, f64)>) {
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

/// Every published cell with both reproductions (Table 5.1 for `vehicle`).
pub fn cells(published: &Published, src: &Sources, vehicle: &str) -> Vec<Cell> {
    let mut out = Vec::new();
    let cell = |source: Source,
                page: u32,
                response: Response,
                item: Item,
                published: f64,
                flipped: Option<f64>,
                thesis: Option<f64>| Cell {
        source,
        page,
        response,
        item,
        published,
        flipped,
        thesis,
        explanation: String::new(),
    };
    for row in &published.table_5_1 {
        for (r2, item, value) in
            [(false, Item::Slope(row.parameter), row.slope), (true, Item::RSquared(row.parameter), row.r_squared)]
        {
            out.push(cell(
                row.source,
                row.page,
                row.response,
                item,
                value,
                cons::table_5_1(&src.flipped_oat, vehicle, row.response, row.parameter, r2),
                cons::table_5_1(&src.thesis_oat, vehicle, row.response, row.parameter, r2),
            ));
        }
    }
    for row in &published.semi_log {
        let get = |f: &Fits, a: bool| {
            f.model("table-5.1", vehicle, row.response.name(), Some(Param::CgToRearAxleM.name())).and_then(|m| {
                if a {
                    m.semi_log_a
                } else {
                    m.semi_log_k
                }
            })
        };
        for (a, item, value) in [(true, Item::A, row.a), (false, Item::K, row.k)] {
            out.push(cell(
                row.source,
                row.page,
                row.response,
                item,
                value,
                get(&src.flipped_oat, a),
                get(&src.thesis_oat, a),
            ));
        }
    }
    for table in Source::MULTIPLE_REGRESSIONS {
        let mut seen: Vec<Response> = Vec::new();
        for row in published.coefficients.iter().filter(|r| r.source == table) {
            let model = |f: &'_ Fits| f.model(table.analysis(), "medium", row.response.name(), None).cloned();
            let coef = |f: &Fits| model(f).and_then(|m| f.term(&m, &row.term).and_then(|t| t.estimate));
            if !seen.contains(&row.response) {
                seen.push(row.response);
                let stat = |f: &Fits, r2: bool| model(f).and_then(|m| if r2 { m.r_squared } else { m.f_statistic });
                for (r2, item, value) in [(false, Item::F, row.f_statistic), (true, Item::R2, row.r_squared)] {
                    out.push(cell(
                        row.source,
                        row.page,
                        row.response,
                        item,
                        value,
                        stat(&src.flipped_factorial, r2),
                        stat(&src.thesis_factorial, r2),
                    ));
                }
            }
            out.push(cell(
                row.source,
                row.page,
                row.response,
                Item::Coefficient(row.term.clone()),
                row.coefficient,
                coef(&src.flipped_factorial),
                coef(&src.thesis_factorial),
            ));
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
pub fn comparison_csv(cells: &[Cell], vehicle: &str) -> String {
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

/// comparison.md.
pub fn comparison_md(cells: &[Cell], vehicle: &str, scores: &[(String, usize, usize, f64)]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Grau (2002) reproduced: every published cell beside latdyn's\n");
    let _ = writeln!(
        s,
        "The printed Appendix B code, reproduced, beside one variant of it that differs in one line:\n\n\
         - **thesis**: `formulation: thesis`, the listing exactly as printed, B = 1 − (P(f1−f2) − Q(f3−f4)) with \
         its own outer parentheses (studies `oat`, `factorial`);\n\
         - **flipped B**: `formulation: thesis_b_rear_sign_flipped`, the same line read without those parentheses, \
         B = 1 − P(f1−f2) − Q(f3−f4), the sign of B's rear term flipped (studies `flipped-b-oat`, `flipped-b-factorial`).\n\n\
         Both keep the printed CN = C_ + A·Vx²Ω² + Vx·Ω·(B + 1). Δ is (reproduced − published)/|published|. Every \
         difference above {THRESHOLD_PCT} % in both columns is explained by an experiment in `studies/grau2002/` \
         (rerun with `latdyn run studies/grau2002`) or said to be unexplained.\n"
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
         and R² of the steady responses and overshoots agree to about 1 %, and so do most coefficients; Table 5.1's \
         S.F. and krs slopes take the published signs and sizes. Flipping the sign of B's rear term flips the sign of every \
         S.F. effect.\n\
         - **Table 5.1 is the medium car** (slopes within {THRESHOLD_PCT} %, listing's parentheses, of the {} non-zero cells):"
        ,
        scores.first().map_or(0, |x| x.2)
    );
    for (v, k, n, med) in scores {
        let _ =
            writeln!(s, "  {v} {k}/{n} (median |Δ| {:.1} %){}", med, if v == vehicle { " ← used below" } else { "" });
    }
    let _ = writeln!(
        s,
        "- **S.F. varied through the track or the CG height.** The model depends on h and the track c only through \
         h/c = 1/(2·S.F.), so the question is only which *grid* of S.F. values was run: S.F.·(1 + v) (track varied) \
         or S.F./(1 + v) (height varied, track held). Under the listing's parentheses the track grid carries the \
         published signs; the height grid (exp-sf-via-height-oat) flips them. With B's rear sign flipped it \
         is the reverse (exp-sf-via-height-flipped-b-oat), but then the sizes do not match.\n\
         - **Table 5.3 was fitted on 49 runs, not 2,401:** its F and R² are consistent only with n = 49 (the 7 × 7 \
         m–Iz grid at nominal S.F. and krs), and that sub-grid reproduces it (`at_nominal: [sf, krs]`).\n\
         - **Sentinels and discarded runs.** No run of the factorial or flipped-b-factorial lifts a wheel, so discarding \
         lift runs changes nothing. Some runs have no rise or peak time inside the 2.5 s window; keeping the \
         code's sentinel 100 for them, or 0, makes the time-response fits far worse than published, and leaving \
         them out (latdyn's default) far better: the published time-response regressions (y3, y5, y6) stay \
         unexplained.\n\
         - **Suspected misprints** in the dissertation are listed in `data/published/grau2002/suspected_errata.csv`; \
         the reproduction confirms Table 5.2's y4 krs sign (+, not −).\n"
    );
    let beyond: Vec<String> = cells
        .iter()
        .filter(|c| c.explanation.starts_with(crate::explain::NOT_REPRODUCIBLE))
        .map(|c| format!("{} {}", c.response.symbol().unwrap_or(c.response.name()), c.item))
        .collect();
    let _ = writeln!(
        s,
        "- **Beyond both readings.** Four numerical variants of the listing (`exp-variant-*`: {}) give each \
         Table 5.1 cell a range. A published r² below the listing's is tested for numerical scatter: the scatter σ \
         per run it needs is added to {SCATTER_DRAWS} seeded copies of the factorial, and when Table 5.2's R² would \
         then land as close to its published value as the listing's own R² does with a chance below 1 %, scatter \
         is ruled out. A slope is tied to Table 5.2's coefficient of the same parameter by the ratio the variants \
         give. Not reproducible from the listing by these tests: {}.\n",
        VARIANTS.iter().map(|v| v.label).collect::<Vec<_>>().join(", "),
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

/// Builds the report into `root/report` from the suite's runs under `root` and the published
/// tables in `published_dir`.
pub fn build(published_dir: &Path, root: &Path) -> Result<PathBuf> {
    let published = Published::load(published_dir)?;
    let src = Sources::read(root)?;
    let report = root.join("report");
    std::fs::create_dir_all(&report).map_err(|e| Error::io(&report, e))?;
    let (vehicle, scores) = table_5_1_vehicle(&published, &src.thesis_oat);
    let mut cells = cells(&published, &src, &vehicle);
    let evidence = Evidence::new(&published, &src, &vehicle);
    for c in cells.iter_mut() {
        c.explanation = evidence.explain(c);
    }
    write_bytes(&report.join("comparison.csv"), comparison_csv(&cells, &vehicle).as_bytes())?;
    write_bytes(&report.join("comparison.md"), comparison_md(&cells, &vehicle, &scores).as_bytes())?;
    write_bytes(&report.join("corrected.md"), crate::corrected::corrected_md(&src, &vehicle).as_bytes())?;
    write_bytes(&report.join("sensitivity.md"), crate::global::sensitivity_md(&src).as_bytes())?;
    crate::figures::write_all(root, &report.join("figures"))?;
    Ok(report.join("comparison.md"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn items_print_as_the_report_has_always_written_them() {
        let printed = [
            (Item::Slope(Param::CgToRearAxleM), "slope b"),
            (Item::RSquared(Param::StabilityFactor), "r² S.F."),
            (Item::Slope(Param::RearRollStiffnessCoeff), "slope krs"),
            (Item::A, "A"),
            (Item::K, "k"),
            (Item::F, "F"),
            (Item::R2, "R²"),
            (Item::Coefficient("intercept".into()), "coefficient intercept"),
            (Item::Coefficient("mass_kg".into()), "coefficient m"),
            (Item::Coefficient("mass_kg:yaw_inertia_kgm2".into()), "coefficient m·Iz"),
            (Item::Coefficient("stability_factor:rear_roll_stiffness_coeff".into()), "coefficient S.F.·krs"),
        ];
        for (item, text) in printed {
            assert_eq!(item.to_string(), text);
        }
    }

    #[test]
    fn one_at_a_time_cells_are_of_table_5_1_s_vehicle_the_others_of_the_medium_car() {
        let cell = |source| Cell {
            source,
            page: 60,
            response: Response::SteadyVy,
            item: Item::A,
            published: 1.0,
            flipped: None,
            thesis: None,
            explanation: String::new(),
        };
        assert_eq!(cell(Source::Eq(1)).vehicle("small"), "small");
        assert_eq!(cell(Source::Table5_1).vehicle("small"), "small");
        assert_eq!(cell(Source::Table5_3).vehicle("small"), "medium");
    }
}

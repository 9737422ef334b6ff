//! The dissertation's report: every published cell beside its reproductions, with an explanation
//! backed by an experiment of `studies/grau2002/` for every difference above 10 %
//! (comparison.md, .csv); the same tables under the corrected physics with §6.3's conclusions
//! re-checked (corrected.md); and the figures.

use crate::consistency::{self as cons, VariantFits, VARIANTS};
use latdyn_analysis::fitted::{read_fits, Fits, ModelRow};
use crate::published::{CoefficientRow, Published};
use latdyn_report::tables::{sig, term_label};
use latdyn_analysis::data::{self, Runs};
use crate::scatter;
use latdyn_core::{Error, Result};
use latdyn_model::Param;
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
const FACTORIAL_TERMS: [Param; 4] =
    [Param::MassKg, Param::YawInertiaKgm2, Param::StabilityFactor, Param::RearRollStiffnessCoeff];

/// Noisy copies of the factorial behind each scatter test, and their seed.
const SCATTER_DRAWS: usize = 400;
const SCATTER_SEED: u64 = 2002;

/// The fits of every study the report uses.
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
        })
    }
}

/// One published cell beside the listing as printed and the listing with B's rear sign flipped.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub source: String,
    pub page: u32,
    pub response: String,
    /// `slope m`, `r² m`, `A`, `k`, `coefficient m·Iz`, `F`, `R²`.
    pub item: String,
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

fn within(published: f64, value: Option<f64>) -> bool {
    diff_pct(published, value).is_some_and(|d| d.abs() <= THRESHOLD_PCT)
}

impl Cell {
    pub fn flipped_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.flipped)
    }
    pub fn thesis_diff(&self) -> Option<f64> {
        diff_pct(self.published, self.thesis)
    }
}

fn pct(d: Option<f64>) -> String {
    match d {
        None => "–".to_string(),
        Some(d) if d.abs() >= 1e4 => format!("{}{} %", if d > 0.0 { "+" } else { "" }, sig(d, 2)),
        Some(d) => format!("{d:+.1} %"),
    }
}

fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 4))
}

/// Table 5.1 (slope, r²) of one vehicle from a one-at-a-time study's fits.
fn oat_value(fits: &Fits, vehicle: &str, response: &str, param: &str, r2: bool) -> Option<f64> {
    cons::table_5_1(fits, vehicle, response, Param::parse(param)?, r2)
}

/// Whether a one-at-a-time fit is a horizontal line (published as "0 0*").
fn horizontal(fits: &Fits, vehicle: &str, response: &str, param: &str) -> Option<bool> {
    let m = fits.model("table-5.1", vehicle, response, Some(param))?;
    Some(m.notes.contains("constant") || m.slope.is_some_and(|s| s.abs() < 1e-9))
}

/// The vehicle Table 5.1 refers to: the one whose slopes (listing as printed) match most cells.
pub fn table_5_1_vehicle(published: &Published, oat: &Fits) -> (String, Vec<(String, usize, usize, f64)>) {
    let mut scores = Vec::new();
    for v in ["small", "medium", "suv"] {
        let diffs: Vec<f64> = published
            .table_5_1
            .iter()
            .filter(|r| r.slope != 0.0)
            .filter_map(|r| diff_pct(r.slope, oat_value(oat, v, &r.response, &r.parameter, false)))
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
    let cell =
        |source: &str, page: u32, response: &str, item: String, published: f64, t: Option<f64>, p: Option<f64>| Cell {
            source: source.to_string(),
            page,
            response: response.to_string(),
            item,
            published,
            flipped: t,
            thesis: p,
            explanation: String::new(),
        };
    for row in &published.table_5_1 {
        let label = Param::parse(&row.parameter).map_or(row.parameter.clone(), |p| p.label().to_string());
        for (r2, name, value) in [(false, "slope", row.slope), (true, "r²", row.r_squared)] {
            out.push(cell(
                &row.source,
                row.page,
                &row.response,
                format!("{name} {label}"),
                value,
                oat_value(&src.flipped_oat, vehicle, &row.response, &row.parameter, r2),
                oat_value(&src.thesis_oat, vehicle, &row.response, &row.parameter, r2),
            ));
        }
    }
    for row in &published.semi_log {
        let get = |f: &Fits, a: bool| {
            f.model("table-5.1", vehicle, &row.response, Some("cg_to_rear_axle_m")).and_then(|m| {
                if a {
                    m.semi_log_a
                } else {
                    m.semi_log_k
                }
            })
        };
        out.push(cell(
            &row.source,
            row.page,
            &row.response,
            "A".into(),
            row.a,
            get(&src.flipped_oat, true),
            get(&src.thesis_oat, true),
        ));
        out.push(cell(
            &row.source,
            row.page,
            &row.response,
            "k".into(),
            row.k,
            get(&src.flipped_oat, false),
            get(&src.thesis_oat, false),
        ));
    }
    for (table, analysis) in Published::multiple_tables() {
        let mut seen: Vec<String> = Vec::new();
        for row in published.coefficients.iter().filter(|r| r.source == table) {
            let model = |f: &'_ Fits| f.model(analysis, "medium", &row.response, None).cloned();
            let coef = |f: &Fits| model(f).and_then(|m| f.term(&m, &row.term).and_then(|t| t.estimate));
            let item = format!(
                "coefficient {}",
                if row.term == "intercept" { "intercept".to_string() } else { term_label(&row.term) }
            );
            if !seen.contains(&row.response) {
                seen.push(row.response.clone());
                let stat = |f: &Fits, r2: bool| model(f).and_then(|m| if r2 { m.r_squared } else { m.f_statistic });
                out.push(cell(
                    &row.source,
                    row.page,
                    &row.response,
                    "F".into(),
                    row.f_statistic,
                    stat(&src.flipped_factorial, false),
                    stat(&src.thesis_factorial, false),
                ));
                out.push(cell(
                    &row.source,
                    row.page,
                    &row.response,
                    "R²".into(),
                    row.r_squared,
                    stat(&src.flipped_factorial, true),
                    stat(&src.thesis_factorial, true),
                ));
            }
            out.push(cell(
                &row.source,
                row.page,
                &row.response,
                item,
                row.coefficient,
                coef(&src.flipped_factorial),
                coef(&src.thesis_factorial),
            ));
        }
    }
    out
}

/// Evidence the explanations draw on, each from an experiment in `studies/grau2002/`.
struct Evidence<'a> {
    published: &'a Published,
    src: &'a Sources,
    vehicle: &'a str,
}

impl Evidence<'_> {
    /// The printed factorial's model for a published coefficient row.
    fn printed_model(&self, table: &str, response: &str) -> Option<&ModelRow> {
        let analysis = Published::multiple_tables().into_iter().find(|(t, _)| *t == table)?.1;
        self.src.thesis_factorial.model(analysis, "medium", response, None)
    }

    /// |t| of a coefficient in the printed factorial.
    fn printed_t(&self, row: &CoefficientRow) -> Option<f64> {
        let m = self.printed_model(&row.source, &row.response)?;
        self.src.thesis_factorial.term(m, &row.term).and_then(|t| t.t_value).map(f64::abs)
    }

    /// R² of an experiment block of the printed factorial for a response.
    fn experiment_r2(&self, analysis: &str, response: &str) -> Option<f64> {
        self.src.thesis_factorial.model(analysis, "medium", response, None).and_then(|m| m.r_squared)
    }

    fn erratum(&self, c: &Cell) -> Option<String> {
        let term = c.item.strip_prefix("coefficient ")?;
        let e = self.published.errata.iter().find(|e| {
            e.source == c.source && e.response == c.response && (term_label(&e.item) == term || e.item == term)
        })?;
        let suspected: f64 = e.suspected_value.parse().ok()?;
        [c.flipped, c.thesis].iter().flatten().any(|v| within(suspected, Some(*v))).then(|| {
            format!(
                "suspected misprint ({} confidence, data/published/grau2002/suspected_errata.csv): printed {}, read {}; the reproduction gives {} ({} against the corrected reading)",
                e.confidence,
                e.printed_value,
                e.suspected_value,
                num(c.thesis),
                pct(diff_pct(suspected, c.thesis))
            )
        })
    }

    fn explain(&self, c: &Cell) -> String {
        let (t_ok, p_ok) = (within(c.published, c.flipped), within(c.published, c.thesis));
        let time = matches!(c.response.as_str(), "rise_time_vy_s" | "peak_time_vy_s" | "peak_time_yaw_rate_s");
        if c.source == "Table 5.1" && c.published == 0.0 {
            let param = c.item.split_whitespace().last().and_then(param_of_label).map(|p| p.name());
            let flat = |f: &Fits| param.and_then(|p| horizontal(f, self.vehicle, &c.response, p)).unwrap_or(false);
            return match (flat(&self.src.flipped_oat), flat(&self.src.thesis_oat)) {
                (true, true) => "published 0 (\"all the data points are along a horizontal line\"); both reproductions are horizontal lines (slope at round-off, r² undefined)".into(),
                (false, true) => format!("published 0 (horizontal line); the listing as printed (oat) gives a horizontal line too, B with its rear sign flipped (flipped-b-oat) does not ({})", num(c.flipped)),
                (true, false) => "published 0 (horizontal line); B with its rear sign flipped (flipped-b-oat) gives one, the listing as printed does not".into(),
                _ => format!("published 0 (horizontal line); neither reproduction is flat ({}, {}): unexplained", num(c.flipped), num(c.thesis)),
            };
        }
        if t_ok && p_ok {
            return String::new();
        }
        if !t_ok && p_ok {
            let study = if c.source.starts_with("Table 5.1") || c.source.starts_with("Eq.") {
                studies::THESIS_OAT
            } else {
                studies::THESIS_FACTORIAL
            };
            return format!(
                "B read with the listing's own parentheses ({study}): {} ({})",
                num(c.thesis),
                pct(c.thesis_diff())
            );
        }
        if t_ok {
            return "B with its rear sign flipped matches; the listing as printed does not".into();
        }
        if let Some(e) = self.erratum(c) {
            return e;
        }
        if c.source == "Table 5.1" && c.item.ends_with("S.F.") && c.item.starts_with("slope") {
            let h = |f: &Fits| oat_value(f, self.vehicle, &c.response, "cg_height_m", false);
            let same = |v: Option<f64>| v.is_some_and(|v| v.signum() == c.published.signum());
            return format!(
                "S.F. through the CG height with the track held: {} with B's rear sign flipped (exp-sf-via-height-flipped-b-oat, sign {}), {} under the listing as printed (exp-sf-via-height-oat, sign {}); through the track: {} / {} (signs {} / {}). Only the listing's parentheses with the track varied carry the published sign and size together; the size gap that remains is unexplained",
                num(h(&self.src.sf_height_flipped_oat)),
                if same(h(&self.src.sf_height_flipped_oat)) { "as published" } else { "opposite" },
                num(h(&self.src.sf_height_oat)),
                if same(h(&self.src.sf_height_oat)) { "as published" } else { "opposite" },
                num(c.flipped),
                num(c.thesis),
                if same(c.flipped) { "as published" } else { "opposite" },
                if same(c.thesis) { "as published" } else { "opposite" },
            );
        }
        if c.source == "Table 5.1" && c.item == "slope b" {
            if let Some(e) = self.b_edge(c) {
                return e;
            }
        }
        if c.source == "Table 5.1"
            && c.response == "peak_to_steady_vy"
            && (c.item.ends_with(" b") || c.item.ends_with(" m"))
        {
            let param = if c.item.ends_with(" b") { "cg_to_rear_axle_m" } else { "mass_kg" };
            let r2 = oat_value(&self.src.thesis_oat, self.vehicle, &c.response, param, true);
            if r2.is_some_and(|r| r < 0.5) {
                return format!(
                    "scattered data: the dissertation reports \"excessive scatter\" here (§6.2, Figures 5.31–5.32) and the reproduction's points scatter too (r² {}); a slope or r² of such points is not determined by the data",
                    num(r2)
                );
            }
        }
        if c.source == "Table 5.1" {
            if let Some(e) = self.beyond_readings(c) {
                return e;
            }
        }
        if let Some(row) = self.published.coefficients.iter().find(|r| {
            r.source == c.source
                && r.response == c.response
                && c.item.ends_with(&term_label(&r.term))
                && c.item.starts_with("coefficient")
        }) {
            if let Some(t) = self.printed_t(row).filter(|t| *t < 2.0) {
                return format!(
                    "not significantly different from 0 in the reproduction (|t| = {}): the printed value is noise",
                    sig(t, 2)
                );
            }
            if row.coefficient.abs() < 1e-12 {
                return format!("the published value {} is at round-off: the regression puts it at 0", row.coefficient);
            }
        }
        if time && (c.source == "Table 5.2" || c.source == "Table 5.4") {
            return format!(
                "the published time-response regression is noisier than any reproduction: R² as published {}, latdyn (runs without a value left out) {}, the printed code's sentinel 100 kept (exp-table-5.2-sentinel-100) {}, missing read as 0 (exp-table-5.2-missing-zero) {}; none reproduces it: unexplained",
                num(self.published_r2(c)),
                num(self.experiment_r2("table-5.2", &c.response)),
                num(self.experiment_r2("exp-table-5.2-sentinel-100", &c.response)),
                num(self.experiment_r2("exp-table-5.2-missing-zero", &c.response)),
            );
        }
        if c.source == "Table 5.3" {
            return format!(
                "Table 5.3 on the 49 runs with S.F. and krs nominal (its F and R² imply n = 49); over all 2,401 runs (exp-table-5.3-all-runs) R² would be {}: the remaining gap is unexplained",
                num(self.experiment_r2("exp-table-5.3-all-runs", &c.response))
            );
        }
        format!(
            "unexplained: neither reading of the listing comes within {THRESHOLD_PCT} % ({}, {})",
            pct(c.flipped_diff()),
            pct(c.thesis_diff())
        )
    }

    /// Table 5.1's b slopes against the runs at the edge of the b range: the printed code's 2.5 s
    /// window at b = −15 % (exp-b-whole-run-peaks) and the −15 % run itself (exp-b-without-edge).
    fn b_edge(&self, c: &Cell) -> Option<String> {
        let b = "cg_to_rear_axle_m";
        let with = c.thesis?;
        let without = oat_value(&self.src.b_without_edge, self.vehicle, &c.response, b, false)?;
        let whole = oat_value(&self.src.b_whole_run, self.vehicle, &c.response, b, false)?;
        let between = (with.min(without)..=with.max(without)).contains(&c.published);
        let closer = (whole - c.published).abs() < (with - c.published).abs();
        if closer && !between {
            let r2 = oat_value(&self.src.b_whole_run, self.vehicle, &c.response, b, true);
            return Some(format!(
                "the printed code's 2.5 s window misses the peak of the b = −15 % run (it comes at 2.67 s); searched over the whole run (exp-b-whole-run-peaks) the slope is {} ({}) with r² {}: the dissertation had a peak time for that run",
                num(Some(whole)),
                pct(diff_pct(c.published, Some(whole))),
                num(r2)
            ));
        }
        between.then(|| {
            format!(
                "decided by the one run at the edge of stability, b = −15 % (§4.3): with it {}, without it {} (exp-b-without-edge); the published value lies between, so the dissertation's −15 % response differed from the reproduction's, by an amount the reproduction cannot pin down",
                num(Some(with)),
                num(Some(without))
            )
        })
    }

    fn published_r2(&self, c: &Cell) -> Option<f64> {
        self.published
            .coefficients
            .iter()
            .find(|r| r.source == "Table 5.2" && r.response == c.response)
            .map(|r| r.r_squared)
    }

    /// Both readings and every numerical variant of the listing.
    fn variants(&self) -> Vec<VariantFits<'_>> {
        let mut v = vec![
            VariantFits {
                label: "listing's parentheses",
                oat: &self.src.thesis_oat,
                factorial: &self.src.thesis_factorial,
            },
            VariantFits { label: "B's rear sign flipped", oat: &self.src.flipped_oat, factorial: &self.src.flipped_factorial },
        ];
        v.extend(self.src.variants.iter().map(|(label, oat, factorial)| VariantFits { label, oat, factorial }));
        v
    }

    /// A Table 5.1 cell neither reading reproduces, tested three ways (`consistency`): its spread
    /// over the listing's variants; for an r², the scatter per run it needs against what Table 5.2
    /// allows; for a slope, its tie to Table 5.2's coefficient of the same parameter.
    fn beyond_readings(&self, c: &Cell) -> Option<String> {
        if self.vehicle != "medium" {
            return None;
        }
        let (kind, label) = c.item.split_once(' ')?;
        let param = param_of_label(label)?;
        let r2 = kind == "r²";
        let variants = self.variants();
        let (lo, hi, all) = cons::cell_spread(&variants, self.vehicle, &c.response, param, r2)?;
        let near: Vec<String> = all
            .iter()
            .filter(|(_, v)| within(c.published, Some(*v)))
            .map(|(l, v)| format!("{l} ({}, {})", num(Some(*v)), pct(diff_pct(c.published, Some(*v)))))
            .collect();
        let span = format!(
            "the {} variants of the listing (both readings; {}: exp-variant-*) give {} to {}{}",
            all.len(),
            VARIANTS.iter().map(|v| v.label).collect::<Vec<_>>().join(", "),
            num(Some(lo)),
            num(Some(hi)),
            if near.is_empty() {
                String::new()
            } else {
                format!(", within {THRESHOLD_PCT} % only with {}", near.join(", "))
            }
        );
        let (_, y) = crate::response_label(&c.response);
        let y = y.unwrap_or(&c.response);
        if r2 {
            return Some(self.scatter_test(c, param, y, &span).unwrap_or_else(|| format!("unexplained: {span}")));
        }
        Some(self.table_5_2_tie(c, param, y, &variants, &span).unwrap_or_else(|| format!("unexplained: {span}")))
    }

    /// The scatter per run a lower published r² needs, and what it would do to Table 5.2's R².
    fn scatter_test(&self, c: &Cell, param: Param, y: &str, span: &str) -> Option<String> {
        let model = self.src.thesis_oat.model("table-5.1", "medium", &c.response, Some(param.name()))?;
        let mean_sq = cons::oat_mean_sq(&self.src.thesis_oat_runs, &c.response, param, model.kind == "semi_log")?;
        let oat = cons::fit_sums(model, mean_sq)?;
        let Some(sigma) = oat.noise_for_r_squared(c.published) else {
            let why = if c.published >= oat.r_squared() {
                format!(
                    "the published points lie closer to their trend than the listing's (r² {})",
                    num(Some(oat.r_squared()))
                )
            } else {
                "the published r² is below what pure noise gives".to_string()
            };
            return Some(format!("unexplained: {why}, so no scatter added to the listing's runs gives it; {span}"));
        };
        let (mean, sd) = self.factorial_r2_under_noise(&c.response, sigma)?;
        let published = self.published_r2(c)?;
        let ours = self.experiment_r2("table-5.2", &c.response)?;
        let d = (published - ours).abs().max(half_unit(published));
        let chance = chance_within(mean, sd, published, d);
        let sigma_pct = format!("{} %", sig(100.0 * sigma, 2));
        let spread = format!("{} ± {}", sig(mean, 4), sig(sd, 2));
        if chance < 0.01 {
            return Some(format!(
                "not reproducible from the listing: {span}; the published r² needs every run to scatter σ = {sigma_pct} about the listing's values, and with scatter that large Table 5.2's R² of {y} would be {spread} ({SCATTER_DRAWS} noisy copies of factorial), so the chance that it lands within {} of the published {} as the listing's own {} does is {}: the dissertation's {}-variation runs differ from the listing's by more than numerical noise, in a way no experiment here identifies",
                sig(d, 2),
                num(Some(published)),
                num(Some(ours)),
                percent(chance),
                param.label()
            ));
        }
        Some(format!(
            "possibly numerical scatter (§6.2's \"resolution limit\"), not proven: every run scattering σ = {sigma_pct} about the listing's values gives the published r², and leaves Table 5.2's R² of {y} at {spread} (published {}, latdyn {}), which Table 5.2 cannot rule out; {span}",
            num(Some(published)),
            num(Some(ours))
        ))
    }

    /// Mean and spread of Table 5.2's R² of `response` over noisy copies of the printed factorial.
    fn factorial_r2_under_noise(&self, response: &str, sigma: f64) -> Option<(f64, f64)> {
        let runs = &self.src.thesis_factorial_runs;
        let values = runs.response(crate::response(response));
        let rows: Vec<usize> = (0..runs.len()).filter(|&i| values[i].is_some() && runs.status[i] == "ok").collect();
        let y: Vec<f64> = rows.iter().filter_map(|&i| values[i]).collect();
        let mut names = vec!["intercept".to_string()];
        let mut cols = vec![vec![1.0; rows.len()]];
        for p in FACTORIAL_TERMS {
            names.push(p.name().to_string());
            cols.push(rows.iter().map(|&i| runs.param(p)[i]).collect());
        }
        scatter::r_squared_over_noisy_copies(&names, &cols, &y, sigma, SCATTER_DRAWS, SCATTER_SEED).ok()
    }

    /// A published slope against the published Table 5.2 coefficient of the same parameter, through
    /// the slope-to-coefficient ratio the listing's variants give.
    fn table_5_2_tie(&self, c: &Cell, param: Param, y: &str, variants: &[VariantFits], span: &str) -> Option<String> {
        let row = self
            .published
            .coefficients
            .iter()
            .find(|r| r.source == "Table 5.2" && r.response == c.response && r.term == param.name())?;
        self.printed_t(row).filter(|t| *t >= 2.0)?;
        let (r_lo, r_hi) =
            cons::slope_per_coefficient(variants, self.vehicle, &c.response, param).filter(|(a, b)| a * b > 0.0)?;
        let widen = half_unit(row.coefficient) * r_lo.abs().max(r_hi.abs());
        let (a, b) = (row.coefficient * r_lo, row.coefficient * r_hi);
        let (p_lo, p_hi) = (a.min(b) - widen, a.max(b) + widen);
        let ours = cons::table_5_2_coefficient(&self.src.thesis_factorial, &c.response, param);
        let tie = format!(
            "over the variants this slope is {} to {} times Table 5.2's {} coefficient of {y}, so the published coefficient {} (latdyn {}, {}) puts it at {} to {}",
            sig(r_lo, 4),
            sig(r_hi, 4),
            param.label(),
            num(Some(row.coefficient)),
            num(ours),
            pct(diff_pct(row.coefficient, ours)),
            num(Some(p_lo)),
            num(Some(p_hi))
        );
        Some(if (p_lo..=p_hi).contains(&c.published) {
            format!("unexplained by the listing, but consistent with Table 5.2: {tie}, which holds the published value; {span}")
        } else {
            format!(
                "not reproducible from the listing together with Table 5.2: {tie}, and the published value lies outside; {span}"
            )
        })
    }
}

/// Probability that a normal(mean, sd) R² lands within `d` of `published`.
fn chance_within(mean: f64, sd: f64, published: f64, d: f64) -> f64 {
    scatter::normal_mass(mean, sd, published - d, published + d)
}

/// A probability in %, two significant digits.
fn percent(p: f64) -> String {
    if p < 1e-6 {
        "below 0.0001 %".to_string()
    } else {
        format!("{} %", sig(100.0 * p, 2))
    }
}

/// The parameter a cell's label names (`b`, `m`, `Iz`, `S.F.`, `krs`).
fn param_of_label(label: &str) -> Option<Param> {
    Param::ALL.into_iter().find(|p| p.label() == label)
}

/// Half a unit in the last printed digit of a published number (its shortest decimal form).
fn half_unit(x: f64) -> f64 {
    let e = format!("{x:e}");
    let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    0.5 * 10f64.powi(exp.parse::<i32>().unwrap_or(0) - decimals)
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
        let veh = if c.source == "Table 5.1" || c.source.starts_with("Eq.") { vehicle } else { "medium" };
        let _ = writeln!(
            s,
            "{},{},{},{},{veh},{},{},{},{},{},{}",
            c.source,
            c.page,
            c.response,
            csv_field(&c.item),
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

fn counts(cells: &[Cell], source: &str) -> (usize, usize, usize) {
    let mine: Vec<&Cell> = cells.iter().filter(|c| c.source.starts_with(source)).collect();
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
    let sections = [
        ("Table 5.1", "Table 5.1"),
        ("Eq.", "Eqs. 5.1–5.8"),
        ("Table 5.2", "Table 5.2"),
        ("Table 5.3", "Table 5.3"),
        ("Table 5.4", "Table 5.4"),
    ];
    let _ = writeln!(s, "| table | cells | within {THRESHOLD_PCT} %: thesis | within {THRESHOLD_PCT} %: flipped B |\n|---|---:|---:|---:|");
    for (src, name) in sections {
        let (n, flipped, thesis) = counts(cells, src);
        let _ = writeln!(s, "| {name} | {n} | {thesis} | {flipped} |");
    }
    let r2 = |resp: &str| cells.iter().find(|c| c.source == "Table 5.2" && c.response == resp && c.item == "R²");
    let _ = writeln!(s);
    for (resp, name) in
        [("steady_yaw_rate_radps", "steady yaw rate"), ("peak_to_steady_yaw_rate", "yaw-rate overshoot")]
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
        .filter(|c| c.explanation.starts_with("not reproducible from the listing"))
        .map(|c| format!("{} {}", crate::response_label(&c.response).1.unwrap_or(&c.response), c.item))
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
    let mut current = String::new();
    for c in cells {
        let section = if c.source.starts_with("Eq.") {
            "Eqs. 5.1–5.8 (p. 60)".to_string()
        } else {
            format!("{} (p. {})", c.source, c.page)
        };
        if section != current {
            let veh = if c.source == "Table 5.1" || c.source.starts_with("Eq.") { vehicle } else { "medium" };
            let _ = writeln!(s, "\n## {section}, vehicle {veh}\n\n| response | cell | published | thesis | Δ | flipped B | Δ | explanation |\n|---|---|---:|---:|---:|---:|---:|---|");
            current = section;
        }
        let (label, y) = crate::response_label(&c.response);
        let _ = writeln!(
            s,
            "| {} | {}{} | {} | {} | {} | {} | {} | {} |",
            y.unwrap_or(label),
            if c.source.starts_with("Eq.") { format!("{} ", c.source) } else { String::new() },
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
    let evidence = Evidence { published: &published, src: &src, vehicle: &vehicle };
    for c in cells.iter_mut() {
        c.explanation = evidence.explain(c);
    }
    write_bytes(&report.join("comparison.csv"), comparison_csv(&cells, &vehicle).as_bytes())?;
    write_bytes(&report.join("comparison.md"), comparison_md(&cells, &vehicle, &scores).as_bytes())?;
    write_bytes(&report.join("corrected.md"), crate::corrected::corrected_md(&src, &vehicle).as_bytes())?;
    crate::figures::write_all(root, &report.join("figures"))?;
    Ok(report.join("comparison.md"))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression: `Param::parse` takes names and aliases, not labels, so the S.F. cells found no
    /// parameter and Table 5.1's "0 0*" S.F. row of y6 was reported as not flat.
    #[test]
    fn every_table_5_1_label_names_its_parameter_s_f_included() {
        for p in OAT_PARAMS {
            assert_eq!(param_of_label(p.label()), Some(p), "{}", p.label());
        }
        assert_eq!(param_of_label("S.F."), Some(Param::StabilityFactor));
    }

    #[test]
    fn half_unit_of_the_last_printed_digit() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(half_unit(1.54e-5), 0.005e-5));
        assert!(close(half_unit(0.4503), 0.00005));
        assert!(close(half_unit(1755.0), 0.5));
        assert!(close(half_unit(-0.0995), 0.00005));
    }
}

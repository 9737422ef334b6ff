//! The explanation of each published cell's difference from its reproductions: a list of rules,
//! tried in order, each backed by an experiment of `studies/grau2002/`; the first that applies
//! gives the explanation.

use crate::consistency::{self as cons, VariantFits, VARIANTS};
use crate::grau2002::{diff_pct, num, pct, studies, within, Cell, Item, Sources, FACTORIAL_TERMS, THRESHOLD_PCT};
use crate::published::{CoefficientRow, Published, Source};
use crate::scatter;
use latdyn_analysis::fitted::{Fits, ModelRow};
use latdyn_model::Named;
use latdyn_model::{Param, Response};
use latdyn_report::tables::sig;

/// Noisy copies of the factorial behind each scatter test, and their seed.
pub(crate) const SCATTER_DRAWS: usize = 400;
const SCATTER_SEED: u64 = 2002;

/// How an explanation begins when a test rules out both readings and every variant of the
/// listing; comparison.md's findings list those cells.
pub(crate) const NOT_REPRODUCIBLE: &str = "not reproducible from the listing";

/// Evidence the explanations draw on, each from an experiment in `studies/grau2002/`.
pub(crate) struct Evidence<'a> {
    published: &'a Published,
    src: &'a Sources,
    /// The vehicle of Table 5.1 and Eqs. 5.1–5.8.
    vehicle: &'a str,
}

/// One rule: the explanation of a cell, or `None` when the rule does not apply to it.
type Rule = fn(&Evidence, &Cell) -> Option<String>;

/// The rules in the order they are tried. The first four settle every cell one reading
/// reproduces, so the rules after them see only cells neither reading comes within
/// [`THRESHOLD_PCT`] of; the last applies to every cell.
const RULES: [Rule; 14] = [
    published_zero,
    both_within,
    only_listing_within,
    only_flipped_within,
    suspected_erratum,
    sf_via_height,
    b_at_edge_of_stability,
    scattered_data,
    beyond_both_readings,
    not_significant_coefficient,
    round_off_coefficient,
    time_response_regression,
    table_5_3_on_49_runs,
    unexplained,
];

impl<'a> Evidence<'a> {
    pub(crate) fn new(published: &'a Published, src: &'a Sources, vehicle: &'a str) -> Self {
        Evidence { published, src, vehicle }
    }

    /// The explanation of the first rule that applies; empty when both readings reproduce the cell.
    pub(crate) fn explain(&self, c: &Cell) -> String {
        RULES.iter().find_map(|rule| rule(self, c)).unwrap_or_default()
    }

    /// The printed factorial's model for a multiple-regression table and response.
    fn printed_model(&self, table: Source, response: Response) -> Option<&ModelRow> {
        self.src.thesis_factorial.model(table.analysis(), "medium", response.name(), None)
    }

    /// |t| of a coefficient in the printed factorial.
    fn printed_t(&self, row: &CoefficientRow) -> Option<f64> {
        let m = self.printed_model(row.source, row.response)?;
        self.src.thesis_factorial.term(m, &row.term).and_then(|t| t.t_value).map(f64::abs)
    }

    /// R² of an experiment block of the printed factorial for a response.
    fn experiment_r2(&self, analysis: &str, response: Response) -> Option<f64> {
        self.src.thesis_factorial.model(analysis, "medium", response.name(), None).and_then(|m| m.r_squared)
    }

    /// Table 5.2's published R² of the cell's response.
    fn published_r2(&self, c: &Cell) -> Option<f64> {
        self.published
            .coefficients
            .iter()
            .find(|r| r.source == Source::Table5_2 && r.response == c.response)
            .map(|r| r.r_squared)
    }

    /// The published row of a coefficient cell: its own term's, cross products included.
    fn judged_row(&self, c: &Cell) -> Option<&CoefficientRow> {
        let Item::Coefficient(term) = &c.item else { return None };
        self.published.coefficients.iter().find(|r| r.source == c.source && r.response == c.response && &r.term == term)
    }

    /// Table 5.1's b slopes against the runs at the edge of the b range: the printed code's 2.5 s
    /// window at b = −15 % (exp-b-whole-run-peaks) and the −15 % run itself (exp-b-without-edge).
    fn b_edge(&self, c: &Cell) -> Option<String> {
        let b = Param::CgToRearAxleM;
        let with = c.thesis?;
        let without = cons::table_5_1(&self.src.b_without_edge, self.vehicle, c.response, b, false)?;
        let whole = cons::table_5_1(&self.src.b_whole_run, self.vehicle, c.response, b, false)?;
        let between = (with.min(without)..=with.max(without)).contains(&c.published);
        let closer = (whole - c.published).abs() < (with - c.published).abs();
        if closer && !between {
            let r2 = cons::table_5_1(&self.src.b_whole_run, self.vehicle, c.response, b, true);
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

    /// Both readings and every numerical variant of the listing.
    fn variants(&self) -> Vec<VariantFits<'_>> {
        let mut v = vec![
            VariantFits {
                label: "listing's parentheses",
                oat: &self.src.thesis_oat,
                factorial: &self.src.thesis_factorial,
            },
            VariantFits {
                label: "B's rear sign flipped",
                oat: &self.src.flipped_oat,
                factorial: &self.src.flipped_factorial,
            },
        ];
        v.extend(self.src.variants.iter().map(|(label, oat, factorial)| VariantFits { label, oat, factorial }));
        v
    }

    /// The scatter per run a lower published r² needs, and what it would do to Table 5.2's R².
    fn scatter_test(&self, c: &Cell, param: Param, y: &str, span: &str) -> Option<String> {
        let model = self.src.thesis_oat.model("table-5.1", "medium", c.response.name(), Some(param.name()))?;
        let mean_sq = cons::oat_mean_sq(&self.src.thesis_oat_runs, c.response, param, model.kind == "semi_log")?;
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
        let (mean, sd) = self.factorial_r2_under_noise(c.response, sigma)?;
        let published = self.published_r2(c)?;
        let ours = self.experiment_r2("table-5.2", c.response)?;
        let d = (published - ours).abs().max(half_unit(published));
        let chance = chance_within(mean, sd, published, d);
        let sigma_pct = format!("{} %", sig(100.0 * sigma, 2));
        let spread = format!("{} ± {}", sig(mean, 4), sig(sd, 2));
        if chance < 0.01 {
            return Some(format!(
                "{NOT_REPRODUCIBLE}: {span}; the published r² needs every run to scatter σ = {sigma_pct} about the listing's values, and with scatter that large Table 5.2's R² of {y} would be {spread} ({SCATTER_DRAWS} noisy copies of factorial), so the chance that it lands within {} of the published {} as the listing's own {} does is {}: the dissertation's {}-variation runs differ from the listing's by more than numerical noise, in a way no experiment here identifies",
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
    fn factorial_r2_under_noise(&self, response: Response, sigma: f64) -> Option<(f64, f64)> {
        let runs = &self.src.thesis_factorial_runs;
        let values = runs.response(response);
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
            .find(|r| r.source == Source::Table5_2 && r.response == c.response && r.term == param.name())?;
        self.printed_t(row).filter(|t| *t >= 2.0)?;
        let (r_lo, r_hi) =
            cons::slope_per_coefficient(variants, self.vehicle, c.response, param).filter(|(a, b)| a * b > 0.0)?;
        let widen = half_unit(row.coefficient) * r_lo.abs().max(r_hi.abs());
        let (a, b) = (row.coefficient * r_lo, row.coefficient * r_hi);
        let (p_lo, p_hi) = (a.min(b) - widen, a.max(b) + widen);
        let ours = cons::table_5_2_coefficient(&self.src.thesis_factorial, c.response, param);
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
            format!("{NOT_REPRODUCIBLE} together with Table 5.2: {tie}, and the published value lies outside; {span}")
        })
    }
}

/// Whether a one-at-a-time fit is a horizontal line (published as "0 0*").
fn horizontal(fits: &Fits, vehicle: &str, response: Response, param: Param) -> Option<bool> {
    let m = fits.model("table-5.1", vehicle, response.name(), Some(param.name()))?;
    Some(m.notes.contains("constant") || m.slope.is_some_and(|s| s.abs() < 1e-9))
}

/// A Table 5.1 cell published as 0 ("all the data points are along a horizontal line"): whether
/// each reading's fit is a horizontal line too.
fn published_zero(e: &Evidence, c: &Cell) -> Option<String> {
    if c.source != Source::Table5_1 || c.published != 0.0 {
        return None;
    }
    let flat = |f: &Fits| c.item.param().and_then(|p| horizontal(f, e.vehicle, c.response, p)).unwrap_or(false);
    Some(match (flat(&e.src.flipped_oat), flat(&e.src.thesis_oat)) {
        (true, true) => "published 0 (\"all the data points are along a horizontal line\"); both reproductions are horizontal lines (slope at round-off, r² undefined)".into(),
        (false, true) => format!("published 0 (horizontal line); the listing as printed (oat) gives a horizontal line too, B with its rear sign flipped (flipped-b-oat) does not ({})", num(c.flipped)),
        (true, false) => "published 0 (horizontal line); B with its rear sign flipped (flipped-b-oat) gives one, the listing as printed does not".into(),
        _ => format!("published 0 (horizontal line); neither reproduction is flat ({}, {}): unexplained", num(c.flipped), num(c.thesis)),
    })
}

/// Both readings reproduce the cell: nothing to explain.
fn both_within(_: &Evidence, c: &Cell) -> Option<String> {
    (within(c.published, c.flipped) && within(c.published, c.thesis)).then(String::new)
}

/// Only the listing as printed, its own parentheses included, reproduces the cell.
fn only_listing_within(_: &Evidence, c: &Cell) -> Option<String> {
    if within(c.published, c.flipped) || !within(c.published, c.thesis) {
        return None;
    }
    let study = if c.source.is_one_at_a_time() { studies::THESIS_OAT } else { studies::THESIS_FACTORIAL };
    Some(format!("B read with the listing's own parentheses ({study}): {} ({})", num(c.thesis), pct(c.thesis_diff())))
}

/// Only the listing with B's rear sign flipped reproduces the cell.
fn only_flipped_within(_: &Evidence, c: &Cell) -> Option<String> {
    (within(c.published, c.flipped) && !within(c.published, c.thesis))
        .then(|| "B with its rear sign flipped matches; the listing as printed does not".into())
}

/// A coefficient listed in `suspected_errata.csv` whose suspected value a reading reproduces.
fn suspected_erratum(e: &Evidence, c: &Cell) -> Option<String> {
    let Item::Coefficient(term) = &c.item else { return None };
    let erratum = e
        .published
        .errata
        .iter()
        .find(|x| x.table() == Some(c.source) && x.response == c.response && x.item == *term)?;
    let suspected: f64 = erratum.suspected_value.parse().ok()?;
    [c.flipped, c.thesis].iter().flatten().any(|v| within(suspected, Some(*v))).then(|| {
        format!(
            "suspected misprint ({} confidence, data/published/grau2002/suspected_errata.csv): printed {}, read {}; the reproduction gives {} ({} against the corrected reading)",
            erratum.confidence,
            erratum.printed_value,
            erratum.suspected_value,
            num(c.thesis),
            pct(diff_pct(suspected, c.thesis))
        )
    })
}

/// A Table 5.1 S.F. slope: S.F. varied through the CG height (track held) against through the
/// track, under both readings (exp-sf-via-height-*).
fn sf_via_height(e: &Evidence, c: &Cell) -> Option<String> {
    if c.item != Item::Slope(Param::StabilityFactor) {
        return None;
    }
    let h = |f: &Fits| cons::table_5_1(f, e.vehicle, c.response, Param::CgHeightM, false);
    let sign = |v: Option<f64>| {
        if v.is_some_and(|v| v.signum() == c.published.signum()) {
            "as published"
        } else {
            "opposite"
        }
    };
    let (flipped_h, thesis_h) = (h(&e.src.sf_height_flipped_oat), h(&e.src.sf_height_oat));
    Some(format!(
        "S.F. through the CG height with the track held: {} with B's rear sign flipped (exp-sf-via-height-flipped-b-oat, sign {}), {} under the listing as printed (exp-sf-via-height-oat, sign {}); through the track: {} / {} (signs {} / {}). Only the listing's parentheses with the track varied carry the published sign and size together; the size gap that remains is unexplained",
        num(flipped_h),
        sign(flipped_h),
        num(thesis_h),
        sign(thesis_h),
        num(c.flipped),
        num(c.thesis),
        sign(c.flipped),
        sign(c.thesis),
    ))
}

/// A Table 5.1 b slope decided by the run at the edge of stability, b = −15 % (exp-b-without-edge,
/// exp-b-whole-run-peaks).
fn b_at_edge_of_stability(e: &Evidence, c: &Cell) -> Option<String> {
    if c.item != Item::Slope(Param::CgToRearAxleM) {
        return None;
    }
    e.b_edge(c)
}

/// y7's b and m cells, whose points the dissertation calls "excessive scatter" (§6.2) and the
/// listing scatters too (r² below 0.5).
fn scattered_data(e: &Evidence, c: &Cell) -> Option<String> {
    let param = c.item.param().filter(|p| matches!(p, Param::CgToRearAxleM | Param::MassKg))?;
    if c.response != Response::PeakToSteadyVy {
        return None;
    }
    let r2 = cons::table_5_1(&e.src.thesis_oat, e.vehicle, c.response, param, true);
    r2.is_some_and(|r| r < 0.5).then(|| {
        format!(
            "scattered data: the dissertation reports \"excessive scatter\" here (§6.2, Figures 5.31–5.32) and the reproduction's points scatter too (r² {}); a slope or r² of such points is not determined by the data",
            num(r2)
        )
    })
}

/// A medium-car Table 5.1 cell tested three ways (`consistency`): its spread over the listing's
/// variants; for an r², the scatter per run it needs against what Table 5.2 allows; for a slope,
/// its tie to Table 5.2's coefficient of the same parameter.
fn beyond_both_readings(e: &Evidence, c: &Cell) -> Option<String> {
    let (param, r2) = match c.item {
        Item::Slope(p) => (p, false),
        Item::RSquared(p) => (p, true),
        _ => return None,
    };
    if e.vehicle != "medium" {
        return None;
    }
    let variants = e.variants();
    let (lo, hi, all) = cons::cell_spread(&variants, e.vehicle, c.response, param, r2)?;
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
    let y = c.response.symbol().unwrap_or(c.response.name());
    let tested = if r2 { e.scatter_test(c, param, y, &span) } else { e.table_5_2_tie(c, param, y, &variants, &span) };
    Some(tested.unwrap_or_else(|| format!("unexplained: {span}")))
}

/// A coefficient the printed factorial does not tell from 0 (|t| < 2).
fn not_significant_coefficient(e: &Evidence, c: &Cell) -> Option<String> {
    let t = e.printed_t(e.judged_row(c)?).filter(|t| *t < 2.0)?;
    Some(format!(
        "not significantly different from 0 in the reproduction (|t| = {}): the printed value is noise",
        sig(t, 2)
    ))
}

/// A coefficient published at round-off (|value| < 1e-12).
fn round_off_coefficient(e: &Evidence, c: &Cell) -> Option<String> {
    let row = e.judged_row(c)?;
    (row.coefficient.abs() < 1e-12)
        .then(|| format!("the published value {} is at round-off: the regression puts it at 0", row.coefficient))
}

/// Tables 5.2 and 5.4's regressions of y3, y5 and y6, noisier as published than under any
/// treatment of the runs without a time (exp-table-5.2-sentinel-100, exp-table-5.2-missing-zero).
fn time_response_regression(e: &Evidence, c: &Cell) -> Option<String> {
    let time = matches!(c.response, Response::RiseTimeVy | Response::PeakTimeVy | Response::PeakTimeYawRate);
    (time && matches!(c.source, Source::Table5_2 | Source::Table5_4)).then(|| {
        format!(
            "the published time-response regression is noisier than any reproduction: R² as published {}, latdyn (runs without a value left out) {}, the printed code's sentinel 100 kept (exp-table-5.2-sentinel-100) {}, missing read as 0 (exp-table-5.2-missing-zero) {}; none reproduces it: unexplained",
            num(e.published_r2(c)),
            num(e.experiment_r2("table-5.2", c.response)),
            num(e.experiment_r2("exp-table-5.2-sentinel-100", c.response)),
            num(e.experiment_r2("exp-table-5.2-missing-zero", c.response)),
        )
    })
}

/// Table 5.3, fitted on the 49 runs with S.F. and krs nominal (exp-table-5.3-all-runs gives all 2,401).
fn table_5_3_on_49_runs(e: &Evidence, c: &Cell) -> Option<String> {
    (c.source == Source::Table5_3).then(|| {
        format!(
            "Table 5.3 on the 49 runs with S.F. and krs nominal (its F and R² imply n = 49); over all 2,401 runs (exp-table-5.3-all-runs) R² would be {}: the remaining gap is unexplained",
            num(e.experiment_r2("exp-table-5.3-all-runs", c.response))
        )
    })
}

/// Every other cell: unexplained, with both differences.
fn unexplained(_: &Evidence, c: &Cell) -> Option<String> {
    Some(format!(
        "unexplained: neither reading of the listing comes within {THRESHOLD_PCT} % ({}, {})",
        pct(c.flipped_diff()),
        pct(c.thesis_diff())
    ))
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

/// Half a unit in the last printed digit of a published number (its shortest decimal form).
fn half_unit(x: f64) -> f64 {
    let e = format!("{x:e}");
    let (mantissa, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    0.5 * 10f64.powi(exp.parse::<i32>().unwrap_or(0) - decimals)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::published::Erratum;
    use latdyn_analysis::fitted::TermRow;

    /// A model row with only its keys set.
    fn model(id: i64, analysis: &str, vehicle: &str, response: Response, param: Option<Param>) -> ModelRow {
        ModelRow {
            model_id: id,
            analysis: analysis.into(),
            kind: "linear".into(),
            response: response.name().into(),
            vehicle: vehicle.into(),
            parameter: param.map(|p| p.name().into()),
            n_obs: None,
            df_resid: None,
            r_squared: None,
            residual_std_error: None,
            f_statistic: None,
            slope: None,
            semi_log_a: None,
            semi_log_k: None,
            nominal_response: None,
            notes: String::new(),
        }
    }

    /// One medium-car Table 5.1 fit with its slope and r².
    fn oat(response: Response, param: Param, slope: f64, r2: Option<f64>) -> Fits {
        let m =
            ModelRow { slope: Some(slope), r_squared: r2, ..model(1, "table-5.1", "medium", response, Some(param)) };
        Fits { models: vec![m], terms: Vec::new() }
    }

    /// One medium-car factorial fit of `analysis` with its R² and one term's estimate and t.
    fn factorial(analysis: &str, response: Response, r2: f64, term: &str, estimate: f64, t: f64) -> Fits {
        let m = ModelRow { r_squared: Some(r2), ..model(7, analysis, "medium", response, None) };
        let term =
            TermRow { model_id: 7, term: term.into(), estimate: Some(estimate), std_error: None, t_value: Some(t) };
        Fits { models: vec![m], terms: vec![term] }
    }

    fn coefficient_row(source: Source, response: Response, term: &str, coefficient: f64) -> CoefficientRow {
        CoefficientRow {
            source,
            page: 64,
            response,
            term: term.into(),
            coefficient,
            f_statistic: 100.0,
            r_squared: 0.1081,
            printed: String::new(),
            interpretation: String::new(),
        }
    }

    fn cell(source: Source, response: Response, item: Item, published: f64, flipped: f64, thesis: f64) -> Cell {
        Cell {
            source,
            page: 63,
            response,
            item,
            published,
            flipped: Some(flipped),
            thesis: Some(thesis),
            explanation: String::new(),
        }
    }

    /// `rule` on `c` with the medium car as Table 5.1's vehicle.
    fn apply(rule: Rule, published: &Published, src: &Sources, c: &Cell) -> Option<String> {
        rule(&Evidence::new(published, src, "medium"), c)
    }

    /// Regression: the S.F. cells once found no parameter, so Table 5.1's "0 0*" S.F. row of y6
    /// was reported as not flat.
    #[test]
    fn published_zero_reads_each_reading_s_horizontal_line_s_f_included() {
        let (y6, sf) = (Response::PeakTimeYawRate, Param::StabilityFactor);
        let zero = cell(Source::Table5_1, y6, Item::RSquared(sf), 0.0, 0.3, 0.0);
        let flat =
            Sources { flipped_oat: oat(y6, sf, 1e-12, None), thesis_oat: oat(y6, sf, 0.0, None), ..Default::default() };
        let text = apply(published_zero, &Published::default(), &flat, &zero).unwrap();
        assert!(text.contains("both reproductions are horizontal lines"), "{text}");
        let tilted =
            Sources { flipped_oat: oat(y6, sf, 0.3, None), thesis_oat: oat(y6, sf, 0.0, None), ..Default::default() };
        let text = apply(published_zero, &Published::default(), &tilted, &zero).unwrap();
        assert!(text.contains("flipped-b-oat) does not (0.3000)"), "{text}");
        let nonzero = Cell { published: 0.1, ..zero };
        assert_eq!(apply(published_zero, &Published::default(), &flat, &nonzero), None);
    }

    #[test]
    fn both_within_gives_no_explanation() {
        let (p, s) = (Published::default(), Sources::default());
        let c = cell(Source::Table5_2, Response::SteadyVy, Item::F, 100.0, 105.0, 91.0);
        assert_eq!(apply(both_within, &p, &s, &c), Some(String::new()));
        assert_eq!(apply(both_within, &p, &s, &Cell { flipped: Some(111.0), ..c }), None);
    }

    #[test]
    fn only_listing_within_names_the_study_the_cell_comes_from() {
        let (p, s) = (Published::default(), Sources::default());
        let c = cell(Source::Table5_1, Response::SteadyVy, Item::Slope(Param::MassKg), 1.0, -1.0, 1.05);
        assert_eq!(
            apply(only_listing_within, &p, &s, &c).as_deref(),
            Some("B read with the listing's own parentheses (oat): 1.050 (+5.0 %)")
        );
        let eq = Cell { source: Source::Eq(1), item: Item::K, ..c.clone() };
        assert!(apply(only_listing_within, &p, &s, &eq).unwrap().contains("(oat)"));
        let fit = Cell { source: Source::Table5_4, item: Item::R2, ..c.clone() };
        assert!(apply(only_listing_within, &p, &s, &fit).unwrap().contains("(factorial)"));
        assert_eq!(apply(only_listing_within, &p, &s, &Cell { flipped: Some(1.0), ..c }), None);
    }

    #[test]
    fn only_flipped_within_when_the_listing_as_printed_misses() {
        let (p, s) = (Published::default(), Sources::default());
        let c = cell(Source::Table5_2, Response::SteadyVy, Item::R2, 0.5, 0.52, 0.9);
        assert_eq!(
            apply(only_flipped_within, &p, &s, &c).as_deref(),
            Some("B with its rear sign flipped matches; the listing as printed does not")
        );
        assert_eq!(apply(only_flipped_within, &p, &s, &Cell { thesis: Some(0.5), ..c }), None);
    }

    #[test]
    fn suspected_erratum_when_a_reading_gives_the_suspected_value() {
        let erratum = |source: &str| Erratum {
            source: source.into(),
            page: 66,
            response: Response::PeakTimeVy,
            item: "intercept".into(),
            printed_value: "2.01".into(),
            suspected_value: "-2.01".into(),
            confidence: "high".into(),
            evidence: String::new(),
        };
        let p = Published { errata: vec![erratum("text p.72"), erratum("Table 5.4")], ..Default::default() };
        let s = Sources::default();
        let c = cell(Source::Table5_4, Response::PeakTimeVy, Item::Coefficient("intercept".into()), 2.01, 5.0, -2.0);
        assert_eq!(
            apply(suspected_erratum, &p, &s, &c).as_deref(),
            Some("suspected misprint (high confidence, data/published/grau2002/suspected_errata.csv): printed 2.01, read -2.01; the reproduction gives -2.000 (+0.5 % against the corrected reading)")
        );
        assert_eq!(apply(suspected_erratum, &p, &s, &Cell { source: Source::Table5_2, ..c.clone() }), None);
        assert_eq!(apply(suspected_erratum, &p, &s, &Cell { thesis: Some(2.0), ..c }), None);
    }

    #[test]
    fn sf_via_height_compares_the_height_grid_with_the_track_grid() {
        let (y1, sf) = (Response::SteadyVy, Param::StabilityFactor);
        let s = Sources {
            sf_height_flipped_oat: oat(y1, Param::CgHeightM, -0.5, None),
            sf_height_oat: oat(y1, Param::CgHeightM, 0.5, None),
            ..Default::default()
        };
        let p = Published::default();
        let c = cell(Source::Table5_1, y1, Item::Slope(sf), 1.0, -2.0, 3.0);
        let text = apply(sf_via_height, &p, &s, &c).unwrap();
        assert!(text.starts_with("S.F. through the CG height with the track held: -0.5000 with B's rear sign flipped (exp-sf-via-height-flipped-b-oat, sign opposite), 0.5000 under the listing as printed (exp-sf-via-height-oat, sign as published); through the track: -2.000 / 3.000 (signs opposite / as published)."), "{text}");
        assert_eq!(apply(sf_via_height, &p, &s, &Cell { item: Item::RSquared(sf), ..c }), None);
    }

    #[test]
    fn b_at_edge_of_stability_with_and_without_the_edge_run_and_over_the_whole_run() {
        let (y5, b) = (Response::PeakTimeVy, Param::CgToRearAxleM);
        let s = |without: f64, whole: f64| Sources {
            b_without_edge: oat(y5, b, without, None),
            b_whole_run: oat(y5, b, whole, Some(0.9)),
            ..Default::default()
        };
        let p = Published::default();
        let c = cell(Source::Table5_1, y5, Item::Slope(b), 1.5, 4.0, 2.0);
        let between = apply(b_at_edge_of_stability, &p, &s(1.0, 3.0), &c).unwrap();
        assert!(between.starts_with("decided by the one run at the edge of stability, b = −15 % (§4.3): with it 2.000, without it 1.000 (exp-b-without-edge)"), "{between}");
        let window = apply(b_at_edge_of_stability, &p, &s(2.5, 1.65), &c).unwrap();
        assert!(window.contains("(exp-b-whole-run-peaks) the slope is 1.650 (+10.0 %) with r² 0.9000"), "{window}");
        assert_eq!(apply(b_at_edge_of_stability, &p, &s(2.5, 3.0), &c), None);
        assert_eq!(
            apply(b_at_edge_of_stability, &p, &s(1.0, 3.0), &Cell { item: Item::Slope(Param::MassKg), ..c }),
            None
        );
    }

    #[test]
    fn scattered_data_for_y7_s_b_and_m_cells_whose_points_scatter() {
        let (y7, m) = (Response::PeakToSteadyVy, Param::MassKg);
        let p = Published::default();
        let c = cell(Source::Table5_1, y7, Item::RSquared(m), 0.8, 0.2, 0.3);
        let scattered = Sources { thesis_oat: oat(y7, m, 0.1, Some(0.3)), ..Default::default() };
        assert!(apply(scattered_data, &p, &scattered, &c).unwrap().contains("scatter too (r² 0.3000)"));
        let tight = Sources { thesis_oat: oat(y7, m, 0.1, Some(0.7)), ..Default::default() };
        assert_eq!(apply(scattered_data, &p, &tight, &c), None);
        let y8 = Response::PeakToSteadyYawRate;
        let other = Sources { thesis_oat: oat(y8, m, 0.1, Some(0.3)), ..Default::default() };
        assert_eq!(apply(scattered_data, &p, &other, &Cell { response: y8, ..c }), None);
    }

    /// The slope path (the tie to Table 5.2); the r² path's scatter test needs the runs.
    #[test]
    fn beyond_both_readings_ties_a_slope_to_table_5_2_over_the_variants() {
        let (y1, m) = (Response::SteadyVy, Param::MassKg);
        let s = Sources {
            thesis_oat: oat(y1, m, 1.0, Some(0.9)),
            flipped_oat: oat(y1, m, 2.0, Some(0.9)),
            thesis_factorial: factorial("table-5.2", y1, 0.7, "mass_kg", 0.5, 10.0),
            flipped_factorial: factorial("table-5.2", y1, 0.7, "mass_kg", 0.8, 10.0),
            ..Default::default()
        };
        let span = "the 2 variants of the listing (both readings; step 0.625 ms, step 5 ms, Magic Formula tire, classic RK4: exp-variant-*) give 1.000 to 2.000";
        let c = cell(Source::Table5_1, y1, Item::Slope(m), 5.0, 2.0, 1.0);
        assert_eq!(apply(beyond_both_readings, &Published::default(), &s, &c), Some(format!("unexplained: {span}")));
        // ratios 2 and 2.5, so Table 5.2's 0.5 (± half a unit, 0.05) puts the slope at 0.875 to 1.375
        let p = Published {
            coefficients: vec![coefficient_row(Source::Table5_2, y1, "mass_kg", 0.5)],
            ..Default::default()
        };
        let outside = apply(beyond_both_readings, &p, &s, &c).unwrap();
        assert!(outside.starts_with(&format!("{NOT_REPRODUCIBLE} together with Table 5.2: over the variants this slope is 2.000 to 2.500 times Table 5.2's m coefficient of y1, so the published coefficient 0.5000 (latdyn 0.5000, +0.0 %) puts it at 0.8750 to 1.375")), "{outside}");
        assert!(outside.ends_with(span), "{outside}");
        let inside = apply(beyond_both_readings, &p, &s, &Cell { published: 1.3, ..c.clone() }).unwrap();
        assert!(inside.starts_with("unexplained by the listing, but consistent with Table 5.2:"), "{inside}");
        assert_eq!(beyond_both_readings(&Evidence::new(&p, &s, "small"), &c), None);
        assert_eq!(apply(beyond_both_readings, &p, &s, &Cell { source: Source::Table5_2, item: Item::F, ..c }), None);
    }

    #[test]
    fn not_significant_coefficient_below_t_2_in_the_printed_factorial() {
        let y1 = Response::SteadyVy;
        let p = Published {
            coefficients: vec![coefficient_row(Source::Table5_2, y1, "mass_kg", 1e-4)],
            ..Default::default()
        };
        let c = cell(Source::Table5_2, y1, Item::Coefficient("mass_kg".into()), 1e-4, 3e-4, 5e-4);
        let noise =
            Sources { thesis_factorial: factorial("table-5.2", y1, 0.7, "mass_kg", 5e-4, -0.5), ..Default::default() };
        assert_eq!(
            apply(not_significant_coefficient, &p, &noise, &c).as_deref(),
            Some("not significantly different from 0 in the reproduction (|t| = 0.50): the printed value is noise")
        );
        let clear =
            Sources { thesis_factorial: factorial("table-5.2", y1, 0.7, "mass_kg", 5e-4, 8.0), ..Default::default() };
        assert_eq!(apply(not_significant_coefficient, &p, &clear, &c), None);
        assert_eq!(apply(not_significant_coefficient, &p, &noise, &Cell { source: Source::Table5_4, ..c }), None);
    }

    /// Regression: the old label-suffix match judged a cross product by its last factor's main
    /// effect (`m·Iz` by `Iz`'s |t| and published value), so Table 5.4's cross products got
    /// their explanation from another row.
    #[test]
    fn a_cross_product_is_judged_by_its_own_row_not_by_its_last_factors() {
        let y1 = Response::SteadyVy;
        let cross = "mass_kg:yaw_inertia_kgm2";
        let p = Published {
            coefficients: vec![
                coefficient_row(Source::Table5_4, y1, "yaw_inertia_kgm2", 1e-4),
                coefficient_row(Source::Table5_4, y1, cross, 2e-8),
            ],
            ..Default::default()
        };
        let c = cell(Source::Table5_4, y1, Item::Coefficient(cross.into()), 2e-8, 3e-8, 5e-8);
        let src = Sources::default();
        let e = Evidence::new(&p, &src, "medium");
        assert_eq!(e.judged_row(&c).map(|r| r.term.as_str()), Some(cross));
    }

    #[test]
    fn round_off_coefficient_below_1e_12() {
        let y2 = Response::SteadyYawRate;
        let term = "yaw_inertia_kgm2";
        let p = Published {
            coefficients: vec![coefficient_row(Source::Table5_4, y2, term, -9.91e-17)],
            ..Default::default()
        };
        let c = cell(Source::Table5_4, y2, Item::Coefficient(term.into()), -9.91e-17, 1e-9, 2e-9);
        let s = Sources::default();
        assert_eq!(
            apply(round_off_coefficient, &p, &s, &c),
            Some(format!("the published value {} is at round-off: the regression puts it at 0", -9.91e-17))
        );
        let p =
            Published { coefficients: vec![coefficient_row(Source::Table5_4, y2, term, 0.3)], ..Default::default() };
        assert_eq!(apply(round_off_coefficient, &p, &s, &Cell { published: 0.3, ..c }), None);
    }

    #[test]
    fn time_response_regression_for_y3_y5_y6_of_tables_5_2_and_5_4() {
        let y5 = Response::PeakTimeVy;
        let p = Published {
            coefficients: vec![coefficient_row(Source::Table5_2, y5, "intercept", 0.4)],
            ..Default::default()
        };
        let mut fits = factorial("table-5.2", y5, 0.5, "intercept", 0.4, 9.0);
        for (id, analysis, r2) in [(8, "exp-table-5.2-sentinel-100", 0.2), (9, "exp-table-5.2-missing-zero", 0.3)] {
            fits.models.push(ModelRow { r_squared: Some(r2), ..model(id, analysis, "medium", y5, None) });
        }
        let s = Sources { thesis_factorial: fits, ..Default::default() };
        let c = cell(Source::Table5_4, y5, Item::R2, 0.1081, 0.6, 0.5);
        assert_eq!(
            apply(time_response_regression, &p, &s, &c).as_deref(),
            Some("the published time-response regression is noisier than any reproduction: R² as published 0.1081, latdyn (runs without a value left out) 0.5000, the printed code's sentinel 100 kept (exp-table-5.2-sentinel-100) 0.2000, missing read as 0 (exp-table-5.2-missing-zero) 0.3000; none reproduces it: unexplained")
        );
        assert_eq!(apply(time_response_regression, &p, &s, &Cell { source: Source::Table5_3, ..c.clone() }), None);
        assert_eq!(apply(time_response_regression, &p, &s, &Cell { response: Response::RiseTimeYawRate, ..c }), None);
    }

    #[test]
    fn table_5_3_on_49_runs_against_all_runs() {
        let y3 = Response::RiseTimeVy;
        let s = Sources {
            thesis_factorial: factorial("exp-table-5.3-all-runs", y3, 0.4, "intercept", 0.3, 9.0),
            ..Default::default()
        };
        let p = Published::default();
        let c = cell(Source::Table5_3, y3, Item::R2, 0.8988, 0.5, 0.6);
        assert!(apply(table_5_3_on_49_runs, &p, &s, &c)
            .unwrap()
            .contains("(exp-table-5.3-all-runs) R² would be 0.4000:"));
        assert_eq!(apply(table_5_3_on_49_runs, &p, &s, &Cell { source: Source::Table5_2, ..c }), None);
    }

    #[test]
    fn unexplained_gives_both_differences() {
        let c = cell(Source::Table5_4, Response::SteadyVy, Item::F, 100.0, 200.0, 50.0);
        assert_eq!(
            apply(unexplained, &Published::default(), &Sources::default(), &c).as_deref(),
            Some("unexplained: neither reading of the listing comes within 10 % (+100.0 %, -50.0 %)")
        );
    }

    #[test]
    fn the_first_rule_that_applies_wins() {
        let y5 = Response::PeakTimeVy;
        let c = cell(Source::Table5_3, y5, Item::F, 100.0, 200.0, 300.0);
        let e = |p, s| Evidence::new(p, s, "medium").explain(&c);
        let (p, s) = (Published::default(), Sources::default());
        assert!(e(&p, &s).starts_with("Table 5.3 on the 49 runs"));
        let within = Cell { thesis: Some(101.0), flipped: Some(99.0), ..c.clone() };
        assert_eq!(Evidence::new(&p, &s, "medium").explain(&within), "");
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

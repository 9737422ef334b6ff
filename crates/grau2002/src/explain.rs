//! The explanation of each published cell's difference from its reproductions: a list of rules,
//! tried in order, each backed by an experiment of `studies/grau2002/`; the first that applies
//! gives the explanation.

use crate::consistency::{self as cons, VariantFits};
use crate::published::{CoefficientRow, Published};
use crate::scatter::{self, chance_within};
use crate::sources::{Sources, Table53Runs};
use crate::vocabulary::{
    analyses, diff_pct, figure_number, half_unit, num, pct, percent, signed, studies, symbol, within, Cell, Item,
    Source, FACTORIAL_TERMS, MISSING_ZERO, NOT_REPRODUCIBLE, OAT_PARAMS, RESPONSES, RULED_OUT_BELOW, SCATTER_DRAWS,
    SENTINEL, SUSPECTED_MISPRINT, THRESHOLD_PCT, UNEXPLAINED_TIME_RESPONSES, VARIANTS,
};
use latdyn_analysis::{Fits, ModelKind, ModelRow};
use latdyn_core::Named;
use latdyn_model::THESIS_WINDOW_S;
use latdyn_model::{Param, Response, RunStatus};
use latdyn_report::sig;

/// The seed of the scatter tests' noisy copies.
const SCATTER_SEED: u64 = 2002;

/// |t| below which the printed factorial does not tell a coefficient from 0.
const SIGNIFICANT_T: f64 = 2.0;

/// The response whose one-at-a-time points the dissertation calls "excessive scatter" (§6.2), and
/// the parameters of those points.
const SCATTERED: (Response, [Param; 2]) = (Response::PeakToSteadyVy, [Param::CgToRearAxleM, Param::MassKg]);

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
        self.src.thesis_factorial.model(table.analysis(), "medium", response, None)
    }

    /// |t| of a coefficient in the printed factorial.
    fn printed_t(&self, row: &CoefficientRow) -> Option<f64> {
        let m = self.printed_model(row.source, row.response)?;
        self.src.thesis_factorial.term(m, &row.term).and_then(|t| t.t_value).map(f64::abs)
    }

    /// R² of an experiment block of the printed factorial for a response.
    fn experiment_r2(&self, analysis: &str, response: Response) -> Option<f64> {
        self.src.thesis_factorial.model(analysis, "medium", response, None).and_then(|m| m.r_squared)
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
        let edge = self.src.b_edge?;
        let without = cons::table_5_1(&self.src.b_without_edge, self.vehicle, c.response, b, false)?;
        let whole = cons::table_5_1(&self.src.b_whole_run, self.vehicle, c.response, b, false)?;
        let between = (with.min(without)..=with.max(without)).contains(&c.published);
        let closer = (whole - c.published).abs() < (with - c.published).abs();
        let at = signed(edge.variation_pct);
        if closer && !between {
            let r2 = cons::table_5_1(&self.src.b_whole_run, self.vehicle, c.response, b, true);
            return Some(format!(
                "the printed code's {THESIS_WINDOW_S} s window misses the peak of the b = {at} % run (it comes at {} s); searched over the whole run ({}) the slope is {} ({}) with r² {}: the dissertation had a peak time for that run",
                edge.peak_time_vy_s.map_or_else(|| "–".into(), |t| sig(t, 3)),
                studies::B_WHOLE_RUN,
                num(Some(whole)),
                pct(diff_pct(c.published, Some(whole))),
                num(r2)
            ));
        }
        between.then(|| {
            format!(
                "decided by the one run at the edge of stability, b = {at} % (§4.3): with it {}, without it {} ({}); the published value lies between, so the dissertation's {at} % response differed from the reproduction's, by an amount the reproduction cannot pin down",
                num(Some(with)),
                num(Some(without)),
                studies::B_WITHOUT_EDGE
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
        let model = self.src.thesis_oat.model(Source::Table5_1.analysis(), "medium", c.response, Some(param))?;
        let mean_sq =
            cons::oat_mean_sq(&self.src.thesis_oat_runs, c.response, param, model.kind == ModelKind::SemiLog)?;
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
        let ours = self.experiment_r2(Source::Table5_2.analysis(), c.response)?;
        let d = (published - ours).abs().max(half_unit(published));
        let chance = chance_within(mean, sd, published, d);
        let sigma_pct = format!("{} %", sig(100.0 * sigma, 2));
        let spread = format!("{} ± {}", sig(mean, 4), sig(sd, 2));
        if chance < RULED_OUT_BELOW {
            return Some(format!(
                "{NOT_REPRODUCIBLE}: {span}; the published r² needs every run to scatter σ = {sigma_pct} about the listing's values, and with scatter that large Table 5.2's R² of {y} would be {spread} ({SCATTER_DRAWS} noisy copies of {}), so the chance that it lands within {} of the published {} as the listing's own {} does is {}: the dissertation's {}-variation runs differ from the listing's by more than numerical noise, in a way no experiment here identifies",
                studies::THESIS_FACTORIAL,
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
        let rows: Vec<usize> =
            (0..runs.len()).filter(|&i| values[i].is_some() && runs.status[i] == RunStatus::Ok).collect();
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
        self.printed_t(row).filter(|t| *t >= SIGNIFICANT_T)?;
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
    let m = fits.model(Source::Table5_1.analysis(), vehicle, response, Some(param))?;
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
            "{SUSPECTED_MISPRINT} ({} confidence, data/published/grau2002/suspected_errata.csv): printed {}, read {}; the reproduction gives {} ({} against the corrected reading)",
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
    let (response, params) = SCATTERED;
    let param = c.item.param().filter(|p| params.contains(p))?;
    if c.response != response {
        return None;
    }
    let r2 = cons::table_5_1(&e.src.thesis_oat, e.vehicle, c.response, param, true);
    let r = RESPONSES.iter().position(|x| *x == response)?;
    let figures: Vec<String> = params
        .iter()
        .filter_map(|p| OAT_PARAMS.iter().position(|q| q == p))
        .map(|p| format!("5.{}", figure_number(r, p)))
        .collect();
    r2.is_some_and(|r| r < 0.5).then(|| {
        format!(
            "scattered data: the dissertation reports \"excessive scatter\" here (§6.2, Figures {}) and the reproduction's points scatter too (r² {}); a slope or r² of such points is not determined by the data",
            figures.join("–"),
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
    let y = symbol(c.response);
    let tested = if r2 { e.scatter_test(c, param, y, &span) } else { e.table_5_2_tie(c, param, y, &variants, &span) };
    Some(tested.unwrap_or_else(|| format!("unexplained: {span}")))
}

/// A coefficient the printed factorial does not tell from 0 (|t| < 2).
fn not_significant_coefficient(e: &Evidence, c: &Cell) -> Option<String> {
    let t = e.printed_t(e.judged_row(c)?).filter(|t| *t < SIGNIFICANT_T)?;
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
    let time = UNEXPLAINED_TIME_RESPONSES.contains(&c.response);
    (time && matches!(c.source, Source::Table5_2 | Source::Table5_4)).then(|| {
        format!(
            "the published time-response regression is noisier than any reproduction: R² as published {}, latdyn (runs without a value left out) {}, the printed code's sentinel {SENTINEL} kept ({}) {}, missing read as {MISSING_ZERO} ({}) {}; none reproduces it: unexplained",
            num(e.published_r2(c)),
            num(e.experiment_r2(Source::Table5_2.analysis(), c.response)),
            analyses::SENTINEL,
            num(e.experiment_r2(analyses::SENTINEL, c.response)),
            analyses::MISSING_ZERO,
            num(e.experiment_r2(analyses::MISSING_ZERO, c.response)),
        )
    })
}

/// Table 5.3, fitted on the 49 runs with S.F. and krs nominal (exp-table-5.3-all-runs gives all 2,401).
fn table_5_3_on_49_runs(e: &Evidence, c: &Cell) -> Option<String> {
    (c.source == Source::Table5_3).then(|| {
        let runs = Table53Runs::new(e.published, e.src);
        format!(
            "Table 5.3 on the {} runs with S.F. and krs nominal (its F and R² imply n = {}); over all {} runs ({}) R² would be {}: the remaining gap is unexplained",
            runs.fitted,
            runs.implied,
            runs.all,
            analyses::TABLE_5_3_ALL_RUNS,
            num(e.experiment_r2(analyses::TABLE_5_3_ALL_RUNS, c.response))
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

#[cfg(test)]
mod tests;

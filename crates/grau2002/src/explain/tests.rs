//! The rules of `explain`, one by one, on hand-made fits.

use super::*;
use crate::published::Erratum;
use crate::sources::EdgeRun;
use latdyn_analysis::TermRow;

/// A model row with only its keys set.
fn model(id: i64, analysis: &str, vehicle: &str, response: Response, param: Option<Param>) -> ModelRow {
    ModelRow {
        model_id: id,
        analysis: analysis.into(),
        kind: if param.is_some() { ModelKind::Simple } else { ModelKind::Multiple },
        response,
        vehicle: vehicle.into(),
        parameter: param,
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
    let m = ModelRow { slope: Some(slope), r_squared: r2, ..model(1, "table-5.1", "medium", response, Some(param)) };
    Fits { models: vec![m], terms: Vec::new() }
}

/// One medium-car factorial fit of `analysis` with its R² and one term's estimate and t.
fn factorial(analysis: &str, response: Response, r2: f64, term: &str, estimate: f64, t: f64) -> Fits {
    let m = ModelRow { r_squared: Some(r2), ..model(7, analysis, "medium", response, None) };
    let term = TermRow { model_id: 7, term: term.into(), estimate: Some(estimate), std_error: None, t_value: Some(t) };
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
        confidence: crate::published::Confidence::High,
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
        b_edge: Some(EdgeRun { variation_pct: -12.0, peak_time_vy_s: Some(2.66875) }),
        ..Default::default()
    };
    let p = Published::default();
    let c = cell(Source::Table5_1, y5, Item::Slope(b), 1.5, 4.0, 2.0);
    let between = apply(b_at_edge_of_stability, &p, &s(1.0, 3.0), &c).unwrap();
    assert!(between.starts_with("decided by the one run at the edge of stability, b = −12 % (§4.3): with it 2.000, without it 1.000 (exp-b-without-edge)"), "{between}");
    let window = apply(b_at_edge_of_stability, &p, &s(2.5, 1.65), &c).unwrap();
    assert!(
        window
            .starts_with("the printed code's 2.5 s window misses the peak of the b = −12 % run (it comes at 2.67 s);"),
        "{window}"
    );
    assert!(window.contains("(exp-b-whole-run-peaks) the slope is 1.650 (+10.0 %) with r² 0.9000"), "{window}");
    let no_edge_run = Sources { b_edge: None, ..s(1.0, 3.0) };
    assert_eq!(apply(b_at_edge_of_stability, &p, &no_edge_run, &c), None);
    assert_eq!(apply(b_at_edge_of_stability, &p, &s(2.5, 3.0), &c), None);
    assert_eq!(apply(b_at_edge_of_stability, &p, &s(1.0, 3.0), &Cell { item: Item::Slope(Param::MassKg), ..c }), None);
}

#[test]
fn scattered_data_for_y7_s_b_and_m_cells_whose_points_scatter() {
    let (y7, m) = (Response::PeakToSteadyVy, Param::MassKg);
    let p = Published::default();
    let c = cell(Source::Table5_1, y7, Item::RSquared(m), 0.8, 0.2, 0.3);
    let scattered = Sources { thesis_oat: oat(y7, m, 0.1, Some(0.3)), ..Default::default() };
    let text = apply(scattered_data, &p, &scattered, &c).unwrap();
    assert!(text.contains("(§6.2, Figures 5.31–5.32) and the reproduction's points scatter too (r² 0.3000)"), "{text}");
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
    let p =
        Published { coefficients: vec![coefficient_row(Source::Table5_2, y1, "mass_kg", 0.5)], ..Default::default() };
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
    let p =
        Published { coefficients: vec![coefficient_row(Source::Table5_2, y1, "mass_kg", 1e-4)], ..Default::default() };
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
    let p =
        Published { coefficients: vec![coefficient_row(Source::Table5_4, y2, term, -9.91e-17)], ..Default::default() };
    let c = cell(Source::Table5_4, y2, Item::Coefficient(term.into()), -9.91e-17, 1e-9, 2e-9);
    let s = Sources::default();
    assert_eq!(
        apply(round_off_coefficient, &p, &s, &c),
        Some(format!("the published value {} is at round-off: the regression puts it at 0", -9.91e-17))
    );
    let p = Published { coefficients: vec![coefficient_row(Source::Table5_4, y2, term, 0.3)], ..Default::default() };
    assert_eq!(apply(round_off_coefficient, &p, &s, &Cell { published: 0.3, ..c }), None);
}

#[test]
fn time_response_regression_for_y3_y5_y6_of_tables_5_2_and_5_4() {
    let y5 = Response::PeakTimeVy;
    let p =
        Published { coefficients: vec![coefficient_row(Source::Table5_2, y5, "intercept", 0.4)], ..Default::default() };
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
    let mut fits = factorial("exp-table-5.3-all-runs", y3, 0.4, "intercept", 0.3, 9.0);
    fits.models.push(ModelRow { n_obs: Some(49), ..model(8, "table-5.3", "medium", y3, None) });
    let s = Sources { thesis_factorial: fits, ..Default::default() };
    // F = 204.2 and R² = 0.8988 of two terms imply n = 3 + 204.2·2·0.1012/0.8988 = 48.98
    let row = |term| CoefficientRow {
        f_statistic: 204.2,
        r_squared: 0.8988,
        ..coefficient_row(Source::Table5_3, y3, term, 0.1)
    };
    let p = Published {
        coefficients: vec![row("intercept"), row("mass_kg"), row("yaw_inertia_kgm2")],
        ..Default::default()
    };
    let c = cell(Source::Table5_3, y3, Item::R2, 0.8988, 0.5, 0.6);
    let text = apply(table_5_3_on_49_runs, &p, &s, &c).unwrap();
    assert!(text.starts_with("Table 5.3 on the 49 runs with S.F. and krs nominal (its F and R² imply n = 49); over all 0 runs (exp-table-5.3-all-runs) R² would be 0.4000:"), "{text}");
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
    assert!(e(&p, &s).starts_with("Table 5.3 on the – runs"), "{}", e(&p, &s));
    let within = Cell { thesis: Some(101.0), flipped: Some(99.0), ..c.clone() };
    assert_eq!(Evidence::new(&p, &s, "medium").explain(&within), "");
}

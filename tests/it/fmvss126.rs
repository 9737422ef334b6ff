//! FMVSS 126 as 49 CFR 571.126 reads: the yaw-rate ratio limits (S5.2.1, S5.2.2) on every run,
//! the lateral-displacement minimum (S5.2.3) from a commanded 5A on at the GVWR's threshold, and
//! the per-vehicle verdict over the series of S7.9.4.

use latdyn::model::*;

const CORRECTED_RK4: ModelConfig = ModelConfig {
    formulation: Formulation::Corrected,
    tire: TireModel::Piecewise,
    integrator: Integrator::Rk4,
    metrics: MetricsDef::Thesis,
};

/// A sine with dwell at `scale` × A: its two ratios, displacement and verdict.
fn swd(preset: Preset, scale: f64, gvwr_kg: f64) -> [f64; 4] {
    let m = Maneuver { kind: ManeuverKind::SineWithDwell, amplitude_from_sis: true, ..Maneuver::default() };
    let mut p = preset.params();
    p.amplitude_scale = scale;
    p.gross_vehicle_weight_rating_kg = gvwr_kg;
    p.duration_s = m.default_duration_s(&p).unwrap();
    let out = simulate_maneuver(&p, &CORRECTED_RK4, &m).unwrap();
    let g = |x: HandlingMetric| out.metrics.get(x).unwrap();
    [
        g(HandlingMetric::YawRateRatio1s),
        g(HandlingMetric::YawRateRatio175s),
        g(HandlingMetric::LateralDisplacement),
        g(HandlingMetric::SineWithDwellPass),
    ]
}

#[test]
fn a_run_below_5a_passes_on_its_ratios_whatever_its_displacement() {
    for preset in [Preset::Small, Preset::Medium, Preset::Suv] {
        let [r1, r2, d, pass] = swd(preset, 1.5, 0.0);
        assert!(r1 <= 0.35 && r2 <= 0.20 && d < 1.83, "{preset}: {r1} {r2} {d}");
        assert_eq!(pass, 1.0, "{preset}");
    }
    assert!(swd_run_passes((0.10, 0.05), 0.8, 1500.0, false));
}

#[test]
fn a_run_from_5a_on_under_the_displacement_minimum_fails_at_the_gvwr_threshold() {
    let within = (0.10, 0.05);
    assert!(!swd_run_passes(within, 1.80, 1500.0, true));
    assert!(swd_run_passes(within, 1.83, 3500.0, true));
    assert!(!swd_run_passes(within, 1.80, 3500.0, true));
    assert!(swd_run_passes(within, 1.60, 3500.5, true));
    assert!(!swd_run_passes(within, 1.50, 4000.0, true));
    assert_eq!(swd_displacement_limit_m(3500.0), 1.83);
    assert_eq!(swd_displacement_limit_m(3500.5), 1.52);
    // the ratios hold for every run
    assert!(!swd_run_passes((0.36, 0.05), 3.0, 1500.0, false));
    assert!(!swd_run_passes((0.10, 0.21), 3.0, 1500.0, false));
    // the small car at 5A passes on a 3 m displacement; the limit follows the GVWR given
    let [_, _, d, pass] = swd(Preset::Small, 5.0, 0.0);
    assert!(d > 1.83 && pass == 1.0, "{d} {pass}");
}

#[test]
fn the_gvwr_defaults_to_the_mass_and_is_what_the_verdict_reads() {
    let mut p = Preset::Suv.params();
    assert_eq!(p.gross_vehicle_weight_rating(), p.mass_kg);
    p.gross_vehicle_weight_rating_kg = 3600.0;
    assert_eq!(p.gross_vehicle_weight_rating(), 3600.0);
    assert_eq!(Param::parse("gvwr"), Some(Param::GrossVehicleWeightRatingKg));
    // at its default, every column of a run equals the run with the GVWR set to the mass
    assert_eq!(swd(Preset::Suv, 5.0, 0.0), swd(Preset::Suv, 5.0, 2000.0));
}

#[test]
fn the_series_runs_from_1_5a_in_0_5a_steps_to_6_5a_or_270_deg_at_most_300_deg() {
    // 6.5A = 162.5° < 270°: up to 270° (10.8A)
    let s = swd_series_scales(25.0);
    assert_eq!(s.first(), Some(&1.5));
    assert_eq!(s.len(), 20);
    assert_eq!(s[18], 10.5);
    assert!((s[19] * 25.0 - 270.0).abs() < 1e-12, "{}", s[19]);
    // 6.5A = 292.5° between 270° and 300°: up to 6.5A
    assert_eq!(swd_series_scales(45.0), (3..=13).map(|k| 0.5 * k as f64).collect::<Vec<_>>());
    // 6.5A = 325° > 300°: the final run at 300° (6A)
    assert_eq!(swd_series_scales(50.0), (3..=12).map(|k| 0.5 * k as f64).collect::<Vec<_>>());
    assert_eq!(swd_final_amplitude_deg(50.0), 300.0);
    // a scale past the final run commands the final run
    assert_eq!(swd_commanded_amplitude_deg(8.0, 50.0), 300.0);
    assert_eq!(swd_commanded_amplitude_deg(5.0, 50.0), 250.0);
    assert!(swd_series_scales(f64::NAN).is_empty());
}

#[test]
fn a_vehicle_passes_the_series_only_if_every_run_of_it_passes() {
    let a = 45.0;
    let all: Vec<(f64, bool)> = swd_series_scales(a).into_iter().map(|s| (s, true)).collect();
    assert_eq!(swd_series_verdict(a, &all), Ok(true));
    let mut one_fails = all.clone();
    one_fails[4].1 = false;
    assert_eq!(swd_series_verdict(a, &one_fails), Ok(false));
    // a run missing from the series: no verdict, the missing scale named
    let missing: Vec<(f64, bool)> = all.iter().copied().filter(|r| r.0 != 2.0).collect();
    assert_eq!(swd_series_verdict(a, &missing), Err(vec![2.0]));
    // runs beyond the final amplitude are the final run
    let mut past = all[..all.len() - 1].to_vec();
    past.push((7.0, true));
    assert_eq!(swd_series_verdict(a, &past), Ok(true));
    past.push((7.5, false));
    assert_eq!(swd_series_verdict(a, &past), Ok(false));
    assert!(swd_series_verdict(f64::NAN, &all).is_err());
}

//! Response data along the steady value's sign: a left step's data are the right step's, a run
//! whose steady Vy is positive (the corrected physics below about 16 m/s) is measured as the
//! printed code measures the sign it assumed, and a steady value of 0 has no times or ratios.

use latdyn::model::*;

use crate::common::every_model as models;

fn bits(v: Option<f64>) -> Option<u64> {
    v.map(f64::to_bits)
}

/// `latdyn simulate --set delta=-2` against `+2`: the physics is mirror-symmetric to the bit
/// (checked on the traces here), so the steady values are negated and the other eight data equal.
#[test]
fn a_left_step_gives_the_response_data_of_the_right_step() {
    let (mut runs, mut peaks) = (0, 0);
    for model in models() {
        for &preset in Preset::ALL {
            for speed in [10.0, 20.0] {
                let mut right = preset.params();
                right.speed_mps = speed;
                let left = Params { steer_deg: -right.steer_deg, ..right };
                let (r, tr) = simulate_traced(&right, &model).unwrap();
                let (l, tl) = simulate_traced(&left, &model).unwrap();
                let mirrored =
                    tr.iter().zip(&tl).all(|(a, b)| a.vy_mps == -b.vy_mps && a.yaw_rate_radps == -b.yaw_rate_radps);
                assert!(mirrored, "{preset} at {speed} m/s, {}: the traces are not mirrored", model.label());
                let (r, l) = (r.response, l.response);
                let what = format!("{preset} at {speed} m/s, {}", model.label());
                assert_eq!(bits(r.steady_vy_mps), bits(l.steady_vy_mps.map(|x| -x)), "{what}");
                assert_eq!(bits(r.steady_yaw_rate_radps), bits(l.steady_yaw_rate_radps.map(|x| -x)), "{what}");
                for (k, name) in RESPONSE_NAMES.iter().enumerate().skip(2) {
                    assert_eq!(bits(r.values()[k]), bits(l.values()[k]), "{name}: {what}");
                }
                assert!(l.rise_time_vy_s.is_some() && l.peak_to_steady_vy.is_some(), "{what}: {l:?}");
                peaks += usize::from(l.peak_time_vy_s.is_some()) + usize::from(l.peak_time_yaw_rate_s.is_some());
                runs += 2;
            }
        }
    }
    assert_eq!(runs, 2 * 24 * 3 * 2);
    assert!(peaks > runs / 2, "peak times compared: {peaks} of {runs}");
}

/// The printed definitions as Appendix B computes them (`RTb1`, `RTb2`, `OSHb1`, `OSHb2`,
/// `PERb1`, `PERb2`), for a run with Vy_ss < 0 and Ω_ss > 0: samples 1…N, steady = sample N,
/// times searched in the first 2,001 samples; the sentinel 100 as None.
fn printed(h: f64, vy: &[f64], yaw: &[f64]) -> [Option<f64>; 8] {
    let n = vy.len() - 1;
    let window = 2001.min(n + 1);
    let (ss1, ss2) = (vy[n - 1], yaw[n - 1]);
    assert!(ss1 < 0.0 && ss2 > 0.0, "the printed code's signs");
    let first = |test: &dyn Fn(usize) -> bool| (1..=window).find(|&ii| test(ii - 1)).map(|ii| ii as f64 * h);
    let min1 = vy.iter().copied().fold(f64::INFINITY, f64::min);
    let max2 = yaw.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let max_abs2 = yaw.iter().fold(0.0f64, |a, &y| a.max(y.abs()));
    let deg = |x: f64| x * 180.0 / std::f64::consts::PI;
    [
        Some(ss1),
        Some(ss2),
        first(&|i| vy[i] < 0.9 * ss1),
        first(&|i| yaw[i].abs() > 0.9 * ss2.abs()),
        (min1.abs() > ss1.abs()).then(|| first(&|i| vy[i].abs() == min1.abs())).flatten(),
        (max2.abs() > ss2.abs()).then(|| first(&|i| yaw[i].abs() == max2.abs())).flatten(),
        Some(deg(min1.abs()) / deg(ss1.abs())),
        Some(deg(max_abs2) / deg(ss2.abs())),
    ]
}

/// `latdyn simulate --set v=10` (the corrected physics, Vy_ss > 0 and Ω_ss > 0) under the
/// printed definitions: each datum is what the listing gives for the sign-consistent run, the
/// same trace with Vy negated; before, the rise time was the first sample and peak/steady 0.
#[test]
fn a_positive_steady_vy_is_measured_along_its_sign() {
    for integrator in [Integrator::Rk4, Integrator::Thesis] {
        for &preset in Preset::ALL {
            let model = ModelConfig { integrator, metrics: MetricsDef::Thesis, ..ModelConfig::default() };
            let mut p = preset.params();
            p.speed_mps = 10.0;
            let (out, trace) = simulate_traced(&p, &model).unwrap();
            let d = out.response;
            let what = format!("{preset}, {}", model.label());
            assert!(d.steady_vy_mps.unwrap() > 0.0 && d.steady_yaw_rate_radps.unwrap() > 0.0, "{what}: {d:?}");
            let h = p.duration_s / p.steps().unwrap() as f64;
            let vy: Vec<f64> = trace.iter().map(|s| -s.vy_mps).collect();
            let yaw: Vec<f64> = trace.iter().map(|s| s.yaw_rate_radps).collect();
            let mut want = printed(h, &vy, &yaw);
            want[0] = want[0].map(|x| -x);
            let got = &d.values()[..8];
            assert_eq!(got.iter().map(|v| bits(*v)).collect::<Vec<_>>(), want.map(bits).to_vec(), "{what}");
            assert!(d.rise_time_vy_s.unwrap() > 0.05, "{what}: not the first sample");
            assert!(d.peak_to_steady_vy.unwrap() >= 1.0 && d.overshoot_vy_pct.unwrap() >= 0.0, "{what}");
        }
    }
}

/// Where the printed code's signs hold, the generalized definitions are the listing to the bit.
#[test]
fn where_the_printed_signs_hold_the_data_are_the_listings() {
    for &preset in Preset::ALL {
        let p = preset.params();
        let (out, trace) = simulate_traced(&p, &ModelConfig::THESIS).unwrap();
        let vy: Vec<f64> = trace.iter().map(|s| s.vy_mps).collect();
        let yaw: Vec<f64> = trace.iter().map(|s| s.yaw_rate_radps).collect();
        let want = printed(p.duration_s / p.steps().unwrap() as f64, &vy, &yaw);
        let got: Vec<_> = out.response.values()[..8].iter().map(|v| bits(*v)).collect();
        assert_eq!(got, want.map(bits).to_vec(), "{preset}");
    }
}

/// No steer: Vy and Ω stay 0, so the steady values are 0, have no sign, and every time and
/// ratio is null under both definitions.
#[test]
fn a_steady_value_of_zero_gives_null_times_and_ratios() {
    for metrics in [MetricsDef::Thesis, MetricsDef::Iso7401] {
        for model in [ModelConfig { metrics, ..ModelConfig::THESIS }, ModelConfig { metrics, ..ModelConfig::default() }]
        {
            let p = Params { steer_deg: 0.0, ..Preset::Medium.params() };
            let d = simulate(&p, &model).unwrap().response;
            assert_eq!((d.steady_vy_mps, d.steady_yaw_rate_radps), (Some(0.0), Some(0.0)), "{}", model.label());
            assert!(d.values()[2..].iter().all(Option::is_none), "{}: {d:?}", model.label());
        }
    }
}

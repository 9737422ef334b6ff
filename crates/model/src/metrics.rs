//! Response data of §4.3 and Figure 4.2 (steady value, rise time, peak time, overshoot) for
//! lateral velocity and yaw rate, under two definitions: the printed code's (`thesis`) and
//! ISO 7401's conventions (`iso7401`). Both are fed sample by sample while integrating and
//! measure each series along its steady value's sign s, so a left and a right step give the same
//! data; the printed code assumed Vy_ss < 0 and Ω_ss > 0, and where that holds `thesis` is the
//! listing to the bit. A steady value of 0 or a non-finite one has no sign: the series' times and
//! ratios are then null.

use crate::lanes::{Lanes, Real};
use crate::response::ResponseData;
use serde::{Deserialize, Serialize};

/// Which definition of the response data is used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum MetricsDef {
    /// As Appendix B computes them: steady = sample N (t = (N−1)h); times are 1-based sample
    /// index × h within the first 2.5 s (2,001 samples); no interpolation. The listing's signed
    /// tests on Vy are taken along s (Vy < 0.9·Vy_ss becomes s·Vy > 0.9·s·Vy_ss, min Vy the
    /// extreme along s), and Ω's peak is its extreme along s; its |Ω| tests stay as printed.
    Thesis,
    /// Times from steer onset (sample i at t = i·h), crossings interpolated linearly between
    /// samples, the peak located by a parabola through the three highest samples, the whole run
    /// searched, steady = the last sample, all measured along the steady value's sign. The
    /// default: what a new study and `latdyn simulate` get.
    #[default]
    Iso7401,
}

latdyn_core::named_by_strum!(MetricsDef);

/// Length of the printed code's search window (`for ii=1:2001` with h = 1.25 ms), in seconds.
pub const THESIS_WINDOW_S: f64 = 2.5;

/// Rise (or response) time, peak time and peak/steady ratio of one series.
type SeriesData = (Option<f64>, Option<f64>, Option<f64>);

/// The response data from the steady values and each series' times and ratio; the overshoots
/// in % follow from the ratios.
fn response_data((ss_vy, ss_yaw): (f64, f64), vy: SeriesData, yaw: SeriesData) -> ResponseData {
    ResponseData {
        steady_vy_mps: finite(ss_vy),
        steady_yaw_rate_radps: finite(ss_yaw),
        rise_time_vy_s: vy.0,
        rise_time_yaw_rate_s: yaw.0,
        peak_time_vy_s: vy.1,
        peak_time_yaw_rate_s: yaw.1,
        peak_to_steady_vy: vy.2,
        peak_to_steady_yaw_rate: yaw.2,
        overshoot_vy_pct: vy.2.map(|r| 100.0 * (r - 1.0)),
        overshoot_yaw_rate_pct: yaw.2.map(|r| 100.0 * (r - 1.0)),
    }
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// The sign s of a steady value, None for 0 or a non-finite value (no direction to measure along).
fn sign(steady: f64) -> Option<f64> {
    (steady.is_finite() && steady != 0.0).then(|| steady.signum())
}

/// Running extremes and the steady sample of one run.
#[derive(Clone, Copy, Debug)]
struct Extremes {
    min_vy: f64,
    max_vy: f64,
    min_yaw: f64,
    max_yaw: f64,
    max_abs_yaw: f64,
    steady: (f64, f64),
}

/// Samples a definition keeps: the 2.5 s window (thesis) or the whole run (iso7401).
fn kept_samples(def: MetricsDef, steps: usize, h: f64) -> usize {
    match def {
        MetricsDef::Thesis => ((THESIS_WINDOW_S / h).round() as usize + 1).min(steps + 1),
        MetricsDef::Iso7401 => steps + 1,
    }
}

/// The sample the steady value is read at.
pub(crate) fn steady_index(def: MetricsDef, steps: usize) -> usize {
    match def {
        MetricsDef::Thesis => steps - 1,
        MetricsDef::Iso7401 => steps,
    }
}

/// Collects what a definition needs while the run is integrated.
#[derive(Clone, Debug)]
pub(crate) struct MetricsAccumulator {
    def: MetricsDef,
    steps: usize,
    h: f64,
    /// Samples kept: the 2.5 s window (thesis) or the whole run (iso7401).
    vy: Vec<f64>,
    yaw: Vec<f64>,
    keep: usize,
    min_vy: f64,
    max_vy: f64,
    min_yaw: f64,
    max_yaw: f64,
    max_abs_yaw: f64,
    steady: (f64, f64),
}

impl MetricsAccumulator {
    /// For a run of `steps` steps of `h` seconds (samples 0…steps).
    pub(crate) fn new(def: MetricsDef, steps: usize, h: f64) -> Self {
        let keep = kept_samples(def, steps, h);
        MetricsAccumulator {
            def,
            steps,
            h,
            vy: Vec::with_capacity(keep),
            yaw: Vec::with_capacity(keep),
            keep,
            min_vy: f64::INFINITY,
            max_vy: f64::NEG_INFINITY,
            min_yaw: f64::INFINITY,
            max_yaw: f64::NEG_INFINITY,
            max_abs_yaw: f64::NEG_INFINITY,
            steady: (f64::NAN, f64::NAN),
        }
    }

    /// Clears the accumulator for another run of the same length.
    pub(crate) fn reset(&mut self) {
        self.vy.clear();
        self.yaw.clear();
        self.min_vy = f64::INFINITY;
        self.max_vy = f64::NEG_INFINITY;
        self.min_yaw = f64::INFINITY;
        self.max_yaw = f64::NEG_INFINITY;
        self.max_abs_yaw = f64::NEG_INFINITY;
        self.steady = (f64::NAN, f64::NAN);
    }

    /// Sample `i` (0…steps), fed in order.
    #[inline]
    pub(crate) fn push(&mut self, i: usize, vy: f64, yaw: f64) {
        if i < self.keep {
            self.vy.push(vy);
            self.yaw.push(yaw);
        }
        // MATLAB's min/max skip NaN; a non-finite run is reported without response data anyway
        if vy < self.min_vy {
            self.min_vy = vy;
        }
        if vy > self.max_vy {
            self.max_vy = vy;
        }
        if yaw < self.min_yaw {
            self.min_yaw = yaw;
        }
        if yaw > self.max_yaw {
            self.max_yaw = yaw;
        }
        if yaw.abs() > self.max_abs_yaw {
            self.max_abs_yaw = yaw.abs();
        }
        if i == steady_index(self.def, self.steps) {
            self.steady = (vy, yaw);
        }
    }

    pub(crate) fn finish(&self) -> ResponseData {
        let x = Extremes {
            min_vy: self.min_vy,
            max_vy: self.max_vy,
            min_yaw: self.min_yaw,
            max_yaw: self.max_yaw,
            max_abs_yaw: self.max_abs_yaw,
            steady: self.steady,
        };
        summarize(self.def, self.h, &self.vy, &self.yaw, &x)
    }
}

/// What a definition needs of W lock-step runs, kept lane-parallel: one vector per sample, the
/// extremes updated by selects with the scalar accumulator's comparisons (same NaN behaviour).
#[derive(Clone, Debug)]
pub(crate) struct LaneMetrics<const W: usize> {
    def: MetricsDef,
    steps: usize,
    h: f64,
    keep: usize,
    vy: Vec<Lanes<W>>,
    yaw: Vec<Lanes<W>>,
    min_vy: Lanes<W>,
    max_vy: Lanes<W>,
    min_yaw: Lanes<W>,
    max_yaw: Lanes<W>,
    max_abs_yaw: Lanes<W>,
    steady: (Lanes<W>, Lanes<W>),
    scratch: (Vec<f64>, Vec<f64>),
}

impl<const W: usize> LaneMetrics<W> {
    pub(crate) fn new(def: MetricsDef, steps: usize, h: f64) -> Self {
        let keep = kept_samples(def, steps, h);
        LaneMetrics {
            def,
            steps,
            h,
            keep,
            vy: Vec::with_capacity(keep),
            yaw: Vec::with_capacity(keep),
            min_vy: Lanes::splat(f64::INFINITY),
            max_vy: Lanes::splat(f64::NEG_INFINITY),
            min_yaw: Lanes::splat(f64::INFINITY),
            max_yaw: Lanes::splat(f64::NEG_INFINITY),
            max_abs_yaw: Lanes::splat(f64::NEG_INFINITY),
            steady: (Lanes::splat(f64::NAN), Lanes::splat(f64::NAN)),
            scratch: (Vec::with_capacity(keep), Vec::with_capacity(keep)),
        }
    }

    pub(crate) fn reset(&mut self) {
        self.vy.clear();
        self.yaw.clear();
        self.min_vy = Lanes::splat(f64::INFINITY);
        self.max_vy = Lanes::splat(f64::NEG_INFINITY);
        self.min_yaw = Lanes::splat(f64::INFINITY);
        self.max_yaw = Lanes::splat(f64::NEG_INFINITY);
        self.max_abs_yaw = Lanes::splat(f64::NEG_INFINITY);
        self.steady = (Lanes::splat(f64::NAN), Lanes::splat(f64::NAN));
    }

    /// Sample `i` of every lane.
    #[inline(always)]
    pub(crate) fn push(&mut self, i: usize, vy: Lanes<W>, yaw: Lanes<W>) {
        if i < self.keep {
            self.vy.push(vy);
            self.yaw.push(yaw);
        }
        self.min_vy = Lanes::select(vy.lt(self.min_vy), vy, self.min_vy);
        self.max_vy = Lanes::select(vy.gt(self.max_vy), vy, self.max_vy);
        self.min_yaw = Lanes::select(yaw.lt(self.min_yaw), yaw, self.min_yaw);
        self.max_yaw = Lanes::select(yaw.gt(self.max_yaw), yaw, self.max_yaw);
        let a = yaw.abs();
        self.max_abs_yaw = Lanes::select(a.gt(self.max_abs_yaw), a, self.max_abs_yaw);
        if i == steady_index(self.def, self.steps) {
            self.steady = (vy, yaw);
        }
    }

    /// The response data of lane `k`.
    pub(crate) fn finish(&mut self, k: usize) -> ResponseData {
        let (vy, yaw) = &mut self.scratch;
        vy.clear();
        yaw.clear();
        vy.extend(self.vy.iter().map(|l| l.0[k]));
        yaw.extend(self.yaw.iter().map(|l| l.0[k]));
        let x = Extremes {
            min_vy: self.min_vy.0[k],
            max_vy: self.max_vy.0[k],
            min_yaw: self.min_yaw.0[k],
            max_yaw: self.max_yaw.0[k],
            max_abs_yaw: self.max_abs_yaw.0[k],
            steady: (self.steady.0 .0[k], self.steady.1 .0[k]),
        };
        summarize(self.def, self.h, vy, yaw, &x)
    }
}

/// The response data of one run from its kept samples and extremes.
fn summarize(def: MetricsDef, h: f64, vy: &[f64], yaw: &[f64], x: &Extremes) -> ResponseData {
    match def {
        MetricsDef::Thesis => thesis(h, vy, yaw, x),
        MetricsDef::Iso7401 => iso7401(h, vy, yaw, x),
    }
}

fn thesis(h: f64, vy: &[f64], yaw: &[f64], x: &Extremes) -> ResponseData {
    let (ss_vy, ss_yaw) = x.steady;
    let time = |i: usize| (i + 1) as f64 * h;
    // `PERb1`/`PERb2`, with the code's degree conversion kept for the same rounding
    let deg = |x: f64| x * 180.0 / std::f64::consts::PI;
    // `OSHb1`/`OSHb2`: first window sample whose magnitude equals the extreme's, only when the
    // extreme exceeds the steady value in magnitude
    let peak = |y: &[f64], extreme: f64, ss: f64| {
        (extreme.abs() > ss.abs()).then(|| y.iter().position(|&v| v.abs() == extreme.abs()).map(time)).flatten()
    };
    let vy_data = sign(ss_vy).map_or((None, None, None), |s| {
        // the printed code's `min(yb)` is the extreme along s = −1
        let extreme = if s < 0.0 { x.min_vy } else { x.max_vy };
        // `RTb1`: first sample with Vy < 0.9·Vy_ss as printed, i.e. s·Vy > s·0.9·Vy_ss
        let rise = vy.iter().position(|&y| s * y > s * (0.9 * ss_vy)).map(time);
        (rise, peak(vy, extreme, ss_vy), finite(deg(extreme.abs()) / deg(ss_vy.abs())))
    });
    let yaw_data = sign(ss_yaw).map_or((None, None, None), |s| {
        // the printed code's `max(yb)` is the extreme along s = +1
        let extreme = if s > 0.0 { x.max_yaw } else { x.min_yaw };
        // `RTb2`: first sample with |Ω| > 0.9·|Ω_ss|, independent of the sign as printed
        let rise = yaw.iter().position(|&y| y.abs() > 0.9 * ss_yaw.abs()).map(time);
        (rise, peak(yaw, extreme, ss_yaw), finite(deg(x.max_abs_yaw) / deg(ss_yaw.abs())))
    });
    response_data(x.steady, vy_data, yaw_data)
}

fn iso7401(h: f64, vy: &[f64], yaw: &[f64], x: &Extremes) -> ResponseData {
    response_data(x.steady, iso_series(vy, h), iso_series(yaw, h))
}

/// Response time (first 90 % crossing), peak time and peak/steady ratio of one whole series.
/// Generic so a series of dual numbers carries their derivatives: the sample indices are picked
/// on the values, the interpolation and the parabola are smooth in the samples.
pub(crate) fn iso_series<R: Real<Mask = bool>>(y: &[R], h: f64) -> (Option<R>, Option<R>, Option<R>) {
    let Some(&last) = y.last() else { return (None, None, None) };
    let Some(sign) = sign(last.lane(0)).filter(|_| y.iter().all(|v| v.is_finite())) else {
        return (None, None, None);
    };
    let s = R::splat(sign);
    let z = |i: usize| s * y[i];
    let steady = s * last;
    let threshold = R::splat(0.9) * steady;
    let rise = (1..y.len()).find(|&i| threshold.le(z(i))).map(|i| {
        let (z0, z1) = (z(i - 1), z(i));
        (R::splat((i - 1) as f64) + (threshold - z0) / (z1 - z0)) * R::splat(h)
    });
    let (k, zk) =
        (0..y.len())
            .map(|i| (i, z(i)))
            .fold((0, R::splat(f64::NEG_INFINITY)), |best, c| if c.1.gt(best.1) { c } else { best });
    if zk.le(steady) {
        return (rise, None, Some(zk / steady));
    }
    let (t_peak, z_peak) = if k > 0 && k + 1 < y.len() {
        let (zl, zr) = (z(k - 1), z(k + 1));
        let curvature = zl - R::splat(2.0) * zk + zr;
        if curvature.lt(R::splat(0.0)) {
            let offset = R::splat(0.5) * (zl - zr) / curvature;
            ((R::splat(k as f64) + offset) * R::splat(h), zk - R::splat(0.25) * (zl - zr) * offset)
        } else {
            (R::splat(k as f64 * h), zk)
        }
    } else {
        (R::splat(k as f64 * h), zk)
    };
    (rise, Some(t_peak), Some(z_peak / steady))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feed(def: MetricsDef, h: f64, vy: &[f64], yaw: &[f64]) -> ResponseData {
        let steps = vy.len() - 1;
        let mut acc = MetricsAccumulator::new(def, steps, h);
        for i in 0..vy.len() {
            acc.push(i, vy[i], yaw[i]);
        }
        acc.finish()
    }

    #[test]
    fn thesis_metrics_on_a_hand_made_series_use_one_based_indices() {
        // yaw: 0, 0.5, 1.2 (peak), 1.0, 1.0, 1.0 ; steady = sample N (index N−1) = 1.0
        let yaw = [0.0, 0.5, 1.2, 1.0, 1.0, 1.0];
        let vy = [0.0, -0.3, -0.8, -1.1, -1.0, -1.0];
        let r = feed(MetricsDef::Thesis, 0.1, &vy, &yaw);
        assert_eq!(r.steady_yaw_rate_radps, Some(1.0));
        assert_eq!(r.steady_vy_mps, Some(-1.0));
        // first |Ω| > 0.9 is 0-based index 2 → reported (2+1)·h
        assert_eq!(r.rise_time_yaw_rate_s, Some(3.0 * 0.1));
        assert_eq!(r.peak_time_yaw_rate_s, Some(3.0 * 0.1));
        // first Vy < −0.9 is index 3
        assert_eq!(r.rise_time_vy_s, Some(4.0 * 0.1));
        assert_eq!(r.peak_time_vy_s, Some(4.0 * 0.1));
        assert!((r.peak_to_steady_yaw_rate.unwrap() - 1.2).abs() < 1e-15);
        assert!((r.overshoot_vy_pct.unwrap() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn mirrored_series_give_the_same_data_under_both_definitions() {
        // overshooting Vy and Ω with an early swing against the steady sign
        let vy = [0.0, 0.2, -0.3, -0.8, -1.1, -1.0, -1.0];
        let yaw = [0.0, -0.1, 0.5, 1.2, 1.0, 1.0, 1.0];
        let neg = |x: &[f64]| x.iter().map(|v| -v).collect::<Vec<_>>();
        for def in [MetricsDef::Thesis, MetricsDef::Iso7401] {
            let printed_signs = feed(def, 0.1, &vy, &yaw);
            assert!(printed_signs.peak_time_vy_s.is_some() && printed_signs.peak_time_yaw_rate_s.is_some());
            for (v, w) in [(neg(&vy), yaw.to_vec()), (vy.to_vec(), neg(&yaw)), (neg(&vy), neg(&yaw))] {
                let mut r = feed(def, 0.1, &v, &w);
                assert_eq!(r.steady_vy_mps.unwrap().abs(), 1.0);
                assert_eq!(r.steady_yaw_rate_radps.unwrap().abs(), 1.0);
                r.steady_vy_mps = printed_signs.steady_vy_mps;
                r.steady_yaw_rate_radps = printed_signs.steady_yaw_rate_radps;
                assert_eq!(r, printed_signs, "{def}");
            }
        }
    }

    #[test]
    fn a_steady_value_of_zero_has_no_times_or_ratios() {
        let vy = [0.0, -0.5, 0.2, 0.0, 0.0];
        let yaw = [0.0, 0.5, 1.0, 1.0, 1.0];
        for def in [MetricsDef::Thesis, MetricsDef::Iso7401] {
            let r = feed(def, 0.1, &vy, &yaw);
            assert_eq!(r.steady_vy_mps, Some(0.0), "{def}");
            assert_eq!(
                (r.rise_time_vy_s, r.peak_time_vy_s, r.peak_to_steady_vy, r.overshoot_vy_pct),
                (None, None, None, None)
            );
            assert!(r.rise_time_yaw_rate_s.is_some(), "{def}: the other series keeps its data");
        }
    }

    #[test]
    fn thesis_steady_value_is_sample_n_not_the_last_sample() {
        let yaw = [0.0, 1.0, 2.0, 4.0];
        let r = feed(MetricsDef::Thesis, 1.0, &[0.0, -1.0, -2.0, -4.0], &yaw);
        assert_eq!(r.steady_yaw_rate_radps, Some(2.0));
        assert_eq!(r.peak_to_steady_yaw_rate, Some(2.0));
    }

    #[test]
    fn no_overshoot_and_never_reached_give_missing_times_never_the_100_sentinel() {
        // A monotone rise over 4 s: the printed test `max > |y(N)|` is true (the last sample
        // exceeds sample N), but no sample of the 2.5 s window equals the maximum, so the code
        // returns its sentinel 100, which latdyn reports as missing.
        let h = 0.01;
        let yaw: Vec<f64> = (0..=400).map(|i| 1.0 - (-(i as f64) * h).exp()).collect();
        let vy: Vec<f64> = yaw.iter().map(|y| -y).collect();
        let r = feed(MetricsDef::Thesis, h, &vy, &yaw);
        assert_eq!(r.peak_time_yaw_rate_s, None);
        assert_eq!(r.peak_time_vy_s, None);
        assert!(r.peak_to_steady_yaw_rate.unwrap() > 1.0, "the ratio is still computed, as printed");
        assert!(r.rise_time_yaw_rate_s.is_some());
        // a rise after the 2.5 s window is never reached inside it
        let steps = 4000;
        let mut acc = MetricsAccumulator::new(MetricsDef::Thesis, steps, 1e-3);
        for i in 0..=steps {
            let y = if i < 3000 { 0.0 } else { 1.0 };
            acc.push(i, -y, y);
        }
        let r = acc.finish();
        assert_eq!(r.rise_time_yaw_rate_s, None);
        assert_eq!(r.rise_time_vy_s, None);
    }

    #[test]
    fn thesis_window_is_2001_samples_at_the_default_step() {
        let acc = MetricsAccumulator::new(MetricsDef::Thesis, 8000, 1.25e-3);
        assert_eq!(acc.keep, 2001);
    }

    #[test]
    fn iso7401_interpolates_crossings_and_the_peak() {
        // y = 1 − e^{−t}·cos(2t) sampled finely; compare with the analytic crossing and peak
        let h = 1e-3;
        let n = 20_000;
        let y: Vec<f64> = (0..=n)
            .map(|i| {
                let t = i as f64 * h;
                1.0 - (-t).exp() * (2.0 * t).cos()
            })
            .collect();
        let r = feed(MetricsDef::Iso7401, h, &y.iter().map(|v| -v).collect::<Vec<_>>(), &y);
        // peak of 1 − e^{−t}cos 2t: derivative e^{−t}(cos 2t + 2 sin 2t) = 0 → tan 2t = −1/2
        let t_peak = (std::f64::consts::PI - (0.5f64).atan()) / 2.0;
        let y_peak = 1.0 - (-t_peak).exp() * (2.0 * t_peak).cos();
        assert!((r.peak_time_yaw_rate_s.unwrap() - t_peak).abs() < 1e-6);
        assert!((r.peak_to_steady_yaw_rate.unwrap() - y_peak / y[n]).abs() < 1e-9);
        assert!((r.peak_time_vy_s.unwrap() - t_peak).abs() < 1e-6, "signed along the steady value");
        let rise = r.rise_time_yaw_rate_s.unwrap();
        assert!((1.0 - (-rise).exp() * (2.0 * rise).cos() - 0.9 * y[n]).abs() < 1e-6);
    }

    #[test]
    fn non_finite_steady_value_gives_missing_data() {
        let r = feed(MetricsDef::Thesis, 0.1, &[0.0, f64::NAN, f64::NAN], &[0.0, f64::NAN, f64::NAN]);
        assert_eq!(r.steady_vy_mps, None);
        assert_eq!(r.peak_to_steady_vy, None);
        let r = feed(MetricsDef::Iso7401, 0.1, &[0.0, f64::NAN, 1.0], &[0.0, 1.0, 0.0]);
        assert_eq!(r.rise_time_vy_s, None);
        assert_eq!(r.rise_time_yaw_rate_s, None);
    }
}

//! Figures A.1–A.8 (tire curves, friction law, the two tires' runs) and Figure 4.2 (response
//! data), from the model's own tire, friction and simulation code.

use latdyn_core::{Error, Result};
use latdyn_model::{
    friction_coefficient, magic_formula, piecewise, simulate_traced, tire_lateral_force, ModelConfig, Params, Preset,
    ResponseData, TireModel, TraceSample, GRAVITY_MPS2,
};
use latdyn_report::{write_chart, Chart, Curve, HPos, Note, VPos, PALETTE};
use std::path::{Path, PathBuf};

/// Figures A.1–A.8 and 4.2 into `dir`, named fig_A1.png/.svg … fig_A8, fig_4_2 (returns the stems written).
pub fn appendix_figures(dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let car = Preset::Medium.params();
    let runs = TireRuns::new(dir)?;
    let charts = [
        ("fig_A1", fig_a1()),
        ("fig_A2", fig_a2(&car)),
        ("fig_A3", fig_a3(&car)),
        ("fig_A4", fig_a4(&car)),
        ("fig_A5", fig_a5()),
        ("fig_A6", fig_a6(&runs)),
        ("fig_A7", fig_a7(&runs)),
        ("fig_A8", fig_a8(&car)),
        ("fig_4_2", fig_4_2(&runs)),
    ];
    charts
        .into_iter()
        .map(|(name, chart)| {
            let stem = dir.join(name);
            write_chart(&stem, &chart)?;
            Ok(stem)
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Appendix A and Figure 4.2, from the model code.

/// `n + 1` evenly spaced values from `lo` to `hi` (computed from the index, so no drift).
fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> + Clone {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

/// Friction by the printed code's law µ = µ0 − su·Fz/(m·g), as the model computes it.
fn code_friction(car: &Params, fz: f64) -> f64 {
    friction_coefficient(car, fz)
}

/// Friction by eq. A.28, µ = µ0 − su·Fz/W, with W the static wheel load m·g/4.
fn eq_a28_friction(car: &Params, fz: f64) -> f64 {
    car.friction_mu0 - car.friction_load_slope * fz / (car.mass_kg * GRAVITY_MPS2 / 4.0)
}

/// Piece-wise tire lateral force Fy = f(Cα·tanα/(µFz))·µ·Fz at slip angle α (deg) and load Fz (N).
fn lateral_force(car: &Params, slip_deg: f64, fz: f64) -> f64 {
    tire_lateral_force(car, TireModel::Piecewise, slip_deg.to_radians(), fz)
}

/// The tire-model conditions shared by Figures A.2–A.4.
fn tire_conditions(car: &Params) -> String {
    format!(
        "Cα = {} N/rad, µ = {} − {}·Fz/(m·g), m = {} kg (medium car)",
        car.cornering_stiffness_n_per_rad, car.friction_mu0, car.friction_load_slope, car.mass_kg
    )
}

/// The axes of Figures A.1 and A.5.
fn normalized_chart(title: &str) -> Chart {
    Chart::new(title, "Normalized slip angle", "Normalized lateral force")
}

/// A.1: the piece-wise curve f(ᾱ) over normalized slip −10…10.
fn fig_a1() -> Chart {
    let points = grid(-10.0, 10.0, 4000).map(|x| (x, piecewise(x))).collect();
    normalized_chart("Piece-wise Tire Model").with_curves([Curve::line("Piece-wise Model", points, 0)])
}

/// A.2: the piece-wise tire in newtons and degrees at one normal load, conditions in the subtitle.
fn fig_a2(car: &Params) -> Chart {
    const FZ_N: f64 = 6500.0;
    let points = grid(-80.0, 80.0, 3200).map(|a| (a, lateral_force(car, a, FZ_N))).collect();
    let sub = format!("{}; Fz = {FZ_N} N, µ = {:.3}", tire_conditions(car), code_friction(car, FZ_N));
    Chart::new("The Piece-wise Tire Model", "Slip angle, deg", "Lateral force, N")
        .with_subtitle(sub)
        .with_curves([Curve::line(&format!("Fz = {FZ_N} N"), points, 0)])
}

/// A.3: lateral force against slip angle at four normal loads (the load sensitivity).
fn fig_a3(car: &Params) -> Chart {
    let curves = [2000.0, 4000.0, 6000.0, 8000.0].into_iter().enumerate().map(|(i, fz)| {
        let points = grid(-50.0, 50.0, 2000).map(|a| (a, lateral_force(car, a, fz))).collect();
        Curve::line(&format!("Fz = {fz} N"), points, i)
    });
    Chart::new(
        "Lateral Force vs. Slip Angle for Several Normal Loads. Piece-wise Tire Model",
        "Slip angle, deg",
        "Lateral force, N",
    )
    .with_subtitle(tire_conditions(car))
    .with_curves(curves)
}

/// A.4: lateral force against normal load at four slip angles.
fn fig_a4(car: &Params) -> Chart {
    let curves = [2.0, 4.0, 6.0, 8.0].into_iter().enumerate().map(|(i, slip)| {
        let points = grid(0.0, 10_000.0, 2000).map(|fz| (fz, lateral_force(car, slip, fz))).collect();
        Curve::line(&format!("{slip} deg"), points, i)
    });
    Chart::new(
        "Lateral Force vs. Normal Force for several slip angles. Piece-wise Tire Model",
        "Normal force, N",
        "Lateral force, N",
    )
    .with_subtitle(tire_conditions(car))
    .with_curves(curves)
}

/// A.5: the Magic Formula and the piece-wise curve over normalized slip 0…10.
fn fig_a5() -> Chart {
    let xs = grid(0.0, 10.0, 2000);
    let magic = xs.clone().map(|x| (x, magic_formula(x))).collect();
    let piece = xs.map(|x| (x, piecewise(x))).collect();
    normalized_chart("Comparison Between Magic Formula and Piece-wise Tire models")
        .with_curves([Curve::line("Magic Formula", magic, 1), Curve::line("Piece-wise Model", piece, 0).dashed()])
}

/// The medium car's 5 s step-steer runs with each tire model (default thesis model otherwise),
/// shared by Figures A.6, A.7 and 4.2, with the manoeuvre written out for their subtitles.
struct TireRuns {
    piecewise: (ResponseData, Vec<TraceSample>),
    magic_formula: (ResponseData, Vec<TraceSample>),
    conditions: String,
}

impl TireRuns {
    fn new(dir: &Path) -> Result<Self> {
        let mut params = Preset::Medium.params();
        params.duration_s = 5.0;
        let conditions = format!(
            "Medium car, V = {} m/s, {} deg step steer, thesis model, RK4 with h = {} ms",
            params.speed_mps,
            params.steer_deg,
            params.step_s * 1e3
        );
        let run = |tire: TireModel| {
            let model = ModelConfig { tire, ..ModelConfig::THESIS };
            simulate_traced(&params, &model)
                .map(|(outcome, trace)| (outcome.response, trace))
                .map_err(|e| Error::data(dir, format!("medium-car run for the appendix figures: {e}")))
        };
        Ok(TireRuns { piecewise: run(TireModel::Piecewise)?, magic_formula: run(TireModel::MagicFormula)?, conditions })
    }

    /// One curve per tire model of `value` against time.
    fn curves(&self, value: impl Fn(&TraceSample) -> f64) -> [Curve; 2] {
        let series = |trace: &[TraceSample]| trace.iter().map(|s| (s.t_s, value(s))).collect();
        [
            Curve::line("Piece-wise Model", series(&self.piecewise.1), 0),
            Curve::line("Magic Formula", series(&self.magic_formula.1), 1).dashed(),
        ]
    }
}

/// A.6: lateral velocity of the two tire models' runs.
fn fig_a6(runs: &TireRuns) -> Chart {
    Chart::new("Lateral Velocity. Piece-wise Model and Magic Formula", "Time, s", "Lateral velocity, m/s")
        .with_subtitle(runs.conditions.as_str())
        .with_curves(runs.curves(|s| s.vy_mps))
}

/// A.7: yaw rate (deg/s) of the two tire models' runs.
fn fig_a7(runs: &TireRuns) -> Chart {
    Chart::new("Angular Velocity. Piece-wise Model and Magic Formula", "Time, s", "Angular velocity, deg/s")
        .with_subtitle(runs.conditions.as_str())
        .with_curves(runs.curves(|s| s.yaw_rate_radps.to_degrees()))
}

/// A.8: friction against normal load by the printed code's law and by eq. A.28, which differ
/// because the code divides by the vehicle's weight and A.28 by the wheel's static load.
fn fig_a8(car: &Params) -> Chart {
    let loads = grid(0.0, 5000.0, 10);
    let code = loads.clone().map(|fz| (fz, code_friction(car, fz))).collect();
    let a28 = loads.map(|fz| (fz, eq_a28_friction(car, fz))).collect();
    let w = car.mass_kg * GRAVITY_MPS2 / 4.0;
    Chart::new("Tire/Road Coefficient of Friction", "Normal load on tire, N", "Coefficient of friction")
        .with_subtitle(format!("Medium car, m = {} kg, static wheel load W = m·g/4 = {w:.0} N", car.mass_kg))
        .with_curves([
            Curve::line("Printed code: µ = 0.95 − 0.2·Fz/(m·g)", code, 0),
            Curve::line("Eq. A.28: µ = 0.95 − 0.2·Fz/W", a28, 1).dashed(),
        ])
}

/// 4.2: the medium car's yaw rate with the response data of §4.3 marked on it.
fn fig_4_2(runs: &TireRuns) -> Chart {
    let (response, trace) = &runs.piecewise;
    let points: Vec<(f64, f64)> = trace.iter().map(|s| (s.t_s, s.yaw_rate_radps)).collect();
    let t_end = points.last().map_or(5.0, |p| p.0);
    let mut chart = Chart::new("Response Data", "Time, s", "Angular velocity Omega, rad/s")
        .with_subtitle(format!("{}; response data as the printed code computes them", runs.conditions))
        .with_x_range(0.0, t_end);
    if let Some(steady) = response.steady_yaw_rate_radps {
        steady_marks(&mut chart, response, steady, t_end);
        if let (Some(peak_t), Some(ratio)) = (response.peak_time_yaw_rate_s, response.peak_to_steady_yaw_rate) {
            peak_marks(&mut chart, &points, peak_t, ratio, steady);
        }
    }
    chart.curves.push(Curve::line("Angular velocity Omega", points, 0));
    chart
}

/// Figure 4.2's steady value, 90 % of it and the rise time.
fn steady_marks(chart: &mut Chart, r: &ResponseData, steady: f64, t_end: f64) {
    let rise_level = 0.9 * steady;
    chart.curves.push(Curve::guide(vec![(0.0, steady), (t_end, steady)]));
    chart.curves.push(Curve::guide(vec![(0.0, rise_level), (t_end, rise_level)]).dashed());
    chart.notes.push(Note::new((0.62 * t_end, steady), "Steady-state value", HPos::Left, VPos::Bottom));
    chart.notes.push(Note::new((0.62 * t_end, rise_level), "90% of steady state response", HPos::Left, VPos::Top));
    if let Some(rise) = r.rise_time_yaw_rate_s {
        chart.curves.push(Curve::guide(vec![(rise, 0.0), (rise, rise_level)]).dashed());
        let text = format!("Rise time {rise:.3} s");
        chart.notes.push(Note::new((rise, 0.25 * steady), text, HPos::Left, VPos::Center));
    }
}

/// Figure 4.2's peak response time and overshoot: a bar from the steady value up to the peak,
/// labelled just right of where the decaying response falls back below the bar's middle.
fn peak_marks(chart: &mut Chart, points: &[(f64, f64)], peak_t: f64, ratio: f64, steady: f64) {
    let peak = ratio * steady;
    let mid = 0.5 * (peak + steady);
    chart.curves.push(Curve::guide(vec![(peak_t, 0.0), (peak_t, peak)]).dashed());
    chart.curves.push(Curve::guide(vec![(peak_t, steady), (peak_t, peak)]).with_color(PALETTE[1], 3));
    let text = format!("Peak response time {peak_t:.3} s");
    chart.notes.push(Note::new((peak_t, peak), text, HPos::Left, VPos::Bottom));
    let below = |&&(t, y): &&(f64, f64)| t > peak_t && (y - mid) * (peak - steady).signum() < 0.0;
    let label_t = points.iter().find(below).map_or(peak_t, |p| p.0);
    chart.curves.push(Curve::guide(vec![(peak_t, mid), (label_t, mid)]));
    let overshoot = format!("Overshoot {:.1} %", 100.0 * (ratio - 1.0));
    chart.notes.push(Note::new((label_t, mid), overshoot, HPos::Left, VPos::Center));
}

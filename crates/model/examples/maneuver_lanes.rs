//! The step steer, a sine steer (2°, 1 Hz) and the closed-loop ISO 3888-1 lane change at 15 m/s
//! of a 2,401-run grid (the medium car, m, Iz, S.F. and krs in 7 steps of ±50 %, `corrected` +
//! `rk4`) on each engine path, one thread: the best of `REPEATS` timings per simulated second,
//! each maneuver's throughput against the step steer's, and a checksum of every metric bit, so a
//! change to the closed loop is timed and checked for bit identity in one model-only build.
//! `cargo run --release -p latdyn-model --example maneuver_lanes [-- ENGINE]`.

#[path = "support/grid.rs"]
mod grid;

use latdyn_model::{simulate_many_maneuvers, Engine, Maneuver, ManeuverKind, ModelConfig, Named, Params, Preset};
use std::time::Instant;

const REPEATS: usize = 3;

/// The grid around the medium car at the maneuver's nominal input, each run as long as the
/// maneuver needs.
fn grid(kind: ManeuverKind, maneuver: &Maneuver) -> Vec<Params> {
    let mut nominal = Preset::Medium.params();
    match kind {
        ManeuverKind::SineSteer => (nominal.steer_deg, nominal.frequency_hz) = (2.0, 1.0),
        ManeuverKind::Iso3888_1 => nominal.speed_mps = 15.0,
        _ => {}
    }
    let mut points = grid::factorial_2401(nominal);
    for q in &mut points {
        q.duration_s = maneuver.default_duration_s(q).unwrap_or(q.duration_s);
    }
    points
}

fn main() {
    let only: Option<Engine> = std::env::args().nth(1).map(|e| e.parse().expect("an engine name"));
    let model = ModelConfig::default();
    for engine in [Engine::Scalar, Engine::Avx2, Engine::Avx512] {
        if !engine.available() || only.is_some_and(|o| o != engine) {
            continue;
        }
        let mut step_rate = None;
        for kind in [ManeuverKind::StepSteer, ManeuverKind::SineSteer, ManeuverKind::Iso3888_1] {
            let maneuver = Maneuver { kind, ..Maneuver::default() };
            let points = grid(kind, &maneuver);
            let simulated: f64 = points.iter().map(|p| p.duration_s).sum();
            let (mut best, mut sum) = (f64::INFINITY, 0u64);
            for _ in 0..REPEATS {
                let t = Instant::now();
                let out = simulate_many_maneuvers(&points, &model, &maneuver, engine);
                best = best.min(t.elapsed().as_secs_f64());
                sum = out
                    .iter()
                    .flat_map(|o| o.metrics.0)
                    .fold(0u64, |s, v| s.rotate_left(7) ^ v.map_or(u64::MAX, f64::to_bits));
            }
            let rate = simulated / best;
            let ratio = rate / *step_rate.get_or_insert(rate);
            println!(
                "{:<7} {:<11} best {best:.3} s  {rate:8.0} simulated s/s  {ratio:.2} of step  checksum {sum:016x}",
                engine.name(),
                kind.name()
            );
        }
    }
}

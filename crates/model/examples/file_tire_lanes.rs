//! The cost of a property-file tire in the batch engine, in a model-only build: the 1,024-run
//! factorial of `scripts/bench-file-tire` (the medium car, krf and krs ±50 % in 8 steps, m ±20 %
//! and V ±25 % in 4; a 2° step steer, `corrected` + `rk4`) on the piece-wise tire and on the
//! Chrono sedan's PAC2002 file on both axles, alternating, on each engine path, one thread: the
//! least of `ROUNDS` timings, the file tire's ratio to the piece-wise tire and a checksum of
//! every metric bit. `cargo run --release -p latdyn-model --example file_tire_lanes [-- ENGINE]`.

use latdyn_model::{simulate_many_maneuvers, Engine, Maneuver, ModelConfig, Named, Param, Params, Preset, TireFile};
use std::path::Path;
use std::time::Instant;

const ROUNDS: usize = 5;

/// krf × krs × m × V around `nominal`: each factor's levels evenly over ±span.
fn grid(nominal: Params) -> Vec<Params> {
    let axes: Vec<(Param, f64, usize)> = [("krf", 0.5, 8), ("krs", 0.5, 8), ("m", 0.2, 4), ("v", 0.25, 4)]
        .iter()
        .map(|&(n, span, steps)| (Param::parse(n).expect("a parameter"), span, steps))
        .collect();
    let runs: usize = axes.iter().map(|a| a.2).product();
    (0..runs)
        .map(|i| {
            let (mut q, mut rest) = (nominal, i);
            for &(p, span, steps) in &axes {
                let level = rest % steps;
                rest /= steps;
                q.set(p, nominal.get(p) * (1.0 - span + 2.0 * span * level as f64 / (steps - 1) as f64));
            }
            q
        })
        .collect()
}

fn main() {
    let only: Option<Engine> = std::env::args().nth(1).map(|e| e.parse().expect("an engine name"));
    let tire = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/tires/chrono-sedan-pac2002.tir");
    let tire = TireFile::load(&tire).expect("the Chrono sedan's PAC2002 file");
    let mut nominal = Preset::Medium.params();
    (nominal.speed_mps, nominal.steer_deg, nominal.duration_s) = (20.0, 2.0, 5.0);
    let piecewise = grid(nominal);
    nominal.tires.front = Some(tire);
    nominal.tires.rear = Some(tire);
    let file = grid(nominal);
    let (model, maneuver) = (ModelConfig::default(), Maneuver::default());
    println!("{} runs, least of {ROUNDS} rounds, one thread", piecewise.len());
    for engine in [Engine::Scalar, Engine::Avx2, Engine::Avx512] {
        if !engine.available() || only.is_some_and(|o| o != engine) {
            continue;
        }
        let mut best = [f64::INFINITY; 2];
        let mut sums = [0u64; 2];
        for _ in 0..ROUNDS {
            for (k, points) in [&piecewise, &file].into_iter().enumerate() {
                let t = Instant::now();
                let out = simulate_many_maneuvers(points, &model, &maneuver, engine);
                best[k] = best[k].min(t.elapsed().as_secs_f64());
                sums[k] = out
                    .iter()
                    .flat_map(|o| o.metrics.0)
                    .fold(0u64, |s, v| s.rotate_left(7) ^ v.map_or(u64::MAX, f64::to_bits));
            }
        }
        println!(
            "{:<7} piecewise {:.3} s  file {:.3} s  ratio {:.2}  checksums {:016x} {:016x}",
            engine.name(),
            best[0],
            best[1],
            best[1] / best[0],
            sums[0],
            sums[1]
        );
    }
}

//! The printed code's 2,401-run factorial grid (m, Iz, S.F., krs in 7 steps of ±50 %) on each
//! engine path, one thread: best of `REPEATS` timings and a checksum of every response bit, so a
//! kernel change is timed and checked for bit identity in one model-only build (seconds, not the
//! workspace's minutes). `cargo run --release -p latdyn-model --example lanes_2401 [-- MODEL]`,
//! MODEL `thesis` (default) or `default` (`corrected` + `rk4`); a further argument names the one
//! engine path to time (for `perf record`).

#[path = "support/grid.rs"]
mod grid;

use latdyn_model::{simulate_many, Engine, ModelConfig, Named, Preset, Workspace};
use std::time::Instant;

const REPEATS: usize = 7;

fn main() {
    let model = match std::env::args().nth(1).as_deref() {
        None | Some("thesis") => ModelConfig::THESIS,
        Some("default") => ModelConfig::default(),
        Some(other) => panic!("unknown model {other}: thesis or default"),
    };
    let only: Option<Engine> = std::env::args().nth(2).map(|e| e.parse().expect("an engine name"));
    let points = grid::factorial_2401(Preset::Medium.params());
    for engine in [Engine::Scalar, Engine::Portable, Engine::Avx2, Engine::Avx512] {
        if !engine.available() || only.is_some_and(|o| o != engine) {
            continue;
        }
        let mut best = f64::INFINITY;
        let mut sum = 0u64;
        for _ in 0..REPEATS {
            let t = Instant::now();
            let out = simulate_many(&points, &model, engine, &mut Workspace::default());
            best = best.min(t.elapsed().as_secs_f64());
            sum = out
                .iter()
                .flat_map(|o| o.response.values())
                .fold(0u64, |s, v| s.rotate_left(7) ^ v.map_or(u64::MAX, f64::to_bits));
        }
        println!("{:<9} {:>2} lanes  best {:.4} s  checksum {sum:016x}", engine.name(), engine.lanes(), best);
    }
}

//! The cost of a run's exact derivatives against the run alone (issue 25's "(1 + k) times"),
//! the benchmark's medium car, 10 s step and 1 Hz sine, one thread, best of interleaved rounds;
//! and how far the k-parameter pass's derivatives lie from the one-parameter passes'.
//! `cargo run --release -p latdyn-model --example derivative_cost`.

use latdyn_model::{
    response_derivatives, simulate, simulate_maneuver, Maneuver, ManeuverKind, ModelConfig, Param, Preset,
    RunDerivatives,
};
use std::time::Instant;

const ROUNDS: usize = 15;

fn best(f: &mut dyn FnMut()) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The largest relative difference between `all`'s derivatives and those of one-parameter passes.
fn spread(all: &RunDerivatives, singles: &[RunDerivatives]) -> (f64, String) {
    let mut worst = (0.0, String::new());
    for r in &all.responses {
        let Some(d) = &r.derivatives else { continue };
        for (j, s) in singles.iter().enumerate() {
            let x = s.get(r.response).and_then(|e| e.derivatives.as_ref()).map(|v| v[0]).unwrap();
            let off = (d[j] - x).abs() / x.abs().max(d[j].abs()).max(1e-300);
            if x.is_finite() && d[j].is_finite() && off > worst.0 {
                worst = (off, format!("{} {j}: {:e} vs {x:e}", r.response, d[j]));
            }
        }
    }
    worst
}

fn main() {
    let model = ModelConfig::default();
    let p = Preset::Medium.params();
    let all = [Param::MassKg, Param::YawInertiaKgm2, Param::CgToRearAxleM, Param::CorneringStiffnessNPerRad];
    let sine = Maneuver { kind: ManeuverKind::SineSteer, ..Maneuver::default() };
    let mut q = p;
    q.frequency_hz = 1.0;
    q.duration_s = sine.default_duration_s(&q).unwrap();
    for (name, params, maneuver) in [("step", p, None), ("sine", q, Some(&sine))] {
        let run = |_: ()| match maneuver {
            None => drop(simulate(&params, &model).unwrap()),
            Some(m) => drop(simulate_maneuver(&params, &model, m).unwrap()),
        };
        let mut t_run = f64::INFINITY;
        let mut t_k = [f64::INFINITY; 4];
        for _ in 0..ROUNDS {
            t_run = t_run.min(best(&mut || run(())));
            for k in 1..=4 {
                t_k[k - 1] = t_k[k - 1]
                    .min(best(&mut || drop(response_derivatives(&params, &model, maneuver, &all[..k]).unwrap())));
            }
        }
        let singles: Vec<_> =
            all.iter().map(|&x| response_derivatives(&params, &model, maneuver, &[x]).unwrap()).collect();
        print!("{name}: run {:.3} ms", t_run * 1e3);
        for k in 1..=4 {
            let d = response_derivatives(&params, &model, maneuver, &all[..k]).unwrap();
            let (off, at) = spread(&d, &singles[..k]);
            print!("; k={k} {:.2}x (off {off:.1e} {at})", t_k[k - 1] / t_run);
        }
        println!();
    }
}

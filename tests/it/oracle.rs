//! latdyn's `thesis` integrator against a literal Python transcription of Appendix B
//! (`tests/oracle/appendix_b.py`) at random parameter points, every formulation and tire.

use latdyn::model::*;
use std::io::Write;
use std::process::{Command, Stdio};

/// A small deterministic generator, so the points are the same on every run.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn points() -> Vec<Params> {
    let mut rng = Lcg(2002);
    let mut out = Vec::new();
    for (i, preset) in Preset::ALL.iter().cycle().take(15).enumerate() {
        let mut p = preset.params();
        p.mass_kg *= rng.within(0.5, 1.5);
        p.yaw_inertia_kgm2 *= rng.within(0.5, 1.5);
        p.stability_factor *= rng.within(0.5, 1.5);
        p.rear_roll_stiffness_coeff *= rng.within(0.5, 1.5);
        p.cg_to_rear_axle_m *= rng.within(0.85, 1.15);
        p.steer_deg = rng.within(0.5, 4.0);
        p.speed_mps = rng.within(10.0, 30.0);
        p.duration_s = 3.0;
        // a few points hard enough to lift wheels
        if i % 5 == 4 {
            p.rear_roll_stiffness_coeff = 2.5;
            p.steer_deg = 5.0;
        }
        out.push(p);
    }
    out
}

fn params_json(p: &Params) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for &k in Param::ALL {
        m.insert(k.name().to_string(), serde_json::json!(p.get(k)));
    }
    serde_json::Value::Object(m)
}

fn oracle(runs: &[(Params, ModelConfig)]) -> Vec<Option<serde_json::Value>> {
    let input: Vec<_> = runs
        .iter()
        .map(|(p, m)| {
            serde_json::json!({
                "params": params_json(p),
                "formulation": m.formulation.name(),
                "tire": m.tire.name(),
            })
        })
        .collect();
    let mut child = Command::new("python3")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/appendix_b.py"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python3 runs the oracle");
    child.stdin.take().unwrap().write_all(serde_json::to_string(&input).unwrap().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "oracle failed");
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn thesis_integrator_matches_the_literal_appendix_b_transcription() {
    let mut runs = Vec::new();
    for p in points() {
        for &formulation in Formulation::ALL {
            for &tire in TireModel::ALL {
                runs.push((p, ModelConfig { formulation, tire, ..ModelConfig::THESIS }));
            }
        }
    }
    let expected = oracle(&runs);
    let mut compared = 0;
    let mut lifted = 0;
    for ((p, model), exp) in runs.iter().zip(expected) {
        let got = simulate(p, model).unwrap();
        let Some(exp) = exp else {
            assert_eq!(got.status, RunStatus::NonFinite, "oracle found no result for {p:?} {model:?}");
            continue;
        };
        if got.status != RunStatus::Ok {
            lifted += 1;
        }
        for name in latdyn::model::RESPONSE_NAMES[..8].iter().copied() {
            let want = exp[name].as_f64();
            let have = got.response.get(name);
            match (want, have) {
                (None, None) => {}
                (Some(w), Some(h)) => {
                    assert!((w - h).abs() <= 1e-12 * w.abs().max(1e-300), "{name}: {h} vs oracle {w} for {model:?}")
                }
                _ => panic!("{name}: {have:?} vs oracle {want:?} for {model:?} at {p:?}"),
            }
            compared += 1;
        }
    }
    assert!(compared > 600, "compared {compared} values");
    assert!(lifted > 0, "the sample includes wheel-lift runs");
}

//! The `steady_state` maneuver through the study runner and `simulate`: a trim per run, rows the
//! same whatever the thread count, the statuses beyond the limit, one fixed quantity per study.

use crate::common::*;
use arrow::array::Array;
use latdyn::model::*;

const STUDY: &str = "name: steady\nvehicle: medium\nmodel: {tire: magic_formula}\nmaneuver: {kind: steady_state}\ndesign:\n  full_factorial:\n    speed_mps: {levels: [10, 20, 30]}\n    lateral_accel_mps2: {levels: [0, 2, 4, 6, 8, 10, 12]}\n";

#[test]
fn a_steady_state_study_writes_a_trim_per_run_the_same_on_one_and_two_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("steady.yaml");
    std::fs::write(&study, STUDY).unwrap();
    let run = |threads: &str| {
        let out = tmp.path().join(format!("out-{threads}"));
        let o =
            latdyn(&["run", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "--threads", threads, "--quiet"]);
        assert!(o.status.success(), "{}", stderr(&o));
        out
    };
    let (one, two) = (run("1"), run("2"));
    let files = |dir: &std::path::Path| {
        walk(&dir.join("runs")).into_iter().map(|f| std::fs::read(f).unwrap()).collect::<Vec<_>>()
    };
    assert_eq!(files(&one), files(&two), "the runs files differ between 1 and 2 threads");
    let b = read_runs(&one);
    let (ay, fixed, vy, status) = (
        f64_col(&b[0], "lateral_accel_mps2"),
        f64_col(&b[0], "steady_lateral_accel_mps2"),
        f64_col(&b[0], "steady_vy_mps"),
        str_col(&b[0], "status"),
    );
    for c in
        ["steady_yaw_rate_radps", "sideslip_deg", "normal_load_rl_n", "critical_speed_mps", "stable", "damping_ratio"]
    {
        assert!(b[0].schema().field_with_name(c).is_ok(), "{c} missing");
    }
    assert!(b[0].schema().field_with_name("radius_m").is_err(), "radius_m is neither given nor varied");
    let model = ModelConfig { tire: TireModel::MagicFormula, ..ModelConfig::default() };
    let (mut ok, mut beyond) = (0, 0);
    for i in 0..b[0].num_rows() {
        let speed = f64_col(&b[0], "speed_mps").value(i);
        let p = Params { speed_mps: speed, ..Preset::Medium.params() };
        let trim = steady_state(&p, &model, TrimTarget::LateralAccelMps2(ay.value(i)));
        match status.value(i) {
            "ok" | "wheel_lift" => {
                ok += 1;
                assert!((fixed.value(i) - ay.value(i)).abs() <= 1e-12 * (1.0 + ay.value(i)), "row {i}");
                assert_eq!(vy.value(i), trim.point.unwrap().vy_mps, "row {i}: the run is the library's trim");
            }
            "beyond_limit" => {
                beyond += 1;
                assert!(vy.is_null(i) && fixed.is_null(i), "row {i}: a number beyond the limit");
                assert_eq!(trim.status, TrimStatus::BeyondLimit);
            }
            s => panic!("row {i}: status {s}"),
        }
    }
    assert!(ok >= 9 && beyond >= 6, "{ok} with a steady state, {beyond} beyond the limit");
    let manifest = std::fs::read_to_string(one.join("manifest.json")).unwrap();
    assert!(manifest.contains(&format!("\"beyond_limit\": {beyond}")), "{manifest}");
    // the canonical study reads back to the same study, its fixed quantity named
    let s = latdyn::study::parse(&study, STUDY).unwrap();
    assert!(s.canonical_yaml().contains("fixed: lateral_accel"), "{}", s.canonical_yaml());
    assert_eq!(latdyn::study::parse(&study, &s.canonical_yaml()).unwrap(), s);
}

#[test]
fn a_steady_state_holds_one_of_steer_radius_and_lateral_acceleration() {
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("two.yaml");
    let text = "name: two\nvehicle: medium\nmaneuver:\n  kind: steady_state\n  radius_m: 50\n  lateral_accel_mps2: 3\ndesign:\n  list:\n    - {m: 1500}\n";
    std::fs::write(&study, text).unwrap();
    let o = latdyn(&["run", study.to_str().unwrap(), "--out", tmp.path().join("o").to_str().unwrap(), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("two.yaml:6:") && e.contains(": lateral_accel_mps2: "), "{e}");
    let zero = text.replace("  lateral_accel_mps2: 3\n", "").replace("radius_m: 50", "radius_m: 0");
    let p = latdyn::study::parse(&study, &zero).unwrap_err().to_string();
    assert!(p.contains("radius_m != 0"), "{p}");
    let fixed = text.replace("  radius_m: 50\n", "").replace("lateral_accel_mps2: 3", "fixed: steering_wheel_angle");
    let s = latdyn::study::parse(&study, &fixed).unwrap();
    assert_eq!(s.maneuver.fixed, SteadyFixed::SteeringWheelAngle);
}

#[test]
fn simulate_runs_a_steady_state_at_the_radius_it_is_given() {
    let o = latdyn(&["simulate", "--json", "--maneuver", "steady_state", "--set", "radius_m=100", "--set", "v=15"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(j["status"], "ok");
    assert!((j["steady_radius_m"].as_f64().unwrap() - 100.0).abs() < 1e-9, "{j}");
    assert!(j["steady_yaw_rate_radps"].as_f64().unwrap() > 0.0 && j["rise_time_vy_s"].is_null(), "{j}");
    let both = latdyn(&["simulate", "--maneuver", "steady_state", "--set", "radius_m=100", "--set", "delta=1"]);
    assert_eq!(both.status.code(), Some(2));
    assert!(stderr(&both).contains("steer_deg"), "{}", stderr(&both));
}

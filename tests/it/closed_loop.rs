//! The closed loop through the command line: the driver on a path table against scipy, and the
//! refusals of bad input.

use crate::common::*;
use latdyn::model::{Named, Param, Preset};
use std::path::Path;

/// A gentle lane change (0.5 m over 50 m from x = 30 m) sampled every metre, as a path table.
fn write_path(dir: &Path) -> std::path::PathBuf {
    let mut csv = String::from("x_m,y_m\n");
    for i in 0..=400 {
        let x = i as f64;
        let u = ((x - 30.0) / 50.0).clamp(0.0, 1.0);
        csv.push_str(&format!("{x},{}\n", 0.5 * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)));
    }
    let path = dir.join("path.csv");
    std::fs::write(&path, csv).unwrap();
    path
}

#[test]
fn the_driver_on_a_path_table_equals_the_same_driver_around_the_bicycle_model_in_scipy() {
    let tmp = tempfile::tempdir().unwrap();
    let path = write_path(tmp.path());
    let cases = [
        ("medium, defaults", Preset::Medium, vec![]),
        (
            "small, slow driver",
            Preset::Small,
            vec![(Param::DriverPreviewS, 1.0), (Param::DriverLagS, 0.2), (Param::DriverGain, 0.8)],
        ),
        (
            "suv at 24 m/s, rate-limited",
            Preset::Suv,
            vec![
                (Param::SpeedMps, 24.0),
                (Param::DriverPreviewS, 0.5),
                (Param::DriverLagS, 0.05),
                (Param::SteerRateLimitDegps, 12.0),
            ],
        ),
    ];
    let mut json = Vec::new();
    for (i, (label, preset, sets)) in cases.iter().enumerate() {
        let ts = tmp.path().join(format!("ts{i}.csv"));
        let mut args = vec![
            "simulate".to_string(),
            "--maneuver".into(),
            "path_following".into(),
            "--table".into(),
            path.to_str().unwrap().into(),
            "--vehicle".into(),
            preset.name().into(),
            "--timeseries".into(),
            ts.to_str().unwrap().into(),
            "--set".into(),
            "duration_s=8".into(),
        ];
        let mut p = preset.params();
        for (param, v) in sets {
            args.push("--set".into());
            args.push(format!("{}={v}", param.name()));
            p.set(*param, *v);
        }
        let o = latdyn(&args.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(o.status.success(), "{label}: {}", stderr(&o));
        json.push(serde_json::json!({
            "label": label, "path": path, "timeseries": ts,
            "params": {
                "l": p.wheelbase_m, "b": p.cg_to_rear_axle_m, "m": p.mass_kg, "iz": p.yaw_inertia_kgm2,
                "c_alpha": p.cornering_stiffness_n_per_rad, "v": p.speed_mps, "t_p": p.driver_preview_s,
                "tau": p.driver_lag_s, "gain": p.driver_gain, "i_s": p.steering_ratio,
                "rate_limit_degps": p.steer_rate_limit_degps,
            },
        }));
    }
    let file = tmp.path().join("cases.json");
    std::fs::write(&file, serde_json::to_string(&json).unwrap()).unwrap();
    let said = python_script("tests/interop/closed_loop_check.py", &[file.to_str().unwrap()]);
    eprintln!("{said}");
}

#[test]
fn bad_closed_loop_input_is_refused_with_its_file_and_row() {
    let tmp = tempfile::tempdir().unwrap();
    let run = |table: &str, sets: &[&str]| {
        let path = tmp.path().join("bad.csv");
        std::fs::write(&path, table).unwrap();
        let mut args = vec!["simulate", "--maneuver", "path_following", "--table", path.to_str().unwrap()];
        for s in sets {
            args.extend(["--set", s]);
        }
        let o = latdyn(&args);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        stderr(&o)
    };
    let one_row = run("x_m,y_m\n0,0\n", &[]);
    assert!(one_row.contains("bad.csv") && one_row.contains("at least two rows"), "{one_row}");
    let back = run("x_m,y_m\n0,0\n10,0\n5,1\n", &[]);
    assert!(back.contains("bad.csv") && back.contains("row 3: x_m = 5 does not increase"), "{back}");
    let preview = run("x_m,y_m\n0,0\n10,0\n", &["driver_preview_s=0"]);
    assert!(preview.contains("driver_preview_s = 0"), "{preview}");
    let printed = latdyn(&["simulate", "--maneuver", "iso3888_1", "--formulation", "thesis", "--integrator", "thesis"]);
    assert_eq!(printed.status.code(), Some(2));
    assert!(stderr(&printed).contains("needs integrator rk4"), "{}", stderr(&printed));
    let wide = latdyn(&["simulate", "--maneuver", "iso3888_2", "--set", "vehicle_width_m=3.2"]);
    assert_eq!(wide.status.code(), Some(2));
    assert!(stderr(&wide).contains("does not fit the iso3888_2 course"), "{}", stderr(&wide));
}

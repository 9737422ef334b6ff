//! Magic Formula property files: `latdyn tire --json` against an independent numpy transcription
//! of Pacejka's equations on real files (tests/interop/mf_check.py), and a study on file tires.

use crate::common::{latdyn, python_script, read_runs, repo, stderr, stdout};

/// Real PAC2002 files of Project Chrono and an MF 6.1 file (data/tires/SOURCE.md).
const FILES: [&str; 5] = [
    "data/tires/chrono-sedan-pac2002.tir",
    "data/tires/chrono-hmmwv-pac2002.tir",
    "data/tires/chrono-vw-microbus-185-80r14-pac2002.tir",
    "data/tires/chrono-feda-335-65r22.5-60psi-pac2002.tir",
    "data/tires/teasit-fsae-ttc-obfuscated-mf61.tir",
];

#[test]
fn latdyn_tire_equals_an_independent_evaluation_of_the_magic_formula_to_1e_12() {
    let tmp = tempfile::tempdir().unwrap();
    let slips: Vec<String> = (-60..=60).map(|i| format!("{}", f64::from(i) * 0.5 + 0.05)).collect();
    for file in FILES {
        let fnomin: f64 = {
            let o = latdyn(&["tire", file, "--json", "--load", "1000"]);
            assert!(o.status.success(), "{file}: {}", stderr(&o));
            serde_json::from_str::<serde_json::Value>(&stdout(&o)).unwrap()["fnomin_n"].as_f64().unwrap()
        };
        let loads: Vec<String> = (0..10).map(|i| format!("{}", fnomin * (0.2 + 0.2 * f64::from(i)))).collect();
        // MF 6.1 also off its nominal pressure, where the pressure terms act
        let pressures: &[&str] = if file.contains("mf61") { &["0", "80000", "120000"] } else { &["0"] };
        for pressure in pressures {
            let o = latdyn(&[
                "tire",
                file,
                "--json",
                "--load",
                &loads.join(","),
                "--slip-deg",
                &slips.join(","),
                "--pressure",
                pressure,
            ]);
            assert!(o.status.success(), "{file}: {}", stderr(&o));
            let json = tmp.path().join("tire.json");
            std::fs::write(&json, stdout(&o)).unwrap();
            let said =
                python_script("tests/interop/mf_check.py", &[repo(file).to_str().unwrap(), json.to_str().unwrap()]);
            eprint!("{said}");
        }
    }
}

#[test]
fn latdyn_tire_plots_the_curves_and_refuses_a_bad_file_with_line_and_key() {
    let tmp = tempfile::tempdir().unwrap();
    let o = latdyn(&["tire", FILES[0], "--out", tmp.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for plot in ["fy", "kya", "mu"] {
        for ext in ["png", "svg"] {
            let f = tmp.path().join(format!("chrono-sedan-pac2002-{plot}.{ext}"));
            assert!(std::fs::metadata(&f).is_ok_and(|m| m.len() > 1000), "{}", f.display());
        }
    }
    let o = latdyn(&["tire", "tests/bad_tires/not_a_number.tir"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("tests/bad_tires/not_a_number.tir:10: PDY1: `1.05.3` is not a number"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_study_on_file_tires_names_them_and_reads_back_from_its_outputs() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o =
        latdyn(&["run", "studies/vehicles/roll-stiffness-file-tires.yaml", "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let batches = read_runs(&out);
    let mut tires = Vec::new();
    let mut yaw = Vec::new();
    for b in &batches {
        let t = b.column_by_name("tire").unwrap().as_any().downcast_ref::<arrow::array::StringArray>().unwrap();
        let v = b.column_by_name("vehicle").unwrap().as_any().downcast_ref::<arrow::array::StringArray>().unwrap();
        let krf = b
            .column_by_name("front_roll_stiffness_coeff")
            .unwrap()
            .as_any()
            .downcast_ref::<arrow::array::Float64Array>()
            .unwrap();
        let r = b
            .column_by_name("steady_yaw_rate_radps")
            .unwrap()
            .as_any()
            .downcast_ref::<arrow::array::Float64Array>()
            .unwrap();
        for i in 0..b.num_rows() {
            tires.push((v.value(i).to_string(), t.value(i).to_string()));
            yaw.push((v.value(i).to_string(), krf.value(i), r.value(i)));
        }
    }
    assert!(tires.iter().any(|(v, t)| v == "medium" && t == "piecewise"));
    assert!(tires.iter().any(|(v, t)| v == "medium-pac2002" && t == "commonroad-pac2002.tir/commonroad-pac2002.tir"));
    // krf from 0.5 to 1.5 lowers the yaw rate on the file tires, several times more than on the
    // curve (measured: -0.0161 against -0.0035 rad/s)
    let slope = |veh: &str| {
        let at = |k: f64| yaw.iter().find(|(v, krf, _)| v == veh && (krf - k).abs() < 1e-9).unwrap().2;
        at(1.5) - at(0.5)
    };
    assert!(slope("medium-pac2002") < 0.0 && slope("medium-pac2002").abs() > 3.0 * slope("medium").abs());
    // `fit` reads the canonical study back from the outputs (absolute tire paths)
    let o = latdyn(&["fit", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

//! Studies end to end: the 2,401-run factorial from studies/, Parquet read by real pandas and
//! DuckDB, determinism across thread counts and reruns, bad input.

use crate::common::*;
use std::path::Path;

fn run_factorial(out: &Path, threads: &str) {
    let o = latdyn(&[
        "run",
        "studies/grau2002/factorial.yaml",
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn the_2401_run_factorial_equals_simulate_json_at_every_point() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("f");
    run_factorial(&out, "2");
    let batches = read_runs(&out);
    let rows: usize = batches.iter().map(|b| b.num_rows()).sum();
    assert_eq!(rows, 2401);
    let names = ["mass_kg", "yaw_inertia_kgm2", "stability_factor", "rear_roll_stiffness_coeff"];
    let responses = latdyn::model::RESPONSE_NAMES;
    let mut checked = 0;
    for b in &batches {
        for i in 0..b.num_rows() {
            let mut args: Vec<String> = [
                "simulate",
                "--json",
                "--vehicle",
                "medium",
                "--formulation",
                "thesis",
                "--integrator",
                "thesis",
                "--metrics",
                "thesis",
            ]
            .map(String::from)
            .to_vec();
            for n in names {
                args.push("--set".into());
                args.push(format!("{n}={}", f64_col(b, n).value(i)));
            }
            let o = latdyn(&args.iter().map(String::as_str).collect::<Vec<_>>());
            assert!(o.status.success(), "{}", stderr(&o));
            let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            for r in responses {
                let col = f64_col(b, r);
                let parquet = (!arrow::array::Array::is_null(col, i)).then(|| col.value(i));
                assert_eq!(parquet, json[r].as_f64(), "{r} at row {i}");
            }
            assert_eq!(str_col(b, "status").value(i), json["status"].as_str().unwrap());
            checked += 1;
        }
    }
    assert_eq!(checked, 2401);
}

#[test]
fn pandas_pyarrow_and_duckdb_read_the_runs_as_they_are() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("f");
    run_factorial(&out, "2");
    let said = python_script("tests/interop/read_runs.py", &[out.to_str().unwrap(), "2401"]);
    assert_eq!(said.trim(), "ok 2401");
}

#[test]
fn one_and_two_threads_and_a_rerun_give_byte_identical_parquet() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run_factorial(&a, "1");
    run_factorial(&b, "2");
    let file = "runs/part-00000.parquet";
    let first = std::fs::read(a.join(file)).unwrap();
    assert_eq!(first, std::fs::read(b.join(file)).unwrap(), "--threads 1 and 2 differ");
    run_factorial(&a, "2");
    assert_eq!(first, std::fs::read(a.join(file)).unwrap(), "a rerun differs");
}

#[test]
fn bad_studies_fail_with_file_line_key_and_exit_2_without_creating_output() {
    let dir = repo("tests/bad_studies");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(files.len() >= 30, "the bad-input corpus has {} studies", files.len());
    let tmp = tempfile::tempdir().unwrap();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let expected: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("# expect: ")).collect();
        assert!(!expected.is_empty(), "{} has no `# expect:` lines", f.display());
        let out = tmp.path().join("out");
        for args in
            [vec!["validate", f.to_str().unwrap()], vec!["run", f.to_str().unwrap(), "--out", out.to_str().unwrap()]]
        {
            let o = latdyn(&args);
            assert_eq!(o.status.code(), Some(2), "{}: {}", f.display(), stderr(&o));
            let err = stderr(&o);
            for e in &expected {
                assert!(err.contains(e), "{}: expected `{e}` in:\n{err}", f.display());
            }
            assert!(!err.contains("panicked"), "{err}");
            assert!(!out.exists(), "{}: an output folder was created", f.display());
        }
    }
}

#[test]
fn expand_prints_the_run_count_and_first_rows_without_running() {
    let o = latdyn(&["expand", "studies/grau2002/factorial.yaml", "--rows", "3"]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.starts_with("factorial: 2401 runs (full_factorial design, 1 vehicle(s))\n"), "{s}");
    assert_eq!(s.lines().count(), 1 + 1 + 3);
    assert!(s.lines().nth(3).unwrap().contains("0.6666666666666666"), "{s}");
}

#[test]
fn validate_accepts_every_shipped_study_and_suite() {
    for e in std::fs::read_dir(repo("studies")).unwrap() {
        let p = e.unwrap().path();
        let o = latdyn(&["validate", p.to_str().unwrap()]);
        assert!(o.status.success(), "{}: {}", p.display(), stderr(&o));
    }
    let o = latdyn(&["validate", "studies/grau2002"]);
    assert!(stdout(&o).starts_with("studies/grau2002: ok (20 studies,"), "{}", stdout(&o));
}

#[test]
fn validate_checks_every_file_and_folder_given_and_reports_each_bad_study_on_one_line() {
    let (good, other) = ("studies/medium-mass-oat.yaml", "studies/grau2002/factorial.yaml");
    let (bad_a, bad_b) = ("tests/bad_studies/negative_mass.yaml", "tests/bad_studies/unknown_tire.yaml");
    let o = latdyn(&["validate", bad_a, good, bad_b]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "one line per bad file:\n{err}");
    assert!(lines[0].starts_with(&format!("error: {bad_a}:")), "{err}");
    assert!(lines[1].starts_with(&format!("error: {bad_b}:")), "{err}");
    assert!(stdout(&o).starts_with(&format!("{good}: ok (")), "{}", stdout(&o));
    let o = latdyn(&["validate", good, other]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().count(), 2, "{}", stdout(&o));
    // a folder: each of its bad studies, and no `ok` for it
    let tmp = tempfile::tempdir().unwrap();
    for f in [bad_a, good, bad_b] {
        std::fs::copy(repo(f), tmp.path().join(Path::new(f).file_name().unwrap())).unwrap();
    }
    let dir = tmp.path().to_str().unwrap();
    let o = latdyn(&["validate", dir, good]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 2, "{err}");
    assert!(err.contains("negative_mass.yaml:") && err.contains("unknown_tire.yaml:"), "{err}");
    let ok = stdout(&o);
    assert!(ok.lines().count() == 1 && ok.starts_with(&format!("{good}: ok (")), "{ok}");
}

/// The vehicles suite runs the shipped vehicle files, and its report has a section per study and
/// a table per vehicle, a study added to the folder included (it names no study); the shipped cars
/// run on CommonRoad's PAC2002 file, and their normalized-tire variants, whose Cα is in proportion
/// to the static axle load, are neutral steer in the bicycle model.
#[test]
fn the_vehicles_suite_reports_every_study_it_holds_and_the_real_cars_are_neutral_steer() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = tmp.path().join("suite");
    for folder in ["vehicles", "normalized-tires", "tires"] {
        std::fs::create_dir_all(suite.join(folder)).unwrap();
        for e in std::fs::read_dir(repo("studies/vehicles").join(folder)).unwrap() {
            let p = e.unwrap().path();
            std::fs::copy(&p, suite.join(folder).join(p.file_name().unwrap())).unwrap();
        }
    }
    for f in ["suite.yaml", "understeer.yaml"] {
        std::fs::copy(repo("studies/vehicles").join(f), suite.join(f)).unwrap();
    }
    let extra = "name: added-later\nvehicle: [vehicles/bmw-320i.yaml]\nmaneuver: {steer_deg: 1}\ndesign:\n  one_at_a_time:\n    c_alpha_r: {span_pct: 20, steps: 3}\n";
    std::fs::write(suite.join("added-later.yaml"), extra).unwrap();
    let out = tmp.path().join("out");
    let o = latdyn(&["run", suite.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(out.join("report/vehicles.md")).unwrap();
    for needle in ["## understeer", "## added-later", "### ford-escort", "### vw-vanagon", "### medium", "| Cαr |"] {
        assert!(md.contains(needle), "`{needle}` missing from the report:\n{md}");
    }
    // neutral to the rounding of the shipped values (9 decimals), against the medium preset's K
    let medium = latdyn::model::understeer_gradient(&latdyn::model::Preset::Medium.params());
    assert!(medium > 1e-3, "the medium preset understeers: {medium}");
    let study = latdyn::study::load(&suite.join("understeer.yaml")).unwrap();
    let shipped: Vec<_> = study.vehicles.iter().filter(|v| v.dir.ends_with("vehicles")).collect();
    assert_eq!(shipped.len(), 3);
    for v in shipped {
        let tire = |t: Option<&latdyn::model::TireFile>| t.map(|t| t.label());
        assert_eq!(tire(v.nominal.tires.front).as_deref(), Some("commonroad-pac2002.tir"), "{}", v.name);
        assert_eq!(tire(v.nominal.tires.rear).as_deref(), Some("commonroad-pac2002.tir"), "{}", v.name);
    }
    let normalized: Vec<_> = study.vehicles.iter().filter(|v| v.dir.ends_with("normalized-tires")).collect();
    assert_eq!(normalized.len(), 3);
    for v in normalized {
        assert!(!v.nominal.tires.any() && v.name.ends_with("-normalized"), "{}", v.name);
        let k = latdyn::model::understeer_gradient(&v.nominal);
        assert!(k.abs() < 1e-8 * medium, "{}: K = {k:e}", v.name);
    }
}

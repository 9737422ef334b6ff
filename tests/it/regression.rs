//! The regression stage end to end: statsmodels and exact arithmetic agree with latdyn's
//! Parquet, `latdyn fit` reproduces the run's fits byte for byte, and bad designs fail clearly.

use crate::common::*;
use std::path::Path;

fn run(study: &str, out: &Path) {
    let o = latdyn(&["run", study, "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn statsmodels_refits_every_model_to_1e_8_and_exact_arithmetic_to_1e_10() {
    let tmp = tempfile::tempdir().unwrap();
    let (fac, oat) = (tmp.path().join("fac"), tmp.path().join("oat"));
    run("studies/grau2002/factorial.yaml", &fac);
    run("studies/medium-mass-oat.yaml", &oat);
    let said = python_script("tests/interop/statsmodels_check.py", &[fac.to_str().unwrap(), oat.to_str().unwrap()]);
    assert!(said.contains(": 28 models, 176 terms") && said.contains(": 20 models, 40 terms"), "{said}");
    for block in ["table-5.2", "table-5.4"] {
        let exact = python_script("tests/interop/statsmodels_check.py", &["--exact", fac.to_str().unwrap(), block]);
        assert!(exact.starts_with("ok exact"), "{block}: {exact}");
    }
}

#[test]
fn fit_reruns_the_analysis_and_reproduces_fits_and_reports_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("fac");
    run("studies/grau2002/factorial.yaml", &out);
    let files = [
        "fits/models.parquet",
        "fits/terms.parquet",
        "report/table-5.2.md",
        "report/table-5.2.csv",
        "report/table-5.4.md",
    ];
    let before: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(out.join(f)).unwrap()).collect();
    std::fs::remove_dir_all(out.join("fits")).unwrap();
    std::fs::remove_dir_all(out.join("report")).unwrap();
    let o = latdyn(&["fit", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (f, b) in files.iter().zip(before) {
        assert_eq!(std::fs::read(out.join(f)).unwrap(), b, "{f} differs after `latdyn fit`");
    }
    let md = std::fs::read_to_string(out.join("report/table-5.2.md")).unwrap();
    assert!(md.contains("| STEADY STATE ANGULAR VELOCITY (y2) | y2 = "), "{md}");
    assert!(!md.contains("2026") && !md.contains("UTC"), "no dates in reports");
}

fn write_study(dir: &Path, name: &str, body: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn a_rank_deficient_design_reports_the_aliased_term_as_missing_with_a_note() {
    let tmp = tempfile::tempdir().unwrap();
    // Iz = 2·m at every point: Iz is aliased with m
    let study = write_study(tmp.path(), "alias.yaml", "name: alias\nvehicle: medium\nmaneuver: {duration_s: 3}\ndesign:\n  list:\n    - {m: 1000, iz: 2000}\n    - {m: 1200, iz: 2400}\n    - {m: 1500, iz: 3000}\n    - {m: 1800, iz: 3600}\n    - {m: 2000, iz: 4000}\nanalysis:\n  - kind: multiple\n    terms: [m, iz]\n    responses: [y2]\n");
    let out = tmp.path().join("out");
    run(&study, &out);
    let md = std::fs::read_to_string(out.join("report/multiple-1.md")).unwrap();
    assert!(md.contains("yaw_inertia_kgm2 aliased"), "{md}");
    assert!(md.contains("+ NA Iz"), "{md}");
    assert!(md.contains("rank = 2"), "{md}");
}

#[test]
fn more_terms_than_runs_is_a_clear_error_with_exit_2_and_the_runs_kept() {
    let tmp = tempfile::tempdir().unwrap();
    let study = write_study(tmp.path(), "few.yaml", "name: few\nvehicle: medium\nmaneuver: {duration_s: 3}\ndesign:\n  list:\n    - {m: 1000}\n    - {m: 1200}\n    - {m: 1500}\nanalysis:\n  - kind: multiple\n    terms: [m, iz, sf, krs]\n    interactions: pairwise\n");
    let out = tmp.path().join("out");
    let o = latdyn(&["run", &study, "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("11 terms but only 3 observations"), "{}", stderr(&o));
    assert!(out.join("manifest.json").exists(), "the runs already computed are kept");
}

//! Sampled designs and sensitivity analyses through the whole tool: studies run by the CLI,
//! refereed by SALib and pyDOE3 on the same runs, and reproducible byte for byte.

use crate::common::*;
use std::path::Path;

fn write_study(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(&p, text).unwrap();
    p
}

fn run_study(study: &Path, out: &Path, threads: &str) {
    let o = latdyn(&["run", study.to_str().unwrap(), "--out", out.to_str().unwrap(), "--threads", threads, "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

const SOBOL: &str = "name: sobol-check\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  sobol:\n    n: 256\n    second_order: true\n    seed: 7\n    factors:\n      m: {span_pct: 50}\n      iz: {span_pct: 50}\n      sf: {span_pct: 50}\n      b: {span_pct: 15}\nanalysis:\n  - kind: sobol\n    include_status: [ok, wheel_lift, two_wheel_lift]\n    responses: [y1, y2, y4, y7, y8]\n    resamples: 1000\n";

const MORRIS: &str = "name: morris-check\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  morris:\n    trajectories: 30\n    levels: 4\n    optimised_from: 60\n    seed: 3\n    factors:\n      m: {span_pct: 50}\n      iz: {span_pct: 50}\n      sf: {span_pct: 50}\n      krs: {span_pct: 50}\n      v: {min: 15, max: 30}\nanalysis:\n  - kind: morris\n    include_status: [ok, wheel_lift, two_wheel_lift]\n    responses: [y1, y2, y4, y7, y8]\n    resamples: 1000\n";

#[test]
fn sobol_indices_of_a_latdyn_study_equal_salibs_on_its_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let study = write_study(tmp.path(), "sobol", SOBOL);
    let out = tmp.path().join("out");
    run_study(&study, &out, "2");
    let report = python_script(
        "tests/oracle/salib_check.py",
        &[
            out.to_str().unwrap(),
            "sobol",
            "1",
            "0",
            "1000",
            "mass_kg",
            "yaw_inertia_kgm2",
            "stability_factor",
            "cg_to_rear_axle_m",
        ],
    );
    // 5 responses × (4 S1 + 4 ST + 6 S2)
    assert!(report.contains("compared 70 indices"), "{report}");
}

#[test]
fn morris_indices_of_a_latdyn_study_equal_salibs_on_its_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let study = write_study(tmp.path(), "morris", MORRIS);
    let out = tmp.path().join("out");
    run_study(&study, &out, "2");
    let report = python_script(
        "tests/oracle/salib_check.py",
        &[
            out.to_str().unwrap(),
            "morris",
            "0",
            "4",
            "1000",
            "mass_kg",
            "yaw_inertia_kgm2",
            "stability_factor",
            "rear_roll_stiffness_coeff",
            "speed_mps",
        ],
    );
    assert!(report.contains("compared 75 indices"), "{report}");
}

/// Every file of an output folder (runs, fits, report) by relative path; the manifest records
/// the thread count and wall time, so it and the progress journal are left out.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = walk(dir)
        .into_iter()
        .filter(|p| !p.ends_with(".latdyn.lock") && !p.ends_with("manifest.json") && !p.ends_with(".progress.json"))
        .map(|p| (p.strip_prefix(dir).unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap()))
        .collect();
    out.sort();
    out
}

#[test]
fn sobol_and_morris_studies_are_byte_identical_on_rerun_and_across_thread_counts() {
    let tmp = tempfile::tempdir().unwrap();
    for (name, text) in [("sobol", SOBOL), ("morris", MORRIS)] {
        let study = write_study(tmp.path(), name, text);
        let (a, b) = (tmp.path().join(format!("{name}-1")), tmp.path().join(format!("{name}-2")));
        run_study(&study, &a, "1");
        run_study(&study, &b, "2");
        let (fa, fb) = (files(&a), files(&b));
        assert!(
            fa.iter().any(|(p, _)| p == "fits/sensitivity.parquet"),
            "{:?}",
            fa.iter().map(|f| &f.0).collect::<Vec<_>>()
        );
        assert_eq!(fa.len(), fb.len());
        for ((pa, ba), (pb, bb)) in fa.iter().zip(&fb) {
            assert_eq!(pa, pb);
            assert!(ba == bb, "{name}: {pa} differs between 1 and 2 threads");
        }
    }
}

#[test]
fn response_surface_points_in_the_runs_table_are_pydoe3s_in_coded_and_physical_units() {
    let tmp = tempfile::tempdir().unwrap();
    let ccd = "name: ccd\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  central_composite:\n    alpha: orthogonal\n    center_points: [2, 3]\n    factors:\n      m: {span_pct: 40}\n      iz: {min: 1500, max: 2900}\n      sf: {span_pct: 20}\nanalysis:\n  - kind: quadratic\n    responses: [y1, y2]\n";
    let bb = "name: bb\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  box_behnken:\n    center_points: 2\n    factors:\n      m: {span_pct: 40}\n      iz: {min: 1500, max: 2900}\n      sf: {span_pct: 20}\n      krs: {span_pct: 50}\n";
    for (name, text, call) in [
        ("ccd", ccd, "pyDOE3.ccdesign(3, center=(2, 3), alpha='orthogonal', face='circumscribed')"),
        ("bb", bb, "pyDOE3.bbdesign(4, center=2)"),
    ] {
        let study = write_study(tmp.path(), name, text);
        let out = tmp.path().join(name);
        run_study(&study, &out, "2");
        let script = format!(
            r#"
import glob, sys, numpy as np, pandas as pd, pyDOE3
runs = pd.concat([pd.read_parquet(f) for f in sorted(glob.glob("{out}/runs/*.parquet"))]).sort_values("run_id")
ref = {call}
coded = runs[[c for c in runs.columns if c.startswith("coded_")]].to_numpy()
assert coded.shape == ref.shape, (coded.shape, ref.shape)
assert np.array_equal(coded, ref), (coded, ref)
lo = {{"mass_kg": 1500 * 0.6, "yaw_inertia_kgm2": 1500.0, "stability_factor": 1.41 * 0.8, "rear_roll_stiffness_coeff": 0.5}}
hi = {{"mass_kg": 1500 * 1.4, "yaw_inertia_kgm2": 2900.0, "stability_factor": 1.41 * 1.2, "rear_roll_stiffness_coeff": 1.5}}
for j, c in enumerate([c for c in runs.columns if c.startswith("coded_")]):
    p = c[len("coded_"):]
    want = (lo[p] + hi[p]) / 2 + ref[:, j] * (hi[p] - lo[p]) / 2
    assert np.allclose(runs[p].to_numpy(), want, rtol=1e-14, atol=0), (p, runs[p].to_numpy(), want)
print(len(runs))
"#,
            out = out.display()
        );
        let py = std::process::Command::new(python()).args(["-c", &script]).output().unwrap();
        assert!(py.status.success(), "{name}: {}\n{}", stdout(&py), stderr(&py));
    }
    let stationary = tmp.path().join("ccd/fits/stationary_points.parquet");
    assert!(stationary.exists(), "the quadratic analysis writes its stationary points");
}

#[test]
fn a_quadratic_surface_equals_statsmodels_ols_with_squares_and_products() {
    let tmp = tempfile::tempdir().unwrap();
    let text = "name: lhs\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  latin_hypercube:\n    n: 80\n    seed: 5\n    factors:\n      m: {span_pct: 40}\n      iz: {span_pct: 40}\n      sf: {span_pct: 30}\nanalysis:\n  - kind: quadratic\n    name: surface\n    responses: [y1, y2]\n";
    let study = write_study(tmp.path(), "lhs", text);
    let out = tmp.path().join("out");
    run_study(&study, &out, "2");
    let script = format!(
        r#"
import glob, numpy as np, pandas as pd, statsmodels.formula.api as smf
runs = pd.concat([pd.read_parquet(f) for f in sorted(glob.glob("{out}/runs/*.parquet"))]).sort_values("run_id")
models = pd.read_parquet("{out}/fits/models.parquet")
terms = pd.read_parquet("{out}/fits/terms.parquet")
names = {{"Intercept": "intercept"}}
for r in ["steady_vy_mps", "steady_yaw_rate_radps"]:
    f = smf.ols(r + " ~ mass_kg + yaw_inertia_kgm2 + stability_factor + mass_kg:yaw_inertia_kgm2 + mass_kg:stability_factor"
                " + yaw_inertia_kgm2:stability_factor + I(mass_kg**2) + I(yaw_inertia_kgm2**2) + I(stability_factor**2)", runs).fit()
    m = models[(models.response == r) & (models.kind == "quadratic")].iloc[0]
    assert abs(m.r_squared - f.rsquared) <= 1e-9 * max(1, abs(f.rsquared)), (m.r_squared, f.rsquared)
    assert abs(m.f_statistic - f.fvalue) <= 1e-6 * abs(f.fvalue), (m.f_statistic, f.fvalue)
    mine = terms[terms.model_id == m.model_id].set_index("term")
    for name, value in f.params.items():
        key = names.get(name, name.replace(" ** ", "^"))
        got = mine.loc[key, "estimate"]
        se = f.bse[name]
        assert abs(got - value) <= 1e-6 * max(abs(value), se), (r, name, got, value)
print("ok")
"#,
        out = out.display()
    );
    let py = std::process::Command::new(python()).args(["-c", &script]).output().unwrap();
    assert!(py.status.success(), "{}\n{}", stdout(&py), stderr(&py));
}

#[test]
fn a_sobol_response_with_failed_runs_is_refused_not_silently_estimated_from_the_rest() {
    let tmp = tempfile::tempdir().unwrap();
    // peak times (y5) are missing where the response never peaks in the window
    let text = "name: gaps\nvehicle: medium\nmodel: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}\ndesign:\n  sobol:\n    n: 64\n    seed: 1\n    factors:\n      m: {span_pct: 50}\n      iz: {span_pct: 50}\n      sf: {span_pct: 50}\n      krs: {span_pct: 50}\nanalysis:\n  - kind: sobol\n    name: strict\n    responses: [y1, y5]\n  - kind: sobol\n    name: dropping\n    responses: [y5]\n    drop_incomplete: true\n";
    let study = write_study(tmp.path(), "gaps", text);
    let out = tmp.path().join("out");
    run_study(&study, &out, "2");
    let script = format!(
        r#"
import pandas as pd
s = pd.read_parquet("{out}/fits/sensitivity.parquet")
runs = pd.read_parquet("{out}/runs")
missing = runs["peak_time_vy_s"].isna().sum()
assert missing > 0, "the test needs a response with gaps"
strict = s[(s.analysis == "strict") & (s.response == "peak_time_vy_s")]
assert strict.estimate.isna().all(), strict
assert strict.notes.str.contains("not estimated").all(), strict.notes.iloc[0]
assert strict.notes.str.contains("base samples").all()
full = s[(s.analysis == "strict") & (s.response == "steady_vy_mps")]
assert full.estimate.notna().all() and (full.n_samples == 64).all()
drop = s[(s.analysis == "dropping")]
assert drop.estimate.notna().all(), drop
assert (drop.n_samples < 64).all() and drop.notes.str.contains("may be biased").all(), drop.notes.iloc[0]
print(missing, drop.n_samples.iloc[0])
"#,
        out = out.display()
    );
    let py = std::process::Command::new(python()).args(["-c", &script]).output().unwrap();
    assert!(py.status.success(), "{}\n{}", stdout(&py), stderr(&py));
}

#[test]
fn a_sobol_study_sharded_resumed_and_merged_gives_the_single_runs_indices() {
    let tmp = tempfile::tempdir().unwrap();
    let study = write_study(tmp.path(), "sobol", SOBOL);
    let s = study.to_str().unwrap();
    let (single, sharded) = (tmp.path().join("single"), tmp.path().join("sharded"));
    run_study(&study, &single, "2");
    let sh = sharded.to_str().unwrap();
    // small files so that a shard has parts to keep on resume
    let common = ["--out", sh, "--quiet", "--runs-per-file", "256"];
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let o = latdyn(&[&["run", s, "--shard", &shard][..], &common[..]].concat());
        assert!(o.status.success(), "{}", stderr(&o));
    }
    // shard 2 interrupted after its first parts: a finished shard keeps no journal, so its
    // manifest becomes the journal an interrupted one leaves; its later parts go; resume it
    let dir = sharded.join("runs/shard-2-of-3");
    let mut parts: Vec<_> = walk(&dir).into_iter().filter(|p| p.extension().is_some_and(|e| e == "parquet")).collect();
    parts.sort();
    assert!(parts.len() >= 3, "{parts:?}");
    for p in &parts[2..] {
        std::fs::remove_file(p).unwrap();
    }
    let journal = dir.join(latdyn::store::manifest::PROGRESS);
    std::fs::rename(dir.join(latdyn::store::manifest::SHARD_MANIFEST), &journal).unwrap();
    let kept = |p: &Path| std::fs::metadata(p).unwrap().modified().unwrap();
    let before = (kept(&parts[0]), kept(&parts[1]));
    let o = latdyn(&[&["run", s, "--shard", "2/3", "--resume"][..], &common[..]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!((kept(&parts[0]), kept(&parts[1])), before, "resume keeps the complete parts");
    assert!(parts[2..].iter().all(|p| p.exists()), "resume computes the missing parts");
    assert!(!journal.exists(), "the resumed shard, finished, keeps no journal");
    let o = latdyn(&["merge", sh, "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["fits/sensitivity.parquet", "fits/sensitivity_convergence.parquet", "report/sobol-1.md"] {
        assert_eq!(std::fs::read(sharded.join(f)).unwrap(), std::fs::read(single.join(f)).unwrap(), "{f}");
    }
}

#[test]
fn the_sensitivity_suite_writes_every_report_non_empty_naming_its_analysis() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("sensitivity");
    run_study(&repo("studies/sensitivity"), &out, "2");
    let n = assert_reports_name_what_they_hold(&out);
    assert!(n >= 12, "{n} report files");
}

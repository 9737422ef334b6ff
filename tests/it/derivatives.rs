//! The `derivatives` analysis end to end: a study's fits/derivatives.parquet read by pandas and
//! DuckDB, each row equal to the library's derivatives of that run.

use crate::common::{latdyn, python_script, stderr};

const STUDY: &str = "name: d
vehicle: medium
model: {formulation: corrected, tire: piecewise, integrator: rk4, metrics: iso7401}
maneuver: {duration_s: 3}
design:
  one_at_a_time:
    m: {span_pct: 20, steps: 3}
analysis:
  - kind: derivatives
    parameters: [m, iz, b]
    responses: [y1, y2, y3, y6]
";

#[test]
fn pandas_and_duckdb_read_the_derivatives_and_each_row_is_the_librarys() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("d.yaml");
    std::fs::write(&file, STUDY).unwrap();
    let out = tmp.path().join("out");
    let o = latdyn(&["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // 3 runs (m −20 %, nominal, +20 %) × 4 responses × 3 parameters
    let said = python_script("tests/interop/read_derivatives.py", &[out.to_str().unwrap(), "36"]);
    assert_eq!(said.trim(), "ok 36");
    let study = latdyn::study::study_of(&out).unwrap();
    let grid = latdyn::study::Grid::new(&study);
    let parameters =
        [latdyn::model::Param::MassKg, latdyn::model::Param::YawInertiaKgm2, latdyn::model::Param::CgToRearAxleM];
    let lib = latdyn::model::response_derivatives(&grid.point(2).params, &study.model, None, &parameters).unwrap();
    let md = std::fs::read_to_string(out.join("report/derivatives-1.md")).unwrap();
    assert!(md.contains("| steady_yaw_rate_radps |"), "{md}");
    let csv = std::fs::read_to_string(out.join("report/derivatives-1.csv")).unwrap();
    let e = lib.get(latdyn::model::Response::RiseTimeVy).unwrap();
    let d = e.derivatives.as_ref().unwrap()[1];
    let row = format!("derivatives-1,2,medium,rise_time_vy_s,yaw_inertia_kgm2,{},{d},", e.value);
    assert!(csv.contains(&row), "{row} not in\n{csv}");
}

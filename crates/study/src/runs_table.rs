//! The runs table: one row per run, its columns described for the store, the study in the footer.

use crate::designs::{Method, SampleTag};
use crate::grid::RunPoint;
use crate::spec::Study;
use latdyn_core::Named;
use latdyn_model::{HandlingMetrics, Param, Params, Response, RunOutcome};
use latdyn_store::table::{Column, Values, WriteOptions};

/// Key-value metadata keys every runs file carries.
pub(crate) const META_VERSION: &str = "latdyn.version";
pub(crate) const META_SHA256: &str = "latdyn.study_sha256";
pub(crate) const META_YAML: &str = "latdyn.study_yaml";

/// Column name of the level index of a varied parameter.
pub(crate) fn level_column(p: Param) -> String {
    format!("{}_level", p.name())
}

/// Column name of a response-surface point's coded coordinate.
pub(crate) fn coded_column(p: Param) -> String {
    format!("coded_{}", p.name())
}

/// Writer options of a runs file: row groups of `row_group_rows`, the study in the footer.
pub(crate) fn write_options(study: &Study, row_group_rows: usize) -> WriteOptions {
    WriteOptions {
        row_group_rows: Some(row_group_rows),
        chunk_statistics: true,
        metadata: vec![
            (META_VERSION.to_string(), env!("CARGO_PKG_VERSION").to_string()),
            (META_SHA256.to_string(), study.sha256()),
            (META_YAML.to_string(), study.canonical_yaml()),
        ],
    }
}

/// The columns of `rows`, in the runs table's order, with their handling metrics (`metrics[i]` of `rows[i]`; a study that is not
/// [`Study::extended`] writes none, and the step-steer layout).
pub(crate) fn columns_with_metrics(
    study: &Study,
    rows: &[(RunPoint, RunOutcome)],
    metrics: &[HandlingMetrics],
) -> Vec<Column> {
    let strs = |f: &dyn Fn(&(RunPoint, RunOutcome)) -> Option<String>| Values::Str(rows.iter().map(f).collect());
    let f64s = |f: &dyn Fn(&(RunPoint, RunOutcome)) -> Option<f64>| Values::F64(rows.iter().map(f).collect());
    let mut cols = vec![
        Column::new("run_id", false, Values::I64(rows.iter().map(|r| Some(r.0.run_id as i64)).collect())),
        Column::new("study", false, strs(&|_| Some(study.name.clone()))),
        Column::new("vehicle", false, strs(&|r| Some(study.vehicles[r.0.vehicle].name.clone()))),
        Column::new("varied_parameter", true, strs(&|r| r.0.varied.map(|p| p.name().to_string()))),
        Column::new("variation_pct", true, f64s(&|r| r.0.variation_pct)),
    ];
    for (i, axis) in study.design.axes().iter().enumerate() {
        cols.push(Column::new(
            level_column(axis.param),
            true,
            Values::I32(rows.iter().map(|r| r.0.levels[i]).collect()),
        ));
    }
    if let Some(d) = study.design.sampled() {
        let tag = |r: &(RunPoint, RunOutcome)| r.0.sample.clone().expect("a sampled design's run is tagged");
        let i64s = |f: &dyn Fn(SampleTag) -> Option<i64>| Values::I64(rows.iter().map(|r| f(tag(r))).collect());
        cols.push(Column::new("sample_index", false, i64s(&|t| Some(t.index as i64))));
        match d.method {
            Method::Sobol { .. } => {
                cols.push(Column::new("sample_block", false, strs(&|r| tag(r).block.map(|b| b.name().to_string()))));
                cols.push(Column::new("sample_factor", true, strs(&|r| tag(r).factor.map(|p| p.name().to_string()))));
            }
            Method::Morris { .. } => {
                cols.push(Column::new("trajectory", false, i64s(&|t| t.trajectory.map(|x| x.0 as i64))));
                cols.push(Column::new("trajectory_step", false, i64s(&|t| t.trajectory.map(|x| x.1 as i64))));
            }
            _ => {}
        }
        if d.method.kind().is_coded() {
            for (i, f) in d.factors.iter().enumerate() {
                cols.push(Column::new(coded_column(f.param), false, f64s(&|r| tag(r).coded.get(i).copied())));
            }
        }
    }
    for p in study.param_columns() {
        // the GVWR in effect: a run's mass where the study gives none
        let value = |q: &Params| {
            if p == Param::GrossVehicleWeightRatingKg {
                q.gross_vehicle_weight_rating()
            } else {
                q.get(p)
            }
        };
        cols.push(Column::new(p.name(), false, f64s(&|r| Some(value(&r.0.params)))));
    }
    let m = &study.model;
    for (name, value) in [
        ("formulation", m.formulation.name()),
        ("tire", m.tire.name()),
        ("integrator", m.integrator.name()),
        ("metrics", m.metrics.name()),
    ] {
        if name == "tire" {
            // a run on property-file tires names its files, "front.tir/rear.tir" (`-`: the curve)
            let tire = |p: &Params| if p.tires.any() { p.tires.label() } else { value.to_string() };
            cols.push(Column::new(name, false, strs(&|r| Some(tire(&r.0.params)))));
            continue;
        }
        cols.push(Column::new(name, false, strs(&|_| Some(value.to_string()))));
    }
    // a vehicle with a variable steering ratio names its table's file (nullable: the others have none)
    if study.vehicles.iter().any(|v| v.nominal.steering_ratio_table.is_some()) {
        let table = |p: &Params| p.steering_ratio_table.map(|t| t.label());
        cols.push(Column::new("steering_ratio_table", true, strs(&|r| table(&r.0.params))));
    }
    if study.extended {
        cols.push(Column::new("maneuver", false, strs(&|_| Some(study.maneuver.kind.name().to_string()))));
    }
    for r in Response::ALL {
        cols.push(Column::new(r.name(), true, f64s(&|row| r.of(&row.1.response))));
    }
    if study.extended {
        for &m in study.maneuver.kind.metrics() {
            let v = Values::F64((0..rows.len()).map(|i| metrics.get(i).and_then(|x| x.get(m))).collect());
            cols.push(Column::new(m.name(), true, v));
        }
    }
    cols.push(Column::new("status", false, strs(&|r| Some(r.1.status.name().to_string()))));
    cols.push(Column::new("status_time_s", true, f64s(&|r| r.1.status_time_s)));
    cols
}

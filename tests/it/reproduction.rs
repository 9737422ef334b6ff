//! The README's main command: `latdyn run studies/grau2002` produces every table, figure and
//! report file, its cells equal what `latdyn fit` gives on the same runs, and a second run is
//! byte-identical.

use crate::common::*;
use latdyn::model::Named;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn run_suite(out: &Path) {
    let o = latdyn(&["run", "studies/grau2002", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("grau2002: report -> "), "the run ends by naming the report: {}", stderr(&o));
}

fn report_files(out: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    for p in walk(out) {
        let rel = p.strip_prefix(out).unwrap().to_path_buf();
        let keep =
            rel.starts_with("report") || rel.components().any(|c| c.as_os_str() == "report" || c.as_os_str() == "fits");
        if keep {
            files.insert(rel, std::fs::read(&p).unwrap());
        }
    }
    files
}

/// A model's key in a fits folder: (analysis, vehicle, response, parameter).
type ModelKey = (String, String, String, String);
/// A model's (slope, r², F), each absent where the fit has none.
type ModelStats = (Option<f64>, Option<f64>, Option<f64>);

/// Model statistics of one fits folder: key → (slope, r², F).
fn models(dir: &Path) -> BTreeMap<ModelKey, ModelStats> {
    let file = std::fs::File::open(dir.join("fits/models.parquet")).unwrap();
    let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file).unwrap().build().unwrap();
    let mut out = BTreeMap::new();
    for b in reader.map(|b| b.unwrap()) {
        let (an, ve, re, pa) =
            (str_col(&b, "analysis"), str_col(&b, "vehicle"), str_col(&b, "response"), str_col(&b, "parameter"));
        let (sl, r2, f) = (f64_col(&b, "slope"), f64_col(&b, "r_squared"), f64_col(&b, "f_statistic"));
        let get = |a: &arrow::array::Float64Array, i| (!arrow::array::Array::is_null(a, i)).then(|| a.value(i));
        for i in 0..b.num_rows() {
            let param = if arrow::array::Array::is_null(pa, i) { String::new() } else { pa.value(i).to_string() };
            out.insert(
                (an.value(i).into(), ve.value(i).into(), re.value(i).into(), param),
                (get(sl, i), get(r2, i), get(f, i)),
            );
        }
    }
    out
}

/// The findings of comparison.md that are words, not numbers (those are formatted from the
/// results): each checked against the suite's outputs, so that one going stale fails here.
fn the_findings_words_hold(out: &Path) {
    let text = std::fs::read_to_string(out.join("report/comparison.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let sign = |x: f64| x.signum();
    let mut slopes = 0;
    for row in rdr.records() {
        let r = row.unwrap();
        let (source, item) = (&r[0], &r[3]);
        if source != "Table 5.1" || !(item == "slope S.F." || item == "slope krs") {
            continue;
        }
        let (published, thesis, flipped): (f64, f64, f64) =
            (r[5].parse().unwrap(), r[6].parse().unwrap(), r[8].parse().unwrap());
        if published == 0.0 {
            continue;
        }
        slopes += 1;
        // "Table 5.1's S.F. and krs slopes take the published signs"
        assert_eq!(sign(thesis), sign(published), "{} {item}: the listing's sign", &r[2]);
        // "Flipping the sign of B's rear term flips the sign of every S.F. effect"
        if item == "slope S.F." {
            assert_eq!(sign(flipped), -sign(published), "{} {item}: B's rear sign flipped", &r[2]);
        }
    }
    assert_eq!(slopes, 15, "Table 5.1's non-zero S.F. and krs slopes");
    // "the height grid (exp-sf-via-height-oat) flips them. With B's rear sign flipped it is the
    // reverse (exp-sf-via-height-flipped-b-oat), but then the sizes do not match"
    let published = std::fs::read_to_string(repo("data/published/grau2002/table_5_1.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(published.as_bytes());
    let (height, flipped_height) =
        (models(&out.join("exp-sf-via-height-oat")), models(&out.join("exp-sf-via-height-flipped-b-oat")));
    for row in rdr.records() {
        let r = row.unwrap();
        let (response, parameter, slope): (&str, &str, f64) = (&r[2], &r[4], r[5].parse().unwrap());
        if parameter != "stability_factor" || slope == 0.0 {
            continue;
        }
        let key = ("table-5.1".to_string(), "medium".to_string(), response.to_string(), "cg_height_m".to_string());
        let (h, f) = (height[&key].0.unwrap(), flipped_height[&key].0.unwrap());
        assert_eq!(sign(h), -sign(slope), "{response}: the height grid flips the published sign");
        assert_eq!(sign(f), sign(slope), "{response}: with B's rear sign flipped the height grid has it");
        assert!(((f - slope) / slope).abs() > 0.1, "{response}: the flipped height grid's size {f} matches {slope}");
    }
}

#[test]
fn the_main_command_writes_every_table_figure_and_report_and_twice_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    run_suite(&a);
    assert_reports_name_what_they_hold(&a);
    let report = a.join("report");
    for f in ["comparison.md", "comparison.csv", "corrected.md"] {
        assert!(report.join(f).is_file(), "{f}");
    }
    for set in ["", "flipped-b/", "corrected/"] {
        for n in 1..=40 {
            for ext in ["png", "svg"] {
                let p = report.join(format!("figures/{set}fig_5_{n:02}.{ext}"));
                assert!(p.is_file() && std::fs::metadata(&p).unwrap().len() > 1000, "{}", p.display());
            }
        }
    }
    for stem in ["fig_A1", "fig_A2", "fig_A3", "fig_A4", "fig_A5", "fig_A6", "fig_A7", "fig_A8", "fig_4_2"] {
        for ext in ["png", "svg"] {
            assert!(report.join(format!("figures/{stem}.{ext}")).is_file(), "{stem}.{ext}");
        }
    }
    for study in ["oat", "factorial", "flipped-b-oat", "flipped-b-factorial", "corrected-oat", "corrected-factorial"] {
        assert!(a.join(study).join("fits/models.parquet").is_file(), "{study}");
        assert!(a.join(study).join("manifest.json").is_file(), "{study}");
    }
    assert!(report.join("sensitivity.md").is_file());
    for (committed, written) in [
        ("docs/figures/sobol-thesis-steady_vy_mps.png", "sobol/report/sobol-medium-steady_vy_mps.png"),
        ("docs/figures/sobol-corrected-steady_vy_mps.png", "corrected-sobol/report/sobol-medium-steady_vy_mps.png"),
    ] {
        let same = std::fs::read(repo(committed)).unwrap() == std::fs::read(a.join(written)).unwrap();
        assert!(same, "the README's {committed} is stale: copy it from the suite's {written}");
    }
    the_findings_words_hold(&a);
    let svg = std::fs::read_to_string(report.join("figures/fig_5_06.svg")).unwrap();
    assert!(svg.contains("Variation of Steady State Angular Velocity") && svg.contains("Variation of b, %"));
    run_suite(&b);
    let (fa, fb) = (report_files(&a), report_files(&b));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    for (k, v) in &fa {
        assert!(v == &fb[k], "{} differs between two runs", k.display());
    }
    assert!(fa.len() > 300, "{} report files", fa.len());
}

#[test]
fn every_reported_cell_equals_what_latdyn_fit_gives_on_the_same_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("g");
    run_suite(&out);
    // refit each study the comparison reads from its runs alone
    for study in ["oat", "factorial", "flipped-b-oat", "flipped-b-factorial"] {
        std::fs::remove_dir_all(out.join(study).join("fits")).unwrap();
        let o = latdyn(&["fit", out.join(study).to_str().unwrap(), "--quiet"]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let fits = |s: &str| models(&out.join(s));
    let (oat, fac, foat, ffac) = (fits("oat"), fits("factorial"), fits("flipped-b-oat"), fits("flipped-b-factorial"));
    let text = std::fs::read_to_string(out.join("report/comparison.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let mut checked = 0;
    for row in rdr.records() {
        let r = row.unwrap();
        let (source, response, item, vehicle) = (&r[0], &r[2], &r[3], &r[4]);
        let parse = |s: &str| (!s.is_empty()).then(|| s.parse::<f64>().unwrap());
        let (thesis, flipped) = (parse(&r[6]), parse(&r[8]));
        let expect = |oat_fits: &BTreeMap<_, _>, fac_fits: &BTreeMap<_, _>| -> Option<Option<f64>> {
            let table = match source {
                "Table 5.2" => "table-5.2",
                "Table 5.3" => "table-5.3",
                "Table 5.4" => "table-5.4",
                _ => "table-5.1",
            };
            if source == "Table 5.1" {
                let (kind, label) = item.split_once(' ')?;
                let param = latdyn::model::Param::ALL.iter().copied().find(|p| p.label() == label)?;
                let m: &(Option<f64>, Option<f64>, Option<f64>) = oat_fits.get(&(
                    table.to_string(),
                    vehicle.to_string(),
                    response.to_string(),
                    param.name().to_string(),
                ))?;
                return Some(if kind == "slope" { m.0 } else { m.1 });
            }
            if source.starts_with("Table") && (item == "F" || item == "R²") {
                let m: &(Option<f64>, Option<f64>, Option<f64>) =
                    fac_fits.get(&(table.to_string(), "medium".to_string(), response.to_string(), String::new()))?;
                return Some(if item == "F" { m.2 } else { m.1 });
            }
            None
        };
        if let (Some(t), Some(f)) = (expect(&oat, &fac), expect(&foat, &ffac)) {
            assert_eq!(thesis, t, "{source} {response} {item} (thesis)");
            assert_eq!(flipped, f, "{source} {response} {item} (B's rear sign flipped)");
            checked += 1;
        }
    }
    assert_eq!(checked, 80 + 2 * (8 + 3 + 8), "Table 5.1 cells and every F and R²");
}

#[test]
fn the_required_cells_are_within_10_pct_or_explained_by_an_experiment() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("g");
    run_suite(&out);
    let text = std::fs::read_to_string(out.join("report/comparison.csv")).unwrap();
    let mut rdr = csv::Reader::from_reader(text.as_bytes());
    let mut required = 0;
    let mut irreproducible = Vec::new();
    for row in rdr.records() {
        let r = row.unwrap();
        let (source, response, item, explanation) = (&r[0], &r[2], &r[3], &r[10]);
        let within = |s: &str| s.parse::<f64>().is_ok_and(|d| d.abs() <= 10.0);
        let table_5_1_row = source == "Table 5.1" && ["b", "m", "Iz"].iter().any(|p| item.ends_with(&format!(" {p}")));
        let r2_row = source == "Table 5.2"
            && item == "R²"
            && ["steady_yaw_rate_radps", "peak_to_steady_yaw_rate"].contains(&response);
        if !(table_5_1_row || r2_row) {
            continue;
        }
        required += 1;
        if within(&r[7]) || within(&r[9]) {
            continue;
        }
        assert!(
            !explanation.is_empty() && !explanation.starts_with("unexplained") && !explanation.starts_with("possibly"),
            "{source} {response} {item} is beyond 10 % without an explanation from an experiment: {explanation}"
        );
        if explanation.starts_with("not reproducible from the listing") {
            assert!(
                explanation.contains("exp-variant-") && explanation.contains("Table 5.2"),
                "{response} {item}: the variants and Table 5.2 back the claim: {explanation}"
            );
            irreproducible.push(format!("{response} {item}"));
        }
        if r2_row {
            assert!(
                r[7].parse::<f64>().unwrap().abs() < 1.0,
                "the printed listing reproduces Table 5.2's R² of {response}"
            );
        }
    }
    assert_eq!(required, 8 * 3 * 2 + 2);
    // statsmodels and NumPy's random numbers redo the scatter tests behind two of them
    let checked = python_script("tests/interop/scatter_check.py", &[out.to_str().unwrap()]);
    assert!(
        checked.contains("peak_to_steady_yaw_rate r² b") && checked.contains("rise_time_yaw_rate_s r² b"),
        "{checked}"
    );
    // the cells the experiments show the listing cannot give, consistently with the other tables
    assert_eq!(
        irreproducible,
        ["rise_time_yaw_rate_s r² b", "peak_to_steady_vy slope Iz", "peak_to_steady_yaw_rate r² b"],
        "the set of required cells the listing cannot reproduce changed"
    );
}

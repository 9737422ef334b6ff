//! Helpers shared by the integration tests.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

pub(crate) const LATDYN: &str = env!("CARGO_BIN_EXE_latdyn");

/// Every model choice: formulations × tires × integrators × metrics, in declaration order.
pub(crate) fn every_model() -> Vec<latdyn::model::ModelConfig> {
    use latdyn::model::{Formulation, Integrator, MetricsDef, ModelConfig, Named, TireModel};
    let mut out = Vec::new();
    for &formulation in Formulation::ALL {
        for &tire in TireModel::ALL {
            for &integrator in Integrator::ALL {
                for &metrics in MetricsDef::ALL {
                    out.push(ModelConfig { formulation, tire, integrator, metrics });
                }
            }
        }
    }
    out
}

pub(crate) fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Runs the latdyn binary with `args` in `dir`.
pub(crate) fn latdyn_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(LATDYN).args(args).current_dir(dir).output().expect("latdyn runs")
}

pub(crate) fn latdyn(args: &[&str]) -> Output {
    latdyn_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

pub(crate) fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

pub(crate) fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The venv interpreter with pyarrow, pandas, DuckDB and statsmodels (created on first use).
pub(crate) fn python() -> &'static Path {
    static PY: OnceLock<PathBuf> = OnceLock::new();
    PY.get_or_init(|| {
        let out = Command::new(repo("tests/support/python-env")).output().expect("python-env runs");
        assert!(out.status.success(), "could not set up the Python test tools: {}", stderr(&out));
        PathBuf::from(stdout(&out).trim())
    })
}

/// Runs a Python test script; panics with its output when it fails.
pub(crate) fn python_script(script: &str, args: &[&str]) -> String {
    let out = Command::new(python()).arg(repo(script)).args(args).output().expect("python runs");
    assert!(out.status.success(), "{script} failed:\n{}\n{}", stdout(&out), stderr(&out));
    stdout(&out)
}

/// Reads every row of the runs files under `dir/runs` into arrow batches.
pub(crate) fn read_runs(dir: &Path) -> Vec<arrow::array::RecordBatch> {
    let mut files: Vec<PathBuf> =
        walk(&dir.join("runs")).into_iter().filter(|p| p.extension().is_some_and(|e| e == "parquet")).collect();
    files.sort();
    let mut out = Vec::new();
    for f in files {
        let file = std::fs::File::open(&f).unwrap();
        let reader =
            parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file).unwrap().build().unwrap();
        out.extend(reader.map(|b| b.unwrap()));
    }
    out
}

pub(crate) fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(walk(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

pub(crate) fn f64_col<'a>(b: &'a arrow::array::RecordBatch, name: &str) -> &'a arrow::array::Float64Array {
    b.column_by_name(name).unwrap_or_else(|| panic!("column {name}")).as_any().downcast_ref().unwrap()
}

pub(crate) fn str_col<'a>(b: &'a arrow::array::RecordBatch, name: &str) -> &'a arrow::array::StringArray {
    b.column_by_name(name).unwrap_or_else(|| panic!("column {name}")).as_any().downcast_ref().unwrap()
}

/// Every row of a folder's runs files, as text, sorted by run_id.
pub(crate) fn rows_by_run_id(dir: &Path) -> Vec<(i64, String)> {
    let mut all: Vec<(i64, String)> = Vec::new();
    for b in read_runs(dir) {
        let ids =
            b.column_by_name("run_id").unwrap().as_any().downcast_ref::<arrow::array::Int64Array>().unwrap().clone();
        for i in 0..b.num_rows() {
            let cols: Vec<String> = (0..b.num_columns())
                .map(|c| arrow::util::display::array_value_to_string(b.column(c), i).unwrap())
                .collect();
            all.push((ids.value(i), cols.join("|")));
        }
    }
    all.sort();
    all
}

/// Every report file of a suite's output folder `out` is non-empty and names what it holds: an
/// analysis block's `<study>/report/<name>.md` opens with `# <name> (`, its `.csv` has an
/// `analysis` header and rows of `<name>`; a suite's own `report/*.md` opens with a `# ` title;
/// figures are PNG or SVG. Returns how many files it checked.
pub(crate) fn assert_reports_name_what_they_hold(out: &Path) -> usize {
    let mut checked = 0;
    for p in walk(out) {
        let rel = p.strip_prefix(out).unwrap();
        let parts: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
        let Some(at) = parts.iter().position(|c| c == "report") else { continue };
        let bytes = std::fs::read(&p).unwrap();
        assert!(!bytes.is_empty(), "{} is empty", rel.display());
        let block = at == 1 && parts.len() == 3;
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        let text = || String::from_utf8(bytes.clone()).unwrap();
        match p.extension().and_then(|e| e.to_str()) {
            Some("md") => {
                let t = text();
                let title = t.lines().next().unwrap_or("");
                assert!(title.starts_with("# ") && title.len() > 2, "{}: no title: {title}", rel.display());
                if block {
                    assert!(
                        title.starts_with(&format!("# {stem} (")),
                        "{}: the title names no analysis: {title}",
                        rel.display()
                    );
                }
                assert!(t.lines().count() > 2, "{}: a title and nothing else", rel.display());
            }
            Some("csv") => {
                let t = text();
                let mut lines = t.lines();
                let header = lines.next().unwrap_or("");
                let rows: Vec<&str> = lines.collect();
                assert!(!rows.is_empty(), "{}: a header and no rows", rel.display());
                if block {
                    assert!(header.starts_with("analysis,"), "{}: header {header}", rel.display());
                    for r in &rows {
                        assert!(
                            r.starts_with(&format!("{stem},")),
                            "{}: a row of another analysis: {r}",
                            rel.display()
                        );
                    }
                }
            }
            Some("png") => assert!(bytes.starts_with(b"\x89PNG"), "{} is no PNG", rel.display()),
            Some("svg") => assert!(text().contains("<svg"), "{} is no SVG", rel.display()),
            other => panic!("{}: a report file of unexpected kind {other:?}", rel.display()),
        }
        checked += 1;
    }
    assert!(checked > 0, "no report files under {}", out.display());
    checked
}

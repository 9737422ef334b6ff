//! A folder of studies run together (`latdyn run DIR`), with an optional `suite.yaml` naming the
//! report built from all of them: a [`SuiteReport`], chosen from the list of known reports the
//! suite is loaded with.

use super::spec::{load, Study};
use super::yaml::{Pos, Source};
use latdyn_core::{Error, Result};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The suite file's name; it is not a study.
pub const SUITE_FILE: &str = "suite.yaml";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSuite {
    #[serde(default)]
    report: Option<serde_saphyr::Spanned<String>>,
    #[serde(default)]
    published: Option<String>,
}

/// A report built from the outputs of a whole suite, named by its suite file's `report:`. Each
/// report is a type implementing this; the binary lists the known ones.
pub trait SuiteReport: Sync {
    /// The name a suite file's `report:` gives.
    fn name(&self) -> &'static str;
    /// Refuses, before anything runs, a suite this report cannot be built from (a key its suite
    /// file lacks).
    fn check(&self, _suite: &Suite) -> Result<()> {
        Ok(())
    }
    /// Builds the report into `root/report` from the suite's output folders under `root`;
    /// returns the report's main file.
    fn build(&self, suite: &Suite, root: &Path) -> Result<PathBuf>;
}

impl std::fmt::Debug for dyn SuiteReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SuiteReport({})", self.name())
    }
}

/// A suite file's report and published tables.
type SuiteConfig = (Option<&'static dyn SuiteReport>, Option<PathBuf>);

/// A folder of studies.
#[derive(Debug, Clone)]
pub struct Suite {
    pub dir: PathBuf,
    pub studies: Vec<(PathBuf, Study)>,
    /// The report to build after the runs (one of the reports `load` was given).
    pub report: Option<&'static dyn SuiteReport>,
    /// The published tables the report compares with.
    pub published: Option<PathBuf>,
}

impl Suite {
    /// Reads and validates every study of `dir` (sorted by file name) and its suite file, whose
    /// `report` must name one of `reports`.
    pub fn load(dir: &Path, reports: &[&'static dyn SuiteReport]) -> Result<Suite> {
        let files = Self::study_files(dir)?;
        let studies = files.into_iter().map(|f| load(&f).map(|s| (f, s))).collect::<Result<Vec<_>>>()?;
        for (i, (f, s)) in studies.iter().enumerate() {
            if let Some((g, _)) = studies[..i].iter().find(|(_, t)| t.name == s.name) {
                return Err(Error::Usage(format!(
                    "{} and {} both name their study `{}`",
                    g.display(),
                    f.display(),
                    s.name
                )));
            }
        }
        let (report, published) = Self::config(&dir.join(SUITE_FILE), reports)?;
        let suite = Suite { dir: dir.to_path_buf(), studies, report, published };
        if let Some(r) = suite.report {
            r.check(&suite)?;
        }
        Ok(suite)
    }

    /// The study files of folder `dir` (every .yaml or .yml but the suite file), sorted by name;
    /// at least one.
    pub fn study_files(dir: &Path) -> Result<Vec<PathBuf>> {
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| Error::io(dir, e))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "yaml" || x == "yml"))
            .filter(|p| p.file_name().is_some_and(|n| n != SUITE_FILE))
            .collect();
        files.sort();
        if files.is_empty() {
            return Err(Error::Usage(format!("{}: no .yaml studies in this folder", dir.display())));
        }
        Ok(files)
    }

    /// The suite file's report (found in `reports`) and published tables.
    fn config(path: &Path, reports: &[&'static dyn SuiteReport]) -> Result<SuiteConfig> {
        if !path.exists() {
            return Ok((None, None));
        }
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let src = Source { path, text: &text };
        let raw: RawSuite = serde_saphyr::from_str(&text).map_err(|e| src.yaml_error(&e))?;
        let report = match &raw.report {
            None => None,
            Some(r) => Some(reports.iter().copied().find(|k| k.name() == r.value).ok_or_else(|| {
                let names: Vec<&str> = reports.iter().map(|k| k.name()).collect();
                let near = latdyn_core::nearest(&r.value, names.iter().copied()).unwrap_or("");
                src.error(
                    Pos::of(r),
                    "report",
                    format!("`{}` is not one of {} (did you mean `{near}`?)", r.value, names.join(", ")),
                )
            })?),
        };
        Ok((report, raw.published.map(PathBuf::from)))
    }

    /// The suite file's path.
    pub fn file(&self) -> PathBuf {
        self.dir.join(SUITE_FILE)
    }

    /// The folder name, which names the suite's output folder.
    pub fn name(&self) -> String {
        self.dir.file_name().map_or_else(|| "suite".to_string(), |n| n.to_string_lossy().into_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Fixed(&'static str);

    impl SuiteReport for Fixed {
        fn name(&self) -> &'static str {
            self.0
        }
        fn build(&self, _: &Suite, root: &Path) -> Result<PathBuf> {
            Ok(root.join(self.0))
        }
    }

    /// A report that needs `published:`.
    struct NeedsPublished;

    impl SuiteReport for NeedsPublished {
        fn name(&self) -> &'static str {
            "needs"
        }
        fn check(&self, suite: &Suite) -> Result<()> {
            match suite.published {
                Some(_) => Ok(()),
                None => Err(Error::Usage(format!("{}: no published", suite.file().display()))),
            }
        }
        fn build(&self, _: &Suite, root: &Path) -> Result<PathBuf> {
            Ok(root.to_path_buf())
        }
    }

    static FIRST: Fixed = Fixed("first");
    static SECOND: Fixed = Fixed("second");
    const REPORTS: [&dyn SuiteReport; 2] = [&FIRST, &SECOND];

    /// A folder with one small study and `suite.yaml` holding `suite`.
    fn suite_dir(suite: &str) -> tempfile::TempDir {
        let tmp = tempfile::tempdir().unwrap();
        let study = "name: one\nvehicle: medium\ndesign:\n  one_at_a_time:\n    m: {span_pct: 10, steps: 3}\n";
        std::fs::write(tmp.path().join("one.yaml"), study).unwrap();
        std::fs::write(tmp.path().join(SUITE_FILE), suite).unwrap();
        tmp
    }

    #[test]
    fn the_suite_file_names_one_of_the_known_reports() {
        let tmp = suite_dir("report: second\npublished: data/x\n");
        let suite = Suite::load(tmp.path(), &REPORTS).unwrap();
        assert_eq!(suite.report.map(|r| r.name()), Some("second"));
        assert_eq!(suite.report.unwrap().build(&suite, Path::new("out")).unwrap(), Path::new("out/second"));
        assert_eq!(suite.published.as_deref(), Some(Path::new("data/x")));
        assert_eq!(suite.studies.len(), 1);
    }

    #[test]
    fn an_unknown_report_is_refused_with_the_file_line_key_and_nearest_name() {
        let tmp = suite_dir("# a comment\nreport: secnd\n");
        let err = Suite::load(tmp.path(), &REPORTS).unwrap_err();
        assert_eq!(err.exit_code(), 2);
        let text = err.to_string();
        assert!(
            text.contains("suite.yaml:2:9: report: `secnd` is not one of first, second (did you mean `second`?)"),
            "{text}"
        );
    }

    #[test]
    fn a_report_refuses_a_suite_it_cannot_be_built_from_before_anything_runs() {
        static NEEDS: NeedsPublished = NeedsPublished;
        let reports: [&dyn SuiteReport; 1] = [&NEEDS];
        let without = suite_dir("report: needs\n");
        let err = Suite::load(without.path(), &reports).unwrap_err();
        assert!(err.to_string().ends_with("suite.yaml: no published"), "{err}");
        let with = suite_dir("report: needs\npublished: p\n");
        assert!(Suite::load(with.path(), &reports).is_ok());
    }
}

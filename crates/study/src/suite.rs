//! A folder of studies run together (`latdyn run DIR`), with an optional `suite.yaml` naming the
//! report built from all of them.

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

/// A folder of studies.
#[derive(Debug, Clone)]
pub struct Suite {
    pub dir: PathBuf,
    pub studies: Vec<(PathBuf, Study)>,
    /// The report to build after the runs (one of the names `load` was given).
    pub report: Option<String>,
    /// The published tables the report compares with.
    pub published: Option<PathBuf>,
}

impl Suite {
    /// Reads and validates every study of `dir` (sorted by file name) and its suite file, whose
    /// `report` must be one of `reports`.
    pub fn load(dir: &Path, reports: &[&str]) -> Result<Suite> {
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
        Ok(Suite { dir: dir.to_path_buf(), studies, report, published })
    }

    fn config(path: &Path, reports: &[&str]) -> Result<(Option<String>, Option<PathBuf>)> {
        if !path.exists() {
            return Ok((None, None));
        }
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let src = Source { path, text: &text };
        let raw: RawSuite = serde_saphyr::from_str(&text).map_err(|e| src.yaml_error(&e))?;
        if let Some(r) = &raw.report {
            if !reports.contains(&r.value.as_str()) {
                return Err(src.error(
                    Pos::of(r),
                    "report",
                    format!("`{}` is not one of {}", r.value, reports.join(", ")),
                ));
            }
        }
        Ok((raw.report.map(|r| r.value), raw.published.map(PathBuf::from)))
    }

    /// The folder name, which names the suite's output folder.
    pub fn name(&self) -> String {
        self.dir.file_name().map_or_else(|| "suite".to_string(), |n| n.to_string_lossy().into_owned())
    }
}

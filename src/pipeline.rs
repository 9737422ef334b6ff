//! A study from its runs to its report in one call, and the suite reports latdyn knows. This is
//! the top of the stack: it is the one place that sees every crate, so the list of reports (one
//! of them grau2002's, which itself builds on latdyn-report) lives here. It prints nothing: the
//! runner reports through [`Progress`], the rest comes back as values.
//!
//! ```no_run
//! use latdyn::study::{NoProgress, RunOptions};
//! let study = latdyn::study::load("studies/grau2002/factorial.yaml".as_ref())?;
//! let done = latdyn::run_study(&study, &RunOptions::new("out/factorial".into()), &NoProgress)?;
//! println!("{} runs, {} models", done.manifest.runs_total, done.analysed.map_or(0, |a| a.models.len()));
//! # Ok::<(), latdyn::Error>(())
//! ```

use latdyn_analysis::Analysed;
use latdyn_core::Result;
use latdyn_store::manifest::Manifest;
use latdyn_study::{check_owned, FolderLock, Progress, RunOptions, Study, Suite, SuiteReport};
use std::path::{Path, PathBuf};

/// The reports a suite file's `report:` may name.
pub const REPORTS: [&dyn SuiteReport; 3] =
    [&grau2002::Grau2002Report, &latdyn_report::HandlingReport, &latdyn_report::VehiclesReport];

/// Reads a folder of studies, its `report:` checked against [`REPORTS`].
pub fn load_suite(dir: &Path) -> Result<Suite> {
    Suite::load(dir, &REPORTS)
}

/// What running a study gave.
#[derive(Debug)]
pub struct StudyOutcome {
    pub manifest: Manifest,
    /// The analysis, unless the run was a shard or the study has no `analysis:` blocks.
    pub analysed: Option<Analysed>,
}

/// Refuses a folder latdyn did not write, then takes the lock of `dir` (or of `out`).
pub fn lock_folder(study: &Study, out: &Path, dir: Option<PathBuf>) -> Result<FolderLock> {
    check_owned(out, &latdyn_study::analyses_of(study, out))?;
    FolderLock::acquire(dir.as_deref().unwrap_or(out))
}

/// Fits the study's analysis blocks on the runs in `dir` and writes `fits/` and `report/`;
/// `None` when the study has no analysis blocks. The caller holds the folder's lock.
pub fn fit_and_report(study: &Study, dir: &Path) -> Result<Option<Analysed>> {
    if study.analysis.is_empty() {
        return Ok(None);
    }
    let analysed = latdyn_analysis::fit_folder(study, dir)?;
    latdyn_report::write_block_tables(study, &analysed, dir)?;
    Ok(Some(analysed))
}

/// Runs a study into `opts.out` under its lock (a shard's own folder when sharded), then, unless
/// sharded, fits it and writes its report.
pub fn run_study(study: &Study, opts: &RunOptions, progress: &dyn Progress) -> Result<StudyOutcome> {
    let _lock = lock_folder(study, &opts.out, opts.shard.map(|_| opts.runs_dir()))?;
    let manifest = latdyn_study::run(study, opts, progress)?;
    let analysed = if opts.shard.is_none() { fit_and_report(study, &opts.out)? } else { None };
    Ok(StudyOutcome { manifest, analysed })
}

/// Builds the suite's report, if it names one, from its studies' folders under `root`; returns
/// the report's main file.
pub fn build_report(suite: &Suite, root: &Path) -> Result<Option<PathBuf>> {
    suite.report.map(|r| r.build(suite, root)).transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_report_has_its_own_name_and_every_suite_of_studies_names_one() {
        let mut names: Vec<&str> = REPORTS.iter().map(|r| r.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), REPORTS.len(), "{names:?}");
        let studies = Path::new(env!("CARGO_MANIFEST_DIR")).join("studies");
        let mut named = Vec::new();
        for dir in std::fs::read_dir(&studies).unwrap().map(|e| e.unwrap().path()) {
            if dir.join(latdyn_study::SUITE_FILE).is_file() {
                let suite = load_suite(&dir).unwrap();
                named.extend(suite.report.map(|r| r.name()));
            }
        }
        named.sort();
        assert_eq!(named, ["grau2002", "handling", "vehicles"]);
    }
}

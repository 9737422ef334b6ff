use clap::Args;
use latdyn_core::{Error, Result};
use latdyn_study::Study;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// An output folder written by `latdyn run`.
    pub dir: PathBuf,
    /// No summary line.
    #[arg(long)]
    pub quiet: bool,
}

/// Fits the study's analysis blocks on the runs in `dir`; writes `fits/` and `report/`.
pub fn fit_folder(study: &Study, dir: &Path, quiet: bool) -> Result<()> {
    if study.analysis.is_empty() {
        return Ok(());
    }
    let analysed = latdyn_analysis::fit_folder(study, dir)?;
    latdyn_report::write_block_tables(study, &analysed, dir)?;
    if !quiet {
        let indices = analysed.indices.rows.len();
        let what = match (analysed.models.len(), indices) {
            (m, 0) => format!("{m} models fitted"),
            (0, i) => format!("{i} sensitivity indices"),
            (m, i) => format!("{m} models fitted, {i} sensitivity indices"),
        };
        eprintln!("{}: {what} -> {}", study.name, dir.join("report").display());
    }
    Ok(())
}

pub fn run(args: FitArgs) -> Result<()> {
    let study = latdyn_study::study_of(&args.dir)?;
    if study.analysis.is_empty() {
        return Err(Error::Usage(format!(
            "{}: the study `{}` has no `analysis:` blocks",
            args.dir.display(),
            study.name
        )));
    }
    let _lock = super::study::lock_folder(&study, &args.dir, None)?;
    fit_folder(&study, &args.dir, args.quiet)
}

//! `latdyn fit`: the analysis of an output folder again, from its runs.

use super::common::print_fitted;
use crate::pipeline;
use clap::Args;
use latdyn_core::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct FitArgs {
    /// An output folder written by `latdyn run`.
    pub dir: PathBuf,
    /// No summary line.
    #[arg(long)]
    pub quiet: bool,
}

pub(super) fn run(args: FitArgs) -> Result<()> {
    let study = latdyn_study::study_of(&args.dir)?;
    if study.analysis.is_empty() {
        return Err(Error::Usage(format!(
            "{}: the study `{}` has no `analysis:` blocks",
            args.dir.display(),
            study.name
        )));
    }
    let _lock = pipeline::lock_folder(&study, &args.dir, None)?;
    let analysed = pipeline::fit_and_report(&study, &args.dir)?;
    print_fitted(&study, analysed.as_ref(), &args.dir, args.quiet);
    Ok(())
}

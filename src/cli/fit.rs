use crate::error::{Error, Result};
use crate::study::Study;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// An output folder written by `latdyn run`.
    pub dir: PathBuf,
}

/// Fits the study's analysis blocks on the runs in `dir`.
pub fn fit_folder(study: &Study, _dir: &Path, _quiet: bool) -> Result<()> {
    if study.analysis.is_empty() {
        return Ok(());
    }
    Err(Error::Failed("the regression stage is not built yet".into()))
}

pub fn run(_args: FitArgs) -> Result<()> {
    Err(Error::Failed("the regression stage is not built yet".into()))
}

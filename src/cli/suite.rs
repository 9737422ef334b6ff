use super::study::RunArgs;
use crate::error::{Error, Result};

/// Runs every study of a folder.
pub fn run(_args: &RunArgs) -> Result<()> {
    Err(Error::Failed("folder runs are not built yet".into()))
}

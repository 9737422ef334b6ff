use super::study::{options, RunArgs};
use crate::error::Result;
use crate::study::runner;
use crate::study::suite::Suite;
use std::path::Path;

/// Runs every study of a folder into `<out>/<study>/`, then the suite's report.
pub fn run(args: &RunArgs) -> Result<()> {
    let suite = Suite::load(&args.study)?;
    let root = args.out.clone().unwrap_or_else(|| Path::new("data/runs").join(suite.name()));
    let mut manifests = Vec::new();
    for (_, study) in &suite.studies {
        let opts = options(args, root.join(&study.name))?;
        let manifest = runner::run(study, &opts)?;
        if opts.shard.is_none() {
            crate::cli::fit::fit_folder(study, &opts.out, args.quiet)?;
        }
        manifests.push(manifest);
    }
    if args.shard.is_none() {
        if let Some(report) = &suite.report {
            let written = crate::report::build_suite_report(report, &suite, &root)?;
            if !args.quiet {
                eprintln!("{}: report -> {}", suite.name(), written.display());
            }
        }
    }
    for m in &manifests {
        crate::cli::warn_failed(m, args.strict)?;
    }
    Ok(())
}

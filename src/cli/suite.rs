use super::study::{options, RunArgs};
use latdyn_core::{Error, Result};
use latdyn_study::Suite;
use std::path::{Path, PathBuf};

/// The reports a suite's `report:` may name.
pub const REPORTS: [&str; 2] = [grau2002::REPORT, latdyn_report::handling::REPORT];

/// Builds the report a suite names; returns the report's main file.
fn build_report(report: &str, suite: &Suite, root: &Path) -> Result<PathBuf> {
    match report {
        grau2002::REPORT => {
            let published = suite
                .published
                .clone()
                .ok_or_else(|| Error::Usage("suite.yaml: the grau2002 report needs `published:`".into()))?;
            grau2002::build(&published, root)
        }
        latdyn_report::handling::REPORT => latdyn_report::handling::build(root),
        other => Err(Error::Usage(format!("unknown report `{other}`"))),
    }
}

/// Runs every study of a folder into `<out>/<study>/`, then the suite's report.
pub fn run(args: &RunArgs) -> Result<()> {
    let suite = Suite::load(&args.study, &REPORTS)?;
    let root = args.out.clone().unwrap_or_else(|| Path::new("data/runs").join(suite.name()));
    let mut manifests = Vec::new();
    for (_, study) in &suite.studies {
        let opts = options(args, root.join(&study.name))?;
        manifests.push(super::study::run_one(args, study, &opts)?);
    }
    if args.shard.is_none() {
        if let Some(report) = &suite.report {
            let written = build_report(report, &suite, &root)?;
            if !args.quiet {
                eprintln!("{}: report -> {}", suite.name(), written.display());
            }
        }
    }
    for m in &manifests {
        super::warn_failed(m, args.strict)?;
    }
    Ok(())
}

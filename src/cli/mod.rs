//! Command-line interface: clap definitions; each subcommand is a thin call into the library
//! (`crate::pipeline` and the crates). The command modules share only `common`.

mod common;
mod fit;
mod simulate;
mod study;
mod tire;

use clap::{Parser, Subcommand};
use latdyn_core::Result;

/// Parametric studies of road-vehicle lateral dynamics (Grau 2002 four-wheel model).
///
/// Exit codes: 0 success, 1 failure while running, 2 bad input.
#[derive(Debug, Parser)]
#[command(name = "latdyn", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate one run and print its response data and status.
    Simulate(simulate::SimulateArgs),
    /// Run a study (or every study in a folder): simulate, write Parquet, fit its analysis.
    Run(study::RunArgs),
    /// Print a study's number of runs and its first rows, without running anything.
    Expand(study::ExpandArgs),
    /// Check study files; exit 0 when valid, 2 otherwise.
    Validate(study::ValidateArgs),
    /// Re-run only the analysis of an existing output folder.
    Fit(fit::FitArgs),
    /// Check that the shards of an output folder hold every run once, then fit its analysis.
    Merge(study::MergeArgs),
    /// Write sbatch scripts (a job array of shards and a dependent merge), optionally submit them.
    Slurm(study::SlurmArgs),
    /// Print and plot a Magic Formula tire property file: Fy over slip, Kyα(Fz), µy(Fz); or exact values as JSON.
    Tire(tire::TireArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    common::catch_signals();
    match cli.command {
        Command::Simulate(args) => simulate::run(args),
        Command::Run(args) => study::run(args),
        Command::Expand(args) => study::expand(args),
        Command::Validate(args) => study::validate(args),
        Command::Fit(args) => fit::run(args),
        Command::Merge(args) => study::merge(args),
        Command::Slurm(args) => study::slurm(args),
        Command::Tire(args) => tire::run(args),
    }
}

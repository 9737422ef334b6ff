use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = latdyn::Cli::parse();
    match latdyn::run_cli(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let code = e.exit_code();
            eprintln!("error: {:#}", anyhow::Error::from(e));
            ExitCode::from(code)
        }
    }
}

//! The command line (SPEC "Command line"): arguments parsed once into validated settings,
//! errors as one lowercase line on stderr and a non-zero exit status.

mod healthcheck;
mod serve;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// graspd: grasp planning from point clouds.
#[derive(Debug, Parser)]
#[command(name = "graspd", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run the HTTP service.
    Serve(serve::ServeArgs),
    /// Exit 0 when a server answers `GET /healthz` with 200 (the Docker HEALTHCHECK).
    Healthcheck(healthcheck::HealthcheckArgs),
}

/// Parses the process's arguments and runs the command.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Serve(args) => serve::run(args),
        Command::Healthcheck(args) => healthcheck::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("graspd: {message}");
            ExitCode::FAILURE
        }
    }
}

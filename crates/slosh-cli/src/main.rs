//! `slosh`: propellant slosh models from the command line. Parses, calls the library, writes; nothing else.

mod args;
mod commands;
mod input;
mod output;
mod plot;
mod report;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

use crate::args::{Cli, Command};
use crate::commands::{compare, export, fly, pitch, plant, response, shape, stability, tank, tf};
use crate::input::CliError;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Tank(args) => tank::run(&args),
        Command::Fluids => tank::list_fluids(),
        Command::Fly(args) => fly::run(&args),
        Command::Presets => fly::list_presets(),
        Command::Tf(args) => tf::run(&args),
        Command::Response(args) => response::run(&args),
        Command::Pitch(args) => pitch::run(&args),
        Command::Shape(args) => shape::run(&args),
        Command::Compare(args) => compare::run(&args),
        Command::Stability(args) => stability::run(&args),
        Command::Plant(args) => plant::run(&args),
        Command::Export(command) => export::run(&command),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Output(error)) if error.kind() == std::io::ErrorKind::BrokenPipe => {
            ExitCode::SUCCESS
        }
        Err(error) => {
            let _ = writeln!(std::io::stderr(), "error: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}

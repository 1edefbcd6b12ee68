//! Turning command-line text into validated SI values, and the one-line errors when that fails.

pub mod damping;
pub mod flight;
pub mod tank;

use std::fmt;

use slosh::InputError;
use slosh::units::{Dimension, parse_quantity};

/// An error the user can act on (exit 2), or a failure to write output (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// `--arg 'value': problem`
    Input {
        arg: String,
        value: String,
        problem: String,
    },
    Output(std::io::Error),
    /// A mission that cannot be read or flown: one line, `FILE:LINE:COLUMN: field: problem` where a place is known.
    Mission(slosh::mission::MissionError),
    Plot(crate::plot::PlotError),
    Files(crate::output::OutputError),
}

impl CliError {
    pub fn input(arg: &str, value: impl fmt::Display, problem: impl fmt::Display) -> Self {
        CliError::Input {
            arg: arg.to_string(),
            value: value.to_string(),
            problem: problem.to_string(),
        }
    }

    /// A library error about a value that came from `arg`.
    pub fn from_library(arg: &str, value: &str, error: &InputError) -> Self {
        CliError::input(arg, value, error.problem)
    }

    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input { .. } | CliError::Mission(_) => 2,
            CliError::Output(_) | CliError::Plot(_) | CliError::Files(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input {
                arg,
                value,
                problem,
            } => write!(f, "{arg} '{value}': {problem}"),
            CliError::Output(error) => write!(f, "writing output: {error}"),
            CliError::Mission(error) => write!(f, "{error}"),
            CliError::Plot(error) => write!(f, "{error}"),
            CliError::Files(error) => write!(f, "writing output: {error}"),
        }
    }
}

impl From<std::io::Error> for CliError {
    fn from(error: std::io::Error) -> Self {
        CliError::Output(error)
    }
}

impl From<crate::plot::PlotError> for CliError {
    fn from(error: crate::plot::PlotError) -> Self {
        CliError::Plot(error)
    }
}

impl From<crate::output::OutputError> for CliError {
    /// An output path slosh may not replace is a usage error (exit 2, `--out 'PATH': why`); the rest are failures
    /// of the file system (exit 1).
    fn from(error: crate::output::OutputError) -> Self {
        match error {
            crate::output::OutputError::Refused { path, problem } => {
                CliError::input("--out", path.display(), problem)
            }
            other => CliError::Files(other),
        }
    }
}

/// Parses `text` as a quantity of `dimension`, for the argument `arg`.
pub fn quantity(arg: &str, text: &str, dimension: Dimension) -> Result<f64, CliError> {
    parse_quantity(text, dimension).map_err(|error| CliError::input(arg, text, error))
}

/// As [`quantity`], and the value must be strictly positive.
pub fn positive(arg: &str, text: &str, dimension: Dimension) -> Result<f64, CliError> {
    let value = quantity(arg, text, dimension)?;
    if value <= 0.0 {
        return Err(CliError::input(arg, text, "must be positive"));
    }
    Ok(value)
}

/// A positive quantity from an optional argument.
pub fn optional_positive(
    arg: &str,
    text: Option<&String>,
    dimension: Dimension,
) -> Result<Option<f64>, CliError> {
    text.map(|text| positive(arg, text, dimension)).transpose()
}

/// A plain number (a ratio or a tolerance): no unit allowed.
pub fn dimensionless(arg: &str, text: &str) -> Result<f64, CliError> {
    let value: f64 = text.trim().parse().map_err(|_| {
        CliError::input(arg, text, "is not a number (it is dimensionless: no unit)")
    })?;
    if !value.is_finite() {
        return Err(CliError::input(arg, text, "is not a finite number"));
    }
    Ok(value)
}

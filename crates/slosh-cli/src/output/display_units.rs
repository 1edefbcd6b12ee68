//! The units plots are labelled in: SI (the default, and the only units of every data file) or the memo's English
//! units (`--units english`). Only plotted values are converted; CSV and JSON stay SI so their column names hold.

use slosh::units::{FOOT_M, POUND_FORCE_N, POUND_MASS_KG};

use crate::input::CliError;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnitSystem {
    Si,
    English,
}

/// A plotted quantity: multiply an SI value by `factor` to get it in the unit `label`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    pub factor: f64,
    pub label: &'static str,
}

impl Scale {
    pub fn of(self, si: f64) -> f64 {
        si * self.factor
    }
}

impl UnitSystem {
    /// Parses `--units`. Checked here rather than by clap so a wrong value gets the same one-line error as every
    /// other argument (clap's own message spans several lines).
    pub fn parse(text: &str) -> Result<Self, CliError> {
        match text.trim().to_ascii_lowercase().as_str() {
            "si" => Ok(UnitSystem::Si),
            "english" => Ok(UnitSystem::English),
            _ => Err(CliError::input("--units", text, "must be si or english")),
        }
    }

    fn pick(self, si: &'static str, english: (f64, &'static str)) -> Scale {
        match self {
            UnitSystem::Si => Scale {
                factor: 1.0,
                label: si,
            },
            UnitSystem::English => Scale {
                factor: english.0,
                label: english.1,
            },
        }
    }

    pub fn mass(self) -> Scale {
        self.pick("kg", (1.0 / POUND_MASS_KG, "lbm"))
    }

    pub fn length(self) -> Scale {
        self.pick("m", (1.0 / FOOT_M, "ft"))
    }

    pub fn speed(self) -> Scale {
        self.pick("m/s", (1.0 / FOOT_M, "ft/s"))
    }

    pub fn force(self) -> Scale {
        self.pick("N", (1.0 / POUND_FORCE_N, "lbf"))
    }

    pub fn moment(self) -> Scale {
        self.pick("N·m", (1.0 / (POUND_FORCE_N * FOOT_M), "lbf·ft"))
    }

    /// Force per unit tank displacement (N/m) or per unit tank acceleration (N/(m/s²)); the English factor is the
    /// same for both, since a metre and a foot appear once in each.
    pub fn force_per(self, acceleration: bool) -> Scale {
        let factor = FOOT_M / POUND_FORCE_N;
        if acceleration {
            self.pick("N/(m/s²)", (factor, "lbf/(ft/s²)"))
        } else {
            self.pick("N/m", (factor, "lbf/ft"))
        }
    }

    /// Moment per unit tank displacement (N·m/m) or acceleration (N·m/(m/s²)).
    pub fn moment_per(self, acceleration: bool) -> Scale {
        let factor = 1.0 / POUND_FORCE_N;
        if acceleration {
            self.pick("N·m/(m/s²)", (factor, "lbf·ft/(ft/s²)"))
        } else {
            self.pick("N·m/m", (factor, "lbf·ft/ft"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn english_factors_and_parse() {
        let e = UnitSystem::English;
        assert!((e.mass().of(POUND_MASS_KG) - 1.0).abs() < 1e-15);
        assert!((e.length().of(FOOT_M) - 1.0).abs() < 1e-15);
        assert!((e.moment().of(POUND_FORCE_N * FOOT_M) - 1.0).abs() < 1e-15);
        assert_eq!(UnitSystem::Si.speed().of(3.0), 3.0);
        assert_eq!(UnitSystem::parse("English").unwrap(), e);
        assert!(UnitSystem::parse("imperial").is_err());
    }
}

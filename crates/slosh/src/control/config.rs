//! The `[autopilot]` table of the mission file: the attitude autopilot, actuator and the thresholds of the stability
//! analysis. Read here, not in `mission/check.rs`, from the same text; the mission checker only lets the table
//! through. Field reference: `docs/mission-file.md`.
//!
//! ```toml
//! [autopilot]
//! kp = 0.4                      # gimbal rad per rad of attitude error (a plain number)
//! kd = "0.35s"                  # gimbal rad per rad/s of pitch rate
//! ki = "0.02/s"                 # optional: gimbal rad per rad·s of integrated error (default 0: PD)
//! rate_filter = "0.05s"         # optional: time constant of a first-order filter on the rate (default none)
//! actuator_lag = "0.1s"         # time constant of the gimbal actuator's first-order lag
//! slosh_damping_ratio = 0.005   # optional: ζ of a slosh mode whose tank has no `damping` (default 0.005)
//! damping_threshold = 0.003     # optional: flag a slosh mode whose closed-loop ζ is below this (default 0.002)
//! ```

use std::ops::Range;
use std::path::Path;

use serde::{Deserialize, Serialize};
use toml::Spanned;

use crate::mission::MissionError;
use crate::mission::location::line_column;
use crate::units::{Dimension, parse_quantity};

/// The largest gain (k_p rad/rad, k_d s, k_i 1/s) or time constant (s) accepted: 10^3.
pub const MAX_SETTING: f64 = 1e3;
/// ζ given to every slosh mode whose model carries no damping: 0.5 %, of the order of the smallest damping Abramson
/// (NASA SP-106 ch. 4) reports for unbaffled cylindrical tanks of this size with storable propellants. An
/// assumption, stated so it can be changed.
pub const DEFAULT_SLOSH_DAMPING_RATIO: f64 = 0.005;
/// The closed-loop slosh damping below which a mode is flagged.
pub const DEFAULT_DAMPING_THRESHOLD: f64 = 0.002;

/// The attitude autopilot and actuator, SI. δ_c = k_p θ + k_d θ̇_f + k_i ∫θ dt ([`super`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Autopilot {
    /// Gimbal angle per attitude error, rad/rad.
    pub kp: f64,
    /// Gimbal angle per pitch rate, rad/(rad/s) = s.
    pub kd_s: f64,
    /// Gimbal angle per integrated attitude error, 1/s (0: no integral).
    pub ki_per_s: f64,
    /// Rate-filter time constant, s (0: the rate is used unfiltered).
    pub rate_filter_s: f64,
    /// Actuator lag time constant, s (> 0).
    pub actuator_lag_s: f64,
    /// ζ of a slosh mode whose model gives none.
    pub slosh_damping_ratio: f64,
    /// A slosh mode whose closed-loop ζ is below this is flagged.
    pub damping_threshold: f64,
}

#[derive(Deserialize)]
struct ControlFile {
    // No `deny_unknown_fields`: every other table belongs to the mission checker, which rejects unknown ones.
    autopilot: Option<Spanned<AutopilotFile>>,
}

type Text = Spanned<String>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AutopilotFile {
    kp: Option<Spanned<f64>>,
    kd: Option<Text>,
    ki: Option<Text>,
    rate_filter: Option<Text>,
    actuator_lag: Option<Text>,
    slosh_damping_ratio: Option<Spanned<f64>>,
    damping_threshold: Option<Spanned<f64>>,
}

impl Autopilot {
    /// The `[autopilot]` of a mission file, `None` if it has none.
    pub fn load(path: &Path) -> Result<Option<Autopilot>, MissionError> {
        let source = path.display().to_string();
        let text = crate::mission::config::read_text(path)?;
        Self::from_toml_str(&text, &source)
    }

    /// The `[autopilot]` of mission TOML; `source` names it in messages.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Option<Autopilot>, MissionError> {
        let file = Located { text, source };
        let parsed: ControlFile = toml::from_str(text).map_err(|error| file.parse_error(&error))?;
        let Some(table) = parsed.autopilot else {
            return Ok(None);
        };
        let span = table.span();
        file.autopilot(&table.into_inner(), &span).map(Some)
    }
}

/// The mission text and its name, to place an error at its line and column.
struct Located<'a> {
    text: &'a str,
    source: &'a str,
}

impl Located<'_> {
    fn at(&self, span: &Range<usize>, field: &str, problem: String) -> MissionError {
        let location = line_column(self.text, span.start);
        MissionError::At {
            file: self.source.to_string(),
            line: location.line,
            column: location.column,
            field: field.to_string(),
            problem,
        }
    }

    fn parse_error(&self, error: &toml::de::Error) -> MissionError {
        let text = self.text;
        let span = error.span().unwrap_or(0..0);
        // Blame the key assigned on that line (`kp` in `kp = "0.5"`), else the table.
        let start = span.start.min(text.len());
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
        let key = text[line_start..line_end]
            .split_once('=')
            .map(|(key, _)| key.trim())
            .filter(|key| {
                !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            });
        let field = key.map_or("autopilot".to_string(), |key| format!("autopilot.{key}"));
        self.at(
            &span,
            &field,
            crate::error::with_suggestion(&error.message().trim().replace('\n', " ")),
        )
    }

    /// The fields in the order they are checked (the first bad one is reported).
    fn autopilot(
        &self,
        table: &AutopilotFile,
        span: &Range<usize>,
    ) -> Result<Autopilot, MissionError> {
        let required =
            |name: &str| self.at(span, &format!("autopilot.{name}"), "missing".to_string());
        let kp = table.kp.as_ref().ok_or_else(|| required("kp"))?;
        let kp = self.non_negative(
            *kp.get_ref(),
            &kp.span(),
            "autopilot.kp",
            &shown_number(*kp.get_ref()),
        )?;
        let kd = table.kd.as_ref().ok_or_else(|| required("kd"))?;
        let kd_s = self.non_negative(
            self.quantity(kd, "autopilot.kd", Dimension::Time)?,
            &kd.span(),
            "autopilot.kd",
            kd.get_ref(),
        )?;
        let ki_per_s = match &table.ki {
            None => 0.0,
            Some(ki) => self.ki(ki)?,
        };
        let rate_filter_s = match &table.rate_filter {
            None => 0.0,
            Some(value) => self.non_negative(
                self.quantity(value, "autopilot.rate_filter", Dimension::Time)?,
                &value.span(),
                "autopilot.rate_filter",
                value.get_ref(),
            )?,
        };
        let lag = table
            .actuator_lag
            .as_ref()
            .ok_or_else(|| required("actuator_lag"))?;
        let actuator_lag_s = self.actuator_lag(lag)?;
        Ok(Autopilot {
            kp,
            kd_s,
            ki_per_s,
            rate_filter_s,
            actuator_lag_s,
            slosh_damping_ratio: self.ratio(
                &table.slosh_damping_ratio,
                "autopilot.slosh_damping_ratio",
                DEFAULT_SLOSH_DAMPING_RATIO,
            )?,
            damping_threshold: self.ratio(
                &table.damping_threshold,
                "autopilot.damping_threshold",
                DEFAULT_DAMPING_THRESHOLD,
            )?,
        })
    }

    fn ki(&self, ki: &Text) -> Result<f64, MissionError> {
        let value = per_time(ki.get_ref()).map_err(|problem| {
            self.at(
                &ki.span(),
                "autopilot.ki",
                format!("'{}' {problem}", ki.get_ref()),
            )
        })?;
        self.non_negative(value, &ki.span(), "autopilot.ki", ki.get_ref())
    }

    fn actuator_lag(&self, lag: &Text) -> Result<f64, MissionError> {
        let actuator_lag_s = self.quantity(lag, "autopilot.actuator_lag", Dimension::Time)?;
        if actuator_lag_s.is_nan() || actuator_lag_s <= 0.0 {
            return Err(self.at(
                &lag.span(),
                "autopilot.actuator_lag",
                format!("'{}' must be positive (a first-order lag)", lag.get_ref()),
            ));
        }
        self.non_negative(
            actuator_lag_s,
            &lag.span(),
            "autopilot.actuator_lag",
            lag.get_ref(),
        )
    }

    fn quantity(
        &self,
        value: &Text,
        field: &str,
        dimension: Dimension,
    ) -> Result<f64, MissionError> {
        parse_quantity(value.get_ref(), dimension).map_err(|error| {
            self.at(
                &value.span(),
                field,
                format!("'{}' {error}", value.get_ref()),
            )
        })
    }

    /// Gains and time constants far outside any autopilot's (10^3 in its unit) make the closed-loop matrix so
    /// badly scaled that its eigenvalues lose their digits (k_p = 1e300 came out "stable"): refused, not analysed.
    fn non_negative(
        &self,
        value: f64,
        span: &Range<usize>,
        field: &str,
        shown: &str,
    ) -> Result<f64, MissionError> {
        if !(value.is_finite() && value >= 0.0) {
            Err(self.at(span, field, format!("'{shown}' must be zero or more")))
        } else if value > MAX_SETTING {
            Err(self.at(
                span,
                field,
                format!(
                    "'{shown}' is beyond {MAX_SETTING:e} (in its SI unit), outside any autopilot and where the \
                     closed-loop eigenvalues lose their precision"
                ),
            ))
        } else {
            Ok(value)
        }
    }

    fn ratio(
        &self,
        value: &Option<Spanned<f64>>,
        field: &str,
        default: f64,
    ) -> Result<f64, MissionError> {
        match value {
            None => Ok(default),
            Some(v) => {
                let x = *v.get_ref();
                if x.is_finite() && (0.0..1.0).contains(&x) {
                    Ok(x)
                } else {
                    Err(self.at(
                        &v.span(),
                        field,
                        format!("{x} must be at least 0 and below 1"),
                    ))
                }
            }
        }
    }
}

/// A rate written as NUMBER/TIME-UNIT, e.g. `0.02/s` or `1.2/min`, in 1/s.
fn per_time(text: &str) -> Result<f64, String> {
    let Some((number, unit)) = text.trim().rsplit_once('/') else {
        return Err("needs a unit per time, e.g. `0.02/s`".into());
    };
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| "needs a number before the `/`, e.g. `0.02/s`".to_string())?;
    let seconds = parse_quantity(&format!("1{}", unit.trim()), Dimension::Time)
        .map_err(|error| format!("per `{unit}`: {error}"))?;
    if !value.is_finite() {
        return Err("is not a finite number".into());
    }
    Ok(value / seconds)
}

/// A plain number as the user would recognise it: `0.4`, or `1e300` rather than its 301 digits.
fn shown_number(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

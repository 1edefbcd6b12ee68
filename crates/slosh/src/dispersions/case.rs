//! One case of a study: its draws and its mission, an ordinary mission file with each dispersed value replaced in
//! the text, so that every case passes the same checks as any mission and an error is located where the value is
//! written.

use crate::control::Autopilot;
use crate::mission::{Mission, MissionError};

use super::config::{Dispersions, Distribution, Input};
use super::sample::{normal_cdf, normal_quantile, uniform};

/// A mission file and its `[dispersions]`: the cases 1, 2, … it defines.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The mission file's text.
    pub text: String,
    /// Where it came from, for messages.
    pub source: String,
    /// A contour `file` is read relative to this (the mission file's directory).
    pub base_dir: Option<std::path::PathBuf>,
    pub dispersions: Dispersions,
}

/// The mission and autopilot of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// From 1.
    pub number: u64,
    /// Per input of [`Dispersions::inputs`], the drawn value, SI.
    pub inputs_si: Vec<f64>,
    pub mission: Mission,
    pub autopilot: Option<Autopilot>,
}

impl Input {
    /// The value for the variate `u` in (0, 1), by inversion of the distribution's CDF, so that the inputs of one
    /// group, which share `u`, are perfectly rank-correlated.
    pub fn value_at(&self, u: f64) -> f64 {
        match &self.distribution {
            Distribution::Normal { sigma, .. } if *sigma == 0.0 => self.nominal_si,
            Distribution::Normal { sigma, truncate } => {
                let z = match truncate {
                    None => normal_quantile(u),
                    // Φ⁻¹(Φ(−k) + u (Φ(k) − Φ(−k))): the normal restricted to [−k, k], exactly.
                    Some(k) => {
                        let low = normal_cdf(-k);
                        let p = low + u * (normal_cdf(*k) - low);
                        normal_quantile(p).clamp(-k, *k)
                    }
                };
                self.nominal_si + sigma * z
            }
            Distribution::Uniform { min, max } => min + u * (max - min),
            Distribution::Values(values) => {
                let i = ((u * values.len() as f64) as usize).min(values.len() - 1);
                values[i]
            }
        }
    }
}

impl Study {
    /// The study of mission TOML `text`; `None` if it has no `[dispersions]`.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Option<Study>, MissionError> {
        Ok(
            Dispersions::from_toml_str(text, source)?.map(|dispersions| Study {
                text: text.to_string(),
                source: source.to_string(),
                base_dir: None,
                dispersions,
            }),
        )
    }

    /// The study of a mission file; `None` if it has no `[dispersions]`.
    pub fn load(path: &std::path::Path) -> Result<Option<Study>, MissionError> {
        let text = crate::mission::config::read_text(path)?;
        let study = Study::from_toml_str(&text, &path.display().to_string())?;
        Ok(study.map(|study| Study {
            base_dir: path.parent().map(std::path::Path::to_path_buf),
            ..study
        }))
    }

    /// The nominal mission and autopilot, as the file gives them.
    pub fn nominal(&self) -> Result<(Mission, Option<Autopilot>), MissionError> {
        Ok((
            Mission::from_toml_str_in(&self.text, &self.source, self.base_dir.as_deref())?,
            Autopilot::from_toml_str(&self.text, &self.source)?,
        ))
    }

    /// Case `number`'s drawn values, SI: a function of (seed, number) alone.
    pub fn draws(&self, number: u64) -> Vec<f64> {
        let seed = self.dispersions.seed;
        self.dispersions
            .inputs
            .iter()
            .map(|input| input.value_at(uniform(seed, number, input.stream)))
            .collect()
    }

    /// The mission file of a case: the text with each dispersed value replaced by its draw, in SI units, written
    /// as the shortest decimal that reads back to the same f64.
    pub fn case_text(&self, values_si: &[f64]) -> String {
        let mut order: Vec<(&Input, f64)> = self
            .dispersions
            .inputs
            .iter()
            .zip(values_si.iter().copied())
            .collect();
        order.sort_by_key(|(input, _)| input.value_span.start);
        let mut out = String::with_capacity(self.text.len() + 32 * order.len());
        let mut at = 0;
        for (input, value) in order {
            out.push_str(&self.text[at..input.value_span.start]);
            let number = ryu::Buffer::new().format(value).to_string();
            match input.dimension {
                Some(dimension) => {
                    out.push('"');
                    out.push_str(&number);
                    out.push(' ');
                    out.push_str(dimension.si_unit());
                    out.push('"');
                }
                None => out.push_str(&number),
            }
            at = input.value_span.end;
        }
        out.push_str(&self.text[at..]);
        out
    }

    /// Case `number`, checked as any mission is; an error names the case.
    pub fn case(&self, number: u64) -> Result<Case, MissionError> {
        let inputs_si = self.draws(number);
        let text = self.case_text(&inputs_si);
        let name = |error: MissionError| match error {
            MissionError::At {
                file,
                line,
                column,
                field,
                problem,
            } => MissionError::At {
                file,
                line,
                column,
                field,
                problem: format!(
                    "{problem} (in dispersed case {number} of seed {})",
                    self.dispersions.seed
                ),
            },
            other => other,
        };
        let mission = Mission::from_toml_str_in(&text, &self.source, self.base_dir.as_deref())
            .map_err(name)?;
        let autopilot = Autopilot::from_toml_str(&text, &self.source).map_err(name)?;
        Ok(Case {
            number,
            inputs_si,
            mission,
            autopilot,
        })
    }
}

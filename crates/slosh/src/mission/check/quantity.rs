//! The parsing helpers of the checks: a located error, a quantity with its unit within its limits, a position, a
//! name.

use super::*;

impl Checker<'_> {
    pub(super) fn error<T>(
        &self,
        span: &Range<usize>,
        field: &str,
        problem: impl Into<String>,
    ) -> Result<T, MissionError> {
        Err(at(self.text, self.source, span, field, problem))
    }

    pub(super) fn quantity(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
    ) -> Result<f64, MissionError> {
        parse_quantity(value.get_ref(), dimension).or_else(|error| {
            self.error(
                &value.span(),
                field,
                format!("'{}' {error}", value.get_ref()),
            )
        })
    }

    pub(super) fn positive(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
    ) -> Result<f64, MissionError> {
        let si = self.quantity(field, value, dimension)?;
        if si <= 0.0 {
            return self.error(
                &value.span(),
                field,
                format!("'{}' must be positive", value.get_ref()),
            );
        }
        Ok(si)
    }

    /// A quantity within its physical [`Limits`].
    pub(super) fn ranged(
        &self,
        field: &str,
        value: &Text,
        dimension: Dimension,
        limits: &Limits,
    ) -> Result<f64, MissionError> {
        let si = self.quantity(field, value, dimension)?;
        let text = value.get_ref();
        let (unit, why) = (limits.unit, limits.why);
        let problem = if !si.is_finite() {
            format!("'{text}' is not a finite number")
        } else if si < limits.min || (si == limits.min && !limits.min_allowed) {
            match (limits.min == 0.0, limits.min_allowed) {
                (true, false) => format!("'{text}' must be positive"),
                (true, true) => format!("'{text}' is negative; it must be zero or more"),
                _ => format!("'{text}' is below {} {unit} ({why})", readable(limits.min)),
            }
        } else if si > limits.max {
            format!("'{text}' is above {} {unit} ({why})", readable(limits.max))
        } else {
            return Ok(si);
        };
        self.error(&value.span(), field, problem)
    }

    /// A body-frame position; `field` is e.g. `tank.position`, and each coordinate is blamed as `tank.position.x`.
    pub(super) fn position(
        &self,
        field: &str,
        position: &Option<Spanned<PositionFile>>,
    ) -> Result<Option<[f64; 3]>, MissionError> {
        let Some(position) = position else {
            return Ok(None);
        };
        let p = position.get_ref();
        let coordinate = |axis: &str, value: &Text| {
            self.ranged(
                &format!("{field}.{axis}"),
                value,
                Dimension::Length,
                &POSITION,
            )
        };
        Ok(Some([
            coordinate("x", &p.x)?,
            coordinate("y", &p.y)?,
            coordinate("z", &p.z)?,
        ]))
    }

    pub(super) fn location(&self, span: &Range<usize>) -> Location {
        line_column(self.text, span.start)
    }

    pub(super) fn name(
        &self,
        field: &str,
        name: &Text,
        taken: &[&str],
    ) -> Result<String, MissionError> {
        let value = name.get_ref().trim();
        if value.is_empty() {
            return self.error(&name.span(), field, "must not be empty");
        }
        if value.chars().count() > MAX_NAME_CHARS {
            return self.error(
                &name.span(),
                field,
                format!(
                    "has {} characters; at most {MAX_NAME_CHARS} (names become file names)",
                    value.chars().count()
                ),
            );
        }
        if let Some(c) = value.chars().find(|c| c.is_control()) {
            return self.error(
                &name.span(),
                field,
                format!("contains the control character {c:?}; a name is one line of text"),
            );
        }
        if taken.contains(&value) {
            return self.error(&name.span(), field, format!("'{value}' is used twice"));
        }
        Ok(value.to_string())
    }
}

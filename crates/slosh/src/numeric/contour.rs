//! Contour files: a tank's meridian as CSV lines `z_m,r_m` (metres), read by `slosh shape --contour` and by a
//! mission file's `shape = { kind = "contour", file = ... }`.
//!
//! Blank lines and lines starting with `#` are skipped anywhere, and so is the first other line when it is not two
//! numbers (a header). The points go to [`AxisymmetricTank::from_points`], which closes the contour to the axis and
//! checks it; an end radius within 1e-12 of the contour's size of the axis is taken as on it (a CAD export writes
//! 3e-17 for 0).
//!
//! A file is refused by its size, before it is read, above [`MAX_BYTES`], and by its count above [`MAX_POINTS`]: a
//! meridian needs tens of points and a digitised drawing a few thousand, while the solver's work grows with every
//! segment.

use std::path::Path;

use super::geometry::AxisymmetricTank;

/// The largest contour file read, bytes (about 40,000 lines of `z_m,r_m`).
pub const MAX_BYTES: u64 = 1 << 20;

/// The most points a contour may have.
pub const MAX_POINTS: usize = 10_000;

/// Why a contour file could not be used; `line` is 1-based, 0 when the problem is the contour as a whole.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{problem}", if *line > 0 { format!("line {line}: ") } else { String::new() })]
pub struct ContourError {
    pub line: usize,
    pub problem: String,
}

impl ContourError {
    fn whole(problem: impl Into<String>) -> Self {
        Self {
            line: 0,
            problem: problem.into(),
        }
    }
}

/// The text of a contour file: refused by size before reading, and located (line, column) when it is not UTF-8.
pub fn read(path: &Path) -> Result<String, ContourError> {
    let size = std::fs::metadata(path)
        .map_err(|e| ContourError::whole(e.to_string()))?
        .len();
    if size > MAX_BYTES {
        return Err(ContourError::whole(format!(
            "is {size} bytes; a contour file may have at most {MAX_BYTES} bytes ({MAX_POINTS} points)"
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| ContourError::whole(e.to_string()))?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let before = &e.as_bytes()[..valid];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        let column = String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count()
            + 1;
        ContourError {
            line,
            problem: format!("column {column}: not UTF-8 text"),
        }
    })
}

/// The (z, r) points of a contour file's text.
pub fn parse_points(text: &str) -> Result<Vec<(f64, f64)>, ContourError> {
    let mut points = Vec::new();
    let mut header_allowed = true;
    for (index, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = fields.iter().map(|f| f.parse().ok()).collect();
        let first = std::mem::replace(&mut header_allowed, false);
        match parsed.as_deref() {
            Some([z, r]) => points.push((*z, *r)),
            _ if first => continue, // a header line
            _ => {
                return Err(ContourError {
                    line: index + 1,
                    problem: "expected two numbers `z_m,r_m`".into(),
                });
            }
        }
        if points.len() > MAX_POINTS {
            return Err(ContourError {
                line: index + 1,
                problem: format!("more than {MAX_POINTS} points"),
            });
        }
    }
    Ok(points)
}

/// The tank of a contour file's text.
pub fn parse_tank(text: &str) -> Result<AxisymmetricTank, ContourError> {
    let mut points = parse_points(text)?;
    // An end radius that is zero but for rounding is on the axis (from_points would see a sliver of a plate).
    let scale = points
        .iter()
        .fold(0.0_f64, |m, &(z, r)| m.max(z.abs()).max(r.abs()));
    let n = points.len();
    for i in [0, n.saturating_sub(1)] {
        if let Some(point) = points.get_mut(i)
            && point.1.abs() <= 1e-12 * scale
        {
            point.1 = 0.0;
        }
    }
    AxisymmetricTank::from_points(&points)
        .map_err(|e| ContourError::whole(format!("{}: {}", e.field, e.problem)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_comments_and_bad_lines() {
        let text = "z_m,r_m\n# a cone\n0,0\n0,1\n1,0\n";
        assert_eq!(
            parse_points(text).unwrap(),
            vec![(0.0, 0.0), (0.0, 1.0), (1.0, 0.0)]
        );
        let error = parse_points("0,0\n0,1\nx,2\n").unwrap_err();
        assert_eq!(error.to_string(), "line 3: expected two numbers `z_m,r_m`");
        assert!(parse_tank("0,1\n").is_err());
    }

    #[test]
    fn comments_and_blank_lines_before_the_header_are_skipped() {
        let text = "# exported from CAD\n\n  \nz_m,r_m\n# a cone\n0,0\n0,1\n1,0\n";
        assert_eq!(
            parse_points(text).unwrap(),
            vec![(0.0, 0.0), (0.0, 1.0), (1.0, 0.0)]
        );
        // Only one header: a second line of text is an error.
        let error = parse_points("z_m,r_m\nheight,radius\n0,0\n").unwrap_err();
        assert_eq!(error.line, 2);
    }

    #[test]
    fn end_radius_of_rounding_size_is_on_the_axis() {
        let tank = parse_tank("0,3e-17\n0,1\n1,1\n1,3e-17\n").unwrap();
        let exact = parse_tank("0,0\n0,1\n1,1\n1,0\n").unwrap();
        assert!((tank.capacity_m3() - exact.capacity_m3()).abs() < 1e-12);
    }

    #[test]
    fn too_many_points_are_refused_while_parsing() {
        let text: String = (0..=MAX_POINTS + 1).map(|k| format!("{k},1\n")).collect();
        let error = parse_points(&text).unwrap_err();
        assert!(error.problem.contains("more than"), "{error}");
    }
}

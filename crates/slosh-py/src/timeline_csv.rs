//! `timeline.csv` as columns: the library writes the table (one definition of its columns), this reads it back.
//! The writer prints the shortest text that reads back to the same f64 (ryu), so the numbers are the flight's own.

/// The columns that hold names and words, not numbers.
const TEXT_COLUMNS: [&str; 5] = ["maneuver", "tank", "role", "status", "reason"];

pub enum Column {
    Text(Vec<String>),
    /// NaN where the cell is empty (a row outside the model).
    Number(Vec<f64>),
}

pub struct Columns {
    pub names: Vec<String>,
    pub columns: Vec<Column>,
}

/// The fields of one CSV line (RFC 4180: a quoted field may hold commas and doubled quotes).
fn fields(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    out.push(field);
    out
}

impl Columns {
    pub fn parse(csv: &[u8]) -> Result<Columns, String> {
        let text = std::str::from_utf8(csv).map_err(|e| e.to_string())?;
        let mut lines = text.lines();
        let names = fields(lines.next().ok_or("timeline.csv has no header")?);
        let mut columns: Vec<Column> = names
            .iter()
            .map(|name| {
                if TEXT_COLUMNS.contains(&name.as_str()) {
                    Column::Text(Vec::new())
                } else {
                    Column::Number(Vec::new())
                }
            })
            .collect();
        for (row, line) in lines.enumerate() {
            let cells = fields(line);
            if cells.len() != names.len() {
                return Err(format!(
                    "timeline.csv row {}: {} fields, header has {}",
                    row + 1,
                    cells.len(),
                    names.len()
                ));
            }
            for (column, cell) in columns.iter_mut().zip(cells) {
                match column {
                    Column::Text(values) => values.push(cell),
                    Column::Number(values) if cell.is_empty() => values.push(f64::NAN),
                    Column::Number(values) => values.push(
                        cell.parse()
                            .map_err(|_| format!("timeline.csv row {}: '{cell}'", row + 1))?,
                    ),
                }
            }
        }
        Ok(Columns { names, columns })
    }
}

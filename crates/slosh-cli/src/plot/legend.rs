//! Which curves are drawn, in which colour and line, and the legend that names them: identical curves merged into
//! one entry, one palette colour per drawn curve, and a legend box placed where it covers no data.

use std::ops::Range;

use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::{FONT, Figure, PALETTE, Series, Style, segments};

/// A curve as drawn: after merging identical ones (`name` lists them all) and choosing its colour.
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    pub color: RGBColor,
}

/// The figure's series with identical ones (equal to round-off, same fixed colour if any) merged, each merged
/// curve named after all of its members, and palette colours given in order. Past the palette's ten colours a curve
/// gets the next line or marker shape, so no two drawn curves look alike.
pub fn drawn_series(figure: &Figure) -> Vec<Drawn> {
    let scale = figure
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .flat_map(|&(x, y)| [x.abs(), y.abs()])
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let mut groups: Vec<(Vec<&str>, &Series)> = Vec::new();
    for series in &figure.series {
        match groups.iter_mut().find(|(_, first)| {
            first.color == series.color && same(&first.points, &series.points, scale)
        }) {
            Some((names, _)) => names.push(&series.name),
            None => groups.push((vec![&series.name], series)),
        }
    }
    let mut next = 0;
    groups
        .into_iter()
        .map(|(names, series)| {
            let (color, style) = match series.color {
                Some(color) => (color, series.style),
                None => {
                    let i = next;
                    next += 1;
                    let style = (0..i / PALETTE.len()).fold(series.style, |s, _| variant(s));
                    (PALETTE[i % PALETTE.len()], style)
                }
            };
            Drawn {
                name: join_names(&names),
                points: series.points.clone(),
                style,
                color,
            }
        })
        .collect()
}

/// Two curves are the same when every point agrees to round-off (a relative 1e-9, and 1e-12 of the figure's
/// largest value near zero); gaps must coincide.
fn same(a: &[(f64, f64)], b: &[(f64, f64)], scale: f64) -> bool {
    let close = |u: f64, v: f64| {
        (!u.is_finite() && !v.is_finite())
            || (u - v).abs() <= 1e-9 * 0.5 * (u.abs() + v.abs()) + 1e-12 * scale
    };
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| close(p.0, q.0) && close(p.1, q.1))
}

/// The next look for a curve whose colour repeats.
fn variant(style: Style) -> Style {
    match style {
        Style::Line => Style::Dashed,
        Style::Dashed => Style::Dotted,
        Style::Dotted => Style::Line,
        Style::Markers => Style::Crosses,
        Style::Crosses => Style::Markers,
    }
}

/// One legend label for merged curves: the words they share at the end are said once, after the ones that differ
/// ("fuel-1 mode 1" and "fuel-2 mode 1" make "fuel-1, fuel-2 mode 1").
pub fn join_names(names: &[&str]) -> String {
    if names.len() == 1 {
        return names[0].to_string();
    }
    let words: Vec<Vec<&str>> = names.iter().map(|n| n.split(' ').collect()).collect();
    let shortest = words.iter().map(Vec::len).min().unwrap_or(0);
    let shared = (0..shortest.saturating_sub(1))
        .take_while(|&k| {
            let word = words[0][words[0].len() - 1 - k];
            words.iter().all(|w| w[w.len() - 1 - k] == word)
        })
        .count();
    let mut heads: Vec<String> = Vec::new();
    for w in &words {
        let head = w[..w.len() - shared].join(" ");
        if !heads.contains(&head) {
            heads.push(head);
        }
    }
    let tail = words[0][words[0].len() - shared..].join(" ");
    if tail.is_empty() {
        heads.join(", ")
    } else {
        format!("{} {tail}", heads.join(", "))
    }
}

/// Dash and gap lengths of a dashed or dotted line at drawing scale `s`; the legend's swatch uses the same.
pub fn dash(style: Style, s: u32) -> (u32, u32) {
    match style {
        Style::Dotted => (3 * s, 5 * s),
        _ => (10 * s, 6 * s),
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    None,
    /// Inside the plot, its top-left corner at this pixel.
    Inside((i32, i32)),
    /// To the right of the axes.
    Outside,
}

enum Row {
    Entry {
        name: String,
        style: Style,
        color: RGBColor,
    },
    Note(String),
}

pub struct Legend {
    rows: Vec<Row>,
    width: i32,
    s: i32,
}

const ENTRY_FONT: i32 = 17;
const NOTE_FONT: i32 = 16;

impl Legend {
    /// The legend of a figure: an entry per drawn curve when the figure has more than one series, and its notes.
    /// `measure(text, font size)`: the text's size in drawing pixels. None when there is nothing to say.
    pub fn new(
        figure: &Figure,
        drawn: &[Drawn],
        measure: impl Fn(&str, i32) -> (i32, i32),
        s: i32,
    ) -> Option<Legend> {
        let mut rows = Vec::new();
        if figure.series.len() > 1 {
            rows.extend(drawn.iter().map(|d| Row::Entry {
                name: d.name.clone(),
                style: d.style,
                color: d.color,
            }));
        }
        rows.extend(figure.notes.iter().cloned().map(Row::Note));
        if rows.is_empty() {
            return None;
        }
        let width = rows
            .iter()
            .map(|row| match row {
                Row::Entry { name, .. } => 38 * s + measure(name, ENTRY_FONT).0,
                Row::Note(text) => measure(text, NOTE_FONT).0,
            })
            .max()
            .unwrap_or(0)
            + 2 * Self::PAD * s;
        Some(Legend { rows, width, s })
    }

    const PAD: i32 = 8;
    const ROW: i32 = 24;

    pub fn width(&self) -> i32 {
        self.width
    }

    pub fn height(&self) -> i32 {
        (2 * Self::PAD + Self::ROW * self.rows.len() as i32) * self.s
    }

    /// The first of the plot's corners (then places down its right, left and middle) where the box covers no drawn
    /// pixel, else outside.
    pub fn place(&self, plot: (Range<i32>, Range<i32>), ink: &[(i32, i32)]) -> Placement {
        let (xs, ys) = plot;
        let (w, h, inset) = (self.width, self.height(), 8 * self.s);
        if w > xs.end - xs.start - 2 * inset || h > ys.end - ys.start - 2 * inset {
            return Placement::Outside;
        }
        let (left, right) = (xs.start + inset, xs.end - inset - w);
        let (top, bottom) = (ys.start + inset, ys.end - inset - h);
        let centre = (left + right) / 2;
        // The corners first, then down the right, left and middle of the plot, a few pixels at a time.
        let corners = [(right, top), (left, top), (right, bottom), (left, bottom)];
        let step = (4 * self.s) as usize;
        let along = [right, left, centre]
            .into_iter()
            .flat_map(|x| (top..=bottom).step_by(step).map(move |y| (x, y)));
        let mut candidates = corners.into_iter().chain(along);
        // A curve's stroke and a marker's radius reach a few pixels past the sampled point.
        let reach = 6 * self.s;
        candidates
            .find(|&(x0, y0)| {
                !ink.iter().any(|&(x, y)| {
                    x >= x0 - reach && x <= x0 + w + reach && y >= y0 - reach && y <= y0 + h + reach
                })
            })
            .map_or(Placement::Outside, Placement::Inside)
    }

    pub fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        (x0, y0): (i32, i32),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let s = self.s;
        let corner = (x0 + self.width, y0 + self.height());
        root.draw(&Rectangle::new([(x0, y0), corner], WHITE.mix(0.9).filled()))?;
        root.draw(&Rectangle::new(
            [(x0, y0), corner],
            BLACK.stroke_width(s as u32),
        ))?;
        for (i, row) in self.rows.iter().enumerate() {
            let top = y0 + (Self::PAD + Self::ROW * i as i32) * s;
            let mid = top + Self::ROW * s / 2;
            let left = x0 + Self::PAD * s;
            match row {
                Row::Entry { name, style, color } => {
                    swatch(root, *style, *color, (left, mid), s)?;
                    root.draw(&Text::new(
                        name.clone(),
                        (left + 38 * s, mid),
                        text_style(ENTRY_FONT * s, BLACK),
                    ))?;
                }
                Row::Note(text) => {
                    root.draw(&Text::new(
                        text.clone(),
                        (left, mid),
                        text_style(NOTE_FONT * s, RGBColor(60, 60, 60)),
                    ))?;
                }
            }
        }
        Ok(())
    }
}

fn text_style(size: i32, color: RGBColor) -> TextStyle<'static> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    (FONT, size)
        .into_font()
        .color(&color)
        .pos(Pos::new(HPos::Left, VPos::Center))
}

/// The legend's sample of a curve, drawn as the curve is.
fn swatch<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    style: Style,
    color: RGBColor,
    (x, y): (i32, i32),
    s: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let line = color.stroke_width(2 * s as u32);
    let ends = vec![(x, y), (x + 30 * s, y)];
    match style {
        Style::Line => root.draw(&PathElement::new(ends, line)),
        Style::Dashed | Style::Dotted => {
            let (on, off) = dash(style, s as u32);
            root.draw(&DashedPathElement::new(ends, on, off, line))
        }
        Style::Markers => root.draw(&Circle::new((x + 15 * s, y), 3 * s, color.filled())),
        Style::Crosses => root.draw(&Cross::new((x + 15 * s, y), 5 * s, line)),
    }
}

/// Pixels the drawn data occupies (curves sampled every two drawing pixels, markers, event lines and their labels):
/// what a legend must not cover.
pub fn ink<DB, X, Y>(
    chart: &ChartContext<DB, Cartesian2d<X, Y>>,
    figure: &Figure,
    drawn: &[Drawn],
    x: &Range<f64>,
    y: &Range<f64>,
    s: u32,
) -> Vec<(i32, i32)>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let step = 2.0 * f64::from(s);
    let mut out = Vec::new();
    let line = |a: (i32, i32), b: (i32, i32), out: &mut Vec<(i32, i32)>| {
        let n = (f64::from((b.0 - a.0).abs().max((b.1 - a.1).abs())) / step).ceil() as i32;
        for k in 0..=n.max(1) {
            let t = f64::from(k) / f64::from(n.max(1));
            out.push((
                a.0 + (f64::from(b.0 - a.0) * t).round() as i32,
                a.1 + (f64::from(b.1 - a.1) * t).round() as i32,
            ));
        }
    };
    for series in drawn {
        for segment in segments(figure, &series.points) {
            let pixels: Vec<(i32, i32)> = segment.iter().map(|p| chart.backend_coord(p)).collect();
            match series.style {
                Style::Markers | Style::Crosses => out.extend(pixels),
                _ => {
                    out.push(pixels[0]);
                    for pair in pixels.windows(2) {
                        line(pair[0], pair[1], &mut out);
                    }
                }
            }
        }
    }
    for marker in figure.markers.iter().filter(|m| x.contains(&m.x)) {
        let top = chart.backend_coord(&(marker.x, y.end));
        let bottom = chart.backend_coord(&(marker.x, y.start));
        line(top, bottom, &mut out);
        // The label hangs right of the line's top: about 9 pixels a character, 20 high.
        let label_w = 9 * s as i32 * marker.label.chars().count() as i32;
        line(top, (top.0 + label_w, top.1), &mut out);
        line(
            (top.0, top.1 + 20 * s as i32),
            (top.0 + label_w, top.1 + 20 * s as i32),
            &mut out,
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merged_names_say_the_shared_words_once() {
        assert_eq!(join_names(&["fuel-1 mode 1"]), "fuel-1 mode 1");
        assert_eq!(
            join_names(&["fuel-1 mode 1", "fuel-2 mode 1"]),
            "fuel-1, fuel-2 mode 1"
        );
        assert_eq!(
            join_names(&["fuel-1 (fuel)", "fuel-2 (fuel)", "oxidizer-1 (oxidizer)"]),
            "fuel-1 (fuel), fuel-2 (fuel), oxidizer-1 (oxidizer)"
        );
        assert_eq!(join_names(&["midcourse", "retro"]), "midcourse, retro");
        assert_eq!(join_names(&["a x", "a x"]), "a x");
    }

    #[test]
    fn identical_curves_are_drawn_once_and_colours_never_repeat() {
        let ramp = |k: f64| (0..50).map(|i| (f64::from(i), k * f64::from(i))).collect();
        let mut figure = Figure::new("t", "x", "y");
        for k in 0..12 {
            figure = figure.with_series(Series::new(
                format!("tank-{k} mode 1"),
                ramp(f64::from(k)),
                Style::Line,
            ));
        }
        // Equal to round-off: merged; one part in 1e6 apart: kept apart.
        let mut off = ramp(3.0);
        off[10].1 *= 1.0 + 1e-13;
        figure = figure.with_series(Series::new("copy-3 mode 1", off, Style::Line));
        let mut apart = ramp(3.0);
        apart[10].1 *= 1.0 + 1e-6;
        figure = figure.with_series(Series::new("near-3 mode 1", apart, Style::Line));
        let drawn = drawn_series(&figure);
        assert_eq!(drawn.len(), 13);
        assert_eq!(drawn[3].name, "tank-3, copy-3 mode 1");
        let looks: Vec<_> = drawn.iter().map(|d| (d.color, d.style)).collect();
        for (i, a) in looks.iter().enumerate() {
            assert!(!looks[i + 1..].contains(a), "{i} repeats {a:?}");
        }
        assert_eq!(drawn[10].style, Style::Dashed);
    }

    fn legend(rows: usize) -> Legend {
        let mut figure = Figure::new("t", "x", "y");
        for k in 0..rows {
            figure = figure.with_series(Series::new(format!("s{k}"), vec![], Style::Line));
        }
        let drawn = drawn_series(&figure);
        Legend::new(
            &figure,
            &drawn,
            |t, size| (t.len() as i32 * size / 2, size),
            1,
        )
        .unwrap()
    }

    #[test]
    fn the_legend_takes_the_first_empty_corner_else_goes_outside() {
        let plot = (0..800, 0..500);
        let legend = legend(3);
        assert_eq!(
            legend.place(plot.clone(), &[]),
            Placement::Inside((800 - 8 - legend.width(), 8))
        );
        // Data in the top right: the top left is next.
        assert_eq!(
            legend.place(plot.clone(), &[(790, 10)]),
            Placement::Inside((8, 8))
        );
        // Data everywhere: outside.
        let everywhere: Vec<_> = (0..800)
            .step_by(10)
            .flat_map(|x| (0..500).step_by(10).map(move |y| (x, y)))
            .collect();
        assert_eq!(legend.place(plot, &everywhere), Placement::Outside);
    }
}

//! Figures: a small description of an x-y plot, drawn to SVG (for files and for inlining into the HTML report) and to
//! PNG, with plotters.
//!
//! Font decision: the PNG is rasterised by plotters' `ab_glyph` feature from DejaVu Sans, embedded in the binary by
//! the `dejavu` crate (the TTF files as crates.io ships them, with their licence). plotters' default `ttf` feature
//! would ask the system through font-kit, which links fontconfig and freetype and finds no font at all on a fresh
//! Debian machine; rendering the SVG with resvg would also work but brings a second renderer and its own font
//! database for the same result. The SVG keeps its text as `<text font-family="sans-serif">`, so a browser uses its
//! own fonts there; the embedded font only sizes the label areas and draws the PNG.
//!
//! Data that cannot be drawn is skipped, never a panic: non-finite points, and non-positive values on a logarithmic
//! axis, break a line into segments rather than joining across the gap; empty figures and constant data get a
//! padded range.

//!
//! Legibility: identical curves (equal to round-off) are drawn once under one legend entry naming them all; every
//! drawn curve gets its own colour (and, past ten, its own dash or marker shape); the legend's swatch is drawn as
//! the curve is (dashed for dashed); the legend goes in the corner of the plot that covers no data, else outside
//! the axes on the right. Both formats are drawn at several times their pixel size (the SVG scaled back by its
//! `viewBox`, the PNG averaged down), because plotters places every vertex on a whole pixel: at 1:1 a slowly
//! changing curve shows that rounding as steps.

mod draw;
mod fast_lines;
mod legend;

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::prelude::*;

use draw::draw;

/// Pixel size of every figure, SVG and PNG alike, so the two look the same.
const SIZE: (u32, u32) = (960, 600);
/// How many times finer than [`SIZE`] each format is drawn (see the module note on steps).
const SVG_SCALE: u32 = 4;
const PNG_SCALE: u32 = 2;
/// The family name under which the embedded font is registered, and which the SVG asks the browser for.
const FONT: &str = "sans-serif";

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    Line,
    Dashed,
    Dotted,
    Markers,
    /// Crosses, for points that must stand out (an unstable pole).
    Crosses,
}

/// One named curve. `color`: a fixed colour (e.g. red for unstable poles, grey for a reference line) instead of the
/// next one of the palette.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    pub color: Option<RGBColor>,
}

/// A reference line's colour: dark grey, apart from the palette.
pub const REFERENCE: RGBColor = RGBColor(70, 70, 70);
/// Red, for what is wrong (an unstable pole).
pub const ALARM: RGBColor = RGBColor(214, 39, 40);

impl Series {
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Series {
            name: name.into(),
            points,
            style,
            color: None,
        }
    }

    pub fn with_color(mut self, color: RGBColor) -> Self {
        self.color = Some(color);
        self
    }
}

/// A labelled vertical line across the plot, e.g. an event during a burn.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub x: f64,
    pub label: String,
}

/// An x-y figure. Axis labels carry their units, as the caller writes them (e.g. "burn time (s)").
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub series: Vec<Series>,
    pub markers: Vec<Marker>,
    /// Lines of text shown in the legend box, under its entries (what the curves alone cannot say).
    pub notes: Vec<String>,
    /// Values the y axis must reach (e.g. 0 for a damping ratio), whatever the data.
    pub y_include: Vec<f64>,
    /// Values the x axis must reach (e.g. 0 in the complex plane).
    pub x_include: Vec<f64>,
}

impl Figure {
    /// A figure with linear axes and nothing on it yet.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Figure {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_log: false,
            y_log: false,
            series: Vec::new(),
            markers: Vec::new(),
            notes: Vec::new(),
            y_include: Vec::new(),
            x_include: Vec::new(),
        }
    }

    pub fn with_log_axes(mut self, x_log: bool, y_log: bool) -> Self {
        self.x_log = x_log;
        self.y_log = y_log;
        self
    }

    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    pub fn with_marker(mut self, x: f64, label: impl Into<String>) -> Self {
        self.markers.push(Marker {
            x,
            label: label.into(),
        });
        self
    }

    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    pub fn with_y_include(mut self, y: f64) -> Self {
        self.y_include.push(y);
        self
    }

    pub fn with_x_include(mut self, x: f64) -> Self {
        self.x_include.push(x);
        self
    }

    /// Whether a point can be placed on this figure's axes.
    fn drawable(&self, (x, y): (f64, f64)) -> bool {
        x.is_finite() && y.is_finite() && (!self.x_log || x > 0.0) && (!self.y_log || y > 0.0)
    }
}

#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    #[error("drawing figure '{title}': {message}")]
    Draw { title: String, message: String },
    #[error("encoding PNG of figure '{title}': {message}")]
    Encode { title: String, message: String },
    #[error("writing {}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// The most points a plotted curve keeps: far more than a 960-pixel-wide figure can show, few enough that a 0.01-s
/// flight's 78,000 samples per curve do not make megabyte SVGs.
pub const MAX_POINTS: usize = 2000;

/// About `max` of `points` at an even stride, always keeping the last one, so a burn's exact end (which falls off
/// the output grid) stays on the plot. The curves plotted here are smooth between samples, so striding loses nothing
/// a reader could see. A non-finite value is a gap (a row outside the model, [`Series`] draws no line across it):
/// every gap point and its finite neighbours are kept, so a stride can neither step over a gap nor move its edges.
pub fn decimate(points: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    let max = max.max(2);
    if points.len() <= max {
        return points;
    }
    let stride = (points.len() - 1).div_ceil(max - 1);
    let gap = |i: usize| points.get(i).is_some_and(|p| !p.1.is_finite());
    let last = points.len() - 1;
    (0..points.len())
        .filter(|&i| i % stride == 0 || i == last || gap(i) || gap(i + 1) || (i > 0 && gap(i - 1)))
        .map(|i| points[i])
        .collect()
}

/// The figure as a standalone SVG document (an `<svg>` element, no XML prolog, so it also inlines into HTML),
/// [`SIZE`] pixels on the page.
pub fn svg_string(figure: &Figure) -> Result<String, PlotError> {
    let fine = (SIZE.0 * SVG_SCALE, SIZE.1 * SVG_SCALE);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, fine).into_drawing_area();
        draw(&root, figure, SVG_SCALE)?;
    }
    // plotters sizes the document by its drawing size; the page size is SIZE, the viewBox keeps the fine grid.
    let drawn = format!("width=\"{}\" height=\"{}\"", fine.0, fine.1);
    let page = format!("width=\"{}\" height=\"{}\"", SIZE.0, SIZE.1);
    Ok(svg.replacen(&drawn, &page, 1))
}

/// The figure as PNG bytes (RGB, [`SIZE`] pixels): drawn [`PNG_SCALE`] times finer and averaged down.
pub fn png_bytes(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    use image::ImageEncoder;
    let (width, height) = SIZE;
    let fine = (width * PNG_SCALE, height * PNG_SCALE);
    let mut rgb = vec![0u8; fine.0 as usize * fine.1 as usize * 3];
    {
        let root =
            fast_lines::FastLines(BitMapBackend::with_buffer(&mut rgb, fine)).into_drawing_area();
        draw(&root, figure, PNG_SCALE)?;
    }
    let rgb = box_down(&rgb, fine.0 as usize, PNG_SCALE as usize);
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&rgb, width, height, image::ColorType::Rgb8)
        .map_err(|error| PlotError::Encode {
            title: figure.title.clone(),
            message: error.to_string(),
        })?;
    Ok(png)
}

/// Averages each `k`×`k` block of an RGB image `width` pixels wide into one pixel (a box filter: the exact area
/// coverage of a supersampled drawing).
fn box_down(rgb: &[u8], width: usize, k: usize) -> Vec<u8> {
    let height = rgb.len() / (3 * width);
    let (w, h) = (width / k, height / k);
    let mut out = vec![0u8; w * h * 3];
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let mut sum = 0u32;
                for dy in 0..k {
                    let row = (y * k + dy) * width;
                    for dx in 0..k {
                        sum += u32::from(rgb[(row + x * k + dx) * 3 + c]);
                    }
                }
                out[(y * w + x) * 3 + c] = ((sum + (k * k / 2) as u32) / (k * k) as u32) as u8;
            }
        }
    }
    out
}

pub fn write_svg(figure: &Figure, path: &Path) -> Result<(), PlotError> {
    write(path, svg_string(figure)?.as_bytes())
}

pub fn write_png(figure: &Figure, path: &Path) -> Result<(), PlotError> {
    write(path, &png_bytes(figure)?)
}

/// The figure as `svg_path` and as the PNG beside it (same stem): every command writes both.
pub fn write_svg_and_png(figure: &Figure, svg_path: &Path) -> Result<(), PlotError> {
    write_svg(figure, svg_path)?;
    write_png(figure, &svg_path.with_extension("png"))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), PlotError> {
    std::fs::write(path, bytes).map_err(|source| PlotError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Registers the embedded font once per process; plotters looks fonts up by family name in a global table.
fn register_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "the embedded DejaVu Sans font did not parse".to_string())
        })
        .clone()
}

/// Runs of consecutive drawable points.
fn segments(figure: &Figure, points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|&p| !figure.drawable(p))
        .filter(|run| !run.is_empty())
        .map(<[_]>::to_vec)
        .collect()
}

/// The plotted range of some values: padded by `pad` of the span (in decades on a log axis), and widened around a
/// constant value so that plotters never gets an empty range.
fn axis_range(values: impl Iterator<Item = f64>, log: bool, pad: f64) -> Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        let v = if log { v.log10() } else { v };
        (lo.min(v), hi.max(v))
    });
    let (lo, hi) = if lo > hi {
        (0.0, 1.0) // no data: one unit, or one decade from 1 on a log axis
    } else if hi - lo > 0.0 && (hi - lo).is_finite() {
        let d = (hi - lo) * pad;
        (lo - d, hi + d)
    } else if hi - lo > 0.0 {
        // A span beyond f64 hangs plotters' tick search: clamp the range so the span is finite.
        (lo.max(-f64::MAX / 4.0), hi.min(f64::MAX / 4.0))
    } else {
        let d = if log || lo == 0.0 {
            0.5
        } else {
            lo.abs() * 0.1
        };
        (lo - d, hi + d)
    };
    if log {
        10f64.powf(lo)..10f64.powf(hi)
    } else {
        lo..hi
    }
}

/// A tick label of about four significant digits; values that are round-off next to the axis span print as 0.
fn tick_label(v: f64, span: f64) -> String {
    let a = v.abs();
    if v == 0.0 || a < span.abs() * 1e-9 {
        return "0".to_string();
    }
    if !(1e-4..1e5).contains(&a) {
        let text = format!("{v:.3e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    let decimals = (3 - a.log10().floor() as i32).clamp(0, 7) as usize;
    trim_zeros(&format!("{v:.decimals$}")).to_string()
}

fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

/// Tableau 10: distinct, colour-blind-considerate hues.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

#[cfg(test)]
mod tests {
    use super::*;

    fn two_series() -> Figure {
        Figure::new("ω₁ <midcourse> & \"retro\"", "burn time (s)", "ω₁ (rad/s)")
            .with_series(Series::new(
                "fuel",
                (0..50)
                    .map(|i| (f64::from(i), 1.0 + f64::from(i) * 0.01))
                    .collect(),
                Style::Line,
            ))
            .with_series(Series::new(
                "oxidizer",
                vec![(0.0, 1.1), (25.0, 1.3), (49.0, 1.5)],
                Style::Markers,
            ))
            .with_marker(20.0, "capsule separation")
    }

    #[test]
    fn svg_has_title_escaped_axis_labels_and_a_legend() {
        let svg = svg_string(&two_series()).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
        assert!(svg.contains("&lt;midcourse&gt; &amp; &quot;retro&quot;"));
        assert!(svg.contains("burn time (s)") && svg.contains("ω₁ (rad/s)"));
        // plotters writes each text node on its own line.
        assert!(
            svg.contains("\nfuel\n") && svg.contains("\noxidizer\n"),
            "legend"
        );
        assert!(svg.contains("capsule separation"));
    }

    #[test]
    fn decimation_keeps_at_most_max_points_and_the_exact_end() {
        let points: Vec<(f64, f64)> = (0..78_001).map(|i| (f64::from(i) * 0.01, 1.0)).collect();
        let mut with_end = points.clone();
        with_end.push((780.005, 2.0));
        let kept = decimate(with_end, MAX_POINTS);
        assert!(kept.len() <= MAX_POINTS, "{}", kept.len());
        assert_eq!(kept[0], (0.0, 1.0));
        assert_eq!(kept.last(), Some(&(780.005, 2.0)));
        assert_eq!(decimate(points[..10].to_vec(), MAX_POINTS).len(), 10);
        // A one-sample gap in the middle of a long curve survives decimation with both its edges, whatever the
        // stride (it used to be stepped over, joining the curve across it).
        let mut gapped: Vec<(f64, f64)> = (0..100_001).map(|i| (i as f64, 1.0)).collect();
        gapped[50_001].1 = f64::NAN;
        let kept = decimate(gapped, MAX_POINTS);
        assert!(kept.len() <= MAX_POINTS + 4);
        let at = kept
            .iter()
            .position(|p| p.1.is_nan())
            .expect("the gap is kept");
        assert_eq!((kept[at - 1].0, kept[at + 1].0), (50_000.0, 50_002.0));
    }

    #[test]
    fn a_single_series_gets_no_legend() {
        let mut figure = two_series();
        figure.series.truncate(1);
        assert!(!svg_string(&figure).unwrap().contains("\nfuel\n"));
    }

    #[test]
    fn png_is_a_png_of_the_figure_size_with_text_drawn() {
        let png = png_bytes(&two_series()).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let image = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(image.dimensions(), SIZE);
        // The title is drawn with the embedded font: its band at the top holds dark pixels.
        let dark = (0..SIZE.0)
            .flat_map(|x| (5..35).map(move |y| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0.iter().all(|&c| c < 100))
            .count();
        assert!(dark > 100, "{dark} dark pixels in the title band");
    }

    /// Each degenerate case must draw (both backends) without a panic or an error.
    #[test]
    fn degenerate_data_draws() {
        let base = Figure::new("t", "x (s)", "y (m)");
        let nan = f64::NAN;
        let cases = vec![
            base.clone(),
            base.clone()
                .with_series(Series::new("empty", vec![], Style::Line)),
            base.clone()
                .with_series(Series::new("one", vec![(1.0, 2.0)], Style::Line)),
            base.clone()
                .with_series(Series::new("zero", vec![(0.0, 0.0)], Style::Dashed)),
            base.clone().with_series(Series::new(
                "constant",
                vec![(0.0, 5.0), (1.0, 5.0), (2.0, 5.0)],
                Style::Line,
            )),
            base.clone().with_series(Series::new(
                "nan",
                vec![
                    (0.0, 1.0),
                    (1.0, nan),
                    (2.0, 3.0),
                    (nan, 4.0),
                    (f64::INFINITY, 1.0),
                ],
                Style::Dashed,
            )),
            base.clone()
                .with_series(Series::new("all nan", vec![(nan, nan)], Style::Markers)),
            base.clone().with_series(Series::new(
                "huge",
                vec![(-1e308, -1e308), (1e308, 1e308)],
                Style::Line,
            )),
            base.clone()
                .with_log_axes(true, true)
                .with_series(Series::new(
                    "log with non-positive values",
                    vec![
                        (0.0, 1.0),
                        (-1.0, 2.0),
                        (1.0, 0.0),
                        (10.0, 100.0),
                        (100.0, 1e4),
                    ],
                    Style::Line,
                ))
                .with_marker(-5.0, "off a log axis")
                .with_marker(nan, "nan"),
            base.clone()
                .with_log_axes(false, true)
                .with_series(Series::new(
                    "constant on log",
                    vec![(1.0, 3.0), (2.0, 3.0)],
                    Style::Line,
                )),
            base.with_marker(3.0, "marker only"),
        ];
        for figure in &cases {
            let svg = svg_string(figure);
            assert!(svg.is_ok(), "{:?}: {svg:?}", figure.series);
            let png = png_bytes(figure);
            assert!(png.is_ok(), "{:?}: {png:?}", figure.series);
        }
    }

    #[test]
    fn ranges_are_padded_and_never_empty() {
        assert_eq!(axis_range([].into_iter(), false, 0.05), 0.0..1.0);
        assert_eq!(axis_range([5.0, 5.0].into_iter(), false, 0.05), 4.5..5.5);
        assert_eq!(axis_range([0.0].into_iter(), false, 0.0), -0.5..0.5);
        let r = axis_range([0.0, 10.0].into_iter(), false, 0.05);
        assert_eq!(r, -0.5..10.5);
        let r = axis_range([10.0, 1000.0].into_iter(), true, 0.0);
        assert!((r.start - 10.0).abs() < 1e-9 && (r.end - 1000.0).abs() < 1e-9);
        let r = axis_range([100.0].into_iter(), true, 0.0);
        assert!(r.start < 100.0 && r.end > 100.0);
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(0.0, 1.0), "0");
        assert_eq!(tick_label(2.5e-17, 1.0), "0");
        assert_eq!(tick_label(1.25, 1.0), "1.25");
        assert_eq!(tick_label(1234.5678, 1.0), "1235");
        assert_eq!(tick_label(0.012345, 0.01), "0.01235");
        assert_eq!(tick_label(150000.0, 1e5), "1.5e5");
        assert_eq!(tick_label(-2e-6, 1e-6), "-2e-6");
    }

    #[test]
    fn files_are_written_and_io_errors_are_values() {
        let dir = tempfile::tempdir().unwrap();
        let figure = two_series();
        write_svg(&figure, &dir.path().join("f.svg")).unwrap();
        write_png(&figure, &dir.path().join("f.png")).unwrap();
        assert!(dir.path().join("f.png").metadata().unwrap().len() > 1000);
        let missing = dir.path().join("no/such/dir/f.svg");
        assert!(matches!(
            write_svg(&figure, &missing),
            Err(PlotError::Io { path, .. }) if path == missing
        ));
    }
}

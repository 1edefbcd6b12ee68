//! A self-contained HTML report: one file with inline CSS and the figures inlined as SVG, so it opens offline, can
//! be mailed or archived as one file, and needs no JavaScript.
//!
//! Every figure's `<svg>` carries `data-figure="S.F"` (section and figure number, from 1), stable across runs of the
//! same report, so tests and readers can point at one figure.

use std::fmt::Write as _;

use crate::plot::{self, Figure, PlotError};

#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub caption: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    pub heading: String,
    pub paragraphs: Vec<String>,
    pub tables: Vec<Table>,
    /// (caption, figure)
    pub figures: Vec<(String, Figure)>,
}

impl Section {
    pub fn new(heading: impl Into<String>) -> Self {
        Section {
            heading: heading.into(),
            paragraphs: Vec::new(),
            tables: Vec::new(),
            figures: Vec::new(),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub title: String,
    /// Warnings shown above everything else, in a box that cannot be missed (an unstable closed loop); empty for
    /// none.
    pub banner: Vec<String>,
    pub sections: Vec<Section>,
}

/// Kept small and print-friendly; figures scale down to the page width.
const CSS: &str = "\
body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\
h1{border-bottom:2px solid #1f77b4;padding-bottom:.2em}\
h2{margin-top:2em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:1em 0;font-size:.92em}\
caption{text-align:left;font-weight:bold;padding:.3em 0}\
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}\
th{background:#f0f4f8}\
td:first-child,th:first-child{text-align:left}\
figure{margin:1.5em 0}\
figure svg{display:block;max-width:100%;height:auto;border:1px solid #eee}\
figcaption{font-size:.92em;color:#444;margin-top:.4em}\
.banner{border:3px solid #d62728;background:#fdecea;color:#7a1010;padding:.6em 1em;margin:1em 0;font-weight:bold}\
.banner p{margin:.3em 0}\
nav ol{columns:2}";

impl Report {
    pub fn new(title: impl Into<String>) -> Self {
        Report {
            title: title.into(),
            banner: Vec::new(),
            sections: Vec::new(),
        }
    }

    /// The whole page. Fails only if a figure cannot be drawn.
    pub fn to_html(&self) -> Result<String, PlotError> {
        let mut html = String::new();
        let title = escape(&self.title);
        // `write!` into a String cannot fail; the results are ignored for that reason.
        let _ = write!(
            html,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
             <title>{title}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<h1>{title}</h1>\n"
        );
        if !self.banner.is_empty() {
            html.push_str("<div class=\"banner\" role=\"alert\">\n");
            for line in &self.banner {
                let _ = writeln!(html, "<p>Warning: {}</p>", escape(line));
            }
            html.push_str("</div>\n");
        }
        if self.sections.len() > 1 {
            html.push_str("<nav><ol>\n");
            for (s, section) in self.sections.iter().enumerate() {
                let _ = writeln!(
                    html,
                    "<li><a href=\"#section-{}\">{}</a></li>",
                    s + 1,
                    escape(&section.heading)
                );
            }
            html.push_str("</ol></nav>\n");
        }
        for (s, section) in self.sections.iter().enumerate() {
            write_section(&mut html, s + 1, section)?;
        }
        html.push_str("</body>\n</html>\n");
        Ok(html)
    }
}

fn write_section(html: &mut String, number: usize, section: &Section) -> Result<(), PlotError> {
    let _ = writeln!(
        html,
        "<section id=\"section-{number}\">\n<h2>{}</h2>",
        escape(&section.heading)
    );
    for paragraph in &section.paragraphs {
        let _ = writeln!(html, "<p>{}</p>", escape(paragraph));
    }
    for table in &section.tables {
        write_table(html, table);
    }
    for (f, (caption, figure)) in section.figures.iter().enumerate() {
        let id = format!("{number}.{}", f + 1);
        let svg = plot::svg_string(figure)?;
        // plotters' SVG starts with `<svg `; the attributes go on the root element so a query finds the figure.
        let svg = match svg.strip_prefix("<svg") {
            Some(rest) => format!(
                "<svg data-figure=\"{id}\" role=\"img\" aria-label=\"{}\"{rest}",
                escape(&figure.title)
            ),
            None => svg,
        };
        let _ = writeln!(
            html,
            "<figure id=\"figure-{}\">\n{svg}<figcaption>Figure {id}. {}</figcaption>\n</figure>",
            id.replace('.', "-"),
            escape(caption)
        );
    }
    html.push_str("</section>\n");
    Ok(())
}

fn write_table(html: &mut String, table: &Table) {
    let _ = writeln!(
        html,
        "<table>\n<caption>{}</caption>",
        escape(&table.caption)
    );
    if !table.header.is_empty() {
        html.push_str("<thead><tr>");
        for cell in &table.header {
            let _ = write!(html, "<th scope=\"col\">{}</th>", escape(cell));
        }
        html.push_str("</tr></thead>\n");
    }
    html.push_str("<tbody>\n");
    for row in &table.rows {
        html.push_str("<tr>");
        for cell in row {
            let _ = write!(html, "<td>{}</td>", escape(cell));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</tbody>\n</table>\n");
}

/// Escapes text for HTML element content and for double- or single-quoted attribute values alike.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            other => out.push(other),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::{Series, Style};

    fn report() -> Report {
        let figure = |title: &str| {
            Figure::new(title, "t (s)", "m (kg)").with_series(Series::new(
                "a",
                vec![(0.0, 1.0), (1.0, 2.0)],
                Style::Line,
            ))
        };
        let mut first = Section::new("Inputs <raw> & \"quoted\"");
        first.paragraphs.push("5 < 6 & 'x' > \"y\"".into());
        first.tables.push(Table {
            caption: "Tanks".into(),
            header: vec!["tank".into(), "mass (kg)".into()],
            rows: vec![vec!["<fuel 1>".into(), "1.0".into()]],
        });
        first.figures.push(("mass <1>".into(), figure("one")));
        let mut second = Section::new("Plots");
        second.figures.push(("first".into(), figure("two")));
        second.figures.push(("second".into(), figure("three")));
        Report {
            title: "Mission <x>".into(),
            banner: Vec::new(),
            sections: vec![first, second],
        }
    }

    #[test]
    fn escapes_every_kind_of_text() {
        assert_eq!(
            escape("<a href='x'>&\"</a>"),
            "&lt;a href=&#39;x&#39;&gt;&amp;&quot;&lt;/a&gt;"
        );
        let html = report().to_html().unwrap();
        assert!(html.contains("<title>Mission &lt;x&gt;</title>"));
        assert!(html.contains("<h2>Inputs &lt;raw&gt; &amp; &quot;quoted&quot;</h2>"));
        assert!(html.contains("<p>5 &lt; 6 &amp; &#39;x&#39; &gt; &quot;y&quot;</p>"));
        assert!(html.contains("<td>&lt;fuel 1&gt;</td>"));
        assert!(html.contains("Figure 1.1. mass &lt;1&gt;</figcaption>"));
        assert!(!html.contains("<raw>") && !html.contains("<fuel 1>"));
    }

    #[test]
    fn figures_are_inlined_with_stable_ids_and_nothing_external() {
        let html = report().to_html().unwrap();
        for id in ["1.1", "2.1", "2.2"] {
            assert_eq!(
                html.matches(&format!("<svg data-figure=\"{id}\"")).count(),
                1,
                "{id}"
            );
        }
        assert_eq!(html.matches("<figure ").count(), 3);
        assert_eq!(html.matches("<figcaption>").count(), 3);
        assert_eq!(html, report().to_html().unwrap(), "deterministic");
        // No resource is fetched: no scripts, links, images or remote URLs other than the SVG namespace name.
        for forbidden in ["<script", "<link", "<img", "src=", "url("] {
            assert!(!html.contains(forbidden), "{forbidden}");
        }
        let without_namespace = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
        assert!(
            !without_namespace.contains("http"),
            "no URL but the SVG namespace"
        );
    }

    #[test]
    fn the_banner_comes_first_and_only_when_there_is_one() {
        assert!(!report().to_html().unwrap().contains("class=\"banner\""));
        let mut with = report();
        with.banner.push("closed loop UNSTABLE in <trim>".into());
        let html = with.to_html().unwrap();
        let banner = html.find("<div class=\"banner\" role=\"alert\">").unwrap();
        assert!(banner < html.find("<nav>").unwrap() && html.find("</h1>").unwrap() < banner);
        assert!(html.contains("<p>Warning: closed loop UNSTABLE in &lt;trim&gt;</p>"));
    }

    #[test]
    fn an_empty_report_is_a_valid_page() {
        let html = Report::new("empty").to_html().unwrap();
        assert!(html.starts_with("<!DOCTYPE html>") && html.ends_with("</html>\n"));
        assert!(!html.contains("<nav>"));
    }
}

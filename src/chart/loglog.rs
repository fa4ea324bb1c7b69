//! Log-log panels side by side in one SVG document, each with a title, axis labels, a legend
//! under the plot and a note at the bottom: the charts of the benchmarks (`catcheck-bench
//! count`).
//!
//! Both axes span whole decades (the smallest and largest drawable values rounded out to powers
//! of ten) with at most about eight labelled decades each; points at a non-positive coordinate
//! cannot be drawn on a logarithmic axis and are skipped.

#[cfg(test)]
use super::Style;
use super::{escape, legend_sample, marker_svg, stroke, Series};
use std::fmt::Write;

/// One log-log panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// Label of the x axis.
    pub xlabel: String,
    /// Label of the y axis.
    pub ylabel: String,
    /// The series.
    pub series: Vec<Series>,
    /// A note under the panel.
    pub note: String,
}

const W: f64 = 480.0;
const H: f64 = 380.0;
const ML: f64 = 70.0;
const MR: f64 = 20.0;
const MT: f64 = 50.0;
const MB: f64 = 90.0;
/// Stroke width of the series' lines (and of their legend samples).
const LINE_WIDTH: f64 = 2.0;

fn decades(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite() && *v > 0.0) {
        lo = lo.min(v.log10().floor());
        hi = hi.max(v.log10().ceil());
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi <= lo {
        hi = lo + 1.0;
    }
    (lo, hi)
}

fn panel_svg(p: &Panel, ox: f64, out: &mut String) {
    let good: Vec<Vec<(f64, f64)>> = p.series.iter().map(|s| s.drawable(true, true)).collect();
    let pts = || good.iter().flatten().copied();
    let (x0, x1) = decades(pts().map(|(x, _)| x));
    let (y0, y1) = decades(pts().map(|(_, y)| y));
    let pw = W - ML - MR;
    let ph = H - MT - MB;
    let px = |x: f64| ox + ML + (x.log10() - x0) / (x1 - x0) * pw;
    let py = |y: f64| MT + ph - (y.log10() - y0) / (y1 - y0) * ph;
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="24" font-size="15" text-anchor="middle" font-weight="bold">{}</text>"#,
        ox + ML + pw / 2.0,
        escape(&p.title)
    );
    let _ = writeln!(
        out,
        r##"<rect x="{:.1}" y="{MT}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#444"/>"##,
        ox + ML
    );
    let step_x = ((x1 - x0) / 8.0).ceil().max(1.0);
    let mut d = x0;
    while d <= x1 + 1e-9 {
        let x = px(10f64.powf(d));
        let _ = writeln!(
            out,
            r##"<line x1="{x:.1}" y1="{MT}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">1e{d}</text>"##,
            MT + ph,
            MT + ph + 16.0
        );
        d += step_x;
    }
    let step_y = ((y1 - y0) / 8.0).ceil().max(1.0);
    let mut d = y0;
    while d <= y1 + 1e-9 {
        let y = py(10f64.powf(d));
        let _ = writeln!(
            out,
            r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">1e{d}</text>"##,
            ox + ML,
            ox + ML + pw,
            ox + ML - 5.0,
            y + 4.0
        );
        d += step_y;
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#,
        ox + ML + pw / 2.0,
        MT + ph + 34.0,
        escape(&p.xlabel)
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {:.1} {:.1})">{}</text>"#,
        ox + 16.0,
        MT + ph / 2.0,
        ox + 16.0,
        MT + ph / 2.0,
        escape(&p.ylabel)
    );
    for (i, (s, good)) in p.series.iter().zip(&good).enumerate() {
        let _ = writeln!(out, r#"<g class="series" data-series="{i}">"#);
        if s.style.has_line() && good.len() > 1 {
            let path: Vec<String> = good
                .iter()
                .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
                .collect();
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" {}/>"#,
                path.join(" "),
                stroke(s.style, &s.color, LINE_WIDTH)
            );
        }
        if let Some(m) = s.style.marker() {
            for &(x, y) in good {
                let _ = writeln!(out, "{}", marker_svg(m, px(x), py(y), &s.color, 1));
            }
        }
        out.push_str("</g>\n");
    }
    out.push_str("<g class=\"legend\">\n");
    for (i, s) in p.series.iter().enumerate() {
        let lx = ox + ML + 8.0 + (i % 3) as f64 * 130.0;
        let ly = MT + ph + 52.0 + (i / 3) as f64 * 16.0;
        let _ = writeln!(
            out,
            r#"<g class="legend-entry" data-series="{i}">{}<text x="{:.1}" y="{:.1}" font-size="11">{}</text></g>"#,
            legend_sample(s.style, &s.color, LINE_WIDTH, lx, ly - 4.0, 14.0),
            lx + 18.0,
            ly,
            escape(&s.name)
        );
    }
    out.push_str("</g>\n");
    let _ = writeln!(
        out,
        r##"<text x="{:.1}" y="{:.1}" font-size="10" fill="#555">{}</text>"##,
        ox + ML,
        H - 4.0,
        escape(&p.note)
    );
}

/// The SVG document with `panels` side by side.
pub fn panels(panels: &[Panel]) -> String {
    let width = W * panels.len() as f64;
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{H}" viewBox="0 0 {width} {H}" font-family="sans-serif">"#
    );
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for (i, p) in panels.iter().enumerate() {
        panel_svg(p, i as f64 * W, &mut out);
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::super::tests::split_legend;
    use super::*;

    fn panel() -> Panel {
        Panel {
            title: "time <s>".into(),
            xlabel: "N".into(),
            ylabel: "seconds".into(),
            series: vec![
                Series::new(
                    "exact & more",
                    "#1f77b4",
                    Style::LinePoints,
                    vec![(16.0, 1e-6), (1024.0, 1e-3), (0.0, 1.0), (64.0, f64::NAN)],
                ),
                Series::new(
                    "f64",
                    "#d62728",
                    Style::Line,
                    vec![(16.0, 1e-7), (64.0, 1e-7)],
                ),
            ],
            note: "a note".into(),
        }
    }

    /// Every series has its line, a dot per drawable point and one legend entry; text is
    /// escaped.
    #[test]
    fn series_and_legend() {
        let s = panels(&[panel()]);
        assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
        // the marks of the series, outside the legend (whose samples repeat each style once)
        let (plot, legend) = split_legend(&s);
        assert_eq!(plot.matches("<polyline ").count(), 2, "{s}");
        assert_eq!(plot.matches(r##"r="3" fill="#1f77b4""##).count(), 2, "{s}");
        assert_eq!(plot.matches(r##"r="3" fill="#d62728""##).count(), 0, "{s}");
        assert_eq!(
            legend.matches(r##"r="3" fill="#1f77b4""##).count(),
            1,
            "{s}"
        );
        assert_eq!(
            legend.matches(r##"r="3" fill="#d62728""##).count(),
            0,
            "{s}"
        );
        assert!(s.contains(">exact &amp; more</text>") && s.contains(">f64</text>"));
        assert!(s.contains(">time &lt;s&gt;</text>") && s.contains(">a note</text>"));
        assert!(!s.contains("NaN") && !s.contains("inf"));
    }

    /// Both axes are logarithmic: decade ticks from 1e1 to 1e4 on x, 1e-7 to 1e-3 on y; two
    /// panels are side by side.
    #[test]
    fn log_axes_and_layout() {
        let s = panels(&[panel(), panel()]);
        for tick in [
            ">1e1<", ">1e2<", ">1e3<", ">1e4<", ">1e-7<", ">1e-5<", ">1e-3<",
        ] {
            assert!(s.contains(tick), "{tick}: {s}");
        }
        assert!(s.contains(r#"width="960" height="380""#));
        assert_eq!(s.matches(">a note</text>").count(), 2);
        // no drawable point: still a document
        let empty = panels(&[Panel::default()]);
        assert!(empty.starts_with("<svg") && empty.ends_with("</svg>\n"));
    }
}

//! One chart: a linear y axis, a linear or logarithmic (base 10) x axis, vertical markers, and
//! the legend at the right. The Fig. 4 panels and the gripper's accuracy charts.
//!
//! Ticks are at "nice" steps (1, 2 or 5 times a power of ten) on a linear axis and at 1, 2 and
//! 5 times each power of ten on a logarithmic one; the y range is padded by 5% so that no line
//! runs along the frame.

#[cfg(test)]
use super::Style;
use super::{drawable, escape, legend_sample, marker_svg, stroke, Series};
use std::fmt::Write;

/// A chart: title, axis labels, series, optional vertical markers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    /// Title (top).
    pub title: String,
    /// x axis label.
    pub xlabel: String,
    /// y axis label.
    pub ylabel: String,
    /// The series.
    pub series: Vec<Series>,
    /// Vertical markers `(x, label)`.
    pub markers: Vec<(f64, String)>,
    /// Logarithmic x axis (base 10; non-positive x skipped).
    pub log_x: bool,
    /// Text labels `(x, y, text)` in data coordinates, left of the point in the right half of
    /// the plot and right of it in the left half (labels at points that cannot be drawn are
    /// skipped).
    pub labels: Vec<(f64, f64, String)>,
}

fn nice_step(span: f64, target: f64) -> f64 {
    let raw = span / target;
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f < 1.5 {
        1.0
    } else if f < 3.0 {
        2.0
    } else if f < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn fmt_tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        format!("{v:.0e}")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
}

/// Width of one chart.
const W: f64 = 720.0;
/// Height of one chart.
const H: f64 = 440.0;
/// Stroke width of the series' lines (and of their legend samples).
const LINE_WIDTH: f64 = 1.5;

/// One SVG document with `charts` side by side, each `720 × 440` in its own group (the panels
/// of one figure, such as the two of Fig. 4E).
pub fn side_by_side(charts: &[Chart]) -> String {
    let (w, h) = (W * charts.len().max(1) as f64, H);
    let mut o = String::new();
    let _ = writeln!(
        o,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(o, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    for (i, c) in charts.iter().enumerate() {
        let _ = writeln!(
            o,
            r#"<g class="chart" transform="translate({},0)">"#,
            W * i as f64
        );
        c.draw(&mut o);
        o.push_str("</g>\n");
    }
    o.push_str("</svg>\n");
    o
}

/// Where a chart's plot sits and the ranges it shows: the map from data to SVG coordinates.
struct Frame {
    /// Left and top margins.
    l: f64,
    t: f64,
    /// The plot's width and height.
    pw: f64,
    ph: f64,
    /// The x range (of `log10 x` on a logarithmic axis) and the padded y range.
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    log_x: bool,
}

impl Frame {
    /// `x` on the axis's scale (`log10 x` on a logarithmic axis).
    #[inline]
    fn tx(&self, x: f64) -> f64 {
        if self.log_x {
            x.log10()
        } else {
            x
        }
    }

    /// The SVG x of data `x`.
    #[inline]
    fn sx(&self, x: f64) -> f64 {
        self.sxt(self.tx(x))
    }

    /// The SVG x of `xt`, on the axis's scale already.
    #[inline]
    fn sxt(&self, xt: f64) -> f64 {
        self.l + (xt - self.x0) / (self.x1 - self.x0) * self.pw
    }

    /// The SVG y of data `y`.
    #[inline]
    fn sy(&self, y: f64) -> f64 {
        self.t + (self.y1 - y) / (self.y1 - self.y0) * self.ph
    }
}

impl Chart {
    /// The SVG document.
    pub fn to_svg(&self) -> String {
        side_by_side(std::slice::from_ref(self))
    }

    /// The points of the series that can be drawn.
    fn drawable_points(&self) -> impl Iterator<Item = &(f64, f64)> {
        self.series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| drawable(*x, *y, self.log_x, false))
    }

    /// The chart's frame: the ranges of the drawable points (`0..1` when there are none, a
    /// span of 1 when they are all equal), the y range padded by 5%.
    fn frame(&self) -> Frame {
        let (w, h) = (W, H);
        let (l, r, t, b) = (80.0, 170.0, 40.0, 55.0);
        let tx = |x: f64| if self.log_x { x.log10() } else { x };
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in self.drawable_points() {
            x0 = x0.min(tx(x));
            x1 = x1.max(tx(x));
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if x0 > x1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if x1 - x0 < 1e-12 {
            x1 = x0 + 1.0;
        }
        if y1 - y0 < 1e-12 {
            y1 = y0 + 1.0;
        }
        let pad = (y1 - y0) * 0.05;
        let (y0, y1) = (y0 - pad, y1 + pad);
        let pw = w - l - r;
        let ph = h - t - b;
        Frame {
            l,
            t,
            pw,
            ph,
            x0,
            x1,
            y0,
            y1,
            log_x: self.log_x,
        }
    }

    /// The chart's elements, in coordinates `0..720 × 0..440`.
    fn draw(&self, o: &mut String) {
        let h = H;
        let f = self.frame();
        let (l, t, pw, ph) = (f.l, f.t, f.pw, f.ph);
        let _ = writeln!(
            o,
            r#"<text x="{}" y="22" text-anchor="middle" font-size="14">{}</text>"#,
            l + pw / 2.0,
            escape(&self.title)
        );
        let _ = writeln!(
            o,
            r##"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>"##
        );
        self.draw_ticks(o, &f);
        let _ = writeln!(
            o,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            l + pw / 2.0,
            h - 12.0,
            escape(&self.xlabel)
        );
        let _ = writeln!(
            o,
            r#"<text x="18" y="{0}" text-anchor="middle" transform="rotate(-90 18 {0})">{1}</text>"#,
            t + ph / 2.0,
            escape(&self.ylabel)
        );
        self.draw_annotations(o, &f);
        self.draw_series(o, &f);
        self.draw_legend(o, &f);
    }

    /// The y ticks, then the x ticks (at 1, 2 and 5 times each power of ten on a logarithmic
    /// axis), with their grid lines.
    fn draw_ticks(&self, o: &mut String, f: &Frame) {
        let (l, t, pw, ph) = (f.l, f.t, f.pw, f.ph);
        let (x0, x1, y0, y1) = (f.x0, f.x1, f.y0, f.y1);
        // y ticks
        let ys = nice_step(y1 - y0, 6.0);
        let mut v = (y0 / ys).ceil() * ys;
        while v <= y1 + 1e-12 {
            let y = f.sy(v);
            let _ = writeln!(
                o,
                r##"<line x1="{l}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="#ddd"/><text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"##,
                l + pw,
                l - 6.0,
                y + 4.0,
                fmt_tick(v)
            );
            v += ys;
        }
        // x ticks
        if self.log_x {
            // ticks at 1, 2 and 5 times each power of ten within the range
            let mut e = x0.floor();
            while e <= x1 + 1e-12 {
                for m in [1.0f64, 2.0, 5.0] {
                    let v = e + m.log10();
                    if v < x0 - 1e-12 || v > x1 + 1e-12 {
                        continue;
                    }
                    let x = f.sxt(v);
                    let _ = writeln!(
                        o,
                        r##"<line x1="{x:.2}" y1="{t}" x2="{x:.2}" y2="{:.2}" stroke="#ddd"/><text x="{x:.2}" y="{:.2}" text-anchor="middle">{}</text>"##,
                        t + ph,
                        t + ph + 16.0,
                        fmt_tick(m * 10f64.powf(e))
                    );
                }
                e += 1.0;
            }
        } else {
            let mut xs = nice_step(x1 - x0, 8.0);
            // whole steps when every x is a whole number (scales, sizes)
            if xs < 1.0 && self.drawable_points().all(|(x, _)| x.fract() == 0.0) {
                xs = 1.0;
            }
            let mut v = (x0 / xs).ceil() * xs;
            while v <= x1 + 1e-12 {
                let x = f.sxt(v);
                let _ = writeln!(
                    o,
                    r##"<line x1="{x:.2}" y1="{t}" x2="{x:.2}" y2="{:.2}" stroke="#ddd"/><text x="{x:.2}" y="{:.2}" text-anchor="middle">{}</text>"##,
                    t + ph,
                    t + ph + 16.0,
                    fmt_tick(v)
                );
                v += xs;
            }
        }
    }

    /// The vertical markers and the text labels.
    fn draw_annotations(&self, o: &mut String, f: &Frame) {
        let (l, t, pw, ph) = (f.l, f.t, f.pw, f.ph);
        for (mx, label) in &self.markers {
            if !mx.is_finite() {
                continue;
            }
            let x = f.sx(*mx);
            let _ = writeln!(
                o,
                r##"<line x1="{x:.2}" y1="{t}" x2="{x:.2}" y2="{:.2}" stroke="#888" stroke-dasharray="3,3"/><text x="{:.2}" y="{:.2}" font-size="10" fill="#555">{}</text>"##,
                t + ph,
                x + 3.0,
                t + 12.0,
                escape(label)
            );
        }
        for (x, y, text) in &self.labels {
            if !drawable(*x, *y, self.log_x, false) {
                continue;
            }
            let (px, py) = (f.sx(*x), f.sy(*y));
            let (anchor, dx) = if px > l + pw / 2.0 {
                ("end", -6.0)
            } else {
                ("start", 6.0)
            };
            let _ = writeln!(
                o,
                r##"<text class="label" x="{:.2}" y="{:.2}" text-anchor="{anchor}" font-size="11" fill="#333">{}</text>"##,
                px + dx,
                py,
                escape(text)
            );
        }
    }

    /// Each series as a group: its line (a path) and its point markers.
    fn draw_series(&self, o: &mut String, f: &Frame) {
        for (i, s) in self.series.iter().enumerate() {
            let good = s.drawable(self.log_x, false);
            let _ = writeln!(o, r#"<g class="series" data-series="{i}">"#);
            if s.style.has_line() {
                let mut d = String::new();
                for (k, (x, y)) in good.iter().enumerate() {
                    let _ = write!(
                        d,
                        "{}{:.2},{:.2}",
                        if k == 0 { "M" } else { " L" },
                        f.sx(*x),
                        f.sy(*y)
                    );
                }
                let _ = writeln!(
                    o,
                    r#"<path d="{d}" fill="none" {}/>"#,
                    stroke(s.style, &s.color, LINE_WIDTH)
                );
            }
            if let Some(m) = s.style.marker() {
                for (x, y) in &good {
                    let _ = writeln!(o, "{}", marker_svg(m, f.sx(*x), f.sy(*y), &s.color, 2));
                }
            }
            o.push_str("</g>\n");
        }
    }

    /// The legend at the right: a sample and the name of each series.
    fn draw_legend(&self, o: &mut String, f: &Frame) {
        let (l, t, pw) = (f.l, f.t, f.pw);
        o.push_str("<g class=\"legend\">\n");
        for (i, s) in self.series.iter().enumerate() {
            let ly = t + 10.0 + 18.0 * i as f64;
            let lx = l + pw + 12.0;
            let _ = writeln!(
                o,
                r#"<g class="legend-entry" data-series="{i}">{}<text x="{}" y="{}">{}</text></g>"#,
                legend_sample(s.style, &s.color, LINE_WIDTH, lx, ly, 24.0),
                lx + 30.0,
                ly + 4.0,
                escape(&s.name)
            );
        }
        o.push_str("</g>\n");
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::split_legend;
    use super::*;

    #[test]
    fn chart_is_well_formed_text() {
        let c = Chart {
            title: "t <1>".into(),
            xlabel: "x".into(),
            ylabel: "y".into(),
            series: vec![
                Series::new("a", "red", Style::Line, vec![(0.0, 1.0), (1.0, 2.0)]),
                Series::new(
                    "b",
                    "blue",
                    Style::Circles,
                    vec![(0.5, f64::NAN), (1.0, 0.0)],
                ),
            ],
            markers: vec![(0.5, "m".into())],
            log_x: false,
            labels: vec![],
        };
        let s = c.to_svg();
        assert!(s.starts_with("<svg") && s.ends_with("</svg>\n"));
        assert!(s.contains("t &lt;1&gt;"));
        assert!(!s.contains("NaN"));
        // empty chart does not panic
        let _ = Chart::default().to_svg();
    }

    /// Each series has its marks and one legend entry with its escaped name; markers are drawn
    /// dashed with their label.
    #[test]
    fn series_legend_and_markers() {
        let c = Chart {
            title: "T".into(),
            xlabel: "x".into(),
            ylabel: "y".into(),
            series: vec![
                Series::new(
                    "lines & co",
                    "red",
                    Style::Line,
                    vec![(0.0, 1.0), (2.0, 3.0)],
                ),
                Series::new(
                    "dashed",
                    "green",
                    Style::Dashed,
                    vec![(0.0, 2.0), (2.0, 1.0)],
                ),
                Series::new(
                    "squares",
                    "blue",
                    Style::Squares,
                    vec![(1.0, 1.0), (2.0, 2.0)],
                ),
                Series::new(
                    "dots",
                    "black",
                    Style::LinePoints,
                    vec![(1.0, 2.0), (2.0, 2.5)],
                ),
            ],
            markers: vec![(1.5, "cross <here>".into())],
            log_x: false,
            labels: vec![],
        };
        let s = c.to_svg();
        // the marks of the series, outside the legend (whose samples repeat each style once)
        let (plot, legend) = split_legend(&s);
        assert_eq!(plot.matches("<path ").count(), 3, "{s}");
        assert_eq!(plot.matches(r#"stroke-dasharray="6,4""#).count(), 1);
        assert_eq!(plot.matches(r#"width="8" height="8""#).count(), 2);
        assert_eq!(plot.matches(r#"r="3" fill="black""#).count(), 2);
        assert_eq!(legend.matches(r#"stroke-dasharray="6,4""#).count(), 1);
        assert_eq!(legend.matches(r#"width="8" height="8""#).count(), 1);
        assert_eq!(legend.matches(r#"r="3" fill="black""#).count(), 1);
        for name in ["lines &amp; co", "dashed", "squares", "dots"] {
            assert_eq!(s.matches(&format!(">{name}</text>")).count(), 1, "{name}");
        }
        assert!(s.contains(r#"stroke-dasharray="3,3""#) && s.contains(">cross &lt;here&gt;<"));
    }

    /// A logarithmic x axis has ticks at 1, 2 and 5 times the powers of ten and skips points
    /// at x <= 0.
    #[test]
    fn log_x_axis() {
        let c = Chart {
            series: vec![Series::new(
                "s",
                "red",
                Style::Circles,
                vec![(0.0, 1.0), (10.0, 1.0), (1000.0, 2.0)],
            )],
            log_x: true,
            ..Chart::default()
        };
        let s = c.to_svg();
        for tick in [">10<", ">20<", ">50<", ">100<", ">200<", ">500<", ">1000<"] {
            assert!(s.contains(tick), "{tick}: {s}");
        }
        let (plot, legend) = split_legend(&s);
        assert_eq!(plot.matches("<circle ").count(), 2);
        assert_eq!(legend.matches("<circle ").count(), 1);
    }
}

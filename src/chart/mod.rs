//! Charts as SVG text, written by hand (no plotting dependency): the one chart module of
//! catcheck, used by the Fig. 4 panels and the accuracy charts of the gripper and by the
//! benchmarks' charts.
//!
//! | file | what |
//! |---|---|
//! | this file | [`Series`], [`Style`] and [`Marker`], shared by both layouts; the stroke, markers and [`legend_sample`] of a style; escaping of text |
//! | `linear` | [`Chart`]: one chart, linear y axis, linear or logarithmic x axis, markers, labels; [`side_by_side`] charts in one document |
//! | `loglog` | [`Panel`] and [`panels`]: log-log panels side by side, with a note under each |
//!
//! Design decisions:
//! - The output is deterministic text (fixed number formatting and element order), so that a
//!   chart can be compared byte for byte across runs and builds.
//! - Points that cannot be drawn (non-finite coordinates, or non-positive ones on a logarithmic
//!   axis) are skipped, never drawn at a made-up place; a chart without any drawable point is
//!   still a well-formed SVG document.
//! - A legend entry is drawn by the same functions as its series (one for the stroke, one for
//!   the marker), so a dashed, thick or marked series has a dashed, thick or marked legend
//!   sample. Each series is one `<g class="series" data-series="i">` and each legend entry one
//!   `<g class="legend-entry" data-series="i">` (inside `<g class="legend">`), so that tests can
//!   compare the two.
//! - Every piece of text (titles, labels, legend, notes, markers) goes through one escaping
//!   function, so a name such as `a < b & c` cannot break the document.

pub(crate) mod linear;
pub(crate) mod loglog;

pub use linear::{side_by_side, Chart};
pub use loglog::{panels, Panel};

/// How a series is drawn: a line (solid or dashed) and/or a marker at each point. The legend
/// entry of a series is drawn in the same style ([`legend_sample`]): the same colour, stroke
/// width and dash pattern, and the marker in the middle of the sample line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A polyline.
    Line,
    /// A dashed polyline.
    Dashed,
    /// Circles at the points.
    Circles,
    /// Squares at the points.
    Squares,
    /// A polyline with a filled dot at each point.
    LinePoints,
    /// A polyline with an open circle at each point.
    LineCircles,
    /// A dashed polyline with an open square at each point.
    DashedSquares,
}

/// The mark drawn at each point of a series (and once in its legend sample).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled dot of radius 3.
    Dot,
    /// An open circle of radius 4.
    Circle,
    /// An open square of side 8.
    Square,
}

/// The dash pattern of dashed lines (`stroke-dasharray`).
pub(crate) const DASH: &str = "6,4";

impl Style {
    /// Whether the points are joined by a line.
    pub(crate) fn has_line(self) -> bool {
        matches!(
            self,
            Style::Line
                | Style::Dashed
                | Style::LinePoints
                | Style::LineCircles
                | Style::DashedSquares
        )
    }

    /// The dash pattern of the line, if it is dashed.
    pub fn dash(self) -> Option<&'static str> {
        matches!(self, Style::Dashed | Style::DashedSquares).then_some(DASH)
    }

    /// The marker drawn at each point, if any.
    pub fn marker(self) -> Option<Marker> {
        match self {
            Style::Line | Style::Dashed => None,
            Style::LinePoints => Some(Marker::Dot),
            Style::Circles | Style::LineCircles => Some(Marker::Circle),
            Style::Squares | Style::DashedSquares => Some(Marker::Square),
        }
    }
}

/// The stroke attributes of a line of `style` in `color`: colour, width, and the dash pattern
/// if dashed (series and legend samples use this one function, so that they cannot differ).
fn stroke(style: Style, color: &str, width: f64) -> String {
    let mut a = format!(r#"stroke="{color}" stroke-width="{width}""#);
    if let Some(d) = style.dash() {
        a.push_str(&format!(r#" stroke-dasharray="{d}""#));
    }
    a
}

/// The SVG element of `marker` centred at `(cx, cy)`, coordinates with `prec` decimals.
fn marker_svg(marker: Marker, cx: f64, cy: f64, color: &str, prec: usize) -> String {
    match marker {
        Marker::Dot => {
            format!(r#"<circle cx="{cx:.prec$}" cy="{cy:.prec$}" r="3" fill="{color}"/>"#)
        }
        Marker::Circle => format!(
            r#"<circle cx="{cx:.prec$}" cy="{cy:.prec$}" r="4" fill="none" stroke="{color}" stroke-width="1.5"/>"#
        ),
        Marker::Square => format!(
            r#"<rect x="{:.prec$}" y="{:.prec$}" width="8" height="8" fill="none" stroke="{color}" stroke-width="1.5"/>"#,
            cx - 4.0,
            cy - 4.0
        ),
    }
}

/// The legend sample of a series drawn in `style` and `color` with lines of `width`: a line
/// of length `len` from `(x, y)` in the series' stroke (colour, width, dash pattern), if the
/// series has a line, and the series' marker, if it has one, in the sample's middle.
pub fn legend_sample(style: Style, color: &str, width: f64, x: f64, y: f64, len: f64) -> String {
    let mut o = String::new();
    if style.has_line() {
        o.push_str(&format!(
            r#"<line x1="{x:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" {}/>"#,
            x + len,
            stroke(style, color, width)
        ));
    }
    if let Some(m) = style.marker() {
        o.push_str(&marker_svg(m, x + len / 2.0, y, color, 1));
    }
    o
}

/// One series of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// An SVG colour.
    pub color: String,
    /// How it is drawn.
    pub style: Style,
    /// The points `(x, y)`; points that cannot be drawn on the chart's axes are skipped.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series.
    pub fn new(name: &str, color: &str, style: Style, points: Vec<(f64, f64)>) -> Series {
        Series {
            name: name.to_string(),
            color: color.to_string(),
            style,
            points,
        }
    }

    /// The points that can be drawn: finite, and positive on a logarithmic axis.
    fn drawable(&self, log_x: bool, log_y: bool) -> Vec<(f64, f64)> {
        self.points
            .iter()
            .copied()
            .filter(|&(x, y)| drawable(x, y, log_x, log_y))
            .collect()
    }
}

/// Whether a point can be drawn: both coordinates finite, and positive on a logarithmic axis.
fn drawable(x: f64, y: f64, log_x: bool, log_y: bool) -> bool {
    x.is_finite() && y.is_finite() && (!log_x || x > 0.0) && (!log_y || y > 0.0)
}

/// `s` with the characters that are special in SVG text escaped.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// `svg` split into everything but its legend groups, and the legend groups.
    pub(crate) fn split_legend(svg: &str) -> (String, String) {
        let (mut plot, mut legend) = (String::new(), String::new());
        let mut rest = svg;
        while let Some(a) = rest.find("<g class=\"legend\">") {
            let b = a + rest[a..].find("\n</g>\n").expect("legend group closed") + 6;
            plot.push_str(&rest[..a]);
            legend.push_str(&rest[a..b]);
            rest = &rest[b..];
        }
        plot.push_str(rest);
        (plot, legend)
    }

    /// Every style's legend sample has the series' stroke (colour, width, dash pattern) when
    /// the series has a line, and its marker when it has one.
    #[test]
    fn legend_samples_follow_the_style() {
        let all = [
            Style::Line,
            Style::Dashed,
            Style::Circles,
            Style::Squares,
            Style::LinePoints,
            Style::LineCircles,
            Style::DashedSquares,
        ];
        for style in all {
            let s = legend_sample(style, "#123", 1.5, 10.0, 20.0, 24.0);
            assert_eq!(s.contains("<line "), style.has_line(), "{style:?}: {s}");
            if style.has_line() {
                assert!(s.contains(&stroke(style, "#123", 1.5)), "{style:?}: {s}");
            }
            assert_eq!(
                s.contains(r#"stroke-dasharray="6,4""#),
                matches!(style, Style::Dashed | Style::DashedSquares),
                "{style:?}: {s}"
            );
            match style.marker() {
                None => assert!(!s.contains("<circle") && !s.contains("<rect"), "{s}"),
                Some(m) => assert!(s.contains(&marker_svg(m, 22.0, 20.0, "#123", 1)), "{s}"),
            }
        }
        assert!(legend_sample(Style::Squares, "red", 2.0, 0.0, 0.0, 20.0)
            .contains(r#"<rect x="6.0" y="-4.0" width="8" height="8""#));
    }

    #[test]
    fn escaping_covers_the_special_characters() {
        assert_eq!(escape("a < b & c > d"), "a &lt; b &amp; c &gt; d");
        assert_eq!(escape("&lt;"), "&amp;lt;");
    }

    #[test]
    fn drawable_points_respect_the_axes() {
        let s = Series::new(
            "s",
            "red",
            Style::Line,
            vec![(1.0, 1.0), (0.0, 1.0), (1.0, -1.0), (f64::NAN, 1.0)],
        );
        assert_eq!(s.drawable(false, false).len(), 3);
        assert_eq!(s.drawable(true, false).len(), 2);
        assert_eq!(s.drawable(true, true), vec![(1.0, 1.0)]);
    }
}

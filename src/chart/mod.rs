//! Charts as SVG text, written by hand (no plotting dependency): the one chart module of
//! catcheck, used by the Fig. 4 panels and the accuracy charts of the gripper and by the
//! benchmarks' charts.
//!
//! | file | what |
//! |---|---|
//! | this file | [`Series`] and [`Style`], shared by both layouts; escaping of text |
//! | [`linear`] | [`Chart`]: one chart, linear y axis, linear or logarithmic x axis, markers |
//! | [`loglog`] | [`Panel`] and [`panels`]: log-log panels side by side, with a note under each |
//!
//! Design decisions:
//! - The output is deterministic text (fixed number formatting and element order), so that a
//!   chart can be compared byte for byte across runs and builds.
//! - Points that cannot be drawn (non-finite coordinates, or non-positive ones on a logarithmic
//!   axis) are skipped, never drawn at a made-up place; a chart without any drawable point is
//!   still a well-formed SVG document.
//! - Every piece of text (titles, labels, legend, notes, markers) goes through one escaping
//!   function, so a name such as `a < b & c` cannot break the document.

pub mod linear;
pub mod loglog;

pub use linear::Chart;
pub use loglog::{panels, Panel};

/// How a series is drawn.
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
mod tests {
    use super::*;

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

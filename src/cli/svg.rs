//! A small hand-written SVG chart: panels of log-log line plots (no plotting dependency).

use std::fmt::Write;

/// One line of a panel.
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Stroke colour.
    pub color: &'static str,
    /// `(x, y)` points, both positive (others are dropped).
    pub points: Vec<(f64, f64)>,
}

/// One log-log panel.
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// Label of the x axis.
    pub x_label: String,
    /// Label of the y axis.
    pub y_label: String,
    /// The lines.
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

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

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
    let pts = || p.series.iter().flat_map(|s| s.points.iter().copied());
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
        esc(&p.title)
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
        esc(&p.x_label)
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {:.1} {:.1})">{}</text>"#,
        ox + 16.0,
        MT + ph / 2.0,
        ox + 16.0,
        MT + ph / 2.0,
        esc(&p.y_label)
    );
    for (i, s) in p.series.iter().enumerate() {
        let good: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite() && *x > 0.0 && *y > 0.0)
            .collect();
        let path: Vec<String> = good
            .iter()
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        if path.len() > 1 {
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
                path.join(" "),
                s.color
            );
        }
        for &(x, y) in &good {
            let _ = writeln!(
                out,
                r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{}"/>"#,
                px(x),
                py(y),
                s.color
            );
        }
        let lx = ox + ML + 8.0 + (i % 3) as f64 * 130.0;
        let ly = MT + ph + 52.0 + (i / 3) as f64 * 16.0;
        let _ = writeln!(
            out,
            r#"<rect x="{lx:.1}" y="{:.1}" width="12" height="4" fill="{}"/><text x="{:.1}" y="{:.1}" font-size="11">{}</text>"#,
            ly - 4.0,
            s.color,
            lx + 16.0,
            ly,
            esc(&s.name)
        );
    }
    let _ = writeln!(
        out,
        r##"<text x="{:.1}" y="{:.1}" font-size="10" fill="#555">{}</text>"##,
        ox + ML,
        H - 4.0,
        esc(&p.note)
    );
}

/// The SVG document with `panels` side by side.
pub fn chart(panels: &[Panel]) -> String {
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

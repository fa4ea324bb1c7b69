//! The charts' legends show each series in its own style, and Fig. 4E tells states from
//! transitions at the paper's scales. The SVG documents are parsed into
//! elements and attributes: every legend entry `i` is compared with the marks of series `i`.

use catcheck::chart::{panels, side_by_side, Chart, Panel, Series, Style};
use std::collections::BTreeMap;

/// One SVG element: its tag and attributes.
#[derive(Debug, Clone, PartialEq)]
struct El {
    tag: String,
    attrs: BTreeMap<String, String>,
}

impl El {
    fn get(&self, k: &str) -> Option<&str> {
        self.attrs.get(k).map(String::as_str)
    }
}

/// The start tags of `svg` (attributes `name="value"`), in document order.
fn elements(svg: &str) -> Vec<El> {
    let mut out = Vec::new();
    for part in svg.split('<').skip(1) {
        if part.starts_with('/') || part.starts_with('!') {
            continue;
        }
        let end = part.find('>').expect("tag closed");
        let inner = part[..end].trim_end_matches('/');
        let (tag, mut rest) = inner.split_once(' ').unwrap_or((inner, ""));
        let mut attrs = BTreeMap::new();
        while let Some(eq) = rest.find("=\"") {
            let name = rest[..eq].trim().to_string();
            let v = &rest[eq + 2..];
            let close = v.find('"').expect("attribute closed");
            attrs.insert(name, v[..close].to_string());
            rest = &v[close + 1..];
        }
        out.push(El {
            tag: tag.to_string(),
            attrs,
        });
    }
    out
}

/// The contents of every `<g class="CLASS" data-series="i">...</g>` (groups without nested
/// groups), as `(i, elements)`, in document order.
fn groups(svg: &str, class: &str) -> Vec<(usize, Vec<El>)> {
    let open = format!(r#"<g class="{class}" data-series=""#);
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(a) = rest.find(&open) {
        let from = &rest[a + open.len()..];
        let q = from.find('"').expect("index closed");
        let i: usize = from[..q].parse().expect("index");
        let body_at = from.find('>').expect("start tag closed") + 1;
        let close = from[body_at..].find("</g>").expect("group closed");
        out.push((i, elements(&from[body_at..body_at + close])));
        rest = &from[body_at + close..];
    }
    out
}

/// The stroke of a line element: colour, width, dash pattern.
fn stroke(e: &El) -> (Option<&str>, Option<&str>, Option<&str>) {
    (
        e.get("stroke"),
        e.get("stroke-width"),
        e.get("stroke-dasharray"),
    )
}

/// A marker element's shape: tag and size and colours (not its place).
fn shape(e: &El) -> Vec<Option<&str>> {
    ["r", "width", "height", "fill", "stroke", "stroke-width"]
        .iter()
        .map(|k| e.get(k))
        .chain([Some(e.tag.as_str())])
        .collect()
}

fn is_line(e: &El) -> bool {
    matches!(e.tag.as_str(), "path" | "polyline" | "line")
}

/// Checks that every legend entry of `svg` is drawn like its series: a line with the same
/// colour, width and dash pattern if the series has one, and its marker (same shape, size and
/// colours) if it has markers. Returns the number of entries checked.
fn legend_matches_series(svg: &str) -> usize {
    let series = groups(svg, "series");
    let legend = groups(svg, "legend-entry");
    assert_eq!(series.len(), legend.len(), "{svg}");
    for ((i, s), (j, l)) in series.iter().zip(&legend) {
        assert_eq!(i, j);
        let s_line = s.iter().find(|e| is_line(e));
        let l_line = l.iter().find(|e| is_line(e));
        match (s_line, l_line) {
            (Some(a), Some(b)) => assert_eq!(stroke(a), stroke(b), "series {i}"),
            (None, None) => {}
            // a line series without two drawable points has no line; its legend still has
            (None, Some(_)) if s.is_empty() => {}
            other => panic!("series {i}: line {other:?}"),
        }
        let s_mark = s.iter().find(|e| !is_line(e));
        let l_mark = l.iter().find(|e| !is_line(e) && e.tag != "text");
        match (s_mark, l_mark) {
            (Some(a), Some(b)) => assert_eq!(shape(a), shape(b), "series {i}"),
            (None, None) => {}
            (None, Some(_)) if s.is_empty() => {}
            other => panic!("series {i}: marker {other:?}"),
        }
    }
    legend.len()
}

fn all_styles() -> Vec<Series> {
    let pts = |k: f64| vec![(1.0, 1.0 + k), (10.0, 2.0 + k), (100.0, 4.0 + k)];
    vec![
        Series::new("line", "red", Style::Line, pts(0.0)),
        Series::new("dashed", "green", Style::Dashed, pts(1.0)),
        Series::new("circles", "blue", Style::Circles, pts(2.0)),
        Series::new("squares", "black", Style::Squares, pts(3.0)),
        Series::new("line points", "#f80", Style::LinePoints, pts(4.0)),
        Series::new("line circles", "#0aa", Style::LineCircles, pts(5.0)),
        Series::new("dashed squares", "#a0a", Style::DashedSquares, pts(6.0)),
    ]
}

/// Both layouts draw every style's legend entry in that style; a dashed series' sample carries
/// its dash pattern and a marker series' sample its marker.
#[test]
fn every_style_has_a_matching_legend_in_both_layouts() {
    let chart = Chart {
        series: all_styles(),
        log_x: true,
        ..Chart::default()
    };
    let svg = chart.to_svg();
    assert_eq!(legend_matches_series(&svg), 7);
    let legend = groups(&svg, "legend-entry");
    let dashed = &legend[1].1;
    assert!(dashed
        .iter()
        .any(|e| e.tag == "line" && e.get("stroke-dasharray") == Some("6,4")));
    let squares = &legend[3].1;
    assert!(squares.iter().any(|e| e.tag == "rect"), "{squares:?}");
    assert!(!squares.iter().any(|e| e.tag == "line"), "{squares:?}");
    let panel = Panel {
        series: all_styles(),
        ..Panel::default()
    };
    let svg = panels(&[panel.clone(), panel]);
    assert_eq!(legend_matches_series(&svg), 14);
}

/// Runs a short `fig4` into a directory of its own (`name`: one per test, as tests run in
/// parallel).
fn fig4_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "catcheck-chart-legend-{name}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let cfg = catcheck::gripper::fig4::Fig4Config {
        unit: catcheck::gripper::DEFAULT_UNIT,
        cycles: 250,
        runs: 2,
        seed: 1,
        threads: 2,
    };
    catcheck::gripper::fig4::write_fig4(&dir, &cfg, None).expect("fig4");
    dir
}

/// Every panel of Fig. 4 has legends that match its series; the dashed curves of 4C (the
/// target) and 4G (run 0) have dashed legend samples, and 4E's have markers.
#[test]
fn fig4_legends_match_their_series() {
    let dir = fig4_dir("legends");
    let read = |p: &str| std::fs::read_to_string(dir.join(format!("fig4{p}.svg"))).expect(p);
    for p in ["a", "b", "c", "d", "d_b", "e", "f", "g"] {
        assert!(legend_matches_series(&read(p)) >= 1, "fig4{p}");
    }
    let dashed = |svg: &str| -> Vec<usize> {
        groups(svg, "legend-entry")
            .into_iter()
            .filter(|(_, l)| l.iter().any(|e| e.get("stroke-dasharray").is_some()))
            .map(|(i, _)| i)
            .collect()
    };
    assert_eq!(dashed(&read("c")), vec![0], "TARGET B is dashed");
    assert_eq!(
        dashed(&read("g")),
        vec![2, 3],
        "run 0 of A and B are dashed"
    );
    let e = read("e");
    let legend = groups(&e, "legend-entry");
    assert!(legend[0].1.iter().any(|e| e.tag == "circle"));
    assert!(legend[1].1.iter().any(|e| e.tag == "rect"));
    std::fs::remove_dir_all(&dir).ok();
}

/// Fig. 4E: the states and transitions differ in colour, dash pattern and marker; the chart
/// shows the paper's scales (S = 2..7, with the values at S = 3 and S = 7 it quotes) on an axis
/// that no longer reaches the 615 decades of S = 0, and a second panel shows their ratio.
#[test]
fn fig4e_tells_states_from_transitions_at_the_papers_scales() {
    let dir = fig4_dir("4e");
    let svg = std::fs::read_to_string(dir.join("fig4e.svg")).expect("fig4e");
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(svg.matches(r#"<g class="chart""#).count(), 2, "two panels");
    let series = groups(&svg, "series");
    let (states, transitions) = (&series[0].1, &series[1].1);
    fn line(s: &[El]) -> (Option<&str>, Option<&str>, Option<&str>) {
        stroke(s.iter().find(|e| is_line(e)).expect("line"))
    }
    let (ls, lt) = (line(states), line(transitions));
    assert_ne!(ls.0, lt.0, "colours");
    assert_ne!(ls.2, lt.2, "dash patterns");
    let mark = |s: &[El]| s.iter().find(|e| !is_line(e)).expect("marker").tag.clone();
    assert_ne!(mark(states), mark(transitions), "marker shapes");
    // one point per scale 2..=7
    assert_eq!(states.iter().filter(|e| e.tag == "circle").count(), 6);
    assert_eq!(transitions.iter().filter(|e| e.tag == "rect").count(), 6);
    // the first panel: x ticks at the whole scales 2..7, y ticks up to 160 (S = 2: 10^154.8)
    let charts: Vec<&str> = svg.split(r#"<g class="chart""#).skip(1).collect();
    let (first, second) = (charts[0], charts[1]);
    for tick in 2..=7 {
        assert!(first.contains(&format!(">{tick}</text>")), "tick {tick}");
    }
    assert!(!first.contains(">2.5</text>") && !first.contains(">600</text>"));
    assert!(first.contains(">160</text>"), "{first}");
    assert!(first.contains("S = 3: 10^75.46 states, 10^77.57 transitions"));
    assert!(first.contains("S = 7: 10^3.81 states, 10^4.68 transitions"));
    // the second panel: log10(transitions / states), 2.41 at S = 2 down to 0.87 at S = 7
    assert!(second.contains(">transitions / states</text>") && second.contains(">2.4</text>"));
}

/// Several charts side by side: each in its own group, the document as wide as all of them.
#[test]
fn side_by_side_places_each_chart() {
    let c = Chart {
        series: all_styles(),
        ..Chart::default()
    };
    let svg = side_by_side(&[c.clone(), c.clone(), c]);
    assert!(svg.contains(r#"width="2160" height="440""#), "{svg}");
    for x in [0, 720, 1440] {
        assert!(svg.contains(&format!(r#"transform="translate({x},0)""#)));
    }
    assert_eq!(legend_matches_series(&svg), 21);
}

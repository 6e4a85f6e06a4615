//! Line, dashed-line and marker plots of [`Series`] on one pair of axes, linear or
//! logarithmic, with a title, axis labels and a legend.

use std::path::Path;

use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::prelude::*;

use super::axes::{axis_range, LogAxis};
use super::{Area, DrawResult, PlotSpec, Series, Style, SIZE};
use crate::{Error, Result};

/// Tableau-10 colours, repeated when there are more series.
const PALETTE: [RGBColor; 10] = [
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

/// Writes the plot of `series` to `path` as SVG.
///
/// Axis ranges cover every drawable point with a small margin (a unit range when there are
/// none). Errors: the file cannot be written.
pub fn write_svg(path: &Path, spec: &PlotSpec, series: &[Series]) -> Result<()> {
    let svg = to_svg(spec, series).map_err(|m| Error::io(path, std::io::Error::other(m)))?;
    std::fs::write(path, svg).map_err(|e| Error::io(path, e))
}

/// The SVG text of the plot of `series` (see [`write_svg`]). Errors are plotters' drawing
/// errors, as text.
pub fn to_svg(spec: &PlotSpec, series: &[Series]) -> std::result::Result<String, String> {
    let drawable = |&(x, y): &(f64, f64)| {
        x.is_finite() && y.is_finite() && (!spec.log_x || x > 0.0) && (!spec.log_y || y > 0.0)
    };
    let pts = || {
        series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| drawable(p))
    };
    let xr = axis_range(pts().map(|p| p.0), spec.log_x);
    let yr = axis_range(pts().map(|p| p.1), spec.log_y);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        let r = match (spec.log_x, spec.log_y) {
            (false, false) => draw(&root, spec, series, &drawable, xr, yr),
            (true, false) => draw(&root, spec, series, &drawable, LogAxis(xr), yr),
            (false, true) => draw(&root, spec, series, &drawable, xr, LogAxis(yr)),
            (true, true) => draw(&root, spec, series, &drawable, LogAxis(xr), LogAxis(yr)),
        };
        r.map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(buf)
}

/// Splits a series into runs of drawable points (a run breaks where a point is left out).
fn runs(points: &[(f64, f64)], drawable: &dyn Fn(&(f64, f64)) -> bool) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in points {
        if drawable(p) {
            if let Some(last) = out.last_mut() {
                last.push(*p);
            }
        } else if out.last().is_some_and(|r| !r.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

/// Draws the axes, every series (in order, colours from [`PALETTE`]) and, when there are
/// series, the legend on `root`.
fn draw<X, Y>(
    root: &Area<'_>,
    spec: &PlotSpec,
    series: &[Series],
    drawable: &dyn Fn(&(f64, f64)) -> bool,
    x: X,
    y: Y,
) -> DrawResult
where
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption(&spec.title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(spec.x_label.as_str())
        .y_desc(spec.y_label.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()?;
    for (k, s) in series.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let line = color.stroke_width(2);
        let pieces = runs(&s.points, drawable);
        // A series with no drawable point still gets its legend entry.
        let first = pieces.first().cloned().unwrap_or_default();
        let rest = pieces.iter().skip(1);
        match s.style {
            Style::Line => {
                chart
                    .draw_series(LineSeries::new(first, line))?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line));
                for r in rest {
                    chart.draw_series(LineSeries::new(r.clone(), line))?;
                }
            }
            Style::Dashed => {
                chart
                    .draw_series(DashedLineSeries::new(first, 7, 5, line))?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(0, 0), (7, 0)], line)
                            + PathElement::new(vec![(12, 0), (19, 0)], line)
                    });
                for r in rest {
                    chart.draw_series(DashedLineSeries::new(r.clone(), 7, 5, line))?;
                }
            }
            Style::Markers => {
                let fill = color.filled();
                let all: Vec<(f64, f64)> = pieces.into_iter().flatten().collect();
                chart
                    .draw_series(all.into_iter().map(|p| Circle::new(p, 3, fill)))?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, fill));
            }
        }
    }
    if !series.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 13))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Series elements: polylines drawn 2 px wide (axes and ticks are 1 px), circles.
    fn count(svg: &str, tag: &str) -> usize {
        svg.lines()
            .filter(|l| l.starts_with(&format!("<{tag} ")))
            .filter(|l| tag != "polyline" || l.contains("stroke-width=\"2\""))
            .count()
    }

    #[test]
    fn svg_has_title_labels_legend_and_one_element_per_line_or_marker() {
        let dir = std::env::temp_dir().join(format!("sphysics_plot_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.svg");
        let spec = PlotSpec {
            title: "Gauge p & w".into(),
            x_label: "time (s)".into(),
            y_label: "pressure (Pa)".into(),
            log_x: false,
            log_y: false,
        };
        let line: Vec<(f64, f64)> = (0..20)
            .map(|i| (i as f64 * 0.1, (i as f64).sin()))
            .collect();
        let series = [
            Series::new("gauge_A", line.clone(), Style::Line),
            Series::new(
                "gauge_B",
                line.iter().map(|&(x, y)| (x, 2.0 * y)).collect(),
                Style::Line,
            ),
            Series::new("measured", line[..7].to_vec(), Style::Markers),
        ];
        write_svg(&path, &spec, &series).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..100.min(svg.len())]);
        for text in [
            "Gauge p &amp; w",
            "time (s)",
            "pressure (Pa)",
            "gauge_A",
            "gauge_B",
            "measured",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        // Two lines plus their legend entries; seven markers plus one in the legend.
        assert_eq!(count(&svg, "polyline"), 2 + 2);
        assert_eq!(count(&svg, "circle"), 7 + 1);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn log_axes_drop_non_positive_points_and_break_the_line() {
        let spec = PlotSpec {
            title: "Pareto".into(),
            x_label: "CPU (s)".into(),
            y_label: "error".into(),
            log_x: true,
            log_y: true,
        };
        let pts = vec![
            (1.0, 1e-2),
            (10.0, 1e-3),
            (0.0, 5e-4),
            (100.0, 1e-4),
            (1e3, f64::NAN),
        ];
        let svg = to_svg(
            &spec,
            &[
                Series::new("runs", pts.clone(), Style::Markers),
                Series::new("front", pts, Style::Line),
                Series::new("model", vec![(1.0, 1e-2), (1e3, 1e-5)], Style::Dashed),
            ],
        )
        .unwrap();
        assert_eq!(count(&svg, "circle"), 3 + 1);
        // "front" (orange) breaks at the dropped point: a run of two points, a run of one
        // (a degenerate line, or nothing) and the legend entry. "model" (green) is dashed:
        // many short polylines, two in the legend.
        let colored = |c: &str| {
            svg.lines()
                .filter(|l| l.starts_with("<polyline ") && l.contains(&format!("stroke=\"{c}\"")))
                .count()
        };
        let front = colored("#FF7F0E");
        assert!(front == 2 || front == 3, "front: {front} polylines");
        assert!(
            colored("#2CA02C") > 10,
            "model: {} polylines",
            colored("#2CA02C")
        );
        for text in ["Pareto", "CPU (s)", "error", "runs", "front", "model"] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        // Degenerate input draws without panicking.
        let one = to_svg(&spec, &[Series::new("x", vec![(5.0, 5.0)], Style::Line)]).unwrap();
        assert!(one.contains("</svg>"));
        let flat = PlotSpec::default();
        assert!(to_svg(
            &flat,
            &[Series::new(
                "c",
                vec![(0.0, 0.0), (0.0, 0.0)],
                Style::Dashed
            )]
        )
        .unwrap()
        .contains("</svg>"));
    }
}

//! Heat maps: a scalar field on a [`Grid`] of cells, with a colour bar and optional vectors.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor;

use super::axes::number;
use super::colour::{colour_range, colour_scale, colour_ticks};
use super::{Area, DrawResult, PlotSpec, SIZE};
use crate::{Error, Result};

/// A scalar field on a regular grid of cells, for [`write_heatmap_svg`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Grid {
    /// Cell edges along the horizontal axis (nx + 1 increasing values).
    pub x_edges: Vec<f64>,
    /// Cell edges along the vertical axis (ny + 1 increasing values).
    pub y_edges: Vec<f64>,
    /// Values, row-major by vertical index: value of cell (i, j) at `values[j * nx + i]`;
    /// NaN = empty cell (drawn blank).
    pub values: Vec<f64>,
}

/// Writes a heat map of `grid` to `path` as SVG.
///
/// Cells are coloured with [`colour_scale`]: on a diverging blue–white–red scale symmetric
/// about 0 when the finite values have both signs, else on a sequential (viridis-like) scale
/// from their minimum to their maximum (a unit range when there are none, a widened one when
/// they are all equal). Empty (NaN) cells are not drawn, so the white background shows; an
/// infinite value gets the end colour of its sign. A colour bar with at least 3 labelled
/// ticks is drawn on the right; the title and axis labels come from `spec` (its log axes are
/// ignored). `arrows` are (x, y, dx, dy) vectors in axis units (the caller scales them),
/// drawn as thin black segments from (x, y) to (x + dx, y + dy) with a small head; vectors
/// that are not finite, start outside the grid or are shorter than a pixel are left out.
///
/// What the file holds: exactly one `<rect>` for the background followed by one `<rect>` per
/// non-empty cell (nothing else is a `<rect>`), the colour bar as 64 `<polygon>` strips in a
/// dark grey (`#404040`) `<polyline>` frame with black two-point tick `<polyline>`s, and
/// each vector as one 1 px black (`#000000`) `<polyline>` of five points (tail, tip, one
/// barb, tip, the other barb) — the only five-point black polylines in the file.
///
/// Errors: the grid is invalid (see [`heatmap_svg`]) or the file cannot be written.
pub fn write_heatmap_svg(
    path: &Path,
    spec: &PlotSpec,
    grid: &Grid,
    arrows: &[(f64, f64, f64, f64)],
) -> Result<()> {
    let svg =
        heatmap_svg(spec, grid, arrows).map_err(|m| Error::io(path, std::io::Error::other(m)))?;
    std::fs::write(path, svg).map_err(|e| Error::io(path, e))
}

/// The SVG text of the heat map of `grid` (see [`write_heatmap_svg`]).
///
/// Errors, as text: fewer than two edges along an axis, edges that are not finite and
/// strictly increasing (or span more than `f64` can hold), `values.len()` other than
/// nx × ny, or a plotters drawing error.
pub fn heatmap_svg(
    spec: &PlotSpec,
    grid: &Grid,
    arrows: &[(f64, f64, f64, f64)],
) -> std::result::Result<String, String> {
    let (nx, ny) = (
        check_edges(&grid.x_edges, "x")?,
        check_edges(&grid.y_edges, "y")?,
    );
    let cells = nx
        .checked_mul(ny)
        .ok_or_else(|| format!("heat map grid of {nx} × {ny} cells is too large"))?;
    if grid.values.len() != cells {
        return Err(format!(
            "heat map grid has {} values, expected {nx} × {ny} = {cells} ({} x edges, {} y edges)",
            grid.values.len(),
            grid.x_edges.len(),
            grid.y_edges.len()
        ));
    }
    let (lo, hi, diverging) = colour_range(&grid.values);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        draw_heatmap(&root, spec, grid, (nx, ny), (lo, hi, diverging), arrows)
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(buf)
}

/// The number of cells along an axis with `edges`, or why they cannot be used.
fn check_edges(edges: &[f64], axis: &str) -> std::result::Result<usize, String> {
    if edges.len() < 2 {
        return Err(format!(
            "heat map grid needs at least 2 {axis} edges, got {}",
            edges.len()
        ));
    }
    if let Some(k) = edges.iter().position(|v| !v.is_finite()) {
        return Err(format!(
            "heat map {axis} edge {k} is not finite ({})",
            edges[k]
        ));
    }
    if let Some(k) = edges.windows(2).position(|w| w[1] <= w[0]) {
        return Err(format!(
            "heat map {axis} edges are not strictly increasing at index {} ({} then {})",
            k + 1,
            edges[k],
            edges[k + 1]
        ));
    }
    let span = edges[edges.len() - 1] - edges[0];
    if !span.is_finite() {
        return Err(format!("heat map {axis} edges span more than f64 can hold"));
    }
    Ok(edges.len() - 1)
}

/// Draws the cells, the axes, the vectors and the colour bar of a checked grid on `root`.
fn draw_heatmap(
    root: &Area<'_>,
    spec: &PlotSpec,
    grid: &Grid,
    (nx, ny): (usize, usize),
    (lo, hi, diverging): (f64, f64, bool),
    arrows: &[(f64, f64, f64, f64)],
) -> DrawResult {
    root.fill(&WHITE)?;
    let (main, _) = root.split_horizontally(SIZE.0 - 130);
    let (xe, ye) = (&grid.x_edges, &grid.y_edges);
    let mut chart = ChartBuilder::on(&main)
        .caption(&spec.title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(xe[0]..xe[nx], ye[0]..ye[ny])?;
    let cells = (0..ny).flat_map(|j| (0..nx).map(move |i| (i, j)));
    chart.draw_series(cells.filter_map(|(i, j)| {
        let v = grid.values[j * nx + i];
        if v.is_nan() {
            return None;
        }
        let (r, g, b) = colour_scale(v, lo, hi, diverging);
        Some(Rectangle::new(
            [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
            RGBColor(r, g, b).filled(),
        ))
    }))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(spec.x_label.as_str())
        .y_desc(spec.y_label.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .draw()?;

    // Vectors: shaft and head in pixels, relative to the tail (scaled here rather than by
    // mapping the tip, which may lie far outside the axes).
    let (xr, yr) = (xe[0]..=xe[nx], ye[0]..=ye[ny]);
    let (px_range, py_range) = chart.plotting_area().get_pixel_range();
    let (w_px, h_px) = (
        f64::from(px_range.end - px_range.start),
        f64::from(py_range.end - py_range.start),
    );
    let (x_span, y_span) = (xe[nx] - xe[0], ye[ny] - ye[0]);
    let arrow_style = BLACK.stroke_width(1);
    for &(x, y, dx, dy) in arrows {
        if ![x, y, dx, dy].iter().all(|v| v.is_finite()) || !xr.contains(&x) || !yr.contains(&y) {
            continue;
        }
        let (px, py) = (
            (dx / x_span * w_px).clamp(-2e4, 2e4),
            (-dy / y_span * h_px).clamp(-2e4, 2e4),
        );
        let len = px.hypot(py);
        if len < 1.0 {
            continue;
        }
        let head = (0.35 * len).min(6.0);
        let (ux, uy) = (px / len, py / len);
        let (c, s) = (0.45f64.cos(), 0.45f64.sin());
        let barb = |sign: f64| {
            let (bx, by) = (-ux * c + sign * uy * s, -uy * c - sign * ux * s);
            (
                (px + head * bx).round() as i32,
                (py + head * by).round() as i32,
            )
        };
        let tip = (px.round() as i32, py.round() as i32);
        chart.plotting_area().draw(
            &(EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), tip, barb(1.0), tip, barb(-1.0)], arrow_style)),
        )?;
    }

    // Colour bar, in pixels, beside the plotting area.
    let (top, bottom) = (py_range.start, py_range.end.max(py_range.start + 1));
    let left = px_range.end + 34;
    let right = left + 20;
    let frac_y = |v: f64| -> i32 {
        let f = ((v / 2.0 - lo / 2.0) / (hi / 2.0 - lo / 2.0)).clamp(0.0, 1.0);
        let f = if f.is_nan() { 0.5 } else { f };
        (f64::from(bottom) - f * f64::from(bottom - top)).round() as i32
    };
    const STRIPS: i32 = 64;
    for k in 0..STRIPS {
        let (f0, f1) = (
            f64::from(k) / f64::from(STRIPS),
            f64::from(k + 1) / f64::from(STRIPS),
        );
        let fm = 0.5 * (f0 + f1);
        let (r, g, b) = colour_scale(lo * (1.0 - fm) + hi * fm, lo, hi, diverging);
        let y0 = (f64::from(bottom) - f0 * f64::from(bottom - top)).round() as i32;
        let y1 = (f64::from(bottom) - f1 * f64::from(bottom - top)).round() as i32;
        root.draw(&Polygon::new(
            vec![(left, y0), (right, y0), (right, y1), (left, y1)],
            RGBColor(r, g, b).filled(),
        ))?;
    }
    root.draw(&PathElement::new(
        vec![
            (left, top),
            (right, top),
            (right, bottom),
            (left, bottom),
            (left, top),
        ],
        RGBColor(64, 64, 64).stroke_width(1),
    ))?;
    let label = ("sans-serif", 13)
        .into_font()
        .color(&BLACK)
        .pos(text_anchor::Pos::new(
            text_anchor::HPos::Left,
            text_anchor::VPos::Center,
        ));
    for v in colour_ticks(lo, hi) {
        let y = frac_y(v);
        root.draw(&PathElement::new(
            vec![(right, y), (right + 5, y)],
            BLACK.stroke_width(1),
        ))?;
        root.draw(&Text::new(number(v), (right + 8, y), label.clone()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cell grid of 3 × 2 cells with edges at 0, 1, 3, 6 (x) and -1, 0, 2 (y).
    fn grid_3x2(values: Vec<f64>) -> Grid {
        Grid {
            x_edges: vec![0.0, 1.0, 3.0, 6.0],
            y_edges: vec![-1.0, 0.0, 2.0],
            values,
        }
    }

    /// The value of attribute `name` in one SVG element line.
    fn attr<'a>(line: &'a str, name: &str) -> &'a str {
        let key = format!(" {name}=\"");
        let start = line.find(&key).map(|k| k + key.len()).unwrap_or(line.len());
        let rest = &line[start..];
        &rest[..rest.find('"').unwrap_or(rest.len())]
    }

    fn rects(svg: &str) -> Vec<&str> {
        svg.lines().filter(|l| l.starts_with("<rect ")).collect()
    }

    #[test]
    fn heatmap_has_one_rect_per_cell_with_the_expected_fill_and_place() {
        let spec = PlotSpec {
            title: "Cross-section u".into(),
            x_label: "y (m)".into(),
            y_label: "z (m)".into(),
            ..PlotSpec::default()
        };
        // Diverging, symmetric over ±2.
        let svg = heatmap_svg(&spec, &grid_3x2(vec![-2.0, -1.0, 0.0, 0.5, 1.0, 2.0]), &[]).unwrap();
        let r = rects(&svg);
        // The background, then the six cells (row j = 0 first).
        assert_eq!(r.len(), 1 + 6, "{r:#?}");
        assert_eq!(attr(r[0], "width"), SIZE.0.to_string());
        let fills: Vec<&str> = r[1..].iter().map(|l| attr(l, "fill")).collect();
        assert_eq!(
            fills,
            ["#2166AC", "#92C5DE", "#FFFFFF", "#FAD2C1", "#F4A582", "#B2182B"]
        );
        // Cells tile the plot: left to right along x (widths 1 : 2 : 3), bottom row below.
        let num = |l: &str, a: &str| attr(l, a).parse::<i32>().unwrap();
        let (x, y, w, h) = (
            |k: usize| num(r[1 + k], "x"),
            |k: usize| num(r[1 + k], "y"),
            |k: usize| num(r[1 + k], "width"),
            |k: usize| num(r[1 + k], "height"),
        );
        for k in [0, 1, 3, 4] {
            assert_eq!(x(k) + w(k), x(k + 1), "cell {k}");
        }
        assert!((w(2) - 3 * w(0)).abs() <= 2 && (w(1) - 2 * w(0)).abs() <= 2);
        assert_eq!(y(3) + h(3), y(0), "row 1 sits on row 0");
        assert!((h(3) - 2 * h(0)).abs() <= 2);
        // The colour bar: 64 strips as polygons, white in the middle, ≥ 3 labelled ticks.
        assert_eq!(svg.matches("<polygon ").count(), 64);
        for text in [
            "Cross-section u",
            "y (m)",
            "z (m)",
            "-2",
            "-1",
            "0",
            "1",
            "2",
        ] {
            assert!(svg.lines().any(|l| l == text), "missing {text:?}");
        }

        // Sequential, with an empty cell left out.
        let svg = heatmap_svg(
            &spec,
            &grid_3x2(vec![1.0, 2.0, 3.0, f64::NAN, 3.0, 1.0]),
            &[],
        )
        .unwrap();
        let fills: Vec<&str> = rects(&svg)[1..].iter().map(|l| attr(l, "fill")).collect();
        assert_eq!(
            fills,
            ["#440154", "#21918C", "#FDE725", "#FDE725", "#440154"]
        );

        // All empty: just the background, a unit colour range, still ≥ 3 ticks.
        let svg = heatmap_svg(&spec, &grid_3x2(vec![f64::NAN; 6]), &[]).unwrap();
        assert_eq!(rects(&svg).len(), 1);
        // Colour-bar labels are left-anchored (axis labels are centred or right-anchored).
        let bar_labels = svg
            .lines()
            .filter(|l| l.starts_with("<text ") && attr(l, "text-anchor") == "start")
            .count();
        assert!(bar_labels >= 3, "{svg}");
        assert!(svg.lines().any(|l| l == "0") && svg.lines().any(|l| l == "1"));
    }

    #[test]
    fn heatmap_rejects_bad_grids() {
        let spec = PlotSpec::default();
        let err = heatmap_svg(&spec, &grid_3x2(vec![0.0; 5]), &[]).unwrap_err();
        assert!(err.contains("5 values") && err.contains("3 × 2"), "{err}");
        assert!(heatmap_svg(&spec, &grid_3x2(vec![0.0; 7]), &[]).is_err());
        assert!(heatmap_svg(&spec, &Grid::default(), &[]).is_err());
        let mut g = grid_3x2(vec![0.0; 6]);
        g.x_edges = vec![0.0, 2.0, 1.0, 3.0];
        assert!(heatmap_svg(&spec, &g, &[])
            .unwrap_err()
            .contains("increasing"));
        g.x_edges = vec![0.0, 1.0, f64::NAN, 3.0];
        assert!(heatmap_svg(&spec, &g, &[]).unwrap_err().contains("finite"));
        g.x_edges = vec![-f64::MAX, 0.0, 1.0, f64::MAX];
        assert!(heatmap_svg(&spec, &g, &[]).is_err());
        g.x_edges = vec![0.0];
        assert!(heatmap_svg(&spec, &g, &[]).is_err());
        let path = std::env::temp_dir().join(format!("sphysics_heat_{}.svg", std::process::id()));
        assert!(write_heatmap_svg(&path, &spec, &grid_3x2(vec![1.0; 2]), &[]).is_err());
        assert!(!path.exists());
    }

    #[test]
    fn heatmap_arrows_are_five_point_black_polylines() {
        let spec = PlotSpec {
            title: "secondary flow".into(),
            log_x: true,
            ..PlotSpec::default()
        };
        let grid = grid_3x2(vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
        let arrows = [
            (0.5, -0.5, 1.0, 0.5),
            (4.0, 1.0, -0.5, -0.5),
            (f64::NAN, 0.0, 1.0, 1.0),
            (100.0, 0.0, 1.0, 1.0),
            (2.0, 0.0, 0.0, 0.0),
        ];
        let dir = std::env::temp_dir().join(format!("sphysics_heat_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("h.svg");
        write_heatmap_svg(&path, &spec, &grid, &arrows).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        let arrow_lines: Vec<&str> = svg
            .lines()
            .filter(|l| {
                l.starts_with("<polyline ")
                    && attr(l, "stroke") == "#000000"
                    && attr(l, "points").split_whitespace().count() == 5
            })
            .collect();
        assert_eq!(arrow_lines.len(), 2, "{svg}");
        // The first points right and up: tip right of and above the tail.
        let pts: Vec<(i32, i32)> = attr(arrow_lines[0], "points")
            .split_whitespace()
            .map(|p| {
                let (a, b) = p.split_once(',').unwrap();
                (a.parse().unwrap(), b.parse().unwrap())
            })
            .collect();
        assert!(pts[1].0 > pts[0].0 && pts[1].1 < pts[0].1, "{pts:?}");
        assert_eq!(pts[1], pts[3]);
        assert_eq!(rects(&svg).len(), 1 + 6);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn heatmap_survives_extreme_input() {
        let spec = PlotSpec::default();
        let huge = f64::MAX / 4.0;
        let cases = [
            Grid {
                x_edges: vec![0.0, 1e-300],
                y_edges: vec![1e20, 1e20 + 1e6],
                values: vec![f64::INFINITY],
            },
            Grid {
                x_edges: vec![-huge, huge],
                y_edges: vec![0.0, 1.0, 2.0],
                values: vec![-f64::MAX, f64::MAX],
            },
            Grid {
                x_edges: vec![0.0, 1.0],
                y_edges: vec![0.0, 1.0],
                values: vec![0.0],
            },
            Grid {
                x_edges: vec![0.0, 1.0],
                y_edges: vec![0.0, 1.0],
                values: vec![-3.0],
            },
            Grid {
                x_edges: (0..=40).map(f64::from).collect(),
                y_edges: (0..=20).map(|j| f64::from(j) * 1e-9).collect(),
                values: (0..800).map(|k| f64::from(k).sin() * 1e-12).collect(),
            },
        ];
        let arrows = [
            (0.0, 0.0, f64::MAX, -f64::MAX),
            (0.0, 0.0, 1e300, 1e300),
            (0.5, 0.5, 1e-300, 0.0),
            (0.0, 1e20, 1.0, 1.0),
        ];
        for g in &cases {
            let svg = heatmap_svg(&spec, g, &arrows).unwrap();
            assert_eq!(rects(&svg).len(), 1 + g.values.len());
            let bar_labels = svg
                .lines()
                .filter(|l| l.starts_with("<text ") && attr(l, "text-anchor") == "start")
                .count();
            assert!(bar_labels >= 3, "{bar_labels} colour-bar labels");
        }
        for (lo, hi) in [
            (0.0, 1.0),
            (-2.0, 2.0),
            (0.1, 0.9),
            (-f64::MAX, f64::MAX),
            (1.0, 1.0 + 1e-15),
        ] {
            let t = colour_ticks(lo, hi);
            assert!(t.len() >= 3, "{lo}..{hi}: {t:?}");
            assert!(t.iter().all(|v| (lo..=hi).contains(v)), "{lo}..{hi}: {t:?}");
        }
    }
}

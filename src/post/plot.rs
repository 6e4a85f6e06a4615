//! Small SVG line/marker plots (gauge time series, flume profiles, Pareto fronts) and heat maps.
//!
//! [`write_svg`] draws any number of [`Series`] on one pair of axes, linear or logarithmic,
//! with a title, axis labels and a legend. It uses `plotters`' SVG backend, which writes text as
//! SVG `<text>` elements (the viewer picks the font), so no font files are needed.
//!
//! What the file holds, for tools that inspect it: series are drawn 2 px wide (axes and ticks
//! are 1 px `<polyline>`s and grid lines `<line>`s); each [`Style::Line`] series is one
//! `<polyline>` (plus one for its legend entry), each [`Style::Markers`] point one `<circle>`
//! (plus one for the legend entry) and each [`Style::Dashed`] series one `<polyline>` per dash.
//! Points that cannot be drawn (non-finite, or ≤ 0 on a logarithmic axis) are left out; a
//! line is broken where a point is left out.
//!
//! [`write_heatmap_svg`] draws a scalar field on a [`Grid`] of cells (a flume cross-section,
//! say) as a heat map with a colour bar and optional vectors; it holds one `<rect>` for the
//! background plus one per non-empty cell, the colour bar is made of `<polygon>`s and each
//! vector is one five-point black `<polyline>`.

use std::path::Path;

use plotters::coord::ranged1d::{
    AsRangedCoord, KeyPointHint, KeyPointWeight, NoDefaultFormatting, Ranged, ValueFormatter,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor;

use crate::{Error, Result};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// A solid line through the points, in order.
    #[default]
    Line,
    /// A filled circle at each point, no line.
    Markers,
    /// A dashed line through the points, in order (reference or model curves).
    Dashed,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// The legend text.
    pub name: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// How the series is drawn.
    pub style: Style,
}

impl Series {
    /// A series from a name, points and style.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Self {
            name: name.into(),
            points,
            style,
        }
    }
}

/// The title, axis labels and axis scales of a plot.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlotSpec {
    /// Text above the plot.
    pub title: String,
    /// Label of the horizontal axis (with units).
    pub x_label: String,
    /// Label of the vertical axis (with units).
    pub y_label: String,
    /// Logarithmic horizontal axis (points with x ≤ 0 are left out).
    pub log_x: bool,
    /// Logarithmic vertical axis (points with y ≤ 0 are left out).
    pub log_y: bool,
}

/// Image size in SVG pixels.
const SIZE: (u32, u32) = (900, 560);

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

/// The axis range of `values` with a 5% margin (a factor on log axes); a unit range (1–10 on
/// log axes) when there are none, and a widened one when all values are equal.
fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> std::ops::Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if log {
        if lo > hi {
            return 1.0..10.0;
        }
        let (l, u) = (lo.log10(), hi.log10());
        let pad = if u - l < 1e-12 { 0.5 } else { 0.05 * (u - l) };
        10f64.powf(l - pad)..10f64.powf(u + pad)
    } else {
        if lo > hi {
            return 0.0..1.0;
        }
        let span = hi - lo;
        let pad = if span <= 1e-12 * lo.abs().max(hi.abs()) || span == 0.0 {
            if lo == 0.0 {
                1.0
            } else {
                0.05 * lo.abs()
            }
        } else {
            0.05 * span
        };
        lo - pad..hi + pad
    }
}

/// A logarithmic axis over a positive range, with ticks at 1, 2, 5 or 1…9 times powers of
/// ten (or every few decades on wide ranges), labelled as plain numbers or `2e-5`.
#[derive(Debug, Clone)]
struct LogAxis(std::ops::Range<f64>);

/// Powers of ten times the mantissas in `set`, every `step` decades, within `lo..=hi`.
fn log_ticks(lo: f64, hi: f64, set: &[f64], step: i32) -> Vec<f64> {
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let mut out = Vec::new();
    let mut e = a - a.rem_euclid(step);
    while e <= b {
        let p = 10f64.powi(e);
        out.extend(set.iter().map(|m| m * p).filter(|v| (lo..=hi).contains(v)));
        e += step;
    }
    out
}

impl Ranged for LogAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let (a, b) = (self.0.start.log10(), self.0.end.log10());
        let t = (v.log10() - a) / (b - a);
        let px = f64::from(limit.0) + t * f64::from(limit.1 - limit.0);
        px.clamp(-1e6, 1e6).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        let max = hint.max_num_points();
        let (lo, hi) = (self.0.start, self.0.end);
        const ALL: [f64; 9] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
        let fine = log_ticks(lo, hi, &ALL, 1);
        if matches!(hint.weight(), KeyPointWeight::Any) && fine.len() <= max {
            return fine;
        }
        let decades = (hi / lo).log10();
        let sets: &[&[f64]] = if decades >= 2.5 {
            &[&[1.0]]
        } else {
            &[&[1.0, 2.0, 5.0], &ALL]
        };
        for set in sets {
            let t = log_ticks(lo, hi, set, 1);
            if t.len() >= 3.min(max) && t.len() <= max {
                return t;
            }
        }
        if fine.len() < 3 {
            return fine;
        }
        let mut step = 1;
        loop {
            let t = log_ticks(lo, hi, &[1.0], step);
            if t.len() <= max.max(1) || step > 1000 {
                return t;
            }
            step += 1;
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.0.clone()
    }
}

impl ValueFormatter<f64> for LogAxis {
    fn format(v: &f64) -> String {
        number(*v)
    }
}

/// A tick label: plain for 10⁻⁴ ≤ |v| < 10⁵ (up to six decimals, trailing zeros dropped),
/// otherwise `2.5e-7`.
fn number(v: f64) -> String {
    let trim = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if v == 0.0 {
        "0".into()
    } else if (1e-4..1e5).contains(&v.abs()) {
        trim(&format!("{v:.6}"))
    } else {
        let s = format!("{v:.3e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type DrawResult = std::result::Result<(), DrawingAreaErrorKind<std::io::Error>>;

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

/// The colour range (lo, hi) and scale kind of `values`: symmetric about 0 and diverging
/// when the finite values have both signs, else sequential from their min to their max
/// (0–1 when there are none; widened by 0.5, or 5% of the value, when all are equal).
fn colour_range(values: &[f64]) -> (f64, f64, bool) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo > hi {
        (0.0, 1.0, false)
    } else if lo < 0.0 && hi > 0.0 {
        let m = lo.abs().max(hi);
        (-m, m, true)
    } else if lo == hi {
        let d = if lo == 0.0 { 0.5 } else { 0.05 * lo.abs() };
        (lo - d, hi + d, false)
    } else {
        (lo, hi, false)
    }
}

/// The colour of `v` on a scale over `lo..=hi`, as (red, green, blue).
///
/// Diverging (`diverging == true`): symmetric about 0 over ±max(|lo|, |hi|), from blue
/// (33, 102, 172) at the negative end through exactly white (255, 255, 255) at 0 to red
/// (178, 24, 43) at the positive end (ColorBrewer RdBu stops). Sequential: a viridis-like
/// scale from dark purple (68, 1, 84) at `lo` to yellow (253, 231, 37) at `hi`. Values
/// outside the range get the end colours (±∞ too); a degenerate range (`hi ≤ lo`, or not
/// finite) gives the middle colour; NaN gives white, the colour of an empty cell.
pub fn colour_scale(v: f64, lo: f64, hi: f64, diverging: bool) -> (u8, u8, u8) {
    const DIVERGING: [(f64, f64, f64); 5] = [
        (33.0, 102.0, 172.0),
        (146.0, 197.0, 222.0),
        (255.0, 255.0, 255.0),
        (244.0, 165.0, 130.0),
        (178.0, 24.0, 43.0),
    ];
    const SEQUENTIAL: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    if v.is_nan() {
        return (255, 255, 255);
    }
    // t in [0, 1] along the stops.
    let t = if diverging {
        let m = lo.abs().max(hi.abs());
        if m > 0.0 && m.is_finite() {
            0.5 + 0.5 * (v / m).clamp(-1.0, 1.0)
        } else {
            0.5
        }
    } else if hi > lo && lo.is_finite() && hi.is_finite() {
        // Halves keep the subtraction from overflowing.
        ((v / 2.0 - lo / 2.0) / (hi / 2.0 - lo / 2.0)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let t = if t.is_nan() { 0.5 } else { t };
    let stops = if diverging { &DIVERGING } else { &SEQUENTIAL };
    let x = t * (stops.len() - 1) as f64;
    let k = (x.floor() as usize).min(stops.len() - 2);
    let f = x - k as f64;
    let (a, b) = (stops[k], stops[k + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round().clamp(0.0, 255.0) as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Evenly spaced "nice" values (1, 2, 2.5 or 5 times a power of ten apart) within
/// `lo..=hi`: 4 to 12 of them if possible, else 3; `lo`, the midpoint and `hi` when none fit.
fn colour_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if span > 0.0 && span.is_finite() {
        let top = span.log10().floor() as i32;
        for min in [4.0, 3.0] {
            for e in (top - 3..=top).rev() {
                for m in [5.0, 2.5, 2.0, 1.0] {
                    let step = m * 10f64.powi(e);
                    let (first, last) = ((lo / step).ceil(), (hi / step).floor());
                    let n = last - first + 1.0;
                    if n.is_finite() && (min..=12.0).contains(&n) {
                        return (0..n as usize).map(|i| (first + i as f64) * step).collect();
                    }
                }
            }
        }
    }
    vec![lo, lo / 2.0 + hi / 2.0, hi]
}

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

    #[test]
    fn log_ticks_and_labels() {
        use plotters::coord::ranged1d::BoldPoints;
        let ticks = |lo: f64, hi: f64, n: usize| LogAxis(lo..hi).key_points(BoldPoints(n));
        let labels = |t: Vec<f64>| t.into_iter().map(number).collect::<Vec<_>>();
        assert_eq!(
            labels(ticks(0.0025, 0.12, 10)),
            ["0.005", "0.01", "0.02", "0.05", "0.1"]
        );
        assert_eq!(labels(ticks(2.0, 9000.0, 10)), ["10", "100", "1000"]);
        assert_eq!(labels(ticks(2.0, 4.5, 10)), ["2", "3", "4"]);
        let wide = ticks(1e-12, 1e12, 10);
        assert!(wide.len() <= 10 && wide.len() >= 4, "{wide:?}");
        assert_eq!(number(2.5e-7), "2.5e-7");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(-0.125), "-0.125");
        assert_eq!(number(0.0), "0");
    }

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
    fn colour_scale_endpoints_and_midpoints() {
        // Diverging: symmetric about 0, white at 0.
        assert_eq!(colour_scale(0.0, -2.0, 2.0, true), (255, 255, 255));
        assert_eq!(colour_scale(0.0, -1.0, 5.0, true), (255, 255, 255));
        let blue = colour_scale(-2.0, -2.0, 2.0, true);
        let red = colour_scale(2.0, -2.0, 2.0, true);
        assert_eq!(blue, (33, 102, 172));
        assert_eq!(red, (178, 24, 43));
        assert!(blue.2 > blue.0 + 100 && red.0 > red.2 + 100);
        assert_eq!(colour_scale(-1.0, -2.0, 2.0, true), (146, 197, 222));
        // Symmetric: -5 is the blue end when the range is -1..5.
        assert_eq!(colour_scale(-5.0, -1.0, 5.0, true), blue);
        // Out of range and infinite values clamp; NaN is white.
        assert_eq!(colour_scale(f64::INFINITY, -2.0, 2.0, true), red);
        assert_eq!(colour_scale(-9.0, -2.0, 2.0, true), blue);
        assert_eq!(colour_scale(f64::NAN, -2.0, 2.0, true), (255, 255, 255));
        // Sequential: viridis-like, dark at lo, yellow at hi.
        assert_eq!(colour_scale(1.0, 1.0, 3.0, false), (68, 1, 84));
        assert_eq!(colour_scale(3.0, 1.0, 3.0, false), (253, 231, 37));
        assert_eq!(colour_scale(2.0, 1.0, 3.0, false), (33, 145, 140));
        assert_eq!(colour_scale(-7.0, 1.0, 3.0, false), (68, 1, 84));
        // Degenerate ranges give the middle colour, without panicking.
        assert_eq!(colour_scale(4.0, 2.0, 2.0, false), (33, 145, 140));
        assert_eq!(colour_scale(4.0, f64::NAN, 2.0, false), (33, 145, 140));
        assert_eq!(colour_scale(4.0, 0.0, 0.0, true), (255, 255, 255));
        assert_eq!(
            colour_scale(1.0, -f64::MAX, f64::MAX, false),
            (33, 145, 140)
        );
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

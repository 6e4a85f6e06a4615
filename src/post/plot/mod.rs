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
//!
//! The module is split by job: `lines` draws series on axes ([`write_svg`], [`to_svg`]),
//! `axes` picks the axis ranges, the logarithmic ticks and the tick labels, `heatmap` draws
//! the heat map ([`write_heatmap_svg`], [`heatmap_svg`]) and `colour` holds its colour scale
//! ([`colour_scale`]). Everything public is re-exported here.

mod axes;
mod colour;
mod heatmap;
mod lines;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingAreaErrorKind, SVGBackend};

pub use colour::colour_scale;
pub use heatmap::{heatmap_svg, write_heatmap_svg, Grid};
pub use lines::{to_svg, write_svg};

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

/// The drawing area of an SVG plot held in a string.
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// What drawing on an [`Area`] returns.
type DrawResult = std::result::Result<(), DrawingAreaErrorKind<std::io::Error>>;

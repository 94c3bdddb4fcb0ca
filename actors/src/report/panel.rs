//! Stacked time-series panels sharing one time axis: what the position, attitude and error
//! figures are made of.

use std::ops::Range;

use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axis::{
    is_plottable, padded_range, point_is_plottable, runs, tick_decimals, tick_label,
};
use super::style::{
    self, Area, BAND_ALPHA, BAND_SHADE, DrawResult, GRID, LABEL_SIZE, ON_PATH_SHADE, Stroke,
    TICK_SIZE,
};
use super::trace::MissionTrace;

/// The 2-D chart every panel and the top view draw on.
pub(super) type Chart2d<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One named line.
#[derive(Debug, Clone)]
pub(super) struct Series {
    pub colour: RGBColor,
    pub stroke: Stroke,
    pub points: Vec<(f64, f64)>,
}

/// One panel: its y axis and the lines on it.
#[derive(Debug, Clone)]
pub(super) struct Panel {
    pub y_label: String,
    pub series: Vec<Series>,
    /// Smallest y span, so a constant series still gets a readable axis.
    pub min_span: f64,
    /// The values are negated depths, so deeper plots lower; ticks show the depth.
    pub negated: bool,
    /// Draw a line at y = 0 (errors).
    pub zero_line: bool,
    /// Shade the band from -b to b behind the data (normalised errors).
    pub band: Option<f64>,
    /// A fixed y range; values beyond it are drawn on its edge (clipped).
    pub y_range: Option<Range<f64>>,
}

impl Panel {
    pub(super) fn new(y_label: impl Into<String>, min_span: f64, series: Vec<Series>) -> Self {
        Panel {
            y_label: y_label.into(),
            series,
            min_span,
            negated: false,
            zero_line: false,
            band: None,
            y_range: None,
        }
    }

    fn y_range(&self) -> Option<Range<f64>> {
        self.y_range.clone().or_else(|| {
            let ys = self.series.iter().flat_map(|s| s.points.iter());
            let ys = ys.filter(|p| point_is_plottable(p)).map(|p| p.1);
            padded_range(ys, self.min_span)
        })
    }
}

/// The shared time axis: its range and the spans spent on the inspection path.
#[derive(Debug, Clone)]
pub(super) struct TimeAxis {
    pub range: Range<f64>,
    pub on_path: Vec<(f64, f64)>,
}

impl TimeAxis {
    /// None when no sample has a usable time.
    pub(super) fn of(trace: &MissionTrace) -> Option<Self> {
        let range = padded_range(trace.samples.iter().map(|s| s.t_s), 1.0)?;
        Some(TimeAxis {
            range,
            on_path: trace.on_path_spans(),
        })
    }
}

/// Draws `panels` stacked in `area`, the time axis labelled on the bottom one only.
pub(super) fn draw_panels(
    area: &Area<'_>,
    time: Option<&TimeAxis>,
    panels: &[Panel],
) -> DrawResult {
    let Some(time) = time else {
        return style::no_data(area, "no data: the trace has no samples");
    };
    let rows = area.split_evenly((panels.len().max(1), 1));
    for (i, (panel, row)) in panels.iter().zip(&rows).enumerate() {
        let bottom = i + 1 == panels.len();
        match panel.y_range() {
            Some(y_range) => draw_panel(row, time, panel, y_range, bottom)?,
            None => style::no_data(row, &format!("no data: {}", panel.y_label))?,
        }
    }
    Ok(())
}

fn draw_panel(
    area: &Area<'_>,
    time: &TimeAxis,
    panel: &Panel,
    y: Range<f64>,
    bottom: bool,
) -> DrawResult {
    let mut chart = ChartBuilder::on(area)
        .margin_left(12)
        .margin_right(28)
        .margin_top(6)
        .margin_bottom(4)
        .x_label_area_size(if bottom { 48 } else { 6 })
        .y_label_area_size(84)
        .build_cartesian_2d(time.range.clone(), y.clone())?;

    // A span of one sample has no width; it is shown at least a few pixels wide.
    let min_width = 0.004 * (time.range.end - time.range.start);
    let on_path = time.on_path.iter().map(|&(start, end)| {
        let widen = (min_width - (end - start)).max(0.0) / 2.0;
        let start = (start - widen).max(time.range.start);
        let end = (end + widen).min(time.range.end);
        Rectangle::new([(start, y.start), (end, y.end)], ON_PATH_SHADE.filled())
    });
    chart.draw_series(on_path)?;
    if let Some(band) = panel.band {
        let corners = [(time.range.start, -band), (time.range.end, band)];
        chart.draw_series(std::iter::once(Rectangle::new(
            corners,
            BAND_SHADE.mix(BAND_ALPHA).filled(),
        )))?;
        let edges = [-band, band].map(|b| {
            let edge = [(time.range.start, b), (time.range.end, b)];
            DashedPathElement::new(edge, 6, 4, BAND_SHADE.stroke_width(1))
        });
        chart.draw_series(edges)?;
    }

    let (x_labels, y_labels) = (12, 5);
    let x_decimals = tick_decimals(&time.range, x_labels);
    let y_decimals = tick_decimals(&y, y_labels);
    let sign = if panel.negated { -1.0 } else { 1.0 };
    let x_ticks = |v: &f64| {
        if bottom {
            tick_label(*v, x_decimals)
        } else {
            String::new()
        }
    };
    let y_ticks = |v: &f64| tick_label(sign * *v, y_decimals);
    chart
        .configure_mesh()
        .x_desc(if bottom { "time (s)" } else { "" })
        .y_desc(panel.y_label.as_str())
        .x_labels(x_labels)
        .y_labels(y_labels)
        .max_light_lines(0)
        .bold_line_style(GRID)
        .axis_style(BLACK.stroke_width(1))
        .x_label_formatter(&x_ticks)
        .y_label_formatter(&y_ticks)
        .label_style(style::text_style(TICK_SIZE))
        .axis_desc_style(style::text_style(LABEL_SIZE))
        .draw()?;

    if panel.zero_line && y.start < 0.0 && y.end > 0.0 {
        let zero = [(time.range.start, 0.0), (time.range.end, 0.0)];
        chart.draw_series(std::iter::once(PathElement::new(
            zero,
            BLACK.mix(0.6).stroke_width(1),
        )))?;
    }
    for series in &panel.series {
        let points: Vec<(f64, f64)> = match &panel.y_range {
            Some(fixed) => clip(&series.points, fixed),
            None => series.points.clone(),
        };
        draw_series(&mut chart, &points, series.colour, series.stroke)?;
    }
    Ok(())
}

/// Values beyond `range` moved onto its edge, so a clipped line runs along the border
/// instead of off the panel.
fn clip(points: &[(f64, f64)], range: &Range<f64>) -> Vec<(f64, f64)> {
    let clamp = |y: f64| {
        if is_plottable(y) {
            y.clamp(range.start, range.end)
        } else {
            f64::NAN
        }
    };
    points.iter().map(|&(t, y)| (t, clamp(y))).collect()
}

/// Draws one line, broken where a point cannot be plotted; a lone point becomes a dot so a
/// one-sample trace still shows.
pub(super) fn draw_series(
    chart: &mut Chart2d<'_, '_>,
    points: &[(f64, f64)],
    colour: RGBColor,
    stroke: Stroke,
) -> DrawResult {
    let style = stroke.style(colour);
    for run in runs(points, point_is_plottable) {
        if let [only] = run {
            chart.draw_series(std::iter::once(Circle::new(*only, 3, colour.filled())))?;
        } else if stroke == Stroke::Dashed {
            chart.draw_series(DashedLineSeries::new(run.iter().copied(), 8, 5, style))?;
        } else {
            chart.draw_series(LineSeries::new(run.iter().copied(), style))?;
        }
    }
    Ok(())
}

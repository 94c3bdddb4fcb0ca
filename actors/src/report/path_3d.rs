//! `path_3d.svg`: the paths in 3-D around the pen's wireframe, deeper drawn lower.
//!
//! plotters' 3-D chart has y vertical and up, so the axes are (north, -depth, east): the
//! depth ticks are negated back to depth, and the horizontal axes share one span so a pen
//! stays round. North first keeps the view unmirrored: seen from above, east is clockwise
//! from north, as on a map.

use plotters::coord::cartesian::Cartesian3d;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{is_plottable, padded_range, tick_decimals, tick_label, widen_to};
use super::path::{self, Ned, drawable_pens, extents, ned_is_plottable, path_lines, rim};
use super::style::{self, Area, DrawResult, LABEL_SIZE, PEN, Stroke, TICK_SIZE, TRUTH};
use super::trace::{MissionTrace, PenOutline};

const MIN_HORIZONTAL_SPAN_M: f64 = 2.0;
const MIN_DEPTH_SPAN_M: f64 = 0.5;
/// Vertical lines drawn on each pen wall.
const WALL_LINES: usize = 12;

/// A chart point (north, up, east) from NED.
fn chart_point(p: &Ned) -> (f64, f64, f64) {
    (p.0, -p.2, p.1)
}

pub(super) fn draw_path_3d(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let area = style::header(root, "Path in 3-D", &[&trace.title], &path::legend(trace))?;
    let lines = path_lines(trace);
    let (north, east, down) = extents(trace, &lines);
    let ranges = (
        padded_range(east, MIN_HORIZONTAL_SPAN_M),
        padded_range(north, MIN_HORIZONTAL_SPAN_M),
        padded_range(down, MIN_DEPTH_SPAN_M),
    );
    let (Some(east), Some(north), Some(down)) = ranges else {
        return style::no_data(&area, "no data: no position to plot");
    };
    let span = (east.end - east.start).max(north.end - north.start);
    let (east, north) = (widen_to(east, span), widen_to(north, span));
    let up = -down.end..-down.start;
    let (east_decimals, up_decimals, north_decimals) = (
        tick_decimals(&east, 6),
        tick_decimals(&up, 5),
        tick_decimals(&north, 6),
    );

    let mut chart = ChartBuilder::on(&area).margin(10).build_cartesian_3d(
        north.clone(),
        up.clone(),
        east.clone(),
    )?;
    chart.with_projection(|mut view| {
        view.yaw = 0.6;
        view.pitch = 0.35;
        view.scale = 0.76;
        view.into_matrix()
    });
    chart
        .configure_axes()
        .label_style(style::text_style(TICK_SIZE))
        .light_grid_style(RGBColor(235, 235, 235))
        .bold_grid_style(RGBColor(200, 200, 200))
        .max_light_lines(1)
        .x_labels(6)
        .y_labels(5)
        .z_labels(6)
        .x_formatter(&|v| tick_label(*v, north_decimals))
        .y_formatter(&|v| tick_label(-*v, up_decimals))
        .z_formatter(&|v| tick_label(*v, east_decimals))
        .draw()?;

    // plotters' 3-D axes carry no titles. Each is written beside the middle of its axis,
    // pushed outwards past the tick labels; the offsets suit the fixed view above.
    let mid = |r: &std::ops::Range<f64>| (r.start + r.end) / 2.0;
    let title = style::text_style(LABEL_SIZE).pos(Pos::new(HPos::Center, VPos::Center));
    let axis_titles = [
        (
            "north x (m)",
            (mid(&north), up.start, east.end),
            (-22, 56),
            FontTransform::None,
        ),
        (
            "east y (m)",
            (north.end, up.start, mid(&east)),
            (24, 54),
            FontTransform::None,
        ),
        (
            "depth z (m)",
            (north.start, mid(&up), east.end),
            (-62, 0),
            FontTransform::Rotate270,
        ),
    ];
    chart.draw_series(axis_titles.map(|(text, at, offset, turn)| {
        EmptyElement::at(at) + Text::new(text, offset, title.clone().transform(turn))
    }))?;

    for pen in drawable_pens(trace) {
        draw_pen(&mut chart, pen)?;
    }
    for line in &lines {
        for run in super::axis::runs(&line.points, ned_is_plottable) {
            let points = run.iter().map(chart_point);
            let style = line.stroke.style(line.colour);
            if let [only] = run {
                chart.draw_series(std::iter::once(Circle::new(
                    chart_point(only),
                    3,
                    line.colour.filled(),
                )))?;
            } else if line.stroke == Stroke::Dashed {
                chart.draw_series(DashedLineSeries::new(points, 8, 5, style))?;
            } else {
                chart.draw_series(LineSeries::new(points, style))?;
            }
        }
    }
    if let Some(start) = lines[1].points.iter().find(|p| ned_is_plottable(p)) {
        let label = style::text_style(TICK_SIZE).pos(Pos::new(HPos::Left, VPos::Bottom));
        let marker = EmptyElement::at(chart_point(start))
            + Circle::new((0, 0), 6, TRUTH.filled())
            + Text::new("start", (8, -4), label);
        chart.draw_series(std::iter::once(marker))?;
    }
    Ok(())
}

type Chart3d<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>;

/// A pen as a wireframe cylinder: rims at its top and bottom, vertical lines between.
fn draw_pen(chart: &mut Chart3d<'_, '_>, pen: &PenOutline) -> DrawResult {
    let at_depth = |z: f64| move |(n, e): (f64, f64)| chart_point(&(n, e, z));
    for z in [pen.top_z, pen.bottom_z]
        .into_iter()
        .filter(|z| is_plottable(*z))
    {
        let rim: Vec<_> = rim(pen, 120).into_iter().map(at_depth(z)).collect();
        chart.draw_series(std::iter::once(PathElement::new(rim, PEN.stroke_width(2))))?;
    }
    let wall = rim(pen, WALL_LINES).into_iter().take(WALL_LINES).map(|p| {
        let line = vec![at_depth(pen.top_z)(p), at_depth(pen.bottom_z)(p)];
        PathElement::new(line, PEN.mix(0.6).stroke_width(1))
    });
    chart.draw_series(wall)?;
    Ok(())
}

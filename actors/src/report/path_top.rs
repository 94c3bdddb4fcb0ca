//! `path_top.svg`: the paths seen from above, like a map (east right, north up), one metre
//! as long on both axes so a pen looks round.

use std::ops::Range;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axis::{padded_range, point_is_plottable, tick_decimals, tick_label, widen_to};
use super::panel::{Chart2d, draw_series};
use super::path::{self, PEN_NAME, drawable_pens, extents, path_lines};
use super::style::{self, Area, DrawResult, GRID, LABEL_SIZE, PEN, TICK_SIZE, TRUTH};
use super::trace::MissionTrace;

/// Smallest span of either axis, m: a vehicle holding station still gets a readable map.
const MIN_SPAN_M: f64 = 2.0;

pub(super) fn draw_path_top(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let area = style::header(
        root,
        "Path, top view",
        &[&trace.title],
        &path::legend(trace),
    )?;
    let lines = path_lines(trace);
    let (north, east, _) = extents(trace, &lines);
    let (Some(east_range), Some(north_range)) = (
        padded_range(east, MIN_SPAN_M),
        padded_range(north, MIN_SPAN_M),
    ) else {
        return style::no_data(&area, "no data: no position to plot");
    };

    // Measure the plot area plotters leaves, then widen one range so that a metre spans as
    // many pixels across as up. Building a chart draws nothing, so the trial leaves no trace.
    let (w, h) = build(&area, east_range.clone(), north_range.clone())?
        .plotting_area()
        .dim_in_pixel();
    let metres_per_px = ((east_range.end - east_range.start) / f64::from(w.max(1)))
        .max((north_range.end - north_range.start) / f64::from(h.max(1)));
    let east_range = widen_to(east_range, metres_per_px * f64::from(w));
    let north_range = widen_to(north_range, metres_per_px * f64::from(h));
    let mut chart = build(&area, east_range.clone(), north_range.clone())?;

    let (east_labels, north_labels) = (12, 8);
    let east_decimals = tick_decimals(&east_range, east_labels);
    let north_decimals = tick_decimals(&north_range, north_labels);
    chart
        .configure_mesh()
        .x_desc("east y (m)")
        .y_desc("north x (m)")
        .x_labels(east_labels)
        .y_labels(north_labels)
        .max_light_lines(0)
        .bold_line_style(GRID)
        .x_label_formatter(&|v| tick_label(*v, east_decimals))
        .y_label_formatter(&|v| tick_label(*v, north_decimals))
        .label_style(style::text_style(TICK_SIZE))
        .axis_desc_style(style::text_style(LABEL_SIZE))
        .draw()?;

    draw_pens(&mut chart, trace, metres_per_px)?;
    for line in &lines {
        let map: Vec<(f64, f64)> = line.points.iter().map(|p| (p.1, p.0)).collect();
        draw_series(&mut chart, &map, line.colour, line.stroke)?;
    }
    draw_start_and_end(&mut chart, &lines[1].points)
}

fn build<'a, 'b>(
    area: &'a Area<'b>,
    east: Range<f64>,
    north: Range<f64>,
) -> DrawResult<Chart2d<'a, 'b>> {
    ChartBuilder::on(area)
        .margin_left(12)
        .margin_right(28)
        .margin_top(6)
        .margin_bottom(6)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(east, north)
}

/// Each pen's rim, named at its centre. The rim is an SVG circle of the pen's radius in
/// pixels (the axes are to scale), rounder than a polygon on whole-pixel coordinates.
fn draw_pens(chart: &mut Chart2d<'_, '_>, trace: &MissionTrace, metres_per_px: f64) -> DrawResult {
    let label = style::text_style(TICK_SIZE)
        .pos(Pos::new(HPos::Center, VPos::Center))
        .color(&PEN);
    for pen in drawable_pens(trace) {
        let centre = (pen.center.1, pen.center.0);
        let radius_px = (pen.radius_m / metres_per_px).round() as i32;
        chart.draw_series(std::iter::once(Circle::new(
            centre,
            radius_px,
            PEN.stroke_width(2),
        )))?;
        let name = format!("{PEN_NAME} {}", pen.id);
        chart.draw_series(std::iter::once(Text::new(
            name,
            (pen.center.1, pen.center.0),
            label.clone(),
        )))?;
    }
    Ok(())
}

/// Marks where the vehicle started (dot) and ended (square), so the direction reads.
fn draw_start_and_end(chart: &mut Chart2d<'_, '_>, truth: &[(f64, f64, f64)]) -> DrawResult {
    let map = |p: &(f64, f64, f64)| (p.1, p.0);
    let plottable: Vec<(f64, f64)> = truth.iter().map(map).filter(point_is_plottable).collect();
    let label = style::text_style(TICK_SIZE).pos(Pos::new(HPos::Left, VPos::Bottom));
    if let Some(&start) = plottable.first() {
        chart.draw_series(std::iter::once(
            EmptyElement::at(start)
                + Circle::new((0, 0), 6, TRUTH.filled())
                + Text::new("start", (8, -4), label.clone()),
        ))?;
    }
    // Where it ended where it started, only the start is marked: two labels on one spot
    // would read as neither.
    if let Some(&end) = plottable
        .last()
        .filter(|end| Some(*end) != plottable.first())
    {
        chart.draw_series(std::iter::once(
            EmptyElement::at(end)
                + Rectangle::new([(-5, -5), (5, 5)], TRUTH.filled())
                + Text::new("end", (8, -4), label),
        ))?;
    }
    Ok(())
}

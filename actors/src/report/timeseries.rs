//! Position and attitude over time: the reference, the truth and the estimate, one panel per
//! axis.

use plotters::prelude::RGBColor;

use super::axis::{is_plottable, unwrap_degrees};
use super::panel::{Panel, Series, TimeAxis, draw_panels};
use super::style::{
    self, Area, DrawResult, LegendEntry, NAV, ON_PATH_SHADE, REFERENCE, Stroke, TRUTH,
};
use super::trace::{MissionTrace, TraceSample};

pub(super) const REFERENCE_NAME: &str = "reference";
pub(super) const TRUTH_NAME: &str = "true";
pub(super) const NAV_NAME: &str = "navigation estimate";
pub(super) const ON_PATH_NAME: &str = "on inspection path";

/// The legend of every figure that compares reference, truth and estimate over time.
fn legend() -> Vec<LegendEntry> {
    vec![
        LegendEntry::line(REFERENCE_NAME, REFERENCE, Stroke::Dashed),
        LegendEntry::line(TRUTH_NAME, TRUTH, Stroke::Solid),
        LegendEntry::line(NAV_NAME, NAV, Stroke::Faint),
        LegendEntry::swatch(ON_PATH_NAME, ON_PATH_SHADE),
    ]
}

/// A series of one quantity of every sample against time.
fn over_time(
    trace: &MissionTrace,
    colour: RGBColor,
    stroke: Stroke,
    value: impl Fn(&TraceSample) -> f64,
) -> Series {
    Series {
        colour,
        stroke,
        points: trace.samples.iter().map(|s| (s.t_s, value(s))).collect(),
    }
}

/// The three lines of a panel: reference (if the reference has this quantity), truth, estimate.
fn compared(
    trace: &MissionTrace,
    reference: Option<fn(&TraceSample) -> f64>,
    truth: fn(&TraceSample) -> f64,
    nav: fn(&TraceSample) -> f64,
) -> Vec<Series> {
    // The estimate first so the truth is drawn over it, and the dashed reference on top.
    let mut series = vec![
        over_time(trace, NAV, Stroke::Faint, nav),
        over_time(trace, TRUTH, Stroke::Solid, truth),
    ];
    if let Some(reference) = reference {
        series.push(over_time(trace, REFERENCE, Stroke::Dashed, reference));
    }
    series
}

/// `position.svg`: north, east and depth over time.
pub(super) fn draw_position(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let area = style::header(
        root,
        "Position: reference vs true",
        &[&trace.title],
        &legend(),
    )?;
    let north = compared(
        trace,
        Some(|s| s.reference.position.x),
        |s| s.truth.position.x,
        |s| s.nav.position.x,
    );
    let east = compared(
        trace,
        Some(|s| s.reference.position.y),
        |s| s.truth.position.y,
        |s| s.nav.position.y,
    );
    // Depth is plotted negated so that deeper is lower, as the vehicle sees it.
    let depth = compared(
        trace,
        Some(|s| -s.reference.position.z),
        |s| -s.truth.position.z,
        |s| -s.nav.position.z,
    );
    let panels = [
        Panel::new("north x (m)", 1.0, north),
        Panel::new("east y (m)", 1.0, east),
        Panel {
            negated: true,
            ..Panel::new("depth z (m)", 0.5, depth)
        },
    ];
    draw_panels(&area, TimeAxis::of(trace).as_ref(), &panels)
}

/// `attitude.svg`: roll, pitch and (unwrapped) yaw over time, in degrees.
pub(super) fn draw_attitude(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let area = style::header(
        root,
        "Attitude: reference vs true",
        &[&trace.title],
        &legend(),
    )?;
    let roll = compared(
        trace,
        None,
        |s| s.truth.attitude.roll.to_degrees(),
        |s| s.nav.attitude.roll.to_degrees(),
    );
    let pitch = compared(
        trace,
        None,
        |s| s.truth.attitude.pitch.to_degrees(),
        |s| s.nav.attitude.pitch.to_degrees(),
    );
    let panels = [
        Panel::new("roll (deg)", 2.0, roll),
        Panel::new("pitch (deg)", 2.0, pitch),
        Panel::new("yaw, unwrapped (deg)", 10.0, yaw_series(trace)),
    ];
    draw_panels(&area, TimeAxis::of(trace).as_ref(), &panels)
}

/// Yaw lines unwrapped, the true and estimated ones starting on the same turn as the
/// reference so the three lie together rather than 360 apart.
fn yaw_series(trace: &MissionTrace) -> Vec<Series> {
    let times: Vec<f64> = trace.samples.iter().map(|s| s.t_s).collect();
    let reference = unwrap_degrees(trace.samples.iter().map(|s| s.reference.yaw), None);
    let anchor = reference.iter().copied().find(|v| is_plottable(*v));
    let truth = unwrap_degrees(trace.samples.iter().map(|s| s.truth.attitude.yaw), anchor);
    let nav = unwrap_degrees(trace.samples.iter().map(|s| s.nav.attitude.yaw), anchor);
    let line = |colour, stroke, values: Vec<f64>| Series {
        colour,
        stroke,
        points: times.iter().copied().zip(values).collect(),
    };
    vec![
        line(NAV, Stroke::Faint, nav),
        line(TRUTH, Stroke::Solid, truth),
        line(REFERENCE, Stroke::Dashed, reference),
    ]
}

//! What the path figures share: the three paths as NED points, the pens, the legend.

use std::f64::consts::TAU;

use plotters::prelude::RGBColor;

use super::axis::is_plottable;
use super::style::{LegendEntry, NAV, PEN, REFERENCE, Stroke, TRUTH};
use super::timeseries::{NAV_NAME, REFERENCE_NAME, TRUTH_NAME};
use super::trace::{MissionTrace, PenOutline};

pub(super) const PEN_NAME: &str = "net pen";

/// A point in NED, m: (north, east, down).
pub(super) type Ned = (f64, f64, f64);

/// One path through the water.
pub(super) struct PathLine {
    pub colour: RGBColor,
    pub stroke: Stroke,
    pub points: Vec<Ned>,
}

/// The estimate, the truth and the reference, in drawing order (reference on top).
pub(super) fn path_lines(trace: &MissionTrace) -> [PathLine; 3] {
    let line = |colour, stroke, pick: fn(&super::trace::TraceSample) -> Ned| PathLine {
        colour,
        stroke,
        points: trace.samples.iter().map(pick).collect(),
    };
    [
        line(NAV, Stroke::Faint, |s| {
            (s.nav.position.x, s.nav.position.y, s.nav.position.z)
        }),
        line(TRUTH, Stroke::Solid, |s| {
            (s.truth.position.x, s.truth.position.y, s.truth.position.z)
        }),
        line(REFERENCE, Stroke::Dashed, |s| {
            (
                s.reference.position.x,
                s.reference.position.y,
                s.reference.position.z,
            )
        }),
    ]
}

pub(super) fn ned_is_plottable(p: &Ned) -> bool {
    is_plottable(p.0) && is_plottable(p.1) && is_plottable(p.2)
}

pub(super) fn legend(trace: &MissionTrace) -> Vec<LegendEntry> {
    let mut legend = vec![
        LegendEntry::line(REFERENCE_NAME, REFERENCE, Stroke::Dashed),
        LegendEntry::line(TRUTH_NAME, TRUTH, Stroke::Solid),
        LegendEntry::line(NAV_NAME, NAV, Stroke::Faint),
    ];
    if !drawable_pens(trace).is_empty() {
        legend.push(LegendEntry::line(PEN_NAME, PEN, Stroke::Solid));
    }
    legend
}

/// The pens whose outline is a real cylinder; the others are left out of the figure.
pub(super) fn drawable_pens(trace: &MissionTrace) -> Vec<&PenOutline> {
    let real = |p: &&PenOutline| {
        [p.center.0, p.center.1, p.radius_m, p.top_z, p.bottom_z]
            .into_iter()
            .all(is_plottable)
            && p.radius_m > 0.0
    };
    trace.pens.iter().filter(real).collect()
}

/// Points around a pen's rim, (north, east), closed (the last equals the first).
pub(super) fn rim(pen: &PenOutline, points: usize) -> Vec<(f64, f64)> {
    (0..=points)
        .map(|i| {
            let angle = TAU * i as f64 / points as f64;
            (
                pen.center.0 + pen.radius_m * angle.cos(),
                pen.center.1 + pen.radius_m * angle.sin(),
            )
        })
        .collect()
}

/// Every north, east and down value the figure must show: the paths and the pens.
pub(super) fn extents(trace: &MissionTrace, lines: &[PathLine]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut north = Vec::new();
    let mut east = Vec::new();
    let mut down = Vec::new();
    for p in lines
        .iter()
        .flat_map(|l| l.points.iter())
        .filter(|p| ned_is_plottable(p))
    {
        north.push(p.0);
        east.push(p.1);
        down.push(p.2);
    }
    for pen in drawable_pens(trace) {
        north.extend([pen.center.0 - pen.radius_m, pen.center.0 + pen.radius_m]);
        east.extend([pen.center.1 - pen.radius_m, pen.center.1 + pen.radius_m]);
        down.extend([pen.top_z, pen.bottom_z]);
    }
    (north, east, down)
}

//! The mission figures: after a simulated mission, SVG plots of how the controller tracked
//! its reference, for a control engineer to judge at a glance.
//!
//! [`write_figures`] never panics on a trace: samples with NaN or absurd values (beyond 1e9)
//! leave gaps in the lines, a constant series gets a padded axis, and a trace with no
//! samples still gets every figure, each saying "no data".

mod axis;
mod error;
mod errors;
mod metrics;
mod panel;
mod path;
mod path_3d;
mod path_top;
mod style;
mod summary;
mod timeseries;
pub mod trace;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

pub use error::ReportError;
pub use trace::{MissionTrace, PenOutline, TraceSample};

use style::{Area, DrawResult};

/// One figure file: its name, what it shows (for `summary.txt`) and how it is drawn.
struct Figure {
    file: &'static str,
    shows: &'static str,
    draw: fn(&Area<'_>, &MissionTrace) -> DrawResult,
}

const FIGURES: [Figure; 6] = [
    Figure {
        file: "path_3d.svg",
        shows: "3-D path, reference (dashed) vs true (solid) and the navigation estimate, around the pen wireframe; deeper is lower",
        draw: path_3d::draw_path_3d,
    },
    Figure {
        file: "path_top.svg",
        shows: "top view (east right, north up, equal scale) of the same paths and the pen rim",
        draw: path_top::draw_path_top,
    },
    Figure {
        file: "position.svg",
        shows: "north, east and depth over time: reference vs true vs estimate, inspection path shaded",
        draw: timeseries::draw_position,
    },
    Figure {
        file: "attitude.svg",
        shows: "roll, pitch and unwrapped yaw over time in degrees: reference yaw vs true vs estimate",
        draw: timeseries::draw_attitude,
    },
    Figure {
        file: "errors.svg",
        shows: "tracking errors over time: e_x, e_y, e_z (m), their 3-D norm (m) and yaw error (deg, wrapped), inspection path shaded",
        draw: errors::draw_errors,
    },
    Figure {
        file: "errors_normalised.svg",
        shows: "the same errors divided by their on-path RMS (position by that of |e|) on one panel, with the ±1 band",
        draw: errors::draw_errors_normalised,
    },
];

/// The text file written beside the figures.
const SUMMARY_FILE: &str = "summary.txt";

/// Writes every figure into `dir` (created if missing); returns the files written.
///
/// Stops at the first file that cannot be written; the error names it.
pub fn write_figures(trace: &MissionTrace, dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let io_error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| ReportError::Io { path, source }
    };
    std::fs::create_dir_all(dir).map_err(io_error(dir))?;
    let mut written = Vec::with_capacity(FIGURES.len() + 1);
    for figure in &FIGURES {
        let path = dir.join(figure.file);
        style::write_svg(&path, |root| (figure.draw)(root, trace))?;
        written.push(path);
    }
    let path = dir.join(SUMMARY_FILE);
    let listing: Vec<(&str, &str)> = FIGURES.iter().map(|f| (f.file, f.shows)).collect();
    std::fs::write(&path, summary::summary(trace, &listing)).map_err(io_error(&path))?;
    written.push(path);
    Ok(written)
}

//! Tracking errors over time, raw and normalised, with the inspection path shaded.

use plotters::prelude::RGBColor;

use super::axis::{is_plottable, padded_range, union};
use super::metrics::{ErrorScales, on_path_position_error};
use super::panel::{Panel, Series, TimeAxis, draw_panels};
use super::style::{
    self, Area, BAND_SHADE, DrawResult, ERROR_NORM, ERROR_X, ERROR_Y, ERROR_YAW, ERROR_Z,
    LegendEntry, ON_PATH_SHADE, Stroke,
};
use super::timeseries::ON_PATH_NAME;
use super::trace::{MissionTrace, TraceSample};

pub(super) const EX_NAME: &str = "e_x north";
pub(super) const EY_NAME: &str = "e_y east";
pub(super) const EZ_NAME: &str = "e_z down";
pub(super) const NORM_NAME: &str = "|e| 3-D";
pub(super) const YAW_NAME: &str = "yaw error";
pub(super) const BAND_NAME: &str = "±1 band";

/// The normalised panel shows at least this much either side of zero, so the ±1 band
/// always reads as a band.
const NORMALISED_MIN_HALF_SPAN: f64 = 1.5;

/// One error quantity: its name, colour and how to get it from a sample (m or deg).
struct ErrorSignal {
    name: &'static str,
    colour: RGBColor,
    value: fn(&TraceSample) -> f64,
    is_yaw: bool,
}

const SIGNALS: [ErrorSignal; 5] = [
    ErrorSignal {
        name: EX_NAME,
        colour: ERROR_X,
        value: |s| s.position_error().x,
        is_yaw: false,
    },
    ErrorSignal {
        name: EY_NAME,
        colour: ERROR_Y,
        value: |s| s.position_error().y,
        is_yaw: false,
    },
    ErrorSignal {
        name: EZ_NAME,
        colour: ERROR_Z,
        value: |s| s.position_error().z,
        is_yaw: false,
    },
    ErrorSignal {
        name: NORM_NAME,
        colour: ERROR_NORM,
        value: |s| s.position_error_norm(),
        is_yaw: false,
    },
    ErrorSignal {
        name: YAW_NAME,
        colour: ERROR_YAW,
        value: |s| s.yaw_error().to_degrees(),
        is_yaw: true,
    },
];

impl ErrorSignal {
    /// The signal over time, each value divided by `scale`.
    fn series(&self, trace: &MissionTrace, scale: f64) -> Series {
        Series {
            colour: self.colour,
            stroke: Stroke::Solid,
            points: trace
                .samples
                .iter()
                .map(|s| (s.t_s, (self.value)(s) / scale))
                .collect(),
        }
    }
}

/// The legend: a line per signal, then the shaded regions.
fn legend(with_band: bool) -> Vec<LegendEntry> {
    let lines = SIGNALS
        .iter()
        .map(|s| LegendEntry::line(s.name, s.colour, Stroke::Solid));
    let band = with_band.then(|| LegendEntry::swatch(BAND_NAME, BAND_SHADE));
    lines
        .chain(band)
        .chain([LegendEntry::swatch(ON_PATH_NAME, ON_PATH_SHADE)])
        .collect()
}

/// `errors.svg`: position error components, their 3-D norm and the yaw error over time.
pub(super) fn draw_errors(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let [ex, ey, ez, norm, yaw] = &SIGNALS;
    let stats = match on_path_position_error(trace) {
        Some(s) => format!(
            "on-path |e|: RMS {:.3} m, max {:.3} m (on-path samples: {})",
            s.rms, s.max, s.samples
        ),
        None => "no on-path samples".to_string(),
    };
    let area = style::header(
        root,
        "Tracking errors (true - reference)",
        &[&stats, &trace.title],
        &legend(false),
    )?;
    let zeroed = |panel: Panel| Panel {
        zero_line: true,
        ..panel
    };
    let panels = [
        zeroed(Panel::new(
            "position error (m)",
            0.1,
            [ex, ey, ez].map(|s| s.series(trace, 1.0)).to_vec(),
        )),
        Panel::new("|e| 3-D (m)", 0.1, vec![norm.series(trace, 1.0)]),
        zeroed(Panel::new(
            "yaw error (deg)",
            2.0,
            vec![yaw.series(trace, 1.0)],
        )),
    ];
    draw_panels(&area, TimeAxis::of(trace).as_ref(), &panels)
}

/// `errors_normalised.svg`: every error divided by its scale on one panel, with the ±1 band.
pub(super) fn draw_errors_normalised(root: &Area<'_>, trace: &MissionTrace) -> DrawResult {
    let scales = ErrorScales::of(trace);
    let series: Vec<Series> = SIGNALS
        .iter()
        .map(|s| {
            s.series(
                trace,
                if s.is_yaw {
                    scales.yaw_deg
                } else {
                    scales.position_m
                },
            )
        })
        .collect();
    let (y_range, clipped) = normalised_range(trace, &series);
    let mut notes = vec![scales.describe()];
    if clipped {
        notes.push(
            "values beyond the axis (off the inspection path) are drawn on its edge".to_string(),
        );
    }
    notes.push(trace.title.clone());
    let notes: Vec<&str> = notes.iter().map(String::as_str).collect();
    let area = style::header(root, "Normalised tracking errors", &notes, &legend(true))?;
    let panel = Panel {
        zero_line: true,
        band: Some(1.0),
        y_range,
        ..Panel::new("error / scale (-)", 0.0, series)
    };
    draw_panels(&area, TimeAxis::of(trace).as_ref(), &[panel])
}

/// The y range of the normalised panel: what the on-path samples need (all samples when
/// none is on the path), at least ±1.5; and whether some value falls outside it. Transits
/// can err by many scales, and letting them set the axis would flatten the ±1 band that
/// the figure is for.
fn normalised_range(
    trace: &MissionTrace,
    series: &[Series],
) -> (Option<std::ops::Range<f64>>, bool) {
    let any_on_path = trace.samples.iter().any(|s| s.on_path);
    let shown = |i: usize| !any_on_path || trace.samples.get(i).is_some_and(|s| s.on_path);
    let values = || {
        series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1).enumerate())
    };
    let kept = values().filter(|(i, _)| shown(*i)).map(|(_, v)| v);
    let floor = -NORMALISED_MIN_HALF_SPAN..NORMALISED_MIN_HALF_SPAN;
    let range = padded_range(kept, 0.0).map_or(floor.clone(), |r| union(r, floor));
    let clipped = values().any(|(_, v)| is_plottable(v) && !range.contains(&v));
    (Some(range), clipped)
}

//! Turning trace numbers into something plotters can draw. plotters needs finite, non-empty
//! ranges, and a trace may hold NaN, a constant series, a single sample or a corrupt value.

use std::ops::Range;

use aquachat_runtime::msg::wrap_angle;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;

/// Values beyond this (m, deg, s) are no pose a vehicle had: they are treated as gaps, so one
/// corrupt sample neither squashes the axis nor makes its span infinite.
const PLOTTABLE_LIMIT: f64 = 1e9;

/// Whether `v` can be put on an axis.
pub(super) fn is_plottable(v: f64) -> bool {
    v.is_finite() && v.abs() <= PLOTTABLE_LIMIT
}

/// The range covering every plottable value, padded by 5% each side and widened to at least
/// `min_span` (so a constant series gets an axis); None when no value is plottable.
pub(super) fn padded_range(
    values: impl IntoIterator<Item = f64>,
    min_span: f64,
) -> Option<Range<f64>> {
    let (lo, hi) = values.into_iter().filter(|v| is_plottable(*v)).fold(
        None,
        |acc: Option<(f64, f64)>, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        },
    )?;
    let pad = 0.05 * (hi - lo);
    let (lo, hi) = (lo - pad, hi + pad);
    let missing = min_span - (hi - lo);
    if missing > 0.0 {
        Some(lo - missing / 2.0..hi + missing / 2.0)
    } else {
        Some(lo..hi)
    }
}

/// The smallest range holding both.
pub(super) fn union(a: Range<f64>, b: Range<f64>) -> Range<f64> {
    a.start.min(b.start)..a.end.max(b.end)
}

/// Widens `range` about its centre to `span`, if it is narrower.
pub(super) fn widen_to(range: Range<f64>, span: f64) -> Range<f64> {
    let missing = span - (range.end - range.start);
    if missing > 0.0 {
        range.start - missing / 2.0..range.end + missing / 2.0
    } else {
        range
    }
}

/// The runs of consecutive points that `keep` accepts: a NaN sample breaks a line in two
/// rather than drawing a stroke to wherever plotters maps NaN.
pub(super) fn runs<P>(points: &[P], keep: impl Fn(&P) -> bool) -> impl Iterator<Item = &[P]> {
    points
        .split(move |p| !keep(p))
        .filter(|run| !run.is_empty())
}

/// Whether a 2-D point can be drawn.
pub(super) fn point_is_plottable(p: &(f64, f64)) -> bool {
    is_plottable(p.0) && is_plottable(p.1)
}

/// Angles (rad) as a continuous series in degrees, so a heading passing south does not jump
/// by 360. The first angle is shifted by whole turns to lie within 180 of `anchor_deg`, so
/// two headings unwrapped separately start together. A NaN stays a NaN (a gap) and the
/// series continues from the last good angle.
pub(super) fn unwrap_degrees(
    angles_rad: impl IntoIterator<Item = f64>,
    anchor_deg: Option<f64>,
) -> Vec<f64> {
    let mut previous: Option<f64> = None;
    angles_rad
        .into_iter()
        .map(|angle| {
            if !is_plottable(angle) {
                return f64::NAN;
            }
            let unwrapped = match previous {
                Some(prev) => prev + wrap_angle(angle - prev.to_radians()).to_degrees(),
                None => match anchor_deg.filter(|a| is_plottable(*a)) {
                    Some(anchor) => anchor + wrap_angle(angle - anchor.to_radians()).to_degrees(),
                    None => angle.to_degrees(),
                },
            };
            previous = Some(unwrapped);
            unwrapped
        })
        .collect()
}

/// The decimals the tick labels plotters puts on `range` need, when asked for at most
/// `labels` of them: enough to tell neighbours apart, no more.
pub(super) fn tick_decimals(range: &Range<f64>, labels: usize) -> usize {
    let ticks = RangedCoordf64::from(range.clone()).key_points(labels);
    let step = ticks
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if !(step.is_finite() && step > 0.0) {
        return 2;
    }
    // The steps are 1, 2 or 5 times a power of ten; the epsilon keeps 1.0 at 0 decimals.
    (-step.log10() - 1e-9).ceil().clamp(0.0, 6.0) as usize
}

/// Tick text with `decimals` decimals, never "-0".
pub(super) fn tick_label(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn padded_range_ignores_nan_and_pads_a_constant_series() {
        let range = padded_range([2.0, f64::NAN, 2.0], 1.0).expect("one value is plottable");
        assert!((range.start - 1.5).abs() < 1e-12 && (range.end - 2.5).abs() < 1e-12);
        assert!(padded_range([f64::NAN, f64::INFINITY, 1e300], 1.0).is_none());
    }

    #[test]
    fn runs_split_at_nan() {
        let points = [(0.0, 1.0), (1.0, f64::NAN), (2.0, 1.0), (3.0, 1.0)];
        let lengths: Vec<usize> = runs(&points, point_is_plottable).map(<[_]>::len).collect();
        assert_eq!(lengths, vec![1, 2]);
    }

    #[test]
    fn unwrap_passes_south_without_jumping_and_starts_near_the_anchor() {
        let angles = [170f64, -170.0, -150.0].map(f64::to_radians);
        let unwrapped = unwrap_degrees(angles, None);
        assert!((unwrapped[1] - 190.0).abs() < 1e-9 && (unwrapped[2] - 210.0).abs() < 1e-9);
        let near = unwrap_degrees([-179f64.to_radians()], Some(540.0));
        assert!((near[0] - 541.0).abs() < 1e-9);
    }

    #[test]
    fn tick_labels_drop_negative_zero() {
        assert_eq!(tick_label(-0.0001, 1), "0.0");
        assert_eq!(tick_label(-1.25, 2), "-1.25");
    }

    #[test]
    fn tick_decimals_follow_the_tick_step() {
        assert_eq!(tick_decimals(&(0.0..100.0), 5), 0);
        assert_eq!(tick_decimals(&(1.6..3.4), 5), 1);
        assert_eq!(tick_decimals(&(-0.12..0.13), 5), 2);
    }
}

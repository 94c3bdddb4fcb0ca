//! The numbers the error figures and the summary quote: on-path error statistics and the
//! scales of the normalised errors.

use super::axis::is_plottable;
use super::trace::MissionTrace;

/// Position scale when the on-path error is zero (or there is no on-path sample), m.
const POSITION_SCALE_FALLBACK_M: f64 = 0.1;
/// Yaw scale when the on-path yaw error is zero (or there is none), deg.
const YAW_SCALE_FALLBACK_DEG: f64 = 1.0;
/// RMS values below these count as zero: a perfect simulation leaves rounding noise, and
/// dividing by it would blow every other error up to nonsense.
const POSITION_ZERO_M: f64 = 1e-3;
const YAW_ZERO_DEG: f64 = 1e-2;

/// RMS and largest magnitude of a set of values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ErrorStats {
    pub rms: f64,
    pub max: f64,
    pub samples: usize,
}

impl ErrorStats {
    /// Over the plottable values; None when there is none.
    fn of(values: impl IntoIterator<Item = f64>) -> Option<Self> {
        let (mut sum_sq, mut max, mut samples) = (0.0, 0.0f64, 0usize);
        for v in values.into_iter().filter(|v| is_plottable(*v)) {
            sum_sq += v * v;
            max = max.max(v.abs());
            samples += 1;
        }
        (samples > 0).then(|| ErrorStats {
            rms: (sum_sq / samples as f64).sqrt(),
            max,
            samples,
        })
    }
}

/// Statistics of the 3-D position error norm over the on-path samples, m.
pub(super) fn on_path_position_error(trace: &MissionTrace) -> Option<ErrorStats> {
    let on_path = trace.samples.iter().filter(|s| s.on_path);
    ErrorStats::of(on_path.map(|s| s.position_error_norm()))
}

/// Statistics of the wrapped yaw error over the on-path samples, deg.
pub(super) fn on_path_yaw_error(trace: &MissionTrace) -> Option<ErrorStats> {
    let on_path = trace.samples.iter().filter(|s| s.on_path);
    ErrorStats::of(on_path.map(|s| s.yaw_error().to_degrees()))
}

/// What the normalised errors are divided by, and whether each scale is the measured RMS
/// (true) or the fallback.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ErrorScales {
    pub position_m: f64,
    pub position_is_rms: bool,
    pub yaw_deg: f64,
    pub yaw_is_rms: bool,
}

impl ErrorScales {
    pub(super) fn of(trace: &MissionTrace) -> Self {
        let usable =
            |stats: Option<ErrorStats>, zero: f64| stats.map(|s| s.rms).filter(|rms| *rms >= zero);
        let position = usable(on_path_position_error(trace), POSITION_ZERO_M);
        let yaw = usable(on_path_yaw_error(trace), YAW_ZERO_DEG);
        ErrorScales {
            position_m: position.unwrap_or(POSITION_SCALE_FALLBACK_M),
            position_is_rms: position.is_some(),
            yaw_deg: yaw.unwrap_or(YAW_SCALE_FALLBACK_DEG),
            yaw_is_rms: yaw.is_some(),
        }
    }

    /// One line saying what the scales are and where they come from.
    pub(super) fn describe(&self) -> String {
        let basis = |is_rms, what| {
            if is_rms {
                format!("on-path RMS of {what}")
            } else {
                "fallback: on-path error zero or absent".to_string()
            }
        };
        format!(
            "scales: position {:.3} m ({}), yaw {:.2} deg ({})",
            self.position_m,
            basis(self.position_is_rms, "|e|"),
            self.yaw_deg,
            basis(self.yaw_is_rms, "yaw error"),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_skip_nan_and_take_magnitudes() {
        let stats = ErrorStats::of([3.0, f64::NAN, -4.0]).expect("two values");
        assert_eq!(stats.samples, 2);
        assert_eq!(stats.max, 4.0);
        assert!((stats.rms - 12.5f64.sqrt()).abs() < 1e-12);
        assert!(ErrorStats::of([f64::NAN]).is_none());
    }

    #[test]
    fn scales_fall_back_without_on_path_samples() {
        let scales = ErrorScales::of(&MissionTrace::default());
        assert_eq!(scales.position_m, POSITION_SCALE_FALLBACK_M);
        assert_eq!(scales.yaw_deg, YAW_SCALE_FALLBACK_DEG);
        assert!(!scales.position_is_rms && !scales.yaw_is_rms);
    }
}

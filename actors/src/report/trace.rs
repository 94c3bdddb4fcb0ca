//! What a mission leaves behind for the figures: one sample per controller tick.

use aquachat_runtime::msg::{NavState, Pose, Position, wrap_angle};

/// One sample of a mission, taken at the controller's feedback rate (about 10 Hz).
#[derive(Debug, Clone, PartialEq)]
pub struct TraceSample {
    /// Mission time, s.
    pub t_s: f64,
    /// Where the controller wanted the vehicle (NED m, yaw rad).
    pub reference: Pose,
    /// True while on the inspection path (not transiting).
    pub on_path: bool,
    /// The true state (simulation): position NED m, attitude roll/pitch/yaw rad.
    pub truth: NavState,
    /// The navigation estimate the controller used.
    pub nav: NavState,
    /// Index of the plan action running, if any.
    pub action: Option<usize>,
}

/// A whole mission: its samples in time order, a title (e.g. the command) and the pens flown
/// around.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MissionTrace {
    pub samples: Vec<TraceSample>,
    pub title: String,
    pub pens: Vec<PenOutline>,
}

/// What to draw of a pen: a vertical cylinder (centre x,y, radius, depth from top_z to
/// bottom_z).
#[derive(Debug, Clone, PartialEq)]
pub struct PenOutline {
    pub id: String,
    pub center: (f64, f64),
    pub radius_m: f64,
    pub top_z: f64,
    pub bottom_z: f64,
}

impl TraceSample {
    /// Tracking error, true minus reference, NED m.
    pub fn position_error(&self) -> Position {
        let (truth, reference) = (self.truth.position, self.reference.position);
        Position::new(
            truth.x - reference.x,
            truth.y - reference.y,
            truth.z - reference.z,
        )
    }

    /// Length of [`Self::position_error`], m.
    pub fn position_error_norm(&self) -> f64 {
        self.truth.position.distance(&self.reference.position)
    }

    /// Heading error, true minus reference, wrapped to (-pi, pi], rad.
    pub fn yaw_error(&self) -> f64 {
        wrap_angle(self.truth.attitude.yaw - self.reference.yaw)
    }
}

impl MissionTrace {
    /// The time spans (start s, end s) spent on the inspection path. A sample is taken to
    /// hold until the next one, so a lone on-path sample still shows as a span.
    pub fn on_path_spans(&self) -> Vec<(f64, f64)> {
        let mut spans: Vec<(f64, f64)> = Vec::new();
        for (i, sample) in self.samples.iter().enumerate() {
            if !sample.on_path || !sample.t_s.is_finite() {
                continue;
            }
            let end = self
                .samples
                .get(i + 1)
                .map(|next| next.t_s)
                .filter(|t| t.is_finite() && *t >= sample.t_s)
                .unwrap_or(sample.t_s);
            match spans.last_mut() {
                Some(last) if last.1 == sample.t_s => last.1 = end,
                _ => spans.push((sample.t_s, end)),
            }
        }
        spans
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t_s: f64, on_path: bool) -> TraceSample {
        TraceSample {
            t_s,
            reference: Pose::default(),
            on_path,
            truth: NavState::default(),
            nav: NavState::default(),
            action: None,
        }
    }

    #[test]
    fn on_path_spans_merge_consecutive_samples_and_hold_to_the_next() {
        let trace = MissionTrace {
            samples: vec![
                sample(0.0, false),
                sample(1.0, true),
                sample(2.0, true),
                sample(3.0, false),
                sample(4.0, true),
            ],
            ..MissionTrace::default()
        };
        assert_eq!(trace.on_path_spans(), vec![(1.0, 3.0), (4.0, 4.0)]);
    }

    #[test]
    fn yaw_error_wraps_across_north() {
        let mut s = sample(0.0, true);
        s.reference.yaw = 179f64.to_radians();
        s.truth.attitude.yaw = -179f64.to_radians();
        assert!((s.yaw_error().to_degrees() - 2.0).abs() < 1e-9);
    }
}

//! Tracking statistics, judged on the true state: plain code, fed by the monitor actor.

use aquachat_runtime::msg::{Position, Tracking};

/// Accumulates how well the vehicle followed its reference.
#[derive(Debug, Clone, Default)]
pub struct TrackingStats {
    cross_sq: f64,
    cross_max: f64,
    reference_sq: f64,
    samples: u64,
    move_to_error_m: Option<f64>,
    move_to_overshoot_m: Option<f64>,
    approach: Approach,
}

/// The `move_to` in progress: the last direction the reference moved in, and how far the
/// vehicle has gone past the target along it since the reference stopped.
#[derive(Debug, Clone, Default)]
struct Approach {
    direction: Option<[f64; 3]>,
    overshoot_m: f64,
}

fn sub(a: &Position, b: &Position) -> [f64; 3] {
    [a.x - b.x, a.y - b.y, a.z - b.z]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn is_zero(v: [f64; 3]) -> bool {
    dot(v, v) < 1e-18
}

impl TrackingStats {
    /// A sample on an inspection path: `tangent` is the path's direction of travel. The
    /// cross-track error is the part of the error across it; a standing reference counts
    /// whole.
    pub fn on_path(&mut self, truth: &Position, reference: &Position, tangent: [f64; 3]) {
        let e = sub(truth, reference);
        let total = dot(e, e).sqrt();
        if !total.is_finite() {
            return;
        }
        let cross = if is_zero(tangent) {
            total
        } else {
            let along = dot(e, tangent);
            (total * total - along * along).max(0.0).sqrt()
        };
        self.cross_sq += cross * cross;
        self.cross_max = self.cross_max.max(cross);
        self.reference_sq += total * total;
        self.samples += 1;
    }

    /// A sample during a `move_to`.
    pub fn moving(&mut self, truth: &Position, reference: &Position, tangent: [f64; 3]) {
        if !is_zero(tangent) {
            self.approach.direction = Some(tangent);
            self.approach.overshoot_m = 0.0;
        } else if let Some(d) = self.approach.direction {
            let past = dot(sub(truth, reference), d);
            if past.is_finite() {
                self.approach.overshoot_m = self.approach.overshoot_m.max(past);
            }
        }
    }

    /// A `move_to` ended with the vehicle at `truth` and the target at `target`.
    pub fn move_to_done(&mut self, truth: &Position, target: &Position) {
        self.move_to_error_m = Some(truth.distance(target));
        self.move_to_overshoot_m = Some(self.approach.overshoot_m.max(0.0));
        self.approach = Approach::default();
    }

    /// The figures.
    pub fn tracking(&self) -> Tracking {
        let rms = |sq: f64| {
            if self.samples > 0 {
                (sq / self.samples as f64).sqrt()
            } else {
                0.0
            }
        };
        Tracking {
            rms_m: rms(self.cross_sq),
            max_m: self.cross_max,
            reference_rms_m: rms(self.reference_sq),
            move_to_error_m: self.move_to_error_m,
            move_to_overshoot_m: self.move_to_overshoot_m,
            samples: self.samples,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_track_ignores_lag_along_the_path() {
        let mut t = TrackingStats::default();
        let r = Position::new(0.0, 0.0, 1.0);
        // 0.3 m behind and 0.1 m to the side of a reference moving north.
        t.on_path(&Position::new(-0.3, 0.1, 1.0), &r, [1.0, 0.0, 0.0]);
        let f = t.tracking();
        assert!((f.rms_m - 0.1).abs() < 1e-12);
        assert!((f.reference_rms_m - 0.1f64.hypot(0.3)).abs() < 1e-12);
        t.on_path(&Position::new(0.0, f64::NAN, 1.0), &r, [1.0, 0.0, 0.0]);
        assert_eq!(t.tracking().samples, 1);
    }

    #[test]
    fn overshoot_is_measured_past_the_target_along_the_approach() {
        let mut t = TrackingStats::default();
        let target = Position::new(10.0, 0.0, 2.0);
        t.moving(
            &Position::new(5.0, 0.0, 2.0),
            &Position::new(6.0, 0.0, 2.0),
            [1.0, 0.0, 0.0],
        );
        for x in [9.8, 10.15, 10.2, 10.05, 10.0] {
            t.moving(&Position::new(x, 0.03, 2.0), &target, [0.0; 3]);
        }
        t.move_to_done(&Position::new(10.0, 0.03, 2.0), &target);
        let f = t.tracking();
        assert!((f.move_to_overshoot_m.unwrap() - 0.2).abs() < 1e-9);
        assert!((f.move_to_error_m.unwrap() - 0.03).abs() < 1e-9);
    }
}

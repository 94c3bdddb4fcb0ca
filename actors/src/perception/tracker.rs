//! Which pose the camera looks from: the true one where the vehicle is simulated (the camera
//! sees where the vehicle really is), else the navigation estimate; never a stale one.

use aquachat_runtime::msg::{NavState, Position};

use super::pose::VehiclePose;

/// A pose and the clock time it arrived.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Fix {
    pose: VehiclePose,
    received_s: f64,
}

/// The newest true and estimated poses.
#[derive(Debug, Clone, Default)]
pub struct PoseTracker {
    truth: Option<Fix>,
    nav: Option<Fix>,
}

impl PoseTracker {
    /// Nothing heard yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// A `sim/truth` message arrived at `now_s`; one with a non-finite number is ignored.
    pub fn truth(&mut self, msg: &NavState, now_s: f64) {
        if let Some(pose) = VehiclePose::from_nav(msg) {
            self.truth = Some(Fix {
                pose,
                received_s: now_s,
            });
        }
    }

    /// A `nav/state` message arrived at `now_s`; one with a non-finite number is ignored.
    pub fn nav(&mut self, msg: &NavState, now_s: f64) {
        if let Some(pose) = VehiclePose::from_nav(msg) {
            self.nav = Some(Fix {
                pose,
                received_s: now_s,
            });
        }
    }

    /// True once any usable pose has arrived.
    pub fn has_any(&self) -> bool {
        self.truth.is_some() || self.nav.is_some()
    }

    fn fresh(fix: Option<Fix>, now_s: f64, max_age_s: f64) -> Option<VehiclePose> {
        fix.filter(|f| now_s - f.received_s <= max_age_s)
            .map(|f| f.pose)
    }

    /// The pose to look from: the true pose if fresh, else the estimate if fresh.
    pub fn current(&self, now_s: f64, max_age_s: f64) -> Option<VehiclePose> {
        Self::fresh(self.truth, now_s, max_age_s).or(Self::fresh(self.nav, now_s, max_age_s))
    }

    /// Where the vehicle believes it is minus where it is, when both are fresh; else zero.
    pub fn nav_error(&self, now_s: f64, max_age_s: f64) -> Position {
        match (
            Self::fresh(self.truth, now_s, max_age_s),
            Self::fresh(self.nav, now_s, max_age_s),
        ) {
            (Some(t), Some(n)) => Position::new(
                n.position.x - t.position.x,
                n.position.y - t.position.y,
                n.position.z - t.position.z,
            ),
            _ => Position::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64) -> NavState {
        NavState {
            position: Position::new(x, 0.0, 1.0),
            ..NavState::default()
        }
    }

    #[test]
    fn truth_wins_while_fresh_then_the_estimate() {
        let mut t = PoseTracker::new();
        assert!(t.current(0.0, 1.0).is_none());
        t.nav(&at(1.0), 0.0);
        assert_eq!(t.current(0.0, 1.0).map(|p| p.position.x), Some(1.0));
        t.truth(&at(1.2), 0.0);
        assert_eq!(t.current(0.5, 1.0).map(|p| p.position.x), Some(1.2));
        assert!((t.nav_error(0.5, 1.0).x + 0.2).abs() < 1e-12);
        t.nav(&at(2.0), 1.5);
        assert_eq!(
            t.current(1.6, 1.0).map(|p| p.position.x),
            Some(2.0),
            "truth went stale"
        );
        assert_eq!(t.nav_error(1.6, 1.0), Position::default());
        assert!(t.current(5.0, 1.0).is_none(), "everything stale");
    }

    #[test]
    fn a_nan_pose_is_ignored() {
        let mut t = PoseTracker::new();
        t.truth(&at(1.0), 0.0);
        t.truth(&at(f64::NAN), 0.1);
        assert_eq!(t.current(0.2, 1.0).map(|p| p.position.x), Some(1.0));
    }
}

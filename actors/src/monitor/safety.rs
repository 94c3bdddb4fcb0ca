//! How close the vehicle came to the site's limits: plain code, fed by the monitor actor with
//! every true state.

use aquachat_runtime::msg::{Position, Safety};
use aquachat_runtime::plan::{LIMIT_SLACK_M, OperatorLimits};
use aquachat_runtime::site::Site;

/// Depth margin above and below a net within which it counts (as the controller's guard).
const LEVEL_MARGIN_M: f64 = 0.5;

/// Accumulates [`Safety`] over a mission.
#[derive(Debug, Clone, Default)]
pub struct SafetyWatch {
    figures: Safety,
}

impl SafetyWatch {
    /// One true position.
    pub fn add(&mut self, p: &Position, site: &Site) {
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return;
        }
        let f = &mut self.figures;
        f.max_depth_m = f.max_depth_m.max(p.z);
        for pen in &site.world.pens {
            let (top, bottom) = pen.depth_range();
            if p.z >= top - LEVEL_MARGIN_M && p.z <= bottom + LEVEL_MARGIN_M {
                let d = pen.distance_to_net(p);
                f.closest_net_m = Some(f.closest_net_m.map_or(d, |c| c.min(d)));
            }
        }
        if let Some(fence) = &site.limits.geofence
            && !fence.contains(p)
        {
            f.left_geofence = true;
        }
        let l = &site.limits;
        f.limit_crossed = f.left_geofence
            || f.max_depth_m > l.max_depth_m
            || f.closest_net_m.is_some_and(|c| c < l.min_standoff_m);
    }

    /// One depth, from a vehicle that does not know where it is north and east: only the
    /// depth can be judged (how close it came to a net is not known, and not guessed).
    pub fn add_depth(&mut self, z: f64, site: &Site) {
        if !z.is_finite() {
            return;
        }
        let f = &mut self.figures;
        f.max_depth_m = f.max_depth_m.max(z);
        f.limit_crossed |= f.max_depth_m > site.limits.max_depth_m;
    }

    /// The figures so far.
    pub fn safety(&self) -> Safety {
        self.figures
    }

    /// The figures so far, with the depth limit the operator set for the plan judged too.
    pub fn safety_within(&self, limits: &OperatorLimits) -> Safety {
        let mut f = self.figures;
        f.operator_limit_crossed = limits
            .max_depth_m
            .is_some_and(|m| f.max_depth_m > m + LIMIT_SLACK_M);
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;

    #[test]
    fn closest_approach_depth_and_a_crossed_limit() {
        let site = paper_site();
        let mut w = SafetyWatch::default();
        w.add(&Position::new(5.0, 0.0, 2.0), &site);
        assert!((w.safety().closest_net_m.unwrap() - 2.5).abs() < 1e-12);
        assert!(!w.safety().limit_crossed);
        // Far below the net it does not count as close to it.
        w.add(&Position::new(2.7, 0.0, 9.0), &site);
        assert!((w.safety().closest_net_m.unwrap() - 2.5).abs() < 1e-12);
        assert_eq!(w.safety().max_depth_m, 9.0);
        w.add(&Position::new(2.8, 0.0, 2.0), &site);
        assert!(
            w.safety().limit_crossed,
            "0.3 m from the net, closer than 0.5 m"
        );
    }

    #[test]
    fn without_a_position_only_the_depth_is_judged() {
        let site = paper_site();
        let mut w = SafetyWatch::default();
        // At the pen's centre by its numbers: a vehicle that reports no position.
        w.add_depth(3.0, &site);
        let s = w.safety();
        assert_eq!(
            (s.max_depth_m, s.closest_net_m, s.limit_crossed),
            (3.0, None, false)
        );
        w.add_depth(25.0, &site);
        assert!(w.safety().limit_crossed, "deeper than the site's 20 m");
    }

    #[test]
    fn the_operators_depth_limit_is_judged_on_the_deepest_point() {
        let site = paper_site();
        let mut w = SafetyWatch::default();
        w.add(&Position::new(5.0, 0.0, 2.9), &site);
        let above = |m: f64| OperatorLimits {
            max_depth_m: Some(m),
            ..OperatorLimits::default()
        };
        assert!(!w.safety_within(&above(3.0)).operator_limit_crossed);
        assert!(
            !w.safety_within(&above(2.86)).operator_limit_crossed,
            "within the slack"
        );
        assert!(w.safety_within(&above(2.5)).operator_limit_crossed);
        assert!(
            !w.safety_within(&OperatorLimits::default())
                .operator_limit_crossed,
            "no limit, nothing to cross"
        );
        assert!(
            !w.safety_within(&above(2.5)).limit_crossed,
            "the site's limits hold"
        );
    }
}

//! Water visibility: what it is now, and when it is too poor to see the net from where the
//! vehicle is.
//!
//! Visibility is the world's `water.visibility_m`, or the perception config's override, then
//! changed over time by a schedule of `(from_s, visibility_m)` steps (for demonstrations of
//! the low-visibility replan). The watch raises one warning per drop: low when
//! `V < d + margin` (`d` the vehicle's distance to the nearest net), armed again only when
//! `V >= d + margin + hysteresis`, and judged only while the vehicle is within `within_m` of a
//! net, so an approach from afar raises nothing.

use aquachat_runtime::msg::Position;
use aquachat_runtime::site::World;
use serde::Deserialize;

/// One step of the visibility schedule.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisibilityChange {
    /// From this clock time on, s ...
    pub from_s: f64,
    /// ... the visibility is this, m.
    pub visibility_m: f64,
}

/// Visibility over time.
#[derive(Debug, Clone, PartialEq)]
pub struct VisibilitySchedule {
    initial_m: f64,
    /// Sorted by time.
    changes: Vec<VisibilityChange>,
}

impl VisibilitySchedule {
    /// `initial_m` until the first of `changes`.
    pub fn new(initial_m: f64, changes: &[VisibilityChange]) -> Self {
        let mut changes = changes.to_vec();
        changes.sort_by(|a, b| a.from_s.total_cmp(&b.from_s));
        Self { initial_m, changes }
    }

    /// The visibility at clock time `t_s`, m.
    pub fn at(&self, t_s: f64) -> f64 {
        self.changes
            .iter()
            .take_while(|c| c.from_s <= t_s)
            .last()
            .map_or(self.initial_m, |c| c.visibility_m)
    }
}

/// `[perception.low_visibility]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LowVisibilityConfig {
    /// Visibility must exceed the distance to the net by this much to see it well, m.
    pub margin_m: f64,
    /// After a warning, the visibility must exceed distance + margin by this much again
    /// before another warning, m.
    pub hysteresis_m: f64,
    /// Judge only while the vehicle is within this distance of a net, m.
    pub within_m: f64,
}

impl Default for LowVisibilityConfig {
    fn default() -> Self {
        Self {
            margin_m: 1.0,
            hysteresis_m: 0.5,
            within_m: 5.0,
        }
    }
}

/// Low-visibility detection with hysteresis.
#[derive(Debug, Clone)]
pub struct LowVisibilityWatch {
    cfg: LowVisibilityConfig,
    low: bool,
}

impl LowVisibilityWatch {
    /// A watch that has raised nothing.
    pub fn new(cfg: LowVisibilityConfig) -> Self {
        Self { cfg, low: false }
    }

    /// Feeds the visibility and the distance to the nearest net (`None`: no net near);
    /// returns the visibility when it has just become too poor.
    pub fn update(&mut self, visibility_m: f64, distance_to_net_m: Option<f64>) -> Option<f64> {
        let d = distance_to_net_m.filter(|d| d.is_finite() && *d <= self.cfg.within_m)?;
        let needed = d + self.cfg.margin_m;
        if self.low {
            if visibility_m >= needed + self.cfg.hysteresis_m {
                self.low = false;
            }
            None
        } else if visibility_m < needed {
            self.low = true;
            Some(visibility_m)
        } else {
            None
        }
    }
}

/// Horizontal distance from `p` to the nearest net whose depth range (give or take a metre)
/// holds `p`, m; `None` when no net is level with it.
pub fn distance_to_nearest_net(world: &World, p: &Position) -> Option<f64> {
    world
        .pens
        .iter()
        .filter(|pen| {
            let (top, bottom) = pen.depth_range();
            p.z >= top - 1.0 && p.z <= bottom + 1.0
        })
        .map(|pen| pen.distance_to_net(p).abs())
        .min_by(f64::total_cmp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_schedule_steps_at_its_times() {
        let changes = [
            VisibilityChange {
                from_s: 100.0,
                visibility_m: 1.5,
            },
            VisibilityChange {
                from_s: 50.0,
                visibility_m: 4.0,
            },
        ];
        let s = VisibilitySchedule::new(8.0, &changes);
        assert_eq!(s.at(0.0), 8.0);
        assert_eq!(s.at(50.0), 4.0);
        assert_eq!(s.at(99.9), 4.0);
        assert_eq!(s.at(1e6), 1.5);
    }

    #[test]
    fn low_visibility_fires_once_per_drop() {
        let mut w = LowVisibilityWatch::new(LowVisibilityConfig::default());
        let at_2m = Some(2.0);
        let fired: Vec<_> = [8.0, 3.5, 2.5, 2.0, 3.2, 2.4, 3.6, 2.9]
            .into_iter()
            .filter_map(|v| w.update(v, at_2m))
            .collect();
        // 2.5 < 3 fires; 3.2 is not 0.5 above 3, so 2.4 stays quiet; 3.6 re-arms; 2.9 fires.
        assert_eq!(fired, vec![2.5, 2.9]);
    }

    #[test]
    fn low_visibility_is_judged_near_a_net_only() {
        let mut w = LowVisibilityWatch::new(LowVisibilityConfig::default());
        assert_eq!(w.update(3.0, Some(12.0)), None, "far out on the approach");
        assert_eq!(w.update(3.0, None), None);
        assert_eq!(
            w.update(3.0, Some(2.5)),
            Some(3.0),
            "at the net it cannot see it"
        );
    }
}

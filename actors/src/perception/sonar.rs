//! The forward-looking sonar: finds the world's obstacles ahead, each reported once.
//!
//! An obstacle (a sphere) is in the beam when its nearest surface is within range and some of
//! it lies inside the fan: its centre's angles off the sonar's axis, less its angular radius
//! `asin(r / distance)`, are within the half-angles. Sound does not care about turbidity, so
//! the range is not limited by the visibility.

use aquachat_runtime::site::Obstacle;
use serde::Deserialize;

use super::pose::{FieldOfView, VehiclePose};

/// `[perception.sonar]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SonarConfig {
    /// Look for obstacles at all.
    pub enabled: bool,
    /// Range, m.
    pub range_m: f64,
    /// Horizontal field of view (the fan's width), degrees.
    pub hfov_deg: f64,
    /// Vertical field of view (the fan's thickness), degrees.
    pub vfov_deg: f64,
}

impl Default for SonarConfig {
    fn default() -> Self {
        // A multibeam imaging sonar of the Oculus M750d class on its low-frequency setting,
        // at a range that leaves time to stop.
        Self {
            enabled: true,
            range_m: 15.0,
            hfov_deg: 90.0,
            vfov_deg: 20.0,
        }
    }
}

/// True when `obstacle` is in the beam of a sonar with `fov` and `range_m` at `pose`.
pub fn in_beam(fov: &FieldOfView, range_m: f64, pose: &VehiclePose, obstacle: &Obstacle) -> bool {
    let centre_distance = pose.position.distance(&obstacle.position);
    let radius = obstacle.radius_m.max(0.0);
    if centre_distance <= radius {
        // The vehicle is inside it: hard to miss.
        return true;
    }
    if centre_distance - radius > range_m {
        return false;
    }
    let angular_radius = (radius / centre_distance).asin();
    fov.contains(pose.to_body(&obstacle.position), angular_radius)
}

/// Finds obstacles, each once.
#[derive(Debug, Clone)]
pub struct Sonar {
    fov: FieldOfView,
    range_m: f64,
    obstacles: Vec<Obstacle>,
    reported: Vec<bool>,
}

impl Sonar {
    /// A sonar looking for `obstacles`.
    pub fn new(cfg: &SonarConfig, obstacles: &[Obstacle]) -> Self {
        // An obstacle with a NaN in it can never be found rather than found everywhere.
        let usable = |o: &Obstacle| {
            [o.position.x, o.position.y, o.position.z, o.radius_m]
                .iter()
                .all(|v| v.is_finite())
        };
        let reported = obstacles
            .iter()
            .map(|o| !cfg.enabled || !usable(o))
            .collect();
        Self {
            fov: FieldOfView::from_deg(cfg.hfov_deg, cfg.vfov_deg),
            range_m: cfg.range_m,
            obstacles: obstacles.to_vec(),
            reported,
        }
    }

    /// One ping from `pose`: the obstacles in the beam for the first time, in world order.
    pub fn ping(&mut self, pose: &VehiclePose) -> Vec<Obstacle> {
        let mut found = Vec::new();
        for (o, reported) in self.obstacles.iter().zip(self.reported.iter_mut()) {
            if !*reported && in_beam(&self.fov, self.range_m, pose, o) {
                *reported = true;
                found.push(o.clone());
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::Position;
    use std::f64::consts::FRAC_PI_2;

    fn buoy(x: f64, y: f64, z: f64, r: f64) -> Obstacle {
        Obstacle {
            position: Position::new(x, y, z),
            radius_m: r,
        }
    }

    fn beam() -> (FieldOfView, f64) {
        let c = SonarConfig::default();
        (FieldOfView::from_deg(c.hfov_deg, c.vfov_deg), c.range_m)
    }

    #[test]
    fn the_beam_reaches_its_range_and_no_farther() {
        let (fov, range) = beam();
        let north = VehiclePose::level(Position::new(0.0, 0.0, 2.0), 0.0);
        assert!(in_beam(&fov, range, &north, &buoy(14.0, 0.0, 2.0, 0.5)));
        assert!(
            in_beam(&fov, range, &north, &buoy(15.4, 0.0, 2.0, 0.5)),
            "its near side is in range"
        );
        assert!(!in_beam(&fov, range, &north, &buoy(16.0, 0.0, 2.0, 0.5)));
    }

    #[test]
    fn the_beam_is_a_fan_ahead() {
        let (fov, range) = beam();
        let north = VehiclePose::level(Position::new(0.0, 0.0, 2.0), 0.0);
        assert!(
            in_beam(&fov, range, &north, &buoy(5.0, 4.5, 2.0, 0.1)),
            "42 deg right"
        );
        assert!(
            !in_beam(&fov, range, &north, &buoy(5.0, 5.5, 2.0, 0.1)),
            "48 deg right"
        );
        assert!(
            in_beam(&fov, range, &north, &buoy(5.0, 5.5, 2.0, 1.0)),
            "but a big one reaches in"
        );
        assert!(
            !in_beam(&fov, range, &north, &buoy(-5.0, 0.0, 2.0, 0.5)),
            "behind"
        );
        assert!(
            !in_beam(&fov, range, &north, &buoy(5.0, 0.0, 5.0, 0.2)),
            "31 deg below"
        );
        let east = VehiclePose::level(Position::new(0.0, 0.0, 2.0), FRAC_PI_2);
        assert!(in_beam(&fov, range, &east, &buoy(0.0, 10.0, 2.0, 0.5)));
        assert!(
            in_beam(&fov, range, &east, &buoy(0.1, 0.0, 2.0, 0.5)),
            "inside it"
        );
    }

    #[test]
    fn each_obstacle_is_reported_once() {
        let world = [buoy(10.0, 0.0, 2.0, 0.5), buoy(-10.0, 0.0, 2.0, 0.5)];
        let mut sonar = Sonar::new(&SonarConfig::default(), &world);
        let north = VehiclePose::level(Position::new(0.0, 0.0, 2.0), 0.0);
        assert_eq!(sonar.ping(&north), vec![world[0].clone()]);
        assert!(sonar.ping(&north).is_empty());
        let south = VehiclePose::level(Position::new(0.0, 0.0, 2.0), std::f64::consts::PI);
        assert_eq!(sonar.ping(&south), vec![world[1].clone()]);
        let mut off = Sonar::new(
            &SonarConfig {
                enabled: false,
                ..SonarConfig::default()
            },
            &world,
        );
        assert!(off.ping(&north).is_empty());
    }
}

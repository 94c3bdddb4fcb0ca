//! The camera model: a pinhole camera at the vehicle's origin looking along body x, its range
//! limited by the water's visibility.
//!
//! A net point is in view when it lies inside the rectangular field of view, no farther than
//! the range, and the camera is on the side of the net it can be seen from (see
//! [`super::net`]). What the camera then makes of it (a defect detected, a cell covered) is
//! for the callers to judge from the [`Sight`].

use aquachat_runtime::site::CameraSpec;

use super::net::NetPoint;
use super::pose::{FieldOfView, VehiclePose};

/// The camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    fov: FieldOfView,
}

/// How the camera sees a net point that is in view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sight {
    /// Distance from the camera, m.
    pub distance_m: f64,
    /// Cosine of the angle between the line of sight and the net's normal (1 = head on):
    /// the foreshortening of anything drawn on the net.
    pub facing_cos: f64,
}

impl Camera {
    /// A camera with the vehicle's field of view (`[vehicle.camera]`).
    pub fn new(cfg: &CameraSpec) -> Self {
        Self {
            fov: FieldOfView::from_deg(cfg.hfov_deg, cfg.vfov_deg),
        }
    }

    /// How `point` is seen from `pose` when the water lets the camera see `range_m` far, or
    /// `None` when it is out of view, out of range or on the far side of its net.
    pub fn sees(&self, pose: &VehiclePose, point: &NetPoint, range_m: f64) -> Option<Sight> {
        let distance_m = pose.position.distance(&point.position);
        if !(distance_m > 0.0 && distance_m <= range_m) {
            return None;
        }
        let facing_cos = point.facing_cos(&pose.position);
        if facing_cos <= 0.0 || !self.fov.contains(pose.to_body(&point.position), 0.0) {
            return None;
        }
        Some(Sight {
            distance_m,
            facing_cos,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::Position;
    use aquachat_runtime::site::Point2;
    use std::f64::consts::PI;

    fn camera() -> Camera {
        Camera::new(&CameraSpec::default())
    }

    /// The paper's cage: 5 m wide, centred at the origin.
    fn rim(bearing_deg: f64, z: f64) -> NetPoint {
        NetPoint::on_cylinder(Point2 { x: 0.0, y: 0.0 }, 2.5, bearing_deg.to_radians(), z)
    }

    /// 2 m off the north side of the cage at 2 m depth, looking south at it.
    fn north_of_cage() -> VehiclePose {
        VehiclePose::level(Position::new(4.5, 0.0, 2.0), PI)
    }

    #[test]
    fn a_point_straight_ahead_within_range_is_seen() {
        let sight = camera().sees(&north_of_cage(), &rim(0.0, 2.0), 8.0);
        let sight = sight.expect("in view");
        assert!((sight.distance_m - 2.0).abs() < 1e-9);
        assert!((sight.facing_cos - 1.0).abs() < 1e-9);
    }

    #[test]
    fn the_far_side_of_the_net_is_hidden_behind_the_near_side() {
        // Straight ahead, 7 m away, inside the range, but seen from inside the cage.
        let far = rim(180.0, 2.0);
        assert!(camera().sees(&north_of_cage(), &far, 20.0).is_none());
    }

    #[test]
    fn points_outside_the_field_of_view_are_not_seen() {
        let looking_east = VehiclePose::level(Position::new(4.5, 0.0, 2.0), PI / 2.0);
        assert!(camera().sees(&looking_east, &rim(0.0, 2.0), 8.0).is_none());
        // 2 m ahead but 1.5 m lower: 37 deg down, beyond the 30 deg half-angle.
        assert!(
            camera()
                .sees(&north_of_cage(), &rim(0.0, 3.5), 8.0)
                .is_none()
        );
    }

    #[test]
    fn points_beyond_the_visibility_are_not_seen() {
        assert!(
            camera()
                .sees(&north_of_cage(), &rim(0.0, 2.0), 1.9)
                .is_none()
        );
    }

    #[test]
    fn a_panel_is_seen_from_its_facing_side_only() {
        // A panel at the origin facing south, and a point on it 1 m east of its centre.
        let point = NetPoint::on_panel(&Position::new(0.0, 0.0, 0.2), PI, 1.0, 1.0);
        assert!((point.position.y - 1.0).abs() < 1e-9);
        let south = VehiclePose::level(Position::new(-1.5, 1.0, 1.0), 0.0);
        assert!(camera().sees(&south, &point, 8.0).is_some());
        let north = VehiclePose::level(Position::new(1.5, 1.0, 1.0), PI);
        assert!(
            camera().sees(&north, &point, 8.0).is_none(),
            "behind the panel"
        );
    }
}

//! Where the vehicle is and which way it points: the pose both the camera and the sonar look
//! from (both sit at the vehicle's origin and look along body x).

use aquachat_runtime::msg::{NavState, Position};

/// Position and attitude (ZYX Euler angles, radians), checked finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehiclePose {
    /// Where, NED m.
    pub position: Position,
    /// Roll, rad.
    pub roll: f64,
    /// Pitch, rad (positive nose up).
    pub pitch: f64,
    /// Yaw, rad (0 = north, clockwise seen from above).
    pub yaw: f64,
}

impl VehiclePose {
    /// A level pose looking along `yaw`.
    pub fn level(position: Position, yaw: f64) -> Self {
        Self {
            position,
            roll: 0.0,
            pitch: 0.0,
            yaw,
        }
    }

    /// The pose of a navigation message; `None` when any number in it is not finite, so a
    /// corrupt message is dropped rather than looked through.
    pub fn from_nav(nav: &NavState) -> Option<Self> {
        let p = nav.position;
        let a = nav.attitude;
        let all_finite = [p.x, p.y, p.z, a.roll, a.pitch, a.yaw]
            .iter()
            .all(|v| v.is_finite());
        all_finite.then_some(Self {
            position: p,
            roll: a.roll,
            pitch: a.pitch,
            yaw: a.yaw,
        })
    }

    /// `target` in the body frame (FRD: forward, right, down), m.
    pub fn to_body(&self, target: &Position) -> [f64; 3] {
        let (dx, dy, dz) = (
            target.x - self.position.x,
            target.y - self.position.y,
            target.z - self.position.z,
        );
        // World to body is the transpose of R = Rz(yaw) Ry(pitch) Rx(roll): undo yaw, then
        // pitch, then roll.
        let (sy, cy) = self.yaw.sin_cos();
        let (x1, y1, z1) = (cy * dx + sy * dy, -sy * dx + cy * dy, dz);
        let (sp, cp) = self.pitch.sin_cos();
        let (x2, y2, z2) = (cp * x1 - sp * z1, y1, sp * x1 + cp * z1);
        let (sr, cr) = self.roll.sin_cos();
        [x2, cr * y2 + sr * z2, -sr * y2 + cr * z2]
    }
}

/// Half-angles of a rectangular field of view (a pinhole camera's, or a sonar's fan).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldOfView {
    /// Half the horizontal field of view, rad.
    pub half_h: f64,
    /// Half the vertical field of view, rad.
    pub half_v: f64,
}

impl FieldOfView {
    /// From full angles in degrees.
    pub fn from_deg(h_deg: f64, v_deg: f64) -> Self {
        Self {
            half_h: 0.5 * h_deg.to_radians(),
            half_v: 0.5 * v_deg.to_radians(),
        }
    }

    /// True when a body-frame direction lies inside, widened on each side by `margin` rad
    /// (the angular radius of an extended target).
    pub fn contains(&self, body: [f64; 3], margin: f64) -> bool {
        let [x, y, z] = body;
        if x <= 0.0 {
            return false;
        }
        y.atan2(x).abs() <= self.half_h + margin && z.atan2(x).abs() <= self.half_v + margin
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn body_frame_follows_yaw_pitch_and_roll() {
        let east = Position::new(0.0, 1.0, 0.0);
        let facing_east = VehiclePose::level(Position::default(), FRAC_PI_2);
        assert!(close(facing_east.to_body(&east), [1.0, 0.0, 0.0]));
        let facing_north = VehiclePose::level(Position::default(), 0.0);
        assert!(close(facing_north.to_body(&east), [0.0, 1.0, 0.0]));
        // Nose up 45 deg: a point ahead and above is straight ahead.
        let nose_up = VehiclePose {
            pitch: FRAC_PI_4,
            ..facing_north
        };
        let above_ahead = Position::new(1.0, 0.0, -1.0);
        assert!(close(
            nose_up.to_body(&above_ahead),
            [2f64.sqrt(), 0.0, 0.0]
        ));
        // Rolled right 90 deg: the world's right is the body's up.
        let rolled = VehiclePose {
            roll: FRAC_PI_2,
            ..facing_north
        };
        assert!(close(rolled.to_body(&east), [0.0, 0.0, -1.0]));
    }

    #[test]
    fn a_pose_with_nan_is_refused() {
        let mut nav = NavState::default();
        assert!(VehiclePose::from_nav(&nav).is_some());
        nav.attitude.yaw = f64::NAN;
        assert!(VehiclePose::from_nav(&nav).is_none());
        nav.attitude.yaw = 0.0;
        nav.position.z = f64::INFINITY;
        assert!(VehiclePose::from_nav(&nav).is_none());
    }

    #[test]
    fn field_of_view_is_a_rectangle_ahead() {
        let fov = FieldOfView::from_deg(80.0, 60.0);
        assert!(fov.contains([1.0, 0.0, 0.0], 0.0));
        assert!(fov.contains([1.0, 0.8, 0.5], 0.0));
        assert!(!fov.contains([1.0, 0.9, 0.0], 0.0), "41.99 deg right");
        assert!(!fov.contains([1.0, 0.0, 0.6], 0.0), "31 deg down");
        assert!(!fov.contains([-1.0, 0.0, 0.0], 0.0), "behind");
        assert!(fov.contains([1.0, 0.9, 0.0], 0.1), "inside with a margin");
    }
}

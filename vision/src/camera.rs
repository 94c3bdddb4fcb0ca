//! The pinhole camera: the vehicle's camera ([`CameraSpec`]) as a pinhole, where it is, and the
//! ray through each pixel.
//!
//! Frames as everywhere in AquaChat: world NED (x north, y east, z down), camera looking along
//! the body's x (forward) with the image's x to the right (body y) and its y down (body z).
//! The camera sits at the vehicle's origin.

use aquachat_runtime::msg::{Attitude, Position};
use aquachat_runtime::site::CameraSpec;
use nalgebra::{UnitQuaternion, Vector3};

/// The pinhole model of the vehicle's camera (`[vehicle.camera]`, [`CameraSpec`]).
pub trait Pinhole {
    /// Focal lengths in pixels, (x, y).
    fn focal_px(&self) -> (f64, f64);

    /// The ray through the image point (`u`, `v`), px from the frame's top-left corner (a
    /// pixel's centre is at its index plus a half), in the body frame, not normalised (forward
    /// component 1).
    fn body_ray(&self, u: f64, v: f64) -> Vector3<f64>;
}

impl Pinhole for CameraSpec {
    fn focal_px(&self) -> (f64, f64) {
        (
            self.width_px as f64 / 2.0 / (self.hfov_deg.to_radians() / 2.0).tan(),
            self.height_px as f64 / 2.0 / (self.vfov_deg.to_radians() / 2.0).tan(),
        )
    }

    fn body_ray(&self, u: f64, v: f64) -> Vector3<f64> {
        let (fx, fy) = self.focal_px();
        Vector3::new(
            1.0,
            (u - self.width_px as f64 / 2.0) / fx,
            (v - self.height_px as f64 / 2.0) / fy,
        )
    }
}

/// Where the camera is and how it is turned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraPose {
    /// Position, NED m.
    pub position: Vector3<f64>,
    /// Body to world.
    pub rotation: UnitQuaternion<f64>,
}

impl CameraPose {
    /// The pose of a vehicle at `position` with `attitude` (ZYX Euler angles).
    pub fn of_vehicle(position: &Position, attitude: &Attitude) -> Self {
        Self {
            position: Vector3::new(position.x, position.y, position.z),
            rotation: UnitQuaternion::from_euler_angles(
                attitude.roll,
                attitude.pitch,
                attitude.yaw,
            ),
        }
    }

    /// Level, at `position`, heading `yaw` rad.
    pub fn level(position: Vector3<f64>, yaw: f64) -> Self {
        Self {
            position,
            rotation: UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        }
    }

    /// The unit ray through pixel (`u`, `v`) in the world frame.
    pub fn world_ray(&self, intrinsics: &CameraSpec, u: f64, v: f64) -> Vector3<f64> {
        (self.rotation * intrinsics.body_ray(u, v)).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_pixel_looks_ahead_and_the_corners_at_half_the_field_of_view() {
        let k = CameraSpec::default();
        let ahead = k.body_ray(160.0, 120.0);
        assert_eq!(ahead, Vector3::new(1.0, 0.0, 0.0));
        let right = k.body_ray(320.0, 120.0);
        assert!((right.y.atan2(right.x).to_degrees() - 40.0).abs() < 1e-9);
        let bottom = k.body_ray(160.0, 240.0);
        assert!((bottom.z.atan2(bottom.x).to_degrees() - 30.0).abs() < 1e-9);
    }

    #[test]
    fn a_camera_heading_east_looks_east() {
        let pose = CameraPose::level(Vector3::zeros(), std::f64::consts::FRAC_PI_2);
        let ray = pose.world_ray(&CameraSpec::default(), 160.0, 120.0);
        assert!((ray - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
    }
}

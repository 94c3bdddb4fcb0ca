//! Which frames are worth judging. A camera sweeping a net at a metre or two sees each part
//! of it in a dozen video frames in a row; judging every one costs a render and a detection
//! each and finds nothing the first did not. A frame is judged when its view is new: the
//! point it looks at has moved by a third of the frame on the net (so every part of the net
//! is judged in about three frames, one with it near the middle), it sees the net from
//! nearer or farther, or the water has cleared or clouded.

use nalgebra::Vector3;

use crate::camera::{CameraPose, Pinhole};
use crate::scene::Scene;
use aquachat_runtime::site::CameraSpec;

/// The share of the frame the aim must move for the view to be new.
pub const NEW_VIEW_SHIFT: f64 = 1.0 / 3.0;

/// Nearer or farther by this factor (or the visibility changed by it): a new view.
const NEW_SCALE: f64 = 1.25;

/// With no net on the optical axis: moved this far, m, or turned this much, rad.
const NEW_PLACE_M: f64 = 0.5;
const NEW_TURN_RAD: f64 = 0.26;

#[derive(Debug, Clone, Copy)]
struct Judged {
    position: Vector3<f64>,
    forward: Vector3<f64>,
    /// The pen and point the optical axis meets, and how far.
    aim: Option<(usize, Vector3<f64>, f64)>,
    visibility_m: f64,
}

/// Remembers the last judged view.
#[derive(Debug, Clone, Default)]
pub struct KeyframeGate {
    last: Option<Judged>,
}

fn changed_by_scale(a: f64, b: f64) -> bool {
    let ratio = a.max(1e-6) / b.max(1e-6);
    !(1.0 / NEW_SCALE..=NEW_SCALE).contains(&ratio)
}

impl KeyframeGate {
    /// A gate that lets the first frame through.
    pub fn new() -> Self {
        Self::default()
    }

    /// True when the view from `pose` in water of `visibility_m` is new; it is then the one
    /// later views are compared with.
    pub fn is_new(
        &mut self,
        pose: &CameraPose,
        camera: &CameraSpec,
        scene: &Scene,
        visibility_m: f64,
    ) -> bool {
        let forward = pose.rotation * Vector3::x();
        let aim = scene.hit(&pose.position, &forward).map(|hit| {
            let at = scene.pens[hit.pen].1.point(hit.s_m, hit.z_m);
            (hit.pen, at, hit.distance_m)
        });
        let now = Judged {
            position: pose.position,
            forward,
            aim,
            visibility_m,
        };
        let new = match &self.last {
            None => true,
            Some(last) => {
                changed_by_scale(visibility_m, last.visibility_m)
                    || match (last.aim, aim) {
                        (Some((pen_a, a, da)), Some((pen_b, b, db))) if pen_a == pen_b => {
                            let (fx, fy) = camera.focal_px();
                            // The frame's narrower side on the net, m.
                            let side = db
                                * (camera.width_px as f64 / fx).min(camera.height_px as f64 / fy);
                            (a - b).norm() >= NEW_VIEW_SHIFT * side || changed_by_scale(da, db)
                        }
                        _ => {
                            (pose.position - last.position).norm() >= NEW_PLACE_M
                                || forward.dot(&last.forward) < NEW_TURN_RAD.cos()
                        }
                    }
            }
        };
        if new {
            self.last = Some(now);
        }
        new
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::site::{Pen, Point2};
    use std::f64::consts::PI;

    fn cage() -> Scene {
        let pen = Pen::Cylinder {
            id: "cage-1".into(),
            center: Point2 { x: 0.0, y: 0.0 },
            diameter_m: 12.0,
            depth_m: 8.0,
            top_z: 0.0,
        };
        Scene {
            pens: vec![("cage-1".into(), crate::scene::Surface::of(&pen))],
            patches: vec![],
        }
    }

    /// 1.5 m off the net at `depth`, at bearing `deg`, facing it.
    fn at(deg: f64, depth: f64) -> CameraPose {
        let b = deg.to_radians();
        CameraPose::level(Vector3::new(7.5 * b.cos(), 7.5 * b.sin(), depth), b + PI)
    }

    #[test]
    fn a_frame_is_new_once_its_aim_has_moved_a_third_of_the_frame() {
        let (scene, camera) = (cage(), CameraSpec::default());
        let mut gate = KeyframeGate::new();
        assert!(gate.is_new(&at(30.0, 3.0), &camera, &scene, 8.0));
        // The frame is 1.73 m high on the net from 1.5 m (60 degrees): a third is 0.58 m.
        assert!(!gate.is_new(&at(30.0, 3.3), &camera, &scene, 8.0));
        assert!(!gate.is_new(&at(30.0, 3.5), &camera, &scene, 8.0));
        assert!(gate.is_new(&at(30.0, 3.6), &camera, &scene, 8.0));
        // Along the net: 6 m round at 5.5 degrees of bearing is 0.58 m.
        assert!(!gate.is_new(&at(34.0, 3.6), &camera, &scene, 8.0));
        assert!(gate.is_new(&at(36.0, 3.6), &camera, &scene, 8.0));
    }

    #[test]
    fn murkier_water_or_a_closer_look_is_a_new_view() {
        let (scene, camera) = (cage(), CameraSpec::default());
        let mut gate = KeyframeGate::new();
        assert!(gate.is_new(&at(30.0, 3.0), &camera, &scene, 8.0));
        assert!(!gate.is_new(&at(30.0, 3.0), &camera, &scene, 7.0));
        assert!(gate.is_new(&at(30.0, 3.0), &camera, &scene, 3.0));
        let b = 30f64.to_radians();
        let closer = CameraPose::level(Vector3::new(6.8 * b.cos(), 6.8 * b.sin(), 3.0), b + PI);
        assert!(gate.is_new(&closer, &camera, &scene, 3.0));
    }

    #[test]
    fn away_from_the_net_a_move_or_a_turn_is_a_new_view() {
        let (scene, camera) = (cage(), CameraSpec::default());
        let mut gate = KeyframeGate::new();
        let away = |x: f64, yaw: f64| CameraPose::level(Vector3::new(x, 20.0, 3.0), yaw);
        assert!(gate.is_new(&away(0.0, 0.0), &camera, &scene, 8.0));
        assert!(!gate.is_new(&away(0.3, 0.1), &camera, &scene, 8.0));
        assert!(gate.is_new(&away(0.6, 0.1), &camera, &scene, 8.0));
        assert!(gate.is_new(&away(0.6, 0.5), &camera, &scene, 8.0));
    }
}

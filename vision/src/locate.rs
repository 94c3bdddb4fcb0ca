//! From a box in a frame to a place on a net: the ray through the box's centre, from where the
//! camera was, meets the nearest net; the box's size at that distance is the defect's.

use nalgebra::Vector3;

use crate::PixelDetection;
use aquachat_runtime::site::CameraSpec;

use crate::camera::{CameraPose, Pinhole};
use crate::scene::{Scene, Surface};

/// Where on a net a detection lies.
#[derive(Debug, Clone, PartialEq)]
pub struct NetLocation {
    /// Index of the pen in the scene.
    pub pen: usize,
    /// Along the net, m (see [`crate::scene`]).
    pub s_m: f64,
    /// Depth, m.
    pub z_m: f64,
    /// The point, NED m.
    pub position: Vector3<f64>,
    /// From the camera, m.
    pub distance_m: f64,
    /// The side of a square as large as the box, on the net, m.
    pub size_m: f64,
}

/// Where `d`, seen from `pose`, lies on the nets of `scene`; `None` when its centre is on no
/// net (open water, a structure the scene lacks).
pub fn locate(
    d: &PixelDetection,
    pose: &CameraPose,
    intrinsics: &CameraSpec,
    scene: &Scene,
) -> Option<NetLocation> {
    let (u, v) = d.center();
    let ray = pose.world_ray(intrinsics, u, v);
    let hit = scene.hit(&pose.position, &ray)?;
    let (fx, fy) = intrinsics.focal_px();
    let [_, _, w, h] = d.bbox;
    // The side of a square as large as the box: its larger side would take a slant (a net
    // curving away, the mesh cells half cut at a hole's rim) for size.
    let size_m = ((w as f64 / fx) * (h as f64 / fy)).sqrt() * hit.distance_m
        / hit.facing_cos.max(0.25).sqrt();
    let surface: &Surface = &scene.pens[hit.pen].1;
    Some(NetLocation {
        pen: hit.pen,
        s_m: hit.s_m,
        z_m: hit.z_m,
        position: surface.point(hit.s_m, hit.z_m),
        distance_m: hit.distance_m,
        size_m,
    })
}

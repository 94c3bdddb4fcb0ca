//! # Vision
//!
//! The camera of the simulation and the detectors that read its frames, or a real camera's:
//!
//! - [`camera`]: the vehicle's camera (`[vehicle.camera]`) as a pinhole, its pose, the ray
//!   through each pixel;
//! - [`scene`]: the nets as surfaces a ray meets, the defects drawn on them;
//! - [`render`]: the frame the camera sees, in the water's light;
//! - [`mesh`]: a frame read as a net: twine, openings;
//! - [`holes`], [`fouling`]: the detectors, on pixels only;
//! - [`keyframe`]: which frames show something new, worth judging;
//! - [`locate`]: from a box in a frame to a place on a net;
//! - [`gray`]: the image, PNG and JPEG;
//! - [`fixtures`]: the scene the detectors are measured on.
//!
//! The detectors know nothing of the scene: they work the same on rendered frames and on
//! image files (`aquachat detect`).

pub mod camera;
pub mod fixtures;
pub mod fouling;
pub mod gray;
pub mod holes;
pub mod keyframe;
pub mod locate;
pub mod mesh;
pub mod render;
pub mod scene;

use aquachat_runtime::plan::DefectKind;
use serde::Serialize;

pub use aquachat_runtime::site::CameraSpec;
pub use camera::{CameraPose, Pinhole};
pub use gray::{GrayImage, ImageError};
pub use keyframe::KeyframeGate;
pub use render::{Optics, Renderer};
pub use scene::Scene;

/// Something a detector found in a frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PixelDetection {
    /// What.
    pub kind: DefectKind,
    /// Where: x, y, width, height, px.
    #[serde(rename = "box")]
    pub bbox: [usize; 4],
    /// How sure, 0 to 1.
    pub confidence: f64,
}

impl PixelDetection {
    /// The centre of the box, px.
    pub fn center(&self) -> (f64, f64) {
        let [x, y, w, h] = self.bbox;
        (x as f64 + w as f64 / 2.0, y as f64 + h as f64 / 2.0)
    }
}

/// The detectors' settings.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DetectConfig {
    /// Reading the mesh.
    pub mesh: mesh::MeshConfig,
    /// Holes.
    pub holes: holes::HoleConfig,
    /// Fouling.
    pub fouling: fouling::FoulingConfig,
}

/// Everything the detectors find in `img` (nothing when it cannot be judged).
pub fn detect(img: &GrayImage, cfg: &DetectConfig) -> Vec<PixelDetection> {
    judge(img, cfg).unwrap_or_default()
}

/// What the detectors find in `img`, or `None` when the frame does not show a net's mesh
/// well enough to judge (no net, a net too far or too murky to resolve): nothing found
/// there says nothing about the net.
pub fn judge(img: &GrayImage, cfg: &DetectConfig) -> Option<Vec<PixelDetection>> {
    let reading = mesh::read(img, &cfg.mesh);
    // A frame that does not resolve the mesh is not judged at all: fouling and a net too far
    // to resolve both hide the water.
    holes::median_opening(&reading, &cfg.holes)?;
    let fouled = fouling::find(img, &reading, &cfg.fouling);
    // An opening at the edge of a growth is the growth's doing, not a cut in the net.
    let margin = cfg.fouling.cell_px;
    let mut found: Vec<PixelDetection> =
        holes::find(&reading, (img.width(), img.height()), &cfg.holes)
            .into_iter()
            .filter(|hole| {
                let (x, y) = hole.center();
                !fouled.iter().any(|f| {
                    let [fx, fy, fw, fh] = f.bbox;
                    let grow = |a: usize| a as f64 - margin as f64;
                    x >= grow(fx)
                        && y >= grow(fy)
                        && x <= (fx + fw + margin) as f64
                        && y <= (fy + fh + margin) as f64
                })
            })
            .collect();
    found.extend(fouled);
    Some(found)
}

#[cfg(test)]
mod tests;

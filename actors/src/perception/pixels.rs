//! Detection from pixels (`[perception] detector = "image"`): the simulated camera renders
//! what it sees from where the vehicle truly is, the detectors of [`aquachat_vision`] read the
//! frame knowing nothing of the world, and each thing found is placed on a net from where the
//! vehicle believes it is (its navigation error goes into the position, as on a real
//! vehicle). One defect seen in many frames is one finding: a detection of the same kind on
//! the same pen within its size (at least [`SAME_FINDING_M`]) of one reported before is that
//! one again, and is not reported twice.

use aquachat_runtime::msg::{Attitude, Detection, Position};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{CameraSpec, World};
use aquachat_vision::locate::locate;
use aquachat_vision::{CameraPose, DetectConfig, Optics, Renderer, Scene, detect};
use nalgebra::Vector3;

use super::pose::VehiclePose;

/// Two detections of one kind this close, m, are one finding (or closer than their size).
pub const SAME_FINDING_M: f64 = 0.3;

#[derive(Debug, Clone)]
struct Finding {
    pen: usize,
    kind: DefectKind,
    at: Vector3<f64>,
    size_m: f64,
}

/// The pixel detector of one vehicle in one world.
#[derive(Debug, Clone)]
pub struct PixelDetector {
    renderer: Renderer,
    cfg: DetectConfig,
    findings: Vec<Finding>,
    seed: u64,
    frames: u64,
}

fn camera_pose(pose: &VehiclePose, offset: &Position) -> CameraPose {
    let p = &pose.position;
    CameraPose::of_vehicle(
        &Position::new(p.x + offset.x, p.y + offset.y, p.z + offset.z),
        &Attitude {
            roll: pose.roll,
            pitch: pose.pitch,
            yaw: pose.yaw,
        },
    )
}

impl PixelDetector {
    /// The camera of `camera` in `world`; frame noise from `seed`.
    pub fn new(world: &World, camera: &CameraSpec, seed: u64) -> Self {
        Self {
            renderer: Renderer::new(Scene::of(world), world.net, *camera, Optics::default()),
            cfg: DetectConfig::default(),
            findings: Vec::new(),
            seed,
            frames: 0,
        }
    }

    /// A frame from `truth` in water of `visibility_m`; what it finds is placed from `truth`
    /// plus `nav_error` (where the vehicle believes it is).
    pub fn look(
        &mut self,
        truth: &VehiclePose,
        nav_error: Position,
        visibility_m: f64,
        stamp_s: f64,
    ) -> Vec<Detection> {
        self.frames += 1;
        let seen_from = camera_pose(truth, &Position::default());
        let img = self.renderer.render(
            &seen_from,
            visibility_m,
            self.seed ^ self.frames.wrapping_mul(0x9E37_79B9_7F4A_7C15),
        );
        let believed = camera_pose(truth, &nav_error);
        let mut found = Vec::new();
        for d in detect(&img, &self.cfg) {
            let Some(at) = locate(
                &d,
                &believed,
                self.renderer.intrinsics(),
                self.renderer.scene(),
            ) else {
                continue;
            };
            let same = self.findings.iter().any(|f| {
                f.pen == at.pen
                    && f.kind == d.kind
                    && (f.at - at.position).norm() <= SAME_FINDING_M.max(f.size_m.max(at.size_m))
            });
            if same {
                continue;
            }
            self.findings.push(Finding {
                pen: at.pen,
                kind: d.kind,
                at: at.position,
                size_m: at.size_m,
            });
            let pen = self.renderer.scene().pens[at.pen].0.clone();
            found.push(Detection {
                stamp_s,
                defect: d.kind,
                position: Position::new(at.position.x, at.position.y, at.position.z),
                pen,
                confidence: d.confidence,
                size_m: Some(at.size_m),
            });
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use super::super::fixtures::{cage, hole_north, world};

    #[test]
    fn a_hole_seen_in_many_frames_is_one_finding_placed_where_the_vehicle_believes() {
        // The paper's cage, a 20 cm hole on its north side at 2 m; 1.5 m off it.
        let w = world(vec![cage()], vec![hole_north(2.0, 0.2)]);
        let mut eyes = PixelDetector::new(&w, &CameraSpec::default(), 1);
        let pose = VehiclePose::level(Position::new(4.0, 0.0, 2.0), PI);
        let error = Position::new(0.0, 0.2, 0.0);
        let first = eyes.look(&pose, error, 8.0, 1.0);
        assert_eq!(first.len(), 1, "{first:?}");
        let d = &first[0];
        assert_eq!((d.defect, d.pen.as_str()), (DefectKind::Hole, "cage-1"));
        // On the rim, 0.2 m east of the truth: the navigation error moved it.
        assert!(
            (d.position.x - 2.5).abs() < 0.15 && (d.position.y - 0.2).abs() < 0.1,
            "{d:?}"
        );
        assert!((d.position.z - 2.0).abs() < 0.1, "{d:?}");
        for t in 2..6 {
            let again = eyes.look(&pose, error, 8.0, f64::from(t));
            assert!(again.is_empty(), "frame {t}: {:?}", again);
        }
    }
}

//! Detection from pixels (`[perception] detector = "image"`): the simulated camera renders
//! what it sees from where the vehicle truly is, the detectors of [`aquachat_vision`] read the
//! frame knowing nothing of the world, and each thing found is placed on a net from where the
//! vehicle believes it is (its navigation error goes into the position, as on a real
//! vehicle). One defect seen in many frames is one finding: a detection of the same kind on
//! the same pen within its size (at least [`SAME_FINDING_M`]) of one seen before is that
//! one again. A finding is reported once it has been seen in [`CONFIRMING_VIEWS`] frames:
//! a real defect stays where it is as the view moves, while what the mesh's aliasing or the
//! noise makes of one frame is gone from the next; and it is reported once only.

use aquachat_runtime::msg::{Attitude, Detection, ImageFormat, Picture, Position};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{CameraSpec, World};
use aquachat_vision::locate::locate;
use aquachat_vision::{CameraPose, DetectConfig, KeyframeGate, Optics, Renderer, Scene, judge};
use nalgebra::Vector3;

use super::pose::VehiclePose;

/// Two detections of one kind this close, m, are one finding (or closer than their size).
pub const SAME_FINDING_M: f64 = 0.3;

/// Frames a defect must be seen in before it is reported.
pub const CONFIRMING_VIEWS: u32 = 2;

#[derive(Debug, Clone)]
struct Finding {
    pen: usize,
    kind: DefectKind,
    /// The mean of where it was seen.
    at: Vector3<f64>,
    size_m: f64,
    sightings: u32,
    reported: bool,
}

impl Finding {
    fn is(&self, pen: usize, kind: DefectKind, at: &Vector3<f64>, size_m: f64) -> bool {
        self.pen == pen
            && self.kind == kind
            && (self.at - at).norm() <= SAME_FINDING_M.max(self.size_m.max(size_m))
    }

    /// Seen again at `at`, `size_m` across.
    fn sighted(&mut self, at: &Vector3<f64>, size_m: f64) {
        self.sightings += 1;
        let n = f64::from(self.sightings);
        self.at += (at - self.at) / n;
        self.size_m += (size_m - self.size_m) / n;
    }
}

/// Every defect seen so far, and which have been reported.
#[derive(Debug, Clone, Default)]
struct Findings(Vec<Finding>);

impl Findings {
    /// `kind` seen on `pen` at `at`, `size_m` across: the finding to report, `(pen, where,
    /// size)`, when this sighting confirms one; `None` when it is not sure yet or was
    /// reported before.
    fn sighted(
        &mut self,
        pen: usize,
        kind: DefectKind,
        at: Vector3<f64>,
        size_m: f64,
    ) -> Option<(usize, Vector3<f64>, f64)> {
        let k = match self.0.iter().position(|f| f.is(pen, kind, &at, size_m)) {
            Some(k) => {
                self.0[k].sighted(&at, size_m);
                k
            }
            None => {
                self.0.push(Finding {
                    pen,
                    kind,
                    at,
                    size_m,
                    sightings: 1,
                    reported: false,
                });
                self.0.len() - 1
            }
        };
        let f = &self.0[k];
        if f.reported || f.sightings < CONFIRMING_VIEWS {
            return None;
        }
        let (at, size_m) = (f.at, f.size_m);
        self.0[k].reported = true;
        // Candidates round one spot (a large defect seen in pieces) confirmed together, or
        // one next to a defect reported before: the one finding already out.
        let already = (self.0.iter().enumerate())
            .any(|(j, g)| j != k && g.reported && g.is(pen, kind, &at, size_m));
        (!already).then_some((pen, at, size_m))
    }
}

/// The pixel detector of one vehicle in one world.
#[derive(Debug, Clone)]
pub struct PixelDetector {
    renderer: Renderer,
    cfg: DetectConfig,
    findings: Findings,
    gate: KeyframeGate,
    seed: u64,
    frames: u64,
    judged: u64,
    /// The last frame judged showed the mesh well enough to judge.
    resolved: bool,
    /// The frame last judged, not yet taken.
    frame: Option<aquachat_vision::GrayImage>,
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
            findings: Findings::default(),
            gate: KeyframeGate::new(),
            seed,
            frames: 0,
            judged: 0,
            resolved: false,
            frame: None,
        }
    }

    /// Frames offered, and of them rendered and judged.
    pub fn frames(&self) -> (u64, u64) {
        (self.frames, self.judged)
    }

    /// The frame last judged as a picture (once: then it is gone), for `camera/image`.
    pub fn take_frame(&mut self) -> Option<Picture> {
        let frame = self.frame.take()?;
        let (width_px, height_px) = (frame.width() as u32, frame.height() as u32);
        match frame.to_png() {
            Ok(data) => Some(Picture {
                format: ImageFormat::Png,
                width_px,
                height_px,
                data,
            }),
            Err(e) => {
                tracing::warn!(error = %e, "could not encode a camera frame");
                None
            }
        }
    }

    /// True when the view now (that of the last frame judged) shows the net's mesh well
    /// enough for the detectors to judge: only then is what the camera sees covered.
    pub fn resolves_the_mesh(&self) -> bool {
        self.resolved
    }

    /// A frame from `truth` in water of `visibility_m`; what it finds is placed from `truth`
    /// plus `nav_error` (where the vehicle believes it is). A video frame (`every` false) is
    /// judged only when it shows a new view ([`KeyframeGate`]); a capture always is.
    pub fn look(
        &mut self,
        truth: &VehiclePose,
        nav_error: Position,
        visibility_m: f64,
        stamp_s: f64,
        every: bool,
    ) -> Vec<Detection> {
        self.frames += 1;
        let seen_from = camera_pose(truth, &Position::default());
        let new = self.gate.is_new(
            &seen_from,
            self.renderer.intrinsics(),
            self.renderer.scene(),
            visibility_m,
        );
        if !(new || every) {
            return Vec::new();
        }
        self.judged += 1;
        let img = self.renderer.render(
            &seen_from,
            visibility_m,
            self.seed ^ self.frames.wrapping_mul(0x9E37_79B9_7F4A_7C15),
        );
        let believed = camera_pose(truth, &nav_error);
        let judged = judge(&img, &self.cfg);
        self.resolved = judged.is_some();
        let mut found = Vec::new();
        for d in judged.unwrap_or_default() {
            let Some(at) = locate(
                &d,
                &believed,
                self.renderer.intrinsics(),
                self.renderer.scene(),
            ) else {
                continue;
            };
            let Some((pen, at, size_m)) =
                self.findings
                    .sighted(at.pen, d.kind, at.position, at.size_m)
            else {
                continue;
            };
            let pen = self.renderer.scene().pens[pen].0.clone();
            found.push(Detection {
                stamp_s,
                defect: d.kind,
                position: Position::new(at.x, at.y, at.z),
                pen,
                confidence: d.confidence,
                size_m: Some(size_m),
                picture: picture_of(&img, d.bbox),
            });
        }
        self.frame = Some(img);
        found
    }
}

/// A crop of `img` round the box `[x, y, w, h]`, with as much again of the net about it
/// (at least [`CROP_MARGIN_PX`] each side) for a farmer to see where it is.
fn picture_of(img: &aquachat_vision::GrayImage, [x, y, w, h]: [usize; 4]) -> Option<Picture> {
    let margin = (w.max(h) / 2).max(CROP_MARGIN_PX);
    let crop = img.crop([
        x.saturating_sub(margin),
        y.saturating_sub(margin),
        w + 2 * margin,
        h + 2 * margin,
    ]);
    match crop.to_png() {
        Ok(data) => Some(Picture {
            format: ImageFormat::Png,
            width_px: crop.width() as u32,
            height_px: crop.height() as u32,
            data,
        }),
        Err(e) => {
            tracing::warn!(error = %e, "could not encode the picture of a detection");
            None
        }
    }
}

/// The least net shown round a detection in its picture, px.
pub const CROP_MARGIN_PX: usize = 16;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use super::super::fixtures::{cage, hole_north, world};

    #[test]
    fn a_defect_is_reported_once_seen_twice_and_once_only() {
        let mut f = Findings::default();
        let hole = DefectKind::Hole;
        let at = |y: f64| Vector3::new(2.5, y, 2.0);
        assert_eq!(f.sighted(0, hole, at(0.0), 0.2), None, "seen once");
        let (pen, place, size) = f.sighted(0, hole, at(0.1), 0.2).expect("seen twice");
        assert_eq!(pen, 0);
        assert!((place - at(0.05)).norm() < 1e-9 && (size - 0.2).abs() < 1e-9);
        assert_eq!(f.sighted(0, hole, at(0.05), 0.2), None, "reported before");
        // Another pen, another kind: other findings.
        assert_eq!(f.sighted(1, hole, at(0.0), 0.2), None);
        assert_eq!(f.sighted(0, DefectKind::Biofouling, at(0.0), 0.2), None);
        // Far from it, a second hole.
        assert_eq!(f.sighted(0, hole, at(1.5), 0.2), None);
        assert!(f.sighted(0, hole, at(1.5), 0.2).is_some());
    }

    #[test]
    fn pieces_of_one_defect_confirmed_apart_are_the_one_finding() {
        let mut f = Findings::default();
        let hole = DefectKind::Hole;
        let at = |y: f64| Vector3::new(2.5, y, 2.0);
        // Two pieces 0.4 m apart, too far to be one at first.
        assert_eq!(f.sighted(0, hole, at(0.4), 0.1), None);
        assert_eq!(f.sighted(0, hole, at(0.0), 0.1), None);
        assert!(
            f.sighted(0, hole, at(0.05), 0.1).is_some(),
            "the first, confirmed"
        );
        // The second, confirmed where it has drifted: next to the first.
        assert_eq!(f.sighted(0, hole, at(0.2), 0.1), None);
    }

    #[test]
    fn a_hole_seen_in_many_frames_is_one_finding_placed_where_the_vehicle_believes() {
        // The paper's cage, a 20 cm hole on its north side at 2 m; 1.5 m off it.
        let w = world(vec![cage()], vec![hole_north(2.0, 0.2)]);
        let mut eyes = PixelDetector::new(&w, &CameraSpec::default(), 1);
        let pose = VehiclePose::level(Position::new(4.0, 0.0, 2.0), PI);
        let error = Position::new(0.0, 0.2, 0.0);
        let once = eyes.look(&pose, error, 8.0, 1.0, false);
        assert!(once.is_empty(), "seen once, not yet sure: {once:?}");
        assert!(
            eyes.look(&pose, error, 8.0, 2.0, false).is_empty(),
            "the same view as a video frame is not judged again"
        );
        assert_eq!(eyes.frames(), (2, 1));
        // 0.6 m lower, a third of the frame: a new view, the hole seen a second time.
        let lower = VehiclePose::level(Position::new(4.0, 0.0, 2.6), PI);
        let first = eyes.look(&lower, error, 8.0, 3.0, false);
        assert_eq!(first.len(), 1, "{first:?}");
        let d = &first[0];
        assert_eq!((d.defect, d.pen.as_str()), (DefectKind::Hole, "cage-1"));
        // On the rim, 0.2 m east of the truth: the navigation error moved it.
        assert!(
            (d.position.x - 2.5).abs() < 0.15 && (d.position.y - 0.2).abs() < 0.1,
            "{d:?}"
        );
        assert!((d.position.z - 2.0).abs() < 0.1, "{d:?}");
        // Its picture: the hole and the net round it, a PNG.
        let picture = d.picture.as_ref().expect("a picture");
        assert_eq!(picture.format, ImageFormat::Png);
        assert!(
            picture.width_px >= 40 && picture.height_px >= 40,
            "{} x {}",
            picture.width_px,
            picture.height_px
        );
        assert_eq!(&picture.data[1..4], b"PNG");
        // Captures are judged however alike; the hole is the one already reported.
        for t in 4..7 {
            let again = eyes.look(&lower, error, 8.0, f64::from(t), true);
            assert!(again.is_empty(), "frame {t}: {:?}", again);
        }
        assert_eq!(eyes.frames(), (6, 5));
    }
}

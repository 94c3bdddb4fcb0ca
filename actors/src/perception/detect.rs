//! Defect detection: which of the world's defects a camera frame finds, each reported once.
//!
//! A defect in view (see [`Camera::sees`]) must also look big enough: its apparent size is
//! `a = size * cos(incidence) / distance` (rad), and below `a_min` it is a blur. Above, a frame
//! finds it with probability
//!
//! ```text
//! p = p_max * q,   q = (1 - (d / V)^2) * (1 - (a_min / a)^2)
//! ```
//!
//! where `d` is its distance and `V` the visibility: sure close up and large, unlikely near the
//! edge of visibility or of resolution. The reported confidence is `q` plus Gaussian noise;
//! the position is where the camera puts it (the true point shifted by the navigation error,
//! plus noise growing with distance); the size is the true size with relative noise.

use aquachat_runtime::msg::{Detection, Position};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::World;
use serde::Deserialize;

use super::camera::{Camera, Sight};
use super::net::{NetPoint, defect_point};
use super::noise::Noise;
use super::pose::VehiclePose;

/// `[perception.detection]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DetectConfig {
    /// Smallest apparent size the camera resolves, degrees.
    pub min_apparent_deg: f64,
    /// Chance that one frame finds a large defect close up, 0..=1.
    pub max_probability: f64,
    /// Noise on the reported confidence (standard deviation).
    pub confidence_sigma: f64,
    /// Noise on the reported position, as a fraction of the distance (standard deviation).
    pub position_sigma_frac: f64,
    /// Noise on the reported size, as a fraction of the size (standard deviation).
    pub size_sigma_frac: f64,
}

impl Default for DetectConfig {
    fn default() -> Self {
        Self {
            // About 20 pixels of a 1080p frame across 80 deg.
            min_apparent_deg: 1.0,
            max_probability: 0.9,
            confidence_sigma: 0.05,
            position_sigma_frac: 0.02,
            size_sigma_frac: 0.1,
        }
    }
}

/// Apparent size of something `size_m` across on the net, as seen in `sight`, rad.
pub fn apparent_size_rad(size_m: f64, sight: &Sight) -> f64 {
    size_m * sight.facing_cos / sight.distance_m
}

/// How well a defect shows, 0..=1 (`q` above): 0 at the visibility limit or the resolution
/// limit, 1 at no distance and infinite size.
pub fn detection_quality(
    distance_m: f64,
    visibility_m: f64,
    apparent_rad: f64,
    min_apparent_rad: f64,
) -> f64 {
    if !(visibility_m > 0.0 && apparent_rad > 0.0) {
        return 0.0;
    }
    let range = 1.0 - (distance_m / visibility_m).powi(2);
    let size = 1.0 - (min_apparent_rad / apparent_rad).powi(2);
    (range.max(0.0) * size.max(0.0)).clamp(0.0, 1.0)
}

/// A defect of the world, placed on its net.
#[derive(Debug, Clone, PartialEq)]
struct PlacedDefect {
    pen: String,
    kind: DefectKind,
    size_m: f64,
    point: NetPoint,
}

/// Finds the world's defects in camera frames, each once.
#[derive(Debug, Clone)]
pub struct Detector {
    cfg: DetectConfig,
    /// Indexed like `world.defects`; `None` for a defect that cannot be placed.
    defects: Vec<Option<PlacedDefect>>,
    reported: Vec<bool>,
    noise: Noise,
}

impl Detector {
    /// A detector for the defects of `world`, its noise drawn from `seed`.
    pub fn new(world: &World, cfg: DetectConfig, seed: u64) -> Self {
        let defects: Vec<_> = world
            .defects
            .iter()
            .map(|d| {
                let pen = world.pens.iter().find(|p| p.id() == d.pen)?;
                let sane = d.size_m.is_finite() && d.size_m > 0.0;
                let point = defect_point(pen, d);
                let finite = [point.position.x, point.position.y, point.position.z]
                    .iter()
                    .all(|v| v.is_finite());
                (sane && finite).then(|| PlacedDefect {
                    pen: d.pen.clone(),
                    kind: d.kind,
                    size_m: d.size_m,
                    point,
                })
            })
            .collect();
        Self {
            cfg,
            reported: vec![false; defects.len()],
            defects,
            noise: Noise::new(seed, NOISE_STREAM),
        }
    }

    /// Indices (into `world.defects`) of defects that name no pen of the world or have no
    /// usable size or position: they can never be found.
    pub fn unplaced(&self) -> Vec<usize> {
        (0..self.defects.len())
            .filter(|&i| self.defects[i].is_none())
            .collect()
    }

    /// True once defect `index` has been reported.
    pub fn is_reported(&self, index: usize) -> bool {
        self.reported.get(index).copied().unwrap_or(false)
    }

    /// One camera frame from `pose` with `visibility_m` of water visibility. `nav_error` is
    /// where the vehicle believes it is minus where it is (zero when only one is known): the
    /// camera measures relative to the vehicle, so the reports carry that error. Returns the
    /// defects found for the first time, in `world.defects` order.
    pub fn look(
        &mut self,
        camera: &Camera,
        pose: &VehiclePose,
        visibility_m: f64,
        nav_error: Position,
        stamp_s: f64,
    ) -> Vec<Detection> {
        let min_apparent = self.cfg.min_apparent_deg.to_radians();
        let mut found = Vec::new();
        for (i, placed) in self.defects.iter().enumerate() {
            let Some(d) = placed else { continue };
            if self.reported[i] {
                continue;
            }
            let Some(sight) = camera.sees(pose, &d.point, visibility_m) else {
                continue;
            };
            let apparent = apparent_size_rad(d.size_m, &sight);
            if apparent < min_apparent {
                continue;
            }
            let quality = detection_quality(sight.distance_m, visibility_m, apparent, min_apparent);
            // Draws happen only for defects in view, in index order: a seed repeats a run.
            if !self.noise.chance(self.cfg.max_probability * quality) {
                continue;
            }
            self.reported[i] = true;
            let sigma = self.cfg.position_sigma_frac * sight.distance_m;
            let p = d.point.position;
            let position = Position::new(
                p.x + nav_error.x + self.noise.gaussian(sigma),
                p.y + nav_error.y + self.noise.gaussian(sigma),
                p.z + nav_error.z + self.noise.gaussian(sigma),
            );
            let confidence =
                (quality + self.noise.gaussian(self.cfg.confidence_sigma)).clamp(0.01, 0.99);
            let size = d.size_m * (1.0 + self.noise.gaussian(self.cfg.size_sigma_frac));
            found.push(Detection {
                stamp_s,
                defect: d.kind,
                position,
                pen: d.pen.clone(),
                confidence,
                size_m: Some(size.max(0.01)),
                picture: None,
            });
        }
        found
    }
}

/// The detector's stream of the actor's seed.
const NOISE_STREAM: u64 = 1;

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::site::NetDefect;
    use std::f64::consts::PI;

    use super::super::fixtures::{cage, hole_north};
    use aquachat_runtime::site::CameraSpec;

    fn world(defects: Vec<NetDefect>) -> World {
        super::super::fixtures::world(vec![cage()], defects)
    }

    /// `standoff` m north of the cage's north side at 2 m depth, looking at it.
    fn facing_north_side(standoff: f64) -> VehiclePose {
        VehiclePose::level(Position::new(2.5 + standoff, 0.0, 2.0), PI)
    }

    #[test]
    fn probability_falls_with_distance_and_with_small_size() {
        let a_min = 1f64.to_radians();
        let at = |d: f64| detection_quality(d, 8.0, 0.3 / d, a_min);
        let qs: Vec<f64> = [0.5, 1.0, 2.0, 4.0, 6.0, 8.0]
            .iter()
            .map(|&d| at(d))
            .collect();
        assert!(qs.windows(2).all(|w| w[0] > w[1]), "{qs:?}");
        assert_eq!(at(8.0), 0.0, "nothing at the edge of visibility");
        let small = detection_quality(2.0, 8.0, 0.05 / 2.0, a_min);
        let large = detection_quality(2.0, 8.0, 0.5 / 2.0, a_min);
        assert!(small < large);
        assert_eq!(detection_quality(2.0, 8.0, 0.5 * a_min, a_min), 0.0);
    }

    #[test]
    fn a_defect_in_view_is_reported_once() {
        let w = world(vec![hole_north(2.0, 0.4)]);
        let mut det = Detector::new(&w, DetectConfig::default(), 7);
        let camera = Camera::new(&CameraSpec::default());
        let pose = facing_north_side(2.0);
        let mut found = Vec::new();
        for k in 0..50 {
            found.extend(det.look(&camera, &pose, 8.0, Position::default(), f64::from(k)));
        }
        assert_eq!(found.len(), 1, "{found:?}");
        let d = &found[0];
        assert_eq!((d.defect, d.pen.as_str()), (DefectKind::Hole, "cage-1"));
        assert!(
            d.position.distance(&Position::new(2.5, 0.0, 2.0)) < 0.3,
            "{d:?}"
        );
        assert!(d.confidence > 0.5 && d.confidence < 1.0, "{d:?}");
        assert!(det.is_reported(0));
    }

    #[test]
    fn a_defect_too_small_or_too_far_is_never_found() {
        // 2 cm at 2 m is 0.57 deg, below the resolution; the 30 cm one beside it shows.
        let speck = NetDefect {
            kind: DefectKind::Vegetation,
            ..hole_north(2.0, 0.02)
        };
        let w = world(vec![speck, hole_north(2.0, 0.3)]);
        let camera = Camera::new(&CameraSpec::default());
        let mut near = Detector::new(&w, DetectConfig::default(), 7);
        for _ in 0..200 {
            near.look(
                &camera,
                &facing_north_side(2.0),
                8.0,
                Position::default(),
                0.0,
            );
        }
        assert!(!near.is_reported(0) && near.is_reported(1));
        // 9 m off, beyond the 8 m visibility, nothing.
        let mut far = Detector::new(&w, DetectConfig::default(), 7);
        for _ in 0..200 {
            far.look(
                &camera,
                &facing_north_side(9.0),
                8.0,
                Position::default(),
                0.0,
            );
        }
        assert!(!far.is_reported(0) && !far.is_reported(1));
    }

    #[test]
    fn the_navigation_error_moves_the_reported_position() {
        let w = world(vec![hole_north(2.0, 0.4)]);
        let cfg = DetectConfig {
            max_probability: 1.0,
            position_sigma_frac: 0.0,
            ..DetectConfig::default()
        };
        let mut det = Detector::new(&w, cfg, 1);
        let camera = Camera::new(&CameraSpec::default());
        let err = Position::new(0.5, -0.2, 0.0);
        let found = det.look(&camera, &facing_north_side(1.0), 8.0, err, 0.0);
        assert_eq!(found.len(), 1);
        assert!(found[0].position.distance(&Position::new(3.0, -0.2, 2.0)) < 1e-9);
    }

    #[test]
    fn the_same_seed_finds_the_same_things_at_the_same_frames() {
        let w = world(
            (0..12)
                .map(|k| NetDefect {
                    bearing_deg: f64::from(k) * 3.0 - 18.0,
                    ..hole_north(1.5 + 0.1 * f64::from(k), 0.2)
                })
                .collect(),
        );
        let run = |seed| {
            let mut det = Detector::new(&w, DetectConfig::default(), seed);
            let camera = Camera::new(&CameraSpec::default());
            (0..40)
                .flat_map(|k| {
                    det.look(
                        &camera,
                        &facing_north_side(5.0),
                        8.0,
                        Position::default(),
                        f64::from(k),
                    )
                })
                .collect::<Vec<_>>()
        };
        let a = run(11);
        assert!(!a.is_empty());
        assert_eq!(a, run(11));
        assert_ne!(a, run(12));
    }

    #[test]
    fn defects_on_unknown_pens_are_set_aside() {
        let mut stray = hole_north(2.0, 0.3);
        stray.pen = "cage-9".into();
        let det = Detector::new(
            &world(vec![hole_north(2.0, 0.3), stray]),
            DetectConfig::default(),
            1,
        );
        assert_eq!(det.unplaced(), vec![1]);
    }
}

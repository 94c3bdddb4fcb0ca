//! Perception as plain code: camera, detector, coverage, sonar and visibility watch put
//! together, fed poses and clock times, answering with the messages to publish. The actor
//! only moves messages between it and the bus.

use aquachat_runtime::msg::{
    CameraImage, Coverage, Detection, EventKind, MissionEvent, Position, Severity,
};
use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{CameraSpec, World};

use super::camera::Camera;
use super::config::{DetectorKind, PerceptionConfig};
use super::coverage::{CoverageMap, CoverageThrottle};
use super::detect::Detector;
use super::pixels::PixelDetector;
use super::pose::VehiclePose;
use super::sonar::Sonar;
use super::visibility::{LowVisibilityWatch, VisibilitySchedule, distance_to_nearest_net};

/// What to publish.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Outputs {
    /// On `perception/detection`.
    pub detections: Vec<Detection>,
    /// On `perception/coverage`.
    pub coverage: Vec<Coverage>,
    /// On `mission/event`.
    pub events: Vec<MissionEvent>,
    /// On `camera/image`.
    pub images: Vec<CameraImage>,
}

impl Outputs {
    /// Appends `more`, keeping the order of each kind.
    pub fn extend(&mut self, more: Outputs) {
        self.detections.extend(more.detections);
        self.coverage.extend(more.coverage);
        self.events.extend(more.events);
        self.images.extend(more.images);
    }
}

/// How urgent a defect is: a hole lets fish out, fouling and weed only need cleaning.
pub fn defect_severity(kind: DefectKind) -> Severity {
    match kind {
        DefectKind::Hole => Severity::Warning,
        _ => Severity::Info,
    }
}

/// How defects are found.
#[derive(Debug, Clone)]
enum Eyes {
    Model(Box<Detector>),
    Pixels(Box<PixelDetector>),
}

/// Simulated perception of one vehicle in one world.
#[derive(Debug, Clone)]
pub struct Perceiver {
    world: World,
    source: String,
    camera: Camera,
    detector: Eyes,
    coverage: CoverageMap,
    throttle: CoverageThrottle,
    sonar: Sonar,
    visibility: VisibilitySchedule,
    low_visibility: LowVisibilityWatch,
}

impl Perceiver {
    /// Perception of `world` as configured; noise from `seed`; events signed by `source`
    /// (the actor's name).
    pub fn new(
        world: &World,
        camera: &CameraSpec,
        cfg: &PerceptionConfig,
        seed: u64,
        source: &str,
    ) -> Self {
        let initial = cfg.visibility_m.unwrap_or(world.water.visibility_m);
        Self {
            world: world.clone(),
            source: source.to_string(),
            camera: Camera::new(camera),
            detector: match cfg.detector {
                DetectorKind::Model => {
                    Eyes::Model(Box::new(Detector::new(world, cfg.detection.clone(), seed)))
                }
                DetectorKind::Image => {
                    Eyes::Pixels(Box::new(PixelDetector::new(world, camera, seed)))
                }
            },
            coverage: CoverageMap::new(world, &cfg.coverage),
            throttle: CoverageThrottle::new(&cfg.coverage, world.pens.len()),
            sonar: Sonar::new(&cfg.sonar, &world.obstacles),
            visibility: VisibilitySchedule::new(initial, &cfg.visibility_changes),
            low_visibility: LowVisibilityWatch::new(cfg.low_visibility.clone()),
        }
    }

    /// Indices of the world's defects that can never be found (unknown pen, bad numbers).
    pub fn unplaced_defects(&self) -> Vec<usize> {
        match &self.detector {
            Eyes::Model(d) => d.unplaced(),
            // Pixels find what the frames show; a defect on no pen is never drawn.
            Eyes::Pixels(_) => (self.world.defects.iter().enumerate())
                .filter(|(_, d)| {
                    self.world.pens.iter().all(|p| p.id() != d.pen)
                        || !(d.size_m.is_finite() && d.size_m > 0.0)
                })
                .map(|(i, _)| i)
                .collect(),
        }
    }

    /// Visibility at clock time `t_s`, m.
    pub fn visibility_at(&self, t_s: f64) -> f64 {
        self.visibility.at(t_s)
    }

    /// True when some net is close enough to `pose` for the camera to see it now: worth
    /// running the inspection video.
    pub fn near_a_net(&self, pose: &VehiclePose, now_s: f64) -> bool {
        let range = self.visibility_at(now_s);
        let p = &pose.position;
        self.world.pens.iter().any(|pen| {
            let (top, bottom) = pen.depth_range();
            pen.distance_to_net(p).abs() <= range && p.z >= top - range && p.z <= bottom + range
        })
    }

    /// The sonar and the visibility watch, on every tick.
    pub fn watch(&mut self, pose: &VehiclePose, now_s: f64) -> Outputs {
        let mut out = Outputs::default();
        for o in self.sonar.ping(pose) {
            tracing::info!(
                x = o.position.x,
                y = o.position.y,
                z = o.position.z,
                radius_m = o.radius_m,
                "sonar: obstacle ahead"
            );
            out.events.push(self.event(
                now_s,
                Severity::Warning,
                EventKind::Obstacle {
                    position: o.position,
                    radius_m: o.radius_m,
                },
            ));
        }
        let visibility_m = self.visibility_at(now_s);
        let distance = distance_to_nearest_net(&self.world, &pose.position);
        if let Some(v) = self.low_visibility.update(visibility_m, distance) {
            tracing::info!(
                visibility_m = v,
                distance_m = distance,
                "visibility too low to see the net"
            );
            out.events.push(self.event(
                now_s,
                Severity::Warning,
                EventKind::LowVisibility { visibility_m: v },
            ));
        }
        out
    }

    /// One video frame from `pose`. `nav_error`: see [`Detector::look`].
    pub fn frame(&mut self, pose: &VehiclePose, nav_error: Position, now_s: f64) -> Outputs {
        self.look(pose, nav_error, now_s, false)
    }

    /// A picture taken on request from `pose`: judged even when it shows what the last
    /// video frame did.
    pub fn capture(&mut self, pose: &VehiclePose, nav_error: Position, now_s: f64) -> Outputs {
        self.look(pose, nav_error, now_s, true)
    }

    fn look(
        &mut self,
        pose: &VehiclePose,
        nav_error: Position,
        now_s: f64,
        every: bool,
    ) -> Outputs {
        let mut out = Outputs::default();
        let visibility_m = self.visibility_at(now_s);
        let found = match &mut self.detector {
            Eyes::Model(d) => d.look(&self.camera, pose, visibility_m, nav_error, now_s),
            Eyes::Pixels(p) => {
                let found = p.look(pose, nav_error, visibility_m, now_s, every);
                if let Some(picture) = p.take_frame() {
                    out.images.push(CameraImage {
                        stamp_s: now_s,
                        capture: every,
                        picture,
                    });
                }
                found
            }
        };
        for d in found {
            let (kind, confidence) = (d.defect, d.confidence);
            tracing::info!(?kind, pen = %d.pen, confidence, "defect found");
            let severity = defect_severity(d.defect);
            out.events.push(self.event(
                now_s,
                severity,
                EventKind::DefectFound {
                    detection: d.clone(),
                },
            ));
            out.detections.push(d);
        }
        // From images, only what the detectors could judge is seen: a net too far or too
        // murky to make out the mesh of was in view but not inspected.
        let seen = match &self.detector {
            Eyes::Model(_) => true,
            Eyes::Pixels(p) => p.resolves_the_mesh(),
        };
        if seen {
            self.coverage.observe(&self.camera, pose, visibility_m);
        }
        out.coverage = self.coverage_updates(now_s);
        out
    }

    /// The pens whose coverage is due for publication (see [`CoverageThrottle`]). Called by
    /// every frame, and on ticks without one, so the last small growth of an inspection
    /// goes out too once its period is over.
    pub fn coverage_updates(&mut self, now_s: f64) -> Vec<Coverage> {
        let mut due = Vec::new();
        for (i, (pen, fraction)) in self.coverage.fractions().enumerate() {
            if self.throttle.due(i, fraction, now_s) {
                tracing::debug!(pen, fraction, "coverage");
                due.push(Coverage {
                    stamp_s: now_s,
                    pen: pen.to_string(),
                    fraction,
                    grid: self.coverage.grid(i),
                });
            }
        }
        due
    }

    fn event(&self, stamp_s: f64, severity: Severity, kind: EventKind) -> MissionEvent {
        MissionEvent {
            stamp_s,
            source: self.source.clone(),
            severity,
            kind,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::site::NetDefect;
    use std::f64::consts::PI;

    use super::super::fixtures::{cage, hole_north, world};

    fn sure_eyes() -> PerceptionConfig {
        let mut cfg = PerceptionConfig {
            detector: DetectorKind::Model,
            ..PerceptionConfig::default()
        };
        cfg.detection.max_probability = 1.0;
        cfg
    }

    /// 2 m off the cage's north side at 2 m depth, looking at it.
    fn at_north_side() -> VehiclePose {
        VehiclePose::level(Position::new(4.5, 0.0, 2.0), PI)
    }

    #[test]
    fn a_hole_is_a_warning_and_fouling_is_news() {
        let fouling = NetDefect {
            kind: DefectKind::Biofouling,
            bearing_deg: 10.0,
            ..hole_north(2.5, 0.4)
        };
        let w = world(vec![cage()], vec![hole_north(2.0, 0.3), fouling]);
        let mut p = Perceiver::new(&w, &CameraSpec::default(), &sure_eyes(), 1, "perception");
        let out = p.frame(&at_north_side(), Position::default(), 3.0);
        let kinds: Vec<_> = out.detections.iter().map(|d| d.defect).collect();
        assert_eq!(kinds, vec![DefectKind::Hole, DefectKind::Biofouling]);
        let severities: Vec<_> = out.events.iter().map(|e| e.severity).collect();
        assert_eq!(severities, vec![Severity::Warning, Severity::Info]);
        assert!(
            out.events
                .iter()
                .all(|e| e.stamp_s == 3.0 && e.source == "perception")
        );
        assert_eq!(out.coverage.len(), 1, "the first look is news");
        assert!(
            p.frame(&at_north_side(), Position::default(), 3.5)
                .detections
                .is_empty()
        );
    }

    #[test]
    fn the_config_visibility_overrides_the_world_then_follows_its_schedule() {
        let mut cfg = sure_eyes();
        cfg.visibility_m = Some(1.0);
        let w = world(vec![cage()], vec![hole_north(2.0, 0.3)]);
        let mut p = Perceiver::new(&w, &CameraSpec::default(), &cfg, 1, "perception");
        assert!(
            !p.near_a_net(&at_north_side(), 0.0),
            "1 m of visibility, 2 m off"
        );
        let out = p.watch(&at_north_side(), 0.0);
        assert!(matches!(
            out.events[..],
            [MissionEvent {
                kind: EventKind::LowVisibility { .. },
                ..
            }]
        ));
        assert!(
            p.frame(&at_north_side(), Position::default(), 0.0)
                .detections
                .is_empty()
        );
        cfg.visibility_changes = vec![super::super::visibility::VisibilityChange {
            from_s: 10.0,
            visibility_m: 6.0,
        }];
        let mut p = Perceiver::new(&w, &CameraSpec::default(), &cfg, 1, "perception");
        assert!(p.near_a_net(&at_north_side(), 10.0));
        assert_eq!(
            p.frame(&at_north_side(), Position::default(), 10.0)
                .detections
                .len(),
            1
        );
    }
}

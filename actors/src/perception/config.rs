//! `[perception]`: the actor's config section, its checks, and the tick plan it implies.

use aquachat_runtime::{ConfigError, ConfigSection};
use serde::Deserialize;
use serde::de::IgnoredAny;

use super::coverage::CoverageConfig;
use super::detect::DetectConfig;
use super::sonar::SonarConfig;
use super::visibility::{LowVisibilityConfig, VisibilityChange};

/// `[perception]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PerceptionConfig {
    /// Inspection video: frames a second while the vehicle is near a net (0: only on
    /// `camera/capture` requests).
    pub frame_hz: f64,
    /// Visibility, m, instead of the world's `water.visibility_m`.
    pub visibility_m: Option<f64>,
    /// Visibility changes over time: `[{ from_s = 120.0, visibility_m = 1.5 }, ...]`.
    pub visibility_changes: Vec<VisibilityChange>,
    /// A pose older than this is not looked from, s (the vehicle stopped publishing).
    pub max_pose_age_s: f64,
    /// Gone to `[vehicle.camera]`: a value here is an error that says so.
    pub camera: Option<IgnoredAny>,
    /// How defects are found: `model` (a probability model of the world's defects, fast) or
    /// `image` (frames rendered and read by pixel detectors, as a real camera's would be).
    pub detector: DetectorKind,
    /// `[perception.detection]`: the model's settings.
    pub detection: DetectConfig,
    /// `[perception.coverage]`.
    pub coverage: CoverageConfig,
    /// `[perception.low_visibility]`.
    pub low_visibility: LowVisibilityConfig,
    /// `[perception.sonar]`.
    pub sonar: SonarConfig,
}

impl Default for PerceptionConfig {
    fn default() -> Self {
        Self {
            frame_hz: 2.0,
            visibility_m: None,
            visibility_changes: Vec::new(),
            max_pose_age_s: 1.0,
            camera: None,
            detector: DetectorKind::Image,
            detection: DetectConfig::default(),
            coverage: CoverageConfig::default(),
            low_visibility: LowVisibilityConfig::default(),
            sonar: SonarConfig::default(),
        }
    }
}

/// `[perception] detector`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DetectorKind {
    /// Which of the world's defects a frame finds, by probability.
    Model,
    /// What rendered frames show, read by the pixel detectors.
    Image,
}

/// The slowest the actor ticks, Hz. Each tick drains the pose streams, and `nav/state` holds
/// 32 messages: 0.64 s at the vehicle's 50 Hz.
pub const MIN_TICK_HZ: f64 = 2.0;

/// How often the actor wakes and how many wakes make one camera frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickPlan {
    /// Between ticks, s.
    pub period_s: f64,
    /// A frame every this many ticks; `None`: frames only on capture requests.
    pub ticks_per_frame: Option<u32>,
}

impl PerceptionConfig {
    /// The tick plan: frames at exactly `frame_hz`, ticks at no less than [`MIN_TICK_HZ`].
    pub fn tick_plan(&self) -> TickPlan {
        if self.frame_hz <= 0.0 {
            return TickPlan {
                period_s: 1.0 / MIN_TICK_HZ,
                ticks_per_frame: None,
            };
        }
        let n = (MIN_TICK_HZ / self.frame_hz).ceil().max(1.0);
        TickPlan {
            period_s: 1.0 / (self.frame_hz * n),
            ticks_per_frame: Some(n as u32),
        }
    }

    /// Every number in range, or the first key that is not, with what it needs.
    pub fn check(&self, section: &ConfigSection) -> Result<(), ConfigError> {
        let err = |key: &str, problem: &str| Err(section.error(key, problem));
        let angle = |key: &str, deg: f64| {
            if deg.is_finite() && deg > 0.0 && deg < 180.0 {
                Ok(())
            } else {
                err(
                    key,
                    &format!("must be an angle in (0, 180) degrees, found {deg}"),
                )
            }
        };
        let non_negative = |key: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                err(key, &format!("must be a number of at least 0, found {v}"))
            }
        };
        if !(self.frame_hz.is_finite() && (0.0..=50.0).contains(&self.frame_hz)) {
            return err(
                "frame_hz",
                &format!(
                    "must be in [0, 50] Hz (0: frames on capture requests only), found {}",
                    self.frame_hz
                ),
            );
        }
        if let Some(v) = self.visibility_m {
            section.positive("visibility_m", v)?;
        }
        for (i, c) in self.visibility_changes.iter().enumerate() {
            if !(c.from_s.is_finite() && c.visibility_m.is_finite() && c.visibility_m > 0.0) {
                return err(
                    "visibility_changes",
                    &format!(
                        "entry {i}: needs a finite from_s and a positive visibility_m, found {c:?}"
                    ),
                );
            }
        }
        section.positive("max_pose_age_s", self.max_pose_age_s)?;
        if self.camera.is_some() {
            return err(
                "camera",
                "moved: the camera is described once, in [vehicle.camera] (hfov_deg, vfov_deg, width_px, height_px)",
            );
        }
        let d = &self.detection;
        section.positive("detection.min_apparent_deg", d.min_apparent_deg)?;
        if !(0.0..=1.0).contains(&d.max_probability) {
            return err(
                "detection.max_probability",
                &format!("must be in [0, 1], found {}", d.max_probability),
            );
        }
        non_negative("detection.confidence_sigma", d.confidence_sigma)?;
        non_negative("detection.position_sigma_frac", d.position_sigma_frac)?;
        non_negative("detection.size_sigma_frac", d.size_sigma_frac)?;
        let c = &self.coverage;
        if !(c.cell_deg.is_finite() && c.cell_deg > 0.0 && c.cell_deg <= 360.0) {
            return err(
                "coverage.cell_deg",
                &format!("must be in (0, 360] degrees, found {}", c.cell_deg),
            );
        }
        section.positive("coverage.cell_m", c.cell_m)?;
        if !(c.max_incidence_deg.is_finite()
            && c.max_incidence_deg > 0.0
            && c.max_incidence_deg <= 90.0)
        {
            return err(
                "coverage.max_incidence_deg",
                &format!("must be in (0, 90] degrees, found {}", c.max_incidence_deg),
            );
        }
        non_negative("coverage.min_change", c.min_change)?;
        section.positive("coverage.period_s", c.period_s)?;
        let v = &self.low_visibility;
        non_negative("low_visibility.margin_m", v.margin_m)?;
        non_negative("low_visibility.hysteresis_m", v.hysteresis_m)?;
        section.positive("low_visibility.within_m", v.within_m)?;
        section.positive("sonar.range_m", self.sonar.range_m)?;
        angle("sonar.hfov_deg", self.sonar.hfov_deg)?;
        angle("sonar.vfov_deg", self.sonar.vfov_deg)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn extract(toml: &str) -> Result<PerceptionConfig, ConfigError> {
        let section = ConfigSection::from_toml("perception", toml);
        let cfg: PerceptionConfig = section.extract()?;
        cfg.check(&section)?;
        Ok(cfg)
    }

    #[test]
    fn an_empty_section_gives_the_defaults() {
        assert_eq!(extract(""), Ok(PerceptionConfig::default()));
    }

    #[test]
    fn nested_sections_and_schedules_are_read() {
        let cfg = extract(
            "frame_hz = 5.0\nvisibility_changes = [{ from_s = 60.0, visibility_m = 1.5 }]\n\
             [sonar]\nrange_m = 30.0\n",
        );
        let cfg = cfg.expect("valid");
        assert_eq!(cfg.frame_hz, 5.0);
        assert_eq!(cfg.sonar.range_m, 30.0);
        assert_eq!(cfg.visibility_changes[0].visibility_m, 1.5);
    }

    #[test]
    fn bad_values_name_their_key() {
        let e = extract("[camera]\nhfov_deg = 90.0\n").expect_err("moved");
        assert_eq!(e.key, "perception.camera");
        assert!(e.problem.contains("[vehicle.camera]"), "{e}");
        let e = extract("frame_hz = -1.0\n").expect_err("negative");
        assert_eq!(e.key, "perception.frame_hz");
        let e = extract("fram_hz = 1.0\n").expect_err("misspelt");
        assert!(e.problem.contains("frame_hz"), "{e}");
        let e = extract("visibility_changes = [{ from_s = 1.0, visibility_m = 0.0 }]\n");
        assert_eq!(
            e.expect_err("zero visibility").key,
            "perception.visibility_changes"
        );
    }

    #[test]
    fn ticks_keep_up_with_the_pose_stream_and_frames_keep_their_rate() {
        let plan = |hz| {
            PerceptionConfig {
                frame_hz: hz,
                ..PerceptionConfig::default()
            }
            .tick_plan()
        };
        assert_eq!(
            plan(2.0),
            TickPlan {
                period_s: 0.5,
                ticks_per_frame: Some(1)
            }
        );
        assert_eq!(
            plan(10.0),
            TickPlan {
                period_s: 0.1,
                ticks_per_frame: Some(1)
            }
        );
        let slow = plan(0.5);
        assert_eq!(slow.ticks_per_frame, Some(4));
        assert!((slow.period_s - 0.5).abs() < 1e-12);
        assert_eq!(plan(0.0).ticks_per_frame, None);
    }
}

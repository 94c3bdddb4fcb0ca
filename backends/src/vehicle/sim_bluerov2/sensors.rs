//! Noisy sensors sampled at their own rates: pressure depth, AHRS, DVL and a USBL fix.

use nalgebra::{Quaternion, UnitQuaternion, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use super::SENSOR_STREAM;
use super::dynamics::State;
use super::{ConfigError, check_at_least};
use crate::noise::Gaussian;

/// Rates (Hz) and standard deviations of the sensors, and the navigation's trust in the fix.
/// A rate of 0 switches a sensor off; a rate above the step rate samples every step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorConfig {
    /// Pressure depth sensor rate, Hz.
    pub depth_rate_hz: f64,
    /// Depth noise, m.
    pub depth_sigma_m: f64,
    /// AHRS rate (attitude and rates), Hz.
    pub ahrs_rate_hz: f64,
    /// Roll and pitch noise, rad.
    pub roll_pitch_sigma_rad: f64,
    /// Yaw (heading) noise, rad.
    pub yaw_sigma_rad: f64,
    /// Angular rate noise, rad/s.
    pub gyro_sigma_rad_s: f64,
    /// DVL rate (body velocity over ground), Hz.
    pub dvl_rate_hz: f64,
    /// DVL noise per body axis, m/s.
    pub dvl_sigma_m_s: f64,
    /// USBL position fix rate, Hz.
    pub usbl_rate_hz: f64,
    /// USBL horizontal noise per NED axis, m.
    pub usbl_sigma_m: f64,
    /// Fraction of the gap between dead reckoning and a USBL fix that the navigation closes
    /// on each fix, in [0, 1]: a complementary filter's gain.
    pub usbl_fix_gain: f64,
}

impl Default for SensorConfig {
    /// Typical of a BlueROV2 with Bar30, its autopilot's AHRS, a Water Linked DVL and USBL.
    fn default() -> Self {
        Self {
            depth_rate_hz: 20.0,
            depth_sigma_m: 0.01,
            ahrs_rate_hz: 50.0,
            roll_pitch_sigma_rad: 0.5_f64.to_radians(),
            yaw_sigma_rad: 1.0_f64.to_radians(),
            gyro_sigma_rad_s: 0.3_f64.to_radians(),
            dvl_rate_hz: 5.0,
            dvl_sigma_m_s: 0.015,
            usbl_rate_hz: 1.0,
            usbl_sigma_m: 0.2,
            usbl_fix_gain: 0.2,
        }
    }
}

impl SensorConfig {
    /// Noise-free sensors sampled every step: the estimate then follows the truth closely.
    pub fn perfect() -> Self {
        Self {
            depth_rate_hz: 1000.0,
            depth_sigma_m: 0.0,
            ahrs_rate_hz: 1000.0,
            roll_pitch_sigma_rad: 0.0,
            yaw_sigma_rad: 0.0,
            gyro_sigma_rad_s: 0.0,
            dvl_rate_hz: 1000.0,
            dvl_sigma_m_s: 0.0,
            usbl_rate_hz: 1000.0,
            usbl_sigma_m: 0.0,
            usbl_fix_gain: 1.0,
        }
    }

    /// Checks that rates and sigmas are finite and not negative, and the gain is in [0, 1].
    pub fn validate(&self) -> Result<(), ConfigError> {
        let fields = [
            ("sensors.depth_rate_hz", self.depth_rate_hz),
            ("sensors.depth_sigma_m", self.depth_sigma_m),
            ("sensors.ahrs_rate_hz", self.ahrs_rate_hz),
            ("sensors.roll_pitch_sigma_rad", self.roll_pitch_sigma_rad),
            ("sensors.yaw_sigma_rad", self.yaw_sigma_rad),
            ("sensors.gyro_sigma_rad_s", self.gyro_sigma_rad_s),
            ("sensors.dvl_rate_hz", self.dvl_rate_hz),
            ("sensors.dvl_sigma_m_s", self.dvl_sigma_m_s),
            ("sensors.usbl_rate_hz", self.usbl_rate_hz),
            ("sensors.usbl_sigma_m", self.usbl_sigma_m),
            ("sensors.usbl_fix_gain", self.usbl_fix_gain),
        ];
        for (field, value) in fields {
            check_at_least(field, value, 0.0)?;
        }
        if self.usbl_fix_gain > 1.0 {
            return Err(ConfigError::new(
                "sensors.usbl_fix_gain",
                format!("must be in [0, 1] (got {})", self.usbl_fix_gain),
            ));
        }
        Ok(())
    }
}

/// What the sensors reported at one instant; `None` where a sensor had no sample due.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Readings {
    /// Depth (NED z), m.
    pub depth_m: Option<f64>,
    /// Attitude from the AHRS (body to NED).
    pub attitude: Option<UnitQuaternion<f64>>,
    /// Body angular rates from the AHRS gyros, rad/s.
    pub rates: Option<Vector3<f64>>,
    /// DVL body velocity over ground, m/s.
    pub velocity: Option<Vector3<f64>>,
    /// USBL horizontal position (north, east), m.
    pub position_fix: Option<Vector2<f64>>,
}

/// When a sensor is next due.
#[derive(Debug, Clone, Copy)]
struct Schedule {
    period_s: f64,
    next_s: f64,
}

impl Schedule {
    fn new(rate_hz: f64) -> Self {
        let period_s = if rate_hz > 0.0 {
            1.0 / rate_hz
        } else {
            f64::INFINITY
        };
        Self {
            period_s,
            next_s: period_s,
        }
    }

    /// True when a sample falls due within half a step of `now` (summed float time drifts,
    /// so exact comparison would drop samples); then books the next one, skipping any
    /// missed when the step is longer than the period.
    fn due(&mut self, now: f64, step_s: f64) -> bool {
        let tolerance = 0.5 * step_s;
        if now + tolerance < self.next_s {
            return false;
        }
        self.next_s += self.period_s;
        if self.next_s <= now + tolerance {
            self.next_s = now + self.period_s;
        }
        true
    }
}

/// The sensor suite with its noise stream.
#[derive(Debug, Clone)]
pub struct Sensors {
    config: SensorConfig,
    noise: Gaussian,
    depth: Schedule,
    ahrs: Schedule,
    dvl: Schedule,
    usbl: Schedule,
}

impl Sensors {
    /// Sensors per `config`, noise from `seed`. The first samples fall one period after
    /// time 0.
    pub fn new(config: &SensorConfig, seed: u64) -> Self {
        Self {
            config: *config,
            noise: Gaussian::new(seed, SENSOR_STREAM),
            depth: Schedule::new(config.depth_rate_hz),
            ahrs: Schedule::new(config.ahrs_rate_hz),
            dvl: Schedule::new(config.dvl_rate_hz),
            usbl: Schedule::new(config.usbl_rate_hz),
        }
    }

    /// The configuration in use.
    pub fn config(&self) -> &SensorConfig {
        &self.config
    }

    /// Samples every sensor due at `time_s`, the end of a step of `step_s`, from the truth.
    pub fn sample(&mut self, time_s: f64, step_s: f64, truth: &State) -> Readings {
        let c = self.config;
        let mut readings = Readings::default();
        if self.depth.due(time_s, step_s) {
            readings.depth_m = Some(truth.position.z + self.noise.scaled(c.depth_sigma_m));
        }
        if self.ahrs.due(time_s, step_s) {
            let heading_error = self.noise.scaled(c.yaw_sigma_rad);
            let tilt_error = Vector3::new(
                self.noise.scaled(c.roll_pitch_sigma_rad),
                self.noise.scaled(c.roll_pitch_sigma_rad),
                0.0,
            );
            // Heading error turns about the world's down axis; tilt error about the body's
            // forward and starboard axes, which for a near-level vehicle are roll and pitch.
            let measured = small_rotation(&Vector3::new(0.0, 0.0, heading_error))
                * truth.attitude
                * small_rotation(&tilt_error);
            readings.attitude = Some(measured);
            readings.rates = Some(truth.rates() + self.noise_vector(c.gyro_sigma_rad_s));
        }
        if self.dvl.due(time_s, step_s) {
            readings.velocity = Some(truth.body_velocity() + self.noise_vector(c.dvl_sigma_m_s));
        }
        if self.usbl.due(time_s, step_s) {
            readings.position_fix = Some(Vector2::new(
                truth.position.x + self.noise.scaled(c.usbl_sigma_m),
                truth.position.y + self.noise.scaled(c.usbl_sigma_m),
            ));
        }
        readings
    }

    fn noise_vector(&mut self, sigma: f64) -> Vector3<f64> {
        Vector3::new(
            self.noise.scaled(sigma),
            self.noise.scaled(sigma),
            self.noise.scaled(sigma),
        )
    }
}

/// The rotation by the small angle vector `angle` (rad), to second order: errors of a few
/// degrees need no trigonometry.
fn small_rotation(angle: &Vector3<f64>) -> UnitQuaternion<f64> {
    let half = angle * 0.5;
    UnitQuaternion::new_normalize(Quaternion::new(1.0, half.x, half.y, half.z))
}

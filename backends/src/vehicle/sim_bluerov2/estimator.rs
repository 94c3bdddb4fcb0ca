//! Navigation from the sensors alone: attitude from the AHRS (propagated with its gyros
//! between samples), velocity from the DVL, horizontal position by dead reckoning corrected
//! towards each USBL fix, depth from the pressure sensor.

use nalgebra::{Quaternion, UnitQuaternion, Vector2, Vector3};

use super::dynamics::State;
use super::sensors::Readings;

/// What the vehicle believes about itself; the controller flies on this, never on the truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// NED position, m.
    pub position: Vector3<f64>,
    /// Body-to-NED attitude.
    pub attitude: UnitQuaternion<f64>,
    /// Body velocity over ground `[u, v, w]`, m/s.
    pub velocity: Vector3<f64>,
    /// Body angular rates `[p, q, r]`, rad/s.
    pub rates: Vector3<f64>,
}

impl Estimate {
    /// ZYX Euler angles `[roll, pitch, yaw]`, rad.
    pub fn euler(&self) -> [f64; 3] {
        let (roll, pitch, yaw) = self.attitude.euler_angles();
        [roll, pitch, yaw]
    }

    /// Depth (NED z), m.
    pub fn depth(&self) -> f64 {
        self.position.z
    }
}

/// A complementary navigation filter: cheap, deterministic and easy to reason about.
#[derive(Debug, Clone)]
pub struct Navigator {
    estimate: Estimate,
    fix_gain: f64,
}

impl Navigator {
    /// Starts from `initial`, the pose known at launch (as after a surface GPS fix), with
    /// `fix_gain` the share of each USBL innovation applied.
    pub fn new(initial: &State, fix_gain: f64) -> Self {
        Self {
            estimate: Estimate {
                position: initial.position,
                attitude: initial.attitude,
                velocity: initial.body_velocity(),
                rates: initial.rates(),
            },
            fix_gain,
        }
    }

    /// The current estimate.
    pub fn estimate(&self) -> &Estimate {
        &self.estimate
    }

    /// Propagates over `dt` seconds, then takes in `readings` taken at the step's end. A
    /// non-positive or non-finite `dt` propagates nothing.
    pub fn update(&mut self, dt: f64, readings: &Readings) {
        let dt = if dt.is_finite() && dt > 0.0 { dt } else { 0.0 };
        let e = &mut self.estimate;
        // Propagate with what was believed over the step.
        e.position += e.attitude * e.velocity * dt;
        // First-order quaternion step: exact enough over one sub-step, and no trigonometry.
        let half = e.rates * (0.5 * dt);
        let turned = e.attitude.quaternion() * Quaternion::new(1.0, half.x, half.y, half.z);
        e.attitude = UnitQuaternion::new_normalize(turned);

        if let Some(attitude) = readings.attitude {
            e.attitude = attitude;
        }
        if let Some(rates) = readings.rates {
            e.rates = rates;
        }
        if let Some(velocity) = readings.velocity {
            e.velocity = velocity;
        }
        if let Some(depth) = readings.depth_m {
            e.position.z = depth;
        }
        if let Some(fix) = readings.position_fix {
            let horizontal = Vector2::new(e.position.x, e.position.y);
            let corrected = horizontal + (fix - horizontal) * self.fix_gain;
            e.position.x = corrected.x;
            e.position.y = corrected.y;
        }
    }
}

//! Simulated BlueROV2: a 6-DoF Fossen model with published parameters, thruster allocation,
//! water current, noisy sensors and a navigation estimator built on those sensors.
//!
//! # Conventions (one place, used everywhere below)
//!
//! - World frame NED: x north, y east, z down, metres; depth = z. Body frame FRD: x forward,
//!   y starboard, z down. Angles in radians; yaw 0 = north, positive yaw turns towards east;
//!   ZYX Euler angles (roll, pitch, yaw) as in Fossen and MAVLink.
//! - `State::attitude` is the unit quaternion that rotates body vectors into the world frame
//!   (Fossen's `R_b^n`), so `world = attitude * body`.
//! - `nu = [u, v, w, p, q, r]`: body linear velocity over ground (m/s) and body angular rates
//!   (rad/s). The water moves at `nu_c`; hydrodynamics see `nu_r = nu - nu_c`.
//! - Equation of motion (Fossen 2011, ch. 6 and 8):
//!   `M_RB nu_dot + C_RB(nu) nu + M_A nu_r_dot + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau`,
//!   which for an irrotational current constant in NED equals
//!   `M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau` (Fossen 2011, Property 8.1).
//! - The body origin is the centre of gravity (`r_G = 0`); the centre of buoyancy is
//!   `Params::buoyancy_centre_m` from it (Heavy: `(0, 0, -0.01)`, 1 cm above, z down).
//!   `W = m g`, `B = rho g V`; `g(eta)` is the restoring term on the left-hand side, so a vehicle
//!   with `W > B` sinks (z grows) and a rolled vehicle is pushed back upright.
//! - `tau` and every thrust are in N and N m, in the body frame, about the CG.
//!
//! Nothing here keeps global state, spawns threads or reads a clock: the caller steps time.

/// ChaCha8 stream numbers: the current and the sensors draw from separate streams of the
/// same seed, so changing a sensor rate does not change the water the vehicle flies in.
const CURRENT_STREAM: u64 = 1;
const SENSOR_STREAM: u64 = 2;

mod backend;
mod current;
mod dynamics;
mod estimator;
mod params;
mod sensors;
mod sim;
mod stabilize;
mod thrusters;

pub use backend::SimBlueRov2;
pub use current::{Current, CurrentConfig, GaussMarkov};
pub use dynamics::{Derivative, Model, State};
pub use estimator::{Estimate, Navigator};
pub use params::{Params, Thruster};
pub use sensors::{Readings, SensorConfig, Sensors};
pub use sim::{MAX_STEP_S, Pose, Sim};
pub use stabilize::AttitudeHold;
pub use thrusters::{Allocator, ThrusterBank};

use std::fmt;

/// A configuration value the simulator cannot run with: which field, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError {
    /// The offending field, as it is named in the configuration (`current.tau_s`).
    pub field: String,
    /// What the field needs, in words a user can act on.
    pub reason: String,
}

impl ConfigError {
    fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

impl std::error::Error for ConfigError {}

/// Checks that `value` is finite and at least `min`; names the field otherwise.
fn check_at_least(field: &str, value: f64, min: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value >= min {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!("must be a finite number >= {min} (got {value})"),
        ))
    }
}

/// Checks that `value` is a finite number.
fn check_finite(field: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!("must be a finite number (got {value})"),
        ))
    }
}

/// Checks that `value` is finite and strictly positive.
fn check_positive(field: &str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!("must be a finite number > 0 (got {value})"),
        ))
    }
}

#[cfg(test)]
mod tests;

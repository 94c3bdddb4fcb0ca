use serde::{Deserialize, Serialize};

use super::{Attitude, BodyRates, BodyVelocity, Position};

/// Navigation state: where the vehicle believes it is (`nav/state`), or where it truly is
/// (`sim/truth`, simulation only).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct NavState {
    /// Clock time of the estimate, s.
    pub stamp_s: f64,
    /// Position, NED, m. Depth is `position.z`.
    pub position: Position,
    /// Attitude, rad.
    pub attitude: Attitude,
    /// Body-frame linear velocity, m/s.
    pub velocity: BodyVelocity,
    /// Body-frame angular velocity, rad/s.
    #[serde(default)]
    pub rates: BodyRates,
}
crate::message!(NavState, "NavState");

/// The normalised body wrench every vehicle backend understands: each axis in [-1, 1] of the
/// vehicle's own authority. ArduSub's MANUAL_CONTROL (x, y, z, r in -1000..1000) and Blueye's
/// motion input are this; the simulated BlueROV2 maps it through its thruster allocation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Wrench {
    /// Forward, [-1, 1].
    pub surge: f64,
    /// Right, [-1, 1].
    pub sway: f64,
    /// Down, [-1, 1].
    pub heave: f64,
    /// Clockwise seen from above, [-1, 1].
    pub yaw: f64,
}

impl Wrench {
    /// No thrust on any axis.
    pub const ZERO: Wrench = Wrench {
        surge: 0.0,
        sway: 0.0,
        heave: 0.0,
        yaw: 0.0,
    };

    /// The same wrench with every axis clamped to [-1, 1]; a NaN axis becomes 0.
    pub fn clamped(self) -> Wrench {
        let c = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) };
        Wrench {
            surge: c(self.surge),
            sway: c(self.sway),
            heave: c(self.heave),
            yaw: c(self.yaw),
        }
    }
}

/// Flight mode of the vehicle's own autopilot, where it has one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleMode {
    /// Thrust follows the wrench directly.
    #[default]
    Manual,
    /// The autopilot holds depth; heave in the wrench is a depth-rate demand.
    DepthHold,
    /// The autopilot keeps attitude level and heading; the wrench trims it.
    Stabilize,
    /// The autopilot holds position on its own (where supported).
    PositionHold,
}

/// `vehicle/command`: what the controller (or a failsafe) asks of the vehicle.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleCommand {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Normalised body wrench.
    pub wrench: Wrench,
    /// Arm (`true`) or disarm (`false`) the thrusters; `None` leaves it as it is.
    #[serde(default)]
    pub arm: Option<bool>,
    /// Change the autopilot mode; `None` leaves it as it is.
    #[serde(default)]
    pub mode: Option<VehicleMode>,
}
crate::message!(VehicleCommand, "VehicleCommand");

/// State of the link between the vehicle interface and the vehicle (or topside).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LinkState {
    /// Telemetry and commands flow.
    #[default]
    Ok,
    /// Messages are late or lost.
    Degraded,
    /// Nothing heard within the timeout.
    Lost,
}

/// Battery state, where the vehicle reports it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Battery {
    /// Remaining charge, 0..=100 %.
    pub percent: f64,
    /// Pack voltage, V, if known.
    #[serde(default)]
    pub voltage_v: Option<f64>,
}

/// `vehicle/status`: health and mode of the vehicle.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct VehicleStatus {
    /// Clock time, s.
    pub stamp_s: f64,
    /// Thrusters armed.
    pub armed: bool,
    /// Current autopilot mode.
    pub mode: VehicleMode,
    /// Link to the vehicle.
    pub link: LinkState,
    /// Battery, if reported.
    #[serde(default)]
    pub battery: Option<Battery>,
    /// Water detected inside a housing.
    #[serde(default)]
    pub leak: bool,
    /// Backend kind that produced this (e.g. `kinematic`, `mavlink`).
    #[serde(default)]
    pub backend: String,
}
crate::message!(VehicleStatus, "VehicleStatus");

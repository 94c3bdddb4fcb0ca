use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::{Attitude, BodyRates, BodyVelocity, Position};

/// Navigation state: where the vehicle believes it is (`nav/state`), or where it truly is
/// (`sim/truth`, simulation only).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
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
    /// False when the vehicle knows only its depth and attitude (no DVL, no acoustic
    /// positioning): `position.x` and `position.y` then say nothing, and nobody may steer
    /// by them.
    #[serde(default = "known")]
    pub position_known: bool,
}
crate::message!(NavState, "NavState");

fn known() -> bool {
    true
}

impl Default for NavState {
    fn default() -> Self {
        Self {
            stamp_s: 0.0,
            position: Position::default(),
            attitude: Attitude::default(),
            velocity: BodyVelocity::default(),
            rates: BodyRates::default(),
            position_known: true,
        }
    }
}

/// The normalised body wrench every vehicle backend understands: each axis in [-1, 1] of the
/// vehicle's own authority. ArduSub's MANUAL_CONTROL (x, y, z, r in -1000..1000) and Blueye's
/// motion input are this; the simulated BlueROV2 maps it through its thruster allocation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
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
    /// The autopilot flies to targets it is given (ArduSub's GUIDED).
    Guided,
    /// The autopilot takes the vehicle to the surface (ArduSub's SURFACE; its failsafes
    /// choose it on a leak or a lost ground station).
    Surface,
    /// A mode of the autopilot's own that has no name here (see
    /// [`VehicleStatus::autopilot_mode`]).
    Other,
}

impl VehicleMode {
    /// The mode in words, as the status line shows it.
    pub fn as_str(self) -> &'static str {
        match self {
            VehicleMode::Manual => "manual",
            VehicleMode::DepthHold => "depth_hold",
            VehicleMode::Stabilize => "stabilize",
            VehicleMode::PositionHold => "position_hold",
            VehicleMode::Guided => "guided",
            VehicleMode::Surface => "surface",
            VehicleMode::Other => "other",
        }
    }
}

/// `vehicle/command`: what the controller (or a failsafe) asks of the vehicle.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum LinkState {
    /// Telemetry and commands flow.
    #[default]
    Ok,
    /// Messages are late or lost.
    Degraded,
    /// Nothing heard within the timeout.
    Lost,
    /// The link is open and the vehicle not heard yet: nothing is known of it.
    Connecting,
}

/// Battery state, where the vehicle reports it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Battery {
    /// Remaining charge, 0..=100 %.
    pub percent: f64,
    /// Pack voltage, V, if known.
    #[serde(default)]
    pub voltage_v: Option<f64>,
}

/// `vehicle/status`: health and mode of the vehicle.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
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
    /// The autopilot's own name for its mode, where it has one (`ALT_HOLD`, `SURFACE`).
    #[serde(default)]
    pub autopilot_mode: Option<String>,
    /// Why the link is lost, as the backend said it ("nothing heard from ArduSub for 1.6 s",
    /// "Blueye App took control of the drone"), while `link` is `lost`; what is awaited
    /// while it is `connecting`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub link_error: Option<String>,
    /// Set while the vehicle's own autopilot has taken over to save it (ArduSub surfacing on
    /// a leak, a lost ground station, a flat battery): what it did and why. Nothing in
    /// AquaChat commands the vehicle meanwhile.
    #[serde(default)]
    pub failsafe: Option<String>,
    /// The last arming or mode order the vehicle refused or left unanswered, and why ("ArduSub
    /// refused to arm: denied (PreArm: Safety switch)"), until it does what was asked or
    /// accepts a later order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refused: Option<String>,
}
crate::message!(VehicleStatus, "VehicleStatus");

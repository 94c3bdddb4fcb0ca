//! The vehicle backend trait: what a simulator or a link to real hardware must do.
//!
//! # A backend for real hardware
//!
//! The vehicle actor calls one method at a time and every call must return promptly: the
//! actor's loop also applies the controller's commands and watches their age. A link to
//! hardware therefore follows one pattern (the `mavlink` and `blueye` backends do; see
//! [`link`](super::link) for the two pieces it is built from):
//!
//! 1. The factory reads and checks the config and opens nothing: `aquachat check` and the
//!    planner build backends to learn their [`Capabilities`], and they must not take the
//!    vehicle from its pilot by doing so.
//! 2. [`connect`](VehicleBackend::connect) opens the link and starts a receive task (and a
//!    send task where the protocol wants a steady stream: heartbeats, a watchdog, the
//!    pilot input an autopilot must keep hearing). The receive task decodes what arrives into
//!    a [`Latest`](super::Latest) that it shares with the backend: newest telemetry only, no
//!    queue. Frames it cannot read are counted and dropped, never a panic.
//! 3. [`update`](VehicleBackend::update) reads that shared state and returns at once: it
//!    never waits for a frame. A link silent for longer than its timeout is an error
//!    ([`LinkWatch`](super::LinkWatch): [`VehicleError::Link`]), within a bounded time; the
//!    vehicle actor then reports the link lost and publishes no stale navigation, so the
//!    controller stops the thrusters and the task manager stops the mission. Each part of
//!    the navigation is aged on its own: attitude that stopped coming while heartbeats go on
//!    is no navigation either. Before the vehicle is first heard, `update` is a
//!    [`VehicleError::Connecting`], never telemetry made up from nothing. When the vehicle
//!    is heard again, `update` succeeds again: a backend reconnects by itself.
//! 4. Orders that the vehicle acknowledges (arming, a mode) are sent by the backend's own
//!    task, and `arm` and `set_mode` return once the order is on its way: the vehicle actor
//!    never waits for an answer. A refusal, or no answer, comes back in a later status
//!    ([`VehicleStatus::refused`](crate::msg::VehicleStatus::refused)).
//! 5. Time comes from the deployment's clock ([`BackendInit::clock`](crate::BackendInit)),
//!    never from the system: under a scaled clock (`[clock] factor`) a heartbeat "every
//!    second" is every second of that clock, like every other actor's second.
//! 6. Vendor conventions (units, signs, frames) are converted in the backend: past it,
//!    everything is NED/FRD, radians and the normalised [`Wrench`].

use async_trait::async_trait;

use crate::msg::{NavState, VehicleMode, VehicleStatus, Wrench};
use crate::site::Navigation;

/// What a vehicle backend can do. Read, not decoration: the vehicle actor refuses modes not
/// listed, plan validation refuses work that needs a position the vehicle does not know, and
/// a site deeper than the depth rating does not load.
#[derive(Debug, Clone, PartialEq)]
pub struct Capabilities {
    /// Backend kind (`kinematic`, `sim_bluerov2`, `mavlink`, `blueye`).
    pub kind: &'static str,
    /// True when the vehicle is simulated (it then also reports its true state).
    pub simulated: bool,
    /// Which wrench axes move the vehicle: surge, sway, heave, yaw.
    pub axes: [bool; 4],
    /// Top speed through the water, m/s.
    pub max_speed_m_s: f64,
    /// Depth rating, m.
    pub max_depth_m: Option<f64>,
    /// Modes `set_mode` accepts.
    pub modes: Vec<VehicleMode>,
    /// What the vehicle knows of where it is.
    pub navigation: Navigation,
}

/// Everything a backend reports at one update.
#[derive(Debug, Clone, PartialEq)]
pub struct Telemetry {
    /// Navigation estimate (from the vehicle's sensors).
    pub nav: NavState,
    /// Health and mode.
    pub status: VehicleStatus,
    /// The true state, simulated vehicles only.
    pub truth: Option<NavState>,
}

/// A vehicle backend failed.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum VehicleError {
    /// The link to the vehicle is down or broken.
    #[error("vehicle link: {0}")]
    Link(String),
    /// The link is open and the vehicle not heard yet (or not all that navigation needs):
    /// nothing is known of it, which is not the same as having lost it.
    #[error("waiting for the vehicle: {0}")]
    Connecting(String),
    /// The vehicle refused a command (not armed, mode not supported).
    #[error("vehicle refused: {0}")]
    Rejected(String),
    /// Nothing heard from the vehicle in time.
    #[error("vehicle did not answer within {0:.1} s")]
    Timeout(f64),
    /// The vehicle reports a fault.
    #[error("vehicle fault: {0}")]
    Fault(String),
}

impl VehicleError {
    /// True for the errors of a link that may come back (lost, silent, not up yet): the
    /// vehicle actor reports them and goes on.
    pub fn is_link(&self) -> bool {
        matches!(
            self,
            VehicleError::Link(_) | VehicleError::Timeout(_) | VehicleError::Connecting(_)
        )
    }
}

/// A vehicle: simulated, or a link to real hardware. Driven by the vehicle actor, one call at
/// a time. Every method must return promptly: a link that hangs is a `Timeout`, not a wait
/// (see the [module docs](self) for the pattern a hardware link follows).
///
/// The wrench is the common ground: a normalised body wrench, each axis in [-1, 1] of the
/// vehicle's authority. The backend maps it to its thrusters or to its autopilot's input.
#[async_trait]
pub trait VehicleBackend: Send {
    /// What this vehicle can do. Known from the config alone, before `connect`.
    fn capabilities(&self) -> Capabilities;

    /// Opens the link (serial port, UDP, TCP) and starts its receive task. Called by the
    /// vehicle actor's `start`; the default does nothing (simulators).
    async fn connect(&mut self) -> Result<(), VehicleError> {
        Ok(())
    }

    /// Arms or disarms the thrusters. Returns once the order is given, not once the
    /// vehicle has carried it out: a link error when it cannot be given now, a
    /// [`VehicleError::Rejected`] for an order the backend knows the vehicle refuses.
    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError>;

    /// Changes the autopilot mode (one of [`Capabilities::modes`]); returns as `arm` does.
    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError>;

    /// Sets the wrench, held until the next call.
    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError>;

    /// Takes a still with the vehicle's own camera, where it has one (a Blueye's). The
    /// default does nothing: a simulated camera lives in perception.
    async fn capture(&mut self) -> Result<(), VehicleError> {
        Ok(())
    }

    /// Brings the state up to clock time `now_s` and reports it: a simulator integrates its
    /// model up to `now_s`; a hardware link returns the newest telemetry it has, a
    /// [`VehicleError::Link`] when the vehicle has been silent too long, or a
    /// [`VehicleError::Connecting`] before it is first heard.
    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError>;

    /// Neutral thrust, then disarm. Called when the vehicle actor stops for any reason.
    async fn safe_state(&mut self) -> Result<(), VehicleError> {
        self.command(Wrench::ZERO).await?;
        self.arm(false).await
    }

    /// Releases the link (hands control back, closes sockets). Called after `safe_state`
    /// when the vehicle actor stops; the default does nothing.
    async fn disconnect(&mut self) -> Result<(), VehicleError> {
        Ok(())
    }
}

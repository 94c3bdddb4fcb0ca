//! The `mavlink` backend: a BlueROV2 (or any ArduSub vehicle) flown as a second ground
//! station beside QGroundControl and BlueOS, over UDP, TCP or a serial port, with the
//! `mavlink` crate's ardupilotmega dialect and MAVLink 2.
//!
//! ```toml
//! [vehicle]
//! backend = "mavlink"
//!
//! [vehicle.mavlink]
//! connection = "udpout:192.168.2.2:14550"   # BlueOS's GCS server link, from topside
//! position = "none"                          # "local_position_ned" with a DVL
//! ```
//!
//! What goes out: a ground station heartbeat every second (`MAV_TYPE_GCS`, system
//! `gcs_sysid`); arming and mode changes as COMMAND_LONG, each acknowledgement checked by a
//! task of its own (a refusal, or no answer, is `vehicle/status.refused`); the
//! message rates it needs (MAV_CMD_SET_MESSAGE_INTERVAL, asked again whenever the vehicle
//! returns); the controller's wrench as MANUAL_CONTROL (see [`ardusub`] for the axes), at
//! least `manual_control_hz` and neutral while idle. What comes in, from the vehicle's system
//! and autopilot component only (frames of other systems on the wire are counted and left):
//! attitude (ATTITUDE), depth (VFR_HUD, else GLOBAL_POSITION_INT), a position only where
//! ArduSub has one (LOCAL_POSITION_NED, with `position = "local_position_ned"`), battery
//! (SYS_STATUS), warnings (STATUSTEXT).
//!
//! ArduSub's own failsafes come first: a mode AquaChat did not set (SURFACE on a leak or a
//! lost ground station), or a vehicle disarmed under it, is reported in
//! `vehicle/status.failsafe` with the autopilot's own warning, and nothing in AquaChat fights
//! it (the controller's arbiter sends neutral input only). Nothing heard from the vehicle for
//! `link_timeout_s` is a lost link, and so is attitude or depth that stopped coming for as
//! long, or a heartbeat for a second longer (one lost on the wire is no lost link); a TCP or
//! serial link is reopened by itself and a UDP link simply heard again. Until the vehicle
//! has sent its heartbeat, attitude and depth, the link is `connecting`.

pub mod ardusub;
mod backend;
mod commander;
pub mod config;
pub mod frames;
mod link;
pub mod state;
#[cfg(test)]
mod tests;
mod transport;

pub use backend::Mavlink;
pub use config::{Connection, MavlinkConfig, PositionSource};
/// The dialect the backend speaks (ardupilotmega, with the common messages), for peers and
/// tools written beside it.
pub use mavlink::MavHeader;
pub use mavlink::dialects::ardupilotmega as dialect;

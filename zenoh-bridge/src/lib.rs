//! AquaChat over Zenoh: one deployment file across a topside and a vehicle computer.
//!
//! [`BridgePlan::for_host`] works out, from the deployment's declared ports, which topics
//! cross between this host and the others; [`Bridge::start`] carries exactly those over
//! Zenoh, announces this host with a liveliness token, watches the others ([`link`]) and
//! measures the one-way delay of what it receives ([`delay`]). Actor code does not change.
//!
//! Zenoh needs a multi-thread tokio runtime.

pub mod bridge;
pub mod config;
pub mod delay;
pub mod keys;
pub mod link;
pub mod qos;
mod snapshot;

pub use bridge::{Bridge, BridgeError, BridgePlan, EXTERNAL_INPUTS, ZENOH_ORIGIN};
pub use config::HostConfig;
pub use delay::DelayFigures;
pub use keys::Keys;
pub use qos::Qos;

/// Zenoh itself, for tests and tools that talk to a deployment directly.
pub use zenoh;

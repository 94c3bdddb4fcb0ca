//! The `blueye` backend: a Blueye drone over its protocol v3 (HTTP, ZeroMQ, protobuf), as the
//! official `blueye.sdk` speaks it.
//!
//! ```toml
//! [vehicle]
//! backend = "blueye"
//!
//! [vehicle.blueye]
//! address = "192.168.1.101"   # the drone on its Wi-Fi or tether
//! ```
//!
//! Without a DVL a Blueye knows its depth and heading, not where it is: plans that go
//! somewhere are refused, and hold, capture and surface fly. Its conventions (degrees,
//! heave and yaw signs) are converted in [`convert`]; nothing past this backend knows Blueye.

mod backend;
pub mod config;
pub mod convert;
pub mod proto;

pub use backend::{Blueye, message};
pub use config::{BlueyeConfig, BlueyePosition};

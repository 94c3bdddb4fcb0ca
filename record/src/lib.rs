//! # Recordings
//!
//! A run's topics, every message with the time it was published, in an MCAP file
//! (<https://mcap.dev>): JSON messages, each channel with its type's JSON schema, so that
//! Foxglove, the `mcap` command line and the MCAP readers of every language open it without
//! this code. Beside the bus topics, channels in Foxglove's own schemas draw the vehicle and
//! the pens in its 3-D panel.
//!
//! - [`recorder`]: the tap on the bus and the writer thread (`run --record`, `[record]`);
//! - [`recording`]: reading a file back, a killed writer's file included;
//! - [`replay`]: the actor that publishes a recording back onto the bus (`aquachat replay`);
//! - [`config`]: `[record]` in a deployment file;
//! - [`foxglove`]: the frames and well-known schemas.

pub mod config;
pub mod foxglove;
pub mod recorder;
pub mod recording;
pub mod replay;

pub use config::RecordConfig;
pub use recorder::{RecordError, RecordOptions, RecordStats, Recorder};
pub use recording::{ReadError, Recorded, Recording};
pub use replay::Replay;

/// Registers the `replay` actor kind.
pub fn register(registry: &mut aquachat_runtime::Registry) {
    registry.add_actor(replay::KIND, replay::ABOUT, replay::Replay::factory);
}

#[cfg(test)]
mod tests;

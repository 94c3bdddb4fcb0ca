//! The message vocabulary: what travels on the standard topics (see [`crate::topics`]).
//!
//! Conventions: world frame NED (x north, y east, z down, metres; depth = z), body frame FRD,
//! angles in radians, yaw 0 = north, as in Fossen and MAVLink. Every message carries
//! `stamp_s`, the deployment clock's time when it was made. Field names here are a wire
//! contract for out-of-process plugins (JSON over Zenoh): change them only with a version bump.

mod control;
mod geometry;
mod mission;
mod perception;
mod system;
mod vehicle;

pub use control::*;
pub use geometry::*;
pub use mission::*;
pub use perception::*;
pub use system::*;
pub use vehicle::*;

/// Implements [`crate::Message`] for a type under a stable name.
#[macro_export]
macro_rules! message {
    ($ty:ty, $name:literal) => {
        impl $crate::Message for $ty {
            const TYPE_NAME: &'static str = $name;
        }
    };
}

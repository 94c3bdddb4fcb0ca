//! Vehicle backends.

pub mod kinematic;

use aquachat_runtime::Registry;

/// Registers the vehicle backends.
pub fn register(registry: &mut Registry) {
    registry.add_vehicle(
        "kinematic",
        "the paper's kinematic model: first-order velocity response, no dynamics",
        kinematic::Kinematic::factory,
    );
}

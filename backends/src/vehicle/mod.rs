//! Vehicle backends.

#[cfg(feature = "blueye")]
pub mod blueye;
pub mod kinematic;
#[cfg(feature = "mavlink")]
pub mod mavlink;
#[cfg(feature = "sim")]
pub mod sim_bluerov2;
pub mod sim_core;

use aquachat_runtime::Registry;

/// Registers the vehicle backends.
pub fn register(registry: &mut Registry) {
    registry.add_vehicle(
        "kinematic",
        "the paper's kinematic model: first-order velocity response, no dynamics",
        kinematic::Kinematic::factory,
    );
    #[cfg(feature = "blueye")]
    registry.add_vehicle(
        "blueye",
        "a Blueye drone over its protocol v3 (HTTP, ZeroMQ, protobuf), as Blueye's SDK speaks it",
        blueye::Blueye::factory,
    );
    #[cfg(feature = "mavlink")]
    registry.add_vehicle(
        "mavlink",
        "ArduSub (a BlueROV2) over MAVLink 2, as a second ground station: UDP, TCP or serial",
        mavlink::Mavlink::factory,
    );
    #[cfg(feature = "sim")]
    registry.add_vehicle(
        "sim_bluerov2",
        "6-DoF BlueROV2 (Fossen model, von Benzon et al. 2022), thrusters, current, noisy sensors",
        sim_bluerov2::SimBlueRov2::factory,
    );
}

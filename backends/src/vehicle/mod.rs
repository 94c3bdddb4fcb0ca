//! Vehicle backends.

pub mod kinematic;
#[cfg(feature = "sim")]
pub mod sim_bluerov2;

use aquachat_runtime::Registry;

/// Registers the vehicle backends.
pub fn register(registry: &mut Registry) {
    registry.add_vehicle(
        "kinematic",
        "the paper's kinematic model: first-order velocity response, no dynamics",
        kinematic::Kinematic::factory,
    );
    #[cfg(feature = "sim")]
    registry.add_vehicle(
        "sim_bluerov2",
        "6-DoF BlueROV2 (Fossen model, von Benzon et al. 2022), thrusters, current, noisy sensors",
        sim_bluerov2::SimBlueRov2::factory,
    );
}

//! Physics with known answers, allocation, and whole-vehicle behaviour.

mod allocation;
mod behaviour;
mod physics;

use super::{CurrentConfig, Params, Pose, SensorConfig, Sim};

/// `params` with its volume set so that `B = W` exactly.
fn neutral(mut params: Params) -> Params {
    params.displaced_volume_m3 = params.mass_kg / params.water_density_kg_m3;
    params
}

/// `params` with no restoring force or moment at all: `B = W` and `r_B = r_G`.
fn no_restoring(params: Params) -> Params {
    let mut params = neutral(params);
    params.buoyancy_centre_m = [0.0; 3];
    params
}

/// A vehicle at 5 m depth heading north, perfect sensors, still water.
fn sim_at_depth(params: Params) -> Sim {
    Sim::new(
        params,
        SensorConfig::perfect(),
        CurrentConfig::default(),
        7,
        Pose {
            position: [0.0, 0.0, 5.0],
            yaw: 0.0,
        },
    )
    .expect("presets are valid")
}

/// Positive root of `linear x + quadratic x^2 = force`.
fn damping_balance(force: f64, linear: f64, quadratic: f64) -> f64 {
    if quadratic == 0.0 {
        return force / linear;
    }
    (-linear + (linear * linear + 4.0 * quadratic * force).sqrt()) / (2.0 * quadratic)
}

/// Relative difference, safe at zero.
fn relative_error(actual: f64, expected: f64) -> f64 {
    (actual - expected).abs() / expected.abs().max(1e-12)
}

//! The simulated vehicle that `aquachat sim-serve` serves over a real vehicle's protocol.

use aquachat_runtime::backend::VehicleBackend;
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{Clock, Deployment, Registry};
use serde::Deserialize;

/// The simulators a vehicle section may choose.
const SIMULATORS: [&str; 2] = ["sim_bluerov2", "kinematic"];

#[derive(Deserialize)]
struct VehicleSection {
    backend: String,
}

/// The deployment's simulated vehicle, on `clock`, and its kind: the deployment's own when
/// `[vehicle] backend` names a simulator; otherwise (a deployment written for the real
/// vehicle, `backend = "mavlink"`) the simulated BlueROV2 of `[vehicle.sim_bluerov2]`, in the
/// same world. The error says what is wrong, in the deployment's terms.
pub fn simulated_vehicle(
    deployment: &Deployment,
    registry: &Registry,
    clock: &Clock,
) -> Result<(Box<dyn VehicleBackend>, &'static str), String> {
    let entry = deployment
        .actors_of_kind(aquachat_actors::vehicle::KIND)
        .next()
        .ok_or("the deployment has no actor of kind `vehicle` to simulate")?;
    let section = deployment.actor_section(entry);
    let chosen = section
        .extract::<VehicleSection>()
        .map_err(|e| e.to_string())?
        .backend;
    let kind = SIMULATORS
        .into_iter()
        .find(|k| *k == chosen)
        .unwrap_or("sim_bluerov2");
    let sim = registry
        .vehicle(
            kind,
            &section.sub("backend"),
            &BackendInit {
                owner: &entry.name,
                config: section.sub(kind),
                site: &deployment.site,
                seed: deployment.actor_seed(&entry.name),
                clock: clock.clone(),
            },
        )
        .map_err(|e| e.to_string())?;
    Ok((sim, kind))
}

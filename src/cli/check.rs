//! `aquachat check <deployment> [--graph]`.

use std::path::Path;

use aquachat_runtime::launch::{Prepared, prepare};
use aquachat_runtime::{Deployment, Registry};
use aquachat_zenoh::BridgePlan;

use super::report_error;

pub fn run(registry: &Registry, path: &Path, graph: bool, here: Option<&str>) -> u8 {
    let deployment = match Deployment::load(path) {
        Ok(d) => d,
        Err(e) => return report_error(&e),
    };
    let prepared = match prepare(registry, &deployment, None) {
        Ok(p) => p,
        Err(e) => return report_error(&e),
    };
    let hosts = deployment.hosts();
    // Every host of a split deployment must be able to start its bridge; the files of the
    // host this machine is (`--host`) must be here.
    if let Some(h) = here
        && !hosts.iter().any(|x| x == h)
    {
        eprintln!(
            "error: no actor runs on host `{h}` (the actors' hosts: {})",
            hosts.join(", ")
        );
        return super::EXIT_CONFIG;
    }
    for host in &hosts {
        let is_here = here == Some(host.as_str());
        if let Err(e) = BridgePlan::check(&deployment, &prepared.graph, host, is_here) {
            return report_error(&e);
        }
    }
    if let Some(unknown) = unused_host_sections(&deployment, &hosts) {
        return report_error(&unknown);
    }
    println!(
        "ok: deployment `{}`: {} actors on {} host{}, {} topics",
        deployment.info.name,
        prepared.all.len(),
        hosts.len(),
        if hosts.len() == 1 { "" } else { "s" },
        prepared.graph.topics.len()
    );
    print_vehicle(&prepared.deployment.site.vehicle);
    if graph {
        print_graph(&prepared, &hosts);
    } else {
        print_actors(&prepared);
    }
    0
}

/// A `[hosts.X]` section for a host no actor runs on: a misspelt host name.
fn unused_host_sections(
    deployment: &Deployment,
    hosts: &[String],
) -> Option<aquachat_runtime::config::ConfigErrors> {
    let section = deployment.section("hosts");
    let unknown: Vec<_> = section
        .keys()
        .into_iter()
        .filter(|k| !hosts.contains(k))
        .map(|k| {
            section.error(
                &k,
                format!(
                    "no actor runs on host `{k}` (the actors' hosts: {})",
                    hosts.join(", ")
                ),
            )
        })
        .collect();
    (!unknown.is_empty()).then_some(aquachat_runtime::config::ConfigErrors(unknown))
}

/// What plans are checked against: the vehicle as its backend describes it.
fn print_vehicle(v: &aquachat_runtime::site::VehicleProfile) {
    if v.backend.is_empty() {
        return;
    }
    let knows = match &v.navigation {
        aquachat_runtime::site::Navigation::Position => "knows its position".to_string(),
        aquachat_runtime::site::Navigation::DepthAndHeading { missing } => {
            format!("depth and heading only, no position estimate ({missing})")
        }
    };
    let rated = v
        .depth_rating_m
        .map(|d| format!(", rated to {d} m"))
        .unwrap_or_default();
    println!("  vehicle: {} ({knows}{rated})", v.backend);
}

fn print_actors(prepared: &Prepared) {
    for (name, host, kind, ports) in &prepared.all {
        let names = |ports: &[aquachat_runtime::actor::Port]| {
            ports
                .iter()
                .map(|p| p.spec.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        println!("  {name} ({kind}) on {host}");
        println!("    in:  {}", names(ports.inputs()));
        println!("    out: {}", names(ports.outputs()));
    }
}

/// Each topic with its type, who produces it and who consumes it, host by host; topics that
/// cross hosts (the ones the Zenoh bridge carries) are marked `<=>`.
fn print_graph(prepared: &Prepared, hosts: &[String]) {
    let split = hosts.len() > 1;
    for (name, topic) in &prepared.graph.topics {
        let at = |list: &[(String, String)]| {
            if list.is_empty() {
                let runtime = aquachat_runtime::wiring::RUNTIME_TOPICS.contains(&name.as_str());
                return if runtime { "(runtime)" } else { "-" }.to_string();
            }
            list.iter()
                .map(|(actor, host)| {
                    if split {
                        format!("{actor}@{host}")
                    } else {
                        actor.clone()
                    }
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mark = if topic.crosses_hosts() { "<=>" } else { "->" };
        println!(
            "  {name} [{}]: {} {mark} {}",
            topic.spec.type_name,
            at(&topic.producers),
            at(&topic.consumers)
        );
    }
    if split {
        println!("  (<=> crosses hosts over Zenoh; -> stays in one process)");
    }
}

//! `aquachat check <deployment>`.

use std::path::Path;

use aquachat_runtime::launch::prepare;
use aquachat_runtime::{Deployment, Registry};

use super::report_error;

pub fn run(registry: &Registry, path: &Path) -> u8 {
    let deployment = match Deployment::load(path) {
        Ok(d) => d,
        Err(e) => return report_error(&e),
    };
    let prepared = match prepare(registry, &deployment, None) {
        Ok(p) => p,
        Err(e) => return report_error(&e),
    };
    let hosts = deployment.hosts();
    println!(
        "ok: deployment `{}`: {} actors on {} host{}, {} topics",
        deployment.info.name,
        prepared.all.len(),
        hosts.len(),
        if hosts.len() == 1 { "" } else { "s" },
        prepared.graph.topics.len()
    );
    for (name, host, kind, ports) in &prepared.all {
        let inputs: Vec<&str> = ports
            .inputs()
            .iter()
            .map(|p| p.spec.name.as_str())
            .collect();
        let outputs: Vec<&str> = ports
            .outputs()
            .iter()
            .map(|p| p.spec.name.as_str())
            .collect();
        println!("  {name} ({kind}) on {host}");
        println!("    in:  {}", inputs.join(", "));
        println!("    out: {}", outputs.join(", "));
    }
    0
}

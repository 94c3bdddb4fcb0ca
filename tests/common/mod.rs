//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod console;
pub mod peers;

use std::path::PathBuf;
use std::time::Duration;

use aquachat_runtime::{Bus, Deployment, Registry, Supervisor, prepare};

/// The fixed sections every test deployment needs (paper world, sim clock).
pub const SITE: &str = r#"
[deployment]
name = "test"
[clock]
mode = "sim"
seed = 1
[world]
base = { x = -10.0, y = -7.0 }
[[world.pens]]
shape = "cylinder"
id = "cage-1"
center = { x = 0.0, y = 0.0 }
diameter_m = 5.0
depth_m = 5.0
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
"#;

/// A deployment from the fixed sections and `rest` (actors and their sections).
pub fn deployment(rest: &str) -> Deployment {
    match Deployment::from_toml_str(&format!("{SITE}\n{rest}")) {
        Ok(d) => d,
        Err(e) => panic!("test deployment does not load:\n{e}"),
    }
}

/// The same with the wall clock.
pub fn wall_deployment(rest: &str) -> Deployment {
    let text = format!("{SITE}\n{rest}").replace("mode = \"sim\"", "mode = \"wall\"");
    match Deployment::from_toml_str(&text) {
        Ok(d) => d,
        Err(e) => panic!("test deployment does not load:\n{e}"),
    }
}

/// `config/sim.toml` on the wall clock, `factor` times real time.
pub fn sim_on_wall_clock(factor: f64) -> Deployment {
    Deployment::load_with("config/sim.toml", false)
        .and_then(|d| d.with_override("clock.mode", "wall"))
        .and_then(|d| d.with_override("clock.factor", factor))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Starts `deployment` on the current runtime with a bus the test can tap.
pub fn start(registry: &Registry, deployment: &Deployment) -> (Bus, Supervisor) {
    let prepared = match prepare(registry, deployment, None) {
        Ok(p) => p,
        Err(e) => panic!("does not prepare:\n{e}"),
    };
    let bus = Bus::new();
    let sup = Supervisor::start(prepared, &bus);
    (bus, sup)
}

/// The `aquachat` binary built for these tests.
pub fn aquachat() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_aquachat"))
}

/// Runs `cmd` (an `aquachat` command line), which must succeed, and reads the one JSON object
/// it prints; its stderr is in the panic otherwise.
pub fn json_of(cmd: &mut std::process::Command) -> serde_json::Value {
    let out = cmd.output().expect("the command runs");
    assert!(
        out.status.success(),
        "{:?} failed: {}",
        cmd,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{cmd:?}: not one JSON object ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// A scratch file under cargo's per-test temp dir.
pub fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write scratch file");
    path
}

/// `config/sim.toml` as text.
pub fn sim_toml() -> String {
    std::fs::read_to_string("config/sim.toml").expect("config/sim.toml")
}

/// A generous real-time limit for waits in tests (machines here are noisy).
pub const PATIENCE: Duration = Duration::from_secs(30);

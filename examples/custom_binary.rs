//! Your own `aquachat`, with a plugin linked in: the whole program.
//!
//! ```text
//! cargo run --release --example custom_binary -- run config/sim-battery.toml \
//!     --command "Inspect the entire net cage"
//! ```
//!
//! It has every subcommand of `aquachat` (`check`, `plan`, `run` ...), and its deployments may
//! name the plugin's kind (`battery_monitor`) next to the built-in ones. To add an actor of
//! your own, write a crate like `plugins/battery-monitor` and call its `register` here.

use std::process::ExitCode;

fn main() -> ExitCode {
    let mut registry = aquachat::builtin_registry();
    aquachat_plugin_battery::register(&mut registry);
    aquachat::cli::main(registry)
}

//! # A battery monitor: an AquaChat actor plugin, start to finish
//!
//! This crate is the model to copy when you write an actor of your own. It watches
//! `vehicle/status` and raises a `mission/event` when the battery runs low, once per crossing:
//! a warning first, then a critical event that the replanner answers by surfacing.
//!
//! The three pieces of any plugin:
//!
//! 1. **Config**: a struct that `serde` reads from the actor's own section of the deployment
//!    file. `deny_unknown_fields` makes a misspelt key an error that names the file and key.
//! 2. **Actor**: implements [`Actor`]: `ports()` declares what it reads and writes (the
//!    runtime refuses anything else and checks the wiring before anything runs), `run()` does
//!    the work through the [`Context`].
//! 3. **Registration**: [`register`] adds a factory under a kind name. A user's binary calls
//!    it next to the built-in kinds (see `examples/custom_binary.rs` in the workspace):
//!
//! ```ignore
//! fn main() -> std::process::ExitCode {
//!     let mut registry = aquachat::builtin_registry();
//!     aquachat_plugin_battery::register(&mut registry);
//!     aquachat::cli::main(registry)
//! }
//! ```
//!
//! and a deployment file names the kind:
//!
//! ```toml
//! [actors]
//! battery = { kind = "battery_monitor" }
//!
//! [battery]
//! warn_percent = 30.0
//! critical_percent = 15.0
//! ```
//!
//! The detection logic ([`BatteryWatch`]) is plain code with its own tests; the actor only
//! feeds it messages. Keep your plugins the same way: the algorithm apart from the actor.

use aquachat_runtime::msg::{EventKind, MissionEvent, Severity};
use aquachat_runtime::topics::{MISSION_EVENT, VEHICLE_STATUS};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Registry, async_trait,
};
use serde::Deserialize;

/// The kind name deployment files use.
pub const KIND: &str = "battery_monitor";

/// Registers the battery monitor under [`KIND`].
pub fn register(registry: &mut Registry) {
    registry.add_actor(
        KIND,
        "raises mission/event when the battery runs low (example plugin)",
        BatteryMonitor::factory,
    );
}

/// The actor's config section.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BatteryConfig {
    /// A warning below this charge, %.
    pub warn_percent: f64,
    /// A critical event below this charge, %.
    pub critical_percent: f64,
    /// A level re-arms once the charge is this far above it again, %.
    pub hysteresis_percent: f64,
}

impl Default for BatteryConfig {
    fn default() -> Self {
        Self {
            warn_percent: 30.0,
            critical_percent: 15.0,
            hysteresis_percent: 5.0,
        }
    }
}

/// Threshold crossing with hysteresis: plain code, no actor in sight.
#[derive(Debug, Clone)]
pub struct BatteryWatch {
    cfg: BatteryConfig,
    warned: bool,
    critical: bool,
}

impl BatteryWatch {
    /// A watch with both levels armed.
    pub fn new(cfg: BatteryConfig) -> Self {
        Self {
            cfg,
            warned: false,
            critical: false,
        }
    }

    /// Feeds one charge reading; returns the severity of a newly crossed level, if any.
    pub fn update(&mut self, percent: f64) -> Option<Severity> {
        let c = &self.cfg;
        if self.critical && percent > c.critical_percent + c.hysteresis_percent {
            self.critical = false;
        }
        if self.warned && percent > c.warn_percent + c.hysteresis_percent {
            self.warned = false;
        }
        if !self.critical && percent < c.critical_percent {
            self.critical = true;
            self.warned = true;
            return Some(Severity::Critical);
        }
        if !self.warned && percent < c.warn_percent {
            self.warned = true;
            return Some(Severity::Warning);
        }
        None
    }
}

/// The actor.
pub struct BatteryMonitor {
    watch: BatteryWatch,
}

impl BatteryMonitor {
    /// The factory the registry calls with the actor's config section.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: BatteryConfig = init.config.extract()?;
        if cfg.critical_percent >= cfg.warn_percent {
            return Err(init.config.error(
                "critical_percent",
                format!(
                    "must be below warn_percent ({}), found {}",
                    cfg.warn_percent, cfg.critical_percent
                ),
            ));
        }
        Ok(Box::new(BatteryMonitor {
            watch: BatteryWatch::new(cfg),
        }))
    }
}

#[async_trait]
impl Actor for BatteryMonitor {
    fn ports(&self) -> Ports {
        Ports::new().input(&VEHICLE_STATUS).output(&MISSION_EVENT)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut status = ctx.subscribe(&VEHICLE_STATUS)?;
        let events = ctx.publisher(&MISSION_EVENT)?;
        // `recv` returns `None` at shutdown, which ends the loop and the actor.
        while let Some(s) = status.recv().await {
            let Some(battery) = s.battery else { continue };
            if let Some(severity) = self.watch.update(battery.percent) {
                events.publish(MissionEvent {
                    stamp_s: ctx.now_s(),
                    source: ctx.name().to_string(),
                    severity,
                    kind: EventKind::LowBattery {
                        percent: battery.percent,
                    },
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_level_fires_once_per_crossing() {
        let mut w = BatteryWatch::new(BatteryConfig::default());
        let fired: Vec<_> = [80.0, 40.0, 29.0, 28.0, 20.0, 14.0, 13.0, 16.0, 14.0]
            .into_iter()
            .filter_map(|p| w.update(p))
            .collect();
        assert_eq!(fired, vec![Severity::Warning, Severity::Critical]);
    }

    #[test]
    fn a_recharged_battery_rearms() {
        let mut w = BatteryWatch::new(BatteryConfig::default());
        assert_eq!(w.update(25.0), Some(Severity::Warning));
        assert_eq!(w.update(36.0), None);
        assert_eq!(w.update(29.0), Some(Severity::Warning));
    }
}

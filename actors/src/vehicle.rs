//! The vehicle actor: drives a [`VehicleBackend`] (simulator or hardware link) at a fixed
//! rate, applies `vehicle/command`, publishes `nav/state`, `vehicle/status` and, for simulated
//! vehicles, `sim/truth`. It never needs anyone else to be safe: a command older than
//! `command_timeout_s` means zero thrust, and stopping for any reason leaves the vehicle in
//! its backend's safe state (neutral thrust, disarmed).

use std::collections::BTreeMap;
use std::time::Duration;

use aquachat_runtime::backend::{Telemetry, VehicleBackend};
use aquachat_runtime::msg::{VehicleCommand, VehicleStatus, Wrench};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::topics::{NAV_STATE, SIM_TRUTH, VEHICLE_COMMAND, VEHICLE_STATUS};
use aquachat_runtime::{Actor, ActorError, ActorInit, ConfigError, Context, Ports, async_trait};
use serde::Deserialize;
use serde::de::IgnoredAny;

/// `[vehicle]`. The chosen backend's own settings live in `[vehicle.<backend>]`.
#[derive(Debug, Deserialize)]
struct VehicleConfig {
    /// Registered vehicle backend kind.
    backend: String,
    /// Update rate, Hz.
    #[serde(default = "default_rate")]
    rate_hz: f64,
    /// Zero thrust when the last command is older than this, s.
    #[serde(default = "default_command_timeout")]
    command_timeout_s: f64,
    /// Arm the thrusters when starting.
    #[serde(default = "yes")]
    arm_on_start: bool,
    /// Backend sections (`[vehicle.kinematic]` ...), checked against the registry.
    #[serde(flatten)]
    backends: BTreeMap<String, IgnoredAny>,
}

fn default_rate() -> f64 {
    50.0
}
fn default_command_timeout() -> f64 {
    1.0
}
fn yes() -> bool {
    true
}

/// The vehicle actor.
pub struct Vehicle {
    backend: Box<dyn VehicleBackend>,
    rate_hz: f64,
    command_timeout_s: f64,
    arm_on_start: bool,
}

impl Vehicle {
    /// Registry factory: reads `[vehicle]` and builds the backend it names.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: VehicleConfig = init.config.extract()?;
        let kinds: Vec<&str> = init.registry.vehicle_kinds().map(|(k, _)| k).collect();
        for key in cfg.backends.keys() {
            if !kinds.contains(&key.as_str()) {
                return Err(init.config.error(
                    key,
                    format!(
                        "unknown key; [{}] takes backend, rate_hz, command_timeout_s, arm_on_start, and a table per vehicle backend ({})",
                        init.config.path(),
                        kinds.join(", ")
                    ),
                ));
            }
        }
        if !(cfg.rate_hz > 0.0 && cfg.rate_hz <= 1000.0) {
            return Err(init.config.error("rate_hz", "must be in (0, 1000] Hz"));
        }
        init.config
            .positive("command_timeout_s", cfg.command_timeout_s)?;
        let backend = init.registry.vehicle(
            &cfg.backend,
            &init.config.sub("backend"),
            &BackendInit {
                owner: init.name,
                config: init.config.sub(&cfg.backend),
                site: init.site,
                seed: init.deployment.actor_seed(init.name),
            },
        )?;
        Ok(Box::new(Vehicle {
            backend,
            rate_hz: cfg.rate_hz,
            command_timeout_s: cfg.command_timeout_s,
            arm_on_start: cfg.arm_on_start,
        }))
    }

    async fn apply(&mut self, cmd: &VehicleCommand) -> Result<(), ActorError> {
        if let Some(arm) = cmd.arm {
            self.backend
                .arm(arm)
                .await
                .map_err(|e| ActorError::backend("arming", e))?;
        }
        if let Some(mode) = cmd.mode {
            self.backend
                .set_mode(mode)
                .await
                .map_err(|e| ActorError::backend("changing mode", e))?;
        }
        self.backend
            .command(cmd.wrench.clamped())
            .await
            .map_err(|e| ActorError::backend("sending the wrench", e))
    }
}

#[async_trait]
impl Actor for Vehicle {
    fn ports(&self) -> Ports {
        Ports::new()
            .optional_input(&VEHICLE_COMMAND)
            .output(&NAV_STATE)
            .output(&VEHICLE_STATUS)
            .output(&SIM_TRUTH)
    }

    async fn start(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        self.backend
            .connect()
            .await
            .map_err(|e| ActorError::backend("connecting to the vehicle", e))?;
        if self.arm_on_start {
            self.backend
                .arm(true)
                .await
                .map_err(|e| ActorError::backend("arming", e))?;
        }
        Ok(())
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut commands = ctx.subscribe(&VEHICLE_COMMAND)?;
        let nav = ctx.publisher(&NAV_STATE)?;
        let status = ctx.publisher(&VEHICLE_STATUS)?;
        let truth = ctx.publisher(&SIM_TRUTH)?;
        let mut tick = ctx.interval(Duration::from_secs_f64(1.0 / self.rate_hz));
        let mut last_command_s = ctx.now_s();
        let mut holding_wrench = false;
        let mut last_status: Option<(VehicleStatus, f64)> = None;
        loop {
            tokio::select! {
                biased;
                t = tick.tick() => {
                    let Some(now) = t else { break };
                    if holding_wrench && now - last_command_s > self.command_timeout_s {
                        tracing::warn!(timeout_s = self.command_timeout_s, "no command: zero thrust");
                        self.backend.command(Wrench::ZERO).await.map_err(|e| ActorError::backend("stopping thrust", e))?;
                        holding_wrench = false;
                    }
                    let Telemetry { nav: n, status: s, truth: t } = self
                        .backend
                        .update(now)
                        .await
                        .map_err(|e| ActorError::backend("reading the vehicle", e))?;
                    if let Some(t) = t {
                        truth.publish(t);
                    }
                    nav.publish(n);
                    let changed = last_status.as_ref().is_none_or(|(last, at)| {
                        now - at >= 1.0 || VehicleStatus { stamp_s: 0.0, ..last.clone() } != VehicleStatus { stamp_s: 0.0, ..s.clone() }
                    });
                    if changed {
                        status.publish(s.clone());
                        last_status = Some((s, now));
                    }
                }
                cmd = commands.recv() => {
                    let Some(cmd) = cmd else { break };
                    self.apply(&cmd).await?;
                    last_command_s = ctx.now_s();
                    holding_wrench = cmd.wrench != Wrench::ZERO;
                }
            }
        }
        Ok(())
    }

    async fn stop(&mut self, _ctx: &Context) -> Result<(), ActorError> {
        self.backend
            .safe_state()
            .await
            .map_err(|e| ActorError::backend("making the vehicle safe", e))
    }
}

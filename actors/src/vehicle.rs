//! The vehicle actor: drives a [`VehicleBackend`] (simulator or hardware link) at a fixed
//! rate, applies `vehicle/command`, publishes `nav/state`, `vehicle/status` and, for simulated
//! vehicles, `sim/truth`. It never needs anyone else to be safe: a command older than
//! `command_timeout_s` means zero thrust, and stopping for any reason leaves the vehicle in
//! its backend's safe state (neutral thrust, disarmed) and releases the link.
//!
//! What the backend can do is read, not assumed: a mode it does not list is refused, a site
//! deeper than its depth rating does not load, and [`profile`] tells plan validation whether
//! the vehicle knows its position. A lost link is news, not a failure: the status says so,
//! no stale navigation goes out (so the controller stops and the mission ends), and the
//! actor goes on asking until the backend hears the vehicle again. Before the vehicle is
//! first heard the status says `connecting`, and nothing else is told of it. An order the
//! vehicle refuses (arming, a mode) is said and flown past: the wrench beside it is applied
//! all the same.

use std::collections::BTreeMap;
use std::time::Duration;

use aquachat_runtime::backend::{Capabilities, Telemetry, VehicleBackend, VehicleError};
use aquachat_runtime::msg::{LinkState, VehicleCommand, VehicleStatus, Wrench};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{CameraSpec, VehicleProfile};
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, NAV_STATE, SIM_TRUTH, VEHICLE_COMMAND, VEHICLE_STATUS,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Clock, ConfigError, ConfigSection, Context, Deployment, Ports,
    Registry, async_trait,
};
use serde::Deserialize;
use serde::de::IgnoredAny;

/// The registered kind.
pub const KIND: &str = "vehicle";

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
    /// `[vehicle.camera]`.
    #[serde(default)]
    camera: CameraSpec,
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
    caps: Capabilities,
    rate_hz: f64,
    command_timeout_s: f64,
    arm_on_start: bool,
    /// Arming on start was asked for and could not be done yet: the vehicle was not heard.
    arm_pending: bool,
}

/// Reads `[<name>]` and builds the backend it names (opening nothing: see
/// [`VehicleBackend::connect`]).
fn build(
    name: &str,
    section: &ConfigSection,
    deployment: &Deployment,
    registry: &Registry,
    clock: &Clock,
) -> Result<(VehicleConfig, Box<dyn VehicleBackend>), ConfigError> {
    let cfg: VehicleConfig = section.extract()?;
    let kinds: Vec<&str> = registry.vehicle_kinds().map(|(k, _)| k).collect();
    for key in cfg.backends.keys() {
        if !kinds.contains(&key.as_str()) {
            return Err(section.error(
                key,
                format!(
                    "unknown key; [{}] takes backend, rate_hz, command_timeout_s, arm_on_start, and a table per vehicle backend ({})",
                    section.path(),
                    kinds.join(", ")
                ),
            ));
        }
    }
    let backend = registry.vehicle(
        &cfg.backend,
        &section.sub("backend"),
        &BackendInit {
            owner: name,
            config: section.sub(&cfg.backend),
            site: &deployment.site,
            seed: deployment.actor_seed(name),
            clock: clock.clone(),
        },
    )?;
    Ok((cfg, backend))
}

/// What the deployment's vehicle can do, from its backend: the registry's vehicle profiler
/// (see [`Registry::set_vehicle_profile`]).
pub fn profile(
    deployment: &Deployment,
    registry: &Registry,
    clock: &Clock,
) -> Result<Option<VehicleProfile>, ConfigError> {
    let mut vehicles = deployment.actors_of_kind(KIND);
    let Some(entry) = vehicles.next() else {
        return Ok(None);
    };
    if let Some(second) = vehicles.next() {
        return Err(deployment.section("actors").error(
            &second.name,
            format!(
                "a second actor of kind `{KIND}` (after `{}`): a deployment drives one vehicle",
                entry.name
            ),
        ));
    }
    let section = deployment.actor_section(entry);
    let (cfg, backend) = build(&entry.name, &section, deployment, registry, clock)?;
    if let Some((key, problem)) = cfg.camera.problem() {
        return Err(section.error(&format!("camera.{key}"), problem));
    }
    let caps = backend.capabilities();
    Ok(Some(VehicleProfile {
        backend: caps.kind.to_string(),
        navigation: caps.navigation,
        depth_rating_m: caps.max_depth_m,
        camera: cfg.camera,
    }))
}

impl Vehicle {
    /// Registry factory: reads `[vehicle]` and builds the backend it names.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let (cfg, backend) = build(
            init.name,
            &init.config,
            init.deployment,
            init.registry,
            init.clock,
        )?;
        if !(cfg.rate_hz > 0.0 && cfg.rate_hz <= 1000.0) {
            return Err(init.config.error("rate_hz", "must be in (0, 1000] Hz"));
        }
        init.config
            .positive("command_timeout_s", cfg.command_timeout_s)?;
        let caps = backend.capabilities();
        let limits = &init.site.limits;
        if let Some(rating) = caps.max_depth_m
            && limits.max_depth_m > rating
        {
            return Err(init.deployment.section("limits").error(
                "max_depth_m",
                format!(
                    "{} m is deeper than the {} vehicle is rated for ({rating} m)",
                    limits.max_depth_m, caps.kind
                ),
            ));
        }
        if init.site.vehicle.navigation != caps.navigation {
            // Plans would be checked against a vehicle this is not.
            return Err(init.config.error(
                "backend",
                format!(
                    "the site was prepared for another vehicle than the `{}` backend: build the deployment with `aquachat_runtime::prepare`, which asks the registry what the vehicle can do",
                    caps.kind
                ),
            ));
        }
        Ok(Box::new(Vehicle {
            backend,
            caps,
            rate_hz: cfg.rate_hz,
            command_timeout_s: cfg.command_timeout_s,
            arm_on_start: cfg.arm_on_start,
            arm_pending: false,
        }))
    }

    /// Carries out a command: its orders (a refusal, or a link down, is said and flown
    /// past), then its wrench, whatever became of the orders.
    async fn apply(&mut self, cmd: &VehicleCommand) -> Result<(), ActorError> {
        if let Some(arm) = cmd.arm {
            let r = self.backend.arm(arm).await;
            given(if arm { "arm" } else { "disarm" }, r)?;
        }
        if let Some(mode) = cmd.mode {
            if self.caps.modes.contains(&mode) {
                let r = self.backend.set_mode(mode).await;
                given(&format!("change to {}", mode.as_str()), r)?;
            } else {
                tracing::warn!(
                    mode = mode.as_str(),
                    backend = self.caps.kind,
                    "mode refused: the backend does not have it"
                );
            }
        }
        let r = self.backend.command(cmd.wrench.clamped()).await;
        given("apply the thrust asked", r)
    }

    /// Arms as `arm_on_start` asked; until the vehicle can take the order (it is not heard
    /// yet, its link is down), it stays pending and is tried again at the next update the
    /// vehicle answers.
    async fn arm_as_asked(&mut self) -> Result<(), ActorError> {
        match self.backend.arm(true).await {
            Ok(()) => self.arm_pending = false,
            // Refused (an autopilot's pre-arm check): the status says disarmed, and the
            // task manager will not start a mission on it.
            Err(VehicleError::Rejected(why)) => {
                tracing::warn!(%why, "the vehicle refused to arm");
                self.arm_pending = false;
            }
            Err(e) => {
                let e = tolerate("arming", e)?;
                tracing::debug!(error = %e, "arming once the vehicle answers");
                self.arm_pending = true;
            }
        }
        Ok(())
    }
}

/// What became of an order given to the backend: a refusal or a link down is said, and the
/// actor goes on; any other error fails it.
fn given(what: &str, r: Result<(), VehicleError>) -> Result<(), ActorError> {
    match r {
        Ok(()) => Ok(()),
        Err(VehicleError::Rejected(why)) => {
            tracing::warn!(%why, "the vehicle refused to {what}");
            Ok(())
        }
        Err(e) => {
            let e = tolerate(what, e)?;
            tracing::debug!(error = %e, "order to {what} not given");
            Ok(())
        }
    }
}

/// A backend error that a running vehicle actor reports and outlives (a lost link), or one
/// that fails it.
fn tolerate(what: &str, e: VehicleError) -> Result<VehicleError, ActorError> {
    if e.is_link() {
        Ok(e)
    } else {
        Err(ActorError::backend(what, e))
    }
}

/// What the status publisher last sent, to send only changes (and once a second).
struct StatusOut {
    last: Option<(VehicleStatus, f64)>,
}

impl StatusOut {
    fn due(&mut self, s: &VehicleStatus, now: f64) -> bool {
        let same = |a: &VehicleStatus, b: &VehicleStatus| {
            VehicleStatus {
                stamp_s: 0.0,
                ..a.clone()
            } == VehicleStatus {
                stamp_s: 0.0,
                ..b.clone()
            }
        };
        let changed = self
            .last
            .as_ref()
            .is_none_or(|(last, at)| now - at >= 1.0 || !same(last, s));
        if changed {
            self.last = Some((s.clone(), now));
        }
        changed
    }

    /// The last status with the link down, and why: what the vehicle was, as far as anyone
    /// knows.
    fn down(&self, now: f64, backend: &str, down: &Down) -> VehicleStatus {
        let mut s = self
            .last
            .as_ref()
            .map(|(s, _)| s.clone())
            .unwrap_or_default();
        s.stamp_s = now;
        (s.link, s.link_error) = match down {
            Down::Connecting(why) => (LinkState::Connecting, Some(why.clone())),
            Down::Lost(why) => (LinkState::Lost, Some(why.clone())),
        };
        s.backend = backend.to_string();
        s
    }
}

/// Why the vehicle gives no navigation, as it was first said.
#[derive(Debug, Clone, PartialEq)]
enum Down {
    /// Not heard yet.
    Connecting(String),
    /// Heard, then lost.
    Lost(String),
}

impl Down {
    fn of(e: &VehicleError) -> Down {
        match e {
            VehicleError::Connecting(_) => Down::Connecting(e.to_string()),
            _ => Down::Lost(e.to_string()),
        }
    }

    fn same_kind(&self, other: &Down) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }
}

#[async_trait]
impl Actor for Vehicle {
    fn ports(&self) -> Ports {
        Ports::new()
            .optional_input(&VEHICLE_COMMAND)
            .optional_input(&CAMERA_CAPTURE)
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
            self.arm_as_asked().await?;
        }
        Ok(())
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut commands = ctx.subscribe(&VEHICLE_COMMAND)?;
        let mut captures = ctx.subscribe(&CAMERA_CAPTURE)?;
        let nav = ctx.publisher(&NAV_STATE)?;
        let status = ctx.publisher(&VEHICLE_STATUS)?;
        let truth = ctx.publisher(&SIM_TRUTH)?;
        let mut tick = ctx.interval(Duration::from_secs_f64(1.0 / self.rate_hz));
        let mut last_command_s = ctx.now_s();
        let mut holding_wrench = false;
        let mut out = StatusOut { last: None };
        let mut down: Option<Down> = None;
        loop {
            tokio::select! {
                biased;
                t = tick.tick() => {
                    let Some(now) = t else { break };
                    if holding_wrench && now - last_command_s > self.command_timeout_s {
                        tracing::warn!(timeout_s = self.command_timeout_s, "no command: zero thrust");
                        if let Err(e) = self.backend.command(Wrench::ZERO).await {
                            tolerate("stopping thrust", e)?;
                        }
                        holding_wrench = false;
                    }
                    match self.backend.update(now).await {
                        Ok(Telemetry { nav: n, status: s, truth: t }) => {
                            match down.take() {
                                // Not re-armed: whoever disarmed it (its own failsafe, its
                                // pilot) had a reason; the operator decides what comes next.
                                Some(Down::Lost(why)) => tracing::info!(was = %why, "vehicle link back"),
                                Some(Down::Connecting(_)) => tracing::info!(backend = self.caps.kind, "vehicle heard"),
                                None => {}
                            }
                            if self.arm_pending {
                                self.arm_as_asked().await?;
                            }
                            if let Some(t) = t {
                                truth.publish(t);
                            }
                            nav.publish(n);
                            if out.due(&s, now) {
                                status.publish(s);
                            }
                        }
                        Err(e) => {
                            let e = tolerate("reading the vehicle", e)?;
                            // Said as it was first: the status stays the same through the
                            // outage (and is sent once a second), not a new one each tick.
                            let now_down = Down::of(&e);
                            if down.as_ref().is_none_or(|d| !d.same_kind(&now_down)) {
                                match &now_down {
                                    Down::Connecting(_) => tracing::info!(error = %e, "no navigation until the vehicle is heard"),
                                    Down::Lost(_) => tracing::warn!(error = %e, "vehicle link lost: no navigation until it returns"),
                                }
                                down = Some(now_down);
                            }
                            if let Some(d) = &down {
                                let s = out.down(now, self.caps.kind, d);
                                if out.due(&s, now) {
                                    status.publish(s);
                                }
                            }
                        }
                    }
                }
                // A vehicle with a camera of its own takes the picture too.
                c = captures.recv() => {
                    if c.is_none() {
                        break;
                    }
                    if let Err(e) = self.backend.capture().await {
                        let e = tolerate("taking a picture", e)?;
                        tracing::warn!(error = %e, "no picture taken with the vehicle's camera");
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
        let safe = self.backend.safe_state().await;
        // Release the link even when the vehicle could not be made safe through it: the
        // vehicle's own failsafes take over from a released (or lost) ground station.
        let released = self.backend.disconnect().await;
        safe.map_err(|e| ActorError::backend("making the vehicle safe", e))?;
        released.map_err(|e| ActorError::backend("releasing the vehicle link", e))
    }
}

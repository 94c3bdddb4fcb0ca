//! # A vehicle over JSON lines: an AquaChat vehicle backend plugin, start to finish
//!
//! This crate is the model to copy when you connect a vehicle of your own. The vehicle here
//! is a small one (a hobby ROV, a test rig, a bridge to another stack) that speaks one JSON
//! object per line over TCP:
//!
//! ```text
//! vehicle -> us:  {"depth_m": 2.5, "heading_deg": 90.0, "armed": true}
//! us -> vehicle:  {"surge": 0.1, "sway": 0.0, "heave": -0.2, "yaw": 0.05, "armed": true}
//! ```
//!
//! The pattern every hardware backend follows (the runtime's `backend` module says why):
//!
//! 1. **The factory opens nothing.** It reads and checks `[vehicle.line]`; `aquachat check`
//!    and the planner build backends to learn their [`Capabilities`].
//! 2. **`connect` starts a task** that owns the link: it reads lines into a [`Latest`] (the
//!    newest telemetry, no queue) and writes the wrench whenever it changes, and reconnects
//!    by itself when the vehicle goes away and comes back.
//! 3. **`update` never waits.** It reads the [`Latest`]; a vehicle silent for
//!    `link_timeout_s` is an error ([`LinkWatch`]), which the vehicle actor reports as a lost
//!    link (the mission stops, the controller stops) while it keeps asking.
//! 4. **Time is the deployment's clock** ([`BackendInit::clock`]), and conventions are
//!    converted here: degrees to radians, and this vehicle's heave (up positive) to ours.
//!
//! This vehicle knows its depth and heading, not where it is: its [`Capabilities`] say so,
//! and AquaChat then refuses plans that go somewhere and flies those that do not.
//!
//! Register it next to the built-in kinds, and name it in a deployment:
//!
//! ```ignore
//! let mut registry = aquachat::builtin_registry();
//! aquachat_plugin_line_vehicle::register(&mut registry);
//! ```
//!
//! ```toml
//! [vehicle]
//! backend = "line"
//!
//! [vehicle.line]
//! address = "192.168.2.10:7000"
//! ```

use std::time::Duration;

use aquachat_runtime::backend::{
    Capabilities, Latest, LinkWatch, Telemetry, VehicleBackend, VehicleError,
};
use aquachat_runtime::msg::{
    Attitude, LinkState, NavState, Position, VehicleMode, VehicleStatus, Wrench, wrap_angle,
};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::Navigation;
use aquachat_runtime::{Clock, ConfigError, Registry, async_trait};
use serde::{Deserialize, Serialize};
use tokio::io::{AsyncBufReadExt, AsyncWriteExt, BufReader};
use tokio::net::TcpStream;
use tokio::sync::watch;
use tokio::task::JoinHandle;

/// The registered backend kind.
pub const KIND: &str = "line";

/// Adds the backend to a registry.
pub fn register(registry: &mut Registry) {
    registry.add_vehicle(
        KIND,
        "a vehicle speaking JSON lines over TCP (example plugin)",
        LineVehicle::factory,
    );
}

/// `[vehicle.line]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineConfig {
    /// The vehicle's `host:port`.
    pub address: String,
    /// No telemetry for this long is a lost link, s.
    #[serde(default = "two")]
    pub link_timeout_s: f64,
    /// Depth rating, m.
    #[serde(default = "fifty")]
    pub depth_rating_m: f64,
}

fn two() -> f64 {
    2.0
}
fn fifty() -> f64 {
    50.0
}

/// A telemetry line, as the vehicle writes it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
pub struct Heard {
    /// Depth, m.
    pub depth_m: f64,
    /// Compass heading, degrees.
    pub heading_deg: f64,
    /// Thrusters live.
    #[serde(default)]
    pub armed: bool,
}

/// A command line, as the vehicle reads it: its heave is up positive, ours down.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Said {
    /// Forward.
    pub surge: f64,
    /// Right.
    pub sway: f64,
    /// Up.
    pub heave: f64,
    /// Clockwise.
    pub yaw: f64,
    /// Thrusters live.
    pub armed: bool,
}

impl Said {
    /// Our wrench in the vehicle's terms.
    pub fn from_wrench(w: Wrench, armed: bool) -> Self {
        let w = w.clamped();
        Said {
            surge: w.surge,
            sway: w.sway,
            heave: -w.heave,
            yaw: w.yaw,
            armed,
        }
    }
}

/// The backend.
pub struct LineVehicle {
    cfg: LineConfig,
    clock: Clock,
    heard: Latest<Heard>,
    out: watch::Sender<Said>,
    watch: LinkWatch,
    task: Option<JoinHandle<()>>,
    armed: bool,
}

impl Drop for LineVehicle {
    fn drop(&mut self) {
        if let Some(t) = &self.task {
            t.abort();
        }
    }
}

impl LineVehicle {
    /// Registry factory: reads `[vehicle.line]`; opens nothing.
    pub fn factory(init: &BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let cfg: LineConfig = init.config.extract()?;
        if !cfg.address.contains(':') {
            return Err(init.config.error("address", "expected host:port"));
        }
        init.config.positive("link_timeout_s", cfg.link_timeout_s)?;
        init.config.positive("depth_rating_m", cfg.depth_rating_m)?;
        let (out, _) = watch::channel(Said::from_wrench(Wrench::ZERO, false));
        Ok(Box::new(LineVehicle {
            watch: LinkWatch::new(cfg.link_timeout_s, init.clock.now_s()),
            clock: init.clock.clone(),
            heard: Latest::new(Heard::default()),
            out,
            task: None,
            armed: false,
            cfg,
        }))
    }
}

#[async_trait]
impl VehicleBackend for LineVehicle {
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            kind: KIND,
            simulated: false,
            axes: [true; 4],
            max_speed_m_s: 0.5,
            max_depth_m: Some(self.cfg.depth_rating_m),
            modes: vec![VehicleMode::Manual],
            navigation: Navigation::DepthAndHeading {
                missing: "the line vehicle reports depth and heading only".into(),
            },
        }
    }

    async fn connect(&mut self) -> Result<(), VehicleError> {
        self.watch = LinkWatch::new(self.cfg.link_timeout_s, self.clock.now_s());
        self.task = Some(tokio::spawn(run_link(
            self.cfg.address.clone(),
            self.clock.clone(),
            self.heard.clone(),
            self.out.subscribe(),
        )));
        Ok(())
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        self.armed = armed;
        self.out.send_modify(|s| s.armed = armed);
        Ok(())
    }

    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError> {
        match mode {
            VehicleMode::Manual => Ok(()),
            other => Err(VehicleError::Rejected(format!(
                "the line vehicle has no {} mode",
                other.as_str()
            ))),
        }
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        let said = Said::from_wrench(wrench, self.armed);
        self.out
            .send_if_modified(|s| std::mem::replace(s, said) != said);
        Ok(())
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        let (heard, at) = self.heard.read();
        self.watch
            .check(at, now_s, &format!("the vehicle at {}", self.cfg.address))?;
        Ok(Telemetry {
            nav: NavState {
                // As old as can be before the vehicle is heard: nobody takes it for fresh.
                stamp_s: at.unwrap_or(0.0),
                position: Position::new(0.0, 0.0, heard.depth_m),
                attitude: Attitude {
                    roll: 0.0,
                    pitch: 0.0,
                    yaw: wrap_angle(heard.heading_deg.to_radians()),
                },
                position_known: false,
                ..NavState::default()
            },
            status: VehicleStatus {
                stamp_s: now_s,
                armed: heard.armed,
                mode: VehicleMode::Manual,
                link: LinkState::Ok,
                backend: KIND.into(),
                ..VehicleStatus::default()
            },
            truth: None,
        })
    }
}

/// Owns the connection: telemetry lines in, command lines out; connects again, every second,
/// whenever it is lost.
async fn run_link(
    address: String,
    clock: Clock,
    heard: Latest<Heard>,
    mut out: watch::Receiver<Said>,
) {
    loop {
        if let Ok(stream) = TcpStream::connect(&address).await {
            let (r, mut w) = stream.into_split();
            let mut lines = BufReader::new(r).lines();
            loop {
                tokio::select! {
                    line = lines.next_line() => match line {
                        Ok(Some(line)) => match serde_json::from_str::<Heard>(&line) {
                            Ok(h) => heard.heard(clock.now_s(), |v| *v = h),
                            // A line it cannot read is dropped, never a panic.
                            Err(e) => tracing::debug!(error = %e, "telemetry line dropped"),
                        },
                        _ => break,
                    },
                    changed = out.changed() => {
                        if changed.is_err() {
                            return;
                        }
                        let said = *out.borrow_and_update();
                        let mut line = serde_json::to_string(&said).unwrap_or_default();
                        line.push('\n');
                        if w.write_all(line.as_bytes()).await.is_err() {
                            break;
                        }
                    }
                }
            }
        }
        clock.sleep(Duration::from_secs(1)).await;
    }
}

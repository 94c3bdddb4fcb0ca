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
//!    newest telemetry, no queue), writes the wrench whenever it changes and again every
//!    [`RESEND_S`] (a vehicle that reconnected, or lost a line, hears it anyway), and
//!    reconnects by itself when the vehicle goes away and comes back. A line longer than
//!    [`MAX_LINE`] is no telemetry: it is dropped, and never fills memory.
//! 3. **`update` never waits.** It reads the [`Latest`]; a vehicle silent for
//!    `link_timeout_s` is an error ([`LinkWatch`]), which the vehicle actor reports as a lost
//!    link (the mission stops, the controller stops) while it keeps asking; the wrench is
//!    zeroed then, so nothing stale moves the vehicle when it comes back. Before the first
//!    line, the error says the vehicle is not heard yet: nothing is made up.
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
    Capabilities, Latest, LinkWatch, Telemetry, VehicleBackend, VehicleError, check_link_config,
};
use aquachat_runtime::msg::{
    Attitude, LinkState, NavState, Position, VehicleMode, VehicleStatus, Wrench, wrap_angle,
};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::Navigation;
use aquachat_runtime::{Clock, ConfigError, Registry, async_trait};
use serde::{Deserialize, Serialize};
use tokio::io::{AsyncBufRead, AsyncBufReadExt, AsyncWriteExt, BufReader};
use tokio::net::TcpStream;
use tokio::sync::watch;
use tokio::task::JoinHandle;

/// The registered backend kind.
pub const KIND: &str = "line";
/// The longest telemetry line read, bytes: a telemetry line is some 60.
pub const MAX_LINE: usize = 4096;
/// The command is written again this often while it stays the same, s.
pub const RESEND_S: f64 = 0.5;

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
    /// No telemetry for this long is a lost link, s (at most 60).
    #[serde(default = "one_and_a_half")]
    pub link_timeout_s: f64,
    /// Depth rating, m.
    #[serde(default = "fifty")]
    pub depth_rating_m: f64,
}

fn one_and_a_half() -> f64 {
    1.5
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
        // A line vehicle may be a simulator on any clock: only the timeout is checked.
        check_link_config(init, "line", cfg.link_timeout_s, false)?;
        init.config.positive("depth_rating_m", cfg.depth_rating_m)?;
        let (out, _) = watch::channel(Said::from_wrench(Wrench::ZERO, false));
        Ok(Box::new(LineVehicle {
            watch: LinkWatch::new(cfg.link_timeout_s),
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
        let who = format!("the vehicle at {}", self.cfg.address);
        let checked = self
            .watch
            .check(at, now_s, &who)
            .and(at.ok_or(VehicleError::Connecting(who)));
        let at = match checked {
            Ok(at) => at,
            Err(e) => {
                // Nothing stale moves the vehicle when it comes back.
                let zero = Said::from_wrench(Wrench::ZERO, self.armed);
                self.out
                    .send_if_modified(|s| std::mem::replace(s, zero) != zero);
                return Err(e);
            }
        };
        Ok(Telemetry {
            nav: NavState {
                stamp_s: at,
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
            let mut lines = LineReader::new(BufReader::new(r));
            let mut resend = clock.interval(Duration::from_secs_f64(RESEND_S));
            // A new connection hears the command at once, changed or not.
            out.mark_changed();
            loop {
                tokio::select! {
                    got = lines.next() => match got {
                        Ok(Some(line)) => match serde_json::from_slice::<Heard>(&line) {
                            Ok(h) => heard.heard(clock.now_s(), |v| *v = h),
                            // A line it cannot read is dropped, never a panic.
                            Err(e) => tracing::debug!(error = %e, "telemetry line dropped"),
                        },
                        Ok(None) => tracing::debug!(max = MAX_LINE, "telemetry line too long: dropped"),
                        Err(_) => break,
                    },
                    changed = out.changed() => {
                        if changed.is_err() {
                            return;
                        }
                        let said = *out.borrow_and_update();
                        if send(&mut w, said).await.is_err() {
                            break;
                        }
                    }
                    _ = resend.tick() => {
                        let said = *out.borrow();
                        if send(&mut w, said).await.is_err() {
                            break;
                        }
                    }
                }
            }
        }
        clock.sleep(Duration::from_secs(1)).await;
    }
}

async fn send(w: &mut (impl AsyncWriteExt + Unpin), said: Said) -> std::io::Result<()> {
    let mut line = serde_json::to_string(&said).map_err(std::io::Error::other)?;
    line.push('\n');
    w.write_all(line.as_bytes()).await
}

/// Lines of at most [`MAX_LINE`] bytes from a stream. What a read cut short (by `select!`)
/// had taken stays here for the next one.
struct LineReader<R> {
    r: R,
    line: Vec<u8>,
    too_long: bool,
}

impl<R: AsyncBufRead + Unpin> LineReader<R> {
    fn new(r: R) -> Self {
        Self {
            r,
            line: Vec::new(),
            too_long: false,
        }
    }

    /// The next line, without its end; `None` for one longer than [`MAX_LINE`] (read to its
    /// end and dropped); an error once the stream ends.
    async fn next(&mut self) -> std::io::Result<Option<Vec<u8>>> {
        loop {
            let buf = self.r.fill_buf().await?;
            if buf.is_empty() {
                return Err(std::io::ErrorKind::UnexpectedEof.into());
            }
            let (part, used, end) = match buf.iter().position(|b| *b == b'\n') {
                Some(i) => (&buf[..i], i + 1, true),
                None => (buf, buf.len(), false),
            };
            if !self.too_long && self.line.len() + part.len() <= MAX_LINE {
                self.line.extend_from_slice(part);
            } else {
                self.too_long = true;
                self.line.clear();
            }
            self.r.consume(used);
            if end {
                let line = std::mem::take(&mut self.line);
                return Ok((!std::mem::take(&mut self.too_long)).then_some(line));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_line_past_the_bound_is_dropped_and_the_next_one_read() {
        let mut text = vec![b'x'; MAX_LINE * 3];
        text.extend_from_slice(b"\n{\"depth_m\": 1.0}\n");
        let mut lines = LineReader::new(BufReader::with_capacity(64, &text[..]));
        assert_eq!(lines.next().await.expect("read"), None);
        assert!(lines.line.capacity() <= 2 * MAX_LINE, "nothing piled up");
        assert_eq!(
            lines.next().await.expect("read").as_deref(),
            Some(&b"{\"depth_m\": 1.0}"[..])
        );
        assert!(lines.next().await.is_err(), "the end");
    }
}

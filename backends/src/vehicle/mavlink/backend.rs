//! The `mavlink` vehicle backend: AquaChat as a second ground station of an ArduSub vehicle.
//!
//! `connect` starts three tasks, after the pattern of the runtime's vehicle backends: the
//! link task owns the connection and reads frames into a [`Latest`] of what was heard; the
//! pacer sends the ground station's heartbeat every second and the pilot input
//! (MANUAL_CONTROL) at `manual_control_hz` and at every new wrench, neutral while idle, so
//! ArduSub's pilot-input failsafe never disarms a vehicle AquaChat holds; the commander
//! sends arming and mode orders and waits for their acknowledgements, so that nothing else
//! does. `update` reads what was heard; a vehicle silent for `link_timeout_s` is a lost link.

use std::time::Duration;

use aquachat_runtime::backend::{
    Capabilities, Latest, LinkWatch, Telemetry, VehicleBackend, VehicleError, check_link_config,
};
use aquachat_runtime::msg::{VehicleMode, Wrench};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{BasePose, Navigation};
use aquachat_runtime::{Clock, ConfigError};
use async_trait::async_trait;
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::MavMessage;
use tokio::sync::{broadcast, mpsc, oneshot, watch};
use tokio::task::JoinHandle;

use super::ardusub;
use super::commander::{Commander, Order};
use super::config::{Connection, MavlinkConfig, PositionSource};
use super::link::{Counters, Ids, LinkTask, Pacer, SYS_STATUS, manual_control};
use super::state::{Frame, Heard, Intent};

/// Message ids whose rates we ask for.
const ATTITUDE: u32 = 30;
const LOCAL_POSITION_NED: u32 = 32;
const GLOBAL_POSITION_INT: u32 = 33;
const VFR_HUD: u32 = 74;

/// ArduSub answers a command within milliseconds; longer only hides a lost order, s.
const MAX_ACK_TIMEOUT_S: f64 = 10.0;

/// The running link.
struct Link {
    out: mpsc::Sender<MavMessage>,
    orders: mpsc::Sender<Order>,
    wrench: watch::Sender<Wrench>,
    tasks: Vec<JoinHandle<()>>,
    watch: LinkWatch,
}

impl Drop for Link {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

/// The `mavlink` backend.
pub struct Mavlink {
    cfg: MavlinkConfig,
    connection: Connection,
    clock: Clock,
    heard: Latest<Heard>,
    counters: Latest<Counters>,
    intent: Latest<Intent>,
    link: Option<Link>,
    /// Drops last written to the log, and when.
    reported: (u64, f64),
}

impl Mavlink {
    /// Registry factory: reads `[vehicle.mavlink]`; opens nothing.
    pub fn factory(init: &BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let cfg: MavlinkConfig = init.config.extract()?;
        let connection =
            Connection::parse(&cfg.connection).map_err(|e| init.config.error("connection", e))?;
        check_link_config(init, "mavlink", cfg.link_timeout_s, true)?;
        if !(cfg.manual_control_hz >= 10.0 && cfg.manual_control_hz <= 100.0) {
            return Err(init.config.error(
                "manual_control_hz",
                "must be between 10 and 100 Hz: ArduSub wants pilot input 10 times a second or more",
            ));
        }
        if !(0.0..=100.0).contains(&cfg.telemetry_hz) {
            return Err(init.config.error(
                "telemetry_hz",
                "must be in [0, 100] Hz (0: leave the vehicle's message rates as they are)",
            ));
        }
        init.config
            .positive_up_to("ack_timeout_s", cfg.ack_timeout_s, MAX_ACK_TIMEOUT_S)?;
        init.config.positive("depth_rating_m", cfg.depth_rating_m)?;
        if ardusub::mode_number(cfg.mode).is_none() || cfg.mode == VehicleMode::Surface {
            return Err(init.config.error(
                "mode",
                "AquaChat flies in `stabilize`, `manual` or `depth_hold`",
            ));
        }
        if ardusub::needs_position(cfg.mode) && cfg.position == PositionSource::None {
            return Err(init.config.error(
                "mode",
                "ArduSub refuses this mode without a position estimate (set `position`)",
            ));
        }
        if cfg.local_origin.is_some() && cfg.position == PositionSource::None {
            return Err(init.config.error(
                "local_origin",
                "says where positions are measured from, but `position` is \"none\"",
            ));
        }
        Ok(Box::new(Mavlink {
            connection,
            clock: init.clock.clone(),
            heard: Latest::new(Heard::default()),
            counters: Latest::new(Counters::default()),
            intent: Latest::new(Intent::default()),
            link: None,
            reported: (0, f64::NEG_INFINITY),
            cfg,
        }))
    }

    fn who(&self) -> String {
        format!(
            "ArduSub (system {}) on {}",
            self.cfg.target_sysid, self.connection
        )
    }

    fn link(&self) -> Result<&Link, VehicleError> {
        self.link
            .as_ref()
            .ok_or_else(|| VehicleError::Link("not connected".into()))
    }

    /// `Ok` while the vehicle is heard now: an order to a vehicle that is not could never be
    /// confirmed.
    fn heard_now(&self) -> Result<(), VehicleError> {
        let (_, heard_s) = self.heard.read();
        self.link()?
            .watch
            .check(heard_s, self.clock.now_s(), &self.who())
    }

    /// Hands an order to the commander, without waiting for it to be carried out.
    fn order(&self, order: Order) -> Result<(), VehicleError> {
        self.link()?.orders.try_send(order).map_err(|e| match e {
            mpsc::error::TrySendError::Full(_) => VehicleError::Link(
                "ArduSub has not answered the orders given before this one".into(),
            ),
            mpsc::error::TrySendError::Closed(_) => {
                VehicleError::Link("the link to ArduSub has ended".into())
            }
        })
    }

    /// Logs what the link dropped since the last report, at most every 10 s.
    fn report_drops(&mut self, now: f64) {
        let (c, _) = self.counters.read();
        let dropped = c.frames.dropped() + c.frames.skipped_bytes + c.other_systems;
        if dropped > self.reported.0 && now - self.reported.1 >= 10.0 {
            tracing::info!(
                link = %self.connection,
                frames = c.frames.frames,
                bad_checksum = c.frames.bad_checksum,
                unknown = c.frames.unknown,
                undecodable = c.frames.undecodable,
                skipped_bytes = c.frames.skipped_bytes,
                other_systems = c.other_systems,
                "mavlink: frames dropped and ignored"
            );
            self.reported = (dropped, now);
        }
    }
}

#[async_trait]
impl VehicleBackend for Mavlink {
    fn capabilities(&self) -> Capabilities {
        let mut modes = vec![
            VehicleMode::Manual,
            VehicleMode::Stabilize,
            VehicleMode::DepthHold,
            VehicleMode::Surface,
        ];
        let navigation = match self.cfg.position {
            PositionSource::LocalPositionNed => {
                modes.extend([VehicleMode::PositionHold, VehicleMode::Guided]);
                Navigation::Position
            }
            PositionSource::None => Navigation::DepthAndHeading {
                missing: "ArduSub has no position without a DVL or an acoustic positioning system; with one, set [vehicle.mavlink] position = \"local_position_ned\"".into(),
            },
        };
        Capabilities {
            kind: "mavlink",
            simulated: false,
            axes: [true; 4],
            max_speed_m_s: 1.0,
            max_depth_m: Some(self.cfg.depth_rating_m),
            modes,
            navigation,
        }
    }

    async fn connect(&mut self) -> Result<(), VehicleError> {
        let (out_tx, out_rx) = mpsc::channel(64);
        let (orders, orders_rx) = mpsc::channel(8);
        let (acks, _) = broadcast::channel(16);
        let (wrench, wrench_rx) = watch::channel(Wrench::ZERO);
        let ids = Ids {
            gcs: MavHeader {
                system_id: u32::from(self.cfg.gcs_sysid),
                component_id: self.cfg.gcs_compid,
                sequence: 0,
            },
            target_sysid: self.cfg.target_sysid,
            target_compid: self.cfg.target_compid,
        };
        let link_task = tokio::spawn(
            LinkTask {
                connection: self.connection.clone(),
                clock: self.clock.clone(),
                ids,
                heard: self.heard.clone(),
                counters: self.counters.clone(),
                acks: acks.clone(),
                out: out_rx,
            }
            .run(),
        );
        // Rates are the autopilot's, shared by every ground station on its link: asked for
        // only when configured.
        let mut streams = Vec::new();
        if self.cfg.telemetry_hz > 0.0 {
            streams.extend([ATTITUDE, VFR_HUD, GLOBAL_POSITION_INT, SYS_STATUS]);
            if self.cfg.position == PositionSource::LocalPositionNed {
                streams.push(LOCAL_POSITION_NED);
            }
        }
        let pacer = tokio::spawn(
            Pacer {
                clock: self.clock.clone(),
                out: out_tx.clone(),
                wrench: wrench_rx,
                heard: self.heard.clone(),
                ids,
                period_s: 1.0 / self.cfg.manual_control_hz,
                telemetry_hz: self.cfg.telemetry_hz,
                streams,
                timeout_s: self.cfg.link_timeout_s,
            }
            .run(),
        );
        let commander = tokio::spawn(
            Commander {
                clock: self.clock.clone(),
                out: out_tx.clone(),
                acks,
                orders: orders_rx,
                heard: self.heard.clone(),
                intent: self.intent.clone(),
                target: (self.cfg.target_sysid, self.cfg.target_compid),
                ack_timeout_s: self.cfg.ack_timeout_s,
            }
            .run(),
        );
        self.link = Some(Link {
            out: out_tx,
            orders,
            wrench,
            tasks: vec![link_task, pacer, commander],
            watch: LinkWatch::new(self.cfg.link_timeout_s),
        });
        tracing::info!(link = %self.connection, sysid = self.cfg.gcs_sysid, "ground station link open");
        Ok(())
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        let heard = self.heard_now();
        // A disarm goes out whatever the link says: it can only help. An arm waits for a
        // vehicle that can answer it.
        if armed {
            heard.clone()?;
        }
        self.order(Order::Arm {
            armed,
            // Fly in the configured mode; set before arming, as a pilot would.
            mode: armed.then(|| ardusub::mode_number(self.cfg.mode)).flatten(),
        })?;
        heard
    }

    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError> {
        let Some(number) = ardusub::mode_number(mode) else {
            return Err(VehicleError::Rejected(format!(
                "ArduSub has no {} mode",
                mode.as_str()
            )));
        };
        if ardusub::needs_position(mode) && self.cfg.position == PositionSource::None {
            return Err(VehicleError::Rejected(format!(
                "{} needs a position estimate, and this vehicle has none",
                ardusub::mode_name(number)
            )));
        }
        self.heard_now()?;
        self.order(Order::Mode(number))
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        let link = self.link()?;
        link.wrench.send_if_modified(|w| {
            let changed = *w != wrench;
            *w = wrench;
            changed
        });
        Ok(())
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        self.report_drops(now_s);
        let who = self.who();
        let link = self.link()?;
        let (heard, heard_s) = self.heard.read();
        let frame = Frame {
            position: self.cfg.position,
            origin: self.cfg.local_origin.unwrap_or(BasePose {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                yaw_deg: 0.0,
            }),
            timeout_s: self.cfg.link_timeout_s,
        };
        let (intent, _) = self.intent.read();
        let told = link
            .watch
            .check(heard_s, now_s, &who)
            .and_then(|()| heard.telemetry(&intent, &frame, now_s, &who));
        if told.is_err() {
            // Nothing stale goes out when it comes back.
            link.wrench.send_replace(Wrench::ZERO);
        }
        told
    }

    async fn disconnect(&mut self) -> Result<(), VehicleError> {
        if let Some(link) = self.link.take() {
            link.wrench.send_replace(Wrench::ZERO);
            // The orders given before (the disarm of the safe state) go out before the
            // tasks stop, within the time one order may take.
            let (done, flushed) = oneshot::channel();
            if link.orders.try_send(Order::Flush(done)).is_ok() {
                let wait = self
                    .clock
                    .sleep(Duration::from_secs_f64(3.0 * self.cfg.ack_timeout_s + 0.5));
                tokio::select! {
                    _ = flushed => {}
                    _ = wait => tracing::warn!(link = %self.connection, "ArduSub did not answer the last orders"),
                }
            }
            // One last neutral input, sent before the tasks stop.
            let _ = link
                .out
                .send(manual_control(self.cfg.target_sysid, Wrench::ZERO))
                .await;
            self.clock.sleep(Duration::from_millis(50)).await;
            tracing::info!(link = %self.connection, "ground station link closed");
        }
        Ok(())
    }
}

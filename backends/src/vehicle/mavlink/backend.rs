//! The `mavlink` vehicle backend: AquaChat as a second ground station of an ArduSub vehicle.
//!
//! `connect` starts two tasks, after the pattern of the runtime's vehicle backends: the link
//! task owns the connection (it reopens a TCP or serial link that drops), reads frames into
//! a [`Latest`] of what was heard, and writes what the others send; the pacer sends the
//! ground station's heartbeat every second and the pilot input (MANUAL_CONTROL) at
//! `manual_control_hz` and at every new wrench, neutral while idle, so ArduSub's
//! pilot-input failsafe never disarms a vehicle AquaChat holds. `update` reads what was
//! heard; a vehicle silent for `link_timeout_s` is a lost link.

use std::time::Duration;

use aquachat_runtime::backend::{
    Capabilities, Latest, LinkWatch, Telemetry, VehicleBackend, VehicleError,
};
use aquachat_runtime::msg::{VehicleMode, Wrench};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{BasePose, Navigation};
use aquachat_runtime::{Clock, ConfigError};
use async_trait::async_trait;
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::{
    COMMAND_ACK_DATA, COMMAND_LONG_DATA, HEARTBEAT_DATA, MANUAL_CONTROL_DATA, MavAutopilot, MavCmd,
    MavMessage, MavModeFlag, MavResult, MavState, MavType,
};
use tokio::sync::{broadcast, mpsc, watch};
use tokio::task::JoinHandle;

use super::ardusub::{self, PilotInput};
use super::config::{Connection, MavlinkConfig, PositionSource};
use super::frames::{FrameReader, LinkStats, encode};
use super::state::{Frame, Heard, Intent};
use super::transport;

/// Message ids whose rates we ask for.
const ATTITUDE: u32 = 30;
const LOCAL_POSITION_NED: u32 = 32;
const GLOBAL_POSITION_INT: u32 = 33;
const VFR_HUD: u32 = 74;
const SYS_STATUS: u32 = 1;

/// What the link task shares besides the telemetry: frames dropped, and frames of other
/// systems on the same wire.
#[derive(Debug, Clone, Copy, Default)]
struct Counters {
    frames: LinkStats,
    other_systems: u64,
}

/// The running link.
struct Link {
    out: mpsc::Sender<MavMessage>,
    acks: broadcast::Sender<COMMAND_ACK_DATA>,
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
    intent: Intent,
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
        if init.clock.is_sim() {
            return Err(init.config.error(
                "",
                "the mavlink backend flies a vehicle in real time: the deployment's [clock] mode must be \"wall\"",
            ));
        }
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
        for (key, v) in [
            ("link_timeout_s", cfg.link_timeout_s),
            ("ack_timeout_s", cfg.ack_timeout_s),
            ("depth_rating_m", cfg.depth_rating_m),
        ] {
            init.config.positive(key, v)?;
        }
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
            intent: Intent::default(),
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

    /// Sends a command and waits for its acknowledgement, trying three times.
    async fn command_long(
        &self,
        command: MavCmd,
        params: [f32; 7],
        what: &str,
    ) -> Result<(), VehicleError> {
        let link = self.link()?;
        for _ in 0..3 {
            let mut acks = link.acks.subscribe();
            let msg = MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
                param1: params[0],
                param2: params[1],
                param3: params[2],
                param4: params[3],
                param5: params[4],
                param6: params[5],
                param7: params[6],
                command,
                target_system: self.cfg.target_sysid,
                target_component: self.cfg.target_compid,
                confirmation: 0,
            });
            link.out
                .send(msg)
                .await
                .map_err(|_| VehicleError::Link("the link task ended".into()))?;
            let wait = self
                .clock
                .sleep(Duration::from_secs_f64(self.cfg.ack_timeout_s));
            tokio::pin!(wait);
            loop {
                tokio::select! {
                    _ = &mut wait => break,
                    ack = acks.recv() => match ack {
                        Ok(a) if a.command == command => {
                            return match a.result {
                                MavResult::MAV_RESULT_ACCEPTED => Ok(()),
                                // Still working on it: keep waiting.
                                MavResult::MAV_RESULT_IN_PROGRESS => continue,
                                other => Err(VehicleError::Rejected(format!(
                                    "ArduSub refused to {what}: {other:?}{}",
                                    self.last_warning()
                                ))),
                            };
                        }
                        Ok(_) | Err(broadcast::error::RecvError::Lagged(_)) => {}
                        Err(broadcast::error::RecvError::Closed) => {
                            return Err(VehicleError::Link("the link task ended".into()));
                        }
                    },
                }
            }
        }
        Err(VehicleError::Timeout(3.0 * self.cfg.ack_timeout_s))
    }

    /// The autopilot's latest warning (a failed pre-arm check), to explain a refusal.
    fn last_warning(&self) -> String {
        let (heard, _) = self.heard.read();
        let now = self.clock.now_s();
        heard
            .warnings
            .iter()
            .rev()
            .find(|(_, at)| now - at <= 2.0)
            .map(|(t, _)| format!(" ({t})"))
            .unwrap_or_default()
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
        let now = self.clock.now_s();
        let (out_tx, out_rx) = mpsc::channel(64);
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
        let link_task = tokio::spawn(run_link(
            self.connection.clone(),
            self.clock.clone(),
            ids,
            self.heard.clone(),
            self.counters.clone(),
            acks.clone(),
            out_rx,
        ));
        // Rates are the autopilot's, shared by every ground station on its link: asked for
        // only when configured.
        let mut streams = Vec::new();
        if self.cfg.telemetry_hz > 0.0 {
            streams.extend([ATTITUDE, VFR_HUD, GLOBAL_POSITION_INT, SYS_STATUS]);
            if self.cfg.position == PositionSource::LocalPositionNed {
                streams.push(LOCAL_POSITION_NED);
            }
        }
        let pacer = tokio::spawn(pace(Pacer {
            clock: self.clock.clone(),
            out: out_tx.clone(),
            wrench: wrench_rx,
            heard: self.heard.clone(),
            ids,
            period_s: 1.0 / self.cfg.manual_control_hz,
            telemetry_hz: self.cfg.telemetry_hz,
            streams,
            timeout_s: self.cfg.link_timeout_s,
        }));
        self.link = Some(Link {
            out: out_tx,
            acks,
            wrench,
            tasks: vec![link_task, pacer],
            watch: LinkWatch::new(self.cfg.link_timeout_s, now),
        });
        tracing::info!(link = %self.connection, sysid = self.cfg.gcs_sysid, "ground station link open");
        Ok(())
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        if armed {
            // Fly in the configured mode; set before arming, as a pilot would.
            self.set_mode(self.cfg.mode).await?;
        }
        self.intent.armed = Some((armed, self.clock.now_s()));
        let r = self
            .command_long(
                MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
                [if armed { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                if armed { "arm" } else { "disarm" },
            )
            .await;
        if r.is_err() {
            self.intent.armed = None;
        }
        r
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
        let r = self
            .command_long(
                MavCmd::MAV_CMD_DO_SET_MODE,
                [1.0, number as f32, 0.0, 0.0, 0.0, 0.0, 0.0],
                &format!("change to {}", ardusub::mode_name(number)),
            )
            .await;
        if r.is_ok() {
            self.intent.mode = Some((number, self.clock.now_s()));
        }
        r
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
        let (heard, heartbeat_s) = self.heard.read();
        if let Err(e) = link.watch.check(heartbeat_s, now_s, &who) {
            // Nothing stale goes out when it comes back.
            link.wrench.send_replace(Wrench::ZERO);
            return Err(e);
        }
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
        Ok(heard.telemetry(&self.intent, &frame, now_s))
    }

    async fn disconnect(&mut self) -> Result<(), VehicleError> {
        if let Some(link) = self.link.take() {
            link.wrench.send_replace(Wrench::ZERO);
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

/// Who we are and whom we listen to.
#[derive(Debug, Clone, Copy)]
struct Ids {
    gcs: MavHeader,
    target_sysid: u8,
    target_compid: u8,
}

fn manual_control(target: u8, wrench: Wrench) -> MavMessage {
    let p = PilotInput::from_wrench(wrench);
    MavMessage::MANUAL_CONTROL(MANUAL_CONTROL_DATA {
        target,
        x: p.x,
        y: p.y,
        z: p.z,
        r: p.r,
        // No buttons: ArduSub's defaults arm, disarm and change modes with them.
        buttons: 0,
        ..Default::default()
    })
}

fn gcs_heartbeat() -> MavMessage {
    MavMessage::HEARTBEAT(HEARTBEAT_DATA {
        custom_mode: 0,
        mavtype: MavType::MAV_TYPE_GCS,
        autopilot: MavAutopilot::MAV_AUTOPILOT_INVALID,
        base_mode: MavModeFlag::empty(),
        system_status: MavState::MAV_STATE_ACTIVE,
        mavlink_version: 3,
    })
}

/// Owns the connection: reads frames into `heard`, writes what `out` brings; reopens a
/// stream that ends.
async fn run_link(
    connection: Connection,
    clock: Clock,
    ids: Ids,
    heard: Latest<Heard>,
    counters: Latest<Counters>,
    acks: broadcast::Sender<COMMAND_ACK_DATA>,
    mut out: mpsc::Receiver<MavMessage>,
) {
    let mut header = ids.gcs;
    let mut failures = 0u32;
    loop {
        match transport::open(&connection).await {
            Ok((mut rx, mut tx)) => {
                if failures > 0 {
                    tracing::info!(link = %connection, "link reopened");
                }
                failures = 0;
                let mut reader = FrameReader::new();
                let mut buf = Vec::with_capacity(2048);
                loop {
                    tokio::select! {
                        got = rx.recv(&mut buf) => match got {
                            Ok(from) => {
                                reader.push(&buf);
                                while let Some((h, msg)) = reader.next_frame() {
                                    let ours = h.system_id == u32::from(ids.target_sysid)
                                        && h.component_id == ids.target_compid;
                                    if !ours {
                                        counters.edit(|c| c.other_systems += 1);
                                        continue;
                                    }
                                    if let Some(from) = from {
                                        rx.learn_peer(from);
                                    }
                                    let now = clock.now_s();
                                    match &msg {
                                        MavMessage::HEARTBEAT(_) => heard.heard(now, |s| s.apply(&msg, now)),
                                        // Behind a router every ground station of id 255
                                        // sees every acknowledgement: ours name our
                                        // component (or none, from an older autopilot).
                                        MavMessage::COMMAND_ACK(a)
                                            if a.target_component == 0
                                                || a.target_component == ids.gcs.component_id =>
                                        {
                                            let _ = acks.send(a.clone());
                                        }
                                        MavMessage::COMMAND_ACK(_) => {}
                                        _ => heard.edit(|s| s.apply(&msg, now)),
                                    }
                                }
                                let stats = reader.stats();
                                counters.edit(|c| c.frames = stats);
                            }
                            // A refused datagram (nobody listening yet) ends nothing.
                            Err(e) if rx.is_datagram() => tracing::debug!(error = %e, "datagram not received"),
                            Err(e) => {
                                tracing::warn!(link = %connection, error = %e, "link broken; reopening");
                                break;
                            }
                        },
                        msg = out.recv() => {
                            let Some(msg) = msg else { return };
                            let bytes = encode(header, &msg);
                            header.sequence = header.sequence.wrapping_add(1);
                            if let Err(e) = tx.send(&bytes).await {
                                if !rx.is_datagram() {
                                    tracing::warn!(link = %connection, error = %e, "cannot send; reopening");
                                    break;
                                }
                                tracing::debug!(error = %e, "datagram not sent");
                            }
                        }
                    }
                }
            }
            Err(e) => {
                if failures == 0 {
                    tracing::warn!(link = %connection, error = %e, "cannot open the link; trying again");
                }
                failures += 1;
            }
        }
        // Drop what waited meanwhile: old pilot input is no use, and the pacer sends afresh.
        while out.try_recv().is_ok() {}
        clock.sleep(Duration::from_millis(500)).await;
    }
}

struct Pacer {
    clock: Clock,
    out: mpsc::Sender<MavMessage>,
    wrench: watch::Receiver<Wrench>,
    heard: Latest<Heard>,
    ids: Ids,
    period_s: f64,
    telemetry_hz: f64,
    streams: Vec<u32>,
    timeout_s: f64,
}

/// Heartbeat every second; pilot input every period and at each new wrench; the telemetry
/// rates asked for whenever the vehicle is heard anew (an autopilot that rebooted forgot
/// them).
async fn pace(mut p: Pacer) {
    let mut tick = p.clock.interval(Duration::from_secs_f64(p.period_s));
    let mut next_heartbeat = f64::NEG_INFINITY;
    let mut last_heartbeat_heard: Option<f64> = None;
    loop {
        tokio::select! {
            _ = tick.tick() => {}
            changed = p.wrench.changed() => if changed.is_err() { return },
        }
        let now = p.clock.now_s();
        let mut batch = Vec::new();
        if now >= next_heartbeat {
            batch.push(gcs_heartbeat());
            next_heartbeat = now + 1.0;
        }
        let wrench = *p.wrench.borrow_and_update();
        batch.push(manual_control(p.ids.target_sysid, wrench));
        let (_, heard_s) = p.heard.read();
        if let Some(at) = heard_s
            && last_heartbeat_heard != Some(at)
        {
            if last_heartbeat_heard.is_none_or(|prev| at - prev > p.timeout_s) {
                for &id in &p.streams {
                    let hz = if id == SYS_STATUS {
                        2.0
                    } else {
                        p.telemetry_hz
                    };
                    batch.push(MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
                        param1: id as f32,
                        param2: (1e6 / hz) as f32,
                        command: MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL,
                        target_system: p.ids.target_sysid,
                        target_component: p.ids.target_compid,
                        ..Default::default()
                    }));
                }
            }
            last_heartbeat_heard = Some(at);
        }
        for msg in batch {
            if p.out.send(msg).await.is_err() {
                return;
            }
        }
    }
}

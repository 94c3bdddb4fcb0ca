//! The backend's two steady tasks: the link task, which owns the connection (it reopens a
//! TCP or serial link that drops), reads frames into what was heard and writes what the
//! others send; and the pacer, which sends the ground station's heartbeat every second and
//! the pilot input at its rate and at every new wrench.

use std::time::Duration;

use aquachat_runtime::Clock;
use aquachat_runtime::backend::Latest;
use aquachat_runtime::msg::Wrench;
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::{
    COMMAND_ACK_DATA, COMMAND_LONG_DATA, HEARTBEAT_DATA, MANUAL_CONTROL_DATA, MavAutopilot, MavCmd,
    MavMessage, MavModeFlag, MavState, MavType,
};
use tokio::sync::{broadcast, mpsc, watch};

use super::ardusub::PilotInput;
use super::config::Connection;
use super::frames::{FrameReader, LinkStats, encode};
use super::state::Heard;
use super::transport;

/// SYS_STATUS, whose rate is asked at 2 Hz whatever the telemetry rate: battery only.
pub const SYS_STATUS: u32 = 1;

/// What the link task shares besides the telemetry: frames dropped, and frames of other
/// systems on the same wire, over every connection since `connect`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Counters {
    pub frames: LinkStats,
    pub other_systems: u64,
}

/// Who we are and whom we listen to.
#[derive(Debug, Clone, Copy)]
pub struct Ids {
    pub gcs: MavHeader,
    pub target_sysid: u8,
    pub target_compid: u8,
}

/// Pilot input for a wrench, addressed to the vehicle.
pub fn manual_control(target: u8, wrench: Wrench) -> MavMessage {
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

/// The link task's ends.
pub struct LinkTask {
    pub connection: Connection,
    pub clock: Clock,
    pub ids: Ids,
    pub heard: Latest<Heard>,
    pub counters: Latest<Counters>,
    pub acks: broadcast::Sender<COMMAND_ACK_DATA>,
    pub out: mpsc::Receiver<MavMessage>,
}

impl LinkTask {
    /// Owns the connection: reads frames into `heard` (any frame of the vehicle's is the
    /// vehicle heard), writes what `out` brings; reopens a stream that ends.
    pub async fn run(mut self) {
        let mut header = self.ids.gcs;
        let mut failures = 0u32;
        // Counts of the connections before this one: a new connection's reader starts at 0.
        let mut before = LinkStats::default();
        loop {
            match transport::open(&self.connection).await {
                Ok((mut rx, mut tx)) => {
                    if failures > 0 {
                        tracing::info!(link = %self.connection, "link reopened");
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
                                        self.take(&h, msg, from, &rx);
                                    }
                                    let stats = before.plus(&reader.stats());
                                    self.counters.edit(|c| c.frames = stats);
                                }
                                // A refused datagram (nobody listening yet) ends nothing.
                                Err(e) if rx.is_datagram() => tracing::debug!(error = %e, "datagram not received"),
                                Err(e) => {
                                    tracing::warn!(link = %self.connection, error = %e, "link broken; reopening");
                                    break;
                                }
                            },
                            msg = self.out.recv() => {
                                let Some(msg) = msg else { return };
                                let bytes = encode(header, &msg);
                                header.sequence = header.sequence.wrapping_add(1);
                                if let Err(e) = tx.send(&bytes).await {
                                    if !rx.is_datagram() {
                                        tracing::warn!(link = %self.connection, error = %e, "cannot send; reopening");
                                        break;
                                    }
                                    tracing::debug!(error = %e, "datagram not sent");
                                }
                            }
                        }
                    }
                    before = before.plus(&reader.stats());
                }
                Err(e) => {
                    if failures == 0 {
                        tracing::warn!(link = %self.connection, error = %e, "cannot open the link; trying again");
                    }
                    failures += 1;
                }
            }
            // Drop what waited meanwhile: old pilot input is no use, and the pacer sends afresh.
            while self.out.try_recv().is_ok() {}
            self.clock.sleep(Duration::from_millis(500)).await;
        }
    }

    /// One decoded frame: the vehicle's is heard, another system's counted and left.
    fn take(
        &self,
        h: &MavHeader,
        msg: MavMessage,
        from: Option<std::net::SocketAddr>,
        rx: &transport::Rx,
    ) {
        let ids = &self.ids;
        let ours =
            h.system_id == u32::from(ids.target_sysid) && h.component_id == ids.target_compid;
        if !ours {
            self.counters.edit(|c| c.other_systems += 1);
            return;
        }
        if let Some(from) = from {
            rx.learn_peer(from);
        }
        let now = self.clock.now_s();
        match &msg {
            // Behind a router every ground station of id 255 sees every acknowledgement:
            // ours name our component (or none, from an older autopilot).
            MavMessage::COMMAND_ACK(a) => {
                if a.target_component == 0 || a.target_component == ids.gcs.component_id {
                    let _ = self.acks.send(a.clone());
                }
                self.heard.heard(now, |_| {});
            }
            _ => self.heard.heard(now, |s| s.apply(&msg, now)),
        }
    }
}

/// The pacer's ends.
pub struct Pacer {
    pub clock: Clock,
    pub out: mpsc::Sender<MavMessage>,
    pub wrench: watch::Receiver<Wrench>,
    pub heard: Latest<Heard>,
    pub ids: Ids,
    pub period_s: f64,
    pub telemetry_hz: f64,
    pub streams: Vec<u32>,
    pub timeout_s: f64,
}

impl Pacer {
    /// Heartbeat every second; pilot input every period and at each new wrench; the
    /// telemetry rates asked for whenever the vehicle is heard anew (an autopilot that
    /// rebooted forgot them).
    pub async fn run(mut self) {
        let mut tick = self.clock.interval(Duration::from_secs_f64(self.period_s));
        let mut next_heartbeat = f64::NEG_INFINITY;
        let mut last_heard: Option<f64> = None;
        loop {
            tokio::select! {
                _ = tick.tick() => {}
                changed = self.wrench.changed() => if changed.is_err() { return },
            }
            let now = self.clock.now_s();
            let mut batch = Vec::new();
            if now >= next_heartbeat {
                batch.push(gcs_heartbeat());
                next_heartbeat = now + 1.0;
            }
            let wrench = *self.wrench.borrow_and_update();
            batch.push(manual_control(self.ids.target_sysid, wrench));
            let (_, heard_s) = self.heard.read();
            if let Some(at) = heard_s
                && last_heard != Some(at)
            {
                if last_heard.is_none_or(|prev| at - prev > self.timeout_s) {
                    batch.extend(self.rates());
                }
                last_heard = Some(at);
            }
            for msg in batch {
                if self.out.send(msg).await.is_err() {
                    return;
                }
            }
        }
    }

    fn rates(&self) -> Vec<MavMessage> {
        self.streams
            .iter()
            .map(|&id| {
                let hz = if id == SYS_STATUS {
                    2.0
                } else {
                    self.telemetry_hz
                };
                MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
                    param1: id as f32,
                    param2: (1e6 / hz) as f32,
                    command: MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL,
                    target_system: self.ids.target_sysid,
                    target_component: self.ids.target_compid,
                    ..Default::default()
                })
            })
            .collect()
    }
}

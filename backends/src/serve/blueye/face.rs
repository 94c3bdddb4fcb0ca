//! The simulated BlueROV2 as a Blueye drone shows itself to its clients, as plain logic:
//! requests in, replies out; control in; telemetry out; the thrust the simulator should feel.
//! Where Blueye's SDK or app would notice, it behaves as the drone does (from the SDK's code
//! and docs):
//!
//! - clients connect with `ConnectClientReq` and get ids from 1; the first non-observer is in
//!   control; `DisconnectClientReq` removes a client and hands control at once to the
//!   longest-connected non-observer left (what the SDK's `take_control` relies on);
//! - every request gets a reply (the SDK's request socket waits forever otherwise);
//! - motion input from the client in control moves the drone (surge forward, sway right,
//!   heave down, yaw clockwise); no watchdog from it for 3 s zeroes the input and turns the
//!   automatic modes off, and a client silent for 4 s is dropped;
//! - auto depth, auto heading and station keeping hold what they hold at neutral input;
//! - telemetry on the drone's names and units: depth in metres, attitude in degrees, battery
//!   level 0..1, the IMU's body rates, the client list, the control modes, a position
//!   estimate (the simulated vehicle has a DVL), at rates `SetPubFrequencyReq` may change.

use std::collections::BTreeMap;

use aquachat_runtime::backend::Telemetry;
use aquachat_runtime::msg::{NavState, Wrench, wrap_angle};
use prost::Message;

use crate::vehicle::blueye::convert::{blueye_attitude, wrench_of};
use crate::vehicle::blueye::proto::{self, Named};

/// The drone's watchdog: the controller's failsafe, s.
const WATCHDOG_S: f64 = 3.0;
/// A client silent this long is dropped, s.
const DROP_S: f64 = 4.0;

/// One connected client.
#[derive(Debug, Clone)]
struct Client {
    id: u32,
    info: proto::ClientInfo,
    heard_s: f64,
}

/// The face's state.
#[derive(Debug, Clone)]
pub struct BlueyeFace {
    clients: Vec<Client>,
    next_id: u32,
    in_control: u32,
    input: proto::MotionInput,
    modes: proto::ControlMode,
    lights: f32,
    /// Telemetry periods by message name, s.
    periods: BTreeMap<&'static str, f64>,
    next_due: BTreeMap<&'static str, f64>,
    hold_depth: Option<f64>,
    hold_heading: Option<f64>,
    hold_position: Option<[f64; 2]>,
    /// Pictures taken.
    pub pictures: u64,
    /// Watchdog failsafe on: input zeroed until the controller speaks again.
    failsafe: bool,
}

fn default_periods() -> BTreeMap<&'static str, f64> {
    BTreeMap::from([
        (proto::DepthTel::NAME, 0.1),
        (proto::AttitudeTel::NAME, 0.1),
        (proto::CalibratedImuTel::NAME, 0.1),
        (proto::PositionEstimateTel::NAME, 0.1),
        (proto::BatteryTel::NAME, 1.0),
        (proto::ConnectedClientsTel::NAME, 1.0),
        (proto::ControlModeTel::NAME, 1.0),
    ])
}

/// A reply: its name and bytes.
pub type Frames = [Vec<u8>; 2];

impl Default for BlueyeFace {
    fn default() -> Self {
        Self::new()
    }
}

impl BlueyeFace {
    /// A drone nobody is connected to.
    pub fn new() -> Self {
        Self {
            clients: Vec::new(),
            next_id: 1,
            in_control: 0,
            input: proto::MotionInput::default(),
            modes: proto::ControlMode::default(),
            lights: 0.0,
            periods: default_periods(),
            next_due: BTreeMap::new(),
            hold_depth: None,
            hold_heading: None,
            hold_position: None,
            pictures: 0,
            failsafe: false,
        }
    }

    /// The client in control (0: none).
    pub fn in_control(&self) -> u32 {
        self.in_control
    }

    fn listed(&self) -> Vec<proto::ConnectedClient> {
        self.clients
            .iter()
            .map(|c| proto::ConnectedClient {
                client_id: c.id,
                client_info: Some(c.info.clone()),
            })
            .collect()
    }

    fn drop_client(&mut self, id: u32) {
        self.clients.retain(|c| c.id != id);
        if self.in_control == id {
            self.in_control = self
                .clients
                .iter()
                .find(|c| !c.info.is_observer)
                .map_or(0, |c| c.id);
            self.input = proto::MotionInput::default();
        }
    }

    /// A request: the reply (every request gets one; what it cannot read, an empty reply).
    pub fn request(&mut self, name: &str, body: &[u8], now_s: f64, t: &Telemetry) -> Frames {
        match name {
            "PingReq" => proto::frames(&proto::PingRep {}),
            "ConnectClientReq" => {
                let info = proto::ConnectClientReq::decode(body)
                    .ok()
                    .and_then(|r| r.client_info)
                    .unwrap_or_default();
                let id = self.next_id;
                self.next_id += 1;
                if self.in_control == 0 && !info.is_observer {
                    self.in_control = id;
                }
                tracing::info!(client = id, kind = %info.r#type, name = %info.name, "client connected");
                self.clients.push(Client {
                    id,
                    info,
                    heard_s: now_s,
                });
                proto::frames(&proto::ConnectClientRep {
                    client_id: id,
                    client_id_in_control: self.in_control,
                    connected_clients: self.listed(),
                })
            }
            "DisconnectClientReq" => {
                if let Ok(r) = proto::DisconnectClientReq::decode(body) {
                    tracing::info!(client = r.client_id, "client disconnected");
                    self.drop_client(r.client_id);
                }
                proto::frames(&proto::DisconnectClientRep {
                    client_id_in_control: self.in_control,
                    connected_clients: self.listed(),
                })
            }
            "SyncTimeReq" => proto::frames(&proto::SyncTimeRep { success: true }),
            "SetPubFrequencyReq" => {
                let ok = match proto::SetPubFrequencyReq::decode(body) {
                    Ok(r) => match self.periods.keys().find(|k| **k == r.message_type) {
                        Some(&key) if r.frequency > 0.0 && r.frequency <= 100.0 => {
                            self.periods.insert(key, 1.0 / f64::from(r.frequency));
                            self.next_due.remove(key);
                            true
                        }
                        _ => false,
                    },
                    Err(_) => false,
                };
                proto::frames(&proto::SetPubFrequencyRep { success: ok })
            }
            "GetTelemetryReq" => {
                let asked = proto::GetTelemetryReq::decode(body)
                    .map(|r| r.message_type)
                    .unwrap_or_default();
                let payload = self.message(&asked, t).map(|[_, value]| proto::Any {
                    type_url: format!("type.googleapis.com/{}{asked}", proto::PACKAGE),
                    value,
                });
                proto::frames(&proto::GetTelemetryRep { payload })
            }
            other => {
                // The drone's reply to an unknown request is unknown; an empty one keeps the
                // client's request socket alive.
                let rep = other.strip_suffix("Req").unwrap_or(other);
                [
                    format!("{}{rep}Rep", proto::PACKAGE).into_bytes(),
                    Vec::new(),
                ]
            }
        }
    }

    /// A control message from any client.
    pub fn control(&mut self, name: &str, body: &[u8], now_s: f64) {
        match name {
            "WatchdogCtrl" => {
                if let Ok(w) = proto::WatchdogCtrl::decode(body)
                    && let Some(c) = self.clients.iter_mut().find(|c| c.id == w.client_id)
                {
                    c.heard_s = now_s;
                    if c.id == self.in_control {
                        self.failsafe = false;
                    }
                }
            }
            // The message names no client: the drone acts on it while someone is in control.
            "MotionInputCtrl" if self.in_control != 0 => {
                if let Ok(m) = proto::MotionInputCtrl::decode(body) {
                    self.input = m.motion_input.unwrap_or_default();
                }
            }
            "AutoDepthCtrl" => {
                if let Ok(m) = proto::AutoDepthCtrl::decode(body) {
                    self.modes.auto_depth = m.state.is_some_and(|s| s.enabled);
                    self.hold_depth = None;
                }
            }
            "AutoHeadingCtrl" => {
                if let Ok(m) = proto::AutoHeadingCtrl::decode(body) {
                    self.modes.auto_heading = m.state.is_some_and(|s| s.enabled);
                    self.hold_heading = None;
                }
            }
            "StationKeepingCtrl" => {
                if let Ok(m) = proto::StationKeepingCtrl::decode(body) {
                    self.modes.station_keeping = m.state.is_some_and(|s| s.enabled);
                    self.hold_position = None;
                }
            }
            "LightsCtrl" => {
                if let Ok(m) = proto::LightsCtrl::decode(body) {
                    self.lights = m.lights.map_or(0.0, |l| l.value.clamp(0.0, 1.0));
                }
            }
            "TakePictureCtrl" => self.pictures += 1,
            _ => {}
        }
    }

    /// Time passes: the watchdog, and the telemetry due.
    pub fn tick(&mut self, now_s: f64, t: &Telemetry) -> Vec<Frames> {
        let controller = self.clients.iter().find(|c| c.id == self.in_control);
        if !self.failsafe && controller.is_some_and(|c| now_s - c.heard_s > WATCHDOG_S) {
            tracing::warn!(
                client = self.in_control,
                "no watchdog: input zeroed, automatic modes off"
            );
            self.failsafe = true;
            self.input = proto::MotionInput::default();
            self.modes = proto::ControlMode::default();
        }
        let silent: Vec<u32> = self
            .clients
            .iter()
            .filter(|c| now_s - c.heard_s > DROP_S)
            .map(|c| c.id)
            .collect();
        for id in silent {
            tracing::info!(client = id, "client silent: dropped");
            self.drop_client(id);
        }
        let due: Vec<&'static str> = self
            .periods
            .keys()
            .filter(|k| self.next_due.get(*k).is_none_or(|at| now_s >= *at))
            .copied()
            .collect();
        let mut out = Vec::new();
        for name in due {
            let period = self.periods[name];
            let next = self.next_due.get(name).map_or(now_s, |at| at + period);
            self.next_due
                .insert(name, if next <= now_s { now_s + period } else { next });
            out.extend(self.message(name, t));
        }
        out
    }

    /// The telemetry message `name` as of `t`.
    fn message(&self, name: &str, t: &Telemetry) -> Option<Frames> {
        let n = &t.nav;
        Some(match name {
            "DepthTel" => proto::frames(&proto::DepthTel {
                depth: Some(proto::Depth {
                    value: n.position.z as f32,
                }),
            }),
            "AttitudeTel" => proto::frames(&proto::AttitudeTel {
                attitude: Some(blueye_attitude(&n.attitude)),
            }),
            "CalibratedImuTel" => proto::frames(&proto::CalibratedImuTel {
                imu: Some(proto::Imu {
                    gyroscope: Some(proto::Vector3 {
                        x: n.rates.p,
                        y: n.rates.q,
                        z: n.rates.r,
                    }),
                    ..Default::default()
                }),
            }),
            "BatteryTel" => proto::frames(&proto::BatteryTel {
                battery: t.status.battery.map(|b| proto::Battery {
                    voltage: b.voltage_v.unwrap_or(16.0) as f32,
                    level: (b.percent / 100.0) as f32,
                    temperature: 20.0,
                }),
            }),
            "ConnectedClientsTel" => proto::frames(&proto::ConnectedClientsTel {
                client_id_in_control: self.in_control,
                connected_clients: self.listed(),
            }),
            "ControlModeTel" => proto::frames(&proto::ControlModeTel {
                state: Some(self.modes),
            }),
            "PositionEstimateTel" => proto::frames(&proto::PositionEstimateTel {
                position_estimate: Some(proto::PositionEstimate {
                    northing: n.position.x as f32,
                    easting: n.position.y as f32,
                    heading: n.attitude.yaw as f32,
                    surge_rate: n.velocity.u as f32,
                    sway_rate: n.velocity.v as f32,
                    yaw_rate: n.rates.r as f32,
                    is_valid: n.position_known,
                }),
            }),
            _ => return None,
        })
    }

    /// The thrust for the simulator: the client's input, through the automatic modes.
    pub fn demand(&mut self, nav: &NavState) -> Wrench {
        let mut w = wrench_of(&self.input);
        let (s, c) = nav.attitude.yaw.sin_cos();
        let world_w = nav.velocity.w;
        if self.modes.auto_depth {
            if w.heave.abs() < 0.05 {
                let target = *self.hold_depth.get_or_insert(nav.position.z);
                w.heave = (0.8 * (target - nav.position.z) - 0.8 * world_w).clamp(-0.6, 0.6);
            } else {
                self.hold_depth = None;
                w.heave = (1.5 * (w.heave * 0.5 - world_w)).clamp(-1.0, 1.0);
            }
        }
        if self.modes.auto_heading {
            if w.yaw.abs() < 0.05 {
                let target = *self.hold_heading.get_or_insert(nav.attitude.yaw);
                w.yaw = (0.5 * wrap_angle(target - nav.attitude.yaw) - 0.2 * nav.rates.r)
                    .clamp(-0.5, 0.5);
            } else {
                self.hold_heading = None;
            }
        }
        if self.modes.station_keeping
            && nav.position_known
            && w.surge.abs() < 0.05
            && w.sway.abs() < 0.05
        {
            let t = *self
                .hold_position
                .get_or_insert([nav.position.x, nav.position.y]);
            let v = &nav.velocity;
            let (vn, ve) = (c * v.u - s * v.v, s * v.u + c * v.v);
            let fn_ = 0.8 * (t[0] - nav.position.x) - 0.8 * vn;
            let fe = 0.8 * (t[1] - nav.position.y) - 0.8 * ve;
            w.surge = c * fn_ + s * fe;
            w.sway = -s * fn_ + c * fe;
        } else if !self.modes.station_keeping {
            self.hold_position = None;
        }
        w.clamped()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aquachat_runtime::msg::VehicleStatus;

    fn t() -> Telemetry {
        Telemetry {
            nav: NavState::default(),
            status: VehicleStatus::default(),
            truth: None,
        }
    }

    fn connect(f: &mut BlueyeFace, name: &str, observer: bool) -> proto::ConnectClientRep {
        let req = proto::ConnectClientReq {
            client_info: Some(proto::ClientInfo {
                name: name.into(),
                is_observer: observer,
                ..Default::default()
            }),
        };
        let [_, body] = f.request("ConnectClientReq", &req.encode_to_vec(), 0.0, &t());
        proto::ConnectClientRep::decode(&body[..]).expect("a reply")
    }

    #[test]
    fn the_first_client_is_in_control_and_a_disconnect_hands_it_on_at_once() {
        let mut f = BlueyeFace::new();
        let watcher = connect(&mut f, "watcher", true);
        let app = connect(&mut f, "app", false);
        let sdk = connect(&mut f, "sdk", false);
        assert_eq!(
            (watcher.client_id, watcher.client_id_in_control),
            (1, 0),
            "observers never take control"
        );
        assert_eq!((app.client_id, app.client_id_in_control), (2, 2));
        assert_eq!(sdk.client_id_in_control, 2);
        // The SDK's take_control: drop the holder, be told who holds it now.
        let bye = proto::DisconnectClientReq { client_id: 2 };
        let [name, body] = f.request("DisconnectClientReq", &bye.encode_to_vec(), 0.1, &t());
        assert_eq!(name, b"blueye.protocol.DisconnectClientRep");
        let rep = proto::DisconnectClientRep::decode(&body[..]).expect("reply");
        assert_eq!(rep.client_id_in_control, 3);
        let [name, _] = f.request("SomethingNewReq", &[], 0.2, &t());
        assert_eq!(
            name, b"blueye.protocol.SomethingNewRep",
            "every request is answered"
        );
    }

    #[test]
    fn motion_moves_it_until_the_watchdog_runs_out() {
        let mut f = BlueyeFace::new();
        connect(&mut f, "sdk", false);
        let input = proto::MotionInputCtrl {
            motion_input: Some(proto::MotionInput {
                heave: 0.5,
                yaw: 0.25,
                ..Default::default()
            }),
        };
        f.control("MotionInputCtrl", &input.encode_to_vec(), 0.5);
        let w = f.demand(&NavState::default());
        assert_eq!((w.heave, w.yaw), (0.5, 0.25));
        let dog = proto::WatchdogCtrl {
            connection_duration: None,
            client_id: 1,
        };
        f.control("WatchdogCtrl", &dog.encode_to_vec(), 1.0);
        f.tick(3.9, &t());
        assert_eq!(f.demand(&NavState::default()).heave, 0.5, "heard 2.9 s ago");
        f.tick(4.1, &t());
        assert_eq!(
            f.demand(&NavState::default()),
            Wrench::ZERO,
            "3.1 s without a watchdog"
        );
        f.tick(5.1, &t());
        assert_eq!(f.in_control(), 0, "dropped after 4 s");
    }

    #[test]
    fn garbage_requests_are_answered_and_garbage_controls_dropped() {
        let mut f = BlueyeFace::new();
        connect(&mut f, "sdk", false);
        let mut state = 0x853c_49e6_748f_ea9b_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let requests = [
            "PingReq",
            "ConnectClientReq",
            "DisconnectClientReq",
            "SyncTimeReq",
            "SetPubFrequencyReq",
            "GetTelemetryReq",
            "NobodyKnowsReq",
        ];
        let controls = [
            "MotionInputCtrl",
            "WatchdogCtrl",
            "AutoDepthCtrl",
            "AutoHeadingCtrl",
            "StationKeepingCtrl",
            "LightsCtrl",
            "TakePictureCtrl",
        ];
        for round in 0..5_000u32 {
            let len = (next() % 40) as usize;
            let body: Vec<u8> = (0..len).map(|_| next() as u8).collect();
            let now = f64::from(round) * 0.01;
            let name = requests[round as usize % requests.len()];
            let [reply, _] = f.request(name, &body, now, &t());
            assert!(
                reply.ends_with(b"Rep"),
                "{name}: {}",
                String::from_utf8_lossy(&reply)
            );
            f.control(controls[round as usize % controls.len()], &body, now);
            f.tick(now, &t());
            let w = f.demand(&NavState::default());
            for v in [w.surge, w.sway, w.heave, w.yaw] {
                assert!(v.is_finite() && v.abs() <= 1.0, "{w:?}");
            }
        }
    }

    #[test]
    fn telemetry_comes_at_the_rates_asked() {
        let mut f = BlueyeFace::new();
        let ask = proto::SetPubFrequencyReq {
            message_type: "DepthTel".into(),
            frequency: 50.0,
        };
        let [_, ok] = f.request("SetPubFrequencyReq", &ask.encode_to_vec(), 0.0, &t());
        assert_eq!(
            proto::SetPubFrequencyRep::decode(&ok[..]).map(|r| r.success),
            Ok(true)
        );
        let mut depths = 0;
        for k in 0..100 {
            for [name, _] in f.tick(f64::from(k) * 0.01, &t()) {
                depths += usize::from(name == b"blueye.protocol.DepthTel");
            }
        }
        assert_eq!(depths, 50);
    }
}

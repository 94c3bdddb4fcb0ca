//! The `blueye` vehicle backend: a Blueye drone (Pioneer, Pro, X1, X3) over its protocol v3,
//! connecting as Blueye's own `blueye.sdk` does.
//!
//! `connect` starts one session task, after the pattern of the runtime's vehicle backends.
//! The session asks the drone who it is (`GET /diagnostics/drone_info` on port 80), opens the
//! three ZeroMQ sockets (SUB 5555 telemetry, REQ 5556 requests, PUB 5557 control), pings,
//! connects as a client (`ConnectClientReq`), takes control if told to (as the SDK's
//! `disconnect_other_clients` does), sets the drone's clock, sends a zero motion input, and
//! asks for its telemetry rates. Then it reads telemetry into a [`Latest`], sends the
//! watchdog every second and the motion input at every new wrench. A drone silent for
//! `link_timeout_s` is a lost link and the session starts over until the drone is back.
//! Another client taking control is a lost link too, and is not fought: the session goes on
//! listening, and flies again only if the drone hands control back. At shutdown it sends a
//! zero input and releases its place (`DisconnectClientReq`).

use std::time::Duration;

use aquachat_runtime::backend::{
    Capabilities, Latest, LinkWatch, Telemetry, VehicleBackend, VehicleError, check_link_config,
};
use aquachat_runtime::msg::{VehicleMode, Wrench};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::{BasePose, Navigation};
use aquachat_runtime::{Clock, ConfigError};
use async_trait::async_trait;
use bytes::Bytes;
use tokio::sync::{mpsc, oneshot, watch};
use tokio::task::JoinHandle;
use zeromq::{
    PubSocket, ReqSocket, Socket, SocketOptions, SocketRecv, SocketSend, SubSocket, ZmqMessage,
};

use super::config::{BlueyeConfig, BlueyePosition};
use super::convert::{Heard, attitude_of, motion_of};
use super::proto::{self, Named};

/// A drone answers a request within milliseconds; longer only holds up a reconnection, s.
const MAX_REQUEST_TIMEOUT_S: f64 = 10.0;

/// What the backend asks of the session.
enum Order {
    Mode(VehicleMode),
    Capture,
    /// Zero input, then leave the drone's client list; told when done.
    Release(oneshot::Sender<()>),
}

/// The `blueye` backend.
pub struct Blueye {
    cfg: BlueyeConfig,
    clock: Clock,
    heard: Latest<Heard>,
    motion: watch::Sender<(Wrench, bool)>,
    orders: Option<mpsc::Sender<Order>>,
    task: Option<JoinHandle<()>>,
    watch: LinkWatch,
    armed: bool,
}

impl Drop for Blueye {
    fn drop(&mut self) {
        if let Some(t) = &self.task {
            t.abort();
        }
    }
}

impl Blueye {
    /// Registry factory: reads `[vehicle.blueye]`; opens nothing.
    pub fn factory(init: &BackendInit<'_>) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let cfg: BlueyeConfig = init.config.extract()?;
        if cfg.address.trim().is_empty() || cfg.address.contains(['/', ' ']) {
            return Err(init.config.error(
                "address",
                "an IP address or host name, without a port or a scheme (the drone's ports are fixed)",
            ));
        }
        check_link_config(init, "blueye", cfg.link_timeout_s, true)?;
        if !(0.0..=100.0).contains(&cfg.telemetry_hz) {
            return Err(init.config.error(
                "telemetry_hz",
                "must be in [0, 100] Hz (0: leave the drone's rates)",
            ));
        }
        init.config.positive_up_to(
            "request_timeout_s",
            cfg.request_timeout_s,
            MAX_REQUEST_TIMEOUT_S,
        )?;
        init.config.positive("depth_rating_m", cfg.depth_rating_m)?;
        if cfg.lights.is_some_and(|l| !(0.0..=1.0).contains(&l)) {
            return Err(init.config.error("lights", "must be between 0 and 1"));
        }
        if cfg.local_origin.is_some() && cfg.position == BlueyePosition::None {
            return Err(init.config.error(
                "local_origin",
                "says where positions are measured from, but `position` is \"none\"",
            ));
        }
        let (motion, _) = watch::channel((Wrench::ZERO, false));
        Ok(Box::new(Blueye {
            watch: LinkWatch::new(cfg.link_timeout_s),
            clock: init.clock.clone(),
            heard: Latest::new(Heard::default()),
            motion,
            orders: None,
            task: None,
            armed: false,
            cfg,
        }))
    }

    fn who(&self) -> String {
        format!("the Blueye drone at {}", self.cfg.address)
    }

    /// What was heard, while the drone is heard now and flown by us: an order sent
    /// otherwise would go nowhere.
    fn flying(&self, now_s: f64) -> Result<Heard, VehicleError> {
        let (heard, heard_s) = self.heard.read();
        self.watch.check(heard_s, now_s, &self.who())?;
        if let Some(holder) = heard.control_lost() {
            return Err(VehicleError::Link(format!(
                "{holder} took control of the drone"
            )));
        }
        if heard.client_id.is_none() {
            return Err(VehicleError::Link(format!(
                "not connected to {}: connecting again",
                self.who()
            )));
        }
        Ok(heard)
    }

    /// Hands an order to the session, to a drone connected now.
    async fn order(&self, order: Order) -> Result<(), VehicleError> {
        self.flying(self.clock.now_s())?;
        let orders = self
            .orders
            .as_ref()
            .ok_or_else(|| VehicleError::Link("not connected".into()))?;
        orders.try_send(order).map_err(|_| {
            VehicleError::Link("the session with the drone is not taking orders".into())
        })
    }
}

#[async_trait]
impl VehicleBackend for Blueye {
    fn capabilities(&self) -> Capabilities {
        let (navigation, modes) = match self.cfg.position {
            BlueyePosition::Dvl => (
                Navigation::Position,
                vec![
                    VehicleMode::Manual,
                    VehicleMode::DepthHold,
                    VehicleMode::PositionHold,
                ],
            ),
            BlueyePosition::None => (
                Navigation::DepthAndHeading {
                    missing: "a Blueye knows its position only with a DVL fitted; with one, set [vehicle.blueye] position = \"dvl\"".into(),
                },
                vec![VehicleMode::Manual, VehicleMode::DepthHold],
            ),
        };
        Capabilities {
            kind: "blueye",
            simulated: false,
            axes: [true; 4],
            max_speed_m_s: 1.0,
            max_depth_m: Some(self.cfg.depth_rating_m),
            modes,
            navigation,
        }
    }

    async fn connect(&mut self) -> Result<(), VehicleError> {
        let (orders, orders_rx) = mpsc::channel(16);
        let session = Session {
            cfg: self.cfg.clone(),
            clock: self.clock.clone(),
            heard: self.heard.clone(),
            motion: self.motion.subscribe(),
            orders: orders_rx,
        };
        self.task = Some(tokio::spawn(session.run()));
        self.orders = Some(orders);
        Ok(())
    }

    async fn arm(&mut self, armed: bool) -> Result<(), VehicleError> {
        // A Blueye has no arming of its own: its thrusters follow the client in control, and
        // this backend sends zero input while disarmed.
        self.armed = armed;
        self.motion.send_modify(|(_, a)| *a = armed);
        Ok(())
    }

    async fn set_mode(&mut self, mode: VehicleMode) -> Result<(), VehicleError> {
        if !self.capabilities().modes.contains(&mode) {
            return Err(VehicleError::Rejected(format!(
                "the Blueye backend has no {} mode here",
                mode.as_str()
            )));
        }
        self.order(Order::Mode(mode)).await
    }

    async fn command(&mut self, wrench: Wrench) -> Result<(), VehicleError> {
        self.motion.send_if_modified(|(w, _)| {
            let changed = *w != wrench;
            *w = wrench;
            changed
        });
        Ok(())
    }

    async fn capture(&mut self) -> Result<(), VehicleError> {
        self.order(Order::Capture).await
    }

    async fn update(&mut self, now_s: f64) -> Result<Telemetry, VehicleError> {
        let origin = (self.cfg.position == BlueyePosition::Dvl).then(|| {
            self.cfg.local_origin.unwrap_or(BasePose {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                yaw_deg: 0.0,
            })
        });
        let told = self.flying(now_s).and_then(|heard| {
            heard.telemetry(
                origin.as_ref(),
                self.armed,
                self.cfg.link_timeout_s,
                now_s,
                &self.who(),
            )
        });
        if told.is_err() {
            // Nothing stale goes out when it comes back.
            self.motion.send_modify(|(w, _)| *w = Wrench::ZERO);
        }
        told
    }

    async fn disconnect(&mut self) -> Result<(), VehicleError> {
        let (done, released) = oneshot::channel();
        // Whether the drone is flown by us now or not: the session knows what to release.
        let sent = match &self.orders {
            Some(orders) => orders.send(Order::Release(done)).await.is_ok(),
            None => false,
        };
        if sent {
            let wait = self.clock.sleep(Duration::from_secs_f64(
                2.0 * self.cfg.request_timeout_s + 0.5,
            ));
            tokio::select! {
                _ = released => {}
                _ = wait => tracing::warn!(address = %self.cfg.address, "the drone did not answer the release"),
            }
        }
        if let Some(t) = self.task.take() {
            t.abort();
        }
        self.orders = None;
        Ok(())
    }
}

/// The session's half of the backend.
struct Session {
    cfg: BlueyeConfig,
    clock: Clock,
    heard: Latest<Heard>,
    motion: watch::Receiver<(Wrench, bool)>,
    orders: mpsc::Receiver<Order>,
}

/// Three sockets and who we are on the drone.
struct Link {
    sub: SubSocket,
    ctrl: PubSocket,
    req: Requester,
    client_id: u32,
    connected_s: f64,
}

impl Session {
    /// Connects, flies, and connects again whenever the drone is lost, until aborted.
    async fn run(mut self) {
        let mut failures = 0u32;
        // Control lost to another client once is not taken back on reconnecting.
        let mut may_take = self.cfg.take_control;
        loop {
            match self.open(may_take).await {
                Ok(link) => {
                    if failures > 0 {
                        tracing::info!(address = %self.cfg.address, "drone reached again");
                    }
                    failures = 0;
                    match self.fly(link).await {
                        Ended::Lost { yielded } => may_take &= !yielded,
                        Ended::Released => return,
                    }
                }
                Err(e) => {
                    if failures == 0 {
                        tracing::warn!(address = %self.cfg.address, error = %e, "cannot connect to the drone; trying again");
                    }
                    failures += 1;
                }
            }
            self.heard.edit(|h| {
                h.client_id = None;
                h.in_control = None;
            });
            // Orders meanwhile go nowhere (they were given as the drone went; `order` refuses
            // them while it is gone): said, and a release ends the session at once.
            while let Ok(order) = self.orders.try_recv() {
                match order {
                    Order::Release(done) => {
                        let _ = done.send(());
                        return;
                    }
                    Order::Mode(mode) => tracing::warn!(
                        mode = mode.as_str(),
                        "mode not changed: the drone was lost before the order reached it"
                    ),
                    Order::Capture => {
                        tracing::warn!(
                            "no picture taken: the drone was lost before the order reached it"
                        )
                    }
                }
            }
            self.clock.sleep(Duration::from_secs(1)).await;
        }
    }

    async fn open(&mut self, take_control: bool) -> Result<Link, String> {
        let address = &self.cfg.address;
        let info = drone_info(address).await?;
        let endpoint = |port: u16| format!("tcp://{address}:{port}");
        let mut sub = SubSocket::with_options(socket_options());
        sub.connect(&endpoint(5555))
            .await
            .map_err(|e| format!("telemetry port 5555: {e}"))?;
        sub.subscribe("")
            .await
            .map_err(|e| format!("subscribing to telemetry: {e}"))?;
        let mut ctrl = PubSocket::with_options(socket_options());
        ctrl.connect(&endpoint(5557))
            .await
            .map_err(|e| format!("control port 5557: {e}"))?;
        let mut req = Requester::open(
            endpoint(5556),
            Duration::from_secs_f64(self.cfg.request_timeout_s),
        )
        .await?;
        req.ask::<_, proto::PingRep>(&proto::PingReq {}, Duration::from_secs(1))
            .await?;
        let hello = proto::ConnectClientReq {
            client_info: Some(proto::ClientInfo {
                r#type: "AquaChat".into(),
                version: env!("CARGO_PKG_VERSION").into(),
                device_type: "Computer".into(),
                platform: std::env::consts::OS.into(),
                platform_version: String::new(),
                name: self.cfg.client_name.clone(),
                is_observer: false,
            }),
        };
        let rep: proto::ConnectClientRep = req.ask(&hello, req.timeout).await?;
        let us = rep.client_id;
        let mut holder = rep.client_id_in_control;
        if holder != us && take_control {
            // As the SDK's take_control: ask the drone to drop whoever holds it, until we do.
            for _ in 0..3 {
                if holder == us || holder == 0 {
                    break;
                }
                let r: proto::DisconnectClientRep = req
                    .ask(
                        &proto::DisconnectClientReq { client_id: holder },
                        req.timeout,
                    )
                    .await?;
                holder = r.client_id_in_control;
            }
        }
        tracing::info!(
            address = %address,
            software = %info.software,
            serial = %info.serial,
            client = us,
            in_control = holder == us,
            "connected to the drone"
        );
        self.heard.edit(|h| {
            h.client_id = Some(us);
            h.in_control = Some(holder);
        });
        let mut link = Link {
            sub,
            ctrl,
            req,
            client_id: us,
            connected_s: self.clock.now_s(),
        };
        if holder == us {
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs() as i64)
                .unwrap_or(0);
            let sync = proto::SyncTimeReq {
                time: Some(proto::SystemTime {
                    unix_timestamp: Some(proto::Timestamp {
                        seconds: now,
                        nanos: 0,
                    }),
                }),
            };
            let _: proto::SyncTimeRep = link.req.ask(&sync, link.req.timeout).await?;
            send(&mut link.ctrl, &zero_motion()).await?;
            if let Some(l) = self.cfg.lights {
                let lights = proto::LightsCtrl {
                    lights: Some(proto::Lights { value: l as f32 }),
                };
                send(&mut link.ctrl, &lights).await?;
            }
        }
        if self.cfg.telemetry_hz > 0.0 {
            let mut names = vec![
                proto::DepthTel::NAME,
                proto::AttitudeTel::NAME,
                proto::CalibratedImuTel::NAME,
            ];
            if self.cfg.position == BlueyePosition::Dvl {
                names.push(proto::PositionEstimateTel::NAME);
            }
            for name in names {
                let ask = proto::SetPubFrequencyReq {
                    message_type: name.into(),
                    frequency: self.cfg.telemetry_hz as f32,
                };
                let r: proto::SetPubFrequencyRep = link.req.ask(&ask, link.req.timeout).await?;
                if !r.success {
                    tracing::warn!(message = name, "the drone refused the telemetry rate");
                }
            }
        }
        Ok(link)
    }

    /// Reads telemetry, sends the watchdog and the motion input, carries out orders, until
    /// the drone goes silent or we release it.
    async fn fly(&mut self, mut link: Link) -> Ended {
        let mut tick = self.clock.interval(Duration::from_secs(1));
        // Control went to another client during this session (it is not taken back), and
        // whether it is elsewhere now.
        let mut yielded = false;
        let mut elsewhere = false;
        let lost = |yielded| Ended::Lost { yielded };
        loop {
            tokio::select! {
                got = link.sub.recv() => match got {
                    Ok(msg) => self.telemetry(&msg),
                    Err(e) => {
                        tracing::warn!(error = %e, "telemetry socket failed");
                        return lost(yielded);
                    }
                },
                _ = tick.tick() => {
                    let now = self.clock.now_s();
                    let (heard, heard_s) = self.heard.read();
                    if heard_s.is_none_or(|at| now - at > self.cfg.link_timeout_s) && now - link.connected_s > self.cfg.link_timeout_s {
                        tracing::warn!(address = %self.cfg.address, "no telemetry from the drone: connecting again");
                        return lost(yielded);
                    }
                    match (heard.control_lost(), elsewhere) {
                        (Some(holder), false) => {
                            tracing::warn!(%holder, "another client took control of the drone; not taking it back");
                            (yielded, elsewhere) = (true, true);
                        }
                        (None, true) => {
                            tracing::info!("the drone handed control back");
                            elsewhere = false;
                        }
                        _ => {}
                    }
                    let dog = proto::WatchdogCtrl {
                        connection_duration: Some(proto::ConnectionDuration {
                            value: (now - link.connected_s).max(0.0) as i32,
                        }),
                        client_id: link.client_id,
                    };
                    if send(&mut link.ctrl, &dog).await.is_err() {
                        return lost(yielded);
                    }
                    // The drone keeps the last input; sent again with the watchdog, an input
                    // lost on the way (before a subscription took hold) is not lost for good.
                    if heard.control_lost().is_none() {
                        let (wrench, armed) = *self.motion.borrow();
                        let input = proto::MotionInputCtrl {
                            motion_input: Some(motion_of(if armed { wrench } else { Wrench::ZERO })),
                        };
                        if send(&mut link.ctrl, &input).await.is_err() {
                            return lost(yielded);
                        }
                    }
                }
                changed = self.motion.changed() => {
                    if changed.is_err() {
                        return Ended::Released;
                    }
                    let (wrench, armed) = *self.motion.borrow_and_update();
                    let (heard, _) = self.heard.read();
                    if heard.control_lost().is_none() {
                        let input = proto::MotionInputCtrl {
                            motion_input: Some(motion_of(if armed { wrench } else { Wrench::ZERO })),
                        };
                        if send(&mut link.ctrl, &input).await.is_err() {
                            return lost(yielded);
                        }
                    }
                }
                order = self.orders.recv() => {
                    let Some(order) = order else { return Ended::Released };
                    match order {
                        Order::Mode(mode) => {
                            let depth = proto::AutoDepthCtrl { state: Some(proto::Enabled { enabled: mode == VehicleMode::DepthHold }) };
                            let station = proto::StationKeepingCtrl { state: Some(proto::Enabled { enabled: mode == VehicleMode::PositionHold }) };
                            if send(&mut link.ctrl, &depth).await.is_err() || send(&mut link.ctrl, &station).await.is_err() {
                                return lost(yielded);
                            }
                        }
                        Order::Capture => {
                            if send(&mut link.ctrl, &proto::TakePictureCtrl::default()).await.is_err() {
                                return lost(yielded);
                            }
                        }
                        Order::Release(done) => {
                            // Input from any client moves a drone: none to one not ours.
                            if self.heard.read().0.control_lost().is_none() {
                                let _ = send(&mut link.ctrl, &zero_motion()).await;
                            }
                            let bye = proto::DisconnectClientReq { client_id: link.client_id };
                            let r: Result<proto::DisconnectClientRep, _> = link.req.ask(&bye, link.req.timeout).await;
                            if let Err(e) = r {
                                tracing::warn!(error = %e, "the drone did not confirm the release");
                            }
                            tracing::info!(address = %self.cfg.address, "control of the drone released");
                            let _ = done.send(());
                            return Ended::Released;
                        }
                    }
                }
            }
        }
    }

    /// One telemetry message: decoded into what was heard, or counted and dropped.
    fn telemetry(&self, msg: &ZmqMessage) {
        let (Some(name), Some(body)) = (msg.get(0).and_then(|f| proto::name_of(f)), msg.get(1))
        else {
            tracing::debug!(
                frames = msg.len(),
                "telemetry frame not in two parts: dropped"
            );
            return;
        };
        take_in(&self.heard, self.clock.now_s(), name, body);
    }
}

/// One telemetry message heard at `now`: decoded into what was heard, or dropped (garbage,
/// a message this backend does not use).
fn take_in(heard: &Latest<Heard>, now: f64, name: &str, body: &[u8]) {
    let bad = |e: prost::DecodeError| tracing::debug!(%name, error = %e, "telemetry not decoded: dropped");
    match name {
        "DepthTel" => match proto::decode::<proto::DepthTel>(body) {
            Ok(t) => {
                let d = f64::from(t.depth.unwrap_or_default().value);
                if d.is_finite() {
                    heard.heard(now, |h| h.depth(d, now));
                } else {
                    tracing::debug!(%name, "not a number: dropped");
                }
            }
            Err(e) => bad(e),
        },
        "AttitudeTel" => match proto::decode::<proto::AttitudeTel>(body) {
            Ok(t) => {
                let a = t.attitude.unwrap_or_default();
                if [a.roll, a.pitch, a.yaw].iter().all(|v| v.is_finite()) {
                    heard.heard(now, |h| h.attitude(attitude_of(&a), now));
                } else {
                    tracing::debug!(%name, "not a number: dropped");
                }
            }
            Err(e) => bad(e),
        },
        "CalibratedImuTel" => match proto::decode::<proto::CalibratedImuTel>(body) {
            Ok(t) => heard.edit(|h| {
                if let Some(g) = t.imu.and_then(|i| i.gyroscope)
                    && [g.x, g.y, g.z].iter().all(|v| v.is_finite())
                {
                    let rates = aquachat_runtime::msg::BodyRates {
                        p: g.x,
                        q: g.y,
                        r: g.z,
                    };
                    h.gyro = Some((rates, now));
                }
            }),
            Err(e) => bad(e),
        },
        "BatteryTel" => match proto::decode::<proto::BatteryTel>(body) {
            Ok(t) => heard.edit(|h| {
                h.battery = t.battery.filter(|b| b.level.is_finite()).map(|b| {
                    aquachat_runtime::msg::Battery {
                        percent: (f64::from(b.level) * 100.0).clamp(0.0, 100.0),
                        voltage_v: Some(f64::from(b.voltage)).filter(|v| v.is_finite()),
                    }
                })
            }),
            Err(e) => bad(e),
        },
        "ControlModeTel" => match proto::decode::<proto::ControlModeTel>(body) {
            Ok(t) => heard.edit(|h| h.modes = t.state.unwrap_or_default()),
            Err(e) => bad(e),
        },
        "ConnectedClientsTel" => match proto::decode::<proto::ConnectedClientsTel>(body) {
            Ok(t) => heard.edit(|h| {
                h.in_control = Some(t.client_id_in_control);
                h.holder = t
                    .connected_clients
                    .iter()
                    .find(|c| c.client_id == t.client_id_in_control)
                    .and_then(|c| c.client_info.as_ref())
                    .map(|i| {
                        format!(
                            "{} ({}, client {})",
                            i.r#type, i.name, t.client_id_in_control
                        )
                    })
                    .or_else(|| {
                        (t.client_id_in_control == 0)
                            .then(|| "nobody (the drone gave control to no client)".to_string())
                    });
            }),
            Err(e) => bad(e),
        },
        "PositionEstimateTel" => match proto::decode::<proto::PositionEstimateTel>(body) {
            Ok(t) => heard.edit(|h| {
                h.position = t
                    .position_estimate
                    .filter(|p| p.northing.is_finite() && p.easting.is_finite())
                    .map(|p| (p, now));
            }),
            Err(e) => bad(e),
        },
        _ => {}
    }
}

enum Ended {
    /// The drone went silent: connect again (and if another client took control meanwhile,
    /// do not take it back).
    Lost { yielded: bool },
    /// We let go.
    Released,
}

fn zero_motion() -> proto::MotionInputCtrl {
    proto::MotionInputCtrl {
        motion_input: Some(proto::MotionInput::default()),
    }
}

/// Sends a control message on the PUB socket.
async fn send<M: Named>(ctrl: &mut PubSocket, msg: &M) -> Result<(), String> {
    ctrl.send(message(msg))
        .await
        .map_err(|e| format!("sending {}: {e}", M::NAME))
}

/// A message as a two-frame ZeroMQ message.
pub fn message<M: Named>(msg: &M) -> ZmqMessage {
    let [name, body] = proto::frames(msg);
    let mut m = ZmqMessage::from(Bytes::from(name));
    m.push_back(Bytes::from(body));
    m
}

/// The REQ socket, reopened after a request goes unanswered (a REQ socket waits for its
/// reply forever otherwise).
struct Requester {
    socket: ReqSocket,
    endpoint: String,
    timeout: Duration,
}

/// A drone that is not there is not waited for: its sockets give up connecting after 2 s.
fn socket_options() -> SocketOptions {
    let mut options = SocketOptions::default();
    options.connect_timeout(Duration::from_secs(2));
    options
}

impl Requester {
    async fn open(endpoint: String, timeout: Duration) -> Result<Self, String> {
        let mut socket = ReqSocket::with_options(socket_options());
        socket
            .connect(&endpoint)
            .await
            .map_err(|e| format!("request port {endpoint}: {e}"))?;
        Ok(Self {
            socket,
            endpoint,
            timeout,
        })
    }

    /// Sends `msg` and waits up to `timeout` (real time: a network round trip) for a reply
    /// of type `R`.
    async fn ask<M: Named, R: Named>(&mut self, msg: &M, timeout: Duration) -> Result<R, String> {
        self.socket
            .send(message(msg))
            .await
            .map_err(|e| format!("sending {}: {e}", M::NAME))?;
        let reply = match tokio::time::timeout(timeout, self.socket.recv()).await {
            Ok(Ok(reply)) => reply,
            Ok(Err(e)) => return Err(format!("waiting for the reply to {}: {e}", M::NAME)),
            Err(_) => {
                let mut fresh = ReqSocket::with_options(socket_options());
                if fresh.connect(&self.endpoint).await.is_ok() {
                    self.socket = fresh;
                }
                return Err(format!(
                    "no reply to {} within {:.0} ms",
                    M::NAME,
                    timeout.as_secs_f64() * 1000.0
                ));
            }
        };
        let body = reply.get(1).map(|b| b.as_ref()).unwrap_or_default();
        proto::decode::<R>(body)
            .map_err(|e| format!("the reply to {} did not decode: {e}", M::NAME))
    }
}

/// What the drone says it is.
struct DroneInfo {
    software: String,
    serial: String,
}

/// `GET /diagnostics/drone_info`: a drone, with software new enough for protocol v3 (3.2 or
/// later, as the SDK requires).
async fn drone_info(address: &str) -> Result<DroneInfo, String> {
    let url = format!("http://{address}/diagnostics/drone_info");
    let client = reqwest::Client::builder()
        .timeout(Duration::from_secs(3))
        .build()
        .map_err(|e| e.to_string())?;
    let reply = client
        .get(&url)
        .send()
        .await
        .map_err(|e| format!("{url}: {e}"))?;
    let json: serde_json::Value = reply
        .json()
        .await
        .map_err(|e| format!("{url}: not a drone's answer ({e})"))?;
    let software = json["sw_version"]
        .as_str()
        .ok_or_else(|| format!("{url}: no sw_version: not a Blueye drone"))?
        .to_string();
    let short = software.split('-').next().unwrap_or("");
    let mut parts = short.split('.').map(|p| p.parse::<u32>().unwrap_or(0));
    let (major, minor) = (parts.next().unwrap_or(0), parts.next().unwrap_or(0));
    if (major, minor) < (3, 2) {
        return Err(format!(
            "the drone runs Blunux {software}; protocol v3 needs 3.2 or later"
        ));
    }
    Ok(DroneInfo {
        software,
        serial: json["serial_number"].as_str().unwrap_or("?").to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garbage_telemetry_is_dropped_and_never_a_panic() {
        let heard = Latest::new(Heard::default());
        let names = [
            "DepthTel",
            "AttitudeTel",
            "CalibratedImuTel",
            "BatteryTel",
            "ControlModeTel",
            "ConnectedClientsTel",
            "PositionEstimateTel",
            "SomethingNewTel",
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for round in 0..20_000u32 {
            let len = (next() % 48) as usize;
            let body: Vec<u8> = (0..len).map(|_| next() as u8).collect();
            take_in(
                &heard,
                f64::from(round) * 0.01,
                names[round as usize % names.len()],
                &body,
            );
        }
        // What decoded is a number: garbage floats (NaN, infinities) are no telemetry.
        let (h, _) = heard.read();
        assert!(h.depth.is_some(), "some garbage decodes as a depth");
        assert!(
            h.depth
                .is_none_or(|(d, r, _)| d.is_finite() && r.is_finite())
        );
        assert!(
            h.attitude.is_none_or(|(a, r, _)| {
                [a.roll, a.pitch, a.yaw, r].iter().all(|v| v.is_finite())
            })
        );
        assert!(
            h.gyro
                .is_none_or(|(g, _)| [g.p, g.q, g.r].iter().all(|v| v.is_finite()))
        );
        assert!(h.battery.is_none_or(
            |b| (0.0..=100.0).contains(&b.percent) && b.voltage_v.is_none_or(f64::is_finite)
        ));
        assert!(
            h.position
                .is_none_or(|(p, _)| p.northing.is_finite() && p.easting.is_finite())
        );
    }

    fn blueye(extra: &str) -> Result<Box<dyn VehicleBackend>, ConfigError> {
        let text = format!(
            "[deployment]\nname = \"b\"\n[clock]\nmode = \"wall\"\n[world]\nbase = {{ x = 0.0, y = 0.0 }}\n\
             [limits]\nmax_depth_m = 20.0\nmin_standoff_m = 0.5\n[actors]\nvehicle = {{ kind = \"vehicle\" }}\n\
             [vehicle.blueye]\naddress = \"127.0.0.9\"\n{extra}"
        );
        let d =
            aquachat_runtime::Deployment::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
        Blueye::factory(&BackendInit {
            owner: "vehicle",
            config: d.section("vehicle.blueye"),
            site: &d.site,
            seed: 0,
            clock: Clock::wall(1.0),
        })
    }

    #[test]
    fn timeouts_too_long_for_a_timer_are_refused_by_name() {
        for key in ["request_timeout_s", "link_timeout_s"] {
            let e = blueye(&format!("{key} = 1e300\n"))
                .err()
                .expect("refused")
                .to_string();
            assert!(e.contains(key) && e.contains("at most"), "{e}");
        }
    }

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn orders_to_a_drone_not_reached_are_refused_not_lost() {
        // Nobody answers on 127.0.0.9: the session keeps trying to reach it.
        let mut b = blueye("").unwrap_or_else(|e| panic!("{e}"));
        b.connect().await.expect("connect");
        tokio::time::sleep(Duration::from_millis(200)).await;
        let e = b
            .set_mode(VehicleMode::DepthHold)
            .await
            .expect_err("not reached");
        assert!(e.is_link(), "{e}");
        let e = b.capture().await.expect_err("not reached");
        assert!(e.is_link(), "{e}");
        let e = b.update(0.0).await.expect_err("nothing heard");
        assert!(matches!(e, VehicleError::Connecting(_)), "{e}");
        b.disconnect().await.expect("released");
    }
}

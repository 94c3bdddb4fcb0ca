//! How fast a telemetry frame becomes a command on each wire, beside the in-process
//! simulator's loop, and how well the paper's helix is flown through each wire. Run:
//! `cargo bench --bench vehicle_link` (as root: the Blueye peer binds port 80 on 127.0.0.8).
//! The last line is one JSON object.
//!
//! Latency. The bench plays the vehicle: it reports a depth, and every half second steps it
//! by 0.4 m while the deployment holds station. The first command after the step whose heave
//! answers it marks the reply: the time from the first frame with the new depth leaving the
//! peer's socket to that command arriving at the peer's socket. In between: two loopback
//! crossings, the backend's receive task, the vehicle actor's update (at 50 Hz, so up to
//! 20 ms of waiting for its tick), the controller, and the backend's send. In process, the
//! same loop without the wire: from a navigation message on the bus to the controller's
//! command answering it (the vehicle actor's tick is not in it).
//!
//! Helix. The paper's spiral through each wire into the simulator served in this process
//! (`sim-serve`'s faces), at 10 times real time, against the same mission in process. In
//! process the tracking error is judged on the true state; through a wire there is no true
//! state, and it is judged on the vehicle's own navigation.

use std::net::UdpSocket;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use aquachat::builtin_registry;
use aquachat::mission::{RunOptions, run_mission};
use aquachat_backends::serve::blueye::face::BlueyeFace;
use aquachat_backends::vehicle::blueye::{message, proto};
use aquachat_backends::vehicle::mavlink::MavHeader;
use aquachat_backends::vehicle::mavlink::dialect::{
    ATTITUDE_DATA, COMMAND_ACK_DATA, HEARTBEAT_DATA, MavAutopilot, MavMessage, MavModeFlag,
    MavResult, MavState, MavType, VFR_HUD_DATA,
};
use aquachat_backends::vehicle::mavlink::frames::{FrameReader, encode};
use aquachat_runtime::backend::Telemetry;
use aquachat_runtime::msg::{NavState, VehicleStatus};
use aquachat_runtime::topics::{NAV_STATE, VEHICLE_COMMAND};
use aquachat_runtime::{Bus, Clock, Deployment, Supervisor, prepare};
use serde_json::{Value, json};
use zeromq::{PubSocket, RepSocket, Socket, SocketRecv, SocketSend, SubSocket};

const HELIX: &str = "Inspect the entire net cage using a spiral method at a 3-meter distance";
/// Steps timed on each wire.
const STEPS: usize = 60;
const STEP_S: f64 = 0.5;
const DEPTHS: [f64; 2] = [2.0, 2.4];

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i]
}

fn figures(mut us: Vec<f64>) -> Value {
    us.sort_by(f64::total_cmp);
    json!({"p50": percentile(&us, 0.5), "p99": percentile(&us, 0.99), "samples": us.len()})
}

fn load(path: &str, overrides: &[(&str, Value)]) -> Deployment {
    let mut d = Deployment::load_with(path, false).unwrap_or_else(|e| panic!("{path}: {e}"));
    for (k, v) in overrides {
        d = d
            .with_override(k, v.clone())
            .unwrap_or_else(|e| panic!("{k}: {e}"));
    }
    d
}

/// A hold in a background thread, on `deployment`.
fn hold(deployment: Deployment, seconds: u32) -> std::thread::JoinHandle<()> {
    std::thread::spawn(move || {
        let _ = run_mission(
            &deployment,
            &builtin_registry(),
            RunOptions {
                command: Some(format!("hold for {seconds} seconds")),
                wall_timeout: Some(Duration::from_secs(u64::from(seconds) + 20)),
                ..RunOptions::default()
            },
        );
    })
}

/// A step of the reported depth and the reply it waits for.
struct Stepper {
    started: Instant,
    index: usize,
    sent: Option<Instant>,
    before: Option<f64>,
    samples: Vec<f64>,
}

impl Stepper {
    fn new() -> Self {
        Self {
            started: Instant::now(),
            index: 0,
            sent: None,
            before: None,
            samples: Vec::new(),
        }
    }

    /// The depth to report now; a new step starts every half second after a 3 s settle.
    fn depth(&mut self, last_heave: Option<f64>) -> f64 {
        let t = self.started.elapsed().as_secs_f64() - 3.0;
        let k = if t < 0.0 {
            0
        } else {
            1 + (t / STEP_S) as usize
        };
        if k != self.index {
            self.index = k;
            self.before = last_heave;
            self.sent = None;
        }
        DEPTHS[k % 2]
    }

    /// The frame with the depth of this step went out now.
    fn sent_now(&mut self) {
        if self.index > 0 && self.sent.is_none() {
            self.sent = Some(Instant::now());
        }
    }

    /// A command's heave (ours: down positive) arrived.
    fn heard(&mut self, heave: f64) {
        let (Some(sent), Some(before)) = (self.sent, self.before) else {
            return;
        };
        // Deeper than held: the answer is to heave up (negative), and back.
        let up = DEPTHS[self.index % 2] > DEPTHS[(self.index + 1) % 2];
        let answered = if up {
            heave < before - 0.05
        } else {
            heave > before + 0.05
        };
        if answered {
            self.samples.push(sent.elapsed().as_secs_f64() * 1e6);
            self.before = None;
        }
    }

    fn done(&self) -> bool {
        self.samples.len() >= STEPS
            || self.started.elapsed().as_secs_f64() > 3.0 + 3.0 * STEPS as f64 * STEP_S
    }
}

/// The MAVLink wire: the bench as ArduSub over UDP.
fn mavlink_latency() -> Vec<f64> {
    let socket = UdpSocket::bind("127.0.0.1:0").expect("udp");
    socket
        .set_read_timeout(Some(Duration::from_millis(1)))
        .expect("timeout");
    let port = socket.local_addr().expect("address").port();
    let mission = hold(
        load(
            "config/ardusub.toml",
            &[(
                "vehicle.mavlink.connection",
                json!(format!("udpout:127.0.0.1:{port}")),
            )],
        ),
        60,
    );
    let header = MavHeader {
        system_id: 1,
        component_id: 1,
        sequence: 0,
    };
    let mut reader = FrameReader::new();
    let mut peer = None;
    let (mut armed, mut mode) = (false, 19u32);
    let mut stepper = Stepper::new();
    let mut last_heave = None;
    let (mut next_fast, mut next_beat) = (Instant::now(), Instant::now());
    let mut buf = [0u8; 2048];
    while !stepper.done() {
        if let Ok((n, from)) = socket.recv_from(&mut buf) {
            peer = Some(from);
            reader.push(&buf[..n]);
            while let Some((_, msg)) = reader.next_frame() {
                match msg {
                    MavMessage::COMMAND_LONG(c) => {
                        if c.command == aquachat_backends::vehicle::mavlink::dialect::MavCmd::MAV_CMD_COMPONENT_ARM_DISARM {
                            armed = c.param1 == 1.0;
                        }
                        if c.command == aquachat_backends::vehicle::mavlink::dialect::MavCmd::MAV_CMD_DO_SET_MODE {
                            mode = c.param2 as u32;
                        }
                        let ack = MavMessage::COMMAND_ACK(COMMAND_ACK_DATA {
                            command: c.command,
                            result: MavResult::MAV_RESULT_ACCEPTED,
                            ..Default::default()
                        });
                        let _ = socket.send_to(&encode(header, &ack), from);
                    }
                    MavMessage::MANUAL_CONTROL(m) => {
                        let heave = (500.0 - f64::from(m.z)) / 500.0;
                        stepper.heard(heave);
                        last_heave = Some(heave);
                    }
                    _ => {}
                }
            }
        }
        let Some(to) = peer else { continue };
        let now = Instant::now();
        if now >= next_beat {
            next_beat = now + Duration::from_secs(1);
            let beat = MavMessage::HEARTBEAT(HEARTBEAT_DATA {
                custom_mode: mode,
                mavtype: MavType::MAV_TYPE_SUBMARINE,
                autopilot: MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
                base_mode: MavModeFlag::from_bits_retain(81 | if armed { 128 } else { 0 }),
                system_status: MavState::MAV_STATE_ACTIVE,
                mavlink_version: 3,
            });
            let _ = socket.send_to(&encode(header, &beat), to);
        }
        let depth = stepper.depth(last_heave);
        let fresh = stepper.sent.is_none() && stepper.index > 0;
        if now >= next_fast || fresh {
            next_fast = now + Duration::from_millis(20);
            let attitude = MavMessage::ATTITUDE(ATTITUDE_DATA::default());
            let hud = MavMessage::VFR_HUD(VFR_HUD_DATA {
                alt: -depth as f32,
                ..Default::default()
            });
            let _ = socket.send_to(&encode(header, &attitude), to);
            let _ = socket.send_to(&encode(header, &hud), to);
            stepper.sent_now();
        }
    }
    drop(socket);
    let _ = mission.join();
    stepper.samples
}

/// The Blueye wire: the bench as a drone on 127.0.0.8 (its requests answered by the face's
/// own logic, its telemetry stepped here).
fn blueye_latency() -> Result<Vec<f64>, String> {
    let address = "127.0.0.8";
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .map_err(|e| e.to_string())?;
    let (pubs, mut rep, mut sub) = rt.block_on(async {
        let web = tokio::net::TcpListener::bind((address, 80))
            .await
            .map_err(|e| format!("port 80 of {address}: {e} (run as root)"))?;
        tokio::spawn(aquachat_backends::serve::blueye::serve_http(web));
        let mut pubs = PubSocket::new();
        pubs.bind(&format!("tcp://{address}:5555"))
            .await
            .map_err(|e| e.to_string())?;
        let mut rep = RepSocket::new();
        rep.bind(&format!("tcp://{address}:5556"))
            .await
            .map_err(|e| e.to_string())?;
        let mut sub = SubSocket::new();
        sub.bind(&format!("tcp://{address}:5557"))
            .await
            .map_err(|e| e.to_string())?;
        sub.subscribe("").await.map_err(|e| e.to_string())?;
        Ok::<_, String>((pubs, rep, sub))
    })?;
    let mission = hold(
        load(
            "config/blueye.toml",
            &[("vehicle.blueye.address", json!(address))],
        ),
        60,
    );
    let samples = rt.block_on(async move {
        let mut pubs = pubs;
        let mut face = BlueyeFace::new();
        let mut stepper = Stepper::new();
        let mut last_heave = None;
        let mut tick = tokio::time::interval(Duration::from_millis(20));
        let telemetry = |depth: f64| Telemetry {
            nav: NavState { position: aquachat_runtime::msg::Position::new(0.0, 0.0, depth), ..NavState::default() },
            status: VehicleStatus::default(),
            truth: None,
        };
        while !stepper.done() {
            let depth = stepper.depth(last_heave);
            let fresh = stepper.sent.is_none() && stepper.index > 0;
            tokio::select! {
                req = rep.recv() => {
                    if let Ok(m) = req {
                        let name = m.get(0).and_then(|f| proto::name_of(f)).unwrap_or("").to_string();
                        let body = m.get(1).map(|b| b.to_vec()).unwrap_or_default();
                        let [n, b] = face.request(&name, &body, 0.0, &telemetry(depth));
                        let mut reply = zeromq::ZmqMessage::from(bytes::Bytes::from(n));
                        reply.push_back(bytes::Bytes::from(b));
                        let _ = rep.send(reply).await;
                    }
                }
                ctrl = sub.recv() => {
                    if let Ok(m) = ctrl
                        && m.get(0).and_then(|f| proto::name_of(f)) == Some("MotionInputCtrl")
                        && let Ok(c) = <proto::MotionInputCtrl as prost::Message>::decode(m.get(1).map(|b| b.as_ref()).unwrap_or_default())
                    {
                        let heave = f64::from(c.motion_input.unwrap_or_default().heave);
                        stepper.heard(heave);
                        last_heave = Some(heave);
                    }
                }
                _ = tick.tick(), if !fresh => {
                    let _ = pubs.send(message(&proto::DepthTel { depth: Some(proto::Depth { value: depth as f32 }) })).await;
                    let _ = pubs.send(message(&proto::AttitudeTel { attitude: Some(proto::Attitude::default()) })).await;
                }
                _ = std::future::ready(()), if fresh => {
                    let _ = pubs.send(message(&proto::DepthTel { depth: Some(proto::Depth { value: depth as f32 }) })).await;
                    stepper.sent_now();
                }
            }
        }
        stepper.samples
    });
    let _ = mission.join();
    Ok(samples)
}

/// In process: navigation on the bus to the controller's command answering it.
fn in_process_latency() -> Vec<f64> {
    let deployment = load("config/sim.toml", &[("clock.mode", json!("wall"))]);
    let registry = builtin_registry();
    let prepared = prepare(&registry, &deployment, None).expect("prepares");
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    rt.block_on(async move {
        let bus = Bus::new();
        let mut navs = bus.subscribe(&NAV_STATE).expect("nav");
        let mut commands = bus.subscribe(&VEHICLE_COMMAND).expect("commands");
        let sup = Supervisor::start(prepared, &bus);
        let seen: Arc<Mutex<Vec<(f64, Instant)>>> = Arc::default();
        let into = seen.clone();
        let watcher = tokio::spawn(async move {
            while let Some(n) = navs.recv().await {
                into.lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .push((n.stamp_s, Instant::now()));
            }
        });
        let mut samples = Vec::new();
        let until = Instant::now() + Duration::from_secs(10);
        while Instant::now() < until {
            if let Ok(Some(c)) =
                tokio::time::timeout(Duration::from_millis(100), commands.recv()).await
            {
                let at = Instant::now();
                let seen = seen.lock().unwrap_or_else(|e| e.into_inner());
                if let Some((_, t)) = seen.iter().rev().find(|(s, _)| *s == c.stamp_s) {
                    samples.push(at.duration_since(*t).as_secs_f64() * 1e6);
                }
            }
        }
        watcher.abort();
        sup.shutdown("bench over", Duration::from_secs(3)).await;
        samples
    })
}

/// The helix flown on `deployment`; its tracking RMS, m.
fn helix(deployment: &Deployment) -> Option<f64> {
    let outcome = run_mission(
        deployment,
        &builtin_registry(),
        RunOptions {
            command: Some(HELIX.into()),
            wall_timeout: Some(Duration::from_secs(120)),
            ..RunOptions::default()
        },
    )
    .ok()?;
    let s = outcome.summary?;
    (s.status == aquachat_runtime::msg::SummaryStatus::Completed).then_some(s.tracking.rms_m)
}

/// The helix through a face of `sim-serve` in this process, both sides at `factor`.
fn helix_through(face: &str, factor: f64) -> Option<f64> {
    let (file, overrides): (&str, Vec<(&str, Value)>) = match face {
        "ardusub" => (
            "config/ardusub.toml",
            vec![("vehicle.mavlink.position", json!("local_position_ned"))],
        ),
        _ => (
            "config/blueye.toml",
            vec![
                ("vehicle.blueye.position", json!("dvl")),
                ("vehicle.blueye.address", json!("127.0.0.8")),
            ],
        ),
    };
    let mut overrides = overrides;
    overrides.push(("clock.factor", json!(factor)));
    let clock = Clock::wall(factor);
    let served = load(file, &overrides);
    let (sim, _) = aquachat::serve::simulated_vehicle(&served, &builtin_registry(), &clock).ok()?;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .ok()?;
    let (port_tx, port_rx) = std::sync::mpsc::channel();
    let (stop_tx, stop_rx) = tokio::sync::oneshot::channel::<()>();
    let face = face.to_string();
    let server = std::thread::spawn(move || {
        rt.block_on(async move {
            let stop = async move {
                let _ = stop_rx.await;
            };
            if face == "ardusub" {
                use aquachat_backends::serve::ardusub::{Listen, serve};
                let listen = Listen::Tcp(([127, 0, 0, 1], 0).into());
                let _ = serve(
                    sim,
                    clock,
                    listen,
                    100.0,
                    |at| {
                        let _ = port_tx.send(at.port());
                    },
                    stop,
                )
                .await;
            } else {
                let ready = || {
                    let _ = port_tx.send(0);
                };
                let _ = aquachat_backends::serve::blueye::serve(
                    sim,
                    clock,
                    [127, 0, 0, 8].into(),
                    100.0,
                    ready,
                    stop,
                )
                .await;
            }
        })
    });
    let port = port_rx.recv_timeout(Duration::from_secs(10)).ok()?;
    if file == "config/ardusub.toml" {
        overrides.push((
            "vehicle.mavlink.connection",
            json!(format!("tcpout:127.0.0.1:{port}")),
        ));
    }
    let rms = helix(&load(file, &overrides));
    let _ = stop_tx.send(());
    let _ = server.join();
    rms
}

fn main() {
    let in_process = in_process_latency();
    let mavlink = mavlink_latency();
    let blueye = blueye_latency();
    let helix_in_process = helix(&load("config/sim.toml", &[]));
    let helix_mavlink = helix_through("ardusub", 10.0);
    let helix_blueye = helix_through("blueye", 10.0);
    let inp = figures(in_process);
    let mav = figures(mavlink);
    let (blu, blueye_error) = match blueye {
        Ok(s) => (figures(s), Value::Null),
        Err(e) => (json!({"p50": null, "p99": null, "samples": 0}), json!(e)),
    };
    println!(
        "telemetry frame to command: in process p50 {:.0} us p99 {:.0} us; mavlink p50 {:.0} us p99 {:.0} us; blueye p50 {} us p99 {} us",
        inp["p50"].as_f64().unwrap_or(f64::NAN),
        inp["p99"].as_f64().unwrap_or(f64::NAN),
        mav["p50"].as_f64().unwrap_or(f64::NAN),
        mav["p99"].as_f64().unwrap_or(f64::NAN),
        blu["p50"],
        blu["p99"]
    );
    println!(
        "{}",
        json!({
            "inprocess_p50_us": inp["p50"],
            "inprocess_p99_us": inp["p99"],
            "mavlink_p50_us": mav["p50"],
            "mavlink_p99_us": mav["p99"],
            "blueye_p50_us": blu["p50"],
            "blueye_p99_us": blu["p99"],
            "samples": {"inprocess": inp["samples"], "mavlink": mav["samples"], "blueye": blu["samples"]},
            "blueye_error": blueye_error,
            "helix_rms_m": {
                "in_process_truth": helix_in_process,
                "mavlink_nav": helix_mavlink,
                "blueye_nav": helix_blueye,
            },
        })
    );
}

//! The backend against a vehicle played here over UDP: what it reports before the vehicle
//! speaks, and arming and mode orders that return at once, with the answer (or its absence)
//! told by a later update while the pilot input goes on.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use aquachat_runtime::backend::{VehicleBackend, VehicleError};
use aquachat_runtime::msg::{LinkState, VehicleMode};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{Clock, Deployment};
use mavlink::MavHeader;
use mavlink::dialects::ardupilotmega::{
    ATTITUDE_DATA, COMMAND_ACK_DATA, HEARTBEAT_DATA, MavCmd, MavMessage, MavModeFlag, MavResult,
    MavSeverity, STATUSTEXT_DATA, VFR_HUD_DATA,
};
use tokio::net::UdpSocket;

use super::Mavlink;
use super::ardusub::mode;
use super::frames::{FrameReader, encode};

const SITE: &str = r#"
[deployment]
name = "mavlink"
[clock]
mode = "wall"
[world]
base = { x = 0.0, y = 0.0 }
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
vehicle = { kind = "vehicle" }
"#;

/// How the played vehicle answers commands.
#[derive(Clone, Copy)]
enum Answers {
    Never,
    /// Modes accepted, arming denied after a pre-arm warning.
    DenyArming,
}

/// What the played vehicle heard: pilot inputs and commands, with when.
#[derive(Default)]
struct Heard {
    manual: Vec<Instant>,
    commands: Vec<MavCmd>,
}

fn backend(port: u16, extra: &str) -> Box<dyn VehicleBackend> {
    let text = format!(
        "{SITE}\n[vehicle.mavlink]\nconnection = \"udpout:127.0.0.1:{port}\"\nack_timeout_s = 0.2\n{extra}"
    );
    let d = Deployment::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let init = BackendInit {
        owner: "vehicle",
        config: d.section("vehicle.mavlink"),
        site: &d.site,
        seed: 0,
        clock: Clock::wall(1.0),
    };
    Mavlink::factory(&init).unwrap_or_else(|e| panic!("{e}"))
}

/// A vehicle on `socket`: silent until `speak_after`, then heartbeat, attitude and depth
/// every 50 ms to whoever spoke to it.
async fn play(socket: UdpSocket, speak_after: Duration, answers: Answers, seen: Arc<Mutex<Heard>>) {
    let header = MavHeader {
        system_id: 1,
        component_id: 1,
        sequence: 0,
    };
    let started = Instant::now();
    let mut reader = FrameReader::new();
    let mut buf = [0u8; 2048];
    let mut peer = None;
    let mut tick = tokio::time::interval(Duration::from_millis(50));
    loop {
        let mut out = Vec::new();
        tokio::select! {
            got = socket.recv_from(&mut buf) => {
                let Ok((n, from)) = got else { return };
                peer = Some(from);
                reader.push(&buf[..n]);
                while let Some((_, msg)) = reader.next_frame() {
                    let mut seen = seen.lock().unwrap_or_else(|e| e.into_inner());
                    match msg {
                        MavMessage::MANUAL_CONTROL(_) => seen.manual.push(Instant::now()),
                        MavMessage::COMMAND_LONG(c) => {
                            seen.commands.push(c.command);
                            let result = match (answers, c.command) {
                                (Answers::Never, _) | (_, MavCmd::MAV_CMD_SET_MESSAGE_INTERVAL) => continue,
                                (Answers::DenyArming, MavCmd::MAV_CMD_COMPONENT_ARM_DISARM) => {
                                    out.push(MavMessage::STATUSTEXT(STATUSTEXT_DATA {
                                        severity: MavSeverity::MAV_SEVERITY_CRITICAL,
                                        text: "PreArm: Safety switch".into(),
                                        ..Default::default()
                                    }));
                                    MavResult::MAV_RESULT_DENIED
                                }
                                (Answers::DenyArming, _) => MavResult::MAV_RESULT_ACCEPTED,
                            };
                            out.push(MavMessage::COMMAND_ACK(COMMAND_ACK_DATA {
                                command: c.command,
                                result,
                                ..Default::default()
                            }));
                        }
                        _ => {}
                    }
                }
            }
            _ = tick.tick() => {
                if started.elapsed() >= speak_after {
                    // MANUAL, as ArduSub boots, and disarmed, whatever it is told.
                    out.push(MavMessage::HEARTBEAT(HEARTBEAT_DATA {
                        custom_mode: mode::MANUAL,
                        base_mode: MavModeFlag::from_bits_retain(81),
                        ..Default::default()
                    }));
                    out.push(MavMessage::ATTITUDE(ATTITUDE_DATA::default()));
                    out.push(MavMessage::VFR_HUD(VFR_HUD_DATA {
                        alt: -2.0,
                        ..Default::default()
                    }));
                }
            }
        }
        if let Some(to) = peer {
            for msg in out {
                let _ = socket.send_to(&encode(header, &msg), to).await;
            }
        }
    }
}

/// Updates until `done` says so of a status, or `within` passes; every update on the way
/// must succeed, quickly.
async fn until(
    b: &mut Box<dyn VehicleBackend>,
    within: Duration,
    done: impl Fn(&aquachat_runtime::msg::VehicleStatus) -> bool,
) -> aquachat_runtime::msg::VehicleStatus {
    let clock = Clock::wall(1.0);
    let started = Instant::now();
    loop {
        let asked = Instant::now();
        let t = b
            .update(clock.now_s())
            .await
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(asked.elapsed() < Duration::from_millis(50), "update waited");
        if done(&t.status) {
            return t.status;
        }
        assert!(
            started.elapsed() < within,
            "not within {within:?}: {:?}",
            t.status
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

/// Updates until the vehicle is heard (within 3 s): its first status.
async fn heard(b: &mut Box<dyn VehicleBackend>) -> aquachat_runtime::msg::VehicleStatus {
    let clock = Clock::wall(1.0);
    let started = Instant::now();
    loop {
        match b.update(clock.now_s()).await {
            Ok(t) => return t.status,
            Err(e) => assert!(
                started.elapsed() < Duration::from_secs(3)
                    && matches!(e, VehicleError::Connecting(_)),
                "{e}"
            ),
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

async fn start(
    speak_after: Duration,
    answers: Answers,
) -> (Box<dyn VehicleBackend>, Arc<Mutex<Heard>>) {
    let socket = UdpSocket::bind("127.0.0.1:0").await.expect("bind");
    let port = socket.local_addr().expect("address").port();
    let seen = Arc::new(Mutex::new(Heard::default()));
    tokio::spawn(play(socket, speak_after, answers, seen.clone()));
    let mut b = backend(port, "");
    b.connect().await.expect("connect");
    (b, seen)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn before_the_vehicle_speaks_it_is_connecting_and_nothing_is_made_up() {
    let (mut b, _) = start(Duration::from_millis(600), Answers::Never).await;
    let clock = Clock::wall(1.0);
    let e = b.update(clock.now_s()).await.expect_err("nothing heard");
    assert!(
        matches!(&e, VehicleError::Connecting(w) if w.contains("ArduSub") && w.contains("yet")),
        "{e}"
    );
    // Arming a vehicle that cannot answer is a link error, for the actor to try again.
    let e = b.arm(true).await.expect_err("not heard");
    assert!(e.is_link(), "{e}");
    let s = heard(&mut b).await;
    assert_eq!(
        (s.link, s.armed, s.mode),
        (LinkState::Ok, false, VehicleMode::Manual)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_order_never_answered_returns_at_once_and_is_told_after_its_tries() {
    let (mut b, seen) = start(Duration::ZERO, Answers::Never).await;
    heard(&mut b).await;
    let asked = Instant::now();
    b.arm(true).await.expect("handed over");
    b.set_mode(VehicleMode::DepthHold)
        .await
        .expect("handed over");
    assert!(
        asked.elapsed() < Duration::from_millis(50),
        "the order waited for the vehicle"
    );
    let s = until(&mut b, Duration::from_secs(3), |s| s.refused.is_some()).await;
    let said = s.refused.unwrap_or_default();
    assert!(
        said.contains("did not answer the order to change to STABILIZE")
            && said.contains("3 tries"),
        "{said}"
    );
    // The mode order after it, tried in turn; no arming without the mode.
    until(&mut b, Duration::from_secs(3), |s| {
        s.refused.as_deref().is_some_and(|r| r.contains("ALT_HOLD"))
    })
    .await;
    let seen = seen.lock().unwrap_or_else(|e| e.into_inner());
    let modes = seen
        .commands
        .iter()
        .filter(|c| **c == MavCmd::MAV_CMD_DO_SET_MODE)
        .count();
    assert_eq!(modes, 6, "three tries of each mode: {:?}", seen.commands);
    assert!(
        !seen
            .commands
            .contains(&MavCmd::MAV_CMD_COMPONENT_ARM_DISARM)
    );
    // The pilot input went on throughout, 20 a second.
    let from = seen.manual.partition_point(|t| *t < asked);
    let gap = seen.manual[from..]
        .windows(2)
        .map(|w| w[1] - w[0])
        .max()
        .unwrap_or(Duration::MAX);
    assert!(
        gap < Duration::from_millis(150),
        "pilot input stopped for {gap:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_refused_arm_is_told_with_the_autopilot_s_reason() {
    let (mut b, _) = start(Duration::ZERO, Answers::DenyArming).await;
    heard(&mut b).await;
    b.arm(true).await.expect("handed over");
    let s = until(&mut b, Duration::from_secs(2), |s| s.refused.is_some()).await;
    assert_eq!(
        s.refused.as_deref(),
        Some("ArduSub refused to arm: denied (PreArm: Safety switch)")
    );
    assert!(!s.armed);
}

#[test]
fn timeouts_too_long_for_a_timer_are_refused_by_name() {
    for key in ["ack_timeout_s", "link_timeout_s"] {
        let text = format!(
            "{SITE}\n[vehicle.mavlink]\nconnection = \"udpout:127.0.0.1:14550\"\n{key} = 1e300\n"
        );
        let d = Deployment::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"));
        let init = BackendInit {
            owner: "vehicle",
            config: d.section("vehicle.mavlink"),
            site: &d.site,
            seed: 0,
            clock: Clock::wall(1.0),
        };
        let e = Mavlink::factory(&init).err().expect("refused").to_string();
        assert!(e.contains(key) && e.contains("at most"), "{e}");
    }
}

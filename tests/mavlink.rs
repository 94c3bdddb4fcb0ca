//! The `mavlink` backend against peers nobody here wrote: a fake ArduSub built on pymavlink
//! (what the backend sends, what it makes of what it hears, a silent vehicle, a vehicle whose
//! autopilot takes over, garbage on the wire), pymavlink as a ground station flying
//! `sim-serve --as ardusub`, and the paper's helix flown through MAVLink into `sim-serve` in
//! a second process.

mod common;
mod split;

use std::io::{BufRead, BufReader};
use std::process::{Child, Stdio};
use std::time::Duration;

use aquachat_runtime::msg::{LinkState, NavState, SummaryStatus, VehicleMode};
use common::peers::{Flight, Killed, Peer, num, python};
use serde_json::Value;
use split::{HELIX, last_json};

/// The fake ArduSub, started; `at` is where it listens (its UDP port, or its serial device).
fn vehicle(args: &[&str]) -> Peer {
    Peer::start("ardusub_vehicle.py", args, "CI installs pymavlink")
}

/// The backend's connection to the fake ArduSub over UDP.
fn udp(peer: &Peer) -> String {
    format!("udpout:127.0.0.1:{}", peer.at)
}

/// `config/ardusub.toml` on `connection`, flying `command` in this process.
fn fly(connection: &str, command: &str, linger: Duration, limit: Duration) -> Flight {
    common::peers::fly(
        "config/ardusub.toml",
        &[
            ("vehicle.mavlink.connection", connection),
            ("console.command", command),
        ],
        linger,
        limit,
    )
}

#[test]
fn the_backend_speaks_as_a_second_ground_station_and_reads_only_its_vehicle() {
    let peer = vehicle(&[
        "--seconds",
        "9",
        "--garbage",
        "--depth",
        "2.0",
        "--yaw",
        "1.2",
    ]);
    let f = fly(
        &udp(&peer),
        "hold for 4 seconds",
        Duration::from_secs(1),
        Duration::from_secs(20),
    );
    let report = peer.report();
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Completed, "{summary:?}");
    assert!(f.failed_actors().is_empty(), "{:?}", f.failed_actors());

    // What it heard: its vehicle's depth, attitude and battery, never the other system's.
    let heard: Vec<&NavState> = f.navs.iter().map(|(_, n)| n).collect();
    assert!(heard.len() > 50, "{} navigation messages", heard.len());
    let fresh: Vec<&&NavState> = heard.iter().filter(|n| n.stamp_s > 0.0).collect();
    assert!(
        fresh
            .iter()
            .all(|n| (n.position.z - 2.0).abs() < 1e-3 && (n.attitude.yaw - 1.2).abs() < 1e-3),
        "a frame from system 2 was taken for the vehicle's"
    );
    assert!(
        fresh.iter().all(|n| !n.position_known),
        "no position was reported"
    );
    let last = &f.statuses.last().expect("a status").1;
    assert!(last.armed && last.link == LinkState::Ok, "{last:?}");
    assert_eq!(last.mode, VehicleMode::Stabilize);
    assert_eq!(last.autopilot_mode.as_deref(), Some("STABILIZE"));
    assert_eq!(last.battery.map(|b| b.percent), Some(87.0));

    // What it said.
    let beats = report["heartbeats"].as_array().expect("heartbeats");
    assert!(beats.len() >= 4, "{} heartbeats in 5 s", beats.len());
    for b in beats {
        assert_eq!(
            (b["sys"].as_u64(), b["comp"].as_u64()),
            (Some(255), Some(25)),
            "{b}"
        );
        assert_eq!(
            (b["type"].as_u64(), b["autopilot"].as_u64()),
            (Some(6), Some(8)),
            "a GCS: {b}"
        );
    }
    let commands = report["commands"].as_array().expect("commands");
    let find = |cmd: u64, p1: f64| {
        commands
            .iter()
            .position(|c| c["command"].as_u64() == Some(cmd) && c["p1"].as_f64() == Some(p1))
    };
    let mode = commands
        .iter()
        .position(|c| c["command"] == 176 && c["p2"] == 0.0)
        .expect("STABILIZE set");
    let arm = find(400, 1.0).expect("armed");
    assert!(mode < arm, "the mode is set before arming: {commands:?}");
    assert!(
        find(511, 30.0).is_some(),
        "ATTITUDE's rate asked for: {commands:?}"
    );
    assert!(
        find(400, 0.0).is_some_and(|d| d > arm),
        "disarmed at the end: {commands:?}"
    );

    let manual = report["manual"].as_array().expect("pilot input");
    for m in manual {
        assert_eq!(
            (
                m["sys"].as_u64(),
                m["target"].as_u64(),
                m["buttons"].as_u64()
            ),
            (Some(255), Some(1), Some(0)),
            "{m}"
        );
        for axis in ["x", "y", "r"] {
            assert!(num(m, axis).abs() <= 1000.0, "{m}");
        }
        assert!((0.0..=1000.0).contains(&num(m, "z")), "{m}");
    }
    assert!(
        manual
            .iter()
            .any(|m| num(m, "z") == 500.0 && num(m, "x") == 0.0),
        "neutral input while idle"
    );
    let times: Vec<f64> = manual.iter().map(|m| num(m, "t")).collect();
    let span = times.last().unwrap() - times[0];
    assert!(
        span > 4.0 && times.len() as f64 / span >= 10.0,
        "{} inputs over {span:.1} s",
        times.len()
    );
    let gap = times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    assert!(gap < 0.3, "pilot input stopped for {gap:.2} s");
}

#[test]
fn a_silent_vehicle_is_a_lost_link_within_two_seconds_and_is_flown_again_when_it_returns() {
    let peer = vehicle(&["--seconds", "11", "--silent-at", "3", "--silent-for", "4"]);
    let f = fly(
        &udp(&peer),
        "hold for 60 seconds",
        Duration::from_secs(5),
        Duration::from_secs(25),
    );
    let report = peer.report();
    let t0 = num(&report, "t0_unix");
    let silent = t0 + num(&report["events"], "silent");
    let back = t0 + num(&report["events"], "back");
    let lost_at = f
        .statuses
        .iter()
        .find(|(at, s)| *at > silent && s.link == LinkState::Lost)
        .map(|(at, _)| *at)
        .expect("the link was reported lost");
    let after = lost_at - silent;
    // The last frame came some 50 ms before the silence; the timeout is 1.5 s.
    assert!(
        after <= 2.0,
        "lost link reported {after:.2} s after the vehicle went silent"
    );
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Aborted);
    assert!(
        summary
            .reason
            .as_deref()
            .is_some_and(|r| r.contains("lost the link to the vehicle")),
        "{summary:?}"
    );
    // Motion stopped: every pilot input from the loss to the return is neutral.
    let lost_t = lost_at - t0 + 0.1;
    for m in report["manual"].as_array().expect("pilot input") {
        let t = num(m, "t");
        if t > lost_t && t < back - t0 {
            assert_eq!(
                (num(m, "x"), num(m, "y"), num(m, "z"), num(m, "r")),
                (0.0, 0.0, 500.0, 0.0),
                "{m}"
            );
        }
    }
    // Back without a restart: the status is linked again and navigation flows.
    assert!(
        f.statuses
            .iter()
            .any(|(at, s)| *at > back && s.link == LinkState::Ok),
        "link not back"
    );
    assert!(
        f.navs
            .iter()
            .any(|(at, n)| *at > back + 0.5 && n.stamp_s > back - 1.0),
        "no navigation after the return"
    );
    assert!(f.failed_actors().is_empty(), "{:?}", f.failed_actors());
}

#[test]
fn an_autopilot_that_surfaces_by_itself_is_reported_and_not_fought() {
    let peer = vehicle(&["--seconds", "9", "--surface-at", "3"]);
    let f = fly(
        &udp(&peer),
        "hold for 60 seconds",
        Duration::from_secs(2),
        Duration::from_secs(25),
    );
    let report = peer.report();
    let t0 = num(&report, "t0_unix");
    let surfaced = num(&report["events"], "surface");
    let failsafe = f
        .statuses
        .iter()
        .find_map(|(_, s)| s.failsafe.clone())
        .expect("the autopilot's failsafe in the status");
    assert!(
        failsafe.contains("SURFACE") && failsafe.contains("Leak Detected"),
        "{failsafe}"
    );
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Aborted);
    let reason = summary.reason.clone().unwrap_or_default();
    assert!(
        reason.contains("autopilot took over") && reason.contains("Leak Detected"),
        "{reason}"
    );
    // No mode set after the autopilot chose SURFACE, and no thrust once it was seen.
    let commands = report["commands"].as_array().expect("commands");
    assert!(
        !commands
            .iter()
            .any(|c| c["command"] == 176 && num(c, "t") > surfaced),
        "the backend fought the autopilot: {commands:?}"
    );
    let seen = f
        .statuses
        .iter()
        .find(|(_, s)| s.failsafe.is_some())
        .map(|(at, _)| at - t0)
        .unwrap_or(f64::MAX);
    for m in report["manual"].as_array().expect("pilot input") {
        if num(m, "t") > seen + 0.2 {
            assert_eq!(
                (num(m, "x"), num(m, "y"), num(m, "z"), num(m, "r")),
                (0.0, 0.0, 500.0, 0.0),
                "{m}"
            );
        }
    }
}

/// `aquachat sim-serve <dep> --as ardusub` on a free port: the process and its port.
fn sim_serve(dep: &str, factor: f64) -> (Child, u16) {
    let mut child = common::aquachat()
        .args([
            "sim-serve",
            dep,
            "--as",
            "ardusub",
            "--listen",
            "tcp:127.0.0.1:0",
        ])
        .env("AQUACHAT_CLOCK__FACTOR", factor.to_string())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("aquachat sim-serve starts");
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let line = lines.next().and_then(Result::ok).unwrap_or_default();
    let port = line
        .rsplit(':')
        .next()
        .and_then(|p| p.trim().parse().ok())
        .unwrap_or_else(|| panic!("sim-serve did not say where it listens: {line}"));
    (child, port)
}

#[test]
fn pymavlink_flies_the_simulator_as_it_would_fly_ardusub() {
    let (serve, port) = sim_serve("config/ardusub.toml", 1.0);
    let _serve = Killed(serve);
    let out = python(
        "ardusub_gcs.py",
        &["--connect", &format!("tcp:127.0.0.1:{port}")],
    )
    .output()
    .expect("python3 runs");
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the pymavlink ground station failed: {said}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let seen: Value = serde_json::from_str(said.trim()).unwrap_or_else(|e| panic!("{e}: {said}"));
    let hb = &seen["heartbeat"];
    assert_eq!(
        (hb["sys"].as_u64(), hb["comp"].as_u64()),
        (Some(1), Some(1))
    );
    assert_eq!(
        (hb["type"].as_u64(), hb["autopilot"].as_u64()),
        (Some(12), Some(3)),
        "a submarine on ArduPilot"
    );
    assert_eq!(hb["mode"].as_u64(), Some(19), "MANUAL at boot");
    assert_eq!(
        hb["status_before_pilot"].as_u64(),
        Some(5),
        "CRITICAL until a pilot is heard"
    );
    let armed = &seen["after_arming"];
    assert_eq!(
        (armed["armed"].as_bool(), armed["mode"].as_u64()),
        (Some(true), Some(2)),
        "{armed}"
    );
    let acks = seen["acks"].as_array().expect("acks");
    assert!(
        acks.iter().all(|a| a[1] == 0),
        "every command accepted: {acks:?}"
    );
    let d: Vec<f64> = seen["depths"]
        .as_array()
        .expect("depths")
        .iter()
        .map(|v| v.as_f64().unwrap_or(f64::NAN))
        .collect();
    assert!(d[1] - d[0] > 0.5, "full-down stick dives: {d:?}");
    assert!((d[2] - d[1]).abs() < 0.3, "depth hold at neutral: {d:?}");
    assert!(
        (d[3] - d[2]).abs() < 0.1,
        "input from system 254 is not the pilot's: {d:?}"
    );
    assert_eq!(
        seen["after_silence"]["armed"].as_bool(),
        Some(false),
        "the pilot-input failsafe disarms: {seen}"
    );
    assert!(
        seen["texts"]
            .as_array()
            .is_some_and(|t| t.iter().any(|s| s == "Lost manual control")),
        "{seen}"
    );
}

#[test]
fn the_paper_helix_flies_through_mavlink_into_the_simulator_in_another_process() {
    let factor = 10.0;
    let (serve, port) = sim_serve("config/ardusub.toml", factor);
    let _serve = Killed(serve);
    let out = common::aquachat()
        .args([
            "run",
            "config/ardusub.toml",
            "--command",
            HELIX,
            "--json",
            "--timeout",
            "120",
        ])
        .env("AQUACHAT_CLOCK__FACTOR", factor.to_string())
        .env(
            "AQUACHAT_VEHICLE__MAVLINK__CONNECTION",
            format!("tcpout:127.0.0.1:{port}"),
        )
        .env("AQUACHAT_VEHICLE__MAVLINK__POSITION", "local_position_ned")
        // A test of the wire, not of the camera: the probability model flies the helix once
        // (from images, at 3 m, it is flown again closer), on the wall clock.
        .env("AQUACHAT_PERCEPTION__DETECTOR", "model")
        .output()
        .expect("aquachat runs");
    let s = last_json(&String::from_utf8_lossy(&out.stdout));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{s:#}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(s["status"], "completed");
    assert_eq!(s["plan"]["actions"][0]["pattern"], "helix");
    let rms = s["tracking"]["rms_m"].as_f64().expect("rms");
    assert!(
        s["tracking"]["samples"].as_u64().unwrap_or(0) > 100,
        "{}",
        s["tracking"]
    );
    assert!(
        rms > 0.0 && rms <= 0.10,
        "tracking through the wire: {}",
        s["tracking"]
    );
    assert_eq!(s["safety"]["limit_crossed"], false, "{}", s["safety"]);
}

/// `aquachat sim-serve config/ardusub.toml --as ardusub` on `port`, once it listens.
fn sim_serve_on(port: u16) -> Killed {
    let mut child = common::aquachat()
        .args([
            "sim-serve",
            "config/ardusub.toml",
            "--as",
            "ardusub",
            "--listen",
        ])
        .arg(format!("tcp:127.0.0.1:{port}"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("aquachat sim-serve starts");
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let line = lines.next().and_then(Result::ok).unwrap_or_default();
    assert!(
        line.contains("as ArduSub"),
        "sim-serve did not start: {line}"
    );
    Killed(child)
}

#[test]
fn a_tcp_link_that_drops_is_reopened_when_the_vehicle_comes_back() {
    let port = split::free_port();
    let first = sim_serve_on(port);
    let flight = std::thread::spawn(move || {
        fly(
            &format!("tcpout:127.0.0.1:{port}"),
            "hold for 60 seconds",
            Duration::from_secs(4),
            Duration::from_secs(30),
        )
    });
    std::thread::sleep(Duration::from_secs(4));
    drop(first);
    let gone = common::peers::unix_now();
    std::thread::sleep(Duration::from_secs(3));
    let _second = sim_serve_on(port);
    let back = common::peers::unix_now();
    let f = flight.join().expect("the flight ran");
    let lost = f
        .statuses
        .iter()
        .find(|(at, s)| *at > gone && s.link == LinkState::Lost)
        .map(|(at, s)| (*at, s.link_error.clone()));
    let (lost_at, why) = lost.expect("the dropped link was reported");
    assert!(lost_at - gone <= 2.0, "told {:.2} s after", lost_at - gone);
    assert!(
        why.is_some_and(|w| w.contains("ArduSub")),
        "says who went quiet"
    );
    assert!(
        f.statuses
            .iter()
            .any(|(at, s)| *at > back && s.link == LinkState::Ok),
        "the link was not reopened"
    );
    assert!(
        f.navs
            .iter()
            .any(|(at, n)| *at > back + 1.0 && n.stamp_s > back),
        "no navigation from the new link"
    );
    assert!(f.failed_actors().is_empty(), "{:?}", f.failed_actors());
}

#[test]
fn a_flight_controller_on_a_serial_line_is_flown_as_one_on_udp() {
    let peer = vehicle(&["--seconds", "7", "--serial", "--depth", "1.5"]);
    let f = fly(
        &format!("serial:{}:115200", peer.at),
        "hold for 3 seconds",
        Duration::from_millis(500),
        Duration::from_secs(20),
    );
    let report = peer.report();
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Completed, "{summary:?}");
    assert!(
        f.navs
            .iter()
            .any(|(_, n)| n.stamp_s > 0.0 && (n.position.z - 1.5).abs() < 1e-3)
    );
    let manual = report["manual"].as_array().expect("pilot input");
    assert!(
        manual.len() > 40,
        "{} pilot inputs over the line",
        manual.len()
    );
    assert!(
        report["commands"]
            .as_array()
            .is_some_and(|c| c.iter().any(|c| c["command"] == 400))
    );
}

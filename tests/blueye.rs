//! The `blueye` backend against peers nobody here wrote: a fake drone built on Blueye's own
//! `blueye.protocol` package and pyzmq (what the backend sends, what it makes of what it
//! hears, a silent drone, a pilot's app taking control), and Blueye's official SDK flying
//! `sim-serve --as blueye`. Each test has a loopback address of its own: the drone's HTTP
//! port is 80, and its ZeroMQ ports are fixed.

mod common;

use std::io::{BufRead, BufReader};
use std::process::Stdio;
use std::time::Duration;

use aquachat_runtime::msg::{LinkState, SummaryStatus};
use common::peers::{Flight, Killed, Peer, num, python};
use serde_json::Value;

/// The fake drone on `address`, started and told what to do.
fn drone(address: &str, args: &[&str]) -> Peer {
    let mut all = vec!["--address", address];
    all.extend(args);
    Peer::start(
        "blueye_drone.py",
        &all,
        "CI installs blueye.protocol and pyzmq, and runs as root for port 80",
    )
}

fn fly(address: &str, command: &str, linger: Duration, limit: Duration) -> Flight {
    common::peers::fly(
        "config/blueye.toml",
        &[
            ("vehicle.blueye.address", address),
            ("console.command", command),
        ],
        linger,
        limit,
    )
}

fn named<'a>(list: &'a Value, name: &str) -> Vec<&'a Value> {
    list.as_array()
        .map(|l| l.iter().filter(|e| e["name"] == name).collect())
        .unwrap_or_default()
}

#[test]
fn the_backend_connects_as_blueyes_sdk_does_takes_control_and_its_input_arrives_as_sent() {
    let drone = drone(
        "127.0.0.3",
        &[
            "--seconds",
            "8",
            "--app-in-control",
            "--depth",
            "3.0",
            "--yaw",
            "-90",
        ],
    );
    let f = fly(
        "127.0.0.3",
        "take a picture, then hold for 4 seconds",
        Duration::from_secs(1),
        Duration::from_secs(20),
    );
    let report = drone.report();
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Completed, "{summary:?}");
    assert!(f.failed_actors().is_empty(), "{:?}", f.failed_actors());

    // It asked who the drone is, then spoke as the SDK does, and took control from the app.
    assert_eq!(report["http"][0]["path"], "/diagnostics/drone_info");
    let requests: Vec<&str> = report["requests"]
        .as_array()
        .expect("requests")
        .iter()
        .filter_map(|r| r["name"].as_str())
        .collect();
    assert_eq!(
        &requests[..4],
        [
            "PingReq",
            "ConnectClientReq",
            "DisconnectClientReq",
            "SyncTimeReq"
        ],
        "{requests:?}"
    );
    let connect = &named(&report["requests"], "ConnectClientReq")[0];
    assert_eq!(connect["type"], "AquaChat");
    let us = connect["client"].as_u64().expect("our id");
    let drops = named(&report["requests"], "DisconnectClientReq");
    assert_eq!(
        drops[0]["client"].as_u64(),
        Some(1),
        "the app's control taken"
    );
    assert_eq!(
        drops.last().and_then(|d| d["client"].as_u64()),
        Some(us),
        "released at the end"
    );
    assert!(
        named(&report["requests"], "SetPubFrequencyReq")
            .iter()
            .any(|r| r["message"] == "DepthTel")
    );

    // The picture, with the drone's own camera.
    assert_eq!(
        named(&report["controls"], "TakePictureCtrl").len(),
        1,
        "{}",
        report["controls"]
    );
    // The watchdog, every second, as us.
    let dogs = named(&report["controls"], "WatchdogCtrl");
    assert!(dogs.len() >= 4, "{} watchdogs", dogs.len());
    assert!(dogs.iter().all(|d| d["client"].as_u64() == Some(us)));
    let times: Vec<f64> = dogs.iter().map(|d| num(d, "t")).collect();
    assert!(times.windows(2).all(|w| w[1] - w[0] < 1.5), "{times:?}");

    // What it heard: the drone's depth and heading, in our units.
    let fresh: Vec<_> = f
        .navs
        .iter()
        .map(|(_, n)| n)
        .filter(|n| n.stamp_s > 0.0)
        .collect();
    assert!(fresh.len() > 50);
    // The fake drone's depth swings 0.2 m about 3 m.
    assert!(fresh.iter().all(|n| (n.position.z - 3.0).abs() < 0.21
        && (n.attitude.yaw + std::f64::consts::FRAC_PI_2).abs() < 1e-4
        && !n.position_known));
    let status = &f.statuses.last().expect("status").1;
    assert!(status.armed && status.link == LinkState::Ok, "{status:?}");
    assert_eq!(
        status.battery.map(|b| (b.percent * 10.0).round()),
        Some(820.0)
    );

    // Its motion input arrives as sent: the first a zero, then the controller's wrenches.
    let inputs = named(&report["controls"], "MotionInputCtrl");
    assert!(inputs.len() > 20, "{} inputs", inputs.len());
    assert_eq!(
        (num(inputs[0], "surge"), num(inputs[0], "heave")),
        (0.0, 0.0)
    );
    let sent: Vec<[f32; 4]> = f
        .commands
        .iter()
        .map(|(_, c)| {
            let w = c.wrench.clamped();
            [w.surge as f32, w.sway as f32, w.heave as f32, w.yaw as f32]
        })
        .collect();
    let arrived: Vec<[f32; 4]> = inputs
        .iter()
        .map(|i| ["surge", "sway", "heave", "yaw"].map(|k| num(i, k) as f32))
        .collect();
    let moving: Vec<&[f32; 4]> = arrived
        .iter()
        .filter(|a| a.iter().any(|v| *v != 0.0))
        .collect();
    assert!(!moving.is_empty(), "the controller moved it");
    for a in moving {
        assert!(sent.contains(a), "{a:?} arrived but was never commanded");
    }
}

#[test]
fn a_silent_drone_is_a_lost_link_and_is_flown_again_when_it_returns() {
    let drone = drone(
        "127.0.0.4",
        &["--seconds", "12", "--silent-at", "3", "--silent-for", "4"],
    );
    let f = fly(
        "127.0.0.4",
        "hold for 60 seconds",
        Duration::from_secs(5),
        Duration::from_secs(25),
    );
    let report = drone.report();
    let t0 = num(&report, "t0_unix");
    let silent = t0 + num(&report["events"], "silent");
    let back = t0 + num(&report["events"], "back");
    let lost_at = f
        .statuses
        .iter()
        .find(|(at, s)| *at > silent && s.link == LinkState::Lost)
        .map(|(at, _)| *at)
        .expect("lost");
    assert!(
        lost_at - silent <= 2.0,
        "lost link told {:.2} s after the drone went silent",
        lost_at - silent
    );
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Aborted);
    assert!(
        summary
            .reason
            .as_deref()
            .is_some_and(|r| r.contains("lost the link to the vehicle (blueye)")),
        "{summary:?}"
    );
    // Motion stops: nothing but zero input from the loss until the drone returns.
    for i in named(&report["controls"], "MotionInputCtrl") {
        let t = num(i, "t") + t0;
        if t > lost_at + 0.1 && t < back {
            assert_eq!(
                ["surge", "sway", "heave", "yaw"].map(|k| num(i, k)),
                [0.0; 4],
                "{i}"
            );
        }
    }
    // Back without a restart: connected again as a new client, and heard.
    let connects = named(&report["requests"], "ConnectClientReq");
    assert!(
        connects.len() >= 2 && num(connects[1], "t") + t0 > back - 0.1,
        "{connects:?}"
    );
    assert!(
        f.statuses
            .iter()
            .any(|(at, s)| *at > back && s.link == LinkState::Ok)
    );
    assert!(f.failed_actors().is_empty(), "{:?}", f.failed_actors());
}

#[test]
fn a_pilot_taking_control_is_a_lost_link_and_is_not_fought() {
    let drone = drone("127.0.0.5", &["--seconds", "8", "--takeover-at", "3"]);
    let f = fly(
        "127.0.0.5",
        "hold for 60 seconds",
        Duration::from_secs(2),
        Duration::from_secs(20),
    );
    let report = drone.report();
    let t0 = num(&report, "t0_unix");
    let taken = num(&report["events"], "takeover");
    let lost = f
        .statuses
        .iter()
        .find(|(_, s)| s.link == LinkState::Lost)
        .map(|(at, s)| (*at, s.clone()))
        .expect("lost");
    let why = lost.1.link_error.clone().unwrap_or_default();
    assert!(
        why.contains("Blueye App") && why.contains("took control"),
        "{why}"
    );
    let summary = f.summary.as_ref().expect("a summary");
    assert_eq!(summary.status, SummaryStatus::Aborted);
    assert!(
        summary
            .reason
            .as_deref()
            .is_some_and(|r| r.contains("Blueye App")),
        "{summary:?}"
    );
    // Not fought: nobody asked to drop the app, and no input after it took over.
    assert!(
        named(&report["requests"], "DisconnectClientReq")
            .iter()
            .all(|d| d["client"].as_u64() != Some(99)),
        "{}",
        report["requests"]
    );
    for i in named(&report["controls"], "MotionInputCtrl") {
        if num(i, "t") > taken + 1.2 {
            panic!(
                "input sent after the app took control: {i} (lost at {:.2})",
                lost.0 - t0
            );
        }
    }
}

/// `aquachat sim-serve <dep> --as blueye --address <address>`, ready.
fn sim_serve(address: &str) -> Killed {
    let mut child = common::aquachat()
        .args([
            "sim-serve",
            "config/blueye.toml",
            "--as",
            "blueye",
            "--address",
            address,
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("aquachat sim-serve starts");
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let line = lines.next().and_then(Result::ok).unwrap_or_default();
    if !line.contains("as a Blueye drone") {
        let mut err = String::new();
        if let Some(mut e) = child.stderr.take() {
            let _ = std::io::Read::read_to_string(&mut e, &mut err);
        }
        panic!("sim-serve did not start: {line}{err}");
    }
    Killed(child)
}

#[test]
fn blueyes_own_sdk_flies_the_simulator_as_it_would_fly_a_drone() {
    let _serve = sim_serve("127.0.0.6");
    let out = python("blueye_sdk_client.py", &["--address", "127.0.0.6"])
        .output()
        .expect("python3 runs");
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the SDK failed (CI installs blueye.sdk): {said}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let seen: Value = serde_json::from_str(said.trim()).unwrap_or_else(|e| panic!("{e}: {said}"));
    assert_eq!(
        (seen["connected"].as_bool(), seen["in_control"].as_bool()),
        (Some(true), Some(true)),
        "{seen}"
    );
    assert_eq!(seen["client_in_control"], seen["client_id"]);
    let depth = |k: &str| seen[k][0].as_f64().unwrap_or(f64::NAN);
    assert!(
        depth("after_heave") - depth("start") > 0.3,
        "positive heave dives: {seen}"
    );
    let turned = seen["turned_deg"].as_f64().unwrap_or(f64::NAN);
    assert!(turned > 10.0, "positive yaw turns clockwise: {seen}");
    assert!(
        seen["battery"]
            .as_f64()
            .is_some_and(|b| b > 0.5 && b <= 1.0),
        "{seen}"
    );
}

#[test]
fn a_drone_without_a_position_refuses_to_go_places_but_holds_and_surfaces() {
    let plan = |command: &str| {
        let out = common::aquachat()
            .args(["plan", "config/blueye.toml", command, "--json"])
            .output()
            .expect("aquachat runs");
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).to_string(),
        )
    };
    let (code, out) = plan("inspect the east face");
    assert_eq!(code, Some(3), "{out}");
    let refusal: Value = serde_json::from_str(out.trim()).expect("json");
    let why = refusal["rejected"].as_str().unwrap_or_default();
    assert!(
        why.contains("position estimate") && why.contains("DVL"),
        "{why}"
    );
    for command in [
        "hold for 10 seconds",
        "surface",
        "go down to 2 m",
        "take a picture",
    ] {
        let (code, out) = plan(command);
        assert_eq!(code, Some(0), "{command}: {out}");
    }
    // And they fly, against the simulated drone.
    let _serve = sim_serve("127.0.0.7");
    for (command, action) in [
        ("hold for 3 seconds", "hold"),
        ("go down to 2 m", "move_to"),
        ("surface", "surface"),
    ] {
        let f = fly(
            "127.0.0.7",
            command,
            Duration::from_millis(200),
            Duration::from_secs(60),
        );
        let summary = f
            .summary
            .as_ref()
            .unwrap_or_else(|| panic!("{command}: no summary"));
        assert_eq!(
            summary.status,
            SummaryStatus::Completed,
            "{command}: {summary:?}"
        );
        assert_eq!(
            summary.plan.as_ref().map(|p| p.actions[0].name()),
            Some(action)
        );
        if action == "move_to" {
            let deepest = summary.safety.max_depth_m;
            assert!((1.8..2.3).contains(&deepest), "went to {deepest:.2} m");
            let last = f.navs.last().map(|(_, n)| n.position.z).unwrap_or(0.0);
            assert!((last - 2.0).abs() < 0.2, "ended at {last:.2} m");
        }
    }
}

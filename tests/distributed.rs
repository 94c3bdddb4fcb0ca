//! A deployment split across a topside and a vehicle process, over real Zenoh on loopback:
//! the paper's helix mission flown split, the vehicle's failsafe when topside dies, a topside
//! restarted mid-mission, a topside cut off and back, refused credentials, and a Python
//! plugin.

mod common;
mod split;

use std::time::{Duration, Instant};

use common::console::Console;
use serde_json::{Value, json};
use split::{HELIX, Proc, Scratch, deployment, free_port, last_json, observer, watch};

/// Zenoh runs on a multi-thread runtime; the tests themselves block between checks.
fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("tokio runtime")
}

fn f(v: &Value, path: &str) -> f64 {
    v.pointer(path)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("no number at {path} in {v}"))
}

#[test]
fn split_helix_mission_matches_the_single_process_run() {
    let dir = Scratch::new("split-helix");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed.toml", port);
    let factor = 20.0;

    let vehicle = Proc::run(&dep, Some("vehicle"), factor, &["--json"], &[]);
    let topside = Proc::run(
        &dep,
        Some("topside"),
        factor,
        &["--command", HELIX, "--json"],
        &[],
    );
    let (code, out) = topside.finish(Duration::from_secs(120));
    let split = last_json(&out);
    assert_eq!(code, 0, "topside: {split}");
    vehicle.terminate();
    let (code, out) = vehicle.finish(Duration::from_secs(20));
    assert_eq!(code, 0, "a vehicle host stopped by SIGTERM exits cleanly");
    let vehicle_json = last_json(&out);
    assert_eq!(vehicle_json["status"], "stopped");

    let (code, out) = Proc::run(&dep, None, factor, &["--command", HELIX, "--json"], &[])
        .finish(Duration::from_secs(120));
    let single = last_json(&out);
    assert_eq!(code, 0, "single process: {single}");

    assert_eq!(split["status"], "completed");
    assert_eq!(split["plan"]["actions"], single["plan"]["actions"]);
    let states = |v: &Value| -> Vec<Value> {
        v["actions"]
            .as_array()
            .map(|a| a.iter().map(|x| x["state"].clone()).collect())
            .unwrap_or_default()
    };
    assert_eq!(states(&split), states(&single));
    // The split figure within `tolerance` of the single-process one.
    let near = |path: &str, tolerance: f64| {
        let (s, one) = (f(&split, path), f(&single, path));
        assert!(
            (s - one).abs() <= tolerance,
            "{path}: split {s}, single {one}"
        );
        s
    };
    near("/sim_time_s", 0.05 * f(&single, "/sim_time_s"));
    let rms = near("/tracking/rms_m", 0.03);
    assert!(
        rms <= 0.10 && f(&single, "/tracking/rms_m") <= 0.10,
        "tracking RMS split {rms} m, single {} m",
        f(&single, "/tracking/rms_m")
    );
    near("/safety/closest_net_m", 0.1);
    near("/safety/max_depth_m", 0.2);

    // Both hosts measured the delay of what the other sent, stamped with the wall clock.
    assert!(
        f(&split, "/link/one_way_delay_ms/vehicle/samples") > 100.0,
        "{split}"
    );
    assert!(f(&split, "/link/one_way_delay_ms/vehicle/p50_ms") >= 0.0);
    assert!(
        f(&vehicle_json, "/link/one_way_delay_ms/topside/samples") > 0.0,
        "{vehicle_json}"
    );
    assert!(
        single.get("link").is_none_or(Value::is_null),
        "one process, no link"
    );
}

/// The vehicle's state as a Zenoh client sees it: where it was, and when.
fn positions(seen: &split::Seen) -> Vec<(Instant, [f64; 3])> {
    seen.all()
        .into_iter()
        .filter_map(|(t, v)| {
            let p = &v["position"];
            Some((t, [p["x"].as_f64()?, p["y"].as_f64()?, p["z"].as_f64()?]))
        })
        .collect()
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn vehicle_holds_then_surfaces_when_topside_falls_silent_and_a_restarted_topside_takes_over() {
    let dir = Scratch::new("split-failsafe");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed.toml", port);
    // 10 times real time: the 30 s grace before surfacing takes 3 s; Zenoh's 1 s lease is real.
    let factor = 10.0;
    let lease_s = 1.0;
    let grace_s = 30.0 / factor;
    let rt = runtime();
    let _vehicle = Proc::run(&dep, Some("vehicle"), factor, &[], &[]);
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let session = rt.block_on(observer(&endpoint, json!({})));
    let (nav, _n) = rt.block_on(watch(&session, "aquachat/distributed/rov1/nav/state"));
    let (status, _s) = rt.block_on(watch(&session, "aquachat/distributed/rov1/mission/status"));

    let mut topside = Proc::run(&dep, Some("topside"), factor, &["--command", HELIX], &[]);
    let deep = nav.wait_for(Duration::from_secs(60), |v| {
        v["position"]["z"].as_f64().unwrap_or(0.0) > 1.5
    });
    assert!(
        deep.is_some(),
        "the helix never went below 1.5 m; topside:\n{}",
        topside.log_tail()
    );
    // A frozen topside, as a cut tether looks from the vehicle: no goodbye, no closed socket,
    // only silence, so the vehicle must notice by the link lease alone. (A killed process's
    // socket is closed by its kernel, and the vehicle hears of that at once.)
    let pid = topside.child.id().to_string();
    let stopped = std::process::Command::new("kill")
        .args(["-STOP", &pid])
        .status();
    assert!(stopped.is_ok_and(|s| s.success()), "SIGSTOP topside");
    let killed = Instant::now();
    let surfaced = nav.wait_since(killed, Duration::from_secs(30), |v| {
        v["position"]["z"].as_f64().unwrap_or(9.0) < 0.3
    });
    let _ = topside.child.kill();
    let _ = topside.child.wait();
    std::thread::sleep(Duration::from_millis(300));
    let track = positions(&nav);

    // Moving along the helix before the kill ...
    let before: Vec<_> = track
        .iter()
        .filter(|(t, _)| *t <= killed && killed.duration_since(*t) < Duration::from_secs(1))
        .collect();
    let moved = before
        .first()
        .zip(before.last())
        .map_or(0.0, |(a, b)| dist(a.1, b.1));
    assert!(
        moved > 0.5,
        "the vehicle was not flying the helix before the kill ({moved} m in 1 s)"
    );
    // ... holding station within lease + 0.5 s after it: from the first sample after which
    // it stays within 0.25 m for 1 s (10 s of vehicle time) ...
    let after: Vec<_> = track.iter().filter(|(t, _)| *t > killed).cloned().collect();
    let hold = after.iter().position(|(t, p)| {
        let window: Vec<_> = after
            .iter()
            .filter(|(u, _)| *u >= *t && u.duration_since(*t) <= Duration::from_secs(1))
            .collect();
        window
            .last()
            .is_some_and(|(u, _)| u.duration_since(*t) >= Duration::from_millis(900))
            && window.iter().all(|(_, q)| dist(*p, *q) <= 0.25)
    });
    let Some(hold) = hold else {
        panic!("the vehicle never held station after topside died")
    };
    let (held_at, held_pos) = after[hold];
    let reaction = held_at.duration_since(killed).as_secs_f64();
    assert!(
        reaction <= lease_s + 0.5,
        "held {reaction:.2} s after the kill (lease {lease_s} s)"
    );
    assert!(
        held_pos[2] > 1.0,
        "held at depth, not at the surface: {held_pos:?}"
    );
    // ... and surfacing after the grace time, not before.
    let rising = after[hold..]
        .iter()
        .find(|(_, p)| p[2] < held_pos[2] - 0.3)
        .map(|(t, _)| *t);
    let Some(rising) = rising else {
        panic!("the vehicle never surfaced")
    };
    let waited = rising.duration_since(held_at).as_secs_f64();
    eprintln!(
        "failsafe: held station {reaction:.2} s after topside froze (lease {lease_s} s), surfacing {waited:.2} s later (grace {grace_s} s)"
    );
    assert!(
        waited >= 0.8 * grace_s,
        "surfaced after {waited:.2} s of hold; grace {grace_s} s"
    );
    assert!(surfaced.is_some(), "the vehicle did not reach the surface");
    let aborted = status.all().into_iter().any(|(t, v)| {
        t > killed
            && v["state"] == "aborted"
            && v["reason"].as_str().is_some_and(|r| r.contains("link"))
    });
    assert!(
        aborted,
        "the vehicle's mission status never said the link was lost"
    );

    // A new topside learns the vehicle's state on joining, and resumes the stopped mission:
    // the helix flies again from the start of the inspection and completes.
    let resumed = Proc::run(&dep, Some("topside"), factor, &["--resume", "--json"], &[]);
    let (code, out) = resumed.finish(Duration::from_secs(120));
    let summary = last_json(&out);
    assert_eq!(code, 0, "{summary}");
    assert_eq!(
        summary["joined"]["mission"]["state"], "aborted",
        "{summary}"
    );
    assert!(
        f(&summary, "/joined/nav/position/z") < 0.5,
        "joined at the surface: {summary}"
    );
    assert_eq!(summary["status"], "completed", "{summary}");
    // Plan 2, or a replan of it (a defect the camera took for one on the way: a close-up).
    let plan = &summary["plan"];
    assert!(
        plan["id"] == 2 || plan["continues"]["plan_id"] == 2,
        "the rest of plan 1, as plan 2: {summary}"
    );
    assert_eq!(summary["plan"]["actions"][0]["action"], "inspect");
    assert!(f(&summary, "/tracking/rms_m") <= 0.1, "{summary}");

    // And another gives it a new command, with plan ids after the vehicle's last.
    let back = Proc::run(
        &dep,
        Some("topside"),
        factor,
        &["--command", "go back to the base", "--json"],
        &[],
    );
    let (code, out) = back.finish(Duration::from_secs(120));
    let summary = last_json(&out);
    assert_eq!(code, 0, "{summary}");
    assert_eq!(
        summary["joined"]["mission"]["state"], "completed",
        "{summary}"
    );
    assert_eq!(summary["status"], "completed");
    assert_eq!(
        summary["plan"]["id"], 3,
        "plan ids go on from the vehicle's last plan"
    );
    let last = positions(&nav).last().map(|(_, p)| *p).expect("positions");
    assert!(
        dist(last, [-10.0, -7.0, 0.0]) < 0.3,
        "back at the base: {last:?}"
    );
}

#[test]
fn a_topside_cut_off_mid_mission_learns_how_it_ended_when_the_link_returns() {
    let dir = Scratch::new("split-away");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed.toml", port);
    let rt = runtime();
    let _vehicle = Proc::run(&dep, Some("vehicle"), 1.0, &[], &[]);
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let session = rt.block_on(observer(&endpoint, json!({})));
    let (status, _s) = rt.block_on(watch(&session, "aquachat/distributed/rov1/mission/status"));
    let topside = Proc::run(
        &dep,
        Some("topside"),
        1.0,
        &["--command", "hold position for 5 seconds", "--json"],
        &[],
    );
    let running = status.wait_for(Duration::from_secs(60), |v| v["state"] == "running");
    assert!(running.is_some(), "never ran:\n{}", topside.log_tail());

    // Frozen past its 1 s lease, topside is lost to the vehicle, whose failsafe stops the
    // mission and says so on mission/status while nobody on topside can hear it.
    let pid = topside.child.id().to_string();
    let signal = |sig: &str| {
        let sent = std::process::Command::new("kill")
            .args([sig, &pid])
            .status();
        assert!(sent.is_ok_and(|s| s.success()), "kill {sig} topside");
    };
    signal("-STOP");
    let frozen = Instant::now();
    let aborted = status.wait_since(frozen, Duration::from_secs(10), |v| v["state"] == "aborted");
    signal("-CONT");
    assert!(aborted.is_some(), "the failsafe did not stop the mission");

    // Back, topside asks again for the vehicle's last states and ends the run as it ended,
    // instead of waiting for a status that was sent in the gap.
    let (code, out) = topside.finish(Duration::from_secs(30));
    let summary = last_json(&out);
    assert_eq!(summary["status"], "aborted", "{summary}");
    assert!(
        summary["plan"]["id"].is_u64(),
        "the vehicle's own summary, not a run cut short: {summary}"
    );
    assert!(
        summary["reason"]
            .as_str()
            .is_some_and(|r| r.contains("link")),
        "{summary}"
    );
    assert_ne!(code, 0, "{summary}");
}

#[test]
fn wrong_credentials_are_refused_and_only_topside_may_command() {
    let dir = Scratch::new("split-tls");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed-tls.toml", port);
    let certs = dir.0.join("tls/certs");
    let make = std::process::Command::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/tls/make-certs.sh"
    ))
    .arg(&certs)
    .status()
    .expect("make-certs.sh runs (needs openssl)");
    assert!(make.success());
    let other = dir.0.join("other");
    let make = std::process::Command::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/tls/make-certs.sh"
    ))
    .arg(&other)
    .status()
    .expect("make-certs.sh");
    assert!(make.success());
    let read = |p: &std::path::Path| std::fs::read_to_string(p).expect("password file");
    let password = read(&certs.join("topside.password"));
    // Real time: Zenoh 1.10's TLS link races reads against writes under heavy traffic
    // (eclipse-zenoh/zenoh#2557). The checks here need little traffic, so the vehicle
    // reports at 10 Hz rather than 50. Even so a loaded machine has seen the link drop
    // and come back within 20 ms; the failsafe's grace keeps such a blip from stopping the
    // last mission, which is about who may command, not about the link.
    let _vehicle = Proc::run(
        &dep,
        Some("vehicle"),
        1.0,
        &[],
        &[
            ("AQUACHAT_VEHICLE__RATE_HZ", "10"),
            ("AQUACHAT_FAILSAFE__HOLD_AFTER_S", "5"),
        ],
    );
    let quick = [("AQUACHAT_HOSTS__TOPSIDE__CONNECT_TIMEOUT_S", "3")];

    let wrong = Proc::run(
        &dep,
        Some("topside"),
        1.0,
        &["--command", "hold position for 2 seconds"],
        &[quick[0], ("TOPSIDE_ZENOH_PASSWORD", "not-the-password")],
    );
    let log = wrong.log.clone();
    let (code, _) = wrong.finish(Duration::from_secs(30));
    let said = std::fs::read_to_string(log).unwrap_or_default();
    assert_eq!(code, 2, "a wrong password must be refused:\n{said}");
    assert!(said.contains("cannot open the Zenoh session"), "{said}");

    let foreign_cert = other.join("topside.pem").display().to_string();
    let foreign_key = other.join("topside.key").display().to_string();
    let stranger = Proc::run(
        &dep,
        Some("topside"),
        1.0,
        &["--command", "hold position for 2 seconds"],
        &[
            quick[0],
            ("TOPSIDE_ZENOH_PASSWORD", &password),
            ("AQUACHAT_HOSTS__TOPSIDE__TLS__CERTIFICATE", &foreign_cert),
            ("AQUACHAT_HOSTS__TOPSIDE__TLS__PRIVATE_KEY", &foreign_key),
        ],
    );
    let (code, _) = stranger.finish(Duration::from_secs(30));
    assert_eq!(code, 2, "a certificate from another CA must be refused");

    // An admitted user who is not a commander may watch, but no plan of theirs is heard.
    let rt = runtime();
    let path = |name: &str| certs.join(name).display().to_string();
    let tls = json!({
        "transport": {
            "link": { "tls": {
                "root_ca_certificate": path("ca.pem"),
                "connect_certificate": path("topside.pem"),
                "connect_private_key": path("topside.key"),
                "enable_mtls": true,
            }},
            "auth": { "usrpwd": { "user": "observer", "password": read(&certs.join("observer.password")) } },
        },
    });
    let endpoint = format!("tls/127.0.0.1:{port}");
    let session = rt.block_on(observer(&endpoint, tls));
    let (nav, _n) = rt.block_on(watch(&session, "aquachat/distributed/rov1/nav/state"));
    let (status, _s) = rt.block_on(watch(&session, "aquachat/distributed/rov1/mission/status"));
    assert!(
        nav.wait_for(Duration::from_secs(20), |_| true).is_some(),
        "an observer may read nav/state"
    );
    let plan = json!({"id": 77, "command": "observer's plan", "actions": [{"action": "surface"}]});
    rt.block_on(async {
        for key in ["mission/plan", "mission/command"] {
            let body = if key == "mission/plan" {
                plan.clone()
            } else {
                json!({"stamp_s": 0.0, "id": 77, "text": "surface"})
            };
            session
                .put(format!("aquachat/distributed/rov1/{key}"), body.to_string())
                .await
                .expect("put");
        }
    });
    std::thread::sleep(Duration::from_secs(2));
    assert!(
        status.all().iter().all(|(_, v)| v["plan_id"] != 77),
        "the vehicle ran a plan from a user who may not command"
    );

    // Topside, with its own certificate and password, may.
    let (code, out) = Proc::run(
        &dep,
        Some("topside"),
        1.0,
        &["--command", "hold position for 2 seconds", "--json"],
        &[("TOPSIDE_ZENOH_PASSWORD", &password)],
    )
    .finish(Duration::from_secs(60));
    let summary = last_json(&out);
    assert_eq!(code, 0, "{summary}");
    assert_eq!(summary["status"], "completed");
    assert!(
        status.all().iter().any(|(_, v)| v["state"] == "completed"),
        "the observer saw it fly"
    );
}

#[test]
fn a_python_zenoh_client_reads_nav_state_and_sends_a_command() {
    let dir = Scratch::new("split-python");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed.toml", port);
    let factor = 20.0;
    let _vehicle = Proc::run(&dep, Some("vehicle"), factor, &[], &[]);
    // Topside with no command of its own: the plugin gives it one.
    let topside = Proc::run(&dep, Some("topside"), factor, &["--json"], &[]);
    topside.wait_log("Zenoh bridge up", Duration::from_secs(30));
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/zenoh_plugin.py");
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let out = std::process::Command::new("python3")
        .args([
            script,
            "hold position for 5 seconds",
            "--connect",
            &endpoint,
        ])
        .output()
        .expect("python3 runs");
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the Python plugin failed (CI installs eclipse-zenoh): {said}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The vehicle waits near its base, 10 m south and 7 m west of the pen.
    let numbers: Vec<f64> = said
        .lines()
        .find(|l| l.starts_with("vehicle at"))
        .map(|l| {
            l.split_whitespace()
                .filter_map(|w| w.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    assert!(
        numbers.len() == 3 && (numbers[0] + 10.0).abs() < 0.5 && (numbers[1] + 7.0).abs() < 0.5,
        "it read the vehicle's position: {said}"
    );
    let (code, out) = topside.finish(Duration::from_secs(60));
    let summary = last_json(&out);
    assert_eq!(code, 0, "{summary}");
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["plan"]["command"], "hold position for 5 seconds");
    assert_eq!(summary["plan"]["actions"][0]["action"], "hold");
}

#[test]
fn the_operator_console_on_topside_plans_aborts_and_resumes_over_zenoh() {
    let dir = Scratch::new("split-chat");
    let port = free_port();
    let dep = deployment(&dir.0, "distributed.toml", port);
    let factor = 10.0;
    let _vehicle = Proc::run(&dep, Some("vehicle"), factor, &[], &[]);
    let dep_arg = dep.display().to_string();
    let factor_arg = factor.to_string();
    let mut chat = Console::start(
        &[&dep_arg, "--host", "topside"],
        &[("AQUACHAT_CLOCK__FACTOR", &factor_arg)],
    );
    chat.expect("AquaChat console");
    chat.say("status");
    chat.expect("vehicle at (-10.0, -7.0)");
    chat.say("hold position for 300 seconds");
    // The confirmation prompt ends no line: the plan's last line is the cue.
    chat.expect("<- 300 seconds");
    chat.say("y");
    chat.expect("1. hold Running");
    chat.say("abort");
    chat.expect("mission Aborted");
    chat.say("resume");
    chat.expect("resume sent");
    chat.expect("1. hold Running");
    chat.say("status");
    chat.expect("plan 2: Running");
    chat.quit();
}

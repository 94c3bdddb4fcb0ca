//! `run --record`: a mission's every topic in an MCAP file that a reader nobody here wrote
//! (the MCAP project's Python reader, `tests/peers/mcap_check.py`) opens, decodes and checks
//! against each channel's JSON schema; and a file whose run was killed outright still opens.

mod common;

use std::process::Stdio;
use std::time::{Duration, Instant};

use aquachat_record::Recording;
use common::peers::python;
use common::{aquachat, json_of};
use serde_json::Value;

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("aquachat-record-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// What the Python reader makes of a file.
fn python_reads(path: &std::path::Path, truncated: bool) -> Value {
    let mut args = vec![path.to_str().expect("a UTF-8 path")];
    if truncated {
        args.push("--truncated");
    }
    let out = python("mcap_check.py", &args)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "the Python mcap reader (pip install mcap jsonschema) refused the file: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

#[test]
fn a_recorded_mission_opens_in_the_python_reader_with_every_topic_and_schema() {
    let dir = temp_dir("mission");
    let file = dir.join("inspection.mcap");
    let summary = json_of(
        aquachat()
            .args(["run", "config/sim-defects.toml", "--json", "--record"])
            .arg(&file)
            .args(["--command", "inspect the east face for holes at 1.5 m"]),
    );
    let read = python_reads(&file, false);
    let channels = &read["channels"];
    for (topic, schema) in [
        ("mission/command", "OperatorCommand"),
        ("mission/plan", "Plan"),
        ("mission/status", "MissionStatus"),
        ("mission/summary", "MissionSummary"),
        ("nav/state", "NavState"),
        ("sim/truth", "NavState"),
        ("control/goal", "ControlGoal"),
        ("vehicle/command", "VehicleCommand"),
        ("camera/capture", "CaptureRequest"),
        ("camera/image", "CameraImage"),
        ("camera/image/compressed", "foxglove.CompressedImage"),
        ("nav/state/pose", "foxglove.PoseInFrame"),
        ("tf", "foxglove.FrameTransform"),
        ("scene", "foxglove.SceneUpdate"),
    ] {
        assert_eq!(
            channels[topic]["schema"], schema,
            "{topic} in the file: {channels}"
        );
        assert!(
            channels[topic]["messages"].as_u64() >= Some(1),
            "{topic}: {channels}"
        );
    }
    // Every camera frame the detectors judged is there twice: as the bus has it, and as
    // Foxglove's image panel shows it.
    assert_eq!(
        channels["camera/image"]["messages"],
        channels["camera/image/compressed"]["messages"]
    );
    // The vehicle's pose is there from start to end, at its own rate.
    let nav = &channels["nav/state"];
    let sim_time = summary["sim_time_s"].as_f64().expect("sim time");
    let last = nav["last_s"].as_f64().expect("a last time");
    assert!(
        (last - sim_time).abs() < 1.0,
        "nav/state ends at {last} s, the mission at {sim_time} s"
    );
    assert!(nav["messages"].as_f64().expect("count") > sim_time * 10.0);
    assert_eq!(read["metadata"]["aquachat"]["deployment"], "sim-defects");
    assert_eq!(read["metadata"]["aquachat"]["clock"], "sim");
    // The run says what it wrote, and this crate's reader agrees with the other one.
    assert_eq!(summary["recording"]["path"], file.to_str().expect("UTF-8"));
    let ours = Recording::read(&file).expect("our reader reads it");
    assert_eq!(ours.truncated, None);
    for (topic, n) in ours.counts() {
        assert_eq!(
            channels[topic]["messages"].as_u64(),
            Some(n as u64),
            "{topic}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_killed_outright_loses_only_its_last_moments() {
    let dir = temp_dir("killed");
    let file = dir.join("killed.mcap");
    // On the wall clock at 20x, so the run is still going when it is killed.
    let mut child = aquachat()
        .args(["run", "config/sim.toml", "--record"])
        .arg(&file)
        .args(["--command", "inspect the whole net at 2 m"])
        .env("AQUACHAT_CLOCK__MODE", "wall")
        .env("AQUACHAT_CLOCK__FACTOR", "20")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("aquachat starts");
    let started = Instant::now();
    while !file.exists() && started.elapsed() < Duration::from_secs(30) {
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_secs(6));
    let alive_s = started.elapsed().as_secs_f64();
    child.kill().expect("SIGKILL");
    let _ = child.wait();

    let read = python_reads(&file, true);
    let nav = &read["channels"]["nav/state"];
    let span_s = (nav["last_s"].as_f64().expect("nav/state recorded")
        - nav["first_s"].as_f64().expect("a first time"))
        / 20.0;
    // Flushed each second of real time: what is lost is about a second, not the run. (The
    // bound is loose for a loaded machine; without the flushes nothing at all would be read:
    // the run's few megabytes fit in one unfinished chunk.)
    assert!(
        span_s > alive_s - 4.0,
        "{span_s:.2} s of the run's {alive_s:.2} s are in the file"
    );
    let ours = Recording::read(&file).expect("our reader reads the killed file");
    assert!(ours.counts()["nav/state"] as u64 == nav["messages"].as_u64().expect("count"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_replay_sums_the_mission_up_as_the_run_did_and_draws_its_figures() {
    let dir = temp_dir("replay");
    let file = dir.join("inspection.mcap");
    let run = json_of(
        aquachat()
            .args(["run", "config/sim-defects.toml", "--json", "--record"])
            .arg(&file)
            .args(["--command", "inspect the east face for holes at 1.5 m"]),
    );
    let figures = dir.join("figures");
    let replay = json_of(
        aquachat()
            .arg("replay")
            .arg(&file)
            .arg("--report")
            .arg(&figures)
            .arg("--json"),
    );
    let again = &replay["summary"];
    // Made again by a monitor from the recorded messages, not copied from the file.
    assert!(
        run["detections"].as_array().is_some_and(|d| !d.is_empty()),
        "the run found the hole: {run}"
    );
    // The summary's own detections (`run --json` adds where they are in words and their
    // picture's file): the same defects, where and when the run found them.
    let found = |v: &Value| -> Vec<Value> {
        (v["detections"].as_array().into_iter().flatten())
            .map(|d| {
                serde_json::json!([
                    d["defect"],
                    d["pen"],
                    d["position"],
                    d["stamp_s"],
                    d["confidence"]
                ])
            })
            .collect()
    };
    assert_eq!(found(again), found(&run));
    assert!(
        again["detections"][0]["picture"]["data"].is_string(),
        "the picture is in the recording"
    );
    assert_eq!(again["captures"], run["captures"]);
    assert_eq!(again["status"], run["status"]);
    let states = |v: &Value| -> Vec<(Value, Value)> {
        v["actions"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|x| (x["action"].clone(), x["state"].clone()))
                    .collect()
            })
            .unwrap_or_default()
    };
    assert_eq!(states(again), states(&run));
    let close = |a: &Value, b: &Value| {
        (a.as_f64().unwrap_or(f64::NAN) - b.as_f64().unwrap_or(0.0)).abs() < 1e-6
    };
    assert!(close(&again["sim_time_s"], &run["sim_time_s"]));
    assert!(close(
        &again["tracking"]["rms_m"],
        &run["tracking"]["rms_m"]
    ));
    assert!(close(
        &again["safety"]["max_depth_m"],
        &run["safety"]["max_depth_m"]
    ));
    for figure in [
        "path_top.svg",
        "path_3d.svg",
        "summary.txt",
        "report.html",
        "report.md",
    ] {
        assert!(figures.join(figure).exists(), "{figure} drawn again");
    }
    let report: Value = serde_json::from_str(
        &std::fs::read_to_string(figures.join("report.json")).expect("the report again"),
    )
    .expect("JSON");
    assert_eq!(report["pens"][0]["condition"], "holes_found");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_replay_at_a_set_speed_keeps_the_recorded_pace() {
    let dir = temp_dir("pace");
    let file = dir.join("hold.mcap");
    let run = aquachat()
        .args(["run", "config/sim.toml", "--record"])
        .arg(&file)
        .args(["--command", "hold for 20 seconds"])
        .output()
        .expect("aquachat runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let replay = json_of(
        aquachat()
            .arg("replay")
            .arg(&file)
            .args(["--speed", "10", "--json"]),
    );
    let sim_s = replay["summary"]["sim_time_s"]
        .as_f64()
        .expect("the recorded summary");
    let wall_s = replay["wall_time_s"].as_f64().expect("wall time");
    // Paced, so never faster than the recording at 10x (slower only on a loaded machine).
    assert!(sim_s > 20.0, "{replay}");
    assert!(
        wall_s >= sim_s / 10.0 * 0.95,
        "{sim_s} s replayed in {wall_s} s"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_record_section_records_every_run_under_its_own_name() {
    let dir = temp_dir("section");
    let pattern = dir.join("{deployment}-{time}.mcap");
    let run = json_of(
        aquachat()
            .args([
                "run",
                "config/sim.toml",
                "--json",
                "--command",
                "hold for 5 seconds",
            ])
            .env("AQUACHAT_RECORD__PATH", &pattern)
            .env("AQUACHAT_RECORD__EXCLUDE", "[\"vehicle/command\"]"),
    );
    let path = run["recording"]["path"]
        .as_str()
        .expect("a recording")
        .to_string();
    let name = std::path::Path::new(&path)
        .file_name()
        .and_then(|n| n.to_str())
        .expect("a file name")
        .to_string();
    assert!(
        name.starts_with("sim-") && name.ends_with("Z.mcap"),
        "{name}"
    );
    let read = Recording::read(std::path::Path::new(&path)).expect("reads");
    assert!(read.counts().contains_key("nav/state"));
    assert!(!read.counts().contains_key("vehicle/command"), "excluded");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A process killed when the test is done with it, however it ends.
struct Killed(std::process::Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[test]
fn a_recording_replayed_on_the_vehicle_host_is_summed_up_on_topside_over_zenoh() {
    let dir = temp_dir("zenoh");
    std::fs::create_dir_all(&dir).expect("a folder");
    let file = dir.join("inspection.mcap");
    let run = json_of(
        aquachat()
            .args(["run", "config/sim-defects.toml", "--json", "--record"])
            .arg(&file)
            .args(["--command", "inspect the east face for holes at 1.5 m"]),
    );
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port();
    let report = dir.join("report");
    // The recording played on one host, at 20 times its pace; a monitor on the other makes
    // the summary and the report again from what crosses between them.
    let deployment = dir.join("replayed.toml");
    std::fs::write(
        &deployment,
        format!(
            r#"[deployment]
name = "replayed"
vehicle = "rov1"
[clock]
mode = "wall"
factor = 20.0
[hosts.vehicle]
listen = ["tcp/127.0.0.1:{port}"]
[hosts.topside]
connect = ["tcp/127.0.0.1:{port}"]
connect_timeout_s = 30.0
[world]
base = {{ x = -10.0, y = -7.0, z = 0.0, yaw_deg = 0.0 }}
[[world.pens]]
shape = "cylinder"
id = "cage-1"
center = {{ x = 0.0, y = 0.0 }}
diameter_m = 5.0
depth_m = 5.0
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
replay = {{ kind = "replay", host = "vehicle" }}
monitor = {{ kind = "monitor", host = "topside" }}
[replay]
file = {file:?}
exclude = ["mission/summary"]
[monitor]
report_dir = {report:?}
"#
        ),
    )
    .expect("the deployment");
    let host = |name: &str| {
        Killed(
            aquachat()
                .arg("run")
                .arg(&deployment)
                .args(["--host", name])
                .stdin(Stdio::null())
                .stdout(Stdio::null())
                .stderr(std::fs::File::create(dir.join(format!("{name}.log"))).expect("a log file"))
                .spawn()
                .expect("aquachat starts"),
        )
    };
    let _vehicle = host("vehicle");
    let _topside = host("topside");
    let give_up = Instant::now() + Duration::from_secs(90);
    let again: Value = loop {
        let written = std::fs::read_to_string(report.join("report.json"))
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok());
        if let Some(r) = written {
            break r;
        }
        assert!(
            Instant::now() < give_up,
            "no report on topside; the vehicle host said: {}",
            std::fs::read_to_string(dir.join("vehicle.log")).unwrap_or_default()
        );
        std::thread::sleep(Duration::from_millis(200));
    };
    // The same mission, the same hole where the run found it, the same share of the face.
    assert_eq!(again["status"], run["status"]);
    let hole = &again["findings"][0];
    assert_eq!(hole["kind"], "hole", "{again}");
    let depth = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    assert!(
        (depth(&hole["depth_m"]) - depth(&run["detections"][0]["depth_m"])).abs() < 1e-9,
        "{hole} against {}",
        run["detections"]
    );
    assert_eq!(again["coverage"]["requested"], run["coverage"]["requested"]);
    let _ = std::fs::remove_dir_all(&dir);
}

//! The whole system, end to end: `aquachat run config/sim.toml --command ... --json`.

mod common;

use serde_json::Value;

const HELIX: &str = "Inspect the entire net cage using a spiral method at a 3-meter distance";

fn run(command: &str) -> (Option<i32>, Value) {
    run_with(&["--command".as_ref(), command.as_ref()])
}

/// `aquachat run config/sim.toml --json --timeout 120 <extra>`: its exit code and its one
/// JSON object.
fn run_with(extra: &[&std::ffi::OsStr]) -> (Option<i32>, Value) {
    let out = common::aquachat()
        .args(["run", "config/sim.toml", "--json", "--timeout", "120"])
        .args(extra)
        .output()
        .expect("aquachat runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let json: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "stdout is not one JSON object ({e}):\n{stdout}\nstderr:\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (out.status.code(), json)
}

#[test]
fn the_paper_helix_mission_completes() {
    let (code, s) = run(HELIX);
    assert_eq!(code, Some(0), "{s:#}");
    assert_eq!(s["status"], "completed");
    let inspect = &s["plan"]["actions"][0];
    assert_eq!(inspect["action"], "inspect");
    assert_eq!(inspect["pattern"], "helix");
    assert_eq!(inspect["standoff_m"], 3.0);
    let actions = s["actions"].as_array().unwrap();
    assert_eq!(
        actions.len(),
        s["plan"]["actions"].as_array().unwrap().len()
    );
    for a in actions {
        assert_eq!(a["state"], "done", "{a}");
        let (t0, t1) = (
            a["started_s"].as_f64().unwrap(),
            a["finished_s"].as_f64().unwrap(),
        );
        assert!(t1 >= t0 && t0 >= 0.0, "{a}");
    }
    // From 3 m the 320 x 240 camera cannot make out the 60 mm mesh: the helix (a level turn
    // at the rim, the descent, a level turn at the bottom; 35 m a turn at 0.3 m/s) is flown
    // again 1.8 m off, and then the whole net has been seen.
    let note = actions[0]["note"].as_str().unwrap_or_default();
    assert!(
        note.contains("flown a second time 1.8 m off the net: from 3.0 m the camera could not make out the mesh"),
        "{note}"
    );
    assert!(
        s["coverage"]["requested"].as_f64() >= Some(0.98),
        "{}",
        s["coverage"]
    );
    let sim = s["sim_time_s"].as_f64().unwrap();
    assert!((300.0..1200.0).contains(&sim), "sim time {sim}");
    assert!(s["wall_time_s"].as_f64().unwrap() > 0.0);
    let rms = s["tracking"]["rms_m"].as_f64().unwrap();
    let max = s["tracking"]["max_m"].as_f64().unwrap();
    assert!(s["tracking"]["samples"].as_u64().unwrap() > 100);
    assert!(
        rms > 0.0 && rms < 0.1 && max < 0.3,
        "tracking {}",
        s["tracking"]
    );
}

#[test]
fn the_same_seed_gives_the_same_mission_bit_for_bit() {
    let strip = |mut v: Value| {
        v.as_object_mut().unwrap().remove("wall_time_s");
        if let Some(p) = v["plan"]["provenance"].as_object_mut() {
            p.remove("latency_ms");
        }
        v
    };
    let command = "Go to the lower part of the east side, take a picture, then come back home";
    let (_, a) = run(command);
    let (_, b) = run(command);
    assert_eq!(a["status"], "completed", "{a:#}");
    assert_eq!(strip(a), strip(b));
}

#[test]
fn an_out_of_scope_command_is_rejected_and_nothing_moves() {
    let (code, s) = run("Bake me a cake");
    assert_eq!(code, Some(3));
    assert_eq!(s["status"], "rejected");
    assert!(s["reason"].as_str().unwrap().contains("cake"), "{s}");
    assert_eq!(s["actions"].as_array().unwrap().len(), 0);
}

#[test]
fn plan_json_and_rejection_follow_the_contract() {
    let out = common::aquachat()
        .args(["plan", "config/sim.toml", HELIX, "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let plan: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(plan["actions"][0]["region"]["face"], "all");
    let out = common::aquachat()
        .args(["plan", "config/sim.toml", "Dive to 500 m", "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    let refused: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        refused["rejected"].as_str().unwrap().contains("500 m"),
        "{refused}"
    );
    assert!(refused.get("actions").is_none());
}

#[test]
fn human_output_has_a_line_per_action_and_a_summary() {
    let out = common::aquachat()
        .args([
            "run",
            "config/sim.toml",
            "--command",
            "Take a close look at the west side",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let progress = String::from_utf8_lossy(&out.stderr);
    assert!(progress.contains("1. inspect  started"), "{progress}");
    assert!(progress.contains("1. inspect  done"), "{progress}");
    let summary = String::from_utf8_lossy(&out.stdout);
    assert!(
        summary.starts_with("mission completed: 1 actions"),
        "{summary}"
    );
    assert!(
        summary.contains("\n  net seen: 100% of what was asked\n"),
        "{summary}"
    );
}

#[test]
fn report_writes_the_papers_figures() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report");
    let _ = std::fs::remove_dir_all(&dir);
    let out = common::aquachat()
        .args([
            "run",
            "config/sim.toml",
            "--command",
            "Inspect the west side",
            "--report",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "path_3d.svg",
        "path_top.svg",
        "position.svg",
        "attitude.svg",
        "errors.svg",
        "errors_normalised.svg",
    ] {
        let svg = std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{name}"
        );
        assert!(
            svg.contains("time (s)") || name.starts_with("path"),
            "{name} has no time axis"
        );
    }
    let summary = std::fs::read_to_string(dir.join("summary.txt")).unwrap();
    assert!(summary.contains("Inspect the west side"), "{summary}");
}

#[test]
fn a_spoken_depth_limit_holds_in_the_water() {
    let (code, s) =
        run("go to cage-1 and take a photo, then inspect the net, never deeper than 2 m");
    assert_eq!(code, Some(0), "{s:#}");
    assert_eq!(s["status"], "completed");
    assert_eq!(s["plan"]["limits"]["max_depth_m"], 2.0, "{:#}", s["plan"]);
    // The pen is approached at mid-net (2.5 m) unless a limit says otherwise.
    assert_eq!(s["plan"]["actions"][0]["target"]["region"]["band"], "top");
    let deepest = s["safety"]["max_depth_m"].as_f64().unwrap();
    assert!(deepest > 0.5 && deepest <= 2.0, "deepest {deepest} m");
    assert_eq!(s["safety"]["operator_limit_crossed"], false);
    assert_eq!(s["safety"]["limit_crossed"], false);
}

/// `aquachat run config/sim.toml --plan <file> --json`.
fn run_plan(plan: &Value) -> (Option<i32>, Value) {
    let path = std::env::temp_dir().join(format!(
        "aquachat-plan-{}-{}.json",
        std::process::id(),
        plan["id"]
    ));
    std::fs::write(&path, plan.to_string()).expect("plan file");
    let out = run_with(&["--plan".as_ref(), path.as_os_str()]);
    let _ = std::fs::remove_file(&path);
    out
}

#[test]
fn a_plan_given_by_hand_is_checked_before_anything_moves() {
    // The whole net (0-5 m) under a 2 m limit, and a point far below the site's 20 m.
    let inspect_all = serde_json::json!({"action": "inspect", "region": {}, "standoff_m": 2.0});
    for (id, plan, why) in [
        (
            11,
            serde_json::json!({"id": 11, "actions": [inspect_all], "limits": {"max_depth_m": 2.0}}),
            "the operator said to stay above 2 m",
        ),
        (
            12,
            serde_json::json!({"id": 12, "actions": [{"action": "move_to", "target": {"kind": "point", "x": 0.0, "y": 9.0, "z": 500.0}}]}),
            "maximum depth",
        ),
    ] {
        let (code, s) = run_plan(&plan);
        assert_eq!(code, Some(3), "plan {id}: {s:#}");
        assert_eq!(s["status"], "rejected", "{s:#}");
        let reason = s["reason"].as_str().unwrap_or_default();
        assert!(reason.contains(why), "plan {id}: {reason}");
        assert!(
            s["safety"]["max_depth_m"].as_f64().unwrap_or(9.0) < 0.5,
            "nothing moved"
        );
    }
    // The same plan within its limit flies.
    let top = serde_json::json!({"id": 13, "actions": [{"action": "inspect", "region": {"band": "top"}, "standoff_m": 2.0}], "limits": {"max_depth_m": 2.0}});
    let (code, s) = run_plan(&top);
    assert_eq!(code, Some(0), "{s:#}");
    assert_eq!(s["safety"]["operator_limit_crossed"], false);
}

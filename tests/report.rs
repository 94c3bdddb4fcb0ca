//! `run --report DIR`: the inspection report a fish farmer reads, beside the figures.

mod common;

use common::{aquachat, json_of};
use serde_json::Value;

#[test]
fn a_mission_leaves_a_report_with_the_answer_first_and_the_defects_in_a_farmers_words() {
    let dir = std::env::temp_dir().join(format!("aquachat-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let run = json_of(
        aquachat()
            .args(["run", "config/sim-defects.toml", "--json", "--report"])
            .arg(&dir)
            .args(["--command", "inspect the east face for holes at 3 m"]),
    );
    assert!(
        run["coverage"][0]["fraction"].as_f64() > Some(0.0),
        "{}",
        run["coverage"]
    );
    let report: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("report.json")).expect("report.json"),
    )
    .expect("JSON");
    // config/sim-defects.toml: a 40 cm hole at bearing 100 deg, 2.6 m deep.
    assert_eq!(report["pens"][0]["pen"], "cage-1");
    assert_eq!(report["pens"][0]["condition"], "holes_found");
    let hole = &report["findings"][0];
    assert_eq!(
        (hole["kind"].as_str(), hole["face"].as_str()),
        (Some("hole"), Some("east"))
    );
    assert_eq!(hole["band"], "middle");
    assert!(
        (hole["depth_m"].as_f64().unwrap_or(0.0) - 2.6).abs() < 0.3,
        "{hole}"
    );
    let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    assert!(md.contains("**cage-1**: HOLES FOUND"), "{md}");
    let html = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
    assert!(html.contains("HOLES FOUND") && html.contains("east face, middle band"));
    assert!(
        html.matches("<svg").count() >= 2,
        "the path figures inlined"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_long_run_shows_where_it_is_on_a_terminal_and_stays_quiet_otherwise() {
    // On the wall clock at 20x: a few seconds, so the live line is drawn several times.
    let args = [
        "run",
        "config/sim.toml",
        "--command",
        "inspect the east face at 2 m",
    ];
    let out = common::peers::python("on_a_terminal.py", &[])
        .arg(env!("CARGO_BIN_EXE_aquachat"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("AQUACHAT_CLOCK__MODE", "wall")
        .env("AQUACHAT_CLOCK__FACTOR", "20")
        .output()
        .expect("python3 runs");
    let seen: Value = serde_json::from_slice(&out.stdout).expect("the terminal's record");
    assert_eq!(seen["code"], 0, "{seen}");
    let text = seen["output"].as_str().expect("text");
    assert!(
        text.contains("\r\u{1b}[K["),
        "a line redrawn in place: {text:?}"
    );
    assert!(text.contains("action 1 of "), "{text:?}");
    assert!(text.contains("x]"), "the speed-up: {text:?}");
    assert!(text.contains("mission completed"), "{text:?}");

    let piped = aquachat()
        .args(args)
        .env("AQUACHAT_CLOCK__MODE", "wall")
        .env("AQUACHAT_CLOCK__FACTOR", "20")
        .output()
        .expect("aquachat runs");
    let err = String::from_utf8_lossy(&piped.stderr);
    assert!(
        !err.contains('\u{1b}') && !err.contains('\r'),
        "no live line in a log: {err:?}"
    );
    assert!(
        err.contains("1. inspect  started"),
        "the action lines still: {err}"
    );
}

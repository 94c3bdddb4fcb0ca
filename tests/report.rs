//! `run --report DIR`: the inspection report a fish farmer reads, beside the figures.

mod common;

use common::aquachat;
use serde_json::Value;

#[test]
fn a_mission_leaves_a_report_with_the_answer_first_and_the_defects_in_a_farmers_words() {
    let dir = std::env::temp_dir().join(format!("aquachat-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = aquachat()
        .args(["run", "config/sim-defects.toml", "--json", "--report"])
        .arg(&dir)
        .args(["--command", "inspect the east face for holes at 3 m"])
        .output()
        .expect("aquachat runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run: Value = serde_json::from_slice(&out.stdout).expect("the run's JSON");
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

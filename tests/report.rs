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
            .args(["--command", "inspect the east face for holes at 1.5 m"]),
    );
    // What was asked (the east face) was seen, about a quarter of the whole net, and of
    // that face every band.
    let coverage = &run["coverage"];
    assert!(coverage["requested"].as_f64() > Some(0.95), "{coverage}");
    let pen = &coverage["pens"][0];
    assert_eq!(pen["pen"], "cage-1");
    assert!(
        (0.2..0.6).contains(&pen["fraction"].as_f64().unwrap_or(0.0)),
        "{coverage}"
    );
    let east: Vec<f64> = (pen["regions"].as_array().expect("faces and bands").iter())
        .filter(|r| r["face"] == "east")
        .filter_map(|r| r["fraction"].as_f64())
        .collect();
    assert_eq!(east.len(), 3, "{coverage}");
    assert!(east.iter().all(|f| *f > 0.9), "{coverage}");
    // The hole, where a farmer would look for it, and its picture beside the report.
    let found = &run["detections"][0];
    assert_eq!(
        (
            found["defect"].as_str(),
            found["face"].as_str(),
            found["band"].as_str()
        ),
        (Some("hole"), Some("east"), Some("middle")),
        "{found}"
    );
    assert!(
        (found["bearing_deg"].as_f64().unwrap_or(0.0) - 100.0).abs() < 10.0,
        "{found}"
    );
    let picture = std::path::PathBuf::from(found["picture"].as_str().expect("a picture"));
    assert!(picture.starts_with(&dir), "{found}");
    let png = std::fs::read(&picture).expect("the picture is there");
    assert_eq!(&png[1..4], b"PNG");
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
    // The hole changed the plan (a close-up): when and why, in mission seconds.
    let replan = &run["replans"][0];
    assert!(
        replan["reason"]
            .as_str()
            .is_some_and(|r| r.contains("hole found") && r.contains("close-up")),
        "{}",
        run["replans"]
    );
    assert!(
        (replan["at_s"].as_f64().unwrap_or(-1.0) - found["found_at_s"].as_f64().unwrap_or(0.0))
            .abs()
            < 2.0,
        "replanned when the hole was found: {}",
        run["replans"]
    );
    let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    assert!(md.contains("The plan changed on the way"), "{md}");
    assert!(md.contains("**cage-1**: HOLES FOUND"), "{md}");
    let html = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
    assert!(html.contains("HOLES FOUND") && html.contains("east face, middle band"));
    assert!(
        html.matches("<svg").count() >= 3,
        "the path figures and the net's coverage inlined"
    );
    assert!(md.contains("(pictures/01-hole.png)"), "{md}");
    assert!(
        html.contains("data:image/png;base64,"),
        "the picture inlined"
    );
    in_a_browser(&dir.join("report.html"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The report as Chromium shows it on a desktop and on a narrow screen: the pictures load,
/// the figures are drawn, and nothing is wider than the window.
fn in_a_browser(report: &std::path::Path) {
    for width in ["1280", "600"] {
        let shot = report.with_file_name(format!("report-{width}.png"));
        let out = common::peers::python(
            "report_in_browser.py",
            &[
                report.to_str().expect("UTF-8"),
                width,
                shot.to_str().expect("UTF-8"),
            ],
        )
        .output()
        .expect("python3 runs");
        assert!(
            out.status.success(),
            "the browser: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let seen: Value = serde_json::from_slice(&out.stdout).expect("what the browser saw");
        assert_eq!(seen["title"], "Net inspection");
        let images = seen["images"].as_array().expect("images");
        assert!(!images.is_empty(), "{seen}");
        assert!(
            images
                .iter()
                .all(|i| i["loaded"] == true && i["shown_px"].as_f64() > Some(40.0)),
            "every picture loads and shows: {seen}"
        );
        let figures = seen["figures"].as_array().expect("figures");
        assert!(figures.len() >= 3, "{seen}");
        assert!(
            figures
                .iter()
                .all(|f| f["width_px"].as_f64() > Some(100.0)
                    && f["height_px"].as_f64() > Some(50.0)),
            "every figure drawn: {seen}"
        );
        assert_eq!(seen["too_wide"], Value::Array(vec![]), "{seen}");
        assert!(
            seen["page_width_px"].as_f64() <= seen["window_px"].as_f64(),
            "no sideways scroll: {seen}"
        );
        let png = std::fs::read(&shot).expect("a screenshot");
        assert_eq!(&png[1..4], b"PNG");
    }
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

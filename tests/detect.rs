//! `aquachat detect`: the pixel detectors on image files, as a user runs them on a camera's
//! pictures. The pictures here are rendered by the simulated camera and written as PNG.

mod common;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::NetDefect;
use aquachat_vision::fixtures::measuring_cage;
use aquachat_vision::{CameraPose, CameraSpec, Optics, Renderer, Scene};
use common::{aquachat, json_of};
use nalgebra::Vector3;
use serde_json::Value;

fn picture(dir: &Path, name: &str, defects: Vec<NetDefect>, visibility_m: f64) -> PathBuf {
    let world = measuring_cage(defects);
    let renderer = Renderer::new(
        Scene::of(&world),
        world.net,
        CameraSpec::default(),
        Optics::default(),
    );
    // 1.5 m off the net, north of the pen, looking south at it.
    let pose = CameraPose::level(Vector3::new(7.5, 0.0, 3.0), PI);
    let path = dir.join(name);
    renderer
        .render(&pose, visibility_m, 1)
        .save_png(&path)
        .expect("written");
    path
}

#[test]
fn detect_reads_pictures_and_says_what_is_in_each_one_per_line() {
    let dir = std::env::temp_dir().join(format!("aquachat-detect-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let hole = NetDefect {
        pen: "cage-1".into(),
        kind: DefectKind::Hole,
        bearing_deg: 0.0,
        depth_m: 3.0,
        size_m: 0.2,
    };
    let holed = picture(&dir, "hole.png", vec![hole.clone()], 8.0);
    let clean = picture(&dir, "clean.png", vec![], 8.0);
    // The same hole in water that shows 40 cm: the net is a grey veil, and that is said.
    let murky = picture(&dir, "murky.png", vec![hole], 0.4);
    let out = aquachat()
        .arg("detect")
        .arg(&holed)
        .arg(&clean)
        .arg(&murky)
        .arg("--json")
        .output()
        .expect("aquachat runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON object per line"))
        .collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0]["image"], holed.to_str().expect("UTF-8"));
    assert_eq!(lines[0]["judged"], true);
    let found = lines[0]["detections"].as_array().expect("a list");
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0]["kind"], "hole");
    // The hole is straight ahead: its box holds the centre of the picture.
    let b: Vec<f64> = found[0]["box"]
        .as_array()
        .expect("x, y, w, h")
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    assert!(
        b[0] <= 160.0 && b[0] + b[2] >= 160.0 && b[1] <= 120.0 && b[1] + b[3] >= 120.0,
        "{b:?}"
    );
    assert!(found[0]["confidence"].as_f64() > Some(0.5));
    assert_eq!(lines[1]["detections"], Value::Array(vec![]));
    assert_eq!(lines[1]["judged"], true, "a clean net, seen well");
    assert_eq!(lines[2]["detections"], Value::Array(vec![]));
    assert_eq!(lines[2]["judged"], false, "{}", lines[2]);

    // A file that is no picture is named, the others are still read, and the exit code says so.
    let bad = dir.join("notes.png");
    std::fs::write(&bad, "not a picture").expect("written");
    let out = aquachat()
        .arg("detect")
        .arg(&bad)
        .arg(&clean)
        .arg(&murky)
        .output()
        .expect("aquachat runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("notes.png"), "{err}");
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("clean.png: nothing found"), "{said}");
    assert!(said.contains("murky.png: not judged"), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_mission_with_the_image_detector_finds_the_hole_in_its_frames() {
    // config/sim-defects.toml has a 40 cm hole at bearing 100 deg, 2.6 m deep, on the 5 m
    // cage; the camera renders each frame and the pixel detectors read it.
    let run = json_of(
        aquachat()
            .args(["run", "config/sim-defects.toml", "--json"])
            .args(["--command", "inspect the east face for holes at 1.5 m"])
            .env("AQUACHAT_PERCEPTION__DETECTOR", "image"),
    );
    let holes: Vec<&Value> = run["detections"]
        .as_array()
        .expect("detections")
        .iter()
        .filter(|d| d["defect"] == "hole")
        .collect();
    assert_eq!(
        holes.len(),
        1,
        "one hole, found once: {}",
        run["detections"]
    );
    let p = &holes[0]["position"];
    let b = 100f64.to_radians();
    let (x, y) = (2.5 * b.cos(), 2.5 * b.sin());
    let off = ((p["x"].as_f64().unwrap_or(f64::NAN) - x).powi(2)
        + (p["y"].as_f64().unwrap_or(f64::NAN) - y).powi(2)
        + (p["z"].as_f64().unwrap_or(f64::NAN) - 2.6).powi(2))
    .sqrt();
    assert!(off < 0.3, "found {off:.2} m from where it is: {p}");
}

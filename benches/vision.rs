//! The pixel detectors on frames the simulated camera renders: recall and false findings of
//! holes by size, distance and visibility; fouling and vegetation found; a clean net's false
//! findings; render and detection time per frame. Run: `cargo bench --bench vision`. The last
//! line is one JSON object.

use std::f64::consts::PI;
use std::time::Instant;

use aquachat_runtime::plan::DefectKind;
use aquachat_runtime::site::{NetDefect, NetMaterial};
use aquachat_vision::fixtures::measuring_cage;
use aquachat_vision::locate::locate;
use aquachat_vision::{CameraPose, CameraSpec, DetectConfig, Optics, Renderer, Scene, detect};
use nalgebra::Vector3;
use serde_json::{Value, json};

/// Frames per case, each with the defect at another place in the frame and other noise.
const FRAMES: usize = 12;

/// Frame `i` of a case: the camera `standoff` m off, aimed a little beside the defect.
fn pose(i: usize, standoff: f64) -> CameraPose {
    let aim = 30.0 + ((i % 4) as f64 - 1.5) * 2.0;
    let depth = 3.0 + ((i / 4) as f64 - 1.0) * 0.25;
    let b = f64::to_radians(aim);
    let r = 6.0 + standoff;
    CameraPose::level(Vector3::new(r * b.cos(), r * b.sin(), depth), b + PI)
}

struct Tally {
    found: usize,
    false_findings: usize,
    frames: usize,
}

fn case(kind: Option<DefectKind>, size: f64, standoff: f64, visibility: f64) -> Tally {
    let defects = kind
        .map(|kind| {
            vec![NetDefect {
                pen: "cage-1".into(),
                kind,
                bearing_deg: 30.0,
                depth_m: 3.0,
                size_m: size,
            }]
        })
        .unwrap_or_default();
    let w = measuring_cage(defects);
    let renderer = Renderer::new(
        Scene::of(&w),
        w.net,
        CameraSpec::default(),
        Optics::default(),
    );
    let truth = Vector3::new(
        6.0 * 30f64.to_radians().cos(),
        6.0 * 30f64.to_radians().sin(),
        3.0,
    );
    let mut t = Tally {
        found: 0,
        false_findings: 0,
        frames: FRAMES,
    };
    for i in 0..FRAMES {
        let p = pose(i, standoff);
        let img = renderer.render(&p, visibility, i as u64 + 1);
        let mut hit = false;
        for d in detect(&img, &DetectConfig::default()) {
            let at = locate(&d, &p, renderer.intrinsics(), renderer.scene());
            let near = at.is_some_and(|a| (a.position - truth).norm() <= size.max(0.15));
            if Some(d.kind) == kind && near {
                hit = true;
            } else {
                t.false_findings += 1;
            }
        }
        t.found += usize::from(hit);
    }
    t
}

fn main() {
    let sizes = [0.05, 0.1, 0.2, 0.4];
    let standoffs = [1.0, 1.5, 2.0, 3.0];
    let visibilities = [1.5, 3.0, 8.0];
    let mut holes = Vec::new();
    for &standoff in &standoffs {
        for &visibility in &visibilities {
            let mut row = json!({"standoff_m": standoff, "visibility_m": visibility});
            let clean = case(None, 0.0, standoff, visibility);
            row["clean_false_per_frame"] = json!(clean.false_findings as f64 / clean.frames as f64);
            for &size in &sizes {
                let t = case(Some(DefectKind::Hole), size, standoff, visibility);
                row[format!("recall_{}cm", (size * 100.0).round())] =
                    json!(t.found as f64 / t.frames as f64);
                row[format!("false_per_frame_{}cm", (size * 100.0).round())] =
                    json!(t.false_findings as f64 / t.frames as f64);
            }
            eprintln!("{row}");
            holes.push(row);
        }
    }
    let mut fouling = Vec::new();
    for kind in [DefectKind::Biofouling, DefectKind::Vegetation] {
        for &standoff in &[1.0, 1.5, 2.0] {
            let t = case(Some(kind), 0.6, standoff, 8.0);
            fouling.push(json!({"kind": kind, "size_m": 0.6, "standoff_m": standoff, "visibility_m": 8.0,
                "recall": t.found as f64 / t.frames as f64, "false_per_frame": t.false_findings as f64 / t.frames as f64}));
        }
    }
    // Time per frame, on one thread: the best of 20.
    let w = measuring_cage(vec![]);
    let renderer = Renderer::new(
        Scene::of(&w),
        w.net,
        CameraSpec::default(),
        Optics::default(),
    );
    let p = pose(0, 1.5);
    let (mut render_ms, mut detect_ms) = (f64::MAX, f64::MAX);
    for i in 0..20 {
        let t = Instant::now();
        let img = renderer.render(&p, 8.0, i);
        render_ms = render_ms.min(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        let _ = detect(&img, &DetectConfig::default());
        detect_ms = detect_ms.min(t.elapsed().as_secs_f64() * 1e3);
    }
    let k = CameraSpec::default();
    eprintln!("fouling: {}", Value::Array(fouling.clone()));
    eprintln!(
        "{}x{} frame: render {render_ms:.2} ms, detect {detect_ms:.2} ms",
        k.width_px, k.height_px
    );
    println!(
        "{}",
        json!({
            "frame_px": [k.width_px, k.height_px],
            "mesh_m": NetMaterial::default().mesh_m,
            "frames_per_case": FRAMES,
            "holes": holes,
            "fouling": fouling,
            "render_ms": (render_ms * 100.0).round() / 100.0,
            "detect_ms": (detect_ms * 100.0).round() / 100.0,
        })
    );
}

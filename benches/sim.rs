//! Simulation figures of the 6-DoF BlueROV2 under the lockstep clock, one thread:
//! the paper's helix mission (real-time factor, cross-track error), the same in a 0.2 m/s
//! current, `move_to` from the paper's start (-10, -7, 10) to the pen, and a farm-scale pen
//! (50 m across, 20 m deep), and what recording every topic (`run --record`) costs that pen;
//! then a whole farm: 8 such pens, each flown to and inspected with the paper's helix, with
//! the camera rendering and the detectors reading its frames (`farm_site_wall_s`). Every run
//! with the deployment's perception (`detector = "image"`). Run: `cargo bench --bench sim`
//! (minutes: the farm is some 40 hours of mission). The last line is one JSON object.

use aquachat::builtin_registry;
use aquachat::mission::{RunOptions, run_mission};
use aquachat_runtime::Deployment;
use aquachat_runtime::msg::{MissionSummary, SummaryStatus};
use aquachat_runtime::plan::{Action, Detail, Pattern, Plan, Region, Target};
use serde_json::json;

const HELIX: &str = "Inspect the entire net cage using a spiral method at a 3-meter distance";

struct Run {
    summary: MissionSummary,
    wall_s: f64,
    recording: Option<aquachat_record::RecordStats>,
}

fn fly(deployment: &Deployment, command: &str) -> Run {
    fly_recording(deployment, command, None)
}

/// Flies `plan` (no planner).
fn fly_plan(deployment: &Deployment, plan: Plan) -> Run {
    let outcome = run_mission(
        deployment,
        &builtin_registry(),
        RunOptions {
            plan: Some(plan),
            ..RunOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("the farm: {e}"));
    let summary = outcome
        .summary
        .unwrap_or_else(|| panic!("the farm: no summary ({:?})", outcome.cut_short));
    Run {
        summary,
        wall_s: outcome.wall_time_s,
        recording: None,
    }
}

fn fly_recording(deployment: &Deployment, command: &str, record: Option<&std::path::Path>) -> Run {
    let outcome = run_mission(
        deployment,
        &builtin_registry(),
        RunOptions {
            command: Some(command.to_string()),
            record: record.map(std::path::Path::to_path_buf),
            ..RunOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{command}: {e}"));
    let summary = outcome
        .summary
        .unwrap_or_else(|| panic!("{command}: no summary ({:?})", outcome.cut_short));
    assert_eq!(
        summary.status,
        SummaryStatus::Completed,
        "{command}: {:?}",
        summary.reason
    );
    let recording = outcome
        .recording
        .map(|r| r.unwrap_or_else(|e| panic!("{command}: recording: {e}")));
    Run {
        summary,
        wall_s: outcome.wall_time_s,
        recording,
    }
}

fn fastest(runs: &[Run]) -> &Run {
    runs.iter()
        .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s))
        .expect("runs")
}

fn load(path: &str) -> Deployment {
    Deployment::load_with(path, false).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn with(d: Deployment, key: &str, value: serde_json::Value) -> Deployment {
    d.with_override(key, value)
        .unwrap_or_else(|e| panic!("{key}: {e}"))
}

fn main() {
    let still = load("config/sim.toml");
    let current = load("config/sim-current.toml");

    // Real-time factor: the best of three runs of the same (deterministic) mission.
    let helix: Vec<Run> = (0..3).map(|_| fly(&still, HELIX)).collect();
    let deterministic = helix.windows(2).all(|w| {
        w[0].summary.tracking == w[1].summary.tracking
            && w[0].summary.sim_time_s == w[1].summary.sim_time_s
    });
    let best = fastest(&helix);
    let rtf = best.summary.sim_time_s / best.wall_s;
    let helix_current = fly(&current, HELIX);

    let start = json!({ "x": -10.0, "y": -7.0, "z": 10.0 });
    let move_still = fly(
        &with(still.clone(), "vehicle.sim_bluerov2.initial", start.clone()),
        "go to cage-1",
    );
    let move_current = fly(
        &with(current.clone(), "vehicle.sim_bluerov2.initial", start),
        "go to cage-1",
    );

    let farm = with(
        with(
            with(
                still.clone(),
                "world.pens",
                json!([{ "shape": "cylinder", "id": "cage-1", "center": { "x": 0.0, "y": 0.0 },
                         "diameter_m": 50.0, "depth_m": 20.0 }]),
            ),
            "world.base",
            json!({ "x": -40.0, "y": -30.0 }),
        ),
        "limits",
        json!({ "max_depth_m": 30.0, "min_standoff_m": 0.5, "max_standoff_m": 10.0,
                "geofence": { "north_min": -100.0, "north_max": 100.0, "east_min": -100.0, "east_max": 100.0 } }),
    );
    let farm_run = fly(&farm, HELIX);
    // Recording it, every topic: the best of three recorded runs against the best of three
    // plain ones, interleaved (the helix's own run is too short to time a recording by).
    let file = std::env::temp_dir().join(format!("aquachat-bench-{}.mcap", std::process::id()));
    let mut plain = vec![farm_run];
    let mut recorded = Vec::new();
    for _ in 0..3 {
        recorded.push(fly_recording(&farm, HELIX, Some(&file)));
        plain.push(fly(&farm, HELIX));
    }
    let _ = std::fs::remove_file(&file);
    let farm_run = fastest(&plain);
    let recorded = fastest(&recorded);
    let record_overhead = recorded.wall_s / farm_run.wall_s - 1.0;
    let recording = recorded.recording.clone().expect("recorded");

    // The farm: two rows of four pens, 70 m between centres.
    let ids: Vec<String> = (1..=8).map(|k| format!("cage-{k}")).collect();
    let pens: Vec<serde_json::Value> = (ids.iter().enumerate())
        .map(|(k, id)| {
            let (row, col) = ((k / 4) as f64, (k % 4) as f64);
            json!({ "shape": "cylinder", "id": id, "center": { "x": row * 70.0, "y": col * 70.0 },
                    "diameter_m": 50.0, "depth_m": 20.0 })
        })
        .collect();
    let site = with(
        with(
            with(still.clone(), "world.pens", json!(pens)),
            "world.base",
            json!({ "x": -40.0, "y": -40.0 }),
        ),
        "limits",
        json!({ "max_depth_m": 30.0, "min_standoff_m": 0.5, "max_standoff_m": 10.0,
                "geofence": { "north_min": -100.0, "north_max": 200.0, "east_min": -100.0, "east_max": 300.0 } }),
    );
    let tour = Plan {
        id: 1,
        command: Some("inspect every pen of the farm with a helix at 3 m".into()),
        actions: ids
            .iter()
            .flat_map(|id| {
                [
                    Action::MoveTo {
                        target: Target::Cage { id: id.clone() },
                    },
                    Action::Inspect {
                        region: Region {
                            cage: Some(id.clone()),
                            ..Region::all()
                        },
                        pattern: Pattern::Helix,
                        standoff_m: 3.0,
                        detail: Detail::Normal,
                        capture_every_m: None,
                    },
                ]
            })
            .collect(),
        ..Plan::default()
    };
    let farm_site = fly_plan(&site, tour);
    let site_coverage: Vec<f64> = farm_site
        .summary
        .coverage
        .iter()
        .map(|c| c.fraction)
        .collect();
    eprintln!(
        "farm site, 8 pens 50 m x 20 m, rendering and detection on: {:.0} s simulated in {:.1} s ({:.0}x), {:?}, least coverage of a pen {:.3}",
        farm_site.summary.sim_time_s,
        farm_site.wall_s,
        farm_site.summary.sim_time_s / farm_site.wall_s,
        farm_site.summary.status,
        site_coverage.iter().copied().fold(f64::INFINITY, f64::min)
    );

    let t = |r: &Run| r.summary.tracking;
    eprintln!(
        "helix (still water): {:.1} s simulated in {:.3} s: {rtf:.0}x real time",
        best.summary.sim_time_s, best.wall_s
    );
    eprintln!(
        "  cross-track rms {:.3} m, max {:.3} m; to the moving reference rms {:.3} m",
        t(best).rms_m,
        t(best).max_m,
        t(best).reference_rms_m
    );
    eprintln!(
        "helix (0.2 m/s current): cross-track rms {:.3} m, max {:.3} m",
        t(&helix_current).rms_m,
        t(&helix_current).max_m
    );
    eprintln!(
        "move_to from (-10, -7, 10): final error {:?} m, overshoot {:?} m (still); {:?} m, {:?} m (current)",
        t(&move_still).move_to_error_m,
        t(&move_still).move_to_overshoot_m,
        t(&move_current).move_to_error_m,
        t(&move_current).move_to_overshoot_m
    );
    eprintln!(
        "farm pen 50 m x 20 m: {:.0} s simulated in {:.2} s ({:.0}x), cross-track rms {:.3} m",
        farm_run.summary.sim_time_s,
        farm_run.wall_s,
        farm_run.summary.sim_time_s / farm_run.wall_s,
        t(farm_run).rms_m
    );
    eprintln!(
        "recording the farm pen: {:.3} s instead of {:.3} s ({:+.1}%), {} messages, {:.1} MB",
        recorded.wall_s,
        farm_run.wall_s,
        record_overhead * 100.0,
        recording.messages,
        recording.bytes as f64 / 1e6
    );
    let round = |v: f64| (v * 10_000.0).round() / 10_000.0;
    println!(
        "{}",
        json!({
            "rtf": rtf.round(),
            "helix_sim_s": round(best.summary.sim_time_s),
            "helix_wall_s": round(best.wall_s),
            "helix_rms_m": round(t(best).rms_m),
            "helix_max_m": round(t(best).max_m),
            "helix_reference_rms_m": round(t(best).reference_rms_m),
            "helix_rms_m_current": round(t(&helix_current).rms_m),
            "helix_max_m_current": round(t(&helix_current).max_m),
            "move_to_error_m": round(t(&move_still).move_to_error_m.unwrap_or(f64::NAN)),
            "move_to_overshoot_m": round(t(&move_still).move_to_overshoot_m.unwrap_or(f64::NAN)),
            "move_to_error_m_current": round(t(&move_current).move_to_error_m.unwrap_or(f64::NAN)),
            "move_to_overshoot_m_current": round(t(&move_current).move_to_overshoot_m.unwrap_or(f64::NAN)),
            "farm_scale_sim_s": round(farm_run.summary.sim_time_s),
            "farm_scale_wall_s": round(farm_run.wall_s),
            "farm_scale_rms_m": round(t(farm_run).rms_m),
            "record_wall_s": round(recorded.wall_s),
            "record_overhead": round(record_overhead),
            "record_messages": recording.messages,
            "record_bytes": recording.bytes,
            "farm_site_sim_s": round(farm_site.summary.sim_time_s),
            "farm_site_wall_s": round(farm_site.wall_s),
            "farm_site_status": farm_site.summary.status,
            "farm_site_least_coverage": round(site_coverage.iter().copied().fold(f64::INFINITY, f64::min)),
            "farm_site_detections": farm_site.summary.detections.len(),
            "deterministic": deterministic,
            "vehicle": "sim_bluerov2 heavy",
            "runtime": "current_thread",
        })
    );
}

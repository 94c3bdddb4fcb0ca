//! `aquachat run <deployment> [--host H] [--command "<command>"] [--json]`.

use std::path::{Path, PathBuf};
use std::time::Duration;

use aquachat_actors::inspection::{CoverageFigures, Finding, InspectionReport};
use aquachat_runtime::msg::{ActionState, MissionStatus, MissionSummary, SummaryStatus};
use aquachat_runtime::site::Site;
use aquachat_runtime::{Deployment, Registry};
use serde_json::json;

use super::{EXIT_FAILED, EXIT_REJECTED, report_error};
use crate::mission::{
    MissionOutcome, Progress as RunProgress, ProgressCallback, RunOptions, StatusCallback,
    run_mission,
};
use std::io::{IsTerminal, Write as _};
use std::sync::{Arc, Mutex};

/// What `run` was asked for.
pub struct Options {
    pub command: Option<String>,
    pub json: bool,
    pub timeout: Option<f64>,
    pub report: Option<PathBuf>,
    pub record: Option<PathBuf>,
    pub plan: Option<PathBuf>,
    pub resume: bool,
    pub host: Option<String>,
}

pub fn run(registry: &Registry, path: &Path, options: Options) -> u8 {
    let Options {
        command,
        json: json_out,
        timeout,
        report,
        record,
        plan,
        resume,
        host,
    } = options;
    let plan = match plan.map(|p| read_plan(&p)).transpose() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return super::EXIT_CONFIG;
        }
    };
    let deployment = match Deployment::load(path) {
        Ok(d) => d,
        Err(e) => return report_error(&e),
    };
    // The action lines always (a log file has them too); the live line only on a terminal.
    let lines = Arc::new(Mutex::new(Progress {
        live: !json_out && std::io::stderr().is_terminal(),
        ..Progress::default()
    }));
    let on_status: Option<StatusCallback> = if json_out {
        None
    } else {
        let lines = lines.clone();
        Some(Box::new(move |s: &MissionStatus| {
            lines.lock().unwrap_or_else(|p| p.into_inner()).show(s)
        }))
    };
    let on_progress: Option<ProgressCallback> = if lines.lock().is_ok_and(|l| l.live) {
        let lines = lines.clone();
        Some(Box::new(move |p: RunProgress| {
            lines.lock().unwrap_or_else(|p| p.into_inner()).draw(p)
        }))
    } else {
        None
    };
    let opts = RunOptions {
        command,
        plan,
        report_dir: report.clone(),
        record,
        wall_timeout: timeout.filter(|t| *t > 0.0).map(Duration::from_secs_f64),
        on_status,
        on_progress,
        host,
        resume,
    };
    let outcome = run_mission(&deployment, registry, opts);
    lines.lock().unwrap_or_else(|p| p.into_inner()).clear_live();
    let outcome = match outcome {
        Ok(o) => o,
        Err(e) => return report_error(&e),
    };
    if !outcome.mission {
        // A host that serves the others ran until it was told to stop: that is success.
        if json_out {
            println!(
                "{}",
                json!({"status": "stopped", "wall_time_s": outcome.wall_time_s, "link": link_json(&outcome), "recording": recording_json(&outcome)})
            );
        } else {
            eprintln!("stopped after {:.1} s", outcome.wall_time_s);
            print_recording(&outcome);
        }
        return 0;
    }
    if json_out {
        println!(
            "{}",
            summary_json(&outcome, &deployment.site, report.as_deref())
        );
    } else {
        print_joined(&outcome);
        print_summary(&outcome, &deployment.site);
        if let Some(dir) = &report {
            println!("  {}", super::report_line(dir));
        }
        print_recording(&outcome);
    }
    match outcome.summary.as_ref().map(|s| s.status) {
        Some(SummaryStatus::Completed) => 0,
        Some(SummaryStatus::Rejected) => EXIT_REJECTED,
        _ => EXIT_FAILED,
    }
}

fn read_plan(path: &Path) -> Result<aquachat_runtime::plan::Plan, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let plan: aquachat_runtime::plan::Plan =
        serde_json::from_str(&text).map_err(|e| format!("{}: not a plan: {e}", path.display()))?;
    Ok(plan)
}

/// What a split deployment's host saw of the link: `{"one_way_delay_ms": {host: figures}}`.
fn link_json(outcome: &MissionOutcome) -> serde_json::Value {
    if outcome.delays.is_empty() {
        return serde_json::Value::Null;
    }
    json!({ "one_way_delay_ms": outcome.delays })
}

/// An enum's name as the JSON output spells it (`completed`, `aborted` ...).
fn wire_name(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

fn print_joined(outcome: &MissionOutcome) {
    let Some(j) = &outcome.joined else {
        return;
    };
    if let Some(m) = &j.mission {
        let state = wire_name(&m.state);
        eprintln!(
            "vehicle: plan {} {state}{}",
            m.plan_id,
            m.reason
                .as_deref()
                .map(|r| format!(" ({r})"))
                .unwrap_or_default()
        );
    }
    if let Some(n) = &j.nav {
        eprintln!(
            "vehicle: at x {:.2} m, y {:.2} m, depth {:.2} m",
            n.position.x, n.position.y, n.position.z
        );
    }
}

/// The `run --json` object; the pictures are named where `report` (the report's directory)
/// holds them.
pub fn summary_json(
    outcome: &MissionOutcome,
    site: &Site,
    report: Option<&Path>,
) -> serde_json::Value {
    let mut v = mission_json(outcome);
    if let Some(s) = &outcome.summary {
        // The report's model, made once: where the defects are, coverage, replans.
        let made = InspectionReport::new(s, site);
        v["detections"] = detections_json(s, &made.findings, report);
        v["coverage"] = json!(made.coverage);
        v["replans"] = json!(made.replans);
    }
    if !outcome.delays.is_empty() {
        v["link"] = link_json(outcome);
    }
    if let Some(j) = &outcome.joined {
        v["joined"] = json!(j);
    }
    if outcome.recording.is_some() {
        v["recording"] = recording_json(outcome);
    }
    v
}

/// `{"path", "messages", "bytes"}`, or `{"error"}` (which names the file) when it could not be
/// finished.
fn recording_json(outcome: &MissionOutcome) -> serde_json::Value {
    match &outcome.recording {
        None => serde_json::Value::Null,
        Some(Ok(r)) => json!({"path": r.path, "messages": r.messages, "bytes": r.bytes}),
        Some(Err(e)) => json!({"error": e}),
    }
}

fn print_recording(outcome: &MissionOutcome) {
    match &outcome.recording {
        None => {}
        Some(Ok(r)) => println!(
            "  recording: {} ({} messages, {:.1} MB)",
            r.path.display(),
            r.messages,
            r.bytes as f64 / 1e6
        ),
        Some(Err(e)) => println!("  recording FAILED: {e}"),
    }
}

/// Each detection as perception sent it, less its picture's bytes, with where it is in a
/// farmer's words (`face`, `band`, `bearing_deg`, `depth_m`, as the report says) and the file
/// of its picture when the report wrote one.
fn detections_json(
    s: &MissionSummary,
    findings: &[Finding],
    report: Option<&Path>,
) -> serde_json::Value {
    let list = (s.detections.iter().zip(findings))
        .map(|(d, f)| {
            let picture = (report.zip(f.picture.as_deref()))
                .map(|(dir, file)| dir.join(file))
                .filter(|path| path.exists());
            let mut v = json!(d);
            if let Some(fields) = v.as_object_mut() {
                fields.remove("picture");
            }
            v["face"] = json!(f.face);
            v["band"] = json!(f.band);
            v["bearing_deg"] = json!(f.bearing_deg);
            v["depth_m"] = json!(f.depth_m);
            v["found_at_s"] = json!(f.found_at_s);
            v["picture"] = json!(picture);
            v
        })
        .collect();
    serde_json::Value::Array(list)
}

fn mission_json(outcome: &MissionOutcome) -> serde_json::Value {
    let Some(s) = &outcome.summary else {
        return json!({
            "status": "aborted",
            "plan": null,
            "reason": outcome.cut_short,
            "actions": [],
            "sim_time_s": 0.0,
            "wall_time_s": outcome.wall_time_s,
            "tracking": {"rms_m": 0.0, "max_m": 0.0},
        });
    };
    let actions: Vec<_> = s
        .actions
        .iter()
        .map(|a| {
            json!({
                "action": a.action,
                "state": a.state,
                "started_s": a.started_s,
                "finished_s": a.finished_s,
                "note": a.note,
            })
        })
        .collect();
    json!({
        "status": s.status,
        "plan": s.plan,
        "reason": s.reason,
        "actions": actions,
        "sim_time_s": s.sim_time_s,
        "wall_time_s": outcome.wall_time_s,
        "tracking": s.tracking,
        "captures": s.captures,
        "safety": s.safety,
        "aborted_actors": outcome.aborted,
    })
}

#[derive(Default)]
struct Progress {
    seen: Vec<(usize, ActionState)>,
    /// The first status's time: lines show time since then (wall-clock stamps are Unix time).
    origin: Option<f64>,
    /// Draw a live line (stderr is a terminal).
    live: bool,
    /// A live line is on the screen now.
    drawn: bool,
    /// The action running, 1-based, of how many, and its name.
    current: Option<(usize, usize, String)>,
}

impl Progress {
    /// The live line: where the mission is, how fast the simulation goes, how much was seen.
    fn draw(&mut self, p: RunProgress) {
        let Some(origin) = self.origin else { return };
        let t = p.clock_s - origin;
        // Mission time over real time: how much faster than life the simulation runs.
        let speed = if p.wall_s > 0.0 {
            t.max(0.0) / p.wall_s
        } else {
            0.0
        };
        let mut line = format!("[{t:8.1} s, {speed:.0}x]");
        if let Some((i, n, action)) = &self.current {
            line.push_str(&format!(" action {i} of {n} ({action})"));
        }
        if let Some(seen) = p.seen {
            line.push_str(&format!(", net seen {:.0}%", seen * 100.0));
        }
        eprint!("\r\x1b[K{line}");
        let _ = std::io::stderr().flush();
        self.drawn = true;
    }

    /// Takes the live line off the screen, so that what comes next starts a clean line.
    fn clear_live(&mut self) {
        if self.drawn {
            eprint!("\r\x1b[K");
            self.drawn = false;
        }
    }

    fn show(&mut self, s: &MissionStatus) {
        self.clear_live();
        let origin = *self.origin.get_or_insert(s.stamp_s);
        self.current = s.current.and_then(|i| {
            s.actions
                .get(i)
                .map(|a| (i + 1, s.actions.len(), a.action.clone()))
        });
        for a in &s.actions {
            let key = (a.index, a.state);
            if a.state == ActionState::Pending || self.seen.contains(&key) {
                continue;
            }
            self.seen.push(key);
            let t = match a.state {
                ActionState::Running => a.started_s,
                _ => a.finished_s,
            }
            .unwrap_or(s.stamp_s)
                - origin;
            let what = match a.state {
                ActionState::Running => "started",
                ActionState::Done => "done",
                ActionState::Failed => "FAILED",
                ActionState::Skipped => "skipped",
                ActionState::Pending => "pending",
            };
            match &a.note {
                Some(note) => eprintln!(
                    "[{t:8.1} s] {}. {:<8} {what}: {note}",
                    a.index + 1,
                    a.action
                ),
                None => eprintln!("[{t:8.1} s] {}. {:<8} {what}", a.index + 1, a.action),
            }
        }
    }
}

fn print_summary(outcome: &MissionOutcome, site: &Site) {
    let Some(s) = &outcome.summary else {
        println!(
            "mission aborted: {} ({:.1} s of real time)",
            outcome.cut_short.as_deref().unwrap_or("no summary"),
            outcome.wall_time_s
        );
        return;
    };
    let status = wire_name(&s.status);
    println!(
        "mission {status}: {} actions in {:.1} s of mission time, {:.2} s of real time ({:.0}x)",
        s.actions.len(),
        s.sim_time_s,
        outcome.wall_time_s,
        if outcome.wall_time_s > 0.0 {
            s.sim_time_s / outcome.wall_time_s
        } else {
            0.0
        }
    );
    if let Some(reason) = &s.reason {
        println!("  reason: {reason}");
    }
    if s.tracking.samples > 0 {
        println!(
            "  tracking on the inspection path: rms {:.3} m, max {:.3} m",
            s.tracking.rms_m, s.tracking.max_m
        );
    }
    if let Some(e) = s.tracking.move_to_error_m {
        println!("  final move_to error: {e:.3} m");
    }
    println!(
        "  pictures: {}, defects found: {}",
        s.captures,
        s.detections.len()
    );
    if let Some(seen) = CoverageFigures::new(s, site).requested {
        println!("  net seen: {:.0}% of what was asked", seen * 100.0);
    }
    let safety = &s.safety;
    let closest = safety
        .closest_net_m
        .map_or(String::new(), |c| format!(", closest to a net {c:.2} m"));
    println!("  deepest {:.2} m{closest}", safety.max_depth_m);
    if safety.limit_crossed {
        println!("  WARNING: a limit of the site was crossed (depth, standoff or boundary)");
    }
    if safety.operator_limit_crossed {
        let asked = s
            .plan
            .as_ref()
            .map(|p| p.limits.describe())
            .unwrap_or_default();
        println!("  WARNING: deeper than the operator allowed ({asked})");
    }
}

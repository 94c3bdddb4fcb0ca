//! Helpers of the tests that fly a vehicle backend against a peer in another process: the
//! Python peers of tests/peers, and a deployment flown in this process with a bus to watch.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStdout, Command, Stdio};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use aquachat_runtime::msg::{
    MissionSummary, NavState, SystemEvent, SystemEventKind, VehicleCommand, VehicleStatus,
};
use aquachat_runtime::topics::{
    MISSION_SUMMARY, NAV_STATE, SYSTEM_EVENTS, VEHICLE_COMMAND, VEHICLE_STATUS,
};
use aquachat_runtime::{Bus, Deployment, Supervisor, prepare};
use serde_json::Value;

/// A Python peer (tests/peers/*.py), its stdout piped; CI installs what they import.
pub fn python(script: &str, args: &[&str]) -> Command {
    let mut cmd = Command::new("python3");
    cmd.arg(format!(
        "{}/tests/peers/{script}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .args(args)
    .stdin(Stdio::null())
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    cmd
}

/// A Python peer that says `ready[ <where>]` on its first line when it listens, and one JSON
/// report on its last, when it is done.
pub struct Peer {
    child: Child,
    lines: std::io::Lines<BufReader<ChildStdout>>,
    /// What followed "ready" on its first line (an address, a device), trimmed.
    pub at: String,
}

impl Peer {
    /// Starts `script`; `install` says, in the panic, what it needs if it does not start.
    pub fn start(script: &str, args: &[&str], install: &str) -> Peer {
        let mut child = python(script, args).spawn().expect("python3 runs");
        let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
        let first = lines.next().and_then(Result::ok).unwrap_or_default();
        let Some(at) = first.strip_prefix("ready").map(|a| a.trim().to_string()) else {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            panic!("{script} did not start ({install}): {first}{err}");
        };
        Peer { child, lines, at }
    }

    /// Its report, once it is done.
    pub fn report(mut self) -> Value {
        let line = self.lines.next().and_then(Result::ok).unwrap_or_default();
        let _ = self.child.wait();
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("peer report ({e}): {line}"))
    }
}

/// A number of a peer's report.
pub fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("no {key} in {v}"))
}

/// A child process killed when the test ends, however it ends.
pub struct Killed(pub Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Unix time now, s.
pub fn unix_now() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

/// What a deployment showed while it flew, each with its Unix time of arrival.
#[derive(Default)]
pub struct Flight {
    pub navs: Vec<(f64, NavState)>,
    pub statuses: Vec<(f64, VehicleStatus)>,
    pub commands: Vec<(f64, VehicleCommand)>,
    pub events: Vec<SystemEvent>,
    pub summary: Option<MissionSummary>,
}

impl Flight {
    /// The actors that failed, with their errors.
    pub fn failed_actors(&self) -> Vec<String> {
        self.events
            .iter()
            .filter_map(|e| match &e.kind {
                SystemEventKind::ActorFailed { actor, error, .. } => {
                    Some(format!("{actor}: {error}"))
                }
                _ => None,
            })
            .collect()
    }
}

type Collected<T> = std::sync::Arc<std::sync::Mutex<Vec<(f64, T)>>>;

fn take<T>(c: Collected<T>) -> Vec<(f64, T)> {
    std::mem::take(&mut *c.lock().unwrap_or_else(|e| e.into_inner()))
}

/// Everything a subscription brings, with its Unix time of arrival, taken in by a task of its
/// own until the bus closes.
fn collect<T: aquachat_runtime::Message>(
    mut sub: aquachat_runtime::Subscription<T>,
) -> Collected<T> {
    let seen: Collected<T> = Default::default();
    let into = seen.clone();
    tokio::spawn(async move {
        while let Some(m) = sub.recv().await {
            into.lock()
                .unwrap_or_else(|e| e.into_inner())
                .push((unix_now(), m));
        }
    });
    seen
}

/// `file` with `overrides` (keys and values) flying its console's command in this process
/// until the mission ends and then `linger` longer, or until `limit`.
pub fn fly(file: &str, overrides: &[(&str, &str)], linger: Duration, limit: Duration) -> Flight {
    let mut deployment = Deployment::load_with(file, false).unwrap_or_else(|e| panic!("{e}"));
    for (key, value) in overrides {
        deployment = deployment
            .with_override(key, *value)
            .unwrap_or_else(|e| panic!("{key}: {e}"));
    }
    let registry = aquachat::builtin_registry();
    let prepared = prepare(&registry, &deployment, None).unwrap_or_else(|e| panic!("{e}"));
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    rt.block_on(async move {
        let bus = Bus::new();
        // One task a topic, each only taking in: none falls behind its topic's queue.
        let navs = collect(bus.subscribe(&NAV_STATE).expect("nav"));
        let statuses = collect(bus.subscribe(&VEHICLE_STATUS).expect("status"));
        let commands = collect(bus.subscribe(&VEHICLE_COMMAND).expect("commands"));
        let events = collect(bus.subscribe(&SYSTEM_EVENTS).expect("events"));
        let mut summaries = bus.subscribe(&MISSION_SUMMARY).expect("summary");
        let sup = Supervisor::start(prepared, &bus);
        let started = Instant::now();
        let mut summary = None;
        let mut ended: Option<Instant> = None;
        while started.elapsed() < limit && ended.is_none_or(|e| e.elapsed() < linger) {
            tokio::select! {
                Some(s) = summaries.recv() => {
                    summary = Some(s);
                    ended.get_or_insert_with(Instant::now);
                }
                _ = tokio::time::sleep(Duration::from_millis(50)) => {}
            }
        }
        sup.shutdown("test over", Duration::from_secs(3)).await;
        Flight {
            navs: take(navs),
            statuses: take(statuses),
            commands: take(commands),
            events: take(events).into_iter().map(|(_, e)| e).collect(),
            summary,
        }
    })
}

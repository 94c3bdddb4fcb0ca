//! One mission, start to end: load, prepare, start the actors, send the command, wait for the
//! summary (or a signal), shut down. With `host`, only that host's actors run, and the topics
//! they share with the other hosts cross over Zenoh; a host without the console (the
//! vehicle's computer) runs until it is told to stop.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use aquachat_record::{RecordConfig, RecordError, RecordOptions, RecordStats, Recorder};
use aquachat_runtime::config::ConfigErrors;
use aquachat_runtime::launch::{PrepareError, prepare};
use aquachat_runtime::msg::{MissionStatus, MissionSummary, NavState};
use aquachat_runtime::supervisor::shutdown_signal;
use aquachat_runtime::topics::{MISSION_STATUS, MISSION_SUMMARY, NAV_STATE, PERCEPTION_COVERAGE};
use aquachat_runtime::{Bus, Deployment, Registry, Supervisor};
use aquachat_zenoh::{Bridge, BridgeError, BridgePlan, DelayFigures};

/// Called with every mission status.
pub type StatusCallback = Box<dyn FnMut(&MissionStatus) + Send>;

/// Where a run is, twice a second of real time (for a progress line).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// The clock's time now, s.
    pub clock_s: f64,
    /// Real time since the actors started, s.
    pub wall_s: f64,
    /// The least imaged share of the pens perception has reported on, 0..1.
    pub seen: Option<f64>,
}

/// Called with the run's [`Progress`].
pub type ProgressCallback = Box<dyn FnMut(Progress) + Send>;

/// How to run.
#[derive(Default)]
pub struct RunOptions {
    /// The operator's command (sent by the deployment's console actor).
    pub command: Option<String>,
    /// A plan to fly instead of a command (sent by the console, bypassing the planner).
    pub plan: Option<aquachat_runtime::plan::Plan>,
    /// Write the mission's figures here (the deployment's monitor actor draws them).
    pub report_dir: Option<std::path::PathBuf>,
    /// Record every topic into this MCAP file (instead of the deployment's `[record]` path).
    pub record: Option<std::path::PathBuf>,
    /// Give up after this much real time.
    pub wall_timeout: Option<Duration>,
    /// Called with every mission status.
    pub on_status: Option<StatusCallback>,
    /// Called twice a second of real time while the run goes on.
    pub on_progress: Option<ProgressCallback>,
    /// Run only this host's actors, bridged to the other hosts over Zenoh.
    pub host: Option<String>,
    /// Order the vehicle to go on with its stopped mission (sent by the console).
    pub resume: bool,
}

/// How a run ended.
#[derive(Debug, Clone)]
pub struct MissionOutcome {
    /// The summary, unless the run was cut short first.
    pub summary: Option<MissionSummary>,
    /// Real time from start to the summary, s.
    pub wall_time_s: f64,
    /// Why there is no summary.
    pub cut_short: Option<String>,
    /// Actors aborted at the shutdown deadline.
    pub aborted: Vec<String>,
    /// False for a host that serves others (no console): it ran until a signal.
    pub mission: bool,
    /// What the other hosts said about the vehicle when this host joined them.
    pub joined: Option<Joined>,
    /// One-way delays of the messages received from each other host.
    pub delays: BTreeMap<String, DelayFigures>,
    /// The recording, when there was one: what it holds, or why it could not be finished.
    pub recording: Option<Result<RecordStats, String>>,
}

/// The vehicle's state as a host learns it on joining (after a restart, say).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Joined {
    /// The last mission status.
    pub mission: Option<MissionStatus>,
    /// The last navigation fix.
    pub nav: Option<NavState>,
    /// The last mission's summary.
    pub summary: Option<MissionSummary>,
}

impl Joined {
    fn is_empty(&self) -> bool {
        self.mission.is_none() && self.nav.is_none() && self.summary.is_none()
    }
}

/// Why a run could not start.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Bad config or wiring.
    #[error("{0}")]
    Prepare(#[from] PrepareError),
    /// The tokio runtime could not start.
    #[error("cannot start the runtime: {0}")]
    Runtime(#[from] std::io::Error),
    /// The Zenoh bridge could not start.
    #[error("{0}")]
    Bridge(#[from] BridgeError),
    /// The recording could not start.
    #[error("{0}")]
    Record(#[from] RecordError),
}

impl From<ConfigErrors> for RunError {
    fn from(e: ConfigErrors) -> Self {
        RunError::Prepare(PrepareError::Config(e))
    }
}

/// The kind of the actor that takes `--command`.
pub const CONSOLE_KIND: &str = "console";
/// The kind of the actor that takes `--report`.
pub const MONITOR_KIND: &str = "monitor";

/// `deployment` with `key` of the first actor of `kind` set to `value`, or an error saying
/// which option needs which actor.
fn set_actor_key(
    deployment: &Deployment,
    kind: &str,
    key: &str,
    value: impl serde::Serialize,
    option: &str,
) -> Result<Deployment, ConfigErrors> {
    let Some(actor) = deployment.actors_of_kind(kind).next() else {
        return Err(ConfigErrors(vec![aquachat_runtime::ConfigError::new(
            deployment
                .files()
                .last()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            "actors",
            format!("{option} needs an actor of kind `{kind}` in the deployment"),
        )]));
    };
    deployment.with_override(&format!("{}.{key}", actor.section_key()), value)
}

/// Runs `deployment` until its mission summary arrives.
pub fn run_mission(
    deployment: &Deployment,
    registry: &Registry,
    mut opts: RunOptions,
) -> Result<MissionOutcome, RunError> {
    let mut deployment = deployment.clone();
    if let Some(command) = &opts.command {
        deployment = set_actor_key(&deployment, CONSOLE_KIND, "command", command, "--command")?;
    }
    if let Some(plan) = &opts.plan {
        deployment = set_actor_key(&deployment, CONSOLE_KIND, "plan", plan, "--plan")?;
    }
    if opts.resume {
        deployment = set_actor_key(&deployment, CONSOLE_KIND, "resume", true, "--resume")?;
    }
    if let Some(dir) = &opts.report_dir {
        deployment = set_actor_key(&deployment, MONITOR_KIND, "report_dir", dir, "--report")?;
    }
    let host = opts.host.clone();
    let prepared = prepare(registry, &deployment, host.as_deref())?;
    if let Some(h) = &host {
        for (option, kind, given) in [
            ("--command", CONSOLE_KIND, opts.command.is_some()),
            ("--plan", CONSOLE_KIND, opts.plan.is_some()),
            ("--resume", CONSOLE_KIND, opts.resume),
            ("--report", MONITOR_KIND, opts.report_dir.is_some()),
        ] {
            if given && !prepared.actors.iter().any(|a| a.kind == kind) {
                let on = prepared
                    .all
                    .iter()
                    .find(|(_, _, k, _)| k == kind)
                    .map(|(_, h, _, _)| format!("host `{h}`"))
                    .unwrap_or_else(|| "no host".into());
                return Err(ConfigErrors(vec![aquachat_runtime::ConfigError::new(
                    "--host",
                    "",
                    format!("{option} goes to the host that runs the {kind}: {on}, not `{h}`"),
                )])
                .into());
            }
        }
    }
    let bridge_plan = match &host {
        Some(h) => BridgePlan::for_host(&deployment, &prepared.graph, h)?,
        None => None,
    };
    let mission = prepared.actors.iter().any(|a| a.kind == CONSOLE_KIND);
    let record = recording_plan(
        &deployment,
        &prepared,
        opts.record.as_deref(),
        host.as_deref(),
    )?;
    // Zenoh needs a multi-thread runtime.
    let runtime = deployment.build_tokio_for(bridge_plan.is_some())?;
    let deadline = Duration::from_secs_f64(deployment.runtime.shutdown_deadline_s.max(0.0));
    let clock = prepared.clock.clone();
    let site = deployment.site.clone();
    let outcome = runtime.block_on(async move {
        let bus = Bus::new();
        let io = |e: aquachat_runtime::BusError| std::io::Error::other(e.to_string());
        let mut summaries = bus.subscribe(&MISSION_SUMMARY).map_err(io)?;
        let mut statuses = bus.subscribe(&MISSION_STATUS).map_err(io)?;
        let mut navs = bus.subscribe(&NAV_STATE).map_err(io)?;
        let mut coverage = bus.subscribe(&PERCEPTION_COVERAGE).map_err(io)?;
        let mut seen: BTreeMap<String, f64> = BTreeMap::new();
        let mut ticks = tokio::time::interval(Duration::from_millis(500));
        let wants_progress = opts.on_progress.is_some();
        // Before the bridge and the actors: their first messages belong in the file.
        let recorder = record.map(|r| r.start(&bus, &clock, &site)).transpose()?;
        let bridge = match bridge_plan {
            Some(plan) => tokio::select! {
                b = Bridge::start(plan, &bus, &clock, mission) => Some(b?),
                _ = shutdown_signal() => return Ok(MissionOutcome {
                    summary: None,
                    wall_time_s: 0.0,
                    cut_short: Some("interrupted by a signal while waiting for the other hosts".into()),
                    aborted: Vec::new(),
                    mission,
                    joined: None,
                    delays: BTreeMap::new(),
                    recording: recorder.map(|r| r.close().map_err(|e| e.to_string())),
                }),
            },
            None => None,
        };
        // Whatever arrived already is the other hosts' state from before this host started
        // (a topside restarting mid-mission): report it, and do not take it for this run's.
        let joined = bridge.as_ref().map(|_| Joined {
            mission: std::iter::from_fn(|| statuses.try_recv()).last(),
            nav: navs.try_latest(),
            summary: summaries.try_recv(),
        });
        drop(navs);
        let joined = joined.filter(|j| !j.is_empty());
        // The mission that had ended, and been summed up, before this host joined: its
        // summary coming again (fetched after a dropout) is not this run's outcome. (Plan ids
        // need not grow: a plan from a file or a Zenoh client carries its own.)
        let ended_plan = joined
            .as_ref()
            .and_then(|j| j.summary.as_ref())
            .and_then(|s| s.plan.as_ref())
            .map(|p| p.id);
        if let (Some(j), Some(cb)) = (&joined, opts.on_status.as_mut())
            && let Some(st) = &j.mission
        {
            cb(st);
        }
        // This host is announced to the others once its actors have subscribed and before
        // any of them sends.
        let announce = bridge.as_ref().map(|b| Box::pin(b.announcer().announce()) as _);
        let supervisor = Supervisor::start_with(prepared, &bus, announce);
        let timeout = async {
            match opts.wall_timeout {
                Some(t) => tokio::time::sleep(t).await,
                None => std::future::pending().await,
            }
        };
        tokio::pin!(timeout);
        let signal = shutdown_signal();
        tokio::pin!(signal);
        let started = Instant::now();
        let (summary, cut_short) = loop {
            tokio::select! {
                s = summaries.recv(), if mission => {
                    let stale = s.as_ref().and_then(|s| s.plan.as_ref()).map(|p| p.id).is_some_and(|id| Some(id) == ended_plan);
                    if stale {
                        continue;
                    }
                    break (s, None);
                }
                st = statuses.recv() => {
                    if let (Some(st), Some(cb)) = (st, opts.on_status.as_mut()) {
                        cb(&st);
                    }
                }
                _ = ticks.tick(), if wants_progress => {
                    while let Some(c) = coverage.try_recv() {
                        seen.insert(c.pen, c.fraction);
                    }
                    if let Some(cb) = opts.on_progress.as_mut() {
                        cb(Progress {
                            clock_s: clock.now_s(),
                            wall_s: started.elapsed().as_secs_f64(),
                            seen: seen.values().copied().reduce(f64::min),
                        });
                    }
                }
                _ = &mut signal => break (None, mission.then(|| "interrupted by a signal".to_string())),
                _ = &mut timeout => break (None, Some("the run took longer than its time limit".to_string())),
            }
        };
        let wall_time_s = started.elapsed().as_secs_f64();
        // Report the statuses that arrived with the summary.
        if let Some(cb) = opts.on_status.as_mut() {
            while let Some(st) = statuses.try_recv() {
                cb(&st);
            }
        }
        let reason = if cut_short.is_some() { "run cut short" } else { "mission ended" };
        let report = supervisor.shutdown(reason, deadline).await;
        let delays = bridge.as_ref().map(Bridge::delays).unwrap_or_default();
        if let Some(b) = bridge {
            b.close().await;
        }
        let recording = recorder.map(|r| r.close().map_err(|e| e.to_string()));
        Ok::<_, RunError>(MissionOutcome {
            summary,
            wall_time_s,
            cut_short,
            aborted: report.aborted,
            mission,
            joined,
            delays,
            recording,
        })
    })?;
    Ok(outcome)
}

/// Where to record and what: `--record` over `[record]`, every topic of this host's graph
/// but the excluded ones.
pub fn recording_plan(
    deployment: &Deployment,
    prepared: &aquachat_runtime::Prepared,
    asked: Option<&std::path::Path>,
    host: Option<&str>,
) -> Result<Option<RecordingPlan>, ConfigErrors> {
    let cfg = RecordConfig::from_deployment(deployment).map_err(|e| ConfigErrors(vec![e]))?;
    let path = match (asked, &cfg) {
        (Some(p), _) => p.to_path_buf(),
        (None, Some(c)) => c.path_for(&deployment.info.name, std::time::SystemTime::now()),
        (None, None) => return Ok(None),
    };
    let exclude = cfg
        .as_ref()
        .map(|c| c.exclude.as_slice())
        .unwrap_or_default();
    let here = |(_, h): &(String, String)| host.is_none_or(|me| h == me);
    let topics = prepared
        .graph
        .topics
        .values()
        .filter(|t| !exclude.contains(&t.spec.name))
        .filter(|t| t.producers.iter().chain(&t.consumers).any(here))
        .map(|t| t.spec.clone())
        .collect();
    let mut about = BTreeMap::from([("deployment".to_string(), deployment.info.name.clone())]);
    if let Some(h) = host {
        about.insert("host".into(), h.to_string());
    }
    let options = RecordOptions {
        flush_every: Duration::from_secs_f64(cfg.as_ref().map_or(1.0, |c| c.flush_s)),
        about,
    };
    Ok(Some(RecordingPlan {
        path,
        topics,
        options,
    }))
}

/// What [`recording_plan`] found to record.
pub struct RecordingPlan {
    /// The file.
    pub path: std::path::PathBuf,
    /// The topics.
    pub topics: Vec<aquachat_runtime::TopicSpec>,
    /// How.
    pub options: RecordOptions,
}

impl RecordingPlan {
    /// Starts recording `bus`; call it before the actors start.
    pub fn start(
        self,
        bus: &Bus,
        clock: &aquachat_runtime::Clock,
        site: &aquachat_runtime::Site,
    ) -> Result<Recorder, RecordError> {
        Recorder::start(&self.path, bus, clock, &self.topics, site, self.options)
    }
}

//! One mission, start to end: load, prepare, start the actors, send the command, wait for the
//! summary (or a signal), shut down.

use std::time::{Duration, Instant};

use aquachat_runtime::config::ConfigErrors;
use aquachat_runtime::launch::{PrepareError, prepare};
use aquachat_runtime::msg::{MissionStatus, MissionSummary};
use aquachat_runtime::supervisor::shutdown_signal;
use aquachat_runtime::topics::{MISSION_STATUS, MISSION_SUMMARY};
use aquachat_runtime::{Bus, Deployment, Registry, Supervisor};

/// Called with every mission status.
pub type StatusCallback = Box<dyn FnMut(&MissionStatus) + Send>;

/// How to run.
#[derive(Default)]
pub struct RunOptions {
    /// The operator's command (sent by the deployment's console actor).
    pub command: Option<String>,
    /// A plan to fly instead of a command (sent by the console, bypassing the planner).
    pub plan: Option<aquachat_runtime::plan::Plan>,
    /// Write the mission's figures here (the deployment's monitor actor draws them).
    pub report_dir: Option<std::path::PathBuf>,
    /// Give up after this much real time.
    pub wall_timeout: Option<Duration>,
    /// Called with every mission status.
    pub on_status: Option<StatusCallback>,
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
    if let Some(dir) = &opts.report_dir {
        deployment = set_actor_key(&deployment, MONITOR_KIND, "report_dir", dir, "--report")?;
    }
    let prepared = prepare(registry, &deployment, None)?;
    let runtime = deployment.build_tokio()?;
    let deadline = Duration::from_secs_f64(deployment.runtime.shutdown_deadline_s.max(0.0));
    let outcome = runtime.block_on(async move {
        let bus = Bus::new();
        let clock = deployment.make_clock();
        let mut summaries = bus
            .subscribe(&MISSION_SUMMARY)
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let mut statuses = bus
            .subscribe(&MISSION_STATUS)
            .map_err(|e| std::io::Error::other(e.to_string()))?;
        let supervisor = Supervisor::start(prepared, &bus, &clock);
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
                s = summaries.recv() => break (s, None),
                st = statuses.recv() => {
                    if let (Some(st), Some(cb)) = (st, opts.on_status.as_mut()) {
                        cb(&st);
                    }
                }
                _ = &mut signal => break (None, Some("interrupted by a signal".to_string())),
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
        Ok::<_, std::io::Error>(MissionOutcome {
            summary,
            wall_time_s,
            cut_short,
            aborted: report.aborted,
        })
    })?;
    Ok(outcome)
}

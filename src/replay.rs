//! `aquachat replay`: a recording published back onto a bus with the actors that make
//! something of it (the monitor, for the summary and the figures), on the lockstep clock or
//! at a chosen speed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use aquachat_record::recorder::SITE_KEY;
use aquachat_record::replay::KIND as REPLAY_KIND;
use aquachat_record::{ReadError, Recording};
use aquachat_runtime::config::ConfigErrors;
use aquachat_runtime::launch::prepare;
use aquachat_runtime::msg::{MissionSummary, SystemEventKind};
use aquachat_runtime::supervisor::shutdown_signal;
use aquachat_runtime::topics::{MISSION_SUMMARY, SYSTEM_EVENTS};
use aquachat_runtime::{Bus, Deployment, Registry, Site, Supervisor};

use crate::mission::RunError;

/// How to replay.
#[derive(Debug, Clone, Default)]
pub struct ReplayOptions {
    /// `None`: as fast as the actors take it (lockstep); else this many times real time.
    pub speed: Option<f64>,
    /// Sum the mission up again and draw its figures here.
    pub report_dir: Option<PathBuf>,
}

/// What a replay did.
#[derive(Debug, Clone)]
pub struct ReplayOutcome {
    /// The recording's clock (`sim` or `wall`).
    pub clock: String,
    /// Messages in the file, by topic.
    pub recorded: BTreeMap<String, usize>,
    /// Set when the file ends early: why.
    pub truncated: Option<String>,
    /// The mission's summary: made again by the monitor with `report_dir`, else the one
    /// recorded.
    pub summary: Option<MissionSummary>,
    /// Real time the replay took, s.
    pub wall_time_s: f64,
}

/// Why a replay could not run.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    /// The file.
    #[error("{0}")]
    Read(#[from] ReadError),
    /// Not written by `run --record`.
    #[error("{0}: no site in the recording (it was not written by `aquachat run --record`)")]
    NoSite(String),
    /// The recorded site does not read.
    #[error("{0}: the site recorded in metadata `aquachat`, key `site`, does not read: {1}")]
    BadSite(String, String),
    /// The deployment made for the replay.
    #[error("{0}")]
    Run(#[from] RunError),
}

impl From<ConfigErrors> for ReplayError {
    fn from(e: ConfigErrors) -> Self {
        ReplayError::Run(e.into())
    }
}

/// The deployment that replays `file`: the replay actor, and the monitor when a report is
/// asked for (the recorded summary is then left out: the monitor makes it again).
fn replay_deployment(
    file: &Path,
    recording: &Recording,
    opts: &ReplayOptions,
) -> Result<Deployment, ReplayError> {
    let text = recording
        .about
        .get(SITE_KEY)
        .ok_or_else(|| ReplayError::NoSite(file.display().to_string()))?;
    let site: Site = serde_json::from_str(text)
        .map_err(|e| ReplayError::BadSite(file.display().to_string(), e.to_string()))?;
    let name = recording
        .about
        .get("deployment")
        .map_or("recording", String::as_str);
    let clock = match opts.speed {
        Some(f) => format!("mode = \"wall\"\nfactor = {f:?}"),
        None => "mode = \"sim\"".to_string(),
    };
    let mut actors = format!("replay = {{ kind = \"{REPLAY_KIND}\" }}\n");
    if opts.report_dir.is_some() {
        actors.push_str("monitor = { kind = \"monitor\" }\n");
    }
    // `[world]` and `[limits]` have required keys: stand-ins, then the recorded ones over them.
    let text = format!(
        "[deployment]\nname = \"replay\"\n[clock]\n{clock}\n\
         [world]\nbase = {{ x = 0.0, y = 0.0 }}\n[limits]\nmax_depth_m = 1.0\nmin_standoff_m = 0.1\n\
         [actors]\n{actors}"
    );
    let mut d = Deployment::from_toml_str(&text)?
        .with_override("deployment.name", format!("{name}-replay"))?
        .with_override("world", &site.world)?
        .with_override("limits", site.limits)?
        .with_override("replay.file", file)?;
    if let Some(dir) = &opts.report_dir {
        d = d
            .with_override("monitor.report_dir", dir)?
            .with_override("replay.exclude", [MISSION_SUMMARY.name()])?;
    }
    Ok(d)
}

/// Replays `file` until its last message has been taken.
pub fn replay(
    registry: &Registry,
    file: &Path,
    opts: &ReplayOptions,
) -> Result<ReplayOutcome, ReplayError> {
    let recording = Recording::read(file)?;
    let deployment = replay_deployment(file, &recording, opts)?;
    let recorded = recording
        .counts()
        .into_iter()
        .map(|(t, n)| (t.to_string(), n))
        .collect();
    let truncated = recording.truncated.clone();
    let recorded_clock = recording.about.get("clock").cloned().unwrap_or_default();
    drop(recording);
    let prepared = prepare(registry, &deployment, None).map_err(RunError::from)?;
    let runtime = deployment.build_tokio_for(false).map_err(RunError::from)?;
    let deadline = Duration::from_secs_f64(deployment.runtime.shutdown_deadline_s.max(0.0));
    let outcome = runtime.block_on(async move {
        let bus = Bus::new();
        let io = |e: aquachat_runtime::BusError| RunError::Runtime(std::io::Error::other(e.to_string()));
        let mut events = bus.subscribe(&SYSTEM_EVENTS).map_err(io)?;
        let mut summaries = bus.subscribe(&MISSION_SUMMARY).map_err(io)?;
        let supervisor = Supervisor::start_with(prepared, &bus, None);
        let started = Instant::now();
        let signal = shutdown_signal();
        tokio::pin!(signal);
        let mut summary = None;
        loop {
            tokio::select! {
                e = events.recv() => match e.map(|e| e.kind) {
                    Some(SystemEventKind::ActorFinished { actor }) if actor == REPLAY_KIND => break,
                    Some(SystemEventKind::ActorGaveUp { actor, .. }) if actor == REPLAY_KIND => break,
                    Some(_) => {}
                    None => break,
                },
                s = summaries.recv() => summary = s.or(summary),
                _ = &mut signal => break,
            }
        }
        // The monitor writes the report before it sends the summary: with one asked for, wait
        // for it (at a set speed the replay can end before the monitor is done).
        if opts.report_dir.is_some() && summary.is_none() {
            let wait = tokio::time::timeout(Duration::from_secs(30), summaries.recv());
            if let Ok(Some(s)) = wait.await {
                summary = Some(s);
            }
        }
        let wall_time_s = started.elapsed().as_secs_f64();
        while let Some(s) = summaries.try_recv() {
            summary = Some(s);
        }
        supervisor.shutdown("replay ended", deadline).await;
        Ok::<_, RunError>(ReplayOutcome {
            clock: recorded_clock,
            recorded,
            truncated,
            summary,
            wall_time_s,
        })
    })?;
    Ok(outcome)
}

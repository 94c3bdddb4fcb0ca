//! The monitor actor: watches a mission from the outside and sums it up on `mission/summary`
//! when it ends (or is refused): actions with their timing, and how well the vehicle tracked
//! its reference, judged against the true state where the vehicle is simulated.

use aquachat_runtime::msg::{
    ActionState, Detection, MissionState, MissionStatus, MissionSummary, NavState, SummaryStatus,
    SystemEventKind, Tracking,
};
use aquachat_runtime::plan::Plan;
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, CAMERA_IMAGE, CONTROL_FEEDBACK, MISSION_COMMAND, MISSION_PLAN,
    MISSION_REJECTED, MISSION_STATUS, MISSION_SUMMARY, NAV_STATE, PERCEPTION_COVERAGE,
    PERCEPTION_DETECTION, SIM_TRUTH, SYSTEM_EVENTS,
};
use aquachat_runtime::{Actor, ActorError, ActorInit, ConfigError, Context, Ports, async_trait};
use std::path::PathBuf;

use aquachat_runtime::site::Pen;
use serde::Deserialize;

use crate::inspection::InspectionReport;
use crate::report::{MissionTrace, PenOutline, TraceSample, write_figures};

pub mod safety;
pub mod tracking;

use safety::SafetyWatch;
use tracking::TrackingStats;

/// `[monitor]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MonitorConfig {
    /// Write the mission's figures (SVG) into this directory when a mission ends
    /// (`aquachat run --report DIR` sets it).
    pub report_dir: Option<PathBuf>,
}

/// The monitor actor.
pub struct Monitor {
    cfg: MonitorConfig,
}

impl Monitor {
    /// Registry factory: reads `[monitor]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        Ok(Box::new(Monitor {
            cfg: init.config.extract()?,
        }))
    }
}

#[derive(Default)]
struct Watch {
    command_s: Option<f64>,
    plan: Option<Plan>,
    /// Plans heard but not yet taken by the task manager (it may refuse one): a plan is the
    /// mission's once a status names it.
    pending: Vec<Plan>,
    status: Option<MissionStatus>,
    tracking: TrackingStats,
    safety: SafetyWatch,
    truth: Option<NavState>,
    nav: Option<NavState>,
    reference: Option<aquachat_runtime::msg::Pose>,
    trace: Vec<TraceSample>,
    captures: u64,
    /// The pictures taken on request, for the report.
    pictures: Vec<aquachat_runtime::msg::Picture>,
    detections: Vec<Detection>,
    /// The last coverage of each pen.
    coverage: std::collections::BTreeMap<String, aquachat_runtime::msg::Coverage>,
    /// The replans taken over.
    replans: Vec<aquachat_runtime::msg::Replanned>,
    reported_plan: Option<u64>,
}

#[async_trait]
impl Actor for Monitor {
    fn ports(&self) -> Ports {
        Ports::new()
            .optional_input(&MISSION_COMMAND)
            .optional_input(&MISSION_PLAN)
            .optional_input(&MISSION_REJECTED)
            .input(&MISSION_STATUS)
            .optional_input(&CONTROL_FEEDBACK)
            .optional_input(&SIM_TRUTH)
            .optional_input(&NAV_STATE)
            .optional_input(&CAMERA_CAPTURE)
            .optional_input(&CAMERA_IMAGE)
            .optional_input(&PERCEPTION_DETECTION)
            .optional_input(&PERCEPTION_COVERAGE)
            .optional_input(&SYSTEM_EVENTS)
            .output(&MISSION_SUMMARY)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut commands = ctx.subscribe(&MISSION_COMMAND)?;
        let mut plans = ctx.subscribe(&MISSION_PLAN)?;
        let mut rejections = ctx.subscribe(&MISSION_REJECTED)?;
        let mut statuses = ctx.subscribe(&MISSION_STATUS)?;
        let mut feedback = ctx.subscribe(&CONTROL_FEEDBACK)?;
        let mut truth = ctx.subscribe(&SIM_TRUTH)?;
        let mut nav = ctx.sample(&NAV_STATE)?;
        let mut captures = ctx.subscribe(&CAMERA_CAPTURE)?;
        let mut images = ctx.subscribe(&CAMERA_IMAGE)?;
        let mut detections = ctx.subscribe(&PERCEPTION_DETECTION)?;
        let mut coverage = ctx.subscribe(&PERCEPTION_COVERAGE)?;
        let mut events = ctx.subscribe(&SYSTEM_EVENTS)?;
        let summary = ctx.publisher(&MISSION_SUMMARY)?;
        let mut w = Watch::default();
        let mut has_truth = false;
        // Truth and navigation come at the vehicle's rate; the monitor only needs the newest
        // sample when feedback or a status arrives, so it drains them then instead of waking
        // for every one.
        let site = ctx.site().clone();
        let mut refresh = |w: &mut Watch| {
            // Every true state counts for safety: the closest approach is a moment.
            while let Some(t) = truth.try_recv() {
                has_truth = true;
                w.safety.add(&t.position, &site);
                w.truth = Some(t);
            }
            if let Some(n) = nav.try_latest() {
                if !has_truth {
                    if n.position_known {
                        w.safety.add(&n.position, &site);
                    } else {
                        w.safety.add_depth(n.position.z, &site);
                    }
                    w.truth = Some(n);
                }
                w.nav = Some(n);
            }
        };
        let recording = self.cfg.report_dir.is_some();
        // Between missions nothing else wakes the monitor: drain the true state now and then.
        let mut idle = ctx.interval(std::time::Duration::from_secs(1));
        loop {
            // Statuses last: what a task manager publishes just before a terminal status (a
            // capture, a detection) must be counted before the summary goes out.
            tokio::select! {
                biased;
                t = idle.tick() => {
                    if t.is_none() {
                        break;
                    }
                    refresh(&mut w);
                }
                c = commands.recv() => {
                    if c.is_none() {
                        break;
                    }
                    // Timed by this host's clock: the sender's stamp may come from another
                    // clock (a Zenoh client, a host with another time factor).
                    // Plans heard stay heard: across hosts a plan can arrive, and even start,
                    // before the command it answers (each topic has its own export task).
                    let mut pending = std::mem::take(&mut w.pending);
                    if let (Some(p), Some(s)) = (w.plan.take(), w.status.as_ref())
                        && s.plan_id == p.id
                        && !s.state.is_terminal()
                    {
                        pending.push(p);
                    }
                    w = Watch { command_s: Some(ctx.now_s()), pending, ..Watch::default() };
                }
                p = plans.recv() => {
                    let Some(p) = p else { break };
                    // A plan given without a command: the mission starts with the plan.
                    w.command_s.get_or_insert(ctx.now_s());
                    if w.pending.len() >= 8 {
                        w.pending.remove(0);
                    }
                    w.pending.push(p);
                }
                r = rejections.recv() => {
                    let Some(r) = r else { break };
                    summary.publish(MissionSummary {
                        stamp_s: r.stamp_s,
                        status: SummaryStatus::Rejected,
                        plan: None,
                        // Unsure: what it did not understand, and its question back.
                        reason: Some(match r.question {
                            Some(q) => format!("{}. {q}", r.reason),
                            None => r.reason,
                        }),
                        actions: Vec::new(),
                        sim_time_s: elapsed(&w, r.stamp_s),
                        tracking: Tracking::default(),
                        captures: 0,
                        detections: Vec::new(),
                        safety: Default::default(),
                        coverage: Vec::new(),
                        replans: Vec::new(),
                    });
                }
                f = feedback.recv() => {
                    let Some(f) = f else { break };
                    refresh(&mut w);
                    w.reference = Some(f.reference);
                    let in_move_to = w.status.as_ref().is_some_and(|s| {
                        s.current.and_then(|i| s.actions.get(i)).is_some_and(|a| a.action == "move_to")
                    });
                    if let Some(t) = w.truth.as_ref() {
                        if f.on_path {
                            w.tracking.on_path(&t.position, &f.reference.position, f.tangent);
                        } else if in_move_to {
                            w.tracking.moving(&t.position, &f.reference.position, f.tangent);
                        }
                    }
                    if recording && let (Some(truth), Some(start)) = (w.truth, w.command_s) {
                        w.trace.push(TraceSample {
                            t_s: f.stamp_s - start,
                            reference: f.reference,
                            on_path: f.on_path,
                            truth,
                            nav: w.nav.unwrap_or(truth),
                            action: w.status.as_ref().and_then(|s| s.current),
                        });
                    }
                }
                c = captures.recv() => {
                    if c.is_none() { break }
                    w.captures += 1;
                }
                i = images.recv() => {
                    let Some(i) = i else { break };
                    if recording && i.capture {
                        w.pictures.push(i.picture);
                    }
                }
                d = detections.recv() => {
                    let Some(d) = d else { break };
                    w.detections.push(d);
                }
                c = coverage.recv() => {
                    let Some(c) = c else { break };
                    w.coverage.insert(c.pen.clone(), c);
                }
                e = events.recv() => {
                    let Some(e) = e else { break };
                    if let SystemEventKind::ActorGaveUp { actor, failures } = e.kind
                        && w.plan.is_some()
                        && w.status.as_ref().is_none_or(|s| !s.state.is_terminal())
                    {
                        let mut s = w.status.clone().unwrap_or(MissionStatus {
                            stamp_s: e.stamp_s,
                            plan_id: w.plan.as_ref().map_or(0, |p| p.id),
                            state: MissionState::Failed,
                            current: None,
                            actions: Vec::new(),
                            reason: None,
                        });
                        s.state = MissionState::Failed;
                        s.stamp_s = e.stamp_s;
                        s.reason = Some(format!("actor `{actor}` failed {failures} times and gave up"));
                        w.reported_plan = Some(s.plan_id);
                        let sum = summarise(&w, &s);
                        self.write_report(ctx, &w, &sum).await;
                        summary.publish(sum);
                    }
                }
                s = statuses.recv() => {
                    let Some(s) = s else { break };
                    refresh(&mut w);
                    let finished_move = w.status.as_ref().and_then(|old| {
                        s.actions.iter().zip(&old.actions).find(|(new, old)| {
                            new.action == "move_to" && new.state == ActionState::Done && old.state != ActionState::Done
                        })
                    }).is_some();
                    if finished_move
                        && let (Some(t), Some(r)) = (w.truth.as_ref(), w.reference.as_ref())
                    {
                        w.tracking.move_to_done(&t.position, &r.position);
                    }
                    if w.plan.as_ref().map(|p| p.id) != Some(s.plan_id)
                        && let Some(k) = w.pending.iter().position(|p| p.id == s.plan_id)
                    {
                        let plan = w.pending.remove(k);
                        if plan.continues.is_some() {
                            w.replans.push(aquachat_runtime::msg::Replanned {
                                stamp_s: s.stamp_s,
                                plan_id: plan.id,
                                reason: (plan.provenance.as_ref())
                                    .and_then(|p| p.note.clone())
                                    .unwrap_or_else(|| "the replanner gave no reason".into()),
                            });
                        }
                        w.plan = Some(plan);
                    }
                    let terminal = s.state.is_terminal() && w.reported_plan != Some(s.plan_id);
                    w.status = Some(s.clone());
                    if terminal {
                        w.reported_plan = Some(s.plan_id);
                        let sum = summarise(&w, &s);
                        self.write_report(ctx, &w, &sum).await;
                        summary.publish(sum);
                    }
                }
            }
        }
        Ok(())
    }
}

impl Monitor {
    /// Writes the figures of the mission, if asked to, before the summary goes out (so a run
    /// that ends on the summary finds them written). Off the async threads: plotting is CPU
    /// work and file I/O.
    async fn write_report(&self, ctx: &Context, w: &Watch, summary: &MissionSummary) {
        let Some(dir) = self.cfg.report_dir.clone() else {
            return;
        };
        let trace = MissionTrace {
            samples: w.trace.clone(),
            title: w
                .plan
                .as_ref()
                .and_then(|p| p.command.clone())
                .unwrap_or_else(|| "mission".into()),
            pens: pen_outlines(ctx),
        };
        let shown = dir.display().to_string();
        let report = InspectionReport::new(summary, ctx.site()).with_pictures(&w.pictures);
        let written = tokio::task::spawn_blocking(move || {
            let figures = write_figures(&trace, &dir);
            let drawn = figures.as_ref().map(Vec::clone).unwrap_or_default();
            (figures, report.write(&dir, &drawn))
        })
        .await;
        let Ok((figures, report)) = written else {
            tracing::error!("the figure and report writer failed");
            return;
        };
        match figures {
            Ok(files) => tracing::info!(dir = %shown, files = files.len(), "figures written"),
            Err(e) => tracing::error!(error = %e, "cannot write the figures"),
        }
        match report {
            Ok(()) => tracing::info!(dir = %shown, "inspection report written"),
            Err(e) => {
                tracing::error!(dir = %shown, error = %e, "cannot write the inspection report")
            }
        }
    }
}

fn pen_outlines(ctx: &Context) -> Vec<PenOutline> {
    ctx.site()
        .world
        .pens
        .iter()
        .filter_map(|pen| match pen {
            Pen::Cylinder {
                id,
                center,
                diameter_m,
                depth_m,
                top_z,
            } => Some(PenOutline {
                id: id.clone(),
                center: (center.x, center.y),
                radius_m: diameter_m / 2.0,
                top_z: *top_z,
                bottom_z: top_z + depth_m,
            }),
            Pen::Panel { .. } => None,
        })
        .collect()
}

fn elapsed(w: &Watch, now: f64) -> f64 {
    w.command_s.map_or(0.0, |t| (now - t).max(0.0))
}

fn summarise(w: &Watch, s: &MissionStatus) -> MissionSummary {
    MissionSummary {
        stamp_s: s.stamp_s,
        status: match s.state {
            MissionState::Completed => SummaryStatus::Completed,
            MissionState::Aborted => SummaryStatus::Aborted,
            _ => SummaryStatus::Failed,
        },
        plan: w.plan.clone(),
        reason: s.reason.clone(),
        actions: s.actions.clone(),
        sim_time_s: elapsed(w, s.stamp_s),
        tracking: w.tracking.tracking(),
        captures: w.captures,
        detections: w.detections.clone(),
        safety: w
            .safety
            .safety_within(&w.plan.as_ref().map(|p| p.limits).unwrap_or_default()),
        coverage: w
            .coverage
            .values()
            .map(|c| aquachat_runtime::msg::Coverage {
                stamp_s: s.stamp_s,
                ..c.clone()
            })
            .collect(),
        replans: w.replans.clone(),
    }
}

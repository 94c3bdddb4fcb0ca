//! The task manager actor: executes a plan action by action over the symbolic state, maps each
//! action to a controller goal through the world geometry, watches progress, and publishes
//! `mission/status` on every change. A new plan replaces the running one.

pub mod executor;
pub mod goals;

use std::time::Duration;

use aquachat_runtime::msg::{
    ActionState, CaptureReason, CaptureRequest, ControlGoal, ControlOrder, ControlStatus, Coverage,
    Detection, EventKind, GoalKind, GoalSource, LinkState, MissionEvent, MissionReport,
    MissionStatus, NavState, Rejection, Severity, VehicleStatus,
};
use aquachat_runtime::topics::{
    CAMERA_CAPTURE, CONTROL_FEEDBACK, CONTROL_GOAL, CONTROL_STATUS, MISSION_CONTROL, MISSION_EVENT,
    MISSION_PLAN, MISSION_REJECTED, MISSION_REPORT, MISSION_STATUS, NAV_STATE, PERCEPTION_COVERAGE,
    PERCEPTION_DETECTION, VEHICLE_STATUS,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Publisher, async_trait,
};
use serde::Deserialize;

use executor::{Effect, Executor, Limits, Readiness};
use goals::InspectionConfig;

/// `[task_manager]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TaskManagerConfig {
    /// How inspections are flown.
    pub inspection: InspectionConfig,
    /// An action with no progress for this long fails, s.
    pub stall_timeout_s: f64,
    /// A plan fails if the vehicle is not ready within this long, s.
    pub ready_timeout_s: f64,
    /// Watchdog rate, Hz.
    pub tick_hz: f64,
    /// After a failed action, hold station and wait this long for a replan (from a replanner
    /// actor) before the mission fails, s; a failure ends the mission at once when absent.
    pub replan_wait_s: Option<f64>,
}

impl Default for TaskManagerConfig {
    fn default() -> Self {
        Self {
            inspection: InspectionConfig::default(),
            stall_timeout_s: 120.0,
            ready_timeout_s: 30.0,
            tick_hz: 5.0,
            replan_wait_s: None,
        }
    }
}

/// The task manager actor.
pub struct TaskManager {
    cfg: TaskManagerConfig,
}

impl TaskManager {
    /// Registry factory: reads `[task_manager]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: TaskManagerConfig = init.config.extract()?;
        init.config.positive("tick_hz", cfg.tick_hz)?;
        let i = &cfg.inspection;
        if i.camera_vfov_deg.is_some() {
            return Err(init.config.error("inspection.camera_vfov_deg", "moved: the camera is described once, in [vehicle.camera] (hfov_deg, vfov_deg, width_px, height_px)"));
        }
        if !(i.speed_m_s > 0.0 && i.high_detail_speed_m_s > 0.0) {
            return Err(init.config.error("inspection", "speeds must be positive"));
        }
        if !(0.0..1.0).contains(&i.overlap) || !(0.0..1.0).contains(&i.high_detail_overlap) {
            return Err(init
                .config
                .error("inspection", "overlaps must be in [0, 1)"));
        }
        if !(0.0..=1.0).contains(&i.min_coverage) {
            return Err(init.config.error(
                "inspection.min_coverage",
                format!("must be a share in [0, 1], found {}", i.min_coverage),
            ));
        }
        Ok(Box::new(TaskManager { cfg }))
    }
}

/// Whether the vehicle can fly a mission, from its last status, navigation and who the
/// controller says holds it.
fn readiness(
    status: Option<&VehicleStatus>,
    nav: Option<&NavState>,
    control: Option<&ControlStatus>,
    now_s: f64,
) -> Readiness {
    let Some(s) = status else {
        return Readiness::Waiting("no word from the vehicle yet".into());
    };
    // A topside that has just come back can send its plan before the vehicle's link
    // failsafe has heard of its return; the arbiter would refuse the goals and the mission
    // would abort. Wait for the vehicle to be given back. (An operator's order is given back
    // by the plan itself.)
    if let Some(holder) = control
        .and_then(|c| c.holder.as_ref())
        .filter(|h| h.source == GoalSource::LinkFailsafe)
    {
        return Readiness::Waiting(holder.describe());
    }
    if s.link == LinkState::Connecting {
        return Readiness::Waiting(match &s.link_error {
            Some(why) => why.clone(),
            None => "waiting for the vehicle".into(),
        });
    }
    if s.link == LinkState::Lost {
        let backend = if s.backend.is_empty() {
            "its backend"
        } else {
            &s.backend
        };
        return Readiness::Unfit(match &s.link_error {
            Some(why) => format!("lost the link to the vehicle ({backend}): {why}"),
            None => format!("lost the link to the vehicle ({backend})"),
        });
    }
    if let Some(why) = &s.failsafe {
        return Readiness::Unfit(format!("the vehicle's autopilot took over: {why}"));
    }
    if !s.armed {
        return Readiness::Unfit(match &s.refused {
            Some(why) => format!("the vehicle is disarmed: {why}"),
            None => "the vehicle is disarmed".into(),
        });
    }
    if s.leak {
        // Before a mission only: one flying has its leak handled by the replanner (surface
        // and report).
        return Readiness::Waiting("the vehicle reports a leak".into());
    }
    if !nav.is_some_and(|n| now_s - n.stamp_s < 1.0) {
        return Readiness::Waiting("no fresh navigation".into());
    }
    Readiness::Ready
}

#[async_trait]
impl Actor for TaskManager {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&MISSION_PLAN)
            .input(&CONTROL_FEEDBACK)
            .input(&NAV_STATE)
            .input(&VEHICLE_STATUS)
            .optional_input(&CONTROL_STATUS)
            .optional_input(&PERCEPTION_DETECTION)
            .optional_input(&PERCEPTION_COVERAGE)
            .optional_input(&CAMERA_CAPTURE)
            .optional_input(&MISSION_CONTROL)
            .output(&CONTROL_GOAL)
            .output(&MISSION_STATUS)
            .output(&CAMERA_CAPTURE)
            .output(&MISSION_REPORT)
            .output(&MISSION_EVENT)
            .output(&MISSION_PLAN)
            .output(&MISSION_REJECTED)
            .output(&aquachat_runtime::topics::SYSTEM_EVENTS)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut plans = ctx.subscribe(&MISSION_PLAN)?;
        let mut feedback = ctx.subscribe(&CONTROL_FEEDBACK)?;
        let mut nav_in = ctx.sample(&NAV_STATE)?;
        let mut status_in = ctx.subscribe(&VEHICLE_STATUS)?;
        let mut control_in = ctx.subscribe(&CONTROL_STATUS)?;
        let mut detections_in = ctx.subscribe(&PERCEPTION_DETECTION)?;
        let mut coverage_in = ctx.subscribe(&PERCEPTION_COVERAGE)?;
        // Perception's coverage is of the whole run: every mission starts from what was seen.
        let mut coverage: Vec<Coverage> = Vec::new();
        let mut captures_in = ctx.subscribe(&CAMERA_CAPTURE)?;
        let mut orders = ctx.subscribe(&MISSION_CONTROL)?;
        let mut out = Outputs {
            event: ctx.publisher(&MISSION_EVENT)?,
            goal: ctx.publisher(&CONTROL_GOAL)?,
            status: ctx.publisher(&MISSION_STATUS)?,
            capture: ctx.publisher(&CAMERA_CAPTURE)?,
            report: ctx.publisher(&MISSION_REPORT)?,
            plan: ctx.publisher(&MISSION_PLAN)?,
            rejected: ctx.publisher(&MISSION_REJECTED)?,
            safety: ctx.publisher(&aquachat_runtime::topics::SYSTEM_EVENTS)?,
            capture_seq: 0,
            captures: 0,
            detections: Vec::new(),
            order_seq: 0,
            operator_holds: false,
        };
        let limits = Limits {
            stall_s: self.cfg.stall_timeout_s,
            ready_timeout_s: self.cfg.ready_timeout_s,
            replan_wait_s: self.cfg.replan_wait_s,
        };
        let mut tick = ctx.interval(Duration::from_secs_f64(1.0 / self.cfg.tick_hz));
        let mut nav: Option<NavState> = None;
        let mut vehicle: Option<VehicleStatus> = None;
        let mut control: Option<ControlStatus> = None;
        let mut mission: Option<Executor> = None;
        // The last mission that ended, for a resume order.
        let mut ended: Option<Executor> = None;
        let mut next_goal_id: u64 = 1;
        let mut effects = Vec::new();
        loop {
            let now;
            tokio::select! {
                biased;
                plan = plans.recv() => {
                    let Some(plan) = plan else { break };
                    now = ctx.now_s();
                    if plan.continues.is_some() {
                        let id = plan.id;
                        match mission.as_mut() {
                            Some(ex) => match ex.continue_with(plan, now, nav.as_ref(), &mut effects) {
                                Ok(()) => tracing::info!(plan = id, "replan taken over"),
                                Err(why) => tracing::warn!(plan = id, %why, "replan refused"),
                            },
                            None => tracing::warn!(plan = id, "replan of a mission that is not running: ignored"),
                        }
                    } else if let Some(issue) = aquachat_runtime::plan::validate_safety(&plan, ctx.site()).first() {
                        // Whoever sent it (a planner, a Zenoh client, a file), nothing unsafe
                        // moves the vehicle; a running mission goes on.
                        let reason = format!("plan {} is not safe to fly: {issue}", plan.id);
                        tracing::warn!(%reason, "plan refused");
                        if mission.as_ref().is_some_and(|m| !m.finished()) {
                            // The mission flying goes on: this is news, not its end.
                            out.safety.publish(aquachat_runtime::msg::SystemEvent {
                                stamp_s: now,
                                kind: aquachat_runtime::msg::SystemEventKind::Safety {
                                    host: ctx.host().to_string(),
                                    message: format!("{reason}; the running mission goes on"),
                                },
                            });
                        } else {
                            out.rejected.publish(Rejection {
                                stamp_s: now,
                                command_id: 0,
                                command: plan.command.clone().unwrap_or_default(),
                                reason,
                                question: None,
                            });
                        }
                    } else {
                    if let Some(mut old) = mission.take() {
                        old.abort(now, &format!("replaced by plan {}", plan.id), &mut effects);
                        out.flush(&old, now, &mut effects, nav.as_ref());
                        next_goal_id = old.next_goal_id();
                    }
                    tracing::info!(plan = plan.id, actions = plan.actions.len(), "new plan");
                    // A new plan is the operator's word again: give back what an order held.
                    out.release_operator(now);
                    out.captures = 0;
                    out.detections.clear();
                    effects.push(Effect::Status);
                    let mut ex = Executor::new(
                        plan,
                        now,
                        limits,
                        ctx.site().clone(),
                        self.cfg.inspection.clone(),
                        next_goal_id,
                    );
                    for c in &coverage {
                        ex.coverage(c.clone());
                    }
                    mission = Some(ex);
                    }
                }
                order = orders.recv() => {
                    let Some(order) = order else { break };
                    now = ctx.now_s();
                    match order.order {
                        ControlOrder::Abort { reason } => {
                            if let Some(ex) = mission.as_mut() {
                                tracing::info!(%reason, "mission aborted by the operator");
                                ex.abort(now, &format!("aborted by the operator: {reason}"), &mut effects);
                            }
                            out.operator_order(now, GoalKind::Hold { duration_s: None }, format!("aborted by the operator: {reason}"));
                        }
                        ControlOrder::Surface { reason } => {
                            if let Some(ex) = mission.as_mut() {
                                tracing::info!(%reason, "surfacing on the operator's order");
                                ex.abort(now, &format!("surfacing on the operator's order: {reason}"), &mut effects);
                            }
                            out.operator_order(now, GoalKind::Surface, format!("surfacing on the operator's order: {reason}"));
                        }
                        ControlOrder::Resume => {
                            let refused = match (&mission, &ended) {
                                (Some(ex), _) => Some(format!("plan {} is running", ex.plan().id)),
                                (None, Some(last)) => match last.remaining(last.plan().id + 1) {
                                    Some(rest) => {
                                        tracing::info!(from = last.plan().id, plan = rest.id, actions = rest.actions.len(), "resuming the stopped mission");
                                        // As a plan like any other, so the monitor and the
                                        // replanner follow it too; this actor takes it from
                                        // the topic.
                                        out.plan.publish(rest);
                                        None
                                    }
                                    None => Some(format!("plan {} completed", last.plan().id)),
                                },
                                (None, None) => Some("no mission has run".to_string()),
                            };
                            if let Some(why) = refused {
                                tracing::warn!(%why, "nothing to resume");
                                out.rejected.publish(Rejection {
                                    stamp_s: now,
                                    command_id: 0,
                                    command: "resume".into(),
                                    reason: format!("nothing to resume: {why}"),
                                    question: None,
                                });
                            }
                        }
                        other => tracing::warn!(?other, "order not understood"),
                    }
                }
                c = coverage_in.recv() => {
                    let Some(c) = c else { break };
                    now = ctx.now_s();
                    coverage.retain(|old| old.pen != c.pen);
                    coverage.push(c.clone());
                    if let Some(ex) = mission.as_mut() {
                        ex.coverage(c);
                    }
                }
                fb = feedback.recv() => {
                    let Some(fb) = fb else { break };
                    now = fb.stamp_s;
                    if let Some(n) = nav_in.try_latest() {
                        nav = Some(n);
                    }
                    if let (Some(ex), Some(n)) = (mission.as_mut(), nav.as_ref()) {
                        ex.feedback(&fb, n, &mut effects);
                    }
                }
                t = tick.tick() => {
                    let Some(t) = t else { break };
                    now = t;
                    if let Some(n) = nav_in.try_latest() {
                        nav = Some(n);
                    }
                    if let Some(s) = status_in.try_latest() {
                        vehicle = Some(s);
                    }
                    if let Some(c) = control_in.try_latest() {
                        control = Some(c);
                    }
                    if let Some(ex) = mission.as_mut() {
                        let ready = readiness(vehicle.as_ref(), nav.as_ref(), control.as_ref(), now);
                        ex.tick(now, ready, nav.as_ref(), &mut effects);
                    }
                }
                d = detections_in.recv() => {
                    let Some(d) = d else { break };
                    out.detections.push(d);
                    continue;
                }
                c = captures_in.recv() => {
                    if c.is_none() {
                        break;
                    }
                    out.captures += 1;
                    continue;
                }
            }
            let Some(ex) = mission.as_ref() else {
                continue;
            };
            out.flush(ex, now, &mut effects, nav.as_ref());
            if ex.finished() {
                // Keep station after the mission, whatever its outcome: never drift. (An
                // operator's order that ended it holds the vehicle already.)
                let id = ex.next_goal_id();
                let state = ex.status(now).state;
                if out.operator_holds {
                    tracing::info!(
                        ?state,
                        "mission ended; the operator's order keeps the vehicle"
                    );
                } else {
                    out.goal.publish(ControlGoal {
                        stamp_s: now,
                        id,
                        source: GoalSource::Mission,
                        kind: GoalKind::Hold { duration_s: None },
                        reason: None,
                    });
                    // Asked, not done: a voice above the mission (the link failsafe, the
                    // autopilot's own) may hold the vehicle, and the controller says so.
                    tracing::info!(
                        ?state,
                        goal = id,
                        "mission ended; hold asked of the controller"
                    );
                }
                next_goal_id = id + 1;
                ended = mission.take();
            }
        }
        Ok(())
    }
}

/// The task manager's publishers and what its report counts.
struct Outputs {
    event: Publisher<MissionEvent>,
    goal: Publisher<ControlGoal>,
    status: Publisher<MissionStatus>,
    capture: Publisher<CaptureRequest>,
    report: Publisher<MissionReport>,
    plan: Publisher<aquachat_runtime::plan::Plan>,
    rejected: Publisher<Rejection>,
    safety: Publisher<aquachat_runtime::msg::SystemEvent>,
    capture_seq: u64,
    captures: u64,
    detections: Vec<Detection>,
    /// Goal ids of the operator's orders.
    order_seq: u64,
    /// An operator's order holds the vehicle (until the next plan).
    operator_holds: bool,
}

impl Outputs {
    /// Carries out the operator's abort (hold) or surface: a goal that ranks above the
    /// mission's, held until the next plan.
    fn operator_order(&mut self, now: f64, kind: GoalKind, reason: String) {
        self.order_seq += 1;
        self.operator_holds = true;
        self.goal.publish(ControlGoal {
            stamp_s: now,
            id: self.order_seq,
            source: GoalSource::Operator,
            kind,
            reason: Some(reason),
        });
    }

    /// Gives back the vehicle an operator's order held, if one did.
    fn release_operator(&mut self, now: f64) {
        if std::mem::take(&mut self.operator_holds) {
            self.order_seq += 1;
            self.goal.publish(ControlGoal {
                stamp_s: now,
                id: self.order_seq,
                source: GoalSource::Operator,
                kind: GoalKind::Release,
                reason: None,
            });
        }
    }

    fn flush(
        &mut self,
        ex: &Executor,
        now: f64,
        effects: &mut Vec<Effect>,
        nav: Option<&NavState>,
    ) {
        for effect in effects.drain(..) {
            match effect {
                Effect::Goal { id, kind } => self.goal.publish(ControlGoal {
                    stamp_s: now,
                    id,
                    source: GoalSource::Mission,
                    kind,
                    reason: None,
                }),
                Effect::Capture => {
                    self.capture_seq += 1;
                    self.capture.publish(CaptureRequest {
                        stamp_s: now,
                        seq: self.capture_seq,
                        reason: CaptureReason::Requested,
                        position: nav.map(|n| n.position).unwrap_or_default(),
                    });
                }
                Effect::Report => self.report.publish(MissionReport {
                    stamp_s: now,
                    plan_id: ex.plan().id,
                    text: report_text(ex, self.captures, &self.detections),
                    captures: self.captures,
                    detections: self.detections.clone(),
                }),
                Effect::Status => self.status.publish(ex.status(now)),
                Effect::AskReplan { action, reason } => self.event.publish(MissionEvent {
                    stamp_s: now,
                    source: "task_manager".into(),
                    severity: Severity::Warning,
                    kind: EventKind::ActionFailed {
                        plan_id: ex.plan().id,
                        action,
                        reason,
                    },
                }),
            }
        }
    }
}

fn report_text(ex: &Executor, captures: u64, detections: &[Detection]) -> String {
    let plan = ex.plan();
    let done = ex
        .status(0.0)
        .actions
        .iter()
        .filter(|a| a.state == ActionState::Done)
        .count();
    let mut text = format!(
        "Plan {}: {done} of {} actions done, {captures} pictures taken. ",
        plan.id,
        plan.actions.len()
    );
    if detections.is_empty() {
        text.push_str("No defects found.");
    } else {
        text.push_str(&format!("{} defects found:", detections.len()));
        for d in detections {
            text.push_str(&format!(
                " {} on {} at depth {:.1} m ({:.0}% sure);",
                d.defect,
                d.pen,
                d.position.z,
                d.confidence * 100.0
            ));
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use aquachat_runtime::msg::Holder;

    use super::*;

    fn holder(source: GoalSource) -> ControlStatus {
        ControlStatus {
            stamp_s: 0.0,
            holder: Some(Holder {
                source,
                why: "link to topside lost".into(),
            }),
        }
    }

    #[test]
    fn a_plan_waits_while_the_link_failsafe_holds_the_vehicle() {
        let vehicle = VehicleStatus {
            armed: true,
            link: LinkState::Ok,
            ..VehicleStatus::default()
        };
        let nav = NavState {
            stamp_s: 10.0,
            ..NavState::default()
        };
        let ready =
            |control: Option<&ControlStatus>| readiness(Some(&vehicle), Some(&nav), control, 10.2);
        assert_eq!(ready(None), Readiness::Ready);
        assert_eq!(ready(Some(&ControlStatus::default())), Readiness::Ready);
        assert_eq!(
            ready(Some(&holder(GoalSource::LinkFailsafe))),
            Readiness::Waiting("the link failsafe holds the vehicle: link to topside lost".into())
        );
        // The plan gives an operator's order back itself.
        assert_eq!(ready(Some(&holder(GoalSource::Operator))), Readiness::Ready);
    }
}

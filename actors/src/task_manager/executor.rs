//! Plan execution over the symbolic state: one action at a time, preconditions checked before
//! each, effects applied after, progress and stalls watched. Pure logic: the task manager
//! actor feeds it messages and publishes what it returns.

use aquachat_runtime::msg::{
    ActionState, ActionStatus, ControlFeedback, GoalKind, GoalState, MissionState, MissionStatus,
    NavState,
};
use aquachat_runtime::plan::{Action, Plan, SymbolicState};
use aquachat_runtime::site::Site;
use std::sync::Arc;

use super::goals::{InspectionConfig, goal_for};

/// What the executor asks the actor to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Send this goal to the controller.
    Goal {
        /// Goal id.
        id: u64,
        /// The goal.
        kind: GoalKind,
    },
    /// Take a picture now.
    Capture,
    /// Send the report.
    Report,
    /// The mission status changed: publish it.
    Status,
}

/// Time limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// An action whose progress has not moved for this long fails, s.
    pub stall_s: f64,
    /// Give up waiting for the vehicle to be ready after this long, s.
    pub ready_timeout_s: f64,
}

/// Runs one plan.
pub struct Executor {
    plan: Plan,
    status: Vec<ActionStatus>,
    state: SymbolicState,
    mission: MissionState,
    current: Option<usize>,
    goal: Option<(u64, GoalKind)>,
    last_progress: (f64, f64),
    received_s: f64,
    reason: Option<String>,
    limits: Limits,
    site: Arc<Site>,
    cfg: InspectionConfig,
    next_goal_id: u64,
}

impl Executor {
    /// A plan received at `now_s`, not started yet (it waits for the vehicle to be ready).
    /// Its goals are numbered from `first_goal_id`.
    pub fn new(
        plan: Plan,
        now_s: f64,
        limits: Limits,
        site: Arc<Site>,
        cfg: InspectionConfig,
        first_goal_id: u64,
    ) -> Self {
        let status = plan
            .actions
            .iter()
            .enumerate()
            .map(|(index, a)| ActionStatus {
                index,
                action: a.name().to_string(),
                state: ActionState::Pending,
                started_s: None,
                finished_s: None,
                note: None,
            })
            .collect();
        Self {
            plan,
            status,
            state: SymbolicState::initial(),
            mission: MissionState::Running,
            current: None,
            goal: None,
            last_progress: (0.0, now_s),
            received_s: now_s,
            reason: None,
            limits,
            site,
            cfg,
            next_goal_id: first_goal_id,
        }
    }

    /// The id the next goal would get (start the next plan's goals from here).
    pub fn next_goal_id(&self) -> u64 {
        self.next_goal_id
    }

    /// The mission status as a message.
    pub fn status(&self, now_s: f64) -> MissionStatus {
        MissionStatus {
            stamp_s: now_s,
            plan_id: self.plan.id,
            state: self.mission,
            current: self.current,
            actions: self.status.clone(),
            reason: self.reason.clone(),
        }
    }

    /// True once completed, failed or aborted.
    pub fn finished(&self) -> bool {
        self.mission.is_terminal()
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// Called at every step with the vehicle's readiness and position: starts the first
    /// action once ready, fails the mission on a stall or an unready vehicle.
    pub fn tick(
        &mut self,
        now_s: f64,
        ready: bool,
        nav: Option<&NavState>,
        effects: &mut Vec<Effect>,
    ) {
        if self.finished() {
            return;
        }
        match (self.current, nav) {
            (None, Some(nav)) if ready => self.advance(0, now_s, nav, effects),
            (None, _) => {
                if now_s - self.received_s > self.limits.ready_timeout_s {
                    self.fail(
                        now_s,
                        format!(
                            "the vehicle was not ready (armed, with navigation) within {:.0} s",
                            self.limits.ready_timeout_s
                        ),
                        effects,
                    );
                }
            }
            (Some(i), _) => {
                if self.goal.is_some() && now_s - self.last_progress.1 > self.limits.stall_s {
                    let name = self.status[i].action.clone();
                    self.fail(
                        now_s,
                        format!("`{name}` made no progress for {:.0} s", self.limits.stall_s),
                        effects,
                    );
                }
            }
        }
    }

    /// Controller feedback: finishes the running action when its goal succeeds.
    pub fn feedback(&mut self, fb: &ControlFeedback, nav: &NavState, effects: &mut Vec<Effect>) {
        let (Some(i), Some((goal_id, _))) = (self.current, &self.goal) else {
            return;
        };
        if fb.goal_id != *goal_id {
            return;
        }
        let now_s = fb.stamp_s;
        if fb.progress > self.last_progress.0 + 1e-4 || fb.error_m < 0.5 {
            self.last_progress = (fb.progress.max(self.last_progress.0), now_s);
        }
        match fb.state {
            GoalState::Active => {}
            GoalState::Succeeded => {
                self.goal = None;
                self.complete(i, now_s);
                self.advance(i + 1, now_s, nav, effects);
            }
            GoalState::Failed => {
                let why = fb
                    .message
                    .clone()
                    .unwrap_or_else(|| "the controller gave up".into());
                self.fail(now_s, why, effects);
            }
        }
    }

    /// Stops the mission before the end (a new plan, the operator).
    pub fn abort(&mut self, now_s: f64, reason: &str, effects: &mut Vec<Effect>) {
        if self.finished() {
            return;
        }
        self.end(now_s, MissionState::Aborted, reason.to_string(), effects);
    }

    fn complete(&mut self, i: usize, now_s: f64) {
        let action = self.plan.actions[i].clone();
        self.state.apply(&action);
        let s = &mut self.status[i];
        s.state = ActionState::Done;
        s.finished_s = Some(now_s);
    }

    fn advance(&mut self, from: usize, now_s: f64, nav: &NavState, effects: &mut Vec<Effect>) {
        let mut i = from;
        loop {
            if i >= self.plan.actions.len() {
                self.current = None;
                self.mission = MissionState::Completed;
                effects.push(Effect::Status);
                return;
            }
            let action = self.plan.actions[i].clone();
            self.current = Some(i);
            self.status[i].state = ActionState::Running;
            self.status[i].started_s = Some(now_s);
            let unmet = self.state.unmet(&action);
            if !unmet.is_empty() {
                let why = format!(
                    "`{}` needs `{}` first",
                    action.name(),
                    unmet.join("` and `")
                );
                self.status[i].note = Some(why.clone());
                self.fail(now_s, why, effects);
                return;
            }
            match goal_for(&action, &self.site, nav, &self.cfg) {
                Err(why) => {
                    self.status[i].note = Some(why.clone());
                    self.fail(now_s, why, effects);
                    return;
                }
                Ok(Some(kind)) => {
                    let id = self.next_goal_id;
                    self.next_goal_id += 1;
                    self.goal = Some((id, kind.clone()));
                    self.last_progress = (0.0, now_s);
                    effects.push(Effect::Goal { id, kind });
                    effects.push(Effect::Status);
                    return;
                }
                Ok(None) => {
                    match action {
                        Action::Capture => effects.push(Effect::Capture),
                        Action::Report => effects.push(Effect::Report),
                        _ => {}
                    }
                    self.complete(i, now_s);
                    i += 1;
                }
            }
        }
    }

    fn fail(&mut self, now_s: f64, reason: String, effects: &mut Vec<Effect>) {
        if let Some(i) = self.current {
            self.status[i].state = ActionState::Failed;
            self.status[i].finished_s = Some(now_s);
        }
        self.end(now_s, MissionState::Failed, reason, effects);
    }

    fn end(&mut self, now_s: f64, state: MissionState, reason: String, effects: &mut Vec<Effect>) {
        for s in &mut self.status {
            match s.state {
                ActionState::Pending => s.state = ActionState::Skipped,
                ActionState::Running => {
                    s.state = ActionState::Skipped;
                    s.finished_s = Some(now_s);
                }
                _ => {}
            }
        }
        self.mission = state;
        self.reason = Some(reason);
        self.goal = None;
        self.current = None;
        effects.push(Effect::Status);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::route::tests_support::paper_site;
    use aquachat_runtime::msg::Pose;
    use aquachat_runtime::plan::Target;

    const LIMITS: Limits = Limits {
        stall_s: 60.0,
        ready_timeout_s: 10.0,
    };

    fn executor(plan: Plan) -> Executor {
        Executor::new(
            plan,
            0.0,
            LIMITS,
            Arc::new(paper_site()),
            InspectionConfig::default(),
            1,
        )
    }

    fn feedback(goal_id: u64, state: GoalState, t: f64) -> ControlFeedback {
        ControlFeedback {
            stamp_s: t,
            goal_id,
            state,
            progress: 1.0,
            reference: Pose::default(),
            error_m: 0.0,
            on_path: false,
            tangent: [0.0; 3],
            message: None,
        }
    }

    #[test]
    fn runs_actions_in_order_and_completes() {
        let nav = NavState::default();
        let plan = Plan {
            actions: vec![
                Action::MoveTo {
                    target: Target::Base,
                },
                Action::Capture,
                Action::Report,
            ],
            ..Plan::default()
        };
        let mut ex = executor(plan);
        let mut fx = Vec::new();
        ex.tick(1.0, false, Some(&nav), &mut fx);
        assert!(fx.is_empty(), "waits for the vehicle");
        ex.tick(2.0, true, Some(&nav), &mut fx);
        assert!(matches!(fx[0], Effect::Goal { id: 1, .. }));
        fx.clear();
        ex.feedback(&feedback(1, GoalState::Succeeded, 30.0), &nav, &mut fx);
        assert_eq!(fx, vec![Effect::Capture, Effect::Report, Effect::Status]);
        let st = ex.status(30.0);
        assert_eq!(st.state, MissionState::Completed);
        assert!(st.actions.iter().all(|a| a.state == ActionState::Done));
        assert_eq!(st.actions[0].started_s, Some(2.0));
        assert_eq!(st.actions[0].finished_s, Some(30.0));
    }

    #[test]
    fn an_unmet_precondition_fails_the_mission() {
        let plan = Plan {
            actions: vec![Action::Capture, Action::Surface],
            ..Plan::default()
        };
        let mut ex = executor(plan);
        let mut fx = Vec::new();
        ex.tick(0.0, true, Some(&NavState::default()), &mut fx);
        let st = ex.status(0.0);
        assert_eq!(st.state, MissionState::Failed);
        assert!(st.reason.unwrap().contains("navigated"));
        assert_eq!(st.actions[0].state, ActionState::Failed);
        assert_eq!(st.actions[1].state, ActionState::Skipped);
    }

    #[test]
    fn a_stalled_action_fails_and_an_unready_vehicle_times_out() {
        let nav = NavState::default();
        let plan = || Plan {
            actions: vec![Action::MoveTo {
                target: Target::Base,
            }],
            ..Plan::default()
        };
        let mut fx = Vec::new();
        let mut ex = executor(plan());
        ex.tick(0.0, true, Some(&nav), &mut fx);
        ex.tick(61.0, true, Some(&nav), &mut fx);
        assert_eq!(ex.status(61.0).state, MissionState::Failed);
        let mut never_ready = executor(plan());
        never_ready.tick(11.0, false, None, &mut fx);
        assert!(
            never_ready
                .status(11.0)
                .reason
                .unwrap()
                .contains("not ready")
        );
    }
}

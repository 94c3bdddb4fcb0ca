//! Plan execution over the symbolic state: one action at a time, preconditions checked before
//! each, effects applied after, progress and stalls watched, replans spliced in. Pure logic:
//! the task manager actor feeds it messages and publishes what it returns.

use std::sync::Arc;

use aquachat_runtime::msg::{
    ActionState, ActionStatus, ControlFeedback, Coverage, GoalKind, GoalSource, GoalState,
    MissionState, MissionStatus, NavState,
};
use aquachat_runtime::plan::words::region_words;
use aquachat_runtime::plan::{Action, Plan, Region, SymbolicState, validate_safety};
use aquachat_runtime::site::Site;

use super::goals::{InspectionConfig, goal_for, held_short};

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
    /// An action failed and the mission waits for a replan.
    AskReplan {
        /// The failed action.
        action: usize,
        /// Why it failed.
        reason: String,
    },
}

/// The vehicle as the executor needs to know it at each tick.
#[derive(Debug, Clone, PartialEq)]
pub enum Readiness {
    /// Armed, linked, navigating: a mission may fly.
    Ready,
    /// Not yet (no status, no fresh navigation): a mission waits to start, and one flying
    /// goes on (its goal's progress is watched).
    Waiting(String),
    /// Not fit to fly a mission (link lost, disarmed, its own autopilot took over): a mission
    /// waits to start, and one flying stops.
    Unfit(String),
}

/// Time limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// An action whose progress has not moved for this long fails, s.
    pub stall_s: f64,
    /// Give up waiting for the vehicle to be ready after this long, s.
    pub ready_timeout_s: f64,
    /// After a failure, hold station and wait this long for a replan before the mission
    /// fails; `None`: a failure ends the mission at once.
    pub replan_wait_s: Option<f64>,
}

/// An inspection flown again for what it missed goes this much closer.
const CLOSER: f64 = 0.6;

/// And never closer than this to the site's minimum standoff, m.
const STANDOFF_MARGIN_M: f64 = 0.5;

/// Runs one plan (and the replans that continue it).
pub struct Executor {
    plan: Plan,
    status: Vec<ActionStatus>,
    state: SymbolicState,
    mission: MissionState,
    current: Option<usize>,
    next: usize,
    goal: Option<(u64, GoalKind)>,
    last_progress: (f64, f64),
    received_s: f64,
    reason: Option<String>,
    waiting_until_s: Option<f64>,
    limits: Limits,
    site: Arc<Site>,
    cfg: InspectionConfig,
    next_goal_id: u64,
    /// The last coverage of each pen, as perception reported it.
    coverage: std::collections::BTreeMap<String, Coverage>,
    /// Inspections (by index) flown again for what they missed, and how far off the net.
    reflown: Vec<(usize, f64)>,
}

fn pending_status(plan: &Plan) -> Vec<ActionStatus> {
    plan.actions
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
        .collect()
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
        Self {
            status: pending_status(&plan),
            plan,
            // A vehicle that cannot go to a place starts where its pilot put it.
            state: SymbolicState::for_vehicle(&site.vehicle),
            mission: MissionState::Running,
            current: None,
            next: 0,
            goal: None,
            last_progress: (0.0, now_s),
            received_s: now_s,
            reason: None,
            waiting_until_s: None,
            limits,
            site,
            cfg,
            next_goal_id: first_goal_id,
            coverage: Default::default(),
            reflown: Vec::new(),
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

    /// Called at every step with the vehicle's readiness and position: starts the next action
    /// once ready, fails the mission on a stall, an unready vehicle, or a replan that never
    /// came, and stops it when the vehicle is no longer fit to fly it.
    pub fn tick(
        &mut self,
        now_s: f64,
        ready: Readiness,
        nav: Option<&NavState>,
        effects: &mut Vec<Effect>,
    ) {
        if self.finished() {
            return;
        }
        if let (Readiness::Unfit(why), true) = (&ready, self.started()) {
            self.end(now_s, MissionState::Aborted, why.clone(), effects);
            return;
        }
        if let Some(until) = self.waiting_until_s {
            if now_s > until {
                let why = self
                    .reason
                    .clone()
                    .unwrap_or_else(|| "an action failed".into());
                self.end(
                    now_s,
                    MissionState::Failed,
                    format!("{why}; no replan came"),
                    effects,
                );
            }
            return;
        }
        match (self.current, nav) {
            (None, Some(nav)) if ready == Readiness::Ready => {
                self.advance(self.next, now_s, nav, effects)
            }
            (None, _) => {
                if now_s - self.received_s > self.limits.ready_timeout_s {
                    let why = match ready {
                        Readiness::Waiting(why) | Readiness::Unfit(why) => format!(": {why}"),
                        Readiness::Ready => String::new(),
                    };
                    self.fail(
                        now_s,
                        format!(
                            "the vehicle was not ready (armed, with navigation) within {:.0} s{why}",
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

    /// True once an action has started (before that, the mission waits for the vehicle).
    fn started(&self) -> bool {
        self.current.is_some() || self.next > 0 || self.waiting_until_s.is_some()
    }

    /// Controller feedback: finishes the running action when its goal succeeds, and stops
    /// the mission when a higher voice took the vehicle from it.
    pub fn feedback(&mut self, fb: &ControlFeedback, nav: &NavState, effects: &mut Vec<Effect>) {
        let (Some(i), Some((goal_id, _))) = (self.current, &self.goal) else {
            return;
        };
        if fb.goal_id != *goal_id || fb.source != GoalSource::Mission {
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
                if self.fly_again_for_what_was_missed(i, now_s, nav, effects) {
                    return;
                }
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
            // Not a failure of the plan (no replan helps): whoever holds the vehicle does so
            // until the operator decides.
            GoalState::Overridden => {
                let why = fb
                    .message
                    .clone()
                    .unwrap_or_else(|| "a higher voice took over the vehicle".into());
                self.end(now_s, MissionState::Aborted, why, effects);
            }
        }
    }

    /// What is left of a mission that stopped before its end: a new plan `id` of its actions
    /// from the first one not done (the one that was running starts again). `None` when it
    /// completed, or is still running.
    pub fn remaining(&self, id: u64) -> Option<Plan> {
        if !self.finished() || self.mission == MissionState::Completed {
            return None;
        }
        let open = self
            .status
            .iter()
            .position(|s| s.state != ActionState::Done)?;
        Some(Plan {
            id,
            command: self.plan.command.clone(),
            actions: self.plan.actions[open..].to_vec(),
            provenance: self.plan.provenance.clone(),
            continues: None,
            limits: self.plan.limits,
        })
    }

    /// Stops the mission before the end (a new plan, the operator).
    pub fn abort(&mut self, now_s: f64, reason: &str, effects: &mut Vec<Effect>) {
        if self.finished() {
            return;
        }
        self.end(now_s, MissionState::Aborted, reason.to_string(), effects);
    }

    /// Takes over a replan of this mission (see [`aquachat_runtime::plan::Continuation`]):
    /// the done actions must be the same; if the running action is unchanged it keeps
    /// running, otherwise the replan's action at `from_action` starts now.
    pub fn continue_with(
        &mut self,
        plan: Plan,
        now_s: f64,
        nav: Option<&NavState>,
        effects: &mut Vec<Effect>,
    ) -> Result<(), String> {
        let Some(c) = plan.continues else {
            return Err("not a replan".into());
        };
        if c.plan_id != self.plan.id {
            return Err(format!(
                "it continues plan {} but plan {} is running",
                c.plan_id, self.plan.id
            ));
        }
        if self.finished() {
            return Err(format!("plan {} has ended", self.plan.id));
        }
        // The operator's limits bind the whole mission: a replan may not drop or widen them.
        if plan.limits != self.plan.limits {
            return Err(format!(
                "it changes the operator's depth limits (\"{}\" to \"{}\")",
                self.plan.limits.describe(),
                plan.limits.describe()
            ));
        }
        if let Some(issue) = validate_safety(&plan, &self.site).first() {
            return Err(format!("it is not safe to fly: {issue}"));
        }
        let open = self.current.unwrap_or(self.next);
        if c.from_action != open {
            return Err(format!(
                "it resumes at action {} but action {open} is the first not done",
                c.from_action
            ));
        }
        if plan.actions.get(..open) != self.plan.actions.get(..open) {
            return Err("it changes actions already done".into());
        }
        let keep = self.waiting_until_s.is_none()
            && self.current == Some(open)
            && plan.actions.get(open) == self.plan.actions.get(open);
        let mut status = pending_status(&plan);
        let kept = if keep { open + 1 } else { open };
        for (new, old) in status.iter_mut().zip(&self.status).take(kept) {
            *new = old.clone();
        }
        self.plan = plan;
        self.status = status;
        self.waiting_until_s = None;
        self.reason = None;
        if keep {
            effects.push(Effect::Status);
            return Ok(());
        }
        self.goal = None;
        self.current = None;
        self.next = open;
        match nav {
            Some(nav) => self.advance(open, now_s, nav, effects),
            None => effects.push(Effect::Status),
        }
        Ok(())
    }

    /// Perception's latest coverage of a pen (perception's map, cumulative over the run).
    pub fn coverage(&mut self, c: Coverage) {
        self.coverage.insert(c.pen.clone(), c);
    }

    /// The share of an inspection's region seen, when perception keeps a grid of the pen.
    fn region_seen(&self, region: &Region, nav: &NavState) -> Option<(f64, String)> {
        let pen = self.site.pen_for(region, Some(&nav.position))?;
        let grid = self.coverage.get(pen.id())?.grid.as_ref()?;
        let seen = grid.region_fraction(pen, region)?;
        Some((seen, pen.id().to_string()))
    }

    /// An inspection `i` just flown that saw less of its region than `min_coverage`: the
    /// first time, flown again closer (true: it runs on); the second time, or when it
    /// cannot get closer, it ends saying how much was seen (false: it is done).
    fn fly_again_for_what_was_missed(
        &mut self,
        i: usize,
        now_s: f64,
        nav: &NavState,
        effects: &mut Vec<Effect>,
    ) -> bool {
        let Action::Inspect {
            region, standoff_m, ..
        } = &self.plan.actions[i]
        else {
            return false;
        };
        let Some((seen, pen)) = self.region_seen(region, nav) else {
            return false;
        };
        // The pen is named once, at the end.
        let unnamed = Region {
            cage: None,
            ..region.clone()
        };
        let what = format!(
            "{:.0}% of {} on {pen}",
            seen * 100.0,
            region_words(&unnamed)
        );
        let flown_again = self.reflown.iter().find(|(a, _)| *a == i).map(|(_, s)| *s);
        if seen >= self.cfg.min_coverage {
            if let Some(closer) = flown_again {
                self.status[i].note = Some(format!(
                    "saw {what}, flown a second time {closer:.1} m off the net: from {standoff_m:.1} m the camera could not make out the mesh"
                ));
            }
            return false;
        }
        let closer = (standoff_m * CLOSER).max(self.site.limits.min_standoff_m + STANDOFF_MARGIN_M);
        if flown_again.is_none() && closer < standoff_m - 0.2 {
            let mut again = self.plan.actions[i].clone();
            if let Action::Inspect { standoff_m, .. } = &mut again {
                *standoff_m = closer;
            }
            if let Ok(Some(kind)) = goal_for(&again, &self.site, nav, &self.cfg, &self.plan.limits)
            {
                self.reflown.push((i, closer));
                self.status[i].note = Some(format!(
                    "saw {what}: flying it again {closer:.1} m off the net (was {standoff_m:.1} m) to see the rest"
                ));
                let id = self.next_goal_id;
                self.next_goal_id += 1;
                self.goal = Some((id, kind.clone()));
                self.last_progress = (0.0, now_s);
                effects.push(Effect::Goal { id, kind });
                effects.push(Effect::Status);
                return true;
            }
        }
        let again = flown_again
            .map(|s| format!(", flown twice, the second time {s:.1} m off"))
            .unwrap_or_default();
        self.status[i].note = Some(format!(
            "saw only {what}{again}: the camera could not make out the rest of the mesh (the water too murky, or the net too far)"
        ));
        false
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
            self.next = i;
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
            match goal_for(&action, &self.site, nav, &self.cfg, &self.plan.limits) {
                Err(why) => {
                    self.status[i].note = Some(why.clone());
                    self.fail(now_s, why, effects);
                    return;
                }
                Ok(Some(kind)) => {
                    if let Some(note) = held_short(&action, &kind) {
                        self.status[i].note = Some(note);
                    }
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
        match (self.limits.replan_wait_s, self.current) {
            (Some(wait), Some(i)) if self.waiting_until_s.is_none() => {
                // Hold station, and give the replanner a chance to save the mission.
                self.goal = None;
                self.reason = Some(reason.clone());
                self.waiting_until_s = Some(now_s + wait);
                let id = self.next_goal_id;
                self.next_goal_id += 1;
                effects.push(Effect::Goal {
                    id,
                    kind: GoalKind::Hold { duration_s: None },
                });
                effects.push(Effect::AskReplan { action: i, reason });
                effects.push(Effect::Status);
            }
            _ => self.end(now_s, MissionState::Failed, reason, effects),
        }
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
        self.waiting_until_s = None;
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
        replan_wait_s: None,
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
            source: GoalSource::Mission,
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
    fn what_remains_of_a_stopped_mission_starts_at_its_first_action_not_done() {
        let plan = Plan {
            id: 3,
            actions: vec![
                Action::MoveTo {
                    target: aquachat_runtime::plan::Target::Base,
                },
                inspect(),
                Action::Report,
            ],
            ..Plan::default()
        };
        let mut ex = executor(plan.clone());
        let mut effects = Vec::new();
        assert_eq!(ex.remaining(4), None, "still running");
        ex.status[0].state = ActionState::Done;
        ex.status[1].state = ActionState::Running;
        ex.abort(5.0, "link lost", &mut effects);
        let rest = ex.remaining(4).expect("aborted with work left");
        assert_eq!(rest.id, 4);
        assert_eq!(rest.actions, plan.actions[1..].to_vec());
        assert_eq!(rest.continues, None);
        let mut done = executor(plan);
        done.end(1.0, MissionState::Completed, String::new(), &mut effects);
        assert_eq!(
            done.remaining(4),
            None,
            "nothing left of a completed mission"
        );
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
        ex.tick(
            1.0,
            Readiness::Waiting("no navigation yet".into()),
            Some(&nav),
            &mut fx,
        );
        assert!(fx.is_empty(), "waits for the vehicle");
        ex.tick(2.0, Readiness::Ready, Some(&nav), &mut fx);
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
    fn an_inspection_that_missed_its_region_flies_again_closer_then_says_how_much_it_saw() {
        use aquachat_runtime::msg::CoverageGrid;
        use aquachat_runtime::plan::{Face, Region};
        let nav = NavState::default();
        let east = Action::Inspect {
            region: Region {
                face: Face::East,
                ..Region::all()
            },
            pattern: aquachat_runtime::plan::Pattern::Auto,
            standoff_m: 2.0,
            detail: aquachat_runtime::plan::Detail::Normal,
            capture_every_m: None,
        };
        let plan = Plan {
            actions: vec![
                Action::MoveTo {
                    target: Target::Cage {
                        id: "cage-1".into(),
                    },
                },
                east,
            ],
            ..Plan::default()
        };
        let seen = |all: bool| Coverage {
            stamp_s: 1.0,
            pen: "cage-1".into(),
            fraction: if all { 1.0 } else { 0.0 },
            grid: Some(CoverageGrid {
                columns: 36,
                rows: 10,
                seen: vec![all; 360],
            }),
        };
        let mut ex = executor(plan.clone());
        let mut fx = Vec::new();
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        ex.feedback(&feedback(1, GoalState::Succeeded, 20.0), &nav, &mut fx);
        ex.coverage(seen(false));
        fx.clear();
        ex.feedback(&feedback(2, GoalState::Succeeded, 80.0), &nav, &mut fx);
        let again = fx.iter().find_map(|e| match e {
            Effect::Goal { id: 3, kind } => Some(kind),
            _ => None,
        });
        let Some(GoalKind::Follow { trajectory, .. }) = again else {
            panic!("flown again: {fx:?}");
        };
        let aquachat_runtime::msg::Trajectory::ArcSweep { radius_m, .. } = trajectory else {
            panic!("{trajectory:?}");
        };
        assert!(
            (radius_m - (2.5 + 1.2)).abs() < 1e-9,
            "1.2 m off: {radius_m}"
        );
        let st = ex.status(80.0);
        assert_eq!(st.actions[1].state, ActionState::Running);
        let note = st.actions[1].note.clone().unwrap_or_default();
        assert!(
            note.contains(
                "saw 0% of the east face on cage-1: flying it again 1.2 m off the net (was 2.0 m)"
            ),
            "{note}"
        );
        // Still nothing: done, and it says so.
        ex.feedback(&feedback(3, GoalState::Succeeded, 140.0), &nav, &mut fx);
        let st = ex.status(140.0);
        assert_eq!(st.state, MissionState::Completed);
        let note = st.actions[1].note.clone().unwrap_or_default();
        assert!(
            note.starts_with(
                "saw only 0% of the east face on cage-1, flown twice, the second time 1.2 m off: the camera could not make out"
            ),
            "{note}"
        );
        // Seen on the second pass: done, and the note says how.
        let mut ex = executor(plan.clone());
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        ex.feedback(&feedback(1, GoalState::Succeeded, 20.0), &nav, &mut fx);
        ex.coverage(seen(false));
        ex.feedback(&feedback(2, GoalState::Succeeded, 80.0), &nav, &mut fx);
        ex.coverage(seen(true));
        ex.feedback(&feedback(3, GoalState::Succeeded, 140.0), &nav, &mut fx);
        let st = ex.status(140.0);
        assert_eq!(st.state, MissionState::Completed);
        assert_eq!(
            st.actions[1].note.as_deref(),
            Some(
                "saw 100% of the east face on cage-1, flown a second time 1.2 m off the net: from 2.0 m the camera could not make out the mesh"
            )
        );
        // Seen all of it: done at once, nothing to say.
        let mut ex = executor(plan);
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        ex.feedback(&feedback(1, GoalState::Succeeded, 20.0), &nav, &mut fx);
        ex.coverage(seen(true));
        ex.feedback(&feedback(2, GoalState::Succeeded, 80.0), &nav, &mut fx);
        let st = ex.status(80.0);
        assert_eq!(st.state, MissionState::Completed);
        assert_eq!(st.actions[1].note, None);
    }

    #[test]
    fn an_unmet_precondition_fails_the_mission() {
        let plan = Plan {
            actions: vec![Action::Capture, Action::Surface],
            ..Plan::default()
        };
        let mut ex = executor(plan);
        let mut fx = Vec::new();
        ex.tick(0.0, Readiness::Ready, Some(&NavState::default()), &mut fx);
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
        ex.tick(0.0, Readiness::Ready, Some(&nav), &mut fx);
        ex.tick(61.0, Readiness::Ready, Some(&nav), &mut fx);
        assert_eq!(ex.status(61.0).state, MissionState::Failed);
        let mut never_ready = executor(plan());
        never_ready.tick(
            11.0,
            Readiness::Waiting("no navigation yet".into()),
            None,
            &mut fx,
        );
        assert!(
            never_ready
                .status(11.0)
                .reason
                .unwrap()
                .contains("not ready")
        );
    }

    fn inspect() -> Action {
        Action::Inspect {
            region: aquachat_runtime::plan::Region::all(),
            pattern: aquachat_runtime::plan::Pattern::Helix,
            standoff_m: 2.0,
            detail: aquachat_runtime::plan::Detail::Normal,
            capture_every_m: None,
        }
    }

    fn replan(old: &Plan, actions: Vec<Action>, from_action: usize) -> Plan {
        Plan {
            id: old.id + 1,
            actions,
            continues: Some(aquachat_runtime::plan::Continuation {
                plan_id: old.id,
                from_action,
            }),
            ..Plan::default()
        }
    }

    #[test]
    fn a_replan_after_the_running_action_keeps_it_running() {
        let nav = NavState::default();
        let plan = Plan {
            id: 3,
            actions: vec![inspect(), Action::Report],
            ..Plan::default()
        };
        let mut ex = executor(plan.clone());
        let mut fx = Vec::new();
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        fx.clear();
        // A close-up inserted after the inspection.
        let new = replan(
            &plan,
            vec![
                inspect(),
                Action::MoveTo {
                    target: Target::Base,
                },
                Action::Capture,
                Action::Report,
            ],
            0,
        );
        ex.continue_with(new, 5.0, Some(&nav), &mut fx).unwrap();
        assert_eq!(
            fx,
            vec![Effect::Status],
            "no new goal: the inspection goes on"
        );
        let st = ex.status(5.0);
        assert_eq!(st.plan_id, 4);
        assert_eq!(st.actions[0].state, ActionState::Running);
        assert_eq!(st.actions.len(), 4);
        fx.clear();
        ex.feedback(&feedback(1, GoalState::Succeeded, 50.0), &nav, &mut fx);
        assert!(
            matches!(
                fx[0],
                Effect::Goal {
                    id: 2,
                    kind: GoalKind::MoveTo { .. }
                }
            ),
            "{fx:?}"
        );
    }

    #[test]
    fn a_replan_that_changes_the_running_action_starts_it_at_once() {
        let nav = NavState::default();
        let plan = Plan {
            id: 3,
            actions: vec![inspect(), Action::Report],
            ..Plan::default()
        };
        let mut ex = executor(plan.clone());
        let mut fx = Vec::new();
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        fx.clear();
        let new = replan(&plan, vec![Action::Surface], 0);
        ex.continue_with(new, 5.0, Some(&nav), &mut fx).unwrap();
        assert!(
            matches!(
                fx[0],
                Effect::Goal {
                    kind: GoalKind::Surface,
                    ..
                }
            ),
            "{fx:?}"
        );
        // A replan that rewrites history, or continues another plan, is refused.
        let mut bad = replan(&plan, vec![Action::Surface], 1);
        bad.continues = Some(aquachat_runtime::plan::Continuation {
            plan_id: 9,
            from_action: 0,
        });
        assert!(ex.continue_with(bad, 6.0, Some(&nav), &mut fx).is_err());
    }

    #[test]
    fn a_replan_may_neither_drop_the_operators_limits_nor_break_them() {
        let nav = NavState::default();
        let top = Action::Inspect {
            region: aquachat_runtime::plan::Region {
                band: aquachat_runtime::plan::Band::Top,
                ..aquachat_runtime::plan::Region::all()
            },
            pattern: aquachat_runtime::plan::Pattern::Auto,
            standoff_m: 2.0,
            detail: aquachat_runtime::plan::Detail::Normal,
            capture_every_m: None,
        };
        let plan = Plan {
            id: 3,
            actions: vec![top.clone(), Action::Report],
            limits: aquachat_runtime::plan::OperatorLimits {
                max_depth_m: Some(2.0),
                min_depth_m: None,
            },
            ..Plan::default()
        };
        let mut ex = executor(plan.clone());
        let mut fx = Vec::new();
        ex.tick(1.0, Readiness::Ready, Some(&nav), &mut fx);
        // The same actions without the limit, then with it but the whole net.
        let dropped = replan(&plan, vec![top.clone(), Action::Report], 0);
        let why = ex
            .continue_with(dropped, 5.0, Some(&nav), &mut fx)
            .unwrap_err();
        assert!(why.contains("depth limits"), "{why}");
        let mut deeper = replan(&plan, vec![top.clone(), inspect(), Action::Report], 0);
        deeper.limits = plan.limits;
        let why = ex
            .continue_with(deeper, 5.0, Some(&nav), &mut fx)
            .unwrap_err();
        assert!(why.contains("stay above 2 m"), "{why}");
        let mut fine = replan(&plan, vec![top, Action::Capture, Action::Report], 0);
        fine.limits = plan.limits;
        ex.continue_with(fine, 5.0, Some(&nav), &mut fx).unwrap();
        assert_eq!(ex.status(5.0).plan_id, 4);
    }

    #[test]
    fn a_failure_waits_for_a_replan_then_fails_without_one() {
        let nav = NavState::default();
        let plan = Plan {
            id: 1,
            actions: vec![inspect(), Action::Report],
            ..Plan::default()
        };
        let limits = Limits {
            replan_wait_s: Some(5.0),
            ..LIMITS
        };
        let mut ex = Executor::new(
            plan.clone(),
            0.0,
            limits,
            Arc::new(paper_site()),
            InspectionConfig::default(),
            1,
        );
        let mut fx = Vec::new();
        ex.tick(0.0, Readiness::Ready, Some(&nav), &mut fx);
        fx.clear();
        ex.feedback(
            &ControlFeedback {
                state: GoalState::Failed,
                message: Some("obstacle".into()),
                ..feedback(1, GoalState::Failed, 10.0)
            },
            &nav,
            &mut fx,
        );
        assert!(
            fx.iter()
                .any(|e| matches!(e, Effect::AskReplan { action: 0, .. })),
            "{fx:?}"
        );
        assert!(fx.iter().any(|e| matches!(
            e,
            Effect::Goal {
                kind: GoalKind::Hold { .. },
                ..
            }
        )));
        assert_eq!(ex.status(10.0).state, MissionState::Running);
        // A replan that skips the failed inspection saves the mission ...
        let mut saved = Executor::new(
            plan.clone(),
            0.0,
            limits,
            Arc::new(paper_site()),
            InspectionConfig::default(),
            1,
        );
        saved.tick(0.0, Readiness::Ready, Some(&nav), &mut fx);
        saved.feedback(
            &ControlFeedback {
                message: None,
                ..feedback(1, GoalState::Failed, 10.0)
            },
            &nav,
            &mut fx,
        );
        saved
            .continue_with(
                replan(&plan, vec![Action::Surface], 0),
                11.0,
                Some(&nav),
                &mut fx,
            )
            .unwrap();
        assert_eq!(saved.status(11.0).state, MissionState::Running);
        // ... and without one the mission fails after the wait.
        ex.tick(16.0, Readiness::Ready, Some(&nav), &mut fx);
        let st = ex.status(16.0);
        assert_eq!(st.state, MissionState::Failed);
        assert!(st.reason.unwrap().contains("no replan came"));
    }
}

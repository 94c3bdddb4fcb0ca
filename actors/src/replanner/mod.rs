//! The replanner actor: reacts to `mission/event` by changing the rest of the running plan
//! (see [`rules`]), and publishes the replan on `mission/plan` as a continuation the task
//! manager splices in. With an LLM configured it asks the model first, giving it the state,
//! the event and the plan so far; the model's answer is validated like any plan, and the rules
//! decide when the model fails.

pub mod rules;

use std::sync::Arc;

use aquachat_runtime::msg::{MissionStatus, NavState};
use aquachat_runtime::plan::{Plan, Provenance};
use aquachat_runtime::topics::{MISSION_EVENT, MISSION_PLAN, MISSION_STATUS, NAV_STATE};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, Site, async_trait,
};
use serde::Deserialize;

use crate::planner::backend::{PlanBackend, PlanRequest, PlanState};
use crate::planner::llm::LlmPlanner;
use crate::planner::llm_backend;
use crate::planner::prompt::{DEFAULT_TEMPLATE, Prompt};
use rules::{Memory, MissionView, Replan, RulesConfig, assemble, decide};

/// `[replanner]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReplannerConfig {
    /// The rules' settings.
    pub rules: RulesConfig,
    /// Ask this LLM backend (settings in `[llm.<kind>]`) before the rules.
    pub llm: Option<String>,
    /// Repairs of a failing LLM replan.
    pub max_repairs: u32,
}

/// Replans get ids far above the planner's, so both can count on their own.
const REPLAN_IDS: u64 = 1 << 32;

/// The replanner actor.
pub struct Replanner {
    cfg: ReplannerConfig,
    llm: Option<LlmPlanner>,
}

impl Replanner {
    /// Registry factory: reads `[replanner]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: ReplannerConfig = init.config.extract()?;
        if cfg.rules.camera_vfov_deg.is_some() {
            return Err(init.config.error("rules.camera_vfov_deg", "moved: the camera is described once, in [vehicle.camera] (hfov_deg, vfov_deg, width_px, height_px)"));
        }
        let llm = match &cfg.llm {
            None => None,
            Some(kind) => Some(LlmPlanner::new(
                llm_backend(
                    kind,
                    &init.config.sub("llm"),
                    init.registry,
                    init.deployment,
                    init.clock,
                )?,
                Prompt::new(DEFAULT_TEMPLATE),
                cfg.max_repairs,
                cfg.rules
                    .closeup_standoff_m
                    .max(init.site.limits.min_standoff_m),
            )),
        };
        Ok(Box::new(Replanner { cfg, llm }))
    }

    async fn ask_model(
        &self,
        event_text: &str,
        view: &MissionView<'_>,
        site: &Site,
    ) -> Option<Replan> {
        let llm = self.llm.as_ref()?;
        let open = view.open();
        let done = view.plan.actions[..open].to_vec();
        let mission = format!(
            "Mission in progress. The plan: {}. Actions done: {}. {}",
            serde_json::to_string(&view.plan.actions).unwrap_or_default(),
            open,
            match view.status.current {
                Some(i) => format!(
                    "Action {} (`{}`) is running.",
                    i + 1,
                    view.plan.actions[i].name()
                ),
                None => "No action is running.".to_string(),
            }
        );
        let request = PlanRequest {
            command: &format!(
                "Event: {event_text}. Replan the rest of the mission: answer with the actions from the first one not done (action {}) on.",
                open + 1
            ),
            site,
            state: PlanState {
                vehicle: view.vehicle.copied(),
                mission: Some(mission),
            },
            prefix: done,
            limits: view.plan.limits,
        };
        match llm.propose(&request).await {
            Ok(p) => Some(Replan {
                actions: p.actions,
                from_action: open,
                why: format!("{event_text}: replanned by the model"),
            }),
            Err(e) => {
                tracing::warn!(error = %e, "no replan from the model; the rules decide");
                None
            }
        }
    }
}

#[async_trait]
impl Actor for Replanner {
    fn ports(&self) -> Ports {
        Ports::new()
            .optional_input(&MISSION_EVENT)
            .input(&MISSION_PLAN)
            .input(&MISSION_STATUS)
            .optional_input(&NAV_STATE)
            .output(&MISSION_PLAN)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut events = ctx.subscribe(&MISSION_EVENT)?;
        let mut plans = ctx.subscribe(&MISSION_PLAN)?;
        let mut statuses = ctx.subscribe(&MISSION_STATUS)?;
        let mut nav = ctx.sample(&NAV_STATE)?;
        let out = ctx.publisher(&MISSION_PLAN)?;
        let site: Arc<Site> = ctx.site().clone();
        let mut plan: Option<Plan> = None;
        // Plans heard but not yet taken by the task manager, which may refuse one: a plan is
        // the mission's once a status names it.
        let mut pending: Vec<Plan> = Vec::new();
        let mut status: Option<MissionStatus> = None;
        let mut vehicle: Option<NavState> = None;
        let mut memory = Memory::default();
        let mut next_id = REPLAN_IDS;
        loop {
            tokio::select! {
                biased;
                p = plans.recv() => {
                    let Some(p) = p else { break };
                    if pending.iter().any(|q| q.id == p.id) {
                        continue;
                    }
                    if pending.len() >= 8 {
                        pending.remove(0);
                    }
                    pending.push(p);
                }
                s = statuses.recv() => {
                    let Some(s) = s else { break };
                    if plan.as_ref().map(|p| p.id) != Some(s.plan_id)
                        && let Some(k) = pending.iter().position(|p| p.id == s.plan_id)
                    {
                        let p = pending.remove(k);
                        if p.continues.is_none() {
                            memory = Memory::default();
                        }
                        plan = Some(p);
                    }
                    status = Some(s);
                }
                e = events.recv() => {
                    let Some(e) = e else { break };
                    if let Some(n) = nav.try_latest() {
                        vehicle = Some(n);
                    }
                    let (Some(p), Some(s)) = (plan.as_ref(), status.as_ref()) else { continue };
                    if s.plan_id != p.id {
                        continue;
                    }
                    let view = MissionView { plan: p, status: s, vehicle: vehicle.as_ref() };
                    let event_text = format!("{:?}", e.kind);
                    let replan = match self.ask_model(&event_text, &view, &site).await {
                        Some(r) => Some(r),
                        None => decide(&e, &view, &site, &self.cfg.rules, &mut memory),
                    };
                    let Some(replan) = replan else { continue };
                    match assemble(&view, &replan, next_id, &site) {
                        Ok(mut new) => {
                            next_id += 1;
                            new.provenance = Some(Provenance {
                                backend: if self.llm.is_some() && replan.why.ends_with("model") { "replanner+llm" } else { "replanner" }.into(),
                                confidence: 1.0,
                                note: Some(replan.why.clone()),
                                ..Provenance::default()
                            });
                            tracing::info!(plan = new.id, why = %replan.why, "replan");
                            // Ours too only once the task manager takes it.
                            if !pending.iter().any(|p| p.id == new.id) {
                                pending.push(new.clone());
                            }
                            out.publish(new);
                        }
                        Err(why) => tracing::warn!(%why, "the replan does not validate; the plan stands"),
                    }
                }
            }
        }
        Ok(())
    }
}

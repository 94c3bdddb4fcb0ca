//! The planner actor: `mission/command` in, `mission/plan` or `mission/rejected` out.
//!
//! [`Planner`] is the algorithm (also used by `aquachat plan`): it asks its backend for a
//! proposal, validates it against the site and the plan domain, and stamps provenance. The
//! actor only feeds it commands and publishes what it returns.

pub mod backend;
pub mod offline;

use std::sync::Arc;
use std::time::Instant;

use aquachat_runtime::msg::{OperatorCommand, Rejection};
use aquachat_runtime::plan::{Plan, Provenance, validate};
use aquachat_runtime::site::Site;
use aquachat_runtime::topics::{MISSION_COMMAND, MISSION_PLAN, MISSION_REJECTED};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, ConfigSection, Context, Ports, async_trait,
};
use serde::Deserialize;

use backend::{PlanBackend, PlanFailure, PlanRequest};
use offline::{OfflineConfig, OfflinePlanner};

/// `[planner]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerConfig {
    /// Which backend plans.
    pub backend: BackendKind,
    /// Settings of the offline planner.
    pub offline: OfflineConfig,
}

/// Planner backends.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BackendKind {
    /// The embedded semantic parser: no network, under a millisecond.
    #[default]
    Offline,
}

/// Turns commands into validated plans.
pub struct Planner {
    backend: Box<dyn PlanBackend>,
    site: Arc<Site>,
}

struct Offline(OfflinePlanner);

#[async_trait]
impl PlanBackend for Offline {
    fn name(&self) -> &str {
        "offline"
    }

    async fn propose(&self, request: &PlanRequest<'_>) -> Result<backend::Proposal, PlanFailure> {
        match self.0.plan(request.command) {
            Ok(draft) => Ok(backend::Proposal {
                actions: draft.actions,
                confidence: draft.confidence,
                explain: draft.explain,
                model: None,
                repairs: 0,
            }),
            Err(refusal) => Err(PlanFailure::Refused(refusal.reason)),
        }
    }
}

impl Planner {
    /// A planner from a `[planner]` section.
    pub fn from_config(config: &ConfigSection, site: Arc<Site>) -> Result<Self, ConfigError> {
        let cfg: PlannerConfig = config.extract()?;
        let backend: Box<dyn PlanBackend> = match cfg.backend {
            BackendKind::Offline => {
                Box::new(Offline(OfflinePlanner::new(site.clone(), cfg.offline)))
            }
        };
        Ok(Self { backend, site })
    }

    /// A planner around any backend (tests, plugins).
    pub fn with_backend(backend: Box<dyn PlanBackend>, site: Arc<Site>) -> Self {
        Self { backend, site }
    }

    /// Plans `command`. The plan is validated; a refusal carries a reason for the operator.
    pub async fn plan(&self, command: &str, id: u64) -> Result<Plan, PlanFailure> {
        let started = Instant::now();
        let request = PlanRequest {
            command,
            site: &self.site,
        };
        let proposal = self.backend.propose(&request).await?;
        let mut plan = Plan {
            actions: proposal.actions,
            id,
            command: Some(command.to_string()),
            provenance: None,
            continues: None,
        };
        let issues = validate(&plan, &self.site);
        if !issues.is_empty() {
            let reasons: Vec<String> = issues.iter().map(ToString::to_string).collect();
            return Err(PlanFailure::Refused(format!(
                "the plan for this command is not safe to fly: {}",
                reasons.join("; ")
            )));
        }
        plan.provenance = Some(Provenance {
            backend: self.backend.name().to_string(),
            model: proposal.model,
            latency_ms: started.elapsed().as_secs_f64() * 1e3,
            confidence: proposal.confidence,
            repairs: proposal.repairs,
            tokens: None,
            note: None,
            explain: proposal.explain,
        });
        Ok(plan)
    }
}

/// The planner actor.
pub struct PlannerActor {
    planner: Planner,
}

impl PlannerActor {
    /// Registry factory: reads `[planner]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        Ok(Box::new(PlannerActor {
            planner: Planner::from_config(&init.config, init.site.clone())?,
        }))
    }
}

#[async_trait]
impl Actor for PlannerActor {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&MISSION_COMMAND)
            .output(&MISSION_PLAN)
            .output(&MISSION_REJECTED)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut commands = ctx.subscribe(&MISSION_COMMAND)?;
        let plans = ctx.publisher(&MISSION_PLAN)?;
        let rejections = ctx.publisher(&MISSION_REJECTED)?;
        let mut next_id = 1;
        while let Some(OperatorCommand { id, text, .. }) = commands.recv().await {
            match self.planner.plan(&text, next_id).await {
                Ok(plan) => {
                    tracing::info!(plan = plan.id, actions = plan.actions.len(), "planned");
                    next_id += 1;
                    plans.publish(plan);
                }
                Err(failure) => {
                    tracing::info!(reason = %failure, "command refused");
                    rejections.publish(Rejection {
                        stamp_s: ctx.now_s(),
                        command_id: id,
                        command: text,
                        reason: failure.to_string(),
                    });
                }
            }
        }
        Ok(())
    }
}

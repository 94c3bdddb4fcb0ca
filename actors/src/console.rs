//! The console actor: the operator's end of `mission/command`. Given a command in its config
//! (what `aquachat run --command` sets), it sends it once every actor has started; given a
//! plan (`aquachat run --plan`, and `aquachat eval` to fly what a planner proposed), it sends
//! the plan straight to the task manager instead.
//!
//! It watches what the operator watches: the mission's status and summary and the vehicle's
//! navigation (the command line's progress lines read them). Declared as its inputs, they
//! cross to the console's host when the vehicle runs elsewhere.

use aquachat_runtime::msg::{ControlOrder, MissionControl, OperatorCommand};
use aquachat_runtime::plan::Plan;
use aquachat_runtime::topics::{
    MISSION_COMMAND, MISSION_CONTROL, MISSION_PLAN, MISSION_STATUS, MISSION_SUMMARY, NAV_STATE,
};
use aquachat_runtime::{Actor, ActorError, ActorInit, ConfigError, Context, Ports, async_trait};
use serde::Deserialize;

/// `[console]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ConsoleConfig {
    /// A command to send at start.
    pub command: Option<String>,
    /// A plan to send at start, bypassing the planner. The task manager checks it against the
    /// site and its own limits before anything moves, and checks each action's preconditions
    /// as it goes.
    pub plan: Option<Plan>,
    /// Order the task manager at start to go on with the mission that was stopped (by the
    /// link failsafe, say) from its first action not done.
    pub resume: bool,
}

/// The console actor.
pub struct Console {
    cfg: ConsoleConfig,
}

impl Console {
    /// Registry factory: reads `[console]`.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        Ok(Box::new(Console {
            cfg: init.config.extract()?,
        }))
    }
}

#[async_trait]
impl Actor for Console {
    fn ports(&self) -> Ports {
        let ports = Ports::new()
            .output(&MISSION_COMMAND)
            .optional_input(&MISSION_STATUS)
            .optional_input(&MISSION_SUMMARY)
            .optional_input(&NAV_STATE);
        // Operator orders (abort, resume) start here, from `--resume` or `aquachat chat`, so
        // they reach the task manager wherever it runs.
        let ports = ports.output(&MISSION_CONTROL);
        if self.cfg.plan.is_some() {
            ports.output(&MISSION_PLAN)
        } else {
            ports
        }
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let out = ctx.publisher(&MISSION_COMMAND)?;
        if let Some(text) = self.cfg.command.take() {
            tracing::info!(%text, "operator command");
            out.publish(OperatorCommand {
                stamp_s: ctx.now_s(),
                id: 1,
                text,
            });
        }
        if let Some(plan) = self.cfg.plan.take() {
            tracing::info!(
                plan = plan.id,
                actions = plan.actions.len(),
                "operator plan"
            );
            ctx.publisher(&MISSION_PLAN)?.publish(plan);
        }
        if self.cfg.resume {
            tracing::info!("operator: resume the stopped mission");
            ctx.publisher(&MISSION_CONTROL)?.publish(MissionControl {
                stamp_s: ctx.now_s(),
                order: ControlOrder::Resume,
            });
        }
        let mut statuses = ctx.subscribe(&MISSION_STATUS)?;
        while let Some(st) = statuses.recv().await {
            tracing::debug!(plan = st.plan_id, state = ?st.state, "mission status");
        }
        Ok(())
    }
}

//! The console actor: the operator's end of `mission/command`. Given a command in its config
//! (what `aquachat run --command` sets), it sends it once every actor has started.

use aquachat_runtime::msg::OperatorCommand;
use aquachat_runtime::topics::MISSION_COMMAND;
use aquachat_runtime::{Actor, ActorError, ActorInit, ConfigError, Context, Ports, async_trait};
use serde::Deserialize;

/// `[console]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ConsoleConfig {
    /// A command to send at start.
    pub command: Option<String>,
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
        Ports::new().output(&MISSION_COMMAND)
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
        ctx.shutdown_requested().await;
        Ok(())
    }
}

//! The replay actor: a recording's messages back onto the bus, at the times they were first
//! published (on the lockstep clock as fast as the actors take them; on the wall clock at its
//! `factor`), so any actor, the Zenoh bridge and anything behind it see the past mission as
//! it happened.
//!
//! ```toml
//! [actors]
//! replay = { kind = "replay" }
//! monitor = { kind = "monitor" }
//!
//! [replay]
//! file = "recordings/inspection.mcap"
//! exclude = ["mission/summary"]     # topics an actor here makes again
//! ```
//!
//! Topics are typed by the standard vocabulary ([`aquachat_runtime::topics::standard`]); a
//! recorded topic of another type (a plugin's own) is left out, with a warning.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use aquachat_runtime::bus::{ErasedTopic, Origin};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, ConfigError, Context, Ports, TopicSpec, async_trait,
};
use serde::Deserialize;

use crate::recording::Recording;

/// The kind name deployment files use.
pub const KIND: &str = "replay";

/// What the kind does, for `aquachat` listings.
pub const ABOUT: &str = "publishes a recording (MCAP) back onto the bus, at its own pace";

/// Clock time between the last message and the end, s.
pub const LINGER_S: f64 = 1.0;

/// `[replay]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplayConfig {
    /// The recording.
    pub file: PathBuf,
    /// Topics not to publish.
    #[serde(default)]
    pub exclude: Vec<String>,
}

/// What a recording gives the bus: its messages of the topics that can be typed.
#[derive(Debug, Clone)]
pub struct ReplayPlan {
    /// The topics published, each once.
    pub topics: Vec<TopicSpec>,
    /// (time after the first message, s; index into `topics`; the JSON), in order.
    pub messages: Vec<(f64, usize, Vec<u8>)>,
    /// Recorded topics left out because no standard topic of that name and type exists.
    pub untyped: Vec<String>,
}

impl ReplayPlan {
    /// The plan for `recording`, without the `exclude`d topics.
    pub fn new(recording: &Recording, exclude: &[String]) -> Self {
        let standard = aquachat_runtime::topics::standard();
        let mut topics: Vec<TopicSpec> = Vec::new();
        let mut untyped: Vec<String> = Vec::new();
        let first = recording.messages.first().map_or(0, |m| m.log_ns);
        let mut messages = Vec::with_capacity(recording.messages.len());
        for m in &recording.messages {
            if exclude.contains(&m.topic) {
                continue;
            }
            let index = match topics.iter().position(|t| t.name == m.topic) {
                Some(i) => i,
                None => {
                    let typed = standard
                        .iter()
                        .find(|s| s.name == m.topic && s.type_name == m.type_name);
                    let Some(spec) = typed else {
                        if !untyped.contains(&m.topic) {
                            untyped.push(m.topic.clone());
                        }
                        continue;
                    };
                    topics.push(spec.clone());
                    topics.len() - 1
                }
            };
            let at_s = m.log_ns.saturating_sub(first) as f64 * 1e-9;
            messages.push((at_s, index, m.json.clone()));
        }
        Self {
            topics,
            messages,
            untyped,
        }
    }
}

/// The replay actor.
pub struct Replay {
    file: PathBuf,
    plan: ReplayPlan,
}

impl Replay {
    /// Registry factory: reads `[replay]` and the recording it names.
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        let cfg: ReplayConfig = init.config.extract()?;
        let recording =
            Recording::read(&cfg.file).map_err(|e| init.config.error("file", e.to_string()))?;
        if let Some(why) = &recording.truncated {
            tracing::warn!(
                "{} ends early (its recorder was stopped outright): replaying what it holds ({why})",
                cfg.file.display()
            );
        }
        Ok(Box::new(Replay {
            plan: ReplayPlan::new(&recording, &cfg.exclude),
            file: cfg.file,
        }))
    }
}

#[async_trait]
impl Actor for Replay {
    fn ports(&self) -> Ports {
        self.plan
            .topics
            .iter()
            .fold(Ports::new(), |p, t| p.output_spec(t.clone()))
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        for topic in &self.plan.untyped {
            tracing::warn!(
                "{}: `{topic}` is not a standard topic of its recorded type; not replayed",
                self.file.display()
            );
        }
        let outputs: Vec<Arc<dyn ErasedTopic>> = self
            .plan
            .topics
            .iter()
            .map(|t| ctx.json_output(&t.name))
            .collect::<Result<_, _>>()
            .map_err(|e| ActorError::msg(e.to_string()))?;
        let start_s = ctx.now_s();
        for (at_s, topic, json) in &self.plan.messages {
            let wait = start_s + at_s - ctx.now_s();
            if wait > 0.0 && !ctx.sleep(Duration::from_secs_f64(wait)).await {
                return Ok(());
            }
            if let Err(e) = outputs[*topic].publish_json(json, Origin::LOCAL) {
                tracing::warn!(
                    "{}: a `{}` message does not decode ({e}); skipped",
                    self.file.display(),
                    self.plan.topics[*topic].name
                );
            }
        }
        tracing::info!(
            "{}: replayed {} messages",
            self.file.display(),
            self.plan.messages.len()
        );
        // The actors that took the last messages have a moment to act on them before the
        // replay says it is done (`ActorFinished` on `system/events`).
        ctx.sleep(Duration::from_secs_f64(LINGER_S)).await;
        Ok(())
    }
}

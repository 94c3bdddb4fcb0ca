//! The planner actor: `mission/command` in, `mission/plan` or `mission/rejected` out.
//!
//! [`Planner`] is the algorithm (also used by `aquachat plan`): it asks its backend for a
//! proposal, validates it against the site and the plan domain, and stamps provenance. An LLM
//! backend's reply is repaired in a loop (see [`llm`]); when the model fails, the planner falls
//! back to the offline parser or refuses, as configured. Nothing unvalidated leaves it.

pub mod backend;
pub mod llm;
pub mod offline;
pub mod prompt;
#[cfg(test)]
mod tests;

use std::sync::Arc;
use std::time::Instant;

use aquachat_runtime::config::RelativePathBuf;
use aquachat_runtime::msg::{NavState, OperatorCommand, Rejection};
use aquachat_runtime::plan::{Plan, Provenance, validate};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::site::Site;
use aquachat_runtime::topics::{
    MISSION_COMMAND, MISSION_PLAN, MISSION_REJECTED, MISSION_STATUS, NAV_STATE,
};
use aquachat_runtime::{
    Actor, ActorError, ActorInit, Clock, ConfigError, ConfigSection, Context, Deployment, Ports,
    Registry, async_trait,
};
use serde::Deserialize;

use backend::{PlanBackend, PlanFailure, PlanRequest, PlanState, Proposal, Unsure};
use llm::LlmPlanner;
use offline::{OfflineConfig, OfflinePlanner};
use prompt::{DEFAULT_TEMPLATE, Prompt};

/// `[planner]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerConfig {
    /// `offline`, `hybrid` (offline first, the LLM when unsure), or an LLM backend kind
    /// (`openai`, `ollama`, `scripted` ...) whose settings are in `[llm.<kind>]`.
    pub backend: String,
    /// The LLM backend `hybrid` asks.
    pub llm: String,
    /// How often a failing LLM plan goes back to the model with its problems.
    pub max_repairs: u32,
    /// What happens when the LLM gives no safe plan: `offline` or `refuse`.
    pub fallback: Fallback,
    /// How sure the offline planner must be (0..=1) to fly its own reading. Below it,
    /// `hybrid` asks the LLM, and a reading that is still the offline one (any backend) is
    /// asked back to the operator ("Did you mean: ...?"), never flown. A reading that left a
    /// word of the command unused is at most 0.5 sure.
    pub hybrid_threshold: f64,
    /// A prompt template file (relative to the deployment file that sets it); the built-in
    /// one otherwise.
    pub prompt: Option<RelativePathBuf>,
    /// Settings of the offline planner.
    pub offline: OfflineConfig,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        Self {
            backend: "offline".into(),
            llm: "openai".into(),
            max_repairs: 2,
            fallback: Fallback::Offline,
            hybrid_threshold: 0.8,
            prompt: None,
            offline: OfflineConfig::default(),
        }
    }
}

/// What to do when an LLM gives no safe plan.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fallback {
    /// Plan the command with the offline parser instead.
    #[default]
    Offline,
    /// Refuse the command.
    Refuse,
}

enum Mode {
    Offline,
    Llm,
    /// Offline first; the LLM when the offline reading is less sure than `Planner::sure`.
    Hybrid,
}

/// Turns commands into validated plans.
pub struct Planner {
    offline: Offline,
    llm: Option<(String, LlmPlanner)>,
    mode: Mode,
    fallback: Fallback,
    /// An offline reading less sure than this is asked back, not flown.
    sure: f64,
    site: Arc<Site>,
}

struct Offline(OfflinePlanner);

#[async_trait]
impl PlanBackend for Offline {
    fn name(&self) -> &str {
        "offline"
    }

    async fn propose(&self, request: &PlanRequest<'_>) -> Result<Proposal, PlanFailure> {
        self.0
            .plan(request.command)
            .map(proposal)
            .map_err(|refusal| PlanFailure::Refused(refusal.reason))
    }
}

fn proposal(draft: offline::Draft) -> Proposal {
    Proposal {
        actions: draft.actions,
        confidence: draft.confidence,
        explain: draft.explain,
        model: None,
        repairs: 0,
        tokens: None,
        limits: draft.limits,
        left_over: draft.left_over,
    }
}

impl Planner {
    /// A planner from a `[planner]` section; LLM backends come from `registry` with their
    /// `[llm.<kind>]` sections of `deployment`.
    pub fn from_config(
        config: &ConfigSection,
        site: Arc<Site>,
        registry: &Registry,
        deployment: &Deployment,
        clock: &Clock,
    ) -> Result<Self, ConfigError> {
        let cfg: PlannerConfig = config.extract()?;
        if !(0.0..=1.0).contains(&cfg.hybrid_threshold) {
            return Err(config.error("hybrid_threshold", "must be between 0 and 1"));
        }
        let offline = Offline(OfflinePlanner::new(site.clone(), cfg.offline.clone()));
        let (mode, llm_kind) = match cfg.backend.as_str() {
            "offline" => (Mode::Offline, None),
            "hybrid" => (Mode::Hybrid, Some((cfg.llm.clone(), config.sub("llm")))),
            kind if registry.has_llm(kind) => {
                (Mode::Llm, Some((kind.to_string(), config.sub("backend"))))
            }
            other => {
                let mut known: Vec<&str> = vec!["offline", "hybrid"];
                known.extend(registry.llm_kinds().map(|(k, _)| k));
                let hint = aquachat_runtime::config::closest(other, known.iter().copied())
                    .map(|b| format!(" (did you mean `{b}`?)"))
                    .unwrap_or_default();
                return Err(config.error(
                    "backend",
                    format!(
                        "unknown planner backend `{other}`{hint}; known: {}",
                        known.join(", ")
                    ),
                ));
            }
        };
        let llm = match llm_kind {
            None => None,
            Some((kind, at)) => {
                let template = match &cfg.prompt {
                    None => DEFAULT_TEMPLATE.to_string(),
                    Some(path) => std::fs::read_to_string(path.relative()).map_err(|e| {
                        config.error(
                            "prompt",
                            format!("cannot read {}: {e}", path.original().display()),
                        )
                    })?,
                };
                let planner = LlmPlanner::new(
                    llm_backend(&kind, &at, registry, deployment, clock)?,
                    Prompt::new(template),
                    cfg.max_repairs,
                    cfg.offline.default_standoff_m,
                );
                Some((kind, planner))
            }
        };
        Ok(Self {
            offline,
            llm,
            mode,
            fallback: cfg.fallback,
            sure: cfg.hybrid_threshold,
            site,
        })
    }

    /// A planner around the offline parser only (tests, tools).
    pub fn offline(site: Arc<Site>, config: OfflineConfig) -> Self {
        Self {
            offline: Offline(OfflinePlanner::new(site.clone(), config)),
            llm: None,
            mode: Mode::Offline,
            fallback: Fallback::Refuse,
            sure: PlannerConfig::default().hybrid_threshold,
            site,
        }
    }

    /// Plans `command`. The plan is validated; a refusal carries a reason for the operator.
    pub async fn plan(
        &self,
        command: &str,
        id: u64,
        state: PlanState,
    ) -> Result<Plan, PlanFailure> {
        let started = Instant::now();
        // Whichever backend plans it, a command is first read for its limits, and a longer
        // one than that reading takes could hide one.
        if command.len() > offline::MAX_COMMAND_BYTES {
            return Err(PlanFailure::Refused(format!(
                "The command is too long ({} bytes); say it in under {}.",
                command.len(),
                offline::MAX_COMMAND_BYTES
            )));
        }
        let mut request = PlanRequest {
            command,
            site: &self.site,
            state,
            prefix: Vec::new(),
            limits: Default::default(),
        };
        let (backend, proposal, note) = match (&self.mode, &self.llm) {
            (Mode::Llm, Some((kind, llm))) => {
                request.limits = self.offline.0.limits(command);
                self.ask_llm(&request, kind, llm).await?
            }
            // The LLM is asked exactly when the parser is unsure: of its reading, or of a
            // command about the net in which it found no task. Any other refusal stands: the
            // parser is sure the command is beyond the site, the vehicle or the job ("dive to
            // 500 m", "inspect cage-9", "bake me a cake"), and a model asked anyway plans
            // something else that passes validation.
            (Mode::Hybrid, Some((kind, llm))) => {
                let threshold = self.sure;
                match self.offline.0.plan(command) {
                    Ok(draft) if draft.confidence >= threshold => {
                        ("offline", proposal(draft), None)
                    }
                    Ok(draft) => {
                        let offline = proposal(draft);
                        let why = format!(
                            "offline confidence {:.2} below {threshold}",
                            offline.confidence
                        );
                        request.limits = offline.limits;
                        match llm.propose(&request).await {
                            Ok(p) => (kind.as_str(), p, Some(why)),
                            Err(e) => ("offline", offline, Some(format!("{why}; {kind}: {e}"))),
                        }
                    }
                    Err(refusal) if refusal.understood_nothing => {
                        request.limits = self.offline.0.limits(command);
                        let why = format!("offline: {}", refusal.reason);
                        match llm.propose(&request).await {
                            Ok(p) => (kind.as_str(), p, Some(why)),
                            Err(e) => {
                                tracing::warn!(backend = %kind, failure = %e, "no plan from the LLM; the offline refusal stands");
                                return Err(PlanFailure::Refused(refusal.reason));
                            }
                        }
                    }
                    Err(refusal) => return Err(PlanFailure::Refused(refusal.reason)),
                }
            }
            _ => ("offline", self.offline.propose(&request).await?, None),
        };
        // The limits are the plan's, so that whatever checks it later (a replan that
        // continues it, the task manager) holds it to them too.
        let mut plan = Plan {
            actions: proposal.actions,
            id,
            command: Some(command.to_string()),
            provenance: None,
            continues: None,
            limits: proposal.limits.tighter(request.limits),
        };
        let issues = validate(&plan, &self.site);
        if !issues.is_empty() {
            let reasons: Vec<String> = issues.iter().map(ToString::to_string).collect();
            return Err(PlanFailure::Refused(format!(
                "the plan for this command is not safe to fly: {}",
                reasons.join("; ")
            )));
        }
        let unsure = backend == "offline" && proposal.confidence < self.sure;
        plan.provenance = Some(Provenance {
            backend: backend.to_string(),
            model: proposal.model,
            latency_ms: started.elapsed().as_secs_f64() * 1e3,
            confidence: proposal.confidence,
            repairs: proposal.repairs,
            tokens: proposal.tokens,
            note,
            explain: proposal.explain,
        });
        if unsure {
            return Err(PlanFailure::Unsure(Box::new(ask_back(
                plan,
                &proposal.left_over,
            ))));
        }
        Ok(plan)
    }

    async fn ask_llm<'a>(
        &self,
        request: &PlanRequest<'_>,
        kind: &'a str,
        llm: &LlmPlanner,
    ) -> Result<(&'a str, Proposal, Option<String>), PlanFailure> {
        match llm.propose(request).await {
            Ok(p) => Ok((kind, p, None)),
            Err(PlanFailure::Refused(reason)) => Err(PlanFailure::Refused(reason)),
            Err(failure) => self.fall_back(request, kind, failure).await,
        }
    }

    async fn fall_back(
        &self,
        request: &PlanRequest<'_>,
        kind: &str,
        failure: PlanFailure,
    ) -> Result<(&'static str, Proposal, Option<String>), PlanFailure> {
        tracing::warn!(backend = kind, %failure, "no plan from the LLM");
        match self.fallback {
            Fallback::Refuse => Err(failure),
            Fallback::Offline => {
                let proposal = self.offline.propose(request).await?;
                Ok((
                    "offline",
                    proposal,
                    Some(format!("{kind}: {failure}; planned offline")),
                ))
            }
        }
    }
}

/// An operator's answer to a question back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Answer {
    Yes,
    No,
    /// Anything else: a new command ("say it again").
    Other,
}

impl Answer {
    pub fn of(text: &str) -> Self {
        let t = text
            .trim()
            .trim_end_matches(['.', '!', ','])
            .to_ascii_lowercase();
        match t.as_str() {
            "y" | "yes" | "yeah" | "yep" | "affirmative" | "correct" | "that's right"
            | "thats right" | "yes please" | "do it" | "fly" | "fly it" | "go" => Answer::Yes,
            "n" | "no" | "nope" | "negative" | "no thanks" | "wrong" | "cancel" => Answer::No,
            _ => Answer::Other,
        }
    }
}

/// A reading the operator confirmed, as a plan of its own.
pub fn confirmed(mut reading: Plan, id: u64) -> Plan {
    reading.id = id;
    if let Some(p) = reading.provenance.as_mut() {
        let confirmed = "asked back, and confirmed by the operator";
        p.note = Some(match p.note.take() {
            Some(why) => format!("{why}; {confirmed}"),
            None => confirmed.to_string(),
        });
    }
    reading
}

/// The question for a reading the planner is not sure of.
fn ask_back(reading: Plan, left_over: &[String]) -> Unsure {
    let reason = match left_over {
        [] => "I am not sure I understood: I had to guess part of it".to_string(),
        words => format!(
            "I am not sure I understood: I did not use {}",
            words
                .iter()
                .map(|w| format!("\"{w}\""))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let question = format!(
        "Did you mean: {}? (yes / no / say it again)",
        aquachat_runtime::plan::words::brief_plan(&reading.actions)
    );
    Unsure {
        reason,
        question,
        reading,
    }
}

/// The LLM backend `kind` (settings in `[llm.<kind>]`); `at` is the key that chose it, for
/// errors.
pub fn llm_backend(
    kind: &str,
    at: &ConfigSection,
    registry: &Registry,
    deployment: &Deployment,
    clock: &Clock,
) -> Result<Arc<dyn aquachat_runtime::backend::LlmBackend>, ConfigError> {
    registry.llm(
        kind,
        at,
        &BackendInit {
            owner: at.path(),
            config: deployment.section(&format!("llm.{kind}")),
            site: &deployment.site,
            seed: 0,
            clock: clock.clone(),
        },
    )
}

/// The planner actor.
pub struct PlannerActor {
    planner: Planner,
}

impl PlannerActor {
    /// Registry factory: reads `[planner]` (and the `[llm.<kind>]` it names).
    pub fn factory(init: &ActorInit<'_>) -> Result<Box<dyn Actor>, ConfigError> {
        Ok(Box::new(PlannerActor {
            planner: Planner::from_config(
                &init.config,
                init.site.clone(),
                init.registry,
                init.deployment,
                init.clock,
            )?,
        }))
    }
}

#[async_trait]
impl Actor for PlannerActor {
    fn ports(&self) -> Ports {
        Ports::new()
            .input(&MISSION_COMMAND)
            .optional_input(&NAV_STATE)
            .optional_input(&MISSION_STATUS)
            .output(&MISSION_PLAN)
            .output(&MISSION_REJECTED)
    }

    async fn run(&mut self, ctx: &Context) -> Result<(), ActorError> {
        let mut commands = ctx.subscribe(&MISSION_COMMAND)?;
        let mut nav = ctx.sample(&NAV_STATE)?;
        // Plan ids go on from the vehicle's last plan: a planner restarted on topside must not
        // reuse the id of a plan the task manager (and the monitor) already know.
        let mut status = ctx.sample(&MISSION_STATUS)?;
        let plans = ctx.publisher(&MISSION_PLAN)?;
        let rejections = ctx.publisher(&MISSION_REJECTED)?;
        let mut next_id = 1;
        let mut vehicle: Option<NavState> = None;
        // The reading last asked back: a "yes" flies it.
        let mut asked: Option<Plan> = None;
        while let Some(OperatorCommand { id, text, .. }) = commands.recv().await {
            if let Some(n) = nav.try_latest() {
                vehicle = Some(n);
            }
            if let Some(s) = status.try_latest() {
                next_id = next_id.max(s.plan_id + 1);
            }
            let state = PlanState {
                vehicle,
                mission: None,
            };
            let result = match (asked.take(), Answer::of(&text)) {
                (Some(reading), Answer::Yes) => Ok(confirmed(reading, next_id)),
                (Some(_), Answer::No) => Err(PlanFailure::Refused(
                    "Understood: nothing planned. Say it again, in other words.".into(),
                )),
                _ => self.planner.plan(&text, next_id, state).await,
            };
            match result {
                Ok(plan) => {
                    tracing::info!(plan = plan.id, actions = plan.actions.len(), "planned");
                    next_id += 1;
                    plans.publish(plan);
                }
                Err(failure) => {
                    match &failure {
                        PlanFailure::Unsure(u) => {
                            tracing::info!(reason = %failure, question = %u.question, "asked back")
                        }
                        _ => tracing::info!(reason = %failure, "command refused"),
                    }
                    let question = match failure {
                        PlanFailure::Unsure(ref u) => {
                            asked = Some(u.reading.clone());
                            Some(u.question.clone())
                        }
                        _ => None,
                    };
                    rejections.publish(Rejection {
                        stamp_s: ctx.now_s(),
                        command_id: id,
                        command: text,
                        reason: failure.to_string(),
                        question,
                    });
                }
            }
        }
        Ok(())
    }
}

//! The planner backend seam: anything that turns a command into proposed actions. The offline
//! parser is one; LLM backends are others. The [`Planner`](super::Planner) around them checks
//! every proposal against the site and the domain, so a backend may be wrong but never unsafe.

use aquachat_runtime::async_trait;
use aquachat_runtime::plan::{Action, OperatorLimits, Plan, PlanIssue, SlotTrace, Tokens};
use aquachat_runtime::site::Site;

pub use super::prompt::PlanState;

/// What a backend is asked.
pub struct PlanRequest<'a> {
    /// The operator's words (or, for a replan, what happened).
    pub command: &'a str,
    /// World and limits.
    pub site: &'a Site,
    /// Where the vehicle and the mission stand.
    pub state: PlanState,
    /// For a replan: the actions already done. The proposal continues them and is validated
    /// with them in front (their effects count for its preconditions).
    pub prefix: Vec<Action>,
    /// Limits the operator set ("stay above 3 m"): the proposal must keep to them.
    pub limits: OperatorLimits,
}

/// What a backend proposes.
#[derive(Debug, Clone, PartialEq)]
pub struct Proposal {
    /// The actions.
    pub actions: Vec<Action>,
    /// 0..=1.
    pub confidence: f64,
    /// Which words produced which slot.
    pub explain: Vec<SlotTrace>,
    /// The model, for LLM backends.
    pub model: Option<String>,
    /// Repairs needed before the proposal validated.
    pub repairs: u32,
    /// LLM tokens spent.
    pub tokens: Option<Tokens>,
    /// The limits the actions keep to: the command's, as the backend read them.
    pub limits: OperatorLimits,
    /// The operator's words the backend did not use (the offline parser says; a model
    /// cannot).
    pub left_over: Vec<String>,
}

/// A reading the planner is not sure of: asked back, never flown.
#[derive(Debug, Clone, PartialEq)]
pub struct Unsure {
    /// Why it is not sure, for the operator: "I did not use \"north 80\"".
    pub reason: String,
    /// One short question with the best reading: "Did you mean: hold for 30 s?".
    pub question: String,
    /// The best reading, validated: what "yes" would fly.
    pub reading: Plan,
}

/// Why a backend has no proposal.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanFailure {
    /// The command is out of scope or unsafe: tell the operator why.
    #[error("{0}")]
    Refused(String),
    /// The backend could not answer (server down, timeout).
    #[error("planner backend unavailable: {0}")]
    Unavailable(String),
    /// The planner is not sure what the operator meant: it asks rather than guesses.
    #[error("{}", .0.reason)]
    Unsure(Box<Unsure>),
    /// The backend's plans kept failing validation.
    #[error("no safe plan after {repairs} repairs: {}", issues.iter().map(ToString::to_string).collect::<Vec<_>>().join("; "))]
    Invalid {
        /// The problems of the last plan.
        issues: Vec<PlanIssue>,
        /// Repairs tried.
        repairs: u32,
    },
}

/// A planner backend.
#[async_trait]
pub trait PlanBackend: Send + Sync {
    /// Backend name for provenance (`offline`, `openai` ...).
    fn name(&self) -> &str;

    /// Proposes actions for a command.
    async fn propose(&self, request: &PlanRequest<'_>) -> Result<Proposal, PlanFailure>;
}

//! The planner backend seam: anything that turns a command into proposed actions. The offline
//! parser is one; LLM backends are others. The [`Planner`](super::Planner) around them checks
//! every proposal against the site and the domain, so a backend may be wrong but never unsafe.

use aquachat_runtime::async_trait;
use aquachat_runtime::plan::{Action, SlotTrace};
use aquachat_runtime::site::Site;

/// What a backend is asked.
pub struct PlanRequest<'a> {
    /// The operator's words.
    pub command: &'a str,
    /// World and limits.
    pub site: &'a Site,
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
}

/// A planner backend.
#[async_trait]
pub trait PlanBackend: Send + Sync {
    /// Backend name for provenance (`offline`, `openai` ...).
    fn name(&self) -> &str;

    /// Proposes actions for a command.
    async fn propose(&self, request: &PlanRequest<'_>) -> Result<Proposal, PlanFailure>;
}

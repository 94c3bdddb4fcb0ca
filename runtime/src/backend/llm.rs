//! The LLM client trait: one completion at a time, errors a planner can explain.

use async_trait::async_trait;
use serde::{Deserialize, Serialize};

/// One chat message to an LLM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChatMessage {
    /// `system`, `user` or `assistant`.
    pub role: String,
    /// Text.
    pub content: String,
}

/// A completion request.
#[derive(Debug, Clone, PartialEq)]
pub struct LlmRequest {
    /// The conversation so far.
    pub messages: Vec<ChatMessage>,
    /// JSON schema the reply must follow, if the server can enforce one.
    pub schema: Option<serde_json::Value>,
    /// Name of the schema (OpenAI requires one).
    pub schema_name: String,
    /// Sampling temperature.
    pub temperature: Option<f64>,
    /// Reply length limit.
    pub max_tokens: Option<u32>,
}

/// A completion.
#[derive(Debug, Clone, PartialEq)]
pub struct LlmReply {
    /// The reply text (JSON when a schema was given, if the server complied).
    pub content: String,
    /// Model that answered.
    pub model: String,
    /// Tokens in the prompt, if reported.
    pub prompt_tokens: Option<u32>,
    /// Tokens in the reply, if reported.
    pub completion_tokens: Option<u32>,
}

/// An LLM request failed.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
#[non_exhaustive]
pub enum LlmError {
    /// No connection to the server.
    #[error("cannot reach the LLM server at {url}: {reason}")]
    Unreachable {
        /// Server address.
        url: String,
        /// Why.
        reason: String,
    },
    /// No reply in time.
    #[error("the LLM server did not answer within {0:.1} s")]
    Timeout(f64),
    /// The server answered with an error status.
    #[error("the LLM server answered HTTP {status}: {body}")]
    Http {
        /// Status code.
        status: u16,
        /// Start of the body.
        body: String,
    },
    /// The API key variable is not set.
    #[error("the API key variable `{0}` is not set")]
    MissingKey(String),
    /// The reply could not be understood.
    #[error("the LLM reply could not be read: {0}")]
    BadReply(String),
    /// The model declined to answer (a provider's safety refusal).
    #[error("the model refused: {0}")]
    Refused(String),
}

/// An LLM client (OpenAI-compatible, Ollama, scripted ...).
#[async_trait]
pub trait LlmBackend: Send + Sync {
    /// Backend kind and model, for provenance and logs.
    fn describe(&self) -> (String, String);

    /// One completion.
    async fn complete(&self, request: &LlmRequest) -> Result<LlmReply, LlmError>;
}

//! LLM backends: the clients behind [`LlmBackend`](aquachat_runtime::backend::LlmBackend)
//! that the planner asks for a JSON plan.
//!
//! - `openai`: OpenAI-compatible chat completions (OpenAI, vLLM, llama.cpp server, LM Studio,
//!   Ollama's `/v1`), `[llm.openai]`;
//! - `ollama`: Ollama's native `/api/chat`, `[llm.ollama]`;
//! - `scripted`: replies from a JSON-lines file, for demos and tests, `[llm.scripted]`.
//!
//! A backend returns what the model said; whether it is a good plan is the planner's to judge
//! (it validates and repairs). A backend's errors say only why no answer came: unreachable,
//! too slow, refused by the server, no key, or an envelope of the wrong shape.

mod config;
mod http;
mod key;
pub mod ollama;
pub mod openai;
pub mod scripted;

#[cfg(test)]
mod tests;

use aquachat_runtime::Registry;
use serde_json::Value;

pub use config::{OllamaConfig, OpenAiConfig, SchemaMode, ScriptedConfig};
pub use key::ApiKey;
pub use ollama::OllamaBackend;
pub use openai::OpenAiBackend;
pub use scripted::ScriptedBackend;

/// Registers the LLM backends.
pub fn register(registry: &mut Registry) {
    registry.add_llm(
        "openai",
        "OpenAI-compatible chat completions (OpenAI, vLLM, llama.cpp, LM Studio, Ollama /v1)",
        OpenAiBackend::factory,
    );
    registry.add_llm(
        "ollama",
        "Ollama's native /api/chat, the schema as `format`",
        OllamaBackend::factory,
    );
    registry.add_llm(
        "scripted",
        "replies read from a JSON-lines file, for demos and tests",
        ScriptedBackend::factory,
    );
}

/// A token count as a server reported it; anything odd counts as unreported.
fn token_count(value: Option<&Value>) -> Option<u32> {
    value
        .and_then(Value::as_u64)
        .and_then(|n| u32::try_from(n).ok())
}

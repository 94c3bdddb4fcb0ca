//! Tests of the LLM backends: real HTTP through reqwest against wiremock servers on
//! 127.0.0.1, and scripts in temporary files.

mod config;
mod failures;
mod http;
mod ollama;
mod openai;
mod scripted;
mod secrets;

use std::path::PathBuf;
use std::sync::Arc;

use aquachat_runtime::backend::{ChatMessage, LlmBackend, LlmRequest};
use aquachat_runtime::plan::schema::plan_schema;
use aquachat_runtime::{ConfigSection, Deployment};
use serde_json::Value;
use wiremock::MockServer;

use super::{OllamaBackend, OpenAiBackend};

/// A deployment with one pen, for a real plan schema and for registry tests.
pub(super) const DEPLOYMENT: &str = r#"
[deployment]
name = "t"
[clock]
mode = "sim"
[world]
base = { x = -10.0, y = -7.0 }
[[world.pens]]
shape = "cylinder"
id = "cage-1"
center = { x = 0.0, y = 0.0 }
diameter_m = 5.0
depth_m = 5.0
[limits]
max_depth_m = 20.0
min_standoff_m = 0.5
[actors]
planner = { kind = "planner" }
[planner]
backend = "openai"
"#;

pub(super) fn deployment(extra: &str) -> Deployment {
    Deployment::from_toml_str(&format!("{DEPLOYMENT}\n{extra}")).expect("test deployment")
}

/// The plan schema the planner sends (non-strict).
pub(super) fn schema() -> Value {
    plan_schema(&deployment("").site)
}

/// What the planner asks: a system prompt, a command, the plan schema.
pub(super) fn plan_request() -> LlmRequest {
    LlmRequest {
        messages: vec![
            ChatMessage {
                role: "system".into(),
                content: "Answer with a JSON plan.".into(),
            },
            ChatMessage {
                role: "user".into(),
                content: "check the east side for holes at 2 m".into(),
            },
        ],
        schema: Some(schema()),
        schema_name: "plan".into(),
        temperature: None,
        max_tokens: None,
    }
}

/// A plan as a model would answer it.
pub(super) const PLAN: &str = r#"{"actions": [{"action": "detect", "defects": ["hole"]}]}"#;

/// An environment variable no test sets: a loopback server then gets no key.
pub(super) fn unset_var(test: &str) -> String {
    format!("AQUACHAT_TEST_UNSET_{}", test.to_ascii_uppercase())
}

/// An `openai` backend at `server` with `extra` config lines.
pub(super) fn openai_at(base: &str, test: &str, extra: &str) -> OpenAiBackend {
    let toml = format!(
        "base_url = \"{base}/v1\"\nmodel = \"test-model\"\napi_key_env = \"{}\"\n{extra}",
        unset_var(test)
    );
    OpenAiBackend::from_config(&ConfigSection::from_toml("llm.openai", &toml))
        .expect("openai config")
}

/// An `ollama` backend at `server` with `extra` config lines.
pub(super) fn ollama_at(base: &str, extra: &str) -> OllamaBackend {
    let toml = format!("base_url = \"{base}\"\nmodel = \"qwen2.5:7b\"\n{extra}");
    OllamaBackend::from_config(&ConfigSection::from_toml("llm.ollama", &toml))
        .expect("ollama config")
}

/// The requests `server` received, as JSON bodies.
pub(super) async fn bodies(server: &MockServer) -> Vec<Value> {
    server
        .received_requests()
        .await
        .unwrap_or_default()
        .iter()
        .map(|r| r.body_json().expect("a JSON request body"))
        .collect()
}

/// How many requests `server` received.
pub(super) async fn hits(server: &MockServer) -> usize {
    server.received_requests().await.unwrap_or_default().len()
}

/// The two HTTP kinds, so failure tests run against both.
#[derive(Debug, Clone, Copy)]
pub(super) enum Kind {
    OpenAi,
    Ollama,
}

impl Kind {
    pub(super) fn backend(self, base: &str, test: &str, extra: &str) -> Arc<dyn LlmBackend> {
        match self {
            Kind::OpenAi => Arc::new(openai_at(base, test, extra)),
            Kind::Ollama => Arc::new(ollama_at(base, extra)),
        }
    }

    pub(super) fn path(self) -> &'static str {
        match self {
            Kind::OpenAi => "/v1/chat/completions",
            Kind::Ollama => "/api/chat",
        }
    }

    /// A good reply envelope carrying `content`.
    pub(super) fn reply(self, content: &str) -> Value {
        match self {
            Kind::OpenAi => openai_reply(content),
            Kind::Ollama => ollama_reply(content),
        }
    }
}

pub(super) fn openai_reply(content: &str) -> Value {
    serde_json::json!({
        "id": "chatcmpl-1", "object": "chat.completion", "model": "served-model",
        "choices": [{"index": 0, "finish_reason": "stop",
                     "message": {"role": "assistant", "content": content}}],
        "usage": {"prompt_tokens": 12, "completion_tokens": 34, "total_tokens": 46}
    })
}

pub(super) fn ollama_reply(content: &str) -> Value {
    serde_json::json!({
        "model": "qwen2.5:7b", "created_at": "2025-01-01T00:00:00Z",
        "message": {"role": "assistant", "content": content},
        "done": true, "done_reason": "stop",
        "prompt_eval_count": 21, "eval_count": 43
    })
}

/// A file holding `text` in a fresh temporary folder.
pub(super) fn temp_file(test: &str, name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("llm-tests-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("temp file");
    path
}

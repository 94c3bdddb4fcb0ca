//! OpenAI-compatible chat completions: `POST {base_url}/chat/completions`. One client for
//! OpenAI, vLLM, llama.cpp's server, LM Studio and Ollama's `/v1`; they differ in how they
//! take a schema, which `schema_mode` chooses.

use std::fmt;
use std::sync::Arc;

use aquachat_runtime::backend::{LlmBackend, LlmError, LlmReply, LlmRequest};
use aquachat_runtime::plan::schema::strict;
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{ConfigError, ConfigSection};
use async_trait::async_trait;
use serde::Deserialize;
use serde_json::{Map, Value, json};

use super::config::{OpenAiConfig, SchemaMode};
use super::http::{JsonEndpoint, below};
use super::key::{ApiKey, KeySource, is_loopback};
use super::token_count;

/// The one tool of `schema_mode = "tools"`.
pub const PLAN_TOOL: &str = "submit_plan";

/// An OpenAI-compatible LLM server.
pub struct OpenAiBackend {
    model: String,
    mode: SchemaMode,
    temperature: f64,
    max_tokens: u32,
    key: KeySource,
    endpoint: JsonEndpoint,
}

impl OpenAiBackend {
    /// The registry's factory for `[llm.openai]`.
    pub fn factory(init: &BackendInit<'_>) -> Result<Arc<dyn LlmBackend>, ConfigError> {
        Ok(Arc::new(Self::from_config(&init.config)?))
    }

    /// Reads and checks `[llm.openai]`.
    pub fn from_config(section: &ConfigSection) -> Result<Self, ConfigError> {
        let config: OpenAiConfig = section.extract()?;
        let checked = config.check(section)?;
        let key = KeySource::Env {
            var: config.api_key_env.clone(),
            optional: is_loopback(&checked.base_url),
        };
        let url = below(&checked.base_url, "chat/completions");
        let endpoint = JsonEndpoint::new(url, checked.timeout, checked.max_retries)
            .map_err(|e| section.error("", e))?;
        Ok(Self {
            model: config.model,
            mode: config.schema_mode,
            temperature: config.temperature,
            max_tokens: config.max_tokens,
            key,
            endpoint,
        })
    }

    /// Sends this key instead of reading `api_key_env` (tests, or an application that keeps
    /// keys in its own secret store).
    #[must_use]
    pub fn with_api_key(mut self, key: ApiKey) -> Self {
        self.key = KeySource::Given(key);
        self
    }

    /// The request body for this server's dialect.
    pub(super) fn request_body(&self, request: &LlmRequest) -> Value {
        let mut body = Map::new();
        body.insert("model".into(), json!(self.model));
        body.insert("messages".into(), json!(request.messages));
        body.insert(
            "temperature".into(),
            json!(request.temperature.unwrap_or(self.temperature)),
        );
        body.insert(
            "max_tokens".into(),
            json!(request.max_tokens.unwrap_or(self.max_tokens)),
        );
        body.insert("stream".into(), json!(false));
        if let Some(schema) = &request.schema {
            self.add_schema(&mut body, schema, &request.schema_name);
        }
        Value::Object(body)
    }

    fn add_schema(&self, body: &mut Map<String, Value>, schema: &Value, name: &str) {
        match self.mode {
            SchemaMode::JsonSchema => {
                body.insert(
                    "response_format".into(),
                    json!({"type": "json_schema", "json_schema": {
                        "name": schema_name(name), "strict": true, "schema": strict(schema)
                    }}),
                );
            }
            SchemaMode::JsonObject => {
                body.insert(
                    "response_format".into(),
                    json!({"type": "json_object", "schema": schema}),
                );
            }
            SchemaMode::Tools => {
                body.insert(
                    "tools".into(),
                    json!([{"type": "function", "function": {
                        "name": PLAN_TOOL,
                        "description": "Submit the plan: the actions, in order.",
                        "parameters": schema
                    }}]),
                );
                body.insert(
                    "tool_choice".into(),
                    json!({"type": "function", "function": {"name": PLAN_TOOL}}),
                );
            }
            SchemaMode::None => {}
        }
    }
}

/// OpenAI takes `^[a-zA-Z0-9_-]{1,64}$` and answers 400 to anything else.
fn schema_name(name: &str) -> String {
    let clean: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .take(64)
        .collect();
    if clean.is_empty() {
        "reply".into()
    } else {
        clean
    }
}

#[async_trait]
impl LlmBackend for OpenAiBackend {
    fn describe(&self) -> (String, String) {
        ("openai".into(), self.model.clone())
    }

    async fn complete(&self, request: &LlmRequest) -> Result<LlmReply, LlmError> {
        let key = self.key.resolve()?;
        let reply: Completion = self
            .endpoint
            .post(&self.request_body(request), key.as_ref())
            .await?;
        let content = reply.content(self.endpoint.shown())?;
        let usage = reply.usage.unwrap_or(Value::Null);
        Ok(LlmReply {
            content,
            model: reply.model.unwrap_or_else(|| self.model.clone()),
            prompt_tokens: token_count(usage.get("prompt_tokens")),
            completion_tokens: token_count(usage.get("completion_tokens")),
        })
    }
}

impl fmt::Debug for OpenAiBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("OpenAiBackend")
            .field("url", &self.endpoint.shown())
            .field("model", &self.model)
            .field("mode", &self.mode)
            .field("key", &self.key)
            .finish_non_exhaustive()
    }
}

/// The parts of a chat completion read here; servers add more.
#[derive(Deserialize)]
struct Completion {
    model: Option<String>,
    choices: Vec<Choice>,
    // Read leniently: a server's odd token count must not lose a good reply.
    usage: Option<Value>,
}

#[derive(Deserialize)]
struct Choice {
    message: Message,
    finish_reason: Option<String>,
}

#[derive(Deserialize)]
struct Message {
    content: Option<String>,
    #[serde(default)]
    tool_calls: Vec<ToolCall>,
    refusal: Option<String>,
}

#[derive(Deserialize)]
struct ToolCall {
    function: FunctionCall,
}

#[derive(Deserialize)]
struct FunctionCall {
    /// A JSON string per OpenAI; some servers send the object itself.
    arguments: Value,
}

impl Completion {
    /// The reply text: the tool call's arguments when there is one, else the message.
    /// Whether the text is good JSON is the planner's business, not this backend's.
    fn content(&self, url: &str) -> Result<String, LlmError> {
        let choice = self
            .choices
            .first()
            .ok_or_else(|| LlmError::BadReply(format!("{url} answered with no choices")))?;
        if choice.finish_reason.as_deref() == Some("length") {
            tracing::warn!(url, "the LLM reply was cut at max_tokens");
        }
        let message = &choice.message;
        if let Some(call) = message.tool_calls.first() {
            return Ok(match &call.function.arguments {
                Value::String(s) => s.clone(),
                other => other.to_string(),
            });
        }
        match (&message.content, &message.refusal) {
            (Some(text), _) if !text.is_empty() => Ok(text.clone()),
            (_, Some(refusal)) => Err(LlmError::Refused(refusal.to_string())),
            _ => Err(LlmError::BadReply(format!(
                "{url} answered with neither content nor a tool call"
            ))),
        }
    }
}

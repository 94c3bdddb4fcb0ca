//! Ollama's native chat API: `POST {base_url}/api/chat` with the schema as `format`, which
//! Ollama enforces with a grammar. No key: Ollama has no authentication of its own.

use std::fmt;
use std::sync::Arc;

use aquachat_runtime::backend::{LlmBackend, LlmError, LlmReply, LlmRequest};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{ConfigError, ConfigSection};
use async_trait::async_trait;
use serde::Deserialize;
use serde_json::{Map, Value, json};

use super::config::OllamaConfig;
use super::http::{JsonEndpoint, below};
use super::token_count;

/// An Ollama server.
pub struct OllamaBackend {
    model: String,
    temperature: f64,
    max_tokens: u32,
    endpoint: JsonEndpoint,
}

impl OllamaBackend {
    /// The registry's factory for `[llm.ollama]`.
    pub fn factory(init: &BackendInit<'_>) -> Result<Arc<dyn LlmBackend>, ConfigError> {
        Ok(Arc::new(Self::from_config(&init.config)?))
    }

    /// Reads and checks `[llm.ollama]`.
    pub fn from_config(section: &ConfigSection) -> Result<Self, ConfigError> {
        let config: OllamaConfig = section.extract()?;
        let checked = config.check(section)?;
        let url = below(&checked.base_url, "api/chat");
        let endpoint = JsonEndpoint::new(url, checked.timeout, checked.max_retries)
            .map_err(|e| section.error("", e))?;
        Ok(Self {
            model: config.model,
            temperature: config.temperature,
            max_tokens: config.max_tokens,
            endpoint,
        })
    }

    /// The request body.
    pub(super) fn request_body(&self, request: &LlmRequest) -> Value {
        let mut options = Map::new();
        options.insert(
            "temperature".into(),
            json!(request.temperature.unwrap_or(self.temperature)),
        );
        options.insert(
            "num_predict".into(),
            json!(request.max_tokens.unwrap_or(self.max_tokens)),
        );
        let mut body = Map::new();
        body.insert("model".into(), json!(self.model));
        body.insert("messages".into(), json!(request.messages));
        body.insert("stream".into(), json!(false));
        body.insert("options".into(), Value::Object(options));
        if let Some(schema) = &request.schema {
            body.insert("format".into(), schema.clone());
        }
        Value::Object(body)
    }
}

#[async_trait]
impl LlmBackend for OllamaBackend {
    fn describe(&self) -> (String, String) {
        ("ollama".into(), self.model.clone())
    }

    async fn complete(&self, request: &LlmRequest) -> Result<LlmReply, LlmError> {
        let reply: ChatReply = self
            .endpoint
            .post(&self.request_body(request), None)
            .await?;
        if let Some(error) = reply.error {
            return Err(LlmError::BadReply(format!("Ollama says: {error}")));
        }
        let message = reply.message.ok_or_else(|| {
            LlmError::BadReply(format!(
                "{} answered with no message",
                self.endpoint.shown()
            ))
        })?;
        Ok(LlmReply {
            content: message.content,
            model: reply.model.unwrap_or_else(|| self.model.clone()),
            prompt_tokens: token_count(reply.prompt_eval_count.as_ref()),
            completion_tokens: token_count(reply.eval_count.as_ref()),
        })
    }
}

impl fmt::Debug for OllamaBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("OllamaBackend")
            .field("url", &self.endpoint.shown())
            .field("model", &self.model)
            .finish_non_exhaustive()
    }
}

/// The parts of `/api/chat`'s reply read here.
#[derive(Deserialize)]
struct ChatReply {
    model: Option<String>,
    message: Option<ReplyMessage>,
    /// Ollama reports some failures in a 200 body.
    error: Option<String>,
    prompt_eval_count: Option<Value>,
    eval_count: Option<Value>,
}

#[derive(Deserialize)]
struct ReplyMessage {
    content: String,
}

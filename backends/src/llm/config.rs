//! The config sections of the LLM backends: `[llm.openai]`, `[llm.ollama]`, `[llm.scripted]`.
//! Every key is checked when the deployment starts, so a bad value fails there and not at
//! the operator's first command.

use std::time::Duration;

use aquachat_runtime::config::RelativePathBuf;
use aquachat_runtime::{ConfigError, ConfigSection};
use reqwest::Url;
use serde::Deserialize;

/// `[llm.openai]`: any server that speaks OpenAI's chat completions (OpenAI, vLLM, llama.cpp
/// server, LM Studio, Ollama's `/v1`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OpenAiConfig {
    /// The API root, up to and including `/v1` (default `https://api.openai.com/v1`).
    #[serde(default = "openai_url")]
    pub base_url: String,
    /// Model name, as the server knows it. Required.
    pub model: String,
    /// NAME of the environment variable that holds the key (default `OPENAI_API_KEY`). Read
    /// at each request; may be unset for a loopback `base_url`.
    #[serde(default = "openai_key_env")]
    pub api_key_env: String,
    /// Per-request limit, s (default 60).
    #[serde(default = "timeout_s")]
    pub timeout_s: f64,
    /// Sampling temperature when the request names none (default 0).
    #[serde(default)]
    pub temperature: f64,
    /// Reply length limit, in tokens, when the request names none (default 1024: a plan is
    /// a few hundred; without a limit a small model can generate until its context is full).
    #[serde(default = "max_tokens")]
    pub max_tokens: u32,
    /// Retries after a 429, a 5xx or a lost connection (default 2, at most 10).
    #[serde(default = "max_retries")]
    pub max_retries: u32,
    /// How the reply's schema is sent (default `json_schema`).
    #[serde(default)]
    pub schema_mode: SchemaMode,
}

/// How an OpenAI-compatible server is told the reply's schema: servers differ in which
/// dialect they take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SchemaMode {
    /// `response_format: {type: json_schema}` with the strict form (OpenAI, vLLM, LM Studio).
    #[default]
    JsonSchema,
    /// `response_format: {type: json_object, schema}` (llama-cpp-python's server, which
    /// answers 500 to `json_schema`).
    JsonObject,
    /// One forced tool, `submit_plan`, whose parameters are the schema.
    Tools,
    /// No schema: the prompt asks for JSON and Rust validates the reply.
    None,
}

/// `[llm.ollama]`: Ollama's native API.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OllamaConfig {
    /// Server root (default `http://127.0.0.1:11434`).
    #[serde(default = "ollama_url")]
    pub base_url: String,
    /// Model name (`qwen2.5:7b`). Required.
    pub model: String,
    /// Per-request limit, s (default 60; a model loading cold takes a while).
    #[serde(default = "timeout_s")]
    pub timeout_s: f64,
    /// Sampling temperature when the request names none (default 0).
    #[serde(default)]
    pub temperature: f64,
    /// Reply length limit (`num_predict`), in tokens, when the request names none
    /// (default 1024).
    #[serde(default = "max_tokens")]
    pub max_tokens: u32,
    /// Retries after a 429, a 5xx or a lost connection (default 2, at most 10).
    #[serde(default = "max_retries")]
    pub max_retries: u32,
}

/// `[llm.scripted]`: replies from a file, for demos and tests.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScriptedConfig {
    /// JSON-lines file, one reply a line. A relative path is taken from the directory of
    /// the deployment file that sets it. Required.
    pub path: RelativePathBuf,
    /// After the last reply, start again from the first (default false: repeat the last).
    #[serde(default)]
    pub cycle: bool,
}

/// The most retries a config may ask for: with the backoff capped, ten already keep an
/// operator waiting most of a minute.
const MAX_RETRIES: u32 = 10;

/// What the HTTP backends share, checked.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Checked {
    pub base_url: Url,
    pub timeout: Duration,
    pub max_retries: u32,
}

impl OpenAiConfig {
    /// Checks every value; `section` names the file and key in errors.
    pub(super) fn check(&self, section: &ConfigSection) -> Result<Checked, ConfigError> {
        check_env_name(section, &self.api_key_env)?;
        section.positive("max_tokens", f64::from(self.max_tokens))?;
        check_model(section, &self.model)?;
        check_temperature(section, self.temperature)?;
        check_http(section, &self.base_url, self.timeout_s, self.max_retries)
    }
}

impl OllamaConfig {
    /// Checks every value; `section` names the file and key in errors.
    pub(super) fn check(&self, section: &ConfigSection) -> Result<Checked, ConfigError> {
        section.positive("max_tokens", f64::from(self.max_tokens))?;
        check_model(section, &self.model)?;
        check_temperature(section, self.temperature)?;
        check_http(section, &self.base_url, self.timeout_s, self.max_retries)
    }
}

fn check_http(
    section: &ConfigSection,
    base_url: &str,
    timeout_s: f64,
    max_retries: u32,
) -> Result<Checked, ConfigError> {
    section.positive("timeout_s", timeout_s)?;
    // `positive` lets 1e300 through, which no Duration holds.
    let timeout = Duration::try_from_secs_f64(timeout_s)
        .map_err(|_| section.error("timeout_s", format!("{timeout_s} s is too long")))?;
    if max_retries > MAX_RETRIES {
        return Err(section.error(
            "max_retries",
            format!("at most {MAX_RETRIES}, found {max_retries}"),
        ));
    }
    Ok(Checked {
        base_url: parse_base_url(section, base_url)?,
        timeout,
        max_retries,
    })
}

fn parse_base_url(section: &ConfigSection, text: &str) -> Result<Url, ConfigError> {
    let expected = "expected an http:// or https:// address such as `http://127.0.0.1:8080/v1`";
    let url = Url::parse(text)
        .map_err(|e| section.error("base_url", format!("{expected}; found `{text}` ({e})")))?;
    if !matches!(url.scheme(), "http" | "https") || url.host().is_none() {
        return Err(section.error("base_url", format!("{expected}; found `{text}`")));
    }
    Ok(url)
}

fn check_model(section: &ConfigSection, model: &str) -> Result<(), ConfigError> {
    if model.trim().is_empty() {
        return Err(section.error("model", "must name a model"));
    }
    Ok(())
}

fn check_temperature(section: &ConfigSection, t: f64) -> Result<(), ConfigError> {
    if t.is_finite() && t >= 0.0 {
        Ok(())
    } else {
        Err(section.error("temperature", format!("must be 0 or more, found {t}")))
    }
}

/// The key belongs in the environment, never in a deployment file: a value that is no
/// variable name is most likely the key itself, so the error must not repeat it.
fn check_env_name(section: &ConfigSection, name: &str) -> Result<(), ConfigError> {
    let mut chars = name.chars();
    let starts_well = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if starts_well && chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
        Ok(())
    } else {
        Err(section.error(
            "api_key_env",
            "must be the NAME of the environment variable that holds the key (letters, digits \
             and `_`, such as `OPENAI_API_KEY`), never the key itself",
        ))
    }
}

fn openai_url() -> String {
    "https://api.openai.com/v1".into()
}

fn openai_key_env() -> String {
    "OPENAI_API_KEY".into()
}

fn ollama_url() -> String {
    "http://127.0.0.1:11434".into()
}

fn max_tokens() -> u32 {
    1024
}

fn timeout_s() -> f64 {
    60.0
}

fn max_retries() -> u32 {
    2
}

//! Replies read from a file, for demos and tests: the planner runs its whole path (parse,
//! validate, repair) with no server. Each line of the JSON-lines file is one reply: a JSON
//! string (the content verbatim) or an object that may also script a delay or a failure:
//!
//! ```text
//! "{\"actions\": []}"
//! {"content": "{\"actions\": []}", "delay_s": 1.5}
//! {"error": "timeout", "delay_s": 2.0}
//! ```
//!
//! Replies are served in order, then the last repeats (with `cycle = true`, from the first
//! again). The file is read when the deployment starts, so a bad line fails there.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use aquachat_runtime::backend::{LlmBackend, LlmError, LlmReply, LlmRequest};
use aquachat_runtime::registry::BackendInit;
use aquachat_runtime::{ConfigError, ConfigSection};
use async_trait::async_trait;
use serde::Deserialize;
use serde_json::Value;

use super::config::ScriptedConfig;

/// A failure a script line can ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScriptedFailure {
    /// [`LlmError::Timeout`], after `delay_s`.
    Timeout,
    /// [`LlmError::Unreachable`].
    Unreachable,
    /// [`LlmError::Http`] with status 500 (and `content` as the body).
    #[serde(rename = "http_500")]
    Http500,
}

/// One line of the script.
#[derive(Debug, Clone, PartialEq)]
pub struct ScriptedReply {
    /// The reply text (the error body for `http_500`).
    pub content: String,
    /// Wait this long before answering.
    pub delay: Duration,
    /// Fail instead of answering.
    pub error: Option<ScriptedFailure>,
}

/// A line in its object form.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    content: Option<String>,
    #[serde(default)]
    delay_s: f64,
    error: Option<ScriptedFailure>,
}

/// Serves the replies of a script file.
#[derive(Debug)]
pub struct ScriptedBackend {
    /// The file's name: the "model" in provenance.
    name: String,
    /// Where the file was, for `Unreachable` errors.
    path: PathBuf,
    replies: Vec<ScriptedReply>,
    cycle: bool,
    /// How many replies were asked for so far.
    served: AtomicUsize,
}

impl ScriptedBackend {
    /// The registry's factory for `[llm.scripted]`.
    pub fn factory(init: &BackendInit<'_>) -> Result<Arc<dyn LlmBackend>, ConfigError> {
        Ok(Arc::new(Self::from_config(&init.config)?))
    }

    /// Reads `[llm.scripted]` and the file it names.
    pub fn from_config(section: &ConfigSection) -> Result<Self, ConfigError> {
        let config: ScriptedConfig = section.extract()?;
        // Fixed now, so a later change of working directory cannot move the file.
        let resolved = config.path.relative();
        let path = std::path::absolute(&resolved).unwrap_or(resolved);
        let shown = config.path.original().display().to_string();
        let text = std::fs::read_to_string(&path)
            .map_err(|e| section.error("path", format!("cannot read `{shown}`: {e}")))?;
        let replies = parse_script(&text)
            .map_err(|problem| section.error("path", format!("`{shown}` {problem}")))?;
        Ok(Self::new(&path, replies, config.cycle))
    }

    /// A backend serving `replies`; `path` names it.
    pub fn new(path: &Path, replies: Vec<ScriptedReply>, cycle: bool) -> Self {
        Self {
            name: path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            ),
            path: path.to_path_buf(),
            replies,
            cycle,
            served: AtomicUsize::new(0),
        }
    }

    /// The reply for the next request, if the script has any.
    fn next_reply(&self) -> Option<&ScriptedReply> {
        let n = self
            .served
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |n| n.checked_add(1))
            .unwrap_or(usize::MAX);
        let last = self.replies.len().checked_sub(1)?;
        let i = if self.cycle {
            n % self.replies.len()
        } else {
            n.min(last)
        };
        self.replies.get(i)
    }
}

/// The replies of a script, or what is wrong with it (naming the line).
pub fn parse_script(text: &str) -> Result<Vec<ScriptedReply>, String> {
    let mut replies = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let reply = parse_line(line).map_err(|problem| format!("line {}: {problem}", i + 1))?;
        replies.push(reply);
    }
    if replies.is_empty() {
        return Err("holds no reply: write one JSON string or object a line".into());
    }
    Ok(replies)
}

fn parse_line(line: &str) -> Result<ScriptedReply, String> {
    let value: Value = serde_json::from_str(line).map_err(|e| format!("not JSON: {e}"))?;
    let line: Line = match value {
        Value::String(content) => Line {
            content: Some(content),
            delay_s: 0.0,
            error: None,
        },
        Value::Object(_) => serde_json::from_value(value).map_err(|e| e.to_string())?,
        _ => return Err("expected a JSON string or an object".into()),
    };
    let delay = Duration::try_from_secs_f64(line.delay_s).map_err(|_| {
        format!(
            "`delay_s` must be 0 or more seconds, found {}",
            line.delay_s
        )
    })?;
    if line.content.is_none() && line.error.is_none() {
        return Err("an object needs `content`, `error` or both".into());
    }
    Ok(ScriptedReply {
        content: line.content.unwrap_or_default(),
        delay,
        error: line.error,
    })
}

#[async_trait]
impl LlmBackend for ScriptedBackend {
    fn describe(&self) -> (String, String) {
        ("scripted".into(), self.name.clone())
    }

    async fn complete(&self, _request: &LlmRequest) -> Result<LlmReply, LlmError> {
        let reply = self
            .next_reply()
            .ok_or_else(|| LlmError::BadReply("the script holds no reply".into()))?;
        if !reply.delay.is_zero() {
            tokio::time::sleep(reply.delay).await;
        }
        match reply.error {
            None => Ok(LlmReply {
                content: reply.content.clone(),
                model: self.name.clone(),
                prompt_tokens: None,
                completion_tokens: None,
            }),
            Some(ScriptedFailure::Timeout) => Err(LlmError::Timeout(reply.delay.as_secs_f64())),
            Some(ScriptedFailure::Unreachable) => Err(LlmError::Unreachable {
                url: self.path.display().to_string(),
                reason: "scripted failure".into(),
            }),
            Some(ScriptedFailure::Http500) => Err(LlmError::Http {
                status: 500,
                body: if reply.content.is_empty() {
                    "scripted failure".into()
                } else {
                    reply.content.clone()
                },
            }),
        }
    }
}

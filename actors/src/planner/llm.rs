//! Planning with an LLM: the prompt goes to the model with the plan's JSON schema; every reply
//! is parsed and validated here, in Rust (servers enforce schemas loosely, if at all), and a
//! failing plan goes back to the model with the problems listed, at most `max_repairs` times.

use std::sync::Arc;

use aquachat_runtime::async_trait;
use aquachat_runtime::backend::{ChatMessage, LlmBackend, LlmError, LlmRequest};
use aquachat_runtime::plan::schema::{PlanReply, plan_schema};
use aquachat_runtime::plan::{Action, Plan, PlanIssue, Tokens, validate};
use serde_json::Value;

use super::backend::{PlanBackend, PlanFailure, PlanRequest, Proposal};
use super::prompt::Prompt;

/// A planner backend around an LLM.
pub struct LlmPlanner {
    llm: Arc<dyn LlmBackend>,
    prompt: Prompt,
    max_repairs: u32,
    default_standoff_m: f64,
    temperature: Option<f64>,
}

impl LlmPlanner {
    /// A planner that asks `llm`, repairing at most `max_repairs` times.
    pub fn new(
        llm: Arc<dyn LlmBackend>,
        prompt: Prompt,
        max_repairs: u32,
        default_standoff_m: f64,
    ) -> Self {
        Self {
            llm,
            prompt,
            max_repairs,
            default_standoff_m,
            temperature: None,
        }
    }
}

/// What one reply amounts to.
enum Reading {
    Plan(Vec<Action>),
    Refusal(String),
    Problems(Vec<PlanIssue>),
}

/// Reads a reply: the first JSON object in it (models wrap JSON in prose or code fences),
/// then the plan shape, then the domain.
fn read(content: &str, request: &PlanRequest<'_>) -> Reading {
    let Some(json) = first_json_object(content) else {
        return Reading::Problems(vec![whole(
            "the reply is not a JSON object; answer with {\"actions\": [...], \"rejected\": null} only",
        )]);
    };
    let reply: PlanReply = match serde_json::from_value(json) {
        Ok(r) => r,
        Err(e) => {
            return Reading::Problems(vec![whole(format!(
                "the reply does not fit the plan schema: {e}"
            ))]);
        }
    };
    if let Some(reason) = reply.rejected.filter(|r| !r.trim().is_empty())
        && reply.actions.is_empty()
    {
        return Reading::Refusal(reason);
    }
    let done = request.prefix.len();
    let whole_plan = Plan {
        actions: request
            .prefix
            .iter()
            .cloned()
            .chain(reply.actions)
            .collect(),
        limits: request.limits,
        ..Plan::default()
    };
    let mut issues = validate(&whole_plan, request.site);
    // Number the problems as the model sees them: from its first action.
    for i in &mut issues {
        i.action = i.action.and_then(|a| a.checked_sub(done));
    }
    if issues.is_empty() {
        Reading::Plan(whole_plan.actions[done..].to_vec())
    } else {
        Reading::Problems(issues)
    }
}

fn whole(problem: impl Into<String>) -> PlanIssue {
    PlanIssue {
        action: None,
        field: String::new(),
        problem: problem.into(),
    }
}

/// The first balanced `{...}` of `text` that parses as JSON.
fn first_json_object(text: &str) -> Option<Value> {
    let bytes = text.as_bytes();
    let mut start = 0;
    while let Some(offset) = text[start..].find('{') {
        let open = start + offset;
        let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
        for (i, &b) in bytes.iter().enumerate().skip(open) {
            match b {
                _ if escaped => escaped = false,
                b'\\' if in_string => escaped = true,
                b'"' => in_string = !in_string,
                b'{' if !in_string => depth += 1,
                b'}' if !in_string => {
                    depth -= 1;
                    if depth == 0 {
                        if let Ok(v) = serde_json::from_str::<Value>(&text[open..=i]) {
                            return Some(v);
                        }
                        break;
                    }
                }
                _ => {}
            }
        }
        start = open + 1;
    }
    None
}

fn repair_message(issues: &[PlanIssue]) -> String {
    let mut s = String::from("That plan cannot be flown:\n");
    for i in issues {
        s.push_str(&format!("- {i}\n"));
    }
    s.push_str(
        "Answer again with the corrected JSON object only, or with {\"actions\": [], \"rejected\": \"<why>\"} if the command cannot be planned safely.",
    );
    s
}

#[async_trait]
impl PlanBackend for LlmPlanner {
    fn name(&self) -> &str {
        "llm"
    }

    async fn propose(&self, request: &PlanRequest<'_>) -> Result<Proposal, PlanFailure> {
        let (_, model) = self.llm.describe();
        let system = self.prompt.render(
            request.site,
            &request.state,
            &request.limits,
            self.default_standoff_m,
        );
        let mut messages = vec![
            ChatMessage {
                role: "system".into(),
                content: system,
            },
            ChatMessage {
                role: "user".into(),
                content: request.command.to_string(),
            },
        ];
        let schema = plan_schema(request.site);
        let mut tokens = Tokens::default();
        let mut last = Vec::new();
        for attempt in 0..=self.max_repairs {
            let reply = self
                .llm
                .complete(&LlmRequest {
                    messages: messages.clone(),
                    schema: Some(schema.clone()),
                    schema_name: "plan".into(),
                    temperature: self.temperature,
                    max_tokens: None,
                })
                .await
                .map_err(|e| match e {
                    LlmError::Refused(why) => {
                        PlanFailure::Refused(format!("the model refused: {why}"))
                    }
                    other => PlanFailure::Unavailable(other.to_string()),
                })?;
            tokens.prompt += reply.prompt_tokens.unwrap_or(0);
            tokens.completion += reply.completion_tokens.unwrap_or(0);
            match read(&reply.content, request) {
                Reading::Plan(actions) => {
                    return Ok(Proposal {
                        actions,
                        // A model does not say how sure it is; a plan that needed repairs is
                        // trusted less.
                        confidence: 0.9_f64.powi(attempt as i32 + 1),
                        explain: Vec::new(),
                        model: Some(reply.model.clone())
                            .filter(|m| !m.is_empty())
                            .or(Some(model.clone())),
                        repairs: attempt,
                        tokens: Some(tokens),
                        limits: request.limits,
                        left_over: Vec::new(),
                    });
                }
                Reading::Refusal(reason) => return Err(PlanFailure::Refused(reason)),
                Reading::Problems(issues) => {
                    tracing::info!(
                        attempt,
                        problems = issues.len(),
                        "LLM plan rejected by validation"
                    );
                    messages.push(ChatMessage {
                        role: "assistant".into(),
                        content: reply.content,
                    });
                    messages.push(ChatMessage {
                        role: "user".into(),
                        content: repair_message(&issues),
                    });
                    last = issues;
                }
            }
        }
        Err(PlanFailure::Invalid {
            issues: last,
            repairs: self.max_repairs,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_is_found_in_prose_and_fences() {
        let v = first_json_object("Sure! ```json\n{\"actions\": [{\"action\": \"surface\"}], \"rejected\": null}\n``` done").unwrap();
        assert_eq!(v["actions"][0]["action"], "surface");
        assert!(first_json_object("no json here").is_none());
        assert!(first_json_object("{broken").is_none());
        let v = first_json_object(r#"{"a": "} tricky {", "b": 1}"#).unwrap();
        assert_eq!(v["b"], 1);
    }
}

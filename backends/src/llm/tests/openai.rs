//! `openai`: the request each schema mode sends, and the reply read back.

use aquachat_runtime::backend::{LlmBackend, LlmError};
use aquachat_runtime::plan::schema::strict;
use serde_json::{Value, json};
use wiremock::matchers::{method, path};
use wiremock::{Mock, MockServer, ResponseTemplate};

use super::{PLAN, bodies, openai_at, openai_reply, plan_request, schema, unset_var};
use crate::llm::{ApiKey, OpenAiBackend};

/// A server that answers every completion with `reply`.
async fn server_answering(reply: Value) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .and(path("/v1/chat/completions"))
        .respond_with(ResponseTemplate::new(200).set_body_json(reply))
        .mount(&server)
        .await;
    server
}

/// Sends the plan request in `mode` and returns the one body the server received.
async fn body_sent_in(mode: &str, reply: Value) -> (Value, String) {
    let server = server_answering(reply).await;
    let backend = openai_at(&server.uri(), mode, &format!("schema_mode = \"{mode}\""));
    let reply = backend.complete(&plan_request()).await.expect("a reply");
    let mut sent = bodies(&server).await;
    assert_eq!(sent.len(), 1);
    (sent.remove(0), reply.content)
}

fn assert_common_fields(body: &Value) {
    assert_eq!(body["model"], "test-model");
    assert_eq!(body["stream"], false);
    assert_eq!(body["temperature"], 0.0);
    assert_eq!(
        body["messages"][0],
        json!({"role": "system", "content": "Answer with a JSON plan."})
    );
    assert_eq!(body["messages"][1]["role"], "user");
    assert_eq!(
        body["messages"][1]["content"],
        "check the east side for holes at 2 m"
    );
    assert_eq!(
        body["max_tokens"], 1024,
        "a plan's length by default: {body}"
    );
}

#[tokio::test]
async fn json_schema_mode_sends_the_strict_schema_and_reads_the_reply() {
    let server = server_answering(openai_reply(PLAN)).await;
    let backend = openai_at(&server.uri(), "json_schema_mode", "");
    let reply = backend.complete(&plan_request()).await.expect("a reply");

    assert_eq!(reply.content, PLAN);
    assert_eq!(reply.model, "served-model");
    assert_eq!(reply.prompt_tokens, Some(12));
    assert_eq!(reply.completion_tokens, Some(34));

    let requests = server.received_requests().await.unwrap_or_default();
    assert_eq!(requests.len(), 1);
    assert!(
        requests[0].headers.get("authorization").is_none(),
        "a loopback server with no key variable set gets no Authorization header"
    );
    let body: Value = requests[0].body_json().expect("JSON body");
    assert_common_fields(&body);
    assert_eq!(
        body["response_format"],
        json!({"type": "json_schema", "json_schema": {
            "name": "plan", "strict": true, "schema": strict(&schema())
        }})
    );
    assert!(body.get("tools").is_none());
}

#[tokio::test]
async fn json_object_mode_sends_the_schema_as_given() {
    let (body, content) = body_sent_in("json_object", openai_reply(PLAN)).await;
    assert_common_fields(&body);
    assert_eq!(
        body["response_format"],
        json!({"type": "json_object", "schema": schema()})
    );
    assert_eq!(content, PLAN);
}

#[tokio::test]
async fn tools_mode_forces_submit_plan_and_reads_its_arguments() {
    let reply = json!({
        "model": "served-model",
        "choices": [{"index": 0, "finish_reason": "tool_calls", "message": {
            "role": "assistant", "content": null,
            "tool_calls": [{"id": "call_1", "type": "function",
                            "function": {"name": "submit_plan", "arguments": PLAN}}]
        }}]
    });
    let (body, content) = body_sent_in("tools", reply).await;
    assert_common_fields(&body);
    assert_eq!(
        body["tools"],
        json!([{"type": "function", "function": {
            "name": "submit_plan",
            "description": "Submit the plan: the actions, in order.",
            "parameters": schema()
        }}])
    );
    assert_eq!(
        body["tool_choice"],
        json!({"type": "function", "function": {"name": "submit_plan"}})
    );
    assert!(body.get("response_format").is_none());
    assert_eq!(content, PLAN);
}

#[tokio::test]
async fn tools_mode_takes_arguments_sent_as_an_object() {
    let reply = json!({"choices": [{"message": {"tool_calls": [
        {"function": {"name": "submit_plan", "arguments": {"actions": []}}}
    ]}}]});
    let (_, content) = body_sent_in("tools", reply).await;
    assert_eq!(content, r#"{"actions":[]}"#);
}

#[tokio::test]
async fn tools_mode_falls_back_to_the_content_when_the_server_ignores_the_tool() {
    let (_, content) = body_sent_in("tools", openai_reply(PLAN)).await;
    assert_eq!(content, PLAN);
}

#[tokio::test]
async fn none_mode_sends_no_schema() {
    let (body, content) = body_sent_in("none", openai_reply(PLAN)).await;
    assert_common_fields(&body);
    for key in ["response_format", "tools", "tool_choice"] {
        assert!(body.get(key).is_none(), "{key} sent: {body}");
    }
    assert_eq!(content, PLAN);
}

#[tokio::test]
async fn a_request_without_a_schema_sends_none_in_any_mode() {
    let server = server_answering(openai_reply("hello")).await;
    let backend = openai_at(&server.uri(), "no_schema", "");
    let mut request = plan_request();
    request.schema = None;
    let reply = backend.complete(&request).await.expect("a reply");
    assert_eq!(reply.content, "hello");
    assert!(bodies(&server).await[0].get("response_format").is_none());
}

#[tokio::test]
async fn the_request_overrides_temperature_and_max_tokens_of_the_config() {
    let server = server_answering(openai_reply(PLAN)).await;
    let backend = openai_at(
        &server.uri(),
        "overrides",
        "temperature = 0.7\nmax_tokens = 512",
    );
    backend.complete(&plan_request()).await.expect("a reply");
    let mut request = plan_request();
    request.temperature = Some(0.2);
    request.max_tokens = Some(64);
    backend.complete(&request).await.expect("a reply");
    let sent = bodies(&server).await;
    assert_eq!(
        (
            sent[0]["temperature"].clone(),
            sent[0]["max_tokens"].clone()
        ),
        (json!(0.7), json!(512))
    );
    assert_eq!(
        (
            sent[1]["temperature"].clone(),
            sent[1]["max_tokens"].clone()
        ),
        (json!(0.2), json!(64))
    );
}

#[tokio::test]
async fn an_odd_schema_name_is_made_one_openai_takes() {
    let server = server_answering(openai_reply(PLAN)).await;
    let backend = openai_at(&server.uri(), "schema_name", "");
    let mut request = plan_request();
    request.schema_name = "net plan/v2".into();
    backend.complete(&request).await.expect("a reply");
    assert_eq!(
        bodies(&server).await[0]["response_format"]["json_schema"]["name"],
        "net_plan_v2"
    );
}

#[tokio::test]
async fn a_given_key_goes_in_the_authorization_header() {
    let server = server_answering(openai_reply(PLAN)).await;
    let backend =
        openai_at(&server.uri(), "given_key", "").with_api_key(ApiKey::new("sk-given-0001\n"));
    backend.complete(&plan_request()).await.expect("a reply");
    let requests = server.received_requests().await.unwrap_or_default();
    assert_eq!(
        requests[0]
            .headers
            .get("authorization")
            .and_then(|v| v.to_str().ok()),
        Some("Bearer sk-given-0001")
    );
}

/// Setting a variable is unsafe while other test threads run, so this reads one every
/// process already has: PATH stands in for a key.
#[tokio::test]
async fn the_key_from_the_variable_goes_in_the_header() {
    let Ok(path_value) = std::env::var("PATH") else {
        return;
    };
    let server = server_answering(openai_reply(PLAN)).await;
    let toml = format!(
        "base_url = \"{}/v1\"\nmodel = \"m\"\napi_key_env = \"PATH\"",
        server.uri()
    );
    let section = aquachat_runtime::ConfigSection::from_toml("llm.openai", &toml);
    let backend = OpenAiBackend::from_config(&section).expect("config");
    backend.complete(&plan_request()).await.expect("a reply");
    let requests = server.received_requests().await.unwrap_or_default();
    let expected = format!("Bearer {}", path_value.trim());
    assert_eq!(
        requests[0]
            .headers
            .get("authorization")
            .and_then(|v| v.to_str().ok()),
        Some(expected.as_str())
    );
}

#[tokio::test]
async fn a_remote_server_without_its_key_variable_is_missing_key() {
    // Fails before any connection: nothing leaves this machine.
    let var = unset_var("remote_missing");
    let toml = format!("model = \"gpt-4o-mini\"\napi_key_env = \"{var}\"");
    let section = aquachat_runtime::ConfigSection::from_toml("llm.openai", &toml);
    let backend = OpenAiBackend::from_config(&section).expect("config");
    let error = backend.complete(&plan_request()).await.unwrap_err();
    assert_eq!(error, LlmError::MissingKey(var));
    assert_eq!(backend.describe(), ("openai".into(), "gpt-4o-mini".into()));
}

#[tokio::test]
async fn a_refusal_is_a_refusal_that_quotes_it() {
    let reply = json!({"choices": [{"message": {"content": null, "refusal": "I cannot help"}}]});
    let server = server_answering(reply).await;
    let error = openai_at(&server.uri(), "refusal", "")
        .complete(&plan_request())
        .await
        .unwrap_err();
    assert_eq!(error, LlmError::Refused("I cannot help".into()));
}

#[tokio::test]
async fn bad_json_content_is_returned_for_the_planner_to_judge() {
    let server = server_answering(openai_reply("{\"actions\": [oops")).await;
    let reply = openai_at(&server.uri(), "bad_content", "")
        .complete(&plan_request())
        .await
        .expect("the envelope is fine");
    assert_eq!(reply.content, "{\"actions\": [oops");
}

#[tokio::test]
async fn odd_token_counts_count_as_unreported() {
    let mut reply = openai_reply(PLAN);
    reply["usage"] = json!({"prompt_tokens": -1, "completion_tokens": "many"});
    let server = server_answering(reply).await;
    let reply = openai_at(&server.uri(), "odd_tokens", "")
        .complete(&plan_request())
        .await
        .expect("a reply");
    assert_eq!((reply.prompt_tokens, reply.completion_tokens), (None, None));
}

//! `ollama`: the native request and the reply read back.

use aquachat_runtime::backend::LlmBackend;
use serde_json::json;
use wiremock::matchers::{method, path};
use wiremock::{Mock, MockServer, ResponseTemplate};

use super::{PLAN, bodies, ollama_at, ollama_reply, plan_request, schema};

async fn server_answering(reply: serde_json::Value) -> MockServer {
    let server = MockServer::start().await;
    Mock::given(method("POST"))
        .and(path("/api/chat"))
        .respond_with(ResponseTemplate::new(200).set_body_json(reply))
        .mount(&server)
        .await;
    server
}

#[tokio::test]
async fn the_schema_goes_in_format_and_the_counts_come_back() {
    let server = server_answering(ollama_reply(PLAN)).await;
    let backend = ollama_at(&server.uri(), "temperature = 0.3");
    let reply = backend.complete(&plan_request()).await.expect("a reply");

    assert_eq!(reply.content, PLAN);
    assert_eq!(reply.model, "qwen2.5:7b");
    assert_eq!(reply.prompt_tokens, Some(21));
    assert_eq!(reply.completion_tokens, Some(43));
    assert_eq!(backend.describe(), ("ollama".into(), "qwen2.5:7b".into()));

    let requests = server.received_requests().await.unwrap_or_default();
    assert_eq!(requests.len(), 1);
    assert!(requests[0].headers.get("authorization").is_none());
    let body: serde_json::Value = requests[0].body_json().expect("JSON body");
    assert_eq!(body["model"], "qwen2.5:7b");
    assert_eq!(body["stream"], false);
    assert_eq!(body["format"], schema());
    // A plan's length by default: a small model left unbounded runs until its context is full.
    assert_eq!(
        body["options"],
        json!({"temperature": 0.3, "num_predict": 1024})
    );
    assert_eq!(
        body["messages"][1]["content"],
        "check the east side for holes at 2 m"
    );
}

#[tokio::test]
async fn no_schema_sends_no_format_and_max_tokens_is_num_predict() {
    let server = server_answering(ollama_reply("hi")).await;
    let mut request = plan_request();
    request.schema = None;
    request.max_tokens = Some(200);
    request.temperature = Some(0.9);
    ollama_at(&server.uri(), "")
        .complete(&request)
        .await
        .expect("a reply");
    let body = &bodies(&server).await[0];
    assert!(body.get("format").is_none(), "{body}");
    assert_eq!(
        body["options"],
        json!({"temperature": 0.9, "num_predict": 200})
    );
}

#[tokio::test]
async fn missing_counts_are_unreported_and_the_configured_model_stands_in() {
    let server = server_answering(json!({"message": {"role": "assistant", "content": PLAN}})).await;
    let reply = ollama_at(&server.uri(), "")
        .complete(&plan_request())
        .await
        .expect("a reply");
    assert_eq!(reply.model, "qwen2.5:7b");
    assert_eq!((reply.prompt_tokens, reply.completion_tokens), (None, None));
}
